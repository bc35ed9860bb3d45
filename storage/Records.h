#pragma once

// Value structs of what the workstation stores (issue: workstation data). Repositories take and
// return these; the UI's table models list them.

#include "model/CircularTrace.h"
#include "model/ErrorParameters.h"
#include "model/Geometry.h"
#include "model/AxisProgram.h"
#include "model/Measurement.h"
#include "model/Tolerances.h"
#include "storage/CalibrationLifecycle.h"

#include <QByteArray>
#include <QDateTime>
#include <QList>
#include <QPair>
#include <QString>

#include <optional>

namespace hc::storage {

struct BallbarInstrument {
    QString model = QStringLiteral("Renishaw QC10");
    double accuracyUm = 0.5;
    QList<double> nominalLengthsMm{100.0, 150.0, 300.0};
    bool operator==(const BallbarInstrument&) const = default;
};

/// How the machine's controller runs a measurement program (machine-io §1–§2): the addresses of
/// its five axes, the M code that makes the ball-bar record a pose, the dwell at each pose and
/// the tool-tip feed of the transits.
struct ProgramSettings {
    QString axisLetters = QStringLiteral("UVWAB"); ///< d1 d2 d3 θ4 θ5
    QString captureCode = QStringLiteral("M100");
    double dwellSeconds = 2.0;
    double feedMmPerMin = 1000.0;
    bool operator==(const ProgramSettings&) const = default;

    /// Empty when usable (five distinct letters, see model::AxisLetters; an M capture code; dwell
    /// in [0, 3600] s; feed in (0, 100000] mm/min); otherwise why not.
    QString problem() const;
    /// The letters as the program writer takes them (only meaningful when problem() is empty).
    model::AxisLetters letters() const;
};

/// The actuator screw pitch `diagnose` assumes without a profile's (diagnostics.md §2).
inline constexpr double kDefaultScrewPitchMm = 10.0;
/// The largest pitch a profile, a file or `--pitch-mm` takes (mm).
inline constexpr double kMaxScrewPitchMm = 1000.0;

struct MachineProfile {
    qint64 id = 0;                 ///< 0 = not stored yet
    QString name;                  ///< unique
    model::MachineGeometry geometry;
    BallbarInstrument ballbar;
    ProgramSettings program;
    model::Tolerances tolerances;  ///< acceptance limits of the circular test; empty = no verdict
    /// P of the cyclic screw error (diagnostics.md §2): the pitch of the actuators' screws (mm).
    double screwPitchMm = kDefaultScrewPitchMm;
    QString notes;
    QDateTime created, updated;    ///< UTC
};

/// Where a session's measurements came from.
struct SessionSource {
    /// Machine: assembled from the machine's recordings (machine-io §3: `hybridcal assemble`, the
    /// window's "Measure on the machine"); stored as source_kind 'machine'.
    enum class Kind { Imported, Simulated, Machine };
    Kind kind = Kind::Imported;
    /// imported: the file's name; machine: "<machine log> + <ball-bar log>[ + <ball-bar log>…]"
    QString fileName;
    /// imported: checksum of the file's bytes (hex); machine: the SHA-256 of the recordings, the
    /// machine log's bytes followed by each ball-bar log's in program order, as one stream (the
    /// `recordings_sha256` note of the assembled session; core::recordingsSha256)
    QString sha256;
    quint64 seed = 0;              ///< simulated
    std::optional<model::ErrorParameters> truth; ///< simulated: the prototype's true errors
};

struct PlanningSettings {
    QString plan = QStringLiteral("paper"); ///< paper | optimal | imported
    int points = 32;
    double radiusMm = 150.0;
    double tiltLimitDeg = 30.0;
    /// A plan across several bars (issue 9): the bars its poses use, ascending (schema 11,
    /// sessions.plan_bars_mm); empty: the plan lies on radiusMm alone.
    QList<double> barsMm;
};

struct MeasurementRow {
    model::Measurement measurement;
    bool excluded = false;
    QString excludedReason;
};

struct SessionRecord {
    qint64 id = 0;
    qint64 profileId = 0;
    QString profileName;           ///< filled on read
    QDateTime created;             ///< UTC
    QString operatorName;
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre c̄ (mm)
    double barLengthMm = 150.0;    ///< nominal bar length; 0 = not recorded (file without ballbar_nominal_mm)
    std::optional<double> temperatureC;
    PlanningSettings planning;
    SessionSource source;
    QList<MeasurementRow> rows;
    QList<QPair<QString, QString>> notes;
    std::optional<double> clockOffsetSeconds; ///< assembled from recordings (machine-io §3)
};

/// One line of the session list.
struct SessionSummary {
    qint64 id = 0;
    QString profileName;
    QDateTime created;
    QString operatorName;
    QString source;                ///< "imported: file.csv", "simulated: seed 7" or "machine: m.csv + b.csv"
    int measurements = 0;
    std::optional<qint64> latestCalibrationId;
    std::optional<QDateTime> latestCalibrationAt;
};

/// A calibration result stored with its session. `reportJson` is the full `calibrate` report
/// (conventions §5: both stages' singular values, unidentifiable combinations, residuals per
/// measurement, solver summary); the estimates are also kept as values for querying.
struct CalibrationRecord {
    qint64 id = 0;
    qint64 sessionId = 0;
    QDateTime created;
    QString softwareVersion;
    model::ErrorParameters estimate;
    model::ErrorParameters sigma;
    int stage1Rank = 0;
    int stage2Rank = 0;
    double stage1ResidualRmsUm = 0;
    double stage2ResidualRmsUm = 0;
    QByteArray reportJson;
    /// Where the calibration stands (schema 9). add() stores every new calibration as
    /// Identified; CalibrationRepository::apply() and the after-tests move it on.
    CalibrationState state = CalibrationState::Identified;
    QString stateReason;           ///< why it was rejected; empty otherwise
    QDateTime stateChanged;        ///< UTC; when the state last changed (invalid: never since it was stored)
};

/// ISO 230-4 figures stored with a test (µm).
struct CircularFigures {
    double G_um = 0, G_bidirectional_um = 0, minimumZoneG_um = 0;
    double F_max_um = 0, F_min_um = 0;
    double centreOffsetXUm = 0, centreOffsetYUm = 0;
    double hysteresis_um = 0;
};

struct CircularTestRecord {
    qint64 id = 0;
    qint64 profileId = 0;
    std::optional<qint64> calibrationId; ///< the calibration it verifies ("after"), if any
    QString label;                 ///< "before", "after", or the imported file's name
    QDateTime created;
    QString mode;                  ///< "measured", "actuators", "central-leg"
    std::optional<double> temperatureC;
    QString instrument;
    model::CircularTrace trace;    ///< radius, plane, centre, feed, samples (≤ 200 000)
    CircularFigures figures;
    QString sourceFileName;        ///< imported: the trace file's name
    QString sha256;                ///< imported: checksum of the file's bytes (hex)
    int sampleCount = 0;           ///< filled on read (list() leaves `trace.samples` empty)
};

} // namespace hc::storage
