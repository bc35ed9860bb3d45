#pragma once

#include "solver/Identification.h"

#include <QFuture>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace hc::app {

/// What a calibration job solves: the nominal geometry, the session and the solver options
/// (their `cancel` and `progress` members are set by the job).
struct CalibrationJobParams {
    model::MachineGeometry geometry;
    model::MeasurementSession session;
    solver::IdentificationOptions options;
};

/// Both identification stages on a worker thread (QtConcurrent). Progress, the result and
/// errors arrive as queued signals in the thread that owns the job; requestCancel() stops
/// the solver at its next iteration.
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
    void cancelled();
    void failed(const QString& message);

private:
    CalibrationJobParams m_params;
    std::shared_ptr<std::atomic_bool> m_cancel = std::make_shared<std::atomic_bool>(false);
    QFuture<void> m_future;
    bool m_running = false;
};

} // namespace hc::app
