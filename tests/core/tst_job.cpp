// core::Job<T, P>: results, reasons, progress and cancellation delivered in the receiver's thread;
// deleting a running job never waits for its worker.

#include "core/Job.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

using namespace Qt::Literals::StringLiterals;
using hc::core::Job;
using hc::core::JobBase;
using hc::core::JobContext;
using hc::core::JobProgress;
using hc::core::Result;

namespace {

/// Work that reports progress every millisecond until canceled or `steps` are done.
Result<int> countTo(JobContext<JobProgress>& context, int steps, std::atomic<Qt::HANDLE>* workerThread = nullptr)
{
    if (workerThread)
        workerThread->store(QThread::currentThreadId());
    for (int i = 1; i <= steps; ++i) {
        if (context.isCanceled())
            return i;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        context.report({i, steps, u"step"_s});
    }
    return steps;
}

} // namespace

class TestJob final : public QObject {
    Q_OBJECT
private slots:
    void resultArrivesInTheReceiversThread()
    {
        std::atomic<Qt::HANDLE> worker{nullptr};
        Job<int> job([&worker](JobContext<JobProgress>& c) { return countTo(c, 50, &worker); });
        Qt::HANDLE deliveredIn = nullptr;
        int progressSignals = 0;
        connect(&job, &JobBase::progressChanged, this, [&]() {
            ++progressSignals;
            QCOMPARE(job.progress().total, 50);
            QVERIFY(job.progress().done >= 1);
        });
        connect(&job, &JobBase::succeeded, this, [&]() { deliveredIn = QThread::currentThreadId(); });
        QSignalSpy finished(&job, &JobBase::finished);
        job.start();
        QVERIFY(job.isRunning());
        QVERIFY(finished.wait(5000));
        QCOMPARE(job.outcome(), JobBase::Outcome::Succeeded);
        QVERIFY(job.result().has_value());
        QCOMPARE(*job.result(), 50);
        QVERIFY(!job.isRunning());
        QCOMPARE(deliveredIn, QThread::currentThreadId());
        QVERIFY(worker.load() != nullptr);
        QVERIFY2(worker.load() != QThread::currentThreadId(), "the work must not run in the receiver's thread");
        QVERIFY2(progressSignals >= 1, "progress must reach the receiver");
        // Throttled: 50 reports over ≥ 50 ms reach the receiver far fewer than 50 times.
        QVERIFY2(progressSignals < 50, qPrintable(u"%1 progress signals for 50 reports"_s.arg(progressSignals)));
    }

    void failureCarriesTheReason()
    {
        Job<int> job([](JobContext<JobProgress>&) -> Result<int> { return std::unexpected(u"the file is empty"_s); });
        QSignalSpy failed(&job, &JobBase::failed);
        QSignalSpy succeeded(&job, &JobBase::succeeded);
        job.start();
        QVERIFY(failed.wait(5000));
        QCOMPARE(failed.first().first().toString(), u"the file is empty"_s);
        QCOMPARE(job.errorMessage(), u"the file is empty"_s);
        QCOMPARE(succeeded.size(), 0);
        QVERIFY(!job.result().has_value());
    }

    void exceptionBecomesAFailure()
    {
        Job<int> job([](JobContext<JobProgress>&) -> Result<int> { throw std::runtime_error("out of memory"); });
        QSignalSpy failed(&job, &JobBase::failed);
        job.start();
        QVERIFY(failed.wait(5000));
        QVERIFY(failed.first().first().toString().contains(u"out of memory"_s));
    }

    void cancelWithin100ms()
    {
        Job<int> job([](JobContext<JobProgress>& c) { return countTo(c, 100000); });
        QSignalSpy canceled(&job, &JobBase::canceled);
        QSignalSpy succeeded(&job, &JobBase::succeeded);
        job.start();
        QTest::qWait(20);
        QElapsedTimer timer;
        timer.start();
        job.cancel();
        QVERIFY(canceled.wait(1000));
        QVERIFY2(timer.elapsed() < 100, qPrintable(u"canceled after %1 ms"_s.arg(timer.elapsed())));
        QCOMPARE(succeeded.size(), 0);
        QCOMPARE(job.outcome(), JobBase::Outcome::Canceled);
        // What the work returned when it stopped is still there.
        QVERIFY(job.result().has_value());
        QVERIFY(*job.result() < 100000);
    }

