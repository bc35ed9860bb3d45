// Schema migrations: the shipped version-1 database (tests/data/storage/v1.sqlite) upgrades to
// every later version with nothing lost, on SQLite and PostgreSQL.
//
// The fixture is a file of an earlier HybridCal (application_id 0, recognised by its tables).
// Regenerate it (only when the version-1 schema itself is meant to change, which it never should
// once released; a regenerated file carries our application id):  HYBRIDCAL_WRITE_V1_FIXTURE=tests/data/storage/v1.sqlite storage_tst_migrations

#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionRepository.h"
#include "storage/SqlValues.h"
#include "tests/storage/StorageTestSupport.h"

#include <QFile>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTest>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

// Version-1 content written with version-1 SQL (the repositories only know the latest schema).
constexpr double kTheta[3][9] = {
    {-0.045714416485, -2.377968351831, 74.628868512233, -63.387568951315, 29.697181914814, 990.546702678665,
     955.983318989486, 991.248827991595, 150.155155370408},
    {0.144323504020, -2.308214656590, 62.346121993471, -133.768643904928, 16.817296965055, 980.323461080942,
     945.249506451647, 977.831518422295, 149.986823283081},
    {0.1 + 0.2, 1e-300, -0.0, 123456789.123456789, 5e-324, 1000.0 / 3.0, 910.0, 1710.0, 150.0},
};

bool insertV1Data(Database& db)
{
    auto profile = db.insert(
        u"INSERT INTO profiles (name, ra_mm, rb_mm, l0_mm, l1_mm, l2_mm, d0_mm, stroke_mm, wrist_limit_deg, ballbar_model, "
        "ballbar_accuracy_um, ballbar_lengths_mm, notes, created, updated) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
        {u"Workshop 7 (v1)"_s, 600.5, 250.25, 840.0, 291.0, 340.0, 910.0, 750.0, 85.0, u"QC20-W"_s, 1.25, u"100,150"_s,
         u"commissioned under schema 1"_s, u"2023-04-01T08:00:00.000Z"_s, u"2023-04-02T09:30:00.000Z"_s});
    if (!profile)
        return false;
    auto session = db.insert(
        u"INSERT INTO sessions (profile_id, created, operator_name, centre_x_mm, centre_y_mm, centre_z_mm, bar_length_mm, "
        "temperature_c, plan, plan_points, plan_radius_mm, plan_tilt_limit_deg, source_kind, source_file, source_sha256, "
        "source_seed, source_truth, notes_text, measurement_count) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
        {*profile, u"2023-04-03T10:00:00.000Z"_s, u"M. Müller"_s, 0.5, -0.25, 1500.0, 150.0, 20.7, u"imported"_s, 3, 150.0, 30.0,
         u"imported"_s, u"run-1.csv"_s, u"ab"_s.repeated(32), u"0"_s, QVariant(QMetaType::fromType<QString>()),
         u"note: first run\noperator: M. Müller\nempty: \n"_s, 3});
    if (!session)
        return false;
    for (int i = 0; i < 3; ++i) {
        const auto& v = kTheta[i];
        if (!db.run(u"INSERT INTO measurements (session_id, idx, theta1_deg, theta2_deg, t3_mm, theta4_deg, theta5_deg, d1_mm, "
                    "d2_mm, d3_mm, length_mm, excluded, excluded_reason) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
                    {*session, i, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], i == 1 ? 1 : 0,
                     i == 1 ? u"ball slipped"_s : u""_s}))
            return false;
    }
    QStringList estimate, sigma;
    for (int i = 0; i < model::kParameterCount; ++i) {
        estimate << QString::number(i * 0.5 - 3, 'g', 17);
        sigma << QString::number(0.01 * (i + 1), 'g', 17);
    }
    return db.insert(u"INSERT INTO calibrations (session_id, created, software_version, estimate, sigma, stage1_rank, stage2_rank, "
                     "stage1_rms_um, stage2_rms_um, report_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
                     {*session, u"2023-04-03T11:00:00.000Z"_s, u"0.0.9"_s, estimate.join(u','), sigma.join(u','), 18, 21, 0.3,
                      0.4, u"{\"stage1\":{\"rank\":18}}"_s})
        .has_value();
}

