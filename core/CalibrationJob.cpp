#include "core/CalibrationJob.h"

#include <QPointer>
#include <QtConcurrent>

#include <exception>
#include <mutex>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

/// The latest iteration reported by the worker, waiting for the job's thread. Only one
/// delivery is queued at a time, so a fast solver cannot flood the UI's event queue.
struct CalibrationJob::ProgressMailbox {
    std::mutex mutex;
    solver::IterationProgress latest;
    bool queued = false;
};

CalibrationJob::CalibrationJob(CalibrationJobParams params, QObject* parent) : QObject(parent), m_params(std::move(params)) {}

CalibrationJob::~CalibrationJob()
{
    requestCancel();
    wait();
}

void CalibrationJob::start()
{
    if (m_running)
        return;
    m_running = true;
    m_cancel->store(false);
    CalibrationJobParams params = m_params;
    params.options.cancel = m_cancel.get();
    m_progress = std::make_shared<ProgressMailbox>();
    auto chained = std::move(params.options.progress);
    params.options.progress = [this, mailbox = m_progress, chained = std::move(chained)](const solver::IterationProgress& p) {
        bool queue = false;
        {
            const std::lock_guard lock(mailbox->mutex);
            mailbox->latest = p;
            queue = !std::exchange(mailbox->queued, true);
        }
        // Emitted on the job's thread; the destructor waits for the worker, so `this` is alive
        // here, and Qt drops the queued call if the job is deleted before it runs.
        if (queue) {
            QMetaObject::invokeMethod(this, [this, mailbox]() {
                solver::IterationProgress latest;
                {
                    const std::lock_guard lock(mailbox->mutex);
                    latest = mailbox->latest;
                    mailbox->queued = false;
                }
                if (mailbox == m_progress)
                    emit progress(latest.stage, latest.iteration, latest.cost);
            }, Qt::QueuedConnection);
        }
        if (chained)
            chained(p);
    };
    m_future = QtConcurrent::run([this, cancel = m_cancel, params = std::move(params)]() {
        QString error;
        solver::CalibrationSummary summary;
        try {
            if (const std::string invalid = params.options.validate(); !invalid.empty())
                error = QString::fromStdString(invalid);
            else if (const std::string bad = solver::validateSession(params.session, params.options); !bad.empty())
                error = QString::fromStdString(bad);
            else
                summary = solver::calibrate(params.geometry, params.session, params.options);
        } catch (const std::exception& e) {
            error = tr("the solver stopped unexpectedly: %1").arg(QString::fromLocal8Bit(e.what()));
        }
        QMetaObject::invokeMethod(this, [this, summary = std::move(summary), error, cancelRequested = cancel->load()]() {
            m_running = false;
            // A result that arrives after the user pressed Cancel is discarded: what the user
            // asked for last wins, even if the solver had just finished.
            if (!error.isEmpty())
                emit failed(error);
            else if (summary.status == solver::CalibrationStatus::Cancelled || cancelRequested || m_cancel->load())
                emit cancelled(summary);
            else
                emit finished(summary);
        }, Qt::QueuedConnection);
    });
}

void CalibrationJob::wait()
{
    m_future.waitForFinished();
}

void CalibrationJob::requestCancel()
{
    m_cancel->store(true);
}

} // namespace hc::core
