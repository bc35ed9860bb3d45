#pragma once

// Recordings of a measurement run on the virtual prototype (machine-io §3): the axis program is
// executed in time on the true machine -- block times from model::blockSeconds, the controller's
// linear interpolation of the axis words, settling transients after each move (a decaying
// oscillation of the axes), encoder and ball-bar noise, readings beyond the instrument's range
// absent, a constant clock offset, vibrating dwells -- and both logs are streamed row by row.

#include "model/AxisProgram.h"
#include "model/Kinematics.h"
#include "model/Recording.h"
#include "solver/SolverError.h"

#include <cstdint>
#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hc::solver {

struct RecordingSimulationOptions {
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre (the truth adds δc)
    double barLengthMm = 150.0;       ///< the bar's calibrated length (ballbar_calibrated_mm); a program naming its bars uses theirs
    double machineRateHz = 100.0;     ///< controller trace rate (≥ 10 Hz)
    double ballbarRateHz = 50.0;
    double clockOffsetSeconds = 0.0;  ///< ball-bar time = machine time + offset
    double ballbarNoiseUm = 0.0;      ///< uniform ±a on each ball-bar sample
    double encoderNoiseUm = 0.0;      ///< uniform ±a µm on the mm readings, ±a arcsec on the angle readings
    std::uint64_t seed = 1;
    std::vector<int> disturbedPoses;  ///< the bar vibrates during these poses' dwells
    double vibrationUm = 3.0;         ///< amplitude of that vibration (23 Hz)
    double transientUm = 20.0;        ///< settling oscillation after each move: actuators (µm) …
    double transientArcsec = 20.0;    ///< … and wrist, decaying with
    double transientTimeConstantS = 0.05;
    double transientHz = 12.0;
    double operatorStopSeconds = 5.0; ///< the M00 stop: the bar is attached and the ball-bar starts recording at its end
    double machineExtraSeconds = 0.0; ///< the machine log goes on this long after M30 (machine at rest)
    double ballbarExtraSeconds = 0.0; ///< the ball-bar log goes on this long after M30
    double rangeMm = 1.0;             ///< the instrument's measuring range (± about the calibrated length)
    /// Negative: each bar's log stops at the M00 stop that removes the bar (as the README
    /// advises). Otherwise the log goes on through that stop and the bar is lifted this many
    /// seconds into it: the reading rises by liftUmPerSecond until it leaves the range.
    double liftBarAfterSeconds = -1;
    double liftUmPerSecond = 500.0;
    model::RapidRates rapid;
    std::string validate() const;     ///< empty when valid
};

struct RecordingSimulationSummary {
    std::int64_t machineRows = 0;
    std::int64_t ballbarRows = 0;
    std::int64_t ballbarOutOfRange = 0; ///< samples left out because the bar was beyond its range
    double programSeconds = 0;          ///< machine time from the start to M30
    int poses = 0;                      ///< capture blocks "(pose k)"
    std::vector<double> bars;           ///< the bar of each ball-bar log, in program order
    std::vector<std::int64_t> ballbarRowsPerLog;
};

/// Each sink returns false to stop (a write failed); the simulation then fails.
using MachineSampleSink = std::function<bool(const model::MachineSample&)>;
using BallbarSampleSink = std::function<bool(const model::BallbarSample&)>;
/// Called before the first sample of each ball-bar log (index from 0, its bar's length).
using BallbarLogSink = std::function<bool(int index, double barMm)>;

/// Runs `program` (blocks as read by storage::readAxisProgram) on `truth`. The machine log
/// starts at machine time 0 with the first block; the ball-bar log at the end of the M00 stop
/// (or at 0 without one), in ball-bar time. A program on several bars (M00 stops whose comments
/// name them, barStopComment) gives one ball-bar log per bar on the one instrument clock: from
/// the end of the stop that attaches the bar to the start of the stop that removes it (the
/// last one to the end); `newLog` is told before each.
std::expected<RecordingSimulationSummary, SolverError> simulateRecordings(const model::Machine& truth,
                                                                          const std::vector<model::AxisBlock>& program,
                                                                          const RecordingSimulationOptions& options,
                                                                          const MachineSampleSink& machine,
                                                                          const BallbarSampleSink& ballbar,
                                                                          const BallbarLogSink& newLog = {});

/// The pose number of a capture block's comment "pose k", or 0.
int captureCommentPose(const std::string& comment);

/// An M00 comment of a program on several bars (solver::writeMeasurementProgram): "attach the
/// L mm bar", "change to the L mm bar" (a bar on, `removal` false) or "remove the L mm bar".
struct BarStop {
    bool removal = false;
    double mm = 0;
};
std::optional<BarStop> barStopComment(const std::string& comment);

} // namespace hc::solver