/// Two version-2 circular tests of the v1 profile: one "before" (no calibration) and one that
/// verifies the v1 calibration.
bool insertV2Data(Database& db)
{
    std::vector<model::CircularTrace::Sample> samples(4);
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i] = {90.0 * static_cast<double>(i), 0.25 * static_cast<double>(i), model::Direction::Ccw};
    for (const bool after : {false, true}) {
        auto inserted = db.run(
            u"INSERT INTO circular_tests (profile_id, calibration_id, label, created, mode, temperature_c, instrument, "
            "centre_x_mm, centre_y_mm, centre_z_mm, radius_mm, plane, feed_mm_per_min, notes, source_file, source_sha256, "
            "sample_count, samples, g_um, g_bidirectional_um, minimum_zone_g_um, f_max_um, f_min_um, centre_offset_x_um, "
            "centre_offset_y_um, hysteresis_um) SELECT p.id, "_s
                + (after ? u"(SELECT max(id) FROM calibrations)"_s : u"NULL"_s)
                + u", ?, ?, 'measured', NULL, 'QC20-W', 0, 0, 1550, 150, 'XY', NULL, '', 't.csv', '', 4, ?, ?, 0, 0, 0, 0, 0, 0, 0 "
                  "FROM profiles p WHERE p.name = 'Workshop 7 (v1)'"_s,
            {after ? u"after"_s : u"before"_s, after ? u"2023-04-03T12:00:00.000Z"_s : u"2023-04-03T09:00:00.000Z"_s,
             sql::samples(samples), after ? 2.5 : 9.5});
        if (!inserted || inserted->numRowsAffected() != 1)
            return false;
    }
    return true;
}

/// The version-1 columns of every version-1 table as text, in a fixed order: whatever a
/// migration does, these stay exactly as they were (notes_text moves in version 3, see below).
QString v1Content(Database& db)
{
    const QStringList queries{
        u"SELECT id, name, ra_mm, rb_mm, l0_mm, l1_mm, l2_mm, d0_mm, stroke_mm, wrist_limit_deg, ballbar_model, "
        "ballbar_accuracy_um, ballbar_lengths_mm, notes, created, updated FROM profiles ORDER BY id"_s,
        u"SELECT id, profile_id, created, operator_name, centre_x_mm, centre_y_mm, centre_z_mm, bar_length_mm, temperature_c, "
        "plan, plan_points, plan_radius_mm, plan_tilt_limit_deg, source_kind, source_file, source_sha256, source_seed, "
        "source_truth, measurement_count FROM sessions ORDER BY id"_s,
        u"SELECT session_id, idx, theta1_deg, theta2_deg, t3_mm, theta4_deg, theta5_deg, d1_mm, d2_mm, d3_mm, length_mm, "
        "excluded, excluded_reason FROM measurements ORDER BY session_id, idx"_s,
        u"SELECT id, session_id, created, software_version, estimate, sigma, stage1_rank, stage2_rank, stage1_rms_um, "
        "stage2_rms_um, report_json FROM calibrations ORDER BY id"_s,
    };
    QString out;
    for (const QString& sql : queries) {
        auto q = db.run(sql);
        if (!q)
            return u"query failed: "_s + q.error().message;
        while (q->next()) {
            for (int i = 0; i < q->record().count(); ++i) {
                const QVariant v = q->value(i);
                out += v.isNull() ? u"NULL"_s : v.typeId() == QMetaType::Double ? QString::number(v.toDouble(), 'g', 17) : v.toString();
                out += u'|';
            }
            out += u'\n';
        }
        out += u"--\n"_s;
    }
    return out;
}

