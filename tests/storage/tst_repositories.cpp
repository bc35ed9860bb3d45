// Repositories on SQLite and PostgreSQL: profiles, sessions, calibrations, circular tests, and
// the clear errors of unusable databases.

#include "storage/ProfileFile.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"
#include "tests/storage/StorageTestSupport.h"
#include "tests/storage/TraceSamples.h"

#include <QFile>
#include <QSqlQuery>
#include <QTest>
#include <QThread>

#include <limits>
#include <memory>
#include <stdexcept>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

const QString kSession = hc::test::testDataPath(u"reference/session-paper-32.csv"_s);

qint64 prototypeId(Database& db)
{
    auto p = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName));
    return p ? p->id : 0;
}

qint64 count(Database& db, const QString& table)
{
    auto q = db.run(u"SELECT count(*) FROM "_s + table);
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

/// `result` is a refusal whose message says `words` (the test fails otherwise).
template <class T>
void checkRefused(const std::expected<T, StorageError>& result, const QString& words)
{
    QVERIFY(!result);
    QVERIFY2(result.error().message.contains(words), qPrintable(result.error().message));
}

/// A second machine: a copy of profile `pid` named "Other machine"; its id, 0 if not stored.
qint64 otherMachine(Database& db, qint64 pid)
{
    MachineProfile other = ProfileRepository(db).get(pid).value();
    other.name = u"Other machine"_s;
    const auto id = ProfileRepository(db).add(other);
    return id ? *id : 0;
}

CalibrationRecord someCalibration(qint64 sessionId, double scale)
{
    CalibrationRecord c;
    c.sessionId = sessionId;
    for (int i = 0; i < model::kParameterCount; ++i) {
        c.estimate.at(i) = scale * (i + 1) / 3.0;
        c.sigma.at(i) = 0.1 / (i + 7);
    }
    c.stage1Rank = 18;
    c.stage2Rank = 21;
    c.stage1ResidualRmsUm = 0.29;
    c.stage2ResidualRmsUm = 0.31;
    c.reportJson = R"({"stage1":{"rank":18}})";
    return c;
}

} // namespace

class TestRepositories final : public QObject {
    Q_OBJECT
private slots:
    void prototypeInEveryNewDatabase_data() { test::addBackendRows(); }
    void prototypeInEveryNewDatabase();
    void profiles_data() { test::addBackendRows(); }
    void profiles();
    void removeProfileRefusedWhileUsed_data() { test::addBackendRows(); }
    void removeProfileRefusedWhileUsed();
    void sessionImportExportIdentical_data() { test::addBackendRows(); }
    void sessionImportExportIdentical();
    void sessionListWithLatestCalibration_data() { test::addBackendRows(); }
    void sessionListWithLatestCalibration();
    void calibrations_data() { test::addBackendRows(); }
    void calibrations();
    void circularTests_data() { test::addBackendRows(); }
    void circularTests();
    void calibrationStates_data() { test::addBackendRows(); }
    void calibrationStates();
    void laterTraceLinkedVerifies_data() { test::addBackendRows(); }
    void laterTraceLinkedVerifies();
    void importsFoundBySha256_data() { test::addBackendRows(); }
    void importsFoundBySha256();
    void damagedNumbersAreErrors_data() { test::addBackendRows(); }
    void damagedNumbersAreErrors();
    void nonFiniteValuesRefused_data() { test::addBackendRows(); }
    void nonFiniteValuesRefused();
    void writeIsExceptionSafe_data() { test::addBackendRows(); }
    void writeIsExceptionSafe();
    void otherThreadGetsAnError();
    void reopenKeepsData_data() { test::addBackendRows(); }
    void reopenKeepsData();
    void notADatabase_data();
    void notADatabase();
    void newerSchemaRefused();
    void unreachableServer();
    void postgresForeignDatabaseRefused_data() { test::addBackendRows(); }
    void postgresForeignDatabaseRefused();
};

void TestRepositories::prototypeInEveryNewDatabase()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    auto profiles = ProfileRepository(db).list();
    QVERIFY(profiles);
    QCOMPARE(profiles->size(), 1);
    const MachineProfile& p = profiles->front();
    QCOMPARE(p.name, u"Paper prototype (Table 3)"_s);
    QCOMPARE(p.geometry.ra, 600.0);
    QCOMPARE(p.geometry.rb, 250.0);
    QCOMPARE(p.geometry.L0, 840.0);
    QCOMPARE(p.geometry.L1, 291.0);
    QCOMPARE(p.geometry.L2, 340.0);
    QCOMPARE(p.geometry.d0, 910.0);
    QCOMPARE(p.geometry.stroke, 800.0);
    QCOMPARE(p.ballbar.model, u"Renishaw QC10"_s);
    QCOMPARE(p.ballbar.accuracyUm, 0.5);
    QCOMPARE(p.ballbar.nominalLengthsMm, (QList<double>{100.0, 150.0, 300.0}));
    QVERIFY(p.created.isValid());
}

