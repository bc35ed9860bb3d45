#include "tests/storage/StorageTestSupport.h"

#include "core/CalibrationStore.h"
#include "core/LinkAfterTestJob.h"
#include "core/TraceImport.h"
#include "solver/CircularTest.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QJsonDocument>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using namespace hc;

namespace {

QList<qint64> rowCounts(storage::Database& db)
{
    QList<qint64> out;
    for (const QString& table : {u"sessions"_s, u"measurements"_s, u"calibrations"_s, u"circular_tests"_s}) {
        auto q = db.run(u"SELECT count(*) FROM "_s + table);
        out.append(q && q->next() ? q->value(0).toLongLong() : -1);
    }
    return out;
}

/// A session simulated on the paper's plan, as the wizard stores it.
storage::SessionRecord sessionRecord(const model::MachineGeometry& geometry)
{
    storage::SessionRecord record;
    record.operatorName = u"A. Tester"_s;
    record.temperatureC = 20.5;
    record.planning.plan = u"paper"_s;
    record.source.kind = storage::SessionSource::Kind::Simulated;
    record.source.seed = 3;
    record.source.truth = solver::paperErrors(3);
    auto plan = solver::planMeasurements(geometry, {});
    if (!plan)
        qFatal("no plan: %s", plan.error().message.c_str());
    const model::Machine truth{geometry, *record.source.truth};
    auto session = solver::simulateSession(truth, record.centre, plan->poses, {});
    if (!session)
        qFatal("no session: %s", session.error().message.c_str());
    for (const auto& m : session->measurements)
        record.rows.append({m, false, {}});
    return record;
}

/// What the identification would report; the values only need to survive the round trip.
solver::CalibrationSummary summary()
{
    solver::CalibrationSummary s;
    s.status = hc::solver::CalibrationStatus::Ok;
    s.message = "converged";
    s.estimate = solver::paperErrors(5);
    for (int i = 0; i < model::kParameterCount; ++i)
        s.sigma.at(i) = 0.01 * (i + 1);
    s.stage1.rank = 18;
    s.stage2.rank = 20;
    s.stage1.residualRmsUm = 0.18;
    s.stage2.residualRmsUm = 0.24;
    return s;
}

storage::CircularTestRecord circularTest(const model::MachineGeometry& geometry, const model::ErrorParameters& errors, const QString& label)
{
    auto sim = solver::simulateCircle({geometry, errors}, nullptr, {});
    if (!sim)
        qFatal("no circle: %s", sim.error().message.c_str());
    storage::CircularTestRecord t;
    t.label = label;
    t.created = QDateTime::currentDateTimeUtc();
    t.mode = u"actuators"_s;
    t.instrument = u"virtual ball-bar"_s;
    t.trace = sim->trace;
    t.figures = core::circularFigures(sim->analysis);
    return t;
}

/// Make every insert into `table` fail, as a full disk would.
void failInserts(storage::Database& db, bool pg, const QString& table)
{
    if (pg) {
        QVERIFY(db.executeFixed(u"CREATE FUNCTION hc_test_fail() RETURNS trigger LANGUAGE plpgsql AS "
                                "$$ BEGIN RAISE EXCEPTION 'disk full (test)'; END $$"_s));
        QVERIFY(db.executeFixed(u"CREATE TRIGGER fail_insert BEFORE INSERT ON %1 FOR EACH ROW EXECUTE FUNCTION hc_test_fail()"_s.arg(table)));
    } else {
        QVERIFY(db.executeFixed(u"CREATE TRIGGER fail_insert BEFORE INSERT ON %1 BEGIN SELECT RAISE(ABORT, 'disk full (test)'); END"_s.arg(table)));
    }
}

} // namespace

