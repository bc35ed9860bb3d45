#include "core/MonteCarloJob.h"

#include <QtConcurrent>

#include <exception>

namespace hc::core {

MonteCarloJob::MonteCarloJob(MonteCarloJobParams params, QObject* parent) : QObject(parent), m_params(std::move(params)) {}

MonteCarloJob::~MonteCarloJob()
{
    requestCancel();
    wait();
}

void MonteCarloJob::start()
{
    if (m_running)
        return;
    m_running = true;
    m_cancel->store(false);
    MonteCarloJobParams params = m_params;
    params.options.cancel = m_cancel.get();
    // Workers report every run, from several threads. Only increases are queued (the UI queue
    // stays short), and the job's own thread drops any that arrive out of order.
    m_lastReported->store(-1);
    m_lastDelivered = -1;
    params.options.progress = [this, last = m_lastReported](int done, int total) {
        int previous = last->load();
        while (done > previous && !last->compare_exchange_weak(previous, done)) {
        }
        if (done <= previous)
            return;
        QMetaObject::invokeMethod(this, [this, done, total]() {
            if (done > m_lastDelivered) {
                m_lastDelivered = done;
                emit progress(done, total);
            }
        }, Qt::QueuedConnection);
    };
    m_future = QtConcurrent::run([this, params = std::move(params)]() {
        QString error;
        solver::MonteCarloSummary summary;
        try {
            if (const std::string invalid = params.options.validate(); !invalid.empty())
                error = QString::fromStdString(invalid);
            else
                summary = solver::runMonteCarlo(params.geometry, params.options);
        } catch (const std::exception& e) {
            error = tr("the Monte Carlo study stopped unexpectedly: %1").arg(QString::fromLocal8Bit(e.what()));
        }
        QMetaObject::invokeMethod(this, [this, summary = std::move(summary), error]() {
            m_running = false;
            if (!error.isEmpty())
                emit failed(error);
            else
                emit finished(summary);
        }, Qt::QueuedConnection);
    });
}

void MonteCarloJob::wait() { m_future.waitForFinished(); }
void MonteCarloJob::requestCancel() { m_cancel->store(true); }

VerificationJob::VerificationJob(VerificationJobParams params, QObject* parent) : QObject(parent), m_params(std::move(params)) {}

VerificationJob::~VerificationJob() { wait(); }

void VerificationJob::start()
{
    if (m_running)
        return;
    m_running = true;
    m_future = QtConcurrent::run([this, params = m_params]() {
        QString error;
        VerificationResult result;
        try {
            auto before = solver::simulateCircle(params.truth, nullptr, params.circle);
            auto after = solver::simulateCircle(params.truth, &params.compensation, params.circle);
            if (!before)
                error = tr("circular test before compensation: %1").arg(QString::fromStdString(before.error().message));
            else if (!after)
                error = tr("circular test after compensation: %1").arg(QString::fromStdString(after.error().message));
            else
                result = {std::move(*before), std::move(*after)};
        } catch (const std::exception& e) {
            error = tr("the circular test stopped unexpectedly: %1").arg(QString::fromLocal8Bit(e.what()));
        }
        QMetaObject::invokeMethod(this, [this, result = std::move(result), error]() {
            m_running = false;
            if (!error.isEmpty())
                emit failed(error);
            else
                emit finished(result);
        }, Qt::QueuedConnection);
    });
}

void VerificationJob::wait() { m_future.waitForFinished(); }

} // namespace hc::core
