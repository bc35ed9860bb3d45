#pragma once

#include <numbers>

namespace hc::model {

/// Error parameters are kept in the units of conventions §3: arc seconds and micrometres.
inline constexpr double kRadPerArcsec = std::numbers::pi / 648000.0;
inline constexpr double kMmPerUm = 1e-3;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

} // namespace hc::model
