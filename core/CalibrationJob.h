#pragma once

#include "solver/Identification.h"

#include <QFuture>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace hc::core {

/// What a calibration job solves: the nominal geometry, the session and the solver options
/// (their `cancel` member is set by the job; a `progress` given here is still called, on the
/// worker thread, after the job's own progress signal has been queued).
struct CalibrationJobParams {
    model::MachineGeometry geometry;
    model::MeasurementSession session;
    solver::IdentificationOptions options;
};

/// Both identification stages on a worker thread (QtConcurrent). Progress, the result and
/// errors are emitted in the thread that owns the job (progress coalesced to the latest
/// iteration); requestCancel() stops the solver at its next iteration. cancelled() carries
/// what the solver returned (status Cancelled when it stopped on the request).
class CalibrationJob final : public QObject {
    Q_OBJECT
public:
    explicit CalibrationJob(CalibrationJobParams params, QObject* parent = nullptr);
    ~CalibrationJob() override;

    void start();
    bool isRunning() const { return m_running; }
    /// Block until the worker returns (tests, shutdown).
    void wait();

public slots:
    void requestCancel();

signals:
    void progress(int stage, int iteration, double costUm2);
    void finished(const hc::solver::CalibrationSummary& summary);
    void cancelled(const hc::solver::CalibrationSummary& summary);
    void failed(const QString& message);

private:
    CalibrationJobParams m_params;
    /// Shared with the worker, which keeps its own reference: the solver's cancel pointer stays
    /// valid for as long as the worker runs.
    std::shared_ptr<std::atomic_bool> m_cancel = std::make_shared<std::atomic_bool>(false);
    struct ProgressMailbox;
    std::shared_ptr<ProgressMailbox> m_progress;
    QFuture<void> m_future;
    bool m_running = false;
};

} // namespace hc::core
