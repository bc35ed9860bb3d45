#pragma once

namespace hc::model {

inline constexpr double kPi = 3.14159265358979323846264338327950288;

/// Error parameters are kept in the units of conventions §3: arc seconds and micrometres.
inline constexpr double kRadPerArcsec = kPi / 648000.0;
inline constexpr double kMmPerUm = 1e-3;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

} // namespace hc::model
