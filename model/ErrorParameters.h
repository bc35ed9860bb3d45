#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace hc::model {

/// The three groups of error parameters of conventions §3.
enum class ParameterGroup { Serial, Centre, Legs };
/// Unit of an error parameter: arc seconds (angles and direction components) or micrometres.
enum class ParameterUnit { Arcsec, Micrometre };

struct ParameterInfo {
    std::string_view name;
    ParameterGroup group;
    ParameterUnit unit;
    std::string_view meaning; ///< a short description a technician understands
};

inline constexpr int kSerialCount = 23;
inline constexpr int kCentreCount = 3;
inline constexpr int kLegCount = 21;
inline constexpr int kStage1Count = kSerialCount + kCentreCount; // 26
inline constexpr int kParameterCount = kStage1Count + kLegCount;  // 47

/// Index of each serial error parameter in the order of Table 2 / Table 4 (conventions §3).
enum SerialIndex : int {
    U1Y, U1Z, DY1, DZ1, DTH1,
    U2X, U2Z, DX2, DZ2, DTH2,
    U3X, U3Y, DT3,
    U4X, U4Y, DX4, DY4, DTH4,
    U5X, U5Z, DX5, DZ5, DTH5
};
enum CentreIndex : int { DCX, DCY, DCZ };
/// Leg i (0-based) uses da = 6i..6i+2, db = 6i+3..6i+5; dd_i = 18 + i.
inline constexpr int legBaseIndex(int leg) { return 6 * leg; }
inline constexpr int legPlatformIndex(int leg) { return 6 * leg + 3; }
inline constexpr int legOffsetIndex(int leg) { return 18 + leg; }

/// All 47 parameters: serial (23), centre (3), legs (21), in file and report order.
std::span<const ParameterInfo> parameterCatalogue();
std::span<const ParameterInfo> serialParameters();
std::span<const ParameterInfo> centreParameters();
std::span<const ParameterInfo> legParameters();
/// Position of a parameter in the 47-element catalogue, if the name exists.
std::optional<int> parameterIndex(std::string_view name);
std::string_view unitSymbol(ParameterUnit unit);

/// The largest magnitude a kinematic error can have (conventions §3 units): beyond 1° or 10 mm a
/// value is no small error of a machine built to drawing, but wrong data or wrong units. The
/// parameter file refuses such values and the identification reports such a fit as implausible.
inline constexpr double kMaxErrorArcsec = 3600.0;
inline constexpr double kMaxErrorUm = 10000.0;
inline constexpr double plausibleLimit(ParameterUnit unit)
{
    return unit == ParameterUnit::Arcsec ? kMaxErrorArcsec : kMaxErrorUm;
}

/// The machine's error parameters in conventions §3 units (arcsec, µm). All zero = nominal.
struct ErrorParameters {
    std::array<double, kSerialCount> serial{};
    std::array<double, kCentreCount> centre{};
    std::array<double, kLegCount> legs{};

    /// Value by catalogue index 0..46.
    double& at(int index);
    double at(int index) const;
    bool operator==(const ErrorParameters&) const = default;
};

/// Catalogue index of the parameter furthest beyond its plausible limit (relative to it), or
/// nothing when every value is finite and within ±plausibleLimit.
std::optional<int> mostImplausible(const ErrorParameters& p);

} // namespace hc::model