void TestRepositories::profiles()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    ProfileRepository repo(db);
    MachineProfile shop = *defaultMachineProfile();
    shop.name = u"Shop floor machine 2"_s;
    shop.geometry.ra = 600.0125;
    shop.ballbar.nominalLengthsMm = {150.0};
    shop.notes = u"recommissioned 2024; 'quotes' and ; semicolons"_s;
    shop.program.axisLetters = u"XYZCB"_s;
    shop.program.captureCode = u"M123"_s;
    shop.program.dwellSeconds = 3.25;
    shop.program.feedMmPerMin = 750;
    shop.screwPitchMm = 5.08;
    shop.tolerances.G_um = 12.5;
    shop.tolerances.H_um = 0.1 + 0.2; // every digit survives the JSON column
    shop.tolerances.backlash[1] = 2.0;
    shop.tolerances.backlash[3] = 15.0; // θ4, arcsec
    shop.tolerances.lagMs[2] = 0.75;
    shop.tolerances.cyclicUm = 1.5;
    const auto id = repo.add(shop);
    QVERIFY2(id, id ? "" : qPrintable(id.error().message));
    auto got = repo.get(*id);
    QVERIFY(got);
    QCOMPARE(got->name, shop.name);
    QCOMPARE(got->geometry, shop.geometry);
    QCOMPARE(got->ballbar, shop.ballbar);
    QCOMPARE(got->notes, shop.notes);
    QCOMPARE(got->program, shop.program);
    QCOMPARE(got->tolerances, shop.tolerances);
    QCOMPARE(got->screwPitchMm, 5.08);
    const auto prototype = repo.findByName(QString::fromUtf16(kPaperPrototypeName));
    QCOMPARE(prototype->program, ProgramSettings{});
    QVERIFY(prototype->tolerances.empty()); // defaults empty: no verdict
    QCOMPARE(prototype->screwPitchMm, kDefaultScrewPitchMm);

    // Unique names.
    const auto again = repo.add(shop);
    QVERIFY(!again);
    QCOMPARE(again.error().code, StorageError::Code::Conflict);
    QVERIFY(again.error().message.contains(u"already exists"_s));

    got->geometry.stroke = 750;
    got->name = u"Shop floor machine 2b"_s;
    got->program.captureCode = u"M99"_s;
    got->tolerances.G_um.reset(); // a limit removed
    got->tolerances.lagMs[4] = 1.25;
    got->screwPitchMm = 20;
    QVERIFY(repo.update(*got));
    QCOMPARE(repo.get(*id)->geometry.stroke, 750.0);
    QCOMPARE(repo.get(*id)->program.captureCode, u"M99"_s);
    QCOMPARE(repo.get(*id)->tolerances, got->tolerances);
    QVERIFY(!repo.get(*id)->tolerances.G_um);
    QCOMPARE(repo.get(*id)->screwPitchMm, 20.0);
    QCOMPARE(repo.findByName(u"Shop floor machine 2b"_s)->id, *id);

    const auto copy = repo.duplicate(*id, u"Copy"_s);
    QVERIFY(copy);
    QCOMPARE(repo.get(*copy)->geometry, got->geometry);
    QCOMPARE(repo.get(*copy)->program, got->program);
    QCOMPARE(repo.get(*copy)->tolerances, got->tolerances);
    QCOMPARE(repo.list()->size(), 3);

    const auto missing = repo.findByName(u"nope"_s);
    QVERIFY(!missing);
    QCOMPARE(missing.error().code, StorageError::Code::NotFound);
    QVERIFY(missing.error().message.contains(u"Paper prototype"_s)); // names what exists

    MachineProfile bad = shop;
    bad.name = u"bad"_s;
    bad.geometry.rb = -1;
    QCOMPARE(repo.add(bad).error().code, StorageError::Code::InvalidInput);
    bad = shop;
    bad.name = u"bad letters"_s;
    bad.program.axisLetters = u"UVWAA"_s;
    QCOMPARE(repo.add(bad).error().code, StorageError::Code::InvalidInput);
    bad.program = {};
    bad.program.captureCode = u"M30"_s;
    QCOMPARE(repo.add(bad).error().code, StorageError::Code::InvalidInput);
    bad.program = {};
    bad.tolerances.backlash[0] = -1;
    QCOMPARE(repo.add(bad).error().code, StorageError::Code::InvalidInput);
    QVERIFY2(repo.add(bad).error().message.contains(u"backlash limit of axis 1"_s), qPrintable(repo.add(bad).error().message));
    bad.tolerances = {};
    bad.screwPitchMm = 0;
    QVERIFY2(repo.add(bad).error().message.contains(u"screw pitch"_s), qPrintable(repo.add(bad).error().message));

    QVERIFY(repo.remove(*copy));
    QCOMPARE(repo.list()->size(), 2);
    QCOMPARE(repo.get(*copy).error().code, StorageError::Code::NotFound);
}

void TestRepositories::removeProfileRefusedWhileUsed()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    ProfileRepository profiles(db);
    const qint64 pid = prototypeId(db);
    const auto imported = importSessionFile(db, kSession, pid);
    QVERIFY2(imported, imported ? "" : qPrintable(imported.error().message));
    QVERIFY(CalibrationRepository(db).add(someCalibration(imported->sessionId, 1)));

    const auto refused = profiles.remove(pid);
    QVERIFY(!refused);
    QCOMPARE(refused.error().code, StorageError::Code::InUse);
    QVERIFY(refused.error().message.contains(u"1 session"_s));
    QCOMPARE(count(db, u"sessions"_s), 1);
    QCOMPARE(count(db, u"profiles"_s), 1);

    QVERIFY(profiles.remove(pid, ProfileRepository::Removal::Cascade));
    QCOMPARE(count(db, u"profiles"_s), 0);
    QCOMPARE(count(db, u"sessions"_s), 0);
    QCOMPARE(count(db, u"measurements"_s), 0);
    QCOMPARE(count(db, u"calibrations"_s), 0);
    QCOMPARE(count(db, u"session_notes"_s), 0);
}