/// Everything insertV1Data wrote, read through the current repositories.
void verifyV1Data(Database& db)
{
    const auto profile = ProfileRepository(db).findByName(u"Workshop 7 (v1)"_s);
    QVERIFY2(profile, profile ? "" : qPrintable(profile.error().message));
    QCOMPARE(profile->geometry.ra, 600.5);
    QCOMPARE(profile->geometry.rb, 250.25);
    QCOMPARE(profile->geometry.stroke, 750.0);
    QCOMPARE(profile->geometry.wristLimitDeg, 85.0);
    QCOMPARE(profile->program, ProgramSettings{}); // version 6: the spec's program defaults
    QVERIFY(profile->tolerances.empty());           // version 8: no limit, no verdict
    QCOMPARE(profile->screwPitchMm, kDefaultScrewPitchMm); // and the pitch diagnose assumed
    QCOMPARE(profile->ballbar.model, u"QC20-W"_s);
    QCOMPARE(profile->ballbar.nominalLengthsMm, (QList<double>{100, 150}));
    QCOMPARE(profile->created, QDateTime(QDate(2023, 4, 1), QTime(8, 0), Qt::UTC));
    QVERIFY(ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName)));

    const auto sessions = SessionRepository(db).list();
    QVERIFY(sessions);
    QCOMPARE(sessions->size(), 1);
    QCOMPARE(sessions->front().measurements, 3);
    QVERIFY(sessions->front().latestCalibrationId);
    const auto session = SessionRepository(db).get(sessions->front().id);
    QVERIFY2(session, session ? "" : qPrintable(session.error().message));
    QCOMPARE(session->operatorName, u"M. Müller"_s);
    QCOMPARE(session->centre, Eigen::Vector3d(0.5, -0.25, 1500.0));
    QCOMPARE(session->temperatureC, std::optional<double>(20.7));
    QCOMPARE(session->source.sha256, u"ab"_s.repeated(32));
    QCOMPARE(session->rows.size(), 3);
    for (int i = 0; i < 3; ++i) {
        const auto& m = session->rows[i].measurement;
        for (int k = 0; k < 5; ++k)
            QCOMPARE(m.encodersDeg[k], kTheta[i][k]);
        for (int k = 0; k < 3; ++k)
            QCOMPARE(m.actuators[k], kTheta[i][5 + k]);
        QCOMPARE(m.length, kTheta[i][8]);
    }
    QVERIFY(session->rows[1].excluded);
    QCOMPARE(session->rows[1].excludedReason, u"ball slipped"_s);
    // Version 3 moved the notes into their own table, in order.
    const QList<QPair<QString, QString>> notes{{u"note"_s, u"first run"_s}, {u"operator"_s, u"M. Müller"_s}, {u"empty"_s, u""_s}};
    QCOMPARE(session->notes, notes);

    const auto calibration = CalibrationRepository(db).latest(session->id);
    QVERIFY(calibration && calibration->has_value());
    const CalibrationRecord& c = **calibration;
    QCOMPARE(c.softwareVersion, u"0.0.9"_s);
    for (int i = 0; i < model::kParameterCount; ++i) {
        QCOMPARE(c.estimate.at(i), i * 0.5 - 3);
        QCOMPARE(c.sigma.at(i), 0.01 * (i + 1));
    }
    QCOMPARE(c.stage2Rank, 21);
    QCOMPARE(c.reportJson, QByteArray("{\"stage1\":{\"rank\":18}}"));
    QVERIFY(CircularTestRepository(db).list()); // table from version 2
}

} // namespace

class TestMigrations final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void upgradesShippedV1Fixture_data();
    void upgradesShippedV1Fixture();
    void stepwise_data() { test::addBackendRows(); }
    void stepwise();
    void eachStepIsOneTransaction_data() { test::addBackendRows(); }
    void eachStepIsOneTransaction();
    void tolerancesFromVersion7_data() { test::addBackendRows(); }
    void tolerancesFromVersion7();
    void v7CalibrationsGetTheirState_data() { test::addBackendRows(); }
    void barsFromVersion9_data() { test::addBackendRows(); }
    void barsFromVersion9();
    void v7CalibrationsGetTheirState();
    void planBarsAndMachineSourceFromVersion10_data() { test::addBackendRows(); }
    void planBarsAndMachineSourceFromVersion10();
};

void TestMigrations::initTestCase()
{
    const QString target = qEnvironmentVariable("HYBRIDCAL_WRITE_V1_FIXTURE");
    if (target.isEmpty())
        return;
    QFile::remove(target);
    {
        Database::Options v1;
        v1.targetVersion = 1;
        auto db = Database::open(target, v1);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(insertV1Data(*db));
        QVERIFY(db->executeFixed(u"PRAGMA wal_checkpoint(TRUNCATE)"_s));
        QVERIFY(db->executeFixed(u"PRAGMA journal_mode = DELETE"_s)); // one self-contained file
    }
    qInfo("wrote %s", qPrintable(target));
}

