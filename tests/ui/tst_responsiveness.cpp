// The UI thread stays free during long solver work (architecture.md): a timer probe measures
// the event-loop latency while a 1 000-run Monte Carlo runs in a MonteCarloJob (cancelling it:
// tests/core/tst_jobs).

#include "core/MonteCarloJob.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>

class TestResponsiveness final : public QObject {
    Q_OBJECT
private slots:
    void eventLoopLatencyDuringMonteCarlo()
    {
        hc::core::MonteCarloJobParams params;
        params.options.runs = 1000;
        params.options.threads = 2;
        params.options.seed = 7;
        params.options.circle.points = 72;
        std::unique_ptr<hc::core::MonteCarloJob> job(hc::core::makeMonteCarloJob(params));
        QSignalSpy finished(job.get(), &hc::core::JobBase::succeeded);
        QSignalSpy failed(job.get(), &hc::core::JobBase::failed);
        int progressEvents = 0;
        int lastDone = 0;
        connect(job.get(), &hc::core::JobBase::progressChanged, this, [&]() {
            const auto p = job->progress();
            ++progressEvents;
            QVERIFY(p.done > lastDone); // forwarded in order, never repeated
            QCOMPARE(p.total, 1000);
            lastDone = p.done;
        });

        // A 10 ms timer: the gap between two timeouts beyond 10 ms is the latency.
        QElapsedTimer clock;
        qint64 last = 0;
        qint64 worst = 0;
        int ticks = 0;
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        probe.setInterval(10);
        connect(&probe, &QTimer::timeout, this, [&]() {
            const qint64 now = clock.elapsed();
            worst = std::max(worst, now - last - 10);
            last = now;
            ++ticks;
        });
        clock.start();
        probe.start();
        job->start();
        QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty() || !failed.isEmpty(), 280000);
        probe.stop();
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
        const auto& summary = *job->result();
        QCOMPARE(summary.runs + summary.failures, 1000);
        QVERIFY(progressEvents > 0);
        QVERIFY(ticks > 5);
        std::fprintf(stderr, "event-loop latency during a 1000-run Monte Carlo: worst %lld ms over %d ticks (%.1f s)\n",
                     static_cast<long long>(worst), ticks, clock.elapsed() / 1000.0);
        QVERIFY2(worst < 100, qPrintable(QStringLiteral("worst event-loop latency %1 ms").arg(worst)));
    }
};

QTEST_MAIN(TestResponsiveness)
#include "tst_responsiveness.moc"
