#pragma once

// One row of each of the two recordings of a measurement run (machine-io §3): the controller's
// axis trace and the ball-bar's time-stamped stream. Plain values shared by the file readers
// (storage), the assembly and the simulation of recordings (solver).

#include <array>

namespace hc::model {

/// Machine-log columns after time_s, in this order: θ1, θ2 (deg), t3 (mm), θ4, θ5 (deg),
/// d1, d2, d3 (mm) -- the session's reading columns (conventions §4).
inline constexpr int kMachineReadingCount = 8;
/// Which machine readings are lengths (mm, ±1 µm dwell tolerance) and which angles (deg, ±1 arcsec).
inline constexpr std::array<bool, kMachineReadingCount> kMachineReadingIsLength{false, false, true, false, false,
                                                                                 true, true, true};

/// One row of the machine log: machine clock (s) and the eight readings.
struct MachineSample {
    double time = 0;
    std::array<double, kMachineReadingCount> readings{};
};

/// One row of the ball-bar log: ball-bar clock (s) and the deviation from the calibrated
/// length (µm).
struct BallbarSample {
    double time = 0;
    double deviationUm = 0;
};

} // namespace hc::model
