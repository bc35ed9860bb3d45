#pragma once

// "Measure on the machine" (issue 9, machine-io §2-§3) as jobs for the window: the plan's
// measurement program written with its pose sheet, and the machine's two recordings assembled
// into a session with a display envelope of both streams. The files are read and written on a
// worker; the window only shows what comes back.

#include "core/Job.h"
#include "core/RecordingAssembly.h"
#include "solver/MeasurementProgram.h"
#include "solver/Planning.h"
#include "solver/Prediction.h"
#include "storage/AxisProgramFile.h"
#include "storage/Records.h"

#include <QByteArray>
#include <QString>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hc::core {

/// The operator's pose sheet of a program (machine-io §2 columns), poses in run order.
QByteArray formatPoseSheet(const solver::MeasurementProgram& program, const Eigen::Vector3d& centre, double barLengthMm);

/// The `(key: value)` metadata of a measurement program's header (what `hybridcal program`
/// writes before its prediction).
std::vector<std::pair<std::string, std::string>> measurementProgramMetadata(const QString& profileName, const QString& planName,
                                                                           std::size_t poses, const Eigen::Vector3d& centre,
                                                                           double barLengthMm, double rangeMm, double tiltLimitDeg,
                                                                           const storage::ProgramSettings& settings);

/// The bar a program of `plan` starts on (its header's ballbar_nominal_mm): the shortest of the
/// plan's bars, or `radiusMm` for a plan that gives no lengths.
double programFirstBarMm(const solver::MeasurementPlan& plan, double radiusMm);

/// The header of a measurement program exactly as `hybridcal program` writes it: the metadata
/// above on the program's first bar, `bars_mm` (the bars used, ascending) when the plan kept runs
/// across several bars, and `predicted_G_after_p95_um` when the prediction is given.
storage::AxisProgramHeader measurementProgramHeader(const QString& profileName, const QString& planName,
                                                    const solver::MeasurementPlan& plan, std::size_t poses,
                                                    const Eigen::Vector3d& centre, double radiusMm, double rangeMm,
                                                    double tiltLimitDeg, const storage::ProgramSettings& settings,
                                                    std::optional<double> predictedP95Um);

struct ProgramExportParams {
    model::MachineGeometry geometry;
    solver::MeasurementPlan plan;
    QString planName;              ///< paper | optimal | task
    double tiltLimitDeg = 30.0;
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500);
    double barLengthMm = 150.0;    ///< the plan's radius; a plan on several bars starts on its shortest
    QString profileName;
    std::optional<double> predictedP95Um; ///< the plan page's prediction, written into the header
    /// Without the plan page's prediction (the export came first): predict it in the job on the
    /// plan's readings about `predictionCentre`, as `hybridcal program` does, and write it; a
    /// prediction that fails writes nothing. Not set: the header goes without the line.
    std::optional<solver::PredictionOptions> predictWhenMissing;
    Eigen::Vector3d predictionCentre = Eigen::Vector3d(0, 0, 1500);
    storage::ProgramSettings settings;
    double rangeMm = 0.5;          ///< the transit tolerance (machine-io §2 --range-mm)
    QString programPath;           ///< P.nc
    QString posesPath;             ///< the pose sheet (empty: none)
};

struct ProgramExportResult {
    QString programPath, posesPath;
    int poses = 0;
    int motionBlocks = 0;
    double runSeconds = 0;         ///< solver::MeasurementProgram::runSeconds (bar changes' rapids included, operator stops not)
    double pathMm = 0;
    int barChanges = 0;            ///< each one two operator stops (M00)
    QList<double> barsMm;          ///< the bars the program runs on, in run order (one: a single bar)
    std::optional<double> predictedP95Um; ///< what the header gives (the prediction passed in or made here)
    bool predictedHere = false;    ///< the prediction was made by the job (none was passed in)
};

/// Builds the program on the nominal model and writes it and the pose sheet together or not at
/// all (storage::writeFilesAtomically).
using ProgramExportJob = Job<ProgramExportResult, JobProgress>;
ProgramExportJob* makeProgramExportJob(ProgramExportParams params, QObject* parent = nullptr);

/// A stream reduced for display in bounded memory: the minimum and maximum of the values in each
/// of a fixed number of equal time bins. The bins start at the first sample; when a sample falls
/// beyond the last bin, neighbouring bins are merged pairwise (the bin width doubles), so any
/// length of recording fits.
class StreamEnvelope final {
public:
    StreamEnvelope() : StreamEnvelope(4096, 0.01) {}
    StreamEnvelope(int bins, double initialWidthSeconds);
    void add(double time, double value);
    /// Shift every time by `seconds` (a ball-bar envelope onto the machine's clock).
    void shift(double seconds) { m_start += seconds; }
    int bins() const { return static_cast<int>(m_min.size()); }
    bool empty() const { return m_count == 0; }
    long long count() const { return m_count; }
    double start() const { return m_start; }
    double binWidth() const { return m_width; }
    /// The bins used so far (the last one holding a sample + 1).
    int usedBins() const { return m_used; }
    bool hasBin(int i) const { return m_min[static_cast<std::size_t>(i)] <= m_max[static_cast<std::size_t>(i)]; }
    double minimum(int i) const { return m_min[static_cast<std::size_t>(i)]; }
    double maximum(int i) const { return m_max[static_cast<std::size_t>(i)]; }

private:
    std::vector<double> m_min, m_max; ///< min > max: an empty bin
    double m_start = 0, m_width;
    long long m_count = 0;
    int m_used = 0;
};

/// One dwell of the machine log as the window lists it.
struct DwellView {
    solver::Dwell dwell;
    std::optional<int> pose;     ///< the planned pose it matched
    int measurement = -1;        ///< its row in the assembled session (0-based), −1 when left out
    QString leftOutReason;       ///< why the assembly left it out (empty for a measurement)
};

struct RecordingLoadResult {
    RecordingAssemblyOutcome outcome;
    std::vector<DwellView> dwells;                                        ///< every dwell, in time order
    StreamEnvelope ballbar;                                               ///< deviation (µm), machine time; every log, one clock
    std::array<StreamEnvelope, model::kMachineReadingCount> machine;      ///< the readings, machine time
    QString machineLogName;
    QString ballbarLogName; ///< the ball-bar logs' file names in program order, joined by " + "
};

/// assembleRecordings() on a worker with progress (0..1000 ‰) and Cancel; a cancelled or refused
/// load returns no session.
using RecordingLoadJob = Job<RecordingLoadResult, JobProgress>;
RecordingLoadJob* makeRecordingLoadJob(RecordingAssemblyParams params, QObject* parent = nullptr);

} // namespace hc::core
