#pragma once

#include "core/VerificationJob.h"
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "storage/Records.h"

#include <QList>
#include <QString>

#include <map>
#include <optional>

namespace hc::ui {

/// What the guided calibration has gathered so far; each page fills its part. The wizard owns
/// it and hands it to its pages.
struct CalibrationState {
    storage::MachineProfile profile;
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre (mm)
    double barLengthMm = 150.0;
    double accuracyUm = 0.5;
    std::optional<double> temperatureC;
    QString operatorName;
    solver::PlanOptions planOptions;
    std::optional<solver::MeasurementPlan> plan;
    /// The plan page's prediction of the plan (p95 of G after calibration, µm), once computed: the
    /// exported program's header carries it as `hybridcal program` writes it.
    std::optional<double> predictedP95Um;
    /// The plan page's "use the profile's bars" (optimal and task plans; planOptions.bars).
    bool useProfileBars = false;
    solver::IdentificationOptions identification;  ///< what the identify page solves with
    std::optional<model::MeasurementSession> session;
    storage::SessionSource source;
    /// The session was read from a file (an import, whatever its source kind: a session assembled
    /// from recordings is kind Machine): the file describes its set-up; the plan page had no part.
    bool sessionFromFile = false;
    QString rejectedRows;                 ///< why rows of an import were refused
    /// Session rows (1-based) excluded when the session was taken (the acquire page's dwells the
    /// operator excluded), with why; rows excluded on review without an entry here say so.
    std::map<int, QString> excludedReasons;
    std::optional<solver::CalibrationSummary> summary;
    std::optional<core::VerificationResult> verification;  ///< simulated sessions
    QList<storage::CircularTestRecord> measuredTests;      ///< traces imported on the verify page
                                                            ///< (first = before, last = after)
    qint64 savedSessionId = 0, savedCalibrationId = 0;
    /// The session came from the database (calibrating a stored session): the calibration is
    /// stored with it instead of a copy. 0: a new session.
    qint64 storedSessionId = 0;
    /// A stored calibration reopened in the wizard (CalibrationWizard::openStoredCalibration):
    /// its state when it was opened, and how many of `measuredTests` (the first) are its stored
    /// tests. The tests added after them on the verify page are its after-tests, linked to it when
    /// the page is left. Empty / 0: a new calibration.
    std::optional<storage::CalibrationState> reopenedState;
    int storedTestCount = 0;
    int resultsGeneration = 0;            ///< changes whenever the results are discarded

    /// Forget everything computed from what changed: each clears its stage and all after it.
    void clearPlan();
    void clearSession();
    void clearResults();
    /// A calibration exists that is not in the database yet.
    bool hasUnsavedCalibration() const { return summary.has_value() && savedCalibrationId == 0; }
    /// The bar length the session was measured with: the file's own when it gives one.
    double sessionBarLengthMm() const;
    /// The session as it is stored: set-up, planning (or "imported") and source.
    storage::SessionRecord sessionRecord() const;
};

} // namespace hc::ui
