#pragma once

#include "core/MonteCarloJob.h"
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "storage/Records.h"

#include <QWizard>

#include <functional>
#include <optional>

namespace hc::storage {
class Database;
}

namespace hc::ui {

class CircularReportViewer;

/// What the guided calibration has gathered so far; each page fills its part.
struct CalibrationState {
    storage::MachineProfile profile;
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre (mm)
    double barLengthMm = 150.0;
    double accuracyUm = 0.5;
    std::optional<double> temperatureC;
    QString operatorName;
    solver::PlanOptions planOptions;
    std::optional<solver::MeasurementPlan> plan;
    solver::IdentificationOptions identification;  ///< what the identify page solves with
    std::optional<model::MeasurementSession> session;
    storage::SessionSource source;
    QString rejectedRows;                 ///< why rows of an import were refused
    std::optional<solver::CalibrationSummary> summary;
    std::optional<core::VerificationResult> verification;  ///< simulated sessions
    QList<storage::CircularTestRecord> measuredTests;      ///< traces imported on the verify page
                                                            ///< (first = before, last = after)
    qint64 savedSessionId = 0, savedCalibrationId = 0;
    int resultsGeneration = 0;            ///< changes whenever the results are discarded

    /// Forget everything computed from what changed: each clears its stage and all after it.
    void clearPlan()
    {
        plan.reset();
        clearSession();
    }
    void clearSession()
    {
        session.reset();
        source = {};
        clearResults();
    }
    void clearResults()
    {
        summary.reset();
        verification.reset();
        measuredTests.clear();
        savedSessionId = savedCalibrationId = 0;
        ++resultsGeneration;
    }
    /// A calibration exists that is not in the database yet.
    bool hasUnsavedCalibration() const { return summary.has_value() && savedCalibrationId == 0; }
};

/// Plain sentence for one unidentifiable combination of parameters (review page).
QString explainCombination(const std::vector<solver::WeightedName>& combination);

/// The guided calibration (QWizard): set-up, plan, acquire, identify, review, verify, save.
class CalibrationWizard final : public QWizard {
    Q_OBJECT
public:
    enum PageId { SetupPage, PlanPage, AcquirePage, IdentifyPage, ReviewPage, VerifyPage, SavePage };

    CalibrationWizard(const QList<storage::MachineProfile>& profiles, storage::Database* db, QWidget* parent = nullptr);

    void selectProfile(qint64 id);
    CalibrationState& state() { return m_state; }
    const QList<storage::MachineProfile>& profiles() const { return m_profiles; }
    storage::Database* database() const { return m_db; }
    /// Asks before an unsaved calibration is thrown away (tests replace the message box).
    void setConfirmation(std::function<bool(const QString&)> confirm) { m_confirm = std::move(confirm); }

    /// Closing never blocks: a running solve is cancelled and its job deletes itself when the
    /// worker returns; an unsaved calibration is discarded only after the user confirms.
    void reject() override;

signals:
    void saved(qint64 sessionId, qint64 calibrationId);

private:
    QList<storage::MachineProfile> m_profiles;
    storage::Database* m_db = nullptr;
    CalibrationState m_state;
    std::function<bool(const QString&)> m_confirm;
};

} // namespace hc::ui