class TestCalibrationStore final : public QObject {
    Q_OBJECT
private slots:
    void storesEverythingReadableBack_data() { test::addBackendRows(); }
    void storesEverythingReadableBack()
    {
        HC_SCRATCH_DATABASE(scratch);
        HC_OPEN(db, scratch.location());
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile& profile = profiles->first();
        const auto before = rowCounts(db);

        const storage::SessionRecord session = sessionRecord(profile.geometry);
        const solver::CalibrationSummary result = summary();
        const QJsonObject report{{u"stage1"_s, QJsonObject{{u"rank"_s, 18}}}, {u"note"_s, u"round trip"_s}};
        const auto beforeTest = circularTest(profile.geometry, *session.source.truth, u"before"_s);
        const auto afterTest = circularTest(profile.geometry, result.estimate, u"after"_s);
        const auto stored = core::storeCalibration(db, profile.id, session, result, report, {{beforeTest, false}, {afterTest, true}});
        QVERIFY2(stored, stored ? "" : qPrintable(stored.error()));
        QVERIFY(stored->sessionId > 0 && stored->calibrationId > 0);
        QCOMPARE(stored->circularTestIds.size(), 2);
        QCOMPARE(rowCounts(db), (QList<qint64>{before[0] + 1, before[1] + session.rows.size(), before[2] + 1, before[3] + 2}));

        const auto readSession = storage::SessionRepository(db).get(stored->sessionId);
        QVERIFY(readSession);
        QCOMPARE(readSession->profileId, profile.id);
        QCOMPARE(readSession->operatorName, session.operatorName);
        QCOMPARE(readSession->rows.size(), session.rows.size());
        QCOMPARE(readSession->rows.first().measurement.length, session.rows.first().measurement.length);
        QCOMPARE(readSession->source.truth, session.source.truth);

        const auto calibration = storage::CalibrationRepository(db).get(stored->calibrationId);
        QVERIFY(calibration);
        QCOMPARE(calibration->sessionId, stored->sessionId);
        QCOMPARE(calibration->estimate, result.estimate);
        QCOMPARE(calibration->sigma, result.sigma);
        QCOMPARE(calibration->stage1Rank, 18);
        QCOMPARE(calibration->stage2Rank, 20);
        QCOMPARE(calibration->stage2ResidualRmsUm, 0.24);
        QCOMPARE(QJsonDocument::fromJson(calibration->reportJson).object(), report);
        // Stored with the test after compensation, the calibration is verified at once.
        QCOMPARE(calibration->state, storage::CalibrationState::Verified);

        const auto pair = storage::CircularTestRepository(db).pairForCalibration(stored->calibrationId);
        QVERIFY(pair && pair->after);
        QCOMPARE(pair->after->id, stored->circularTestIds[1]);
        QCOMPARE(pair->after->profileId, profile.id);
        QCOMPARE(pair->after->figures.G_um, afterTest.figures.G_um);
        const auto first = storage::CircularTestRepository(db).get(stored->circularTestIds[0]);
        QVERIFY(first);
        QCOMPARE(first->label, u"before"_s);
        QVERIFY(!first->calibrationId.has_value()); // only the test after compensation verifies it
        QCOMPARE(first->profileId, profile.id);
    }

    /// A failure at the last step (the circular tests) leaves no session or calibration behind.
    void failureStoresNothing_data()
    {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<QString>("table");
        for (const QString& backend : {u"sqlite"_s, u"postgresql"_s})
            for (const QString& table : {u"circular_tests"_s, u"calibrations"_s})
                QTest::addRow("%s %s", qPrintable(backend), qPrintable(table)) << backend << table;
    }
    void failureStoresNothing()
    {
        HC_SCRATCH_DATABASE(scratch);
        QFETCH(QString, table);
        HC_OPEN(db, scratch.location());
        const bool pg = backend == u"postgresql";
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile& profile = profiles->first();
        const storage::SessionRecord session = sessionRecord(profile.geometry);
        const solver::CalibrationSummary result = summary();
        const QList<core::CircularTestToStore> tests{{circularTest(profile.geometry, result.estimate, u"after"_s), true}};
        failInserts(db, pg, table);
        const auto before = rowCounts(db);

        const auto failed = core::storeCalibration(db, profile.id, session, result, {}, tests);
        QVERIFY(!failed);
        QVERIFY2(failed.error().contains(u"disk full (test)"_s), qPrintable(failed.error()));
        QCOMPARE(rowCounts(db), before);

        // The connection is usable afterwards, and the same calibration stores once the obstacle is gone.
        QVERIFY(db.executeFixed(pg ? u"DROP TRIGGER fail_insert ON %1"_s.arg(table) : u"DROP TRIGGER fail_insert"_s));
        const auto stored = core::storeCalibration(db, profile.id, session, result, {}, tests);
        QVERIFY2(stored, stored ? "" : qPrintable(stored.error()));
        QCOMPARE(rowCounts(db), (QList<qint64>{before[0] + 1, before[1] + session.rows.size(), before[2] + 1, before[3] + 1}));
    }

