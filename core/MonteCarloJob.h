#pragma once

#include "solver/MonteCarlo.h"

#include <QFuture>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace hc::core {

struct MonteCarloJobParams {
    model::MachineGeometry geometry;
    solver::MonteCarloOptions options; ///< `cancel` and `progress` are set by the job
};

/// The Monte Carlo study on a worker thread (it spreads over `options.threads` itself).
class MonteCarloJob final : public QObject {
    Q_OBJECT
public:
    explicit MonteCarloJob(MonteCarloJobParams params, QObject* parent = nullptr);
    ~MonteCarloJob() override;

    void start();
    bool isRunning() const { return m_running; }
    void wait();

public slots:
    void requestCancel();

signals:
    void progress(int done, int total);
    void finished(const hc::solver::MonteCarloSummary& summary);
    void failed(const QString& message);

private:
    MonteCarloJobParams m_params;
    std::shared_ptr<std::atomic_bool> m_cancel = std::make_shared<std::atomic_bool>(false);
    std::shared_ptr<std::atomic_int> m_lastReported = std::make_shared<std::atomic_int>(-1);
    int m_lastDelivered = -1; ///< job thread only
    QFuture<void> m_future;
    bool m_running = false;
};

/// Circular tests before and after compensation on a virtual prototype (wizard "Verify").
struct VerificationJobParams {
    model::Machine truth;
    model::Machine compensation;
    solver::CircleOptions circle;
};

struct VerificationResult {
    solver::CircleSimulation before;
    solver::CircleSimulation after;
};

class VerificationJob final : public QObject {
    Q_OBJECT
public:
    explicit VerificationJob(VerificationJobParams params, QObject* parent = nullptr);
    ~VerificationJob() override;
    void start();
    bool isRunning() const { return m_running; }
    void wait();

signals:
    void finished(const hc::core::VerificationResult& result);
    void failed(const QString& message);

private:
    VerificationJobParams m_params;
    QFuture<void> m_future;
    bool m_running = false;
};

} // namespace hc::core
