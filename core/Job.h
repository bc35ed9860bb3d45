#pragma once

// One job mechanism for every piece of work that must not run on the UI thread (solving,
// simulating, importing, storing, loading): a function run by QtConcurrent on a QPromise, watched
// by a QFutureWatcher that lives in the job's thread. Progress, the result or the reason, and
// cancellation are delivered there, so a receiver in the UI thread needs no locking.
//
// The work never sees the job object, only a JobContext (progress, cancel flag) and what it
// captured by value; so deleting a job never waits for its worker: the worker finishes on its
// own (it should look at the cancel flag) and its outcome is dropped. The global thread pool
// waits for it when the application quits (Qt Creator's Async<T> with FutureSynchronizer).

#include "core/Tr.h"

#include <QFuture>
#include <QFutureWatcher>
#include <QObject>
#include <QPromise>
#include <QString>
#include <QtConcurrent>

#include <atomic>
#include <expected>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

namespace hc::core {

/// What a use case returns: a value or a one-line reason a user can act on.
template <typename T>
using Result = std::expected<T, QString>;

/// Default progress of a job: `done` of `total` steps (total 0: unknown) and what is being done.
struct JobProgress {
    int done = 0;
    int total = 0;
    QString text;
};

namespace detail {
/// Shared by a job and its worker; outlives whichever ends first.
template <typename P>
struct JobState {
    std::atomic_bool cancel{false};
    std::mutex mutex;
    P latest{};
    int reports = 0; ///< guarded by mutex; the promise's progress value (strictly increasing)
};
} // namespace detail

/// The worker's view of its job: report progress (from any thread) and look at the cancel flag.
template <typename P>
class JobContext final {
public:
    JobContext(std::function<void(int)> setProgressValue, std::shared_ptr<detail::JobState<P>> state)
        : m_setProgressValue(std::move(setProgressValue)), m_state(std::move(state))
    {
    }

    bool isCanceled() const { return m_state->cancel.load(); }
    /// For solvers that poll a flag themselves (IdentificationOptions::cancel, MonteCarloOptions::cancel).
    const std::atomic_bool* cancelFlag() const { return &m_state->cancel; }

    /// The latest progress wins; the watcher is told at most 25 times a second (QFutureInterface's
    /// own throttle), so a fast solver cannot flood the receiver's event queue.
    void report(const P& progress)
    {
        int value = 0;
        {
            const std::lock_guard lock(m_state->mutex);
            m_state->latest = progress;
            value = ++m_state->reports;
        }
        m_setProgressValue(value);
    }

private:
    std::function<void(int)> m_setProgressValue; ///< the promise's (thread-safe)
    std::shared_ptr<detail::JobState<P>> m_state;
};

/// The signals and life cycle shared by every Job<T, P>.
class JobBase : public QObject {
    Q_OBJECT
public:
    enum class Outcome { None, Succeeded, Failed, Canceled };
    /// What a cancel request means for a result the work still returned.
    enum class CancelPolicy {
        DiscardResult, ///< computations: canceled() wins, even if the work had just finished
        KeepCommitted, ///< writes: work that returned a value had committed it, so succeeded() says so
    };

    ~JobBase() override;

    /// Run the work on the global thread pool. A job runs once; start() on a started job does nothing.
    void start();
    bool isRunning() const { return m_running; }
    bool isCancelRequested() const;
    Outcome outcome() const { return m_outcome; }
    /// The reason after failed().
    const QString& errorMessage() const { return m_error; }
    /// Block until the worker has returned (tests; the outcome still arrives as a signal).
    void waitForWorker();

public slots:
    /// Ask the worker to stop. The job reports canceled() once the worker has returned -- for a
    /// computation even if the work had just finished (what the user asked for last wins); for
    /// a write (CancelPolicy::KeepCommitted) only if the work stopped before committing.
    void cancel();

signals:
    void progressChanged();
    void succeeded();
    void failed(const QString& message);
    void canceled();
    /// After succeeded(), failed() or canceled().
    void finished();

protected:
    JobBase(CancelPolicy policy, QObject* parent);
    /// Start the worker; returns its future (Job<T, P> knows the types).
    virtual QFuture<void> launch() = 0;
    virtual std::atomic_bool& cancelFlag() const = 0;
    /// Called in the job's thread when the worker has returned: the outcome the work chose.
    void deliver(Outcome workOutcome, const QString& error);

private:
    QFuture<void> m_future;
    CancelPolicy m_policy;
    bool m_started = false;
    bool m_running = false;
    Outcome m_outcome = Outcome::None;
    QString m_error;
};

/// A job that computes a T, reporting progress of type P.
template <typename T, typename P = JobProgress>
class Job final : public JobBase {
public:
    using Work = std::function<Result<T>(JobContext<P>&)>;

    explicit Job(Work work, QObject* parent = nullptr) : Job(std::move(work), CancelPolicy::DiscardResult, parent) {}
    Job(Work work, CancelPolicy policy, QObject* parent = nullptr)
        : JobBase(policy, parent), m_work(std::move(work)), m_state(std::make_shared<detail::JobState<P>>())
    {
        // Value 0 is the watcher's own start notice, not a report of the work.
        connect(&m_watcher, &QFutureWatcherBase::progressValueChanged, this, [this](int value) {
            if (value > 0)
                emit progressChanged();
        });
        connect(&m_watcher, &QFutureWatcherBase::finished, this, [this]() { onWorkerReturned(); });
    }
    ~Job() override
    {
        // Never wait: the worker holds its own share of the state and of what it captured.
        m_state->cancel.store(true);
        m_watcher.disconnect(this);
    }

    /// What the work returned (also after canceled(), when the work still returned a value).
    const std::optional<T>& result() const { return m_result; }
    /// The latest progress the worker reported.
    P progress() const
    {
        const std::lock_guard lock(m_state->mutex);
        return m_state->latest;
    }

protected:
    QFuture<void> launch() override
    {
        QFuture<Result<T>> future = QtConcurrent::run([work = m_work, state = m_state](QPromise<Result<T>>& promise) {
            JobContext<P> context([&promise](int value) { promise.setProgressValue(value); }, state);
            try {
                promise.addResult(work(context));
            } catch (const std::exception& e) {
                promise.addResult(Result<T>(std::unexpected(Tr::tr("the work stopped unexpectedly: %1").arg(QString::fromLocal8Bit(e.what())))));
            } catch (...) {
                promise.addResult(Result<T>(std::unexpected(Tr::tr("the work stopped unexpectedly"))));
            }
        });
        m_watcher.setFuture(future);
        return QFuture<void>(future);
    }
    std::atomic_bool& cancelFlag() const override { return m_state->cancel; }

private:
    void onWorkerReturned()
    {
        QFuture<Result<T>> future = m_watcher.future();
        if (future.resultCount() == 0) {
            deliver(Outcome::Failed, Tr::tr("the work returned nothing"));
            return;
        }
        Result<T> r = future.takeResult();
        if (r) {
            m_result = std::move(*r);
            deliver(Outcome::Succeeded, {});
        } else {
            deliver(Outcome::Failed, r.error());
        }
    }

    Work m_work;
    std::shared_ptr<detail::JobState<P>> m_state;
    QFutureWatcher<Result<T>> m_watcher;
    std::optional<T> m_result;
};

} // namespace hc::core
