// The storage commands end to end: build/bin/hybridcal import, sessions, export, import-trace,
// profiles, run as a separate process on a scratch database.

#include "storage/NumberFormat.h"
#include "storage/SessionFile.h"
#include "tests/ProcessRunner.h"
#include "storage/TraceFile.h"
#include "tests/storage/StorageTestSupport.h"
#include "tests/storage/TraceSamples.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

using Run = test::ProcessResult;
/// Without $HYBRIDCAL_DB (ProcessOptions' default): every command names its --db.
Run hybridcal(const QStringList& arguments) { return test::runProcess(arguments); }

} // namespace

class TestCli final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY2(QFile::exists(test::hybridcalExecutable()), qPrintable(test::hybridcalExecutable() + u" is not built"_s)); }
    void importExportRoundTrip_data() { test::addBackendRows(); }
    void importExportRoundTrip();
    void refusals();
    void foreignTraceImport();
    void databaseLocation();
};

void TestCli::importExportRoundTrip()
{
    HC_SCRATCH_DATABASE(scratch);
    const QString db = scratch.location();
    const QString input = test::testDataPath(u"reference/session-paper-32.csv"_s);

    if (backend == u"sqlite") {
        // Only an import creates a new database file.
        const Run none = hybridcal({u"profiles"_s, u"--db"_s, db});
        QCOMPARE(none.exitCode, 2);
        QVERIFY2(none.err.contains(u"no HybridCal database at "_s + db + u"; check --db"_s), qPrintable(none.err));
        QVERIFY(!QFile::exists(db));
    }

    const Run imported = hybridcal({u"import"_s, input, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--operator"_s, u"QA"_s, u"--db"_s, db});
    QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
    QCOMPARE(imported.json()[u"measurements"_s].toInt(), 32);
    const qint64 id = imported.json()[u"session_id"_s].toInteger();
    QVERIFY(id > 0);

    const Run profiles = hybridcal({u"profiles"_s, u"--db"_s, db});
    QCOMPARE(profiles.exitCode, 0);
    QCOMPARE(profiles.list().first()[u"name"_s].toString(), u"Paper prototype (Table 3)"_s);
    QCOMPARE(profiles.list().first()[u"geometry"_s][u"stroke_mm"_s].toDouble(), 800.0);

    const Run sessions = hybridcal({u"sessions"_s, u"--db"_s, db});
    QCOMPARE(sessions.exitCode, 0);
    const QJsonObject first = sessions.list().first().toObject();
    QCOMPARE(first[u"id"_s].toInteger(), id);
    QCOMPARE(first[u"measurements"_s].toInt(), 32);
    QCOMPARE(first[u"operator"_s].toString(), u"QA"_s);
    QCOMPARE(first[u"source"_s].toString(), u"imported: session-paper-32.csv"_s);
    QVERIFY(first[u"latest_calibration"_s].isNull());

    const QString out = scratch.filePath(u"exported.csv"_s);
    const Run exported = hybridcal({u"export"_s, u"--session"_s, QString::number(id), u"--out"_s, out, u"--db"_s, db});
    QVERIFY2(exported.exitCode == 0, qPrintable(exported.err));
    const auto a = storage::readSessionFile(input);
    const auto b = storage::readSessionFile(out);
    QVERIFY(a && b);
    QCOMPARE(b->centre, a->centre);
    QCOMPARE(b->nominalLength, a->nominalLength);
    QCOMPARE(b->measurements.size(), a->measurements.size());
    for (std::size_t i = 0; i < a->measurements.size(); ++i) {
        QCOMPARE(b->measurements[i].encodersDeg, a->measurements[i].encodersDeg);
        QCOMPARE(b->measurements[i].actuators, a->measurements[i].actuators);
        QCOMPARE(b->measurements[i].length, a->measurements[i].length);
    }

    const QString trace = scratch.filePath(u"trace.csv"_s);
    QVERIFY(storage::writeTraceFile(trace, test::syntheticTrace(360)));
    const Run stored = hybridcal({u"import-trace"_s, trace, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--db"_s, db});
    QVERIFY2(stored.exitCode == 0, qPrintable(stored.err));
    QVERIFY(stored.json()[u"test_id"_s].toInteger() > 0);
    QCOMPARE(stored.json()[u"samples"_s].toInt(), 720);
    QVERIFY(stored.json()[u"G_um"_s].toDouble() > 1.0); // a 3 µm ellipse is not round
}

void TestCli::foreignTraceImport()
{
    QTemporaryDir dir;
    const QString profile = u"Paper prototype (Table 3)"_s;
    const model::CircularTrace native = test::syntheticTrace(360);
    const QString nativeFile = dir.filePath(u"native.csv"_s);
    QVERIFY(storage::writeTraceFile(nativeFile, native));
    const auto reread = storage::readTraceFile(nativeFile);
    QVERIFY(reread);
    // The same trace as another instrument exports it: two files (ccw, cw), tab-separated,
    // decimal comma, deviation in inch in the first column, two header lines.
    const QString ccw = dir.filePath(u"ccw.txt"_s), cw = dir.filePath(u"cw.txt"_s);
    for (const auto& [path, direction] : {std::pair(ccw, model::Direction::Ccw), std::pair(cw, model::Direction::Cw)}) {
        QByteArray text = "Exported by a ball-bar\nDeviation [in]\tAngle [deg]\n";
        for (const auto& sample : reread->samples) {
            if (sample.direction != direction)
                continue;
            QByteArray dev = storage::formatNumber(sample.deviationUm / 25400.0), angle = storage::formatNumber(sample.angleDeg);
            text += dev.replace('.', ',') + '\t' + angle.replace('.', ',') + '\n';
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    const QString centre = u"%1,%2,%3"_s.arg(native.centre.x()).arg(native.centre.y()).arg(native.centre.z());
    const QStringList mapping{u"--deviation-column"_s, u"1"_s, u"--angle-column"_s, u"2"_s, u"--delimiter"_s, u"tab"_s,
                              u"--decimal-comma"_s, u"--skip-lines"_s, u"2"_s, u"--unit"_s, u"inch"_s, u"--direction"_s, u"ccw"_s,
                              u"--second-file"_s, cw, u"--radius"_s, QString::number(native.radius), u"--centre"_s, centre};
    const QString db = dir.filePath(u"foreign.sqlite"_s);
    const Run a = hybridcal({u"import-trace"_s, nativeFile, u"--profile"_s, profile, u"--db"_s, db});
    QVERIFY2(a.exitCode == 0, qPrintable(a.err));
    const Run b = hybridcal(QStringList{u"import-trace"_s, ccw, u"--profile"_s, profile, u"--db"_s, db} + mapping);
    QVERIFY2(b.exitCode == 0, qPrintable(b.err));
    QCOMPARE(b.json()[u"samples"_s].toInt(), 720);
    QVERIFY(b.json()[u"test_id"_s].toInteger() != a.json()[u"test_id"_s].toInteger());
    for (const QString& key : {u"G_um"_s, u"G_bidirectional_um"_s, u"F_max_um"_s, u"F_min_um"_s, u"hysteresis_um"_s})
        QVERIFY2(std::abs(b.json()[key].toDouble() - a.json()[key].toDouble()) < 1e-6, qPrintable(key));

    // A cell that does not parse: exit 2 with file, line and column, nothing created.
    const QString fresh = dir.filePath(u"fresh.sqlite"_s);
    QFile bad(dir.filePath(u"bad.txt"_s));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("angle;dev\n0;1\n10;  1.5\n");
    bad.close();
    const Run refused = hybridcal({u"import-trace"_s, bad.fileName(), u"--profile"_s, profile, u"--db"_s, fresh, u"--deviation-column"_s,
                                   u"2"_s, u"--delimiter"_s, u"semicolon"_s, u"--decimal-comma"_s, u"--skip-lines"_s, u"1"_s,
                                   u"--direction"_s, u"cw"_s});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(bad.fileName() + u":3:6: deviation column 2: '1.5' is not a number with a decimal comma"_s), qPrintable(refused.err));
    QVERIFY(!QFile::exists(fresh));
    // A mapping option without --deviation-column, and an impossible mapping, are refused.
    const Run noMapping = hybridcal({u"import-trace"_s, nativeFile, u"--profile"_s, profile, u"--db"_s, fresh, u"--unit"_s, u"mm"_s});
    QCOMPARE(noMapping.exitCode, 2);
    QVERIFY2(noMapping.err.contains(u"--unit reads another instrument's layout"_s), qPrintable(noMapping.err));
    const Run impossible = hybridcal({u"import-trace"_s, ccw, u"--profile"_s, profile, u"--db"_s, fresh, u"--deviation-column"_s, u"1"_s,
                                      u"--decimal-comma"_s});
    QCOMPARE(impossible.exitCode, 2);
    QVERIFY2(impossible.err.contains(u"decimal comma"_s), qPrintable(impossible.err));
    QVERIFY(!QFile::exists(fresh));
}

void TestCli::refusals()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(u"cli.sqlite"_s);
    const QString bad = dir.filePath(u"bad.csv"_s);
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# centre_mm: 0,0,1500\ntheta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n"
            "0,0,0,0,0,1000,1000,nan,150\n");
    f.close();
    const Run refused = hybridcal({u"import"_s, bad, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--db"_s, db});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(bad + u":3:21"_s), qPrintable(refused.err));
    QVERIFY2(!QFile::exists(db), "a refused import created the database");

    // Commands other than the importers never create a database: a mistyped --db is an error.
    const QString typo = dir.filePath(u"typo.sqlite"_s);
    // One opener, one exit code: 2 (the user can correct it) for every command.
    const QString trace = dir.filePath(u"trace.csv"_s);
    QVERIFY(storage::writeTraceFile(trace, test::syntheticTrace(36)));
    for (const QStringList& command : {QStringList{u"sessions"_s}, QStringList{u"profiles"_s},
                                       QStringList{u"export"_s, u"--session"_s, u"1"_s, u"--out"_s, dir.filePath(u"y.csv"_s)},
                                       QStringList{u"calibrate"_s, u"--session"_s, u"1"_s},
                                       QStringList{u"import-trace"_s, trace, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--calibration"_s, u"1"_s}}) {
        const Run r = hybridcal(command + QStringList{u"--db"_s, typo});
        QVERIFY2(r.exitCode == 2, qPrintable(command.join(u' ') + u": "_s + r.err));
        QVERIFY2(r.err.contains(u"no HybridCal database at "_s + typo + u"; check --db"_s), qPrintable(r.err));
        QVERIFY2(!QFile::exists(typo), qPrintable(command.join(u' ') + u" created "_s + typo));
    }

    // A valid import is how a history starts.
    const Run started = hybridcal({u"import"_s, test::testDataPath(u"reference/session-paper-32.csv"_s), u"--profile"_s,
                                   u"Paper prototype (Table 3)"_s, u"--db"_s, db});
    QCOMPARE(started.exitCode, 0);
    QCOMPARE(hybridcal({u"sessions"_s, u"--db"_s, db}).list().size(), 1);

    const Run unknownProfile = hybridcal({u"import"_s, test::testDataPath(u"reference/session-paper-32.csv"_s), u"--profile"_s,
                                          u"nope"_s, u"--db"_s, db});
    QCOMPARE(unknownProfile.exitCode, 2);
    QVERIFY(unknownProfile.err.contains(u"no machine profile named 'nope'"_s));

    // Refused for an unknown profile before the database is created: no file, no folder.
    const QString fresh = dir.filePath(u"new/folder/fresh.sqlite"_s);
    for (const QString& command : {u"import"_s, u"import-trace"_s}) {
        const QString input = command == u"import"_s ? test::testDataPath(u"reference/session-paper-32.csv"_s) : dir.filePath(u"trace.csv"_s);
        if (command == u"import-trace"_s)
            QVERIFY(storage::writeTraceFile(input, test::syntheticTrace(36)));
        const Run r = hybridcal({command, input, u"--profile"_s, u"nope"_s, u"--db"_s, fresh});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(u"no machine profile named 'nope'"_s), qPrintable(r.err));
        QVERIFY2(!QFileInfo::exists(dir.filePath(u"new"_s)), qPrintable(command + u" for an unknown profile created folders"_s));
    }

    const Run missing = hybridcal({u"export"_s, u"--session"_s, u"77"_s, u"--out"_s, dir.filePath(u"x.csv"_s), u"--db"_s, db});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.contains(u"no session with id 77"_s));

    const Run notADatabase = hybridcal({u"sessions"_s, u"--db"_s, bad});
    QCOMPARE(notADatabase.exitCode, 2);
    QVERIFY2(notADatabase.err.contains(u"not a HybridCal database"_s), qPrintable(notADatabase.err));
    QCOMPARE(notADatabase.err.count(u'\n'), 1); // one line
}

void TestCli::databaseLocation()
{
    // Without --db: $HYBRIDCAL_DB names the database as --db does (a missing file is refused) …
    QTemporaryDir dir;
    test::ProcessOptions named;
    named.environment.insert(u"HYBRIDCAL_DB"_s, dir.filePath(u"named.sqlite"_s));
    const Run refused = test::runProcess({u"sessions"_s}, named);
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(u"no HybridCal database at "_s + dir.filePath(u"named.sqlite"_s)), qPrintable(refused.err));
    QVERIFY(!QFile::exists(dir.filePath(u"named.sqlite"_s)));
    // … and --db wins over it.
    const QString db = dir.filePath(u"given.sqlite"_s);
    QCOMPARE(test::runProcess({u"import"_s, test::testDataPath(u"reference/session-paper-32.csv"_s), u"--profile"_s,
                               u"Paper prototype (Table 3)"_s, u"--db"_s, db}, named).exitCode,
             0);
    QCOMPARE(test::runProcess({u"sessions"_s, u"--db"_s, db}, named).list().size(), 1);
    QVERIFY(!QFile::exists(dir.filePath(u"named.sqlite"_s)));

    // Neither: the built-in location in the application-data folder is created on first use, so
    // that a new workstation lists the prototype.
    test::ProcessOptions fresh;
    fresh.environment.insert(u"XDG_DATA_HOME"_s, dir.filePath(u"data"_s));
    fresh.environment.insert(u"HOME"_s, dir.filePath(u"home"_s));
    const Run profiles = test::runProcess({u"profiles"_s}, fresh);
    QVERIFY2(profiles.exitCode == 0, qPrintable(profiles.err));
    QCOMPARE(profiles.list().first()[u"name"_s].toString(), u"Paper prototype (Table 3)"_s);
    QVERIFY(QFile::exists(dir.filePath(u"data/HybridCal/HybridCal/hybridcal.sqlite"_s)));
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