void TestRepositories::sessionImportExportIdentical()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const auto imported = importSessionFile(db, kSession, prototypeId(db), u"A. Operator"_s);
    QVERIFY2(imported, imported ? "" : qPrintable(imported.error().message));
    QCOMPARE(imported->measurements, 32);

    auto session = SessionRepository(db).get(imported->sessionId);
    QVERIFY(session);
    QCOMPARE(session->operatorName, u"A. Operator"_s);
    QCOMPARE(session->profileName, QString::fromUtf16(kPaperPrototypeName));
    QCOMPARE(session->rows.size(), 32);
    QCOMPARE(session->source.fileName, u"session-paper-32.csv"_s);
    QFile file(kSession);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray original = file.readAll();
    QCOMPARE(session->source.sha256, sha256Hex(original));
    QCOMPARE(session->source.sha256.size(), 64);

    const QString out = scratch.filePath(u"export.csv"_s);
    QCOMPARE(*exportSessionFile(db, imported->sessionId, out), 32);
    const auto a = parseSession(original, kSession);
    const auto b = readSessionFile(out);
    QVERIFY(a && b);
    QCOMPARE(b->centre, a->centre);
    QCOMPARE(b->nominalLength, a->nominalLength);
    // The notes come back, and the operator given at import with them (export → import keeps it).
    auto notesWithOperator = a->notes;
    notesWithOperator.insert(notesWithOperator.begin(), {"operator", "A. Operator"});
    QCOMPARE(b->notes, notesWithOperator);
    QCOMPARE(b->measurements.size(), a->measurements.size());
    for (std::size_t i = 0; i < a->measurements.size(); ++i) {
        QCOMPARE(b->measurements[i].encodersDeg, a->measurements[i].encodersDeg); // bit for bit
        QCOMPARE(b->measurements[i].actuators, a->measurements[i].actuators);
        QCOMPARE(b->measurements[i].length, a->measurements[i].length);
    }
    // Exporting again gives the same bytes.
    auto withOperator = *a;
    withOperator.notes = notesWithOperator;
    QCOMPARE(formatSession(toMeasurementSession(*session)), formatSession(withOperator));

    QVERIFY(SessionRepository(db).setExcluded(imported->sessionId, 3, true, u"ball slipped"_s));
    QCOMPARE(SessionRepository(db).get(imported->sessionId)->rows[3].excludedReason, u"ball slipped"_s);
    QVERIFY(!SessionRepository(db).setExcluded(imported->sessionId, 99, true, u"x"_s));
}

void TestRepositories::sessionListWithLatestCalibration()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 pid = prototypeId(db);
    const auto s1 = importSessionFile(db, kSession, pid);
    const auto s2 = importSessionFile(db, kSession, pid, u"B"_s);
    QVERIFY(s1 && s2);
    CalibrationRepository calibrations(db);
    QVERIFY(calibrations.add(someCalibration(s2->sessionId, 1)));
    const auto latest = calibrations.add(someCalibration(s2->sessionId, 2));
    QVERIFY(latest);

    const auto list = SessionRepository(db).list();
    QVERIFY(list);
    QCOMPARE(list->size(), 2);
    QCOMPARE(list->at(0).id, s1->sessionId);
    QCOMPARE(list->at(0).measurements, 32);
    QVERIFY(!list->at(0).latestCalibrationId);
    QCOMPARE(list->at(0).source, u"imported: session-paper-32.csv"_s);
    QCOMPARE(list->at(1).latestCalibrationId, std::optional<qint64>(*latest));
    QVERIFY(list->at(1).latestCalibrationAt && list->at(1).latestCalibrationAt->isValid());
    QCOMPARE(list->at(1).operatorName, u"B"_s);
    QCOMPARE(SessionRepository(db).list(pid + 1000)->size(), 0);

    QVERIFY(SessionRepository(db).remove(s1->sessionId));
    QCOMPARE(SessionRepository(db).list()->size(), 1);
    QCOMPARE(SessionRepository(db).get(s1->sessionId).error().code, StorageError::Code::NotFound);
}

void TestRepositories::calibrations()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const auto s = importSessionFile(db, kSession, prototypeId(db));
    QVERIFY(s);
    CalibrationRepository repo(db);
    QVERIFY(!repo.latest(s->sessionId)->has_value());
    const CalibrationRecord first = someCalibration(s->sessionId, 1);
    const auto id1 = repo.add(first);
    const auto id2 = repo.add(someCalibration(s->sessionId, -3.3));
    QVERIFY(id1 && id2);
    const auto got = repo.get(*id1);
    QVERIFY(got);
    QCOMPARE(got->estimate, first.estimate); // exact round trip of all 47 values
    QCOMPARE(got->sigma, first.sigma);
    QCOMPARE(got->stage1Rank, 18);
    QCOMPARE(got->stage2ResidualRmsUm, 0.31);
    QCOMPARE(got->reportJson, first.reportJson);
    QCOMPARE(got->softwareVersion, QStringLiteral(HYBRIDCAL_VERSION));
    QCOMPARE(repo.listForSession(s->sessionId)->size(), 2);
    QCOMPARE(repo.latest(s->sessionId)->value().id, *id2);
    // All results in one query, by session then oldest first.
    const auto s2 = importSessionFile(db, kSession, prototypeId(db));
    QVERIFY(s2);
    const auto id3 = repo.add(someCalibration(s2->sessionId, 2.2));
    QVERIFY(id3);
    const auto all = repo.list();
    QVERIFY(all);
    QCOMPARE(all->size(), 3);
    QCOMPARE(all->at(0).id, *id1);
    QCOMPARE(all->at(1).id, *id2);
    QCOMPARE(all->at(2).id, *id3);
    QCOMPARE(all->at(2).sessionId, s2->sessionId);

    CalibrationRecord orphan = first;
    orphan.sessionId = 4242;
    QCOMPARE(repo.add(orphan).error().code, StorageError::Code::NotFound);
    QCOMPARE(count(db, u"calibrations"_s), 3);
}