void TestMigrations::upgradesShippedV1Fixture_data()
{
    QTest::addColumn<int>("target");
    for (int version = 2; version <= Database::kSchemaVersion; ++version)
        QTest::addRow("v1 to v%d", version) << version;
}

void TestMigrations::upgradesShippedV1Fixture()
{
    // The shipped version-1 file upgrades to every later version with nothing lost, and from
    // there on to the latest.
    QFETCH(int, target);
    const QString fixture = test::testDataPath(u"storage/v1.sqlite"_s);
    QVERIFY2(QFile::exists(fixture), qPrintable(fixture));
    QTemporaryDir dir;
    const QString path = dir.filePath(u"v1.sqlite"_s);
    QVERIFY(QFile::copy(fixture, path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QSQLITE"_s, u"raw"_s);
        raw.setDatabaseName(path);
        QVERIFY(raw.open());
        QSqlQuery q(raw);
        QVERIFY(q.exec(u"PRAGMA user_version"_s) && q.next());
        QCOMPARE(q.value(0).toInt(), 1);
        q.finish();
        raw.close();
    }
    QSqlDatabase::removeDatabase(u"raw"_s);

    QString original;
    {
        Database::Options v1;
        v1.targetVersion = 1;
        auto db = Database::open(path, v1);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QCOMPARE(*db->schemaVersion(), 1);
        original = v1Content(*db);
        QVERIFY(original.count(u'\n') > 8);
    }
    {
        Database::Options options;
        options.targetVersion = target;
        auto db = Database::open(path, options);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QCOMPARE(*db->schemaVersion(), target);
        QCOMPARE(v1Content(*db), original);
        if (target < 5) {
            auto notes = db->run(u"SELECT notes_text FROM sessions"_s);
            QVERIFY(notes && notes->next());
            // Version 3 moved the notes into session_notes; before it they are still in the column.
            QCOMPARE(notes->value(0).toString(), target < 3 ? u"note: first run\noperator: M. Müller\nempty: \n"_s : u""_s);
            notes->finish();
        } else {
            // Version 5 dropped the emptied column.
            QVERIFY(!db->run(u"SELECT notes_text FROM sessions"_s).has_value());
        }
        if (target >= 7) {
            // Version 7 added the optional columns of assembled sessions: NULL for the old rows.
            auto empty = db->run(u"SELECT (SELECT count(*) FROM measurements WHERE length_std_um IS NOT NULL OR samples IS NOT NULL), "
                                 "(SELECT count(*) FROM sessions WHERE clock_offset_s IS NOT NULL), (SELECT count(*) FROM measurements)"_s);
            QVERIFY(empty && empty->next());
            QCOMPARE(empty->value(0).toInt(), 0);
            QCOMPARE(empty->value(1).toInt(), 0);
            QVERIFY(empty->value(2).toInt() > 0);
            empty->finish();
        }
        if (target >= 8) {
            // Version 8 added the profile's limits (none) and screw pitch (the 10 mm diagnose assumed).
            auto limits = db->run(u"SELECT count(*) FROM profiles WHERE tolerances <> '{}' OR screw_pitch_mm <> 10"_s);
            QVERIFY(limits && limits->next());
            QCOMPARE(limits->value(0).toInt(), 0);
            limits->finish();
        }
        if (target >= 9) {
            // Version 9 gave every calibration a state: the fixture's has no "after" test, so it
            // was identified and nothing more.
            auto state = db->run(u"SELECT state, state_reason, state_changed FROM calibrations"_s);
            QVERIFY(state && state->next());
            QCOMPARE(state->value(0).toString(), u"identified"_s);
            QCOMPARE(state->value(1).toString(), u""_s);
            QVERIFY(state->value(2).isNull());
            state->finish();
        }
        if (target >= 10) {
            // Version 10 added each pose's bar: NULL for the old rows (all on the session's bar).
            auto bars = db->run(u"SELECT count(*) FROM measurements WHERE bar_nominal_mm IS NOT NULL"_s);
            QVERIFY(bars && bars->next());
            QCOMPARE(bars->value(0).toInt(), 0);
            bars->finish();
        }
        if (target >= 11) {
            // Version 11 added the bars of a session's plan: '' for the old sessions (one bar).
            auto bars = db->run(u"SELECT count(*) FROM sessions WHERE plan_bars_mm <> ''"_s);
            QVERIFY(bars && bars->next());
            QCOMPARE(bars->value(0).toInt(), 0);
            bars->finish();
        }
        if (target >= 3) {
            auto moved = db->run(u"SELECT count(*) FROM session_notes"_s);
            QVERIFY(moved && moved->next());
            QCOMPARE(moved->value(0).toInt(), 3);
        }
    }

    HC_OPEN(db, path);
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    QCOMPARE(v1Content(db), original);
    verifyV1Data(db);
    auto check = db.run(u"PRAGMA integrity_check"_s);
    QVERIFY(check && check->next());
    QCOMPARE(check->value(0).toString(), u"ok"_s);
}

void TestMigrations::stepwise()
{
    HC_SCRATCH_DATABASE(scratch);
    for (int version = 1; version <= Database::kSchemaVersion; ++version) {
        Database::Options options;
        options.targetVersion = version;
        auto db = Database::open(scratch.location(), options);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QCOMPARE(*db->schemaVersion(), version);
        if (version == 1)
            QVERIFY(insertV1Data(*db));
        if (version == 2)
            QVERIFY(insertV2Data(*db));
    }
    HC_OPEN(db, scratch.location());
    verifyV1Data(db);
    // Version 4 stored the roles the version-2 tests had by their calibration_id.
    const auto calibration = SessionRepository(db).list()->front().latestCalibrationId;
    QVERIFY(calibration);
    auto pair = CircularTestRepository(db).pairForCalibration(*calibration);
    QVERIFY2(pair, pair ? "" : qPrintable(pair.error().message));
    QVERIFY(pair->before && pair->after);
    QCOMPARE(pair->before->label, u"before"_s);
    QCOMPARE(pair->after->label, u"after"_s);
    QCOMPARE(pair->after->figures.G_um, 2.5);
    QCOMPARE(pair->after->trace.samples.size(), std::size_t(4));
    // Version 9: the calibration an "after" test verifies is verified.
    QCOMPARE(CalibrationRepository(db).get(*calibration)->state, CalibrationState::Verified);
}

void TestMigrations::v7CalibrationsGetTheirState()
{
    // A version-7 database with two calibrations of one session, one verified by an "after"
    // test and one not, and a "before" test: after the upgrade the first is verified, the
    // second identified, and every version-7 column reads as it was.
    HC_SCRATCH_DATABASE(scratch);
    QString original;
    qint64 verifiedId = 0, plainId = 0;
    {
        Database::Options v7;
        v7.targetVersion = 7;
        {
            Database::Options v1;
            v1.targetVersion = 1;
            auto db = Database::open(scratch.location(), v1);
            QVERIFY2(db, db ? "" : qPrintable(db.error().message));
            QVERIFY(insertV1Data(*db));
        }
        auto db = Database::open(scratch.location(), v7);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QCOMPARE(*db->schemaVersion(), 7);
        QVERIFY(insertV2Data(*db)); // the "after" test verifies the newest calibration: the v1 one
        auto ids = db->run(u"SELECT max(id) FROM calibrations"_s);
        QVERIFY(ids && ids->next());
        verifiedId = ids->value(0).toLongLong();
        ids->finish();
        auto copied = db->insert(u"INSERT INTO calibrations (session_id, created, software_version, estimate, sigma, stage1_rank, "
                                 "stage2_rank, stage1_rms_um, stage2_rms_um, report_json) SELECT session_id, created, '0.9.0', estimate, "
                                 "sigma, stage1_rank, stage2_rank, stage1_rms_um, stage2_rms_um, report_json FROM calibrations WHERE id = ?"_s,
                                 {verifiedId});
        QVERIFY2(copied, copied ? "" : qPrintable(copied.error().message));
        plainId = *copied;
        original = v1Content(*db);
    }
    HC_OPEN(db, scratch.location());
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    QCOMPARE(v1Content(db), original);
    CalibrationRepository calibrations(db);
    QCOMPARE(calibrations.get(verifiedId)->state, CalibrationState::Verified);
    QCOMPARE(calibrations.get(plainId)->state, CalibrationState::Identified);
    QVERIFY(calibrations.get(plainId)->stateReason.isEmpty());
    // And the upgraded calibrations take the transitions as new ones do.
    QCOMPARE(calibrations.apply(plainId, CalibrationEvent::CompensationExported).value(), CalibrationState::CompensationExported);
    QVERIFY(!calibrations.apply(verifiedId, CalibrationEvent::Rejected));
    QCOMPARE(calibrations.apply(verifiedId, CalibrationEvent::Rejected, u"bar length wrong"_s).value(), CalibrationState::Rejected);
}

void TestMigrations::eachStepIsOneTransaction()
{
    // The step to version 3 creates session_notes, moves the notes into it and then clears
    // sessions.notes_text. A trigger makes that last statement fail, after the table was created
    // and filled: all of the step must be rolled back, leaving version 2 exactly as it was.
    HC_SCRATCH_DATABASE(scratch);
    const bool pg = backend == u"postgresql";
    {
        Database::Options v1;
        v1.targetVersion = 1;
        auto db = Database::open(scratch.location(), v1);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(insertV1Data(*db));
    }
    {
        Database::Options v2;
        v2.targetVersion = 2;
        auto db = Database::open(scratch.location(), v2);
        QVERIFY(db);
        if (pg) {
            QVERIFY(db->executeFixed(u"CREATE FUNCTION hc_test_block() RETURNS trigger LANGUAGE plpgsql AS "
                                     "$$ BEGIN RAISE EXCEPTION 'blocked by the test'; END $$"_s));
            QVERIFY(db->executeFixed(u"CREATE TRIGGER block_notes_move BEFORE UPDATE OF notes_text ON sessions "
                                     "FOR EACH ROW EXECUTE FUNCTION hc_test_block()"_s));
        } else {
            QVERIFY(db->executeFixed(u"CREATE TRIGGER block_notes_move BEFORE UPDATE OF notes_text ON sessions "
                                     "BEGIN SELECT RAISE(ABORT, 'blocked by the test'); END"_s));
        }
    }
    const auto failed = Database::open(scratch.location());
    QVERIFY(!failed);
    QVERIFY2(failed.error().message.contains(u"from schema version 2"_s), qPrintable(failed.error().message));
    QVERIFY(failed.error().message.contains(u"nothing was changed"_s));
    QVERIFY2(failed.error().message.contains(u"blocked by the test"_s), qPrintable(failed.error().message)); // it failed mid-step
    if (!pg) {
        // The copy made before the first step holds version 2 as it was.
        const QString backup = scratch.location() + u".bak-v2"_s;
        QVERIFY2(QFile::exists(backup), qPrintable(backup));
        Database::Options asIs;
        asIs.targetVersion = 2;
        asIs.readOnly = true;
        auto copy = Database::open(backup, asIs);
        QVERIFY2(copy, copy ? "" : qPrintable(copy.error().message));
        QCOMPARE(*copy->schemaVersion(), 2);
        auto notes = copy->run(u"SELECT notes_text FROM sessions"_s);
        QVERIFY(notes && notes->next());
        QCOMPARE(notes->value(0).toString(), u"note: first run\noperator: M. Müller\nempty: \n"_s);
    }

    Database::Options v2;
    v2.targetVersion = 2;
    {
        auto db = Database::open(scratch.location(), v2);
        QVERIFY(db);
        QCOMPARE(*db->schemaVersion(), 2);
        // The table the step created and filled before it failed is gone again.
        auto created = db->run(pg ? u"SELECT count(*) FROM information_schema.tables WHERE table_name = 'session_notes'"_s
                                  : u"SELECT count(*) FROM sqlite_master WHERE name = 'session_notes'"_s);
        QVERIFY(created && created->next());
        QCOMPARE(created->value(0).toInt(), 0);
        created->finish();
        auto notes = db->run(u"SELECT notes_text FROM sessions"_s);
        QVERIFY(notes && notes->next());
        QCOMPARE(notes->value(0).toString(), u"note: first run\noperator: M. Müller\nempty: \n"_s);
        notes->finish();
        QVERIFY(db->executeFixed(pg ? u"DROP TRIGGER block_notes_move ON sessions"_s : u"DROP TRIGGER block_notes_move"_s));
    }
    // Without the obstacle the same database upgrades with nothing lost.
    HC_OPEN(db, scratch.location());
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    verifyV1Data(db);
}


void TestMigrations::tolerancesFromVersion7()
{
    // A version-7 database (its profiles without limits or pitch) upgrades to version 8: the
    // profiles read back with no limit and the 10 mm pitch, and then keep what a user sets.
    HC_SCRATCH_DATABASE(scratch);
    QVERIFY(!Database::expectedTables(7).value(u"profiles"_s).contains(u"tolerances"_s));
    QVERIFY(Database::expectedTables(8).value(u"profiles"_s).contains(u"tolerances"_s));
    QVERIFY(Database::expectedTables(8).value(u"profiles"_s).contains(u"screw_pitch_mm"_s));
    {
        Database::Options v7;
        v7.targetVersion = 1;
        auto db = Database::open(scratch.location(), v7);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(insertV1Data(*db));
        QVERIFY(db->migrate(7));
        QCOMPARE(*db->schemaVersion(), 7);
        QVERIFY(!db->run(u"SELECT tolerances FROM profiles"_s).has_value());
    }
    qint64 id = 0;
    {
        HC_OPEN(db, scratch.location());
        QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
        ProfileRepository repo(db);
        auto profile = repo.findByName(u"Workshop 7 (v1)"_s);
        QVERIFY2(profile, profile ? "" : qPrintable(profile.error().message));
        QVERIFY(profile->tolerances.empty());
        QCOMPARE(profile->screwPitchMm, 10.0);
        QCOMPARE(profile->geometry.ra, 600.5); // nothing else changed
        id = profile->id;
        profile->tolerances.G_bidirectional_um = 9.5;
        profile->tolerances.backlash = {1.0, 1.0, 1.0, std::nullopt, 20.0};
        profile->screwPitchMm = 4;
        QVERIFY(repo.update(*profile));
    }
    HC_OPEN(db, scratch.location());
    const auto back = ProfileRepository(db).get(id);
    QVERIFY2(back, back ? "" : qPrintable(back.error().message));
    QCOMPARE(back->tolerances.G_bidirectional_um, std::optional(9.5));
    QCOMPARE(back->tolerances.backlash[4], std::optional(20.0));
    QVERIFY(!back->tolerances.backlash[3] && !back->tolerances.G_um);
    QCOMPARE(back->screwPitchMm, 4.0);
    QCOMPARE(back->ballbar.model, u"QC20-W"_s);
    const auto prototype = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName));
    QVERIFY(prototype && prototype->tolerances.empty()); // the other profile keeps no limit
}