    /// The last step inside the transaction (the Save page puts its files in place there): when
    /// it fails, nothing is stored; when it succeeds it ran exactly once, before the commit.
    void beforeCommitFailureStoresNothing_data() { test::addBackendRows(); }
    void beforeCommitFailureStoresNothing()
    {
        HC_SCRATCH_DATABASE(scratch);
        HC_OPEN(db, scratch.location());
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile& profile = profiles->first();
        const storage::SessionRecord session = sessionRecord(profile.geometry);
        const solver::CalibrationSummary result = summary();
        const QList<core::CircularTestToStore> tests{{circularTest(profile.geometry, result.estimate, u"after"_s), true}};
        const auto before = rowCounts(db);
        int calls = 0;
        const auto failed = core::storeCalibration(db, profile.id, session, result, {}, tests, [&]() -> std::expected<void, QString> {
            ++calls;
            return std::unexpected(u"cannot replace report.pdf (test)"_s);
        });
        QVERIFY(!failed);
        QCOMPARE(calls, 1);
        QVERIFY2(failed.error().contains(u"report.pdf (test)"_s), qPrintable(failed.error()));
        QCOMPARE(rowCounts(db), before);

        qint64 sessionsSeen = -1;
        const auto stored = core::storeCalibration(db, profile.id, session, result, {}, tests, [&]() -> std::expected<void, QString> {
            ++calls;
            // Inside the transaction: this connection already sees the new rows.
            const auto listed = storage::SessionRepository(db).list();
            sessionsSeen = listed ? listed->size() : -1;
            return {};
        });
        QVERIFY2(stored, stored ? "" : qPrintable(stored.error()));
        QCOMPARE(calls, 2);
        QCOMPARE(sessionsSeen, before[0] + 1);
        QCOMPARE(rowCounts(db)[0], before[0] + 1);
    }

    void existingSession_data() { test::addBackendRows(); }
    void existingSession()
    {
        HC_SCRATCH_DATABASE(scratch);
        HC_OPEN(db, scratch.location());
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile& profile = profiles->first();
        storage::SessionRecord session = sessionRecord(profile.geometry);
        session.profileId = profile.id;
        const auto sessionId = storage::SessionRepository(db).add(session);
        QVERIFY(sessionId);
        const auto before = rowCounts(db);

        const auto stored = core::storeCalibration(db, profile.id, *sessionId, summary(), QJsonObject{{u"session_id"_s, *sessionId}});
        QVERIFY2(stored, stored ? "" : qPrintable(stored.error()));
        QCOMPARE(stored->sessionId, *sessionId);
        QCOMPARE(rowCounts(db), (QList<qint64>{before[0], before[1], before[2] + 1, before[3]}));
        const auto calibrations = storage::CalibrationRepository(db).listForSession(*sessionId);
        QVERIFY(calibrations);
        QCOMPARE(calibrations->size(), 1);
        QCOMPARE(calibrations->first().id, stored->calibrationId);
        QCOMPARE(calibrations->first().state, storage::CalibrationState::Identified); // no test verifies it

        // A session that does not exist: refused with a message, nothing written.
        const auto missing = core::storeCalibration(db, profile.id, *sessionId + 1000, summary(), {});
        QVERIFY(!missing);
        QVERIFY2(missing.error().contains(u"no session"_s), qPrintable(missing.error()));
        QCOMPARE(rowCounts(db), (QList<qint64>{before[0], before[1], before[2] + 1, before[3]}));
    }