void TestRepositories::circularTests()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 pid = prototypeId(db);
    const auto s = importSessionFile(db, kSession, pid);
    QVERIFY(s);
    CircularTestRepository repo(db);

    CircularTestRecord before;
    before.profileId = pid;
    before.label = u"before"_s;
    before.mode = u"measured"_s;
    before.instrument = u"QC10 #1234"_s;
    before.temperatureC = 20.5;
    before.trace = test::syntheticTrace(100'000); // 200 000 samples
    before.figures.G_um = 12.5;
    before.figures.hysteresis_um = 0.5;
    const auto beforeId = repo.add(before);
    QVERIFY2(beforeId, beforeId ? "" : qPrintable(beforeId.error().message));

    const auto calibration = CalibrationRepository(db).add(someCalibration(s->sessionId, 1));
    QVERIFY(calibration);
    CircularTestRecord after = before;
    after.label = u"after"_s;
    after.calibrationId = *calibration;
    after.trace = test::syntheticTrace(360);
    after.figures.G_um = 2.25;
    const auto afterId = repo.add(after);
    QVERIFY(afterId);

    const auto got = repo.get(*beforeId);
    QVERIFY(got);
    QCOMPARE(got->trace.samples.size(), std::size_t(200'000));
    QCOMPARE(got->sampleCount, 200'000);
    for (std::size_t i = 0; i < got->trace.samples.size(); i += 997) {
        QCOMPARE(got->trace.samples[i].angleDeg, before.trace.samples[i].angleDeg);
        QCOMPARE(got->trace.samples[i].deviationUm, before.trace.samples[i].deviationUm);
        QCOMPARE(got->trace.samples[i].direction, before.trace.samples[i].direction);
    }
    QCOMPARE(formatTrace(got->trace), formatTrace(before.trace));
    QCOMPARE(got->figures.G_um, 12.5);
    QCOMPARE(got->temperatureC, std::optional<double>(20.5));
    QCOMPARE(got->instrument, before.instrument);
    QVERIFY(!got->calibrationId);

    const auto list = repo.list(pid);
    QVERIFY(list);
    QCOMPARE(list->size(), 2);
    QVERIFY(list->at(0).trace.samples.empty());
    QCOMPARE(list->at(0).sampleCount, 200'000);

    const auto pair = repo.pairForCalibration(*calibration);
    QVERIFY(pair);
    QVERIFY(pair->before && pair->after);
    QCOMPARE(pair->before->id, *beforeId);
    QCOMPARE(pair->after->id, *afterId);
    QCOMPARE(pair->after->figures.G_um, 2.25);

    CircularTestRecord empty = before;
    empty.trace.samples.clear();
    QCOMPARE(repo.add(empty).error().code, StorageError::Code::InvalidInput);
    CircularTestRecord wrongCalibration = after;
    wrongCalibration.calibrationId = 999;
    QCOMPARE(repo.add(wrongCalibration).error().code, StorageError::Code::NotFound);
    QCOMPARE(repo.list()->size(), 2);

    // A test verifies calibrations of its own machine only.
    const qint64 otherId = otherMachine(db, pid);
    QVERIFY(otherId > 0);
    CircularTestRecord foreign = after;
    foreign.profileId = otherId;
    checkRefused(repo.add(foreign), u"another machine profile"_s);
    QCOMPARE(repo.list()->size(), 2);

    // Deleting the calibration (with its session) keeps its "after" test, and the test does
    // not turn into a "before" test of a later calibration.
    QVERIFY(SessionRepository(db).remove(s->sessionId));
    const auto kept = repo.get(*afterId);
    QVERIFY(kept);
    QVERIFY(!kept->calibrationId);
    const auto s2 = importSessionFile(db, kSession, pid);
    QVERIFY(s2);
    const auto calibration2 = CalibrationRepository(db).add(someCalibration(s2->sessionId, 2));
    QVERIFY(calibration2);
    const auto pair2 = repo.pairForCalibration(*calibration2);
    QVERIFY(pair2);
    QVERIFY(pair2->before);
    QCOMPARE(pair2->before->id, *beforeId);
    QVERIFY(!pair2->after);
}

void TestRepositories::calibrationStates()
{
    // identified → compensation exported → verified → rejected; each stored, illegal ones refused
    // with a message and nothing changed.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const auto s = importSessionFile(db, kSession, prototypeId(db));
    QVERIFY(s);
    CalibrationRepository repo(db);
    CalibrationRecord asked = someCalibration(s->sessionId, 1);
    asked.state = CalibrationState::Verified; // add() ignores it: a new calibration is identified
    const auto id = repo.add(asked);
    QVERIFY(id);
    QCOMPARE(repo.get(*id)->state, CalibrationState::Identified);
    QVERIFY(!repo.get(*id)->stateChanged.isValid());

    const auto noReason = repo.apply(*id, CalibrationEvent::Rejected, u"  "_s);
    checkRefused(noReason, u"without a reason"_s);
    QCOMPARE(noReason.error().code, StorageError::Code::InvalidInput);
    QCOMPARE(repo.get(*id)->state, CalibrationState::Identified);

    QCOMPARE(repo.apply(*id, CalibrationEvent::CompensationExported).value(), CalibrationState::CompensationExported);
    QCOMPARE(repo.get(*id)->state, CalibrationState::CompensationExported);
    QVERIFY(repo.get(*id)->stateChanged.isValid());
    QCOMPARE(repo.apply(*id, CalibrationEvent::CompensationExported).value(), CalibrationState::CompensationExported);
    QCOMPARE(repo.apply(*id, CalibrationEvent::AfterTestLinked).value(), CalibrationState::Verified);
    // Exporting again does not set a verified calibration back.
    QCOMPARE(repo.apply(*id, CalibrationEvent::CompensationExported).value(), CalibrationState::Verified);
    QCOMPARE(repo.get(*id)->state, CalibrationState::Verified);

    QCOMPARE(repo.apply(*id, CalibrationEvent::Rejected, u" bar slipped at pose 7 "_s).value(), CalibrationState::Rejected);
    const auto rejected = repo.get(*id);
    QCOMPARE(rejected->state, CalibrationState::Rejected);
    QCOMPARE(rejected->stateReason, u"bar slipped at pose 7"_s);
    for (const auto event : {CalibrationEvent::CompensationExported, CalibrationEvent::AfterTestLinked, CalibrationEvent::Rejected}) {
        checkRefused(repo.apply(*id, event, u"again"_s), u"calibration %1 was rejected"_s.arg(*id));
    }
    QCOMPARE(repo.get(*id)->stateReason, u"bar slipped at pose 7"_s);
    QCOMPARE(repo.apply(4242, CalibrationEvent::CompensationExported).error().code, StorageError::Code::NotFound);

    // A second calibration goes straight from identified to verified (the wizard's simulated
    // verification) and is listed with its own state.
    const auto id2 = repo.add(someCalibration(s->sessionId, 2));
    QVERIFY(id2);
    QCOMPARE(repo.apply(*id2, CalibrationEvent::AfterTestLinked).value(), CalibrationState::Verified);
    const auto all = repo.list();
    QVERIFY(all);
    QCOMPARE(all->size(), 2);
    QCOMPARE(all->at(0).state, CalibrationState::Rejected);
    QCOMPARE(all->at(1).state, CalibrationState::Verified);

    // A state the schema does not know is refused by the database itself.
    QVERIFY(!db.run(u"UPDATE calibrations SET state = 'measured' WHERE id = ?"_s, {*id2}));
}

void TestRepositories::laterTraceLinkedVerifies()
{
    // A trace imported days later is linked to the calibration it verifies: it becomes the
    // calibration's "after" test and the calibration is verified.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 pid = prototypeId(db);
    const auto s = importSessionFile(db, kSession, pid);
    QVERIFY(s);
    CalibrationRepository calibrations(db);
    const auto calibration = calibrations.add(someCalibration(s->sessionId, 1));
    QVERIFY(calibration);
    QVERIFY(calibrations.apply(*calibration, CalibrationEvent::CompensationExported));
    CircularTestRepository tests(db);
    CircularTestRecord later;
    later.profileId = pid;
    later.label = u"after.csv"_s;
    later.mode = u"measured"_s;
    later.trace = test::syntheticTrace(360);
    later.figures.G_um = 3.5;
    const auto testId = tests.add(later);
    QVERIFY(testId);
    QVERIFY(!tests.pairForCalibration(*calibration)->after);
    QCOMPARE(calibrations.get(*calibration)->state, CalibrationState::CompensationExported);

    QCOMPARE(tests.linkToCalibration(*testId, 999).error().code, StorageError::Code::NotFound);
    QCOMPARE(tests.linkToCalibration(4242, *calibration).error().code, StorageError::Code::NotFound);
    const auto linked = tests.linkToCalibration(*testId, *calibration);
    QVERIFY2(linked, linked ? "" : qPrintable(linked.error().message));
    const auto pair = tests.pairForCalibration(*calibration);
    QVERIFY(pair && pair->after);
    QCOMPARE(pair->after->id, *testId);
    QCOMPARE(pair->after->figures.G_um, 3.5);
    QCOMPARE(calibrations.get(*calibration)->state, CalibrationState::Verified);
    QVERIFY(tests.linkToCalibration(*testId, *calibration)); // linking again changes nothing

    // A test that verifies one calibration is not taken for another; a rejected calibration
    // takes no test, and the refused link leaves the test as it was.
    const auto second = calibrations.add(someCalibration(s->sessionId, 2));
    QVERIFY(second);
    const auto taken = tests.linkToCalibration(*testId, *second);
    QVERIFY(!taken);
    QCOMPARE(taken.error().code, StorageError::Code::Conflict);
    QVERIFY(calibrations.apply(*second, CalibrationEvent::Rejected, u"wrong bar length"_s));
    later.label = u"after-2.csv"_s;
    const auto test2 = tests.add(later);
    QVERIFY(test2);
    checkRefused(tests.linkToCalibration(*test2, *second), u"was rejected"_s);
    QVERIFY(!tests.get(*test2)->calibrationId);
    QVERIFY(!tests.pairForCalibration(*second)->after);
    CircularTestRecord direct = later;
    direct.calibrationId = *second;
    QVERIFY(!tests.add(direct)); // storing a test with a rejected calibration is refused too
    QCOMPARE(tests.list()->size(), 2);

    // A test of another machine is not linked to this one's calibration.
    const qint64 otherId = otherMachine(db, pid);
    QVERIFY(otherId > 0);
    CircularTestRecord foreign = later;
    foreign.profileId = otherId;
    const auto foreignId = tests.add(foreign);
    QVERIFY(foreignId);
    const auto third = calibrations.add(someCalibration(s->sessionId, 3));
    QVERIFY(third);
    checkRefused(tests.linkToCalibration(*foreignId, *third), u"another machine profile"_s);
    QCOMPARE(calibrations.get(*third)->state, CalibrationState::Identified);
}

void TestRepositories::importsFoundBySha256()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 pid = prototypeId(db);
    const auto s1 = importSessionFile(db, kSession, pid);
    const auto s2 = importSessionFile(db, kSession, pid);
    QVERIFY(s1 && s2);
    QFile file(kSession);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString sha = sha256Hex(file.readAll());
    QCOMPARE(SessionRepository(db).get(s1->sessionId)->source.sha256, sha);
    QCOMPARE(SessionRepository(db).findBySha256(sha).value(), (QList<qint64>{s1->sessionId, s2->sessionId}));
    QVERIFY(SessionRepository(db).findBySha256(u"00"_s.repeated(32)).value().isEmpty());
    QVERIFY(SessionRepository(db).findBySha256(QString()).value().isEmpty());

    CircularTestRecord t;
    t.profileId = pid;
    t.label = u"t.csv"_s;
    t.mode = u"measured"_s;
    t.trace = test::syntheticTrace(90);
    t.sha256 = u"cd"_s.repeated(32);
    const auto tid = CircularTestRepository(db).add(t);
    QVERIFY(tid);
    t.sha256.clear(); // a simulated test has no file: never a duplicate of anything
    QVERIFY(CircularTestRepository(db).add(t));
    QCOMPARE(CircularTestRepository(db).findBySha256(u"cd"_s.repeated(32)).value(), QList<qint64>{*tid});
    QVERIFY(CircularTestRepository(db).findBySha256(QString()).value().isEmpty());
    QVERIFY(CircularTestRepository(db).findBySha256(sha).value().isEmpty());
}

void TestRepositories::damagedNumbersAreErrors()
{
    // A stored number that no longer reads back is an error naming the record, never a 0.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const auto s = importSessionFile(db, kSession, prototypeId(db));
    QVERIFY(s);
    CalibrationRepository calibrations(db);
    const auto id = calibrations.add(someCalibration(s->sessionId, 1));
    QVERIFY(id);

    QStringList estimate;
    for (int i = 0; i < model::kParameterCount; ++i)
        estimate << (i == 5 ? u"0.5x"_s : u"1.5"_s);
    QVERIFY(db.run(u"UPDATE calibrations SET estimate = ? WHERE id = ?"_s, {estimate.join(u','), *id}));
    for (const auto& failed : {calibrations.get(*id).error(), calibrations.latest(s->sessionId).error(),
                               calibrations.listForSession(s->sessionId).error()}) {
        QVERIFY2(failed.message.contains(u"calibration %1 is damaged"_s.arg(*id)), qPrintable(failed.message));
        QVERIFY2(failed.message.contains(u"estimate"_s) && failed.message.contains(u"0.5x"_s), qPrintable(failed.message));
    }
    QVERIFY(db.run(u"UPDATE calibrations SET estimate = sigma, sigma = '1,2,3' WHERE id = ?"_s, {*id}));
    QVERIFY2(calibrations.get(*id).error().message.contains(u"σ"_s), qPrintable(calibrations.get(*id).error().message));

    QVERIFY(db.run(u"UPDATE sessions SET source_kind = 'simulated', source_truth = '1,2,nan' WHERE id = ?"_s, {s->sessionId}));
    const auto session = SessionRepository(db).get(s->sessionId);
    QVERIFY(!session);
    QVERIFY2(session.error().message.contains(u"session %1 is damaged"_s.arg(s->sessionId)), qPrintable(session.error().message));

    // Limits that no longer read back are named, not dropped.
    const qint64 prototype = prototypeId(db);
    for (const auto& [json, expected] : {std::pair{u"{\"G_um\": "_s, u"not JSON"_s}, std::pair{u"{\"G_um\": -2}"_s, u"'G_um'"_s},
                                         std::pair{u"{\"G\": 2}"_s, u"unknown key 'G'"_s}}) {
        QVERIFY(db.run(u"UPDATE profiles SET tolerances = ? WHERE id = ?"_s, {json, prototype}));
        const auto damaged = ProfileRepository(db).get(prototype);
        QVERIFY(!damaged);
        QVERIFY2(damaged.error().message.contains(u"is damaged: its tolerances"_s) && damaged.error().message.contains(expected),
                 qPrintable(damaged.error().message));
    }
    QVERIFY(db.run(u"UPDATE profiles SET tolerances = '{}' WHERE id = ?"_s, {prototype}));
    QVERIFY(ProfileRepository(db).get(prototype));
    QVERIFY(db.run(u"UPDATE profiles SET ballbar_lengths_mm = '100,,150' WHERE id = ?"_s, {prototypeId(db)}));
    const auto profiles = ProfileRepository(db).list();
    QVERIFY(!profiles);
    QVERIFY2(profiles.error().message.contains(u"is damaged"_s), qPrintable(profiles.error().message));
}

void TestRepositories::nonFiniteValuesRefused()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const auto s = importSessionFile(db, kSession, prototypeId(db));
    QVERIFY(s);
    CalibrationRepository calibrations(db);
    CalibrationRecord c = someCalibration(s->sessionId, 1);
    c.estimate.at(model::kSerialCount + model::DCY) = std::numeric_limits<double>::quiet_NaN();
    auto refused = calibrations.add(c);
    QVERIFY(!refused);
    QCOMPARE(refused.error().code, StorageError::Code::InvalidInput);
    QVERIFY2(refused.error().message.contains(u"estimate of dcy"_s), qPrintable(refused.error().message));
    c = someCalibration(s->sessionId, 1);
    c.sigma.at(0) = std::numeric_limits<double>::infinity();
    QVERIFY2(calibrations.add(c).error().message.contains(u"1σ of u1y"_s), qPrintable(calibrations.add(c).error().message));
    c = someCalibration(s->sessionId, 1);
    c.stage2ResidualRmsUm = -std::numeric_limits<double>::infinity();
    QVERIFY(calibrations.add(c).error().message.contains(u"stage2 residual RMS"_s));
    QCOMPARE(count(db, u"calibrations"_s), 0);

    auto session = SessionRepository(db).get(s->sessionId);
    QVERIFY(session);
    session->temperatureC = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(SessionRepository(db).add(*session).error().message.contains(u"temperature"_s));
    session->temperatureC.reset();
    session->source.truth = model::ErrorParameters{};
    session->source.truth->at(model::kStage1Count) = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(SessionRepository(db).add(*session).error().message.contains(u"truth"_s));
    QCOMPARE(count(db, u"sessions"_s), 1);

    CircularTestRecord t;
    t.profileId = prototypeId(db);
    t.trace = test::syntheticTrace(36);
    t.figures.F_max_um = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(CircularTestRepository(db).add(t).error().message.contains(u"F_max_um"_s));
    QCOMPARE(count(db, u"circular_tests"_s), 0);
}

void TestRepositories::writeIsExceptionSafe()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profiles = count(db, u"profiles"_s);
    MachineProfile p = ProfileRepository(db).get(prototypeId(db)).value();
    p.name = u"Thrown away"_s;

    // A body that throws leaves no transaction open: the next write commits normally.
    bool thrown = false;
    try {
        (void)db.write([&]() -> std::expected<qint64, StorageError> {
            if (auto id = ProfileRepository(db).add(p); !id)
                return id;
            throw std::runtime_error("out of memory (test)");
        });
    } catch (const std::runtime_error&) {
        thrown = true;
    }
    QVERIFY(thrown);
    QCOMPARE(count(db, u"profiles"_s), profiles);
    p.name = u"Kept"_s;
    const auto kept = ProfileRepository(db).add(p);
    QVERIFY2(kept, kept ? "" : qPrintable(kept.error().message));
    QCOMPARE(count(db, u"profiles"_s), profiles + 1);

    // A nested write that fails dooms the outer one, which reports the first nested error even
    // when the body carries on as if nothing happened.
    p.name = u"Never stored"_s;
    const auto outer = db.write([&]() -> std::expected<void, StorageError> {
        (void)ProfileRepository(db).add(p);
        MachineProfile duplicate = p;
        (void)ProfileRepository(db).add(duplicate); // Conflict: the first failure
        (void)CalibrationRepository(db).add(someCalibration(987654, 1)); // NotFound: a later one
        return {};
    });
    QVERIFY(!outer);
    QCOMPARE(outer.error().code, StorageError::Code::Conflict);
    QVERIFY2(outer.error().message.contains(u"already taken"_s), qPrintable(outer.error().message));
    QCOMPARE(count(db, u"profiles"_s), profiles + 1);
    p.name = u"After the failed one"_s;
    QVERIFY(ProfileRepository(db).add(p));
    QCOMPARE(count(db, u"profiles"_s), profiles + 2);
}

void TestRepositories::otherThreadGetsAnError()
{
    // A connection used from a thread that did not open it is an error value, in release
    // builds too (it was a Q_ASSERT), and nothing is done on the connection.
    QTemporaryDir dir;
    HC_OPEN(db, dir.filePath(u"threads.sqlite"_s));
    std::optional<StorageError> error;
    const std::unique_ptr<QThread> other(QThread::create([&] {
        const auto list = ProfileRepository(db).list();
        if (!list)
            error = list.error();
    }));
    other->start();
    other->wait();
    QVERIFY(error);
    QVERIFY2(error->message.contains(u"thread that did not open it"_s), qPrintable(error->message));
    QVERIFY(ProfileRepository(db).list()); // the owner still can
    // Statement errors say what was being done.
    const auto failed = db.run(u"INSERT INTO profiles (name) VALUES (?)"_s, {u"x"_s});
    QVERIFY(!failed);
    QVERIFY2(failed.error().message.contains(u"INSERT INTO profiles"_s), qPrintable(failed.error().message));
}

void TestRepositories::reopenKeepsData()
{
    HC_SCRATCH_DATABASE(scratch);
    qint64 id = 0;
    {
        HC_OPEN(db, scratch.location());
        const auto s = importSessionFile(db, kSession, prototypeId(db));
        QVERIFY(s);
        id = s->sessionId;
    }
    HC_OPEN(db, scratch.location());
    QCOMPARE(ProfileRepository(db).list()->size(), 1); // the prototype is not added twice
    QCOMPARE(SessionRepository(db).get(id)->rows.size(), 32);
}

void TestRepositories::notADatabase_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("code");
    QTest::newRow("text file") << QByteArray("theta1_deg,theta2_deg\n1,2\n") << int(StorageError::Code::NotADatabase);
    QTest::newRow("random bytes") << QByteArray(8192, '\x5a') << int(StorageError::Code::NotADatabase);
    QByteArray header("SQLite format 3\0", 16);
    QByteArray truncated = header + QByteArray(84, '\xff') + QByteArray(4000, '\x01');
    QTest::newRow("damaged sqlite header") << truncated << int(StorageError::Code::NotADatabase);
}