void TestMigrations::barsFromVersion9()
{
    // A version-9 database upgrades to version 10: its sessions' poses have no bar of their own
    // (they are on the session's bar), and a session on several bars keeps each pose's.
    HC_SCRATCH_DATABASE(scratch);
    QVERIFY(!Database::expectedTables(9).value(u"measurements"_s).contains(u"bar_nominal_mm"_s));
    QVERIFY(Database::expectedTables(10).value(u"measurements"_s).contains(u"bar_nominal_mm"_s));
    {
        Database::Options v1;
        v1.targetVersion = 1;
        auto db = Database::open(scratch.location(), v1);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(insertV1Data(*db));
        QVERIFY(db->migrate(9));
        QCOMPARE(*db->schemaVersion(), 9);
        QVERIFY(!db->run(u"SELECT bar_nominal_mm FROM measurements"_s).has_value());
    }
    HC_OPEN(db, scratch.location());
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    SessionRepository sessions(db);
    const auto list = sessions.list();
    QVERIFY(list && !list->isEmpty());
    auto old = sessions.get(list->front().id);
    QVERIFY2(old, old ? "" : qPrintable(old.error().message));
    QVERIFY(!old->rows.isEmpty());
    for (const MeasurementRow& r : old->rows)
        QVERIFY(!r.measurement.barNominalMm);
    // A new session on two bars, and the old one copied with its poses on the session's bar.
    SessionRecord mixed = *old;
    mixed.id = 0;
    for (qsizetype i = 0; i < mixed.rows.size(); ++i)
        mixed.rows[i].measurement.barNominalMm = i % 2 ? 300.0 : 100.0;
    const auto id = sessions.add(mixed);
    QVERIFY2(id, id ? "" : qPrintable(id.error().message));
    const auto back = sessions.get(*id);
    QVERIFY2(back, back ? "" : qPrintable(back.error().message));
    QCOMPARE(back->rows.size(), mixed.rows.size());
    for (qsizetype i = 0; i < back->rows.size(); ++i)
        QCOMPARE(back->rows[i].measurement.barNominalMm, std::optional(i % 2 ? 300.0 : 100.0));
    QCOMPARE(sessions.get(old->id)->rows.front().measurement.barNominalMm, std::nullopt);
}

