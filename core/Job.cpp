#include "core/Job.h"

namespace hc::core {

JobBase::JobBase(CancelPolicy policy, QObject* parent) : QObject(parent), m_policy(policy) {}

JobBase::~JobBase() = default;

void JobBase::start()
{
    if (m_started)
        return;
    m_started = true;
    m_running = true;
    m_future = launch();
}

bool JobBase::isCancelRequested() const
{
    return cancelFlag().load();
}

void JobBase::cancel()
{
    cancelFlag().store(true);
}

void JobBase::waitForWorker()
{
    m_future.waitForFinished();
}

void JobBase::deliver(Outcome workOutcome, const QString& error)
{
    // The watcher may say "finished" twice (a future that finished before setFuture()).
    if (!m_running)
        return;
    m_running = false;
    const bool committed = m_policy == CancelPolicy::KeepCommitted && workOutcome == Outcome::Succeeded;
    m_outcome = isCancelRequested() && !committed ? Outcome::Canceled : workOutcome;
    switch (m_outcome) {
    case Outcome::Succeeded:
        emit succeeded();
        break;
    case Outcome::Failed:
        m_error = error;
        emit failed(error);
        break;
    case Outcome::Canceled:
    case Outcome::None:
        m_outcome = Outcome::Canceled;
        emit canceled();
        break;
    }
    emit finished();
}

} // namespace hc::core