void TestRepositories::notADatabase()
{
    QFETCH(QByteArray, content);
    QFETCH(int, code);
    QTemporaryDir dir;
    const QString path = dir.filePath(u"bad.sqlite"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    const auto db = Database::open(path);
    QVERIFY(!db);
    QCOMPARE(int(db.error().code), code);
    QVERIFY2(db.error().message.contains(path), qPrintable(db.error().message));
    QVERIFY2(db.error().message.contains(u"not"_s), qPrintable(db.error().message));
    // The file was not touched.
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), content);

    const auto folder = Database::open(dir.path());
    QVERIFY(!folder);
    QVERIFY(folder.error().message.contains(u"folder"_s));

    // An SQLite database of another program is not taken over.
    const QString foreign = dir.filePath(u"foreign.sqlite"_s);
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(u"QSQLITE"_s, u"foreign"_s);
        other.setDatabaseName(foreign);
        QVERIFY(other.open());
        QSqlQuery q(other);
        QVERIFY(q.exec(u"CREATE TABLE things (x INTEGER)"_s));
        other.close();
    }
    QSqlDatabase::removeDatabase(u"foreign"_s);
    const auto taken = Database::open(foreign);
    QVERIFY(!taken);
    QCOMPARE(taken.error().code, StorageError::Code::NotADatabase);
    QVERIFY(taken.error().message.contains(u"another program"_s));
}