void TestMigrations::planBarsAndMachineSourceFromVersion10()
{
    // A version-10 database upgrades to version 11: its sessions read as before (the imported
    // one imported, its plan on one bar), and a session measured on the machine with a plan
    // across three bars is stored as such ('machine', the bars) next to them.
    HC_SCRATCH_DATABASE(scratch);
    QVERIFY(!Database::expectedTables(10).value(u"sessions"_s).contains(u"plan_bars_mm"_s));
    QVERIFY(Database::expectedTables(11).value(u"sessions"_s).contains(u"plan_bars_mm"_s));
    {
        Database::Options v1;
        v1.targetVersion = 1;
        auto db = Database::open(scratch.location(), v1);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(insertV1Data(*db));
        QVERIFY(db->migrate(10));
        QCOMPARE(*db->schemaVersion(), 10);
        QVERIFY(!db->run(u"SELECT plan_bars_mm FROM sessions"_s).has_value());
    }
    HC_OPEN(db, scratch.location());
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    SessionRepository sessions(db);
    const auto list = sessions.list();
    QVERIFY(list && !list->isEmpty());
    QVERIFY2(list->front().source.startsWith(u"imported: "_s), qPrintable(list->front().source));
    auto old = sessions.get(list->front().id);
    QVERIFY2(old, old ? "" : qPrintable(old.error().message));
    QCOMPARE(old->source.kind, SessionSource::Kind::Imported);
    QVERIFY(old->planning.barsMm.isEmpty());

    SessionRecord machine = *old;
    machine.id = 0;
    machine.source = {};
    machine.source.kind = SessionSource::Kind::Machine;
    machine.source.fileName = u"m.csv + b-100.csv + b-300.csv"_s;
    machine.source.sha256 = u"0123456789abcdef"_s.repeated(4);
    machine.planning.plan = u"optimal"_s;
    machine.planning.barsMm = {100.0, 150.0, 300.5};
    const auto id = sessions.add(machine);
    QVERIFY2(id, id ? "" : qPrintable(id.error().message));
    const auto back = sessions.get(*id);
    QVERIFY2(back, back ? "" : qPrintable(back.error().message));
    QCOMPARE(back->source.kind, SessionSource::Kind::Machine);
    QCOMPARE(back->source.fileName, machine.source.fileName);
    QCOMPARE(back->source.sha256, machine.source.sha256);
    QCOMPARE(back->planning.barsMm, (QList<double>{100.0, 150.0, 300.5}));
    QCOMPARE(back->planning.plan, u"optimal"_s);
    auto kind = db.run(u"SELECT source_kind, plan_bars_mm FROM sessions WHERE id = ?"_s, {*id});
    QVERIFY(kind && kind->next());
    QCOMPARE(kind->value(0).toString(), u"machine"_s);
    QCOMPARE(kind->value(1).toString(), u"100,150,300.5"_s);
    kind->finish();
    const auto after = sessions.list();
    QVERIFY(after && after->size() == list->size() + 1);
    QCOMPARE(after->back().source, u"machine: m.csv + b-100.csv + b-300.csv"_s);
    QCOMPARE(sessions.get(old->id)->source.kind, SessionSource::Kind::Imported); // the old one unchanged
    const auto found = sessions.findBySha256(machine.source.sha256);
    QVERIFY(found && *found == QList<qint64>{*id});
    // A damaged bar list is an error, never silently one bar.
    QVERIFY(db.run(u"UPDATE sessions SET plan_bars_mm = '100,x' WHERE id = ?"_s, {*id}));
    const auto damaged = sessions.get(*id);
    QVERIFY(!damaged);
    QVERIFY2(damaged.error().message.contains(u"the bars of its plan"_s), qPrintable(damaged.error().message));
}

QTEST_GUILESS_MAIN(TestMigrations)
#include "tst_migrations.moc"