    void cancelAfterTheWorkFinishedStillWins()
    {
        std::atomic_bool release{false};
        Job<int> job([&release](JobContext<JobProgress>&) -> Result<int> {
            while (!release.load())
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            return 7; // ignores the cancel flag
        });
        QSignalSpy canceled(&job, &JobBase::canceled);
        QSignalSpy succeeded(&job, &JobBase::succeeded);
        job.start();
        job.cancel();
        release.store(true);
        QVERIFY(canceled.wait(5000));
        QCOMPARE(succeeded.size(), 0);
    }

    void committedWriteSurvivesALateCancel()
    {
        // A write that had committed when the cancel came is reported as done, not as canceled;
        // one that saw the request before committing is canceled.
        for (const bool committedBeforeCancel : {true, false}) {
            std::atomic_bool release{false};
            Job<int> job([&release, committedBeforeCancel](JobContext<JobProgress>& c) -> Result<int> {
                while (!release.load())
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                if (!committedBeforeCancel && c.isCanceled())
                    return std::unexpected(u"canceled before the transaction"_s);
                return 11;
            }, JobBase::CancelPolicy::KeepCommitted);
            QSignalSpy canceled(&job, &JobBase::canceled);
            QSignalSpy succeeded(&job, &JobBase::succeeded);
            QSignalSpy failed(&job, &JobBase::failed);
            job.start();
            job.cancel();
            release.store(true);
            QTRY_COMPARE_WITH_TIMEOUT(canceled.size() + succeeded.size() + failed.size(), 1, 5000);
            QCOMPARE(succeeded.size(), committedBeforeCancel ? 1 : 0);
            QCOMPARE(canceled.size(), committedBeforeCancel ? 0 : 1);
            QCOMPARE(failed.size(), 0);
        }
    }

    void deletingARunningJobDoesNotWait()
    {
        auto stop = std::make_shared<std::atomic_bool>(false);
        auto returned = std::make_shared<std::atomic_bool>(false);
        auto* job = new Job<int>([stop, returned](JobContext<JobProgress>& c) -> Result<int> {
            // Keeps running for a while after cancel: the destructor must not wait for it.
            while (!c.isCanceled())
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            returned->store(true);
            return 1;
        });
        int outcomes = 0;
        connect(job, &JobBase::finished, this, [&outcomes]() { ++outcomes; });
        job->start();
        QTest::qWait(10);
        QElapsedTimer timer;
        timer.start();
        delete job;
        QVERIFY2(timer.elapsed() < 100, qPrintable(u"the destructor blocked for %1 ms"_s.arg(timer.elapsed())));
        QVERIFY(!returned->load());
        QTRY_VERIFY_WITH_TIMEOUT(returned->load(), 5000);
        QTest::qWait(20);
        QCOMPARE(outcomes, 0); // nothing delivered to a deleted job's receivers
    }

    void typedProgressFromSeveralThreads()
    {
        struct Step {
            int stage = 0;
            double cost = 0;
        };
        Job<int, Step> job([](JobContext<Step>& c) -> Result<int> {
            std::vector<std::thread> threads;
            for (int t = 0; t < 4; ++t)
                threads.emplace_back([&c, t]() {
                    for (int i = 0; i < 200; ++i)
                        c.report({t + 1, double(i)});
                });
            for (auto& t : threads)
                t.join();
            return 4;
        });
        QSignalSpy finished(&job, &JobBase::finished);
        job.start();
        QVERIFY(finished.wait(5000));
        const Step last = job.progress();
        QVERIFY(last.stage >= 1 && last.stage <= 4);
        QCOMPARE(last.cost, 199.0); // each thread's last report is 199; the last one of all wins
    }

    void startsOnce()
    {
        std::atomic_int runs{0};
        Job<int> job([&runs](JobContext<JobProgress>&) -> Result<int> { return ++runs; });
        QSignalSpy finished(&job, &JobBase::finished);
        job.start();
        job.start();
        QVERIFY(finished.wait(5000));
        job.start();
        QTest::qWait(20);
        QCOMPARE(runs.load(), 1);
        QCOMPARE(finished.size(), 1);
    }
};

QTEST_GUILESS_MAIN(TestJob)
#include "tst_job.moc"
