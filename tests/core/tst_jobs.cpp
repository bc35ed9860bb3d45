// The application's jobs on core::Job: each gives what the layer below computes when called
// directly, refuses bad input with a reason, and cancels within 100 ms.

#include "tests/TestData.h"
#include "core/CalibrationJob.h"
#include "core/AcquireJob.h"
#include "core/ImportJob.h"
#include "core/LoadTestsJob.h"
#include "core/StoreCalibrationJob.h"
#include "core/MonteCarloJob.h"
#include "core/PlanJob.h"
#include "core/VerificationJob.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"

#include <QDateTime>
#include <QDeadlineTimer>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <atomic>

using namespace Qt::Literals::StringLiterals;
using hc::core::JobBase;

namespace {

hc::model::MeasurementSession paperSession()
{
    const auto session = hc::storage::readSessionFile(referencePath("session-paper-32.csv"));
    if (!session)
        qFatal("cannot read the reference session: %s", qPrintable(session.error().toString()));
    return *session;
}

/// Waits for `signal` and returns how long it took from `clock`'s start.
qint64 elapsedUntil(QSignalSpy& spy, const QElapsedTimer& clock, int timeoutMs = 5000)
{
    if (spy.isEmpty() && !spy.wait(timeoutMs))
        return -1;
    return clock.elapsed();
}

} // namespace

