#pragma once

// The `assemble` use case (machine-io §3): two recordings (and optionally the program or the
// pose sheet) → a session, read as streams: the machine log once, the ball-bar log once for
// the clock offset (unless given) and once for the averages. Shared by `hybridcal assemble` and
// the window's "Measure on the machine".

#include "model/Measurement.h"
#include "model/Recording.h"
#include "solver/Assembly.h"
#include "storage/AxisProgramFile.h"
#include "storage/FileError.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <expected>
#include <functional>
#include <optional>
#include <vector>

namespace hc::core {

struct RecordingAssemblyParams {
    QString machineLog, ballbarLog;
    /// A run on several bars: the ball-bar logs of the later bars, in program order (one
    /// instrument clock: each log after the one before it in time). Each log is measured on its
    /// own `# ballbar_calibrated_mm`; with a plan on several bars each log must be one of its
    /// bars, and a measurement further than options.rangeMm from its pose's bar is refused.
    QStringList laterBallbarLogs;
    QString program;   ///< P.nc: planned poses from its capture blocks "(pose k)" (optional)
    QString poses;     ///< poses.csv (machine-io §2) instead (optional)
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500);
    solver::AssemblyOptions options;
    /// options.rangeMm is only the default: the program's header `range_mm` (what `program`
    /// wrote) takes its place when the program has one (an explicit --range-mm: false).
    bool rangeFromProgram = false;
    int minimumMeasurements = solver::kMinimumAssembledMeasurements;
    /// Called for every row as it is read (the window's display of the streams): each machine
    /// sample, and each ball-bar sample of the last pass (ball-bar clock). Optional.
    std::function<void(const model::MachineSample&)> onMachineSample;
    std::function<void(const model::BallbarSample&)> onBallbarSample;
};

/// Why a run cannot be assembled: a file refused (exit 2, with file:line:column) or the
/// assembly itself (exit 1: no dwell, offset not found, too few measurements).
struct RecordingAssemblyError {
    QString message;
    bool badInput = true;
};

struct RecordingAssemblyOutcome {
    solver::AssemblyResult result; ///< the session in result.session (notes and clock offset set)
    std::vector<solver::Dwell> dwells;
    std::vector<solver::SteadyRun> ballbarRuns; ///< when the offset was estimated
    solver::ClockOffsetEstimate estimate;       ///< when the offset was estimated
    qint64 machineRows = 0, ballbarRows = 0;
    std::size_t peakBufferedSamples = 0;        ///< the most machine samples held at once
    /// Dwells averaged only over their programmed dwell, [start + settle, start + G04 P] (the
    /// program gave each matched pose its G04); 0: every dwell over its whole length.
    int programmedWindows = 0;
    double rangeMm = 0;                         ///< the range used (options.rangeMm or the program's)
};

/// `progress(fraction)` is called now and then (0..1) from the calling thread; `cancel` is
/// looked at as often.
std::expected<RecordingAssemblyOutcome, RecordingAssemblyError> assembleRecordings(
    const RecordingAssemblyParams& params, const std::function<void(double)>& progress = {},
    const std::atomic_bool* cancel = nullptr);

/// The planned poses of a measurement program: the motion block before each capture "(pose k)";
/// on several bars each pose's bar from the M00 stops before it ("attach the L mm bar",
/// "change to the L mm bar"; "remove the L mm bar" leaves none until the next), and each pose's
/// programmed dwell (the G04 P after its motion block). `header`: the program's header.
std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromProgram(const QString& path,
                                                                                                storage::AxisProgramHeader* header = nullptr);
/// The SHA-256 (hex) of a run's recordings as a session assembled from them records it
/// (storage::SessionSource::Kind::Machine, the session's `recordings_sha256` note): the machine
/// log's bytes followed by each ball-bar log's, in program order, as one stream (read in blocks).
/// Empty when a file cannot be read.
QString recordingsSha256(const QString& machineLog, const QStringList& ballbarLogs);

/// The planned poses of a pose sheet (machine-io §2 columns, and the optional last `bar_mm`).
std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromSheet(const QString& path);

} // namespace hc::core
