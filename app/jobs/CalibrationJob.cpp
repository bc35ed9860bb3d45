#include "app/jobs/CalibrationJob.h"

#include <QPointer>
#include <QtConcurrent>

#include <exception>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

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
    // Signals are emitted from the worker thread; Qt queues them to this object's thread.
    params.options.progress = [this](const solver::IterationProgress& p) { emit progress(p.stage, p.iteration, p.cost); };
    m_future = QtConcurrent::run([this, params = std::move(params)]() {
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
        QMetaObject::invokeMethod(this, [this, summary = std::move(summary), error]() {
            m_running = false;
            // A result that arrives after the user pressed Cancel is discarded: what the user
            // asked for last wins, even if the solver had just finished.
            if (!error.isEmpty())
                emit failed(error);
            else if (summary.cancelled || m_cancel->load())
                emit cancelled();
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

} // namespace hc::app
