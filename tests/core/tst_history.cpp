// The history job's reading (issue 12): a profile's sessions, calibrations and circular tests in
// date order, another profile's records left out, and each stored trace diagnosed.

#include "tests/storage/StorageTestSupport.h"
#include "core/CalibrationStore.h"
#include "core/ComparisonJob.h"
#include "core/HistoryJob.h"
#include "core/TraceImport.h"
#include "solver/CircularTest.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/ProfileRepository.h"

#include <QSignalSpy>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using namespace hc;

namespace {

storage::SessionRecord sessionRecord(const model::MachineGeometry& geometry, std::uint64_t seed)
{
    storage::SessionRecord record;
    record.source.kind = storage::SessionSource::Kind::Simulated;
    record.source.seed = seed;
    record.source.truth = solver::paperErrors(3);
    auto plan = solver::planMeasurements(geometry, {});
    if (!plan)
        qFatal("no plan: %s", plan.error().message.c_str());
    solver::SimulationOptions sim;
    sim.seed = seed;
    auto session = solver::simulateSession({geometry, *record.source.truth}, record.centre, plan->poses, sim);
    if (!session)
        qFatal("no session: %s", session.error().message.c_str());
    for (const auto& m : session->measurements)
        record.rows.append({m, false, {}});
    return record;
}

solver::CalibrationSummary summary(double rank1Residual)
{
    solver::CalibrationSummary s;
    s.status = solver::CalibrationStatus::Ok;
    s.estimate = solver::paperErrors(3);
    s.stage1.rank = 18;
    s.stage2.rank = 20;
    s.stage1.residualRmsUm = rank1Residual;
    return s;
}

/// A test of the prototype with backlash `backlashD2` µm on actuator d2.
storage::CircularTestRecord circularTest(const model::MachineGeometry& g, double backlashD2, const QString& label, const QDateTime& when)
{
    solver::CircleOptions circle;
    circle.axisErrors.backlash[1] = backlashD2;
    auto sim = solver::simulateCircle({g, solver::paperErrors(3)}, nullptr, circle);
    if (!sim)
        qFatal("no circle: %s", sim.error().message.c_str());
    storage::CircularTestRecord t;
    t.label = label;
    t.created = when;
    t.mode = u"actuators"_s;
    t.trace = sim->trace;
    t.figures = core::circularFigures(sim->analysis);
    return t;
}

} // namespace

class TestHistoryJob final : public QObject {
    Q_OBJECT
private slots:
    void readsOneProfileInDateOrder_data() { test::addBackendRows(); }
    void readsOneProfileInDateOrder()
    {
        HC_SCRATCH_DATABASE(scratch);
        HC_OPEN(db, scratch.location());
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile profile = profiles->first();
        const auto other = storage::ProfileRepository(db).duplicate(profile.id, u"Other machine"_s);
        QVERIFY(other);
        const model::MachineGeometry& g = profile.geometry;
        const QDateTime t0 = QDateTime::currentDateTimeUtc().addDays(-3);

        // Stored out of date order: the later test first.
        const auto first = core::storeCalibration(db, profile.id, sessionRecord(g, 1), summary(0.2), {},
                                                  {{circularTest(g, 6.0, u"before"_s, t0.addDays(1)), false},
                                                   {circularTest(g, 1.0, u"after"_s, t0.addDays(2)), true}});
        QVERIFY2(first, first ? "" : qPrintable(first.error()));
        const auto second = core::storeCalibration(db, profile.id, sessionRecord(g, 2), summary(0.3), {},
                                                   {{circularTest(g, 4.0, u"before"_s, t0), false}});
        QVERIFY(second);
        QVERIFY(core::storeCalibration(db, *other, sessionRecord(g, 3), summary(0.4), {},
                                       {{circularTest(g, 9.0, u"before"_s, t0), false}}));

        const auto h = core::loadHistory(db, profile.id);
        QVERIFY2(h, h ? "" : qPrintable(h.error()));
        QCOMPARE(h->profile.id, profile.id);
        QCOMPARE(h->sessions.size(), 2);
        QCOMPARE(h->calibrations.size(), 2);
        QCOMPARE(h->calibrations[0].id, first->calibrationId);
        QCOMPARE(h->tests.size(), 3);
        QCOMPARE(h->trends.size(), 3);
        for (qsizetype i = 1; i < h->tests.size(); ++i)
            QVERIFY(h->tests[i - 1].created <= h->tests[i].created);
        QCOMPARE(h->tests[0].id, second->circularTestIds[0]); // day 0
        QCOMPARE(h->tests[2].calibrationId, std::optional<qint64>(first->calibrationId));
        QVERIFY(h->tests[0].trace.samples.empty()); // figures only
        // Each trend is the diagnosis of the stored samples: the backlash put into each test.
        const double expected[] = {4.0, 6.0, 1.0};
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(h->trends[i].reason.isEmpty(), qPrintable(h->trends[i].reason));
            QVERIFY(h->trends[i].backlash[1]);
            QVERIFY2(std::abs(*h->trends[i].backlash[1] - expected[i]) < 0.5, qPrintable(QString::number(*h->trends[i].backlash[1])));
        }
        QVERIFY(!core::loadHistory(db, 987654));

        // The same jobs the window runs, on their own connection: the history, and comparing the
        // two calibrations (their estimates are equal, so they agree exactly).
        auto* history = core::makeHistoryJob({scratch.location(), profile.id}, this);
        QSignalSpy historyDone(history, &core::JobBase::finished);
        history->start();
        QVERIFY(historyDone.wait(60000));
        QCOMPARE(history->outcome(), core::JobBase::Outcome::Succeeded);
        QCOMPARE(history->result()->tests.size(), 3);
        auto* compare = core::makeComparisonJob({scratch.location(), first->calibrationId, second->calibrationId, {}}, this);
        QSignalSpy compareDone(compare, &core::JobBase::finished);
        compare->start();
        QVERIFY(compareDone.wait(60000));
        QVERIFY2(compare->outcome() == core::JobBase::Outcome::Succeeded, qPrintable(compare->errorMessage()));
        QCOMPARE(compare->result()->calibrationA, first->calibrationId);
        QVERIFY(!compare->result()->result.exceeds);
        QVERIFY(compare->result()->result.actuators[0].maxUm < 1e-9);
        QVERIFY(compare->result()->result.covarianceA.sigmaHat1Um > 0); // recomputed from the stored session
        auto* missing = core::makeComparisonJob({scratch.location(), first->calibrationId, 987654, {}}, this);
        QSignalSpy missingDone(missing, &core::JobBase::finished);
        missing->start();
        QVERIFY(missingDone.wait(60000));
        QCOMPARE(missing->outcome(), core::JobBase::Outcome::Failed);
    }
};

QTEST_GUILESS_MAIN(TestHistoryJob)
#include "tst_history.moc"