void TestRepositories::newerSchemaRefused()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"newer.sqlite"_s);
    {
        auto db = Database::open(path);
        QVERIFY(db);
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(u"PRAGMA user_version = 99"_s));
    }
    const auto db = Database::open(path);
    QVERIFY(!db);
    QCOMPARE(db.error().code, StorageError::Code::NewerSchema);
    QVERIFY(db.error().message.contains(u"newer HybridCal"_s));
}

void TestRepositories::unreachableServer()
{
    // Port 1 on the loopback: nothing listens there.
    const auto db = Database::open(u"postgresql://nobody@127.0.0.1:1/hybridcal"_s);
    QVERIFY(!db);
    QCOMPARE(db.error().code, StorageError::Code::CannotOpen);
    QVERIFY2(db.error().message.contains(u"127.0.0.1:1"_s), qPrintable(db.error().message));
    const auto malformed = Database::open(u"postgresql://"_s);
    QVERIFY(!malformed);
    QCOMPARE(malformed.error().code, StorageError::Code::CannotOpen);

    // The password never appears in a message.
    for (const QString& location : {u"postgresql://nobody:s3cret-pw@127.0.0.1:1/hybridcal"_s, u"postgresql://nobody:s3cret-pw@/hybridcal"_s,
                                    u"postgres://nobody:s3cret-pw@127.0.0.1:1"_s}) {
        const auto refused = Database::open(location);
        QVERIFY(!refused);
        QVERIFY2(!refused.error().message.contains(u"s3cret"_s), qPrintable(refused.error().message));
    }
    QCOMPARE(Database::displayLocation(u"postgresql://u:pw@db.example:5433/shop"_s), u"postgresql://u@db.example:5433/shop"_s);
}