    /// The Verify page's link (LinkAfterTestJob): stored tests are linked, tests imported on the
    /// page are analysed and stored, all in one transaction on the job's own connection.
    void linkAfterTestsIsAllOrNothing_data() { test::addBackendRows(); }
    void linkAfterTestsIsAllOrNothing()
    {
        HC_SCRATCH_DATABASE(scratch);
        HC_OPEN(db, scratch.location());
        const auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const storage::MachineProfile& profile = profiles->first();
        const storage::SessionRecord session = sessionRecord(profile.geometry);
        const auto calibration = core::storeCalibration(db, profile.id, session, summary(), {});
        const auto other = core::storeCalibration(db, profile.id, session, summary(), {});
        QVERIFY(calibration && other);
        storage::CircularTestRepository tests(db);
        storage::CircularTestRecord later = circularTest(profile.geometry, summary().estimate, u"imported later"_s);
        later.profileId = profile.id;
        const auto laterId = tests.add(later);
        QVERIFY(laterId);
        storage::CircularTestRecord taken = circularTest(profile.geometry, summary().estimate, u"verifies the other"_s);
        taken.profileId = profile.id;
        taken.calibrationId = other->calibrationId;
        const auto takenId = tests.add(taken);
        QVERIFY(takenId);
        const auto before = rowCounts(db);
        storage::CircularTestRecord storedLater = later;
        storage::CircularTestRecord storedTaken = taken;
        storedLater.id = *laterId;
        storedTaken.id = *takenId;
        // Imported on the page: not yet analysed (no figures), no profile or calibration.
        storage::CircularTestRecord imported = circularTest(profile.geometry, summary().estimate, u"imported here"_s);
        imported.figures = {};
        core::LinkAfterTestParams params{scratch.location(), profile.id, calibration->calibrationId, {}};

        // One that cannot be analysed: refused before anything is written.
        storage::CircularTestRecord empty = imported;
        empty.label = u"no samples"_s;
        empty.trace.samples.clear();
        params.tests = {storedLater, empty};
        auto refused = core::linkAfterTests(params);
        QVERIFY(!refused);
        QVERIFY2(refused.error().contains(u"“no samples” cannot be analysed"_s) && refused.error().contains(u"has no samples"_s),
                 qPrintable(refused.error()));
        QCOMPARE(rowCounts(db), before);
        QCOMPARE(tests.get(*laterId)->calibrationId, std::nullopt);

        // One the transaction refuses (it verifies another calibration): the link before it is
        // rolled back too.
        params.tests = {storedLater, imported, storedTaken};
        refused = core::linkAfterTests(params);
        QVERIFY(!refused);
        QVERIFY2(refused.error().contains(u"“verifies the other” was not linked"_s) && refused.error().contains(u"already verifies"_s),
                 qPrintable(refused.error()));
        QCOMPARE(rowCounts(db), before);
        QCOMPARE(tests.get(*laterId)->calibrationId, std::nullopt);
        QCOMPARE(storage::CalibrationRepository(db).get(calibration->calibrationId)->state, storage::CalibrationState::Identified);

        // Both good: linked and stored, analysed on the way, the calibration verified.
        params.tests = {storedLater, imported};
        const auto linked = core::linkAfterTests(params);
        QVERIFY2(linked, linked ? "" : qPrintable(linked.error()));
        QCOMPARE(linked->size(), 2);
        QCOMPARE(linked->at(0).id, *laterId);
        QVERIFY(linked->at(1).id > 0);
        for (const auto& t : *linked)
            QCOMPARE(t.calibrationId, std::optional<qint64>(calibration->calibrationId));
        QCOMPARE(rowCounts(db), (QList<qint64>{before[0], before[1], before[2], before[3] + 1}));
        const auto stored = tests.get(linked->at(1).id);
        QVERIFY(stored);
        QCOMPARE(stored->profileId, profile.id);
        QCOMPARE(stored->calibrationId, std::optional<qint64>(calibration->calibrationId));
        QVERIFY(stored->figures.G_um > 0);
        QCOMPARE(stored->figures.G_um, linked->at(1).figures.G_um);
        QCOMPARE(tests.get(*laterId)->calibrationId, std::optional<qint64>(calibration->calibrationId));
        QCOMPARE(storage::CalibrationRepository(db).get(calibration->calibrationId)->state, storage::CalibrationState::Verified);
    }
};

QTEST_GUILESS_MAIN(TestCalibrationStore)
#include "tst_calibrationstore.moc"