class TestJobs final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void calibrationGivesTheSolversResult()
    {
        const hc::model::MachineGeometry geometry;
        const auto session = paperSession();
        const auto direct = hc::solver::calibrate(geometry, session, {});
        std::unique_ptr<hc::core::CalibrationJob> job(hc::core::makeCalibrationJob({geometry, session, {}}));
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        int progressSignals = 0;
        connect(job.get(), &JobBase::progressChanged, this, [&]() {
            ++progressSignals;
            const auto p = job->progress();
            QVERIFY(p.latest() != nullptr);
            QVERIFY(p.latest()->stage == 1 || p.latest()->stage == 2);
        });
        job->start();
        QVERIFY(succeeded.wait(20000));
        QVERIFY(job->result().has_value());
        const auto& summary = *job->result();
        QCOMPARE(summary.stage1.rank, direct.stage1.rank);
        QCOMPARE(summary.stage2.rank, direct.stage2.rank);
        QCOMPARE(summary.stage1.residualRmsUm, direct.stage1.residualRmsUm);
        for (std::size_t i = 0; i < summary.stage1.estimate.size(); ++i)
            QCOMPARE(summary.stage1.estimate[i], direct.stage1.estimate[i]);
        QVERIFY(progressSignals >= 1);
        // Every iteration of both stages is in the progress, however few signals got through.
        const auto progress = job->progress();
        int stage1 = 0, stage2 = 0;
        for (const auto& it : progress.iterations)
            (it.stage == 1 ? stage1 : stage2)++;
        QVERIFY(stage1 >= summary.stage1.iterations);
        QVERIFY(stage2 >= 1);
    }

    void calibrationCancelsWithin100ms()
    {
        // The solve takes milliseconds: the worker waits at its first iteration until the cancel
        // has been requested, so the request arrives while the solver is running.
        std::atomic_bool cancelRequested = false;
        hc::core::CalibrationJobParams params{hc::model::MachineGeometry{}, paperSession(), {}};
        params.options.progress = [&cancelRequested](const hc::solver::IterationProgress&) {
            QDeadlineTimer deadline(10000);
            while (!cancelRequested.load() && !deadline.hasExpired())
                QThread::msleep(1);
        };
        std::unique_ptr<hc::core::CalibrationJob> job(hc::core::makeCalibrationJob(std::move(params)));
        QSignalSpy canceled(job.get(), &JobBase::canceled);
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        QElapsedTimer clock;
        connect(job.get(), &JobBase::progressChanged, this, [&]() {
            if (clock.isValid())
                return;
            clock.start();
            job->cancel();
            cancelRequested.store(true);
        });
        job->start();
        QTRY_VERIFY_WITH_TIMEOUT(clock.isValid(), 10000);
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
        QCOMPARE(succeeded.size(), 0);
        QVERIFY(job->result().has_value());
        QVERIFY2(job->result()->status == hc::solver::CalibrationStatus::Cancelled, "the solver must have stopped on the request, not run to the end");
    }

    void calibrationRefusesAnEmptySession()
    {
        hc::core::CalibrationJobParams params;
        params.session.centre = Eigen::Vector3d(0, 0, 1500);
        std::unique_ptr<hc::core::CalibrationJob> job(hc::core::makeCalibrationJob(params));
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        job->start();
        QVERIFY(succeeded.wait(5000));
        // The refusal comes back as data (for the window to word), with the CLI's English.
        QVERIFY(job->result().has_value());
        QVERIFY(job->result()->status == hc::solver::CalibrationStatus::InputRejected);
        QCOMPARE(job->result()->findings.size(), std::size_t(1));
        QVERIFY(job->result()->findings.front().kind == hc::solver::Finding::Kind::TooFewPoses);
        QCOMPARE(job->result()->message, std::string("0 measurements are too few: one ball-bar centre identifies 18 parameters, so at least 19 poses are needed"));
    }

    void monteCarloProgressInOrderAndCancelWithin100ms()
    {
        hc::core::MonteCarloJobParams params;
        params.options.runs = 100000;
        params.options.threads = 2;
        params.options.circle.points = 72;
        std::unique_ptr<hc::core::MonteCarloJob> job(hc::core::makeMonteCarloJob(params));
        QSignalSpy canceled(job.get(), &JobBase::canceled);
        int lastDone = 0;
        bool inOrder = true;
        QElapsedTimer clock;
        connect(job.get(), &JobBase::progressChanged, this, [&]() {
            const auto p = job->progress();
            inOrder = inOrder && p.done > lastDone && p.total == 100000;
            lastDone = p.done;
            if (p.done >= 20 && !clock.isValid()) {
                clock.start();
                job->cancel();
            }
        });
        job->start();
        QTRY_VERIFY_WITH_TIMEOUT(clock.isValid(), 60000);
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
        QVERIFY(inOrder);
        QVERIFY(job->result().has_value());
        QVERIFY(job->result()->cancelled);
        QVERIFY(job->result()->runs < 100000);
    }

    void planGivesTheSolversPlanAndCancels()
    {
        const hc::model::MachineGeometry geometry;
        hc::solver::PlanOptions options;
        options.kind = hc::solver::PlanKind::Optimal;
        const auto direct = hc::solver::planMeasurements(geometry, options);
        QVERIFY(direct.has_value());
        std::unique_ptr<hc::core::PlanJob> job(hc::core::makePlanJob({geometry, options}));
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        job->start();
        QVERIFY(succeeded.wait(60000));
        QCOMPARE(job->result()->poses.size(), direct->poses.size());
        QCOMPARE(job->result()->indices.O1, direct->indices.O1);

        // The optimal search with a large pool takes seconds; a cancel ends it within 100 ms.
        options.candidates = 20000;
        std::unique_ptr<hc::core::PlanJob> big(hc::core::makePlanJob({geometry, options}));
        QSignalSpy canceled(big.get(), &JobBase::canceled);
        big->start();
        QTest::qWait(50);
        QVERIFY(big->isRunning());
        QElapsedTimer clock;
        clock.start();
        big->cancel();
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
    }

    void verificationGivesTheSimulation()
    {
        const hc::model::Machine truth = paperTruth();
        const hc::model::Machine nominal{truth.geometry, {}};
        hc::solver::CircleOptions circle;
        circle.points = 90;
        const auto before = hc::solver::simulateCircle(truth, nullptr, circle);
        QVERIFY(before.has_value());
        std::unique_ptr<hc::core::VerificationJob> job(hc::core::makeVerificationJob({truth, nominal, circle}));
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        job->start();
        QVERIFY(succeeded.wait(20000));
        QCOMPARE(job->result()->before.analysis.G_um, before->analysis.G_um);
        // Compensating with the nominal model changes nothing.
        QCOMPARE(job->result()->after.analysis.G_um, before->analysis.G_um);
    }

    void verificationCancels()
    {
        const hc::model::Machine truth = paperTruth();
        hc::solver::CircleOptions circle;
        std::unique_ptr<hc::core::VerificationJob> job(hc::core::makeVerificationJob({truth, truth, circle}));
        QSignalSpy canceled(job.get(), &JobBase::canceled);
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        QElapsedTimer clock;
        clock.start();
        job->start();
        job->cancel();
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
        QCOMPARE(succeeded.size(), 0);
    }

    void importStoresSessionAndTrace()
    {
        const QString location = m_dir.filePath(u"import.sqlite"_s);
        const qint64 profile = firstProfile(location);
        QVERIFY(profile > 0);
        std::unique_ptr<hc::core::ImportJob> job(hc::core::makeImportJob(
            {hc::core::ImportJobParams::Kind::Session, location, referencePath("session-paper-32.csv"), profile}));
        QSignalSpy succeeded(job.get(), &JobBase::succeeded);
        job->start();
        QVERIFY(succeeded.wait(10000));
        QCOMPARE(job->result()->rows, 32);
        QCOMPARE(job->result()->fileName, u"session-paper-32.csv"_s);
        auto db = hc::storage::Database::open(location);
        QVERIFY(db.has_value());
        const auto stored = hc::storage::SessionRepository(*db).get(job->result()->id);
        QVERIFY(stored.has_value());
        QCOMPARE(stored->rows.size(), 32);
        QCOMPARE(stored->rows.front().measurement.length, paperSession().measurements.front().length);

        // A trace made by the circle simulation.
        const auto sim = hc::solver::simulateCircle(paperTruth(), nullptr, {});
        QVERIFY(sim.has_value());
        const QString tracePath = m_dir.filePath(u"trace.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(tracePath, sim->trace).has_value());
        std::unique_ptr<hc::core::ImportJob> traceJob(
            hc::core::makeImportJob({hc::core::ImportJobParams::Kind::Trace, location, tracePath, profile}));
        QSignalSpy traceDone(traceJob.get(), &JobBase::succeeded);
        traceJob->start();
        QVERIFY(traceDone.wait(10000));
        const auto test = hc::storage::CircularTestRepository(*db).get(traceJob->result()->id);
        QVERIFY(test.has_value());
        QCOMPARE(test->figures.G_um, sim->analysis.G_um);
    }

    void refusedOrCanceledImportStoresNothing()
    {
        const QString location = m_dir.filePath(u"refused.sqlite"_s);
        const qint64 profile = firstProfile(location);
        QVERIFY(profile > 0);
        const QString broken = m_dir.filePath(u"broken.csv"_s);
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("# centre_mm: 0,0,1500\ntheta1_deg,theta2_deg\n1,2\n");
        }
        std::unique_ptr<hc::core::ImportJob> refused(
            hc::core::makeImportJob({hc::core::ImportJobParams::Kind::Session, location, broken, profile}));
        QSignalSpy failed(refused.get(), &JobBase::failed);
        refused->start();
        QVERIFY(failed.wait(10000));
        QVERIFY2(failed.first().first().toString().contains(u"broken.csv"_s), qPrintable(failed.first().first().toString()));

        // Canceled before it started: it reads the file, sees the request and stores nothing.
        std::unique_ptr<hc::core::ImportJob> canceledJob(hc::core::makeImportJob(
            {hc::core::ImportJobParams::Kind::Session, location, referencePath("session-paper-32.csv"), profile}));
        QSignalSpy canceled(canceledJob.get(), &JobBase::canceled);
        canceledJob->cancel();
        QElapsedTimer clock;
        clock.start();
        canceledJob->start();
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));

        auto db = hc::storage::Database::open(location);
        QVERIFY(db.has_value());
        const auto sessions = hc::storage::SessionRepository(*db).list();
        QVERIFY(sessions.has_value());
        QCOMPARE(sessions->size(), 0);
    }

    void acquireReadsAndSimulatesAndCancels()
    {
        // Import: the session as the file reader gives it.
        hc::core::AcquireJobParams importing;
        importing.kind = hc::core::AcquireJobParams::Kind::Import;
        importing.path = referencePath("session-paper-32.csv");
        std::unique_ptr<hc::core::AcquireJob> read(hc::core::makeAcquireJob(importing));
        QSignalSpy readDone(read.get(), &JobBase::succeeded);
        read->start();
        QVERIFY(readDone.wait(10000));
        QCOMPARE(read->result()->session.measurements.size(), paperSession().measurements.size());
        QVERIFY(!read->result()->problem.has_value());
        QVERIFY(!read->result()->source.sha256.isEmpty());

        // Simulate: the same session the prototype gives for the same plan and seed.
        const hc::model::MachineGeometry geometry;
        const auto plan = hc::solver::planMeasurements(geometry, {});
        QVERIFY(plan.has_value());
        hc::core::AcquireJobParams simulate;
        simulate.kind = hc::core::AcquireJobParams::Kind::Simulate;
        simulate.geometry = geometry;
        simulate.poses = plan->poses;
        simulate.seed = 4;
        std::unique_ptr<hc::core::AcquireJob> sim(hc::core::makeAcquireJob(simulate));
        QSignalSpy simDone(sim.get(), &JobBase::succeeded);
        sim->start();
        QVERIFY(simDone.wait(10000));
        QCOMPARE(sim->result()->source.kind, hc::storage::SessionSource::Kind::Simulated);
        QCOMPARE(sim->result()->session.measurements.size(), plan->poses.size());
        QVERIFY(sim->result()->source.truth.has_value());

        // A missing file fails with its name; a canceled one is canceled within 100 ms.
        importing.path = m_dir.filePath(u"none.csv"_s);
        std::unique_ptr<hc::core::AcquireJob> missing(hc::core::makeAcquireJob(importing));
        QSignalSpy failed(missing.get(), &JobBase::failed);
        missing->start();
        QVERIFY(failed.wait(5000));
        QVERIFY(failed.first().first().toString().contains(u"none.csv"_s));
        std::unique_ptr<hc::core::AcquireJob> canceledJob(hc::core::makeAcquireJob(simulate));
        QSignalSpy canceled(canceledJob.get(), &JobBase::canceled);
        QElapsedTimer clock;
        clock.start();
        canceledJob->start();
        canceledJob->cancel();
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
    }

    void storeAndLoadTestsOnTheirOwnConnections()
    {
        const QString location = m_dir.filePath(u"store.sqlite"_s);
        const qint64 profile = firstProfile(location);
        QVERIFY(profile > 0);
        const auto session = paperSession();
        const auto summary = hc::solver::calibrate(hc::model::MachineGeometry{}, session, {});
        QVERIFY(summary.ok());
        const auto sim = hc::solver::simulateCircle(paperTruth(), nullptr, {});
        QVERIFY(sim.has_value());
        hc::storage::CircularTestRecord test;
        test.label = u"before"_s;
        test.created = QDateTime::currentDateTimeUtc();
        test.mode = u"actuators"_s;
        test.trace = sim->trace;
        hc::storage::SessionRecord record;
        record.profileId = profile;
        record.centre = session.centre;
        record.barLengthMm = 150;
        for (const auto& m : session.measurements)
            record.rows.append({m, false, {}});
        hc::core::StoreCalibrationJobParams params{location, profile, record, summary, QJsonObject{{u"k"_s, 1}}, {{test, false}}, {}, false};

        // Canceled before its transaction: nothing is stored.
        std::unique_ptr<hc::core::StoreCalibrationJob> canceledStore(hc::core::makeStoreCalibrationJob(params));
        QSignalSpy canceled(canceledStore.get(), &JobBase::canceled);
        canceledStore->cancel();
        QElapsedTimer clock;
        clock.start();
        canceledStore->start();
        const qint64 ms = elapsedUntil(canceled, clock);
        QVERIFY2(ms >= 0 && ms < 100, qPrintable(u"canceled after %1 ms"_s.arg(ms)));
        {
            auto db = hc::storage::Database::open(location);
            QVERIFY(db.has_value());
            QCOMPARE(hc::storage::SessionRepository(*db).list()->size(), 0);
        }

        std::unique_ptr<hc::core::StoreCalibrationJob> store(hc::core::makeStoreCalibrationJob(params));
        QSignalSpy stored(store.get(), &JobBase::succeeded);
        store->start();
        QVERIFY(stored.wait(10000));
        const auto ids = *store->result();
        QCOMPARE(ids.circularTestIds.size(), 1);

        // Loaded back with samples, on the loader's own connection.
        std::unique_ptr<hc::core::LoadTestsJob> load(hc::core::makeLoadTestsJob({location, ids.circularTestIds}));
        QSignalSpy loaded(load.get(), &JobBase::succeeded);
        load->start();
        QVERIFY(loaded.wait(10000));
        QCOMPARE(load->result()->tests.size(), 1);
        QCOMPARE(load->result()->tests.front().trace.samples.size(), sim->trace.samples.size());
        QVERIFY(!load->result()->calibrations.front().has_value()); // a "before" test verifies nothing

        std::unique_ptr<hc::core::LoadTestsJob> cancelLoad(hc::core::makeLoadTestsJob({location, ids.circularTestIds}));
        QSignalSpy loadCanceled(cancelLoad.get(), &JobBase::canceled);
        cancelLoad->cancel();
        clock.restart();
        cancelLoad->start();
        const qint64 loadMs = elapsedUntil(loadCanceled, clock);
        QVERIFY2(loadMs >= 0 && loadMs < 100, qPrintable(u"canceled after %1 ms"_s.arg(loadMs)));
    }

private:
    qint64 firstProfile(const QString& location)
    {
        auto db = hc::storage::Database::open(location);
        if (!db)
            return 0;
        const auto profiles = hc::storage::ProfileRepository(*db).list();
        return profiles && !profiles->isEmpty() ? profiles->first().id : 0;
    }

    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestJobs)
#include "tst_jobs.moc"