void TestRepositories::postgresForeignDatabaseRefused()
{
    HC_SCRATCH_DATABASE(scratch);
    if (backend != u"postgresql")
        QSKIP("PostgreSQL only (the SQLite case is notADatabase)");
    QUrl url(scratch.location());
    url.setPassword(u"s3cret-pw"_s); // trust authentication ignores it; messages must too
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QPSQL"_s, u"foreign"_s);
        raw.setHostName(url.host());
        raw.setPort(url.port(5432));
        raw.setUserName(url.userName());
        raw.setDatabaseName(url.path().mid(1));
        QVERIFY(raw.open());
        QSqlQuery q(raw);
        QVERIFY(q.exec(u"CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount NUMERIC)"_s));
        QVERIFY(q.exec(u"INSERT INTO invoices VALUES (1, 99.5)"_s));
        q.finish();
        raw.close();
    }
    QSqlDatabase::removeDatabase(u"foreign"_s);
    const auto db = Database::open(url.toString());
    QVERIFY(!db);
    QCOMPARE(db.error().code, StorageError::Code::NotADatabase);
    QVERIFY2(db.error().message.contains(u"another program"_s), qPrintable(db.error().message));
    QVERIFY2(!db.error().message.contains(u"s3cret"_s), qPrintable(db.error().message));
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QPSQL"_s, u"foreign"_s);
        raw.setHostName(url.host());
        raw.setPort(url.port(5432));
        raw.setUserName(url.userName());
        raw.setDatabaseName(url.path().mid(1));
        QVERIFY(raw.open());
        QSqlQuery q(raw);
        QVERIFY(q.exec(u"SELECT count(*) FROM information_schema.tables WHERE table_schema = current_schema()"_s) && q.next());
        QCOMPARE(q.value(0).toInt(), 1); // untouched: no HybridCal table was added
        q.finish();
        raw.close();
    }
    QSqlDatabase::removeDatabase(u"foreign"_s);
}

QTEST_GUILESS_MAIN(TestRepositories)
#include "tst_repositories.moc"
