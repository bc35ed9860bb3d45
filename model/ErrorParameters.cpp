#include "model/ErrorParameters.h"

#include <cassert>
#include <cmath>

namespace hc::model {

namespace {

using G = ParameterGroup;
using U = ParameterUnit;

constexpr std::array<ParameterInfo, kParameterCount> kCatalogue{{
    {"u1y", G::Serial, U::Arcsec, "tilt of joint 1 (θ1) axis towards y"},
    {"u1z", G::Serial, U::Arcsec, "tilt of joint 1 (θ1) axis towards z"},
    {"dy1", G::Serial, U::Micrometre, "joint 1 axis location error along y"},
    {"dz1", G::Serial, U::Micrometre, "joint 1 axis location error along z"},
    {"dth1", G::Serial, U::Arcsec, "joint 1 encoder zero offset"},
    {"u2x", G::Serial, U::Arcsec, "tilt of joint 2 (θ2) axis towards x"},
    {"u2z", G::Serial, U::Arcsec, "tilt of joint 2 (θ2) axis towards z"},
    {"dx2", G::Serial, U::Micrometre, "joint 2 axis location error along x"},
    {"dz2", G::Serial, U::Micrometre, "joint 2 axis location error along z"},
    {"dth2", G::Serial, U::Arcsec, "joint 2 encoder zero offset"},
    {"u3x", G::Serial, U::Arcsec, "tilt of the central prismatic axis (t3) towards x"},
    {"u3y", G::Serial, U::Arcsec, "tilt of the central prismatic axis (t3) towards y"},
    {"dt3", G::Serial, U::Micrometre, "central linear encoder zero offset"},
    {"u4x", G::Serial, U::Arcsec, "tilt of joint 4 (θ4) axis towards x"},
    {"u4y", G::Serial, U::Arcsec, "tilt of joint 4 (θ4) axis towards y"},
    {"dx4", G::Serial, U::Micrometre, "joint 4 axis location error along x"},
    {"dy4", G::Serial, U::Micrometre, "joint 4 axis location error along y"},
    {"dth4", G::Serial, U::Arcsec, "joint 4 encoder zero offset"},
    {"u5x", G::Serial, U::Arcsec, "tilt of joint 5 (θ5) axis towards x"},
    {"u5z", G::Serial, U::Arcsec, "tilt of joint 5 (θ5) axis towards z"},
    {"dx5", G::Serial, U::Micrometre, "joint 5 axis location error along x"},
    {"dz5", G::Serial, U::Micrometre, "joint 5 axis location error along z"},
    {"dth5", G::Serial, U::Arcsec, "joint 5 encoder zero offset"},
    {"dcx", G::Centre, U::Micrometre, "ball-bar centre offset along x"},
    {"dcy", G::Centre, U::Micrometre, "ball-bar centre offset along y"},
    {"dcz", G::Centre, U::Micrometre, "ball-bar centre offset along z"},
    {"da1x", G::Legs, U::Micrometre, "leg 1 base joint location error along x"},
    {"da1y", G::Legs, U::Micrometre, "leg 1 base joint location error along y"},
    {"da1z", G::Legs, U::Micrometre, "leg 1 base joint location error along z"},
    {"db1x", G::Legs, U::Micrometre, "leg 1 platform joint location error along x"},
    {"db1y", G::Legs, U::Micrometre, "leg 1 platform joint location error along y"},
    {"db1z", G::Legs, U::Micrometre, "leg 1 platform joint location error along z"},
    {"da2x", G::Legs, U::Micrometre, "leg 2 base joint location error along x"},
    {"da2y", G::Legs, U::Micrometre, "leg 2 base joint location error along y"},
    {"da2z", G::Legs, U::Micrometre, "leg 2 base joint location error along z"},
    {"db2x", G::Legs, U::Micrometre, "leg 2 platform joint location error along x"},
    {"db2y", G::Legs, U::Micrometre, "leg 2 platform joint location error along y"},
    {"db2z", G::Legs, U::Micrometre, "leg 2 platform joint location error along z"},
    {"da3x", G::Legs, U::Micrometre, "leg 3 base joint location error along x"},
    {"da3y", G::Legs, U::Micrometre, "leg 3 base joint location error along y"},
    {"da3z", G::Legs, U::Micrometre, "leg 3 base joint location error along z"},
    {"db3x", G::Legs, U::Micrometre, "leg 3 platform joint location error along x"},
    {"db3y", G::Legs, U::Micrometre, "leg 3 platform joint location error along y"},
    {"db3z", G::Legs, U::Micrometre, "leg 3 platform joint location error along z"},
    {"dd1", G::Legs, U::Micrometre, "actuator 1 length offset"},
    {"dd2", G::Legs, U::Micrometre, "actuator 2 length offset"},
    {"dd3", G::Legs, U::Micrometre, "actuator 3 length offset"},
}};

} // namespace

std::span<const ParameterInfo> parameterCatalogue() { return kCatalogue; }
std::span<const ParameterInfo> serialParameters() { return std::span(kCatalogue).first(kSerialCount); }
std::span<const ParameterInfo> centreParameters() { return std::span(kCatalogue).subspan(kSerialCount, kCentreCount); }
std::span<const ParameterInfo> legParameters() { return std::span(kCatalogue).subspan(kStage1Count, kLegCount); }

std::optional<int> parameterIndex(std::string_view name)
{
    for (int i = 0; i < kParameterCount; ++i)
        if (kCatalogue[static_cast<std::size_t>(i)].name == name)
            return i;
    return std::nullopt;
}

std::string_view unitSymbol(ParameterUnit unit)
{
    return unit == ParameterUnit::Arcsec ? "arcsec" : "µm";
}

std::optional<int> mostImplausible(const ErrorParameters& p)
{
    std::optional<int> worst;
    double worstRatio = 1.0;
    for (int i = 0; i < kParameterCount; ++i) {
        const double v = p.at(i);
        if (!std::isfinite(v))
            return i;
        const double ratio = std::abs(v) / plausibleLimit(kCatalogue[static_cast<std::size_t>(i)].unit);
        if (ratio > worstRatio) {
            worstRatio = ratio;
            worst = i;
        }
    }
    return worst;
}

double& ErrorParameters::at(int index)
{
    assert(index >= 0 && index < kParameterCount);
    if (index < kSerialCount)
        return serial[static_cast<std::size_t>(index)];
    if (index < kStage1Count)
        return centre[static_cast<std::size_t>(index - kSerialCount)];
    return legs[static_cast<std::size_t>(index - kStage1Count)];
}

double ErrorParameters::at(int index) const
{
    return const_cast<ErrorParameters*>(this)->at(index);
}

} // namespace hc::model
