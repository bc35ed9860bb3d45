// Importers refuse malformed files with file, line and column, and a refused import changes
// nothing in the database (SQLite and PostgreSQL).

#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "storage/Sha256.h"
#include "tests/storage/StorageTestSupport.h"

#include <QCryptographicHash>
#include <QFile>
#include <QTest>
#include <QTemporaryDir>

#include <sys/stat.h>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

const QByteArray kHeader = "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n";
const QByteArray kMeta = "# centre_mm: 0,0,1500\n# ballbar_nominal_mm: 150\n";
const QByteArray kRow1 = "0.1,-2.3,74.6,-63.4,29.7,990.5,955.9,991.2,150.15\n";
const QByteArray kRow2 = "0.2,-2.4,62.3,-133.8,16.8,980.3,945.2,977.8,149.98\n";
const QByteArray kTraceMeta = "# centre_mm: 0,0,1550\n# radius_mm: 150\n# plane: XY\n";
const QByteArray kTraceHeader = "angle_deg,radial_deviation_um,direction\n";

QByteArray validTrace()
{
    QByteArray t = kTraceMeta + kTraceHeader;
    for (int k = 0; k < 36; ++k)
        t += QByteArray::number(k * 10) + ',' + QByteArray::number(0.1 * k) + ",ccw\n";
    return t;
}

/// The database content a refused import must not touch.
QList<qint64> counts(Database& db)
{
    QList<qint64> out;
    for (const QString& table : {u"profiles"_s, u"sessions"_s, u"measurements"_s, u"session_notes"_s, u"calibrations"_s, u"circular_tests"_s}) {
        auto q = db.run(u"SELECT count(*) FROM "_s + table);
        out.append(q && q->next() ? q->value(0).toLongLong() : -1);
    }
    return out;
}

ImportLimits smallLimits()
{
    ImportLimits l;
    l.maxBytes = 4096;
    l.maxMeasurements = 20;
    return l;
}

} // namespace

class TestImporters final : public QObject {
    Q_OBJECT
private slots:
    void refused_data();
    void refused();
    void acceptedAfterRefusals_data() { test::addBackendRows(); }
    void acceptedAfterRefusals();
    void checksumIsOfTheFileBytes();
    void checksumOfFilesIsOneStream();
    void assembledSessionIsMeasuredOnTheMachine();
    void notARegularFileRefused();
    void messagesStayShort();
    void unknownProfileMessage_data() { test::addBackendRows(); }
    void unknownProfileMessage();
    void failureMidWriteChangesNothing_data() { test::addBackendRows(); }
    void failureMidWriteChangesNothing();
    void sessionsOnSeveralBars();
    void sessionOnSeveralBarsRoundTrips_data() { test::addBackendRows(); }
    void sessionOnSeveralBarsRoundTrips();
};

void TestImporters::refused_data()
{
    QTest::addColumn<QString>("backend");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("line");        ///< expected line (0 = the whole file)
    QTest::addColumn<QByteArray>("cell"); ///< the text the column must point at ("" = whole row/file)
    QTest::addColumn<QString>("reason");

    struct Case {
        const char* name;
        const char* kind;
        QByteArray content;
        int line;
        QByteArray cell;
        QString reason;
    };
    QByteArray rowCells8 = "0.1,-2.3,74.6,-63.4,29.7,990.5,955.9,991.2\n";
    QByteArray longComment = "# " + QByteArray(5000, 'x') + '\n';
    QByteArray tooMany = kMeta + kHeader;
    for (int i = 0; i < 21; ++i)
        tooMany += QByteArray::number(i) + ",0,0,0,0,1000,1000,1000,150\n";
    const QList<Case> cases{
        {"session: empty", "session", "", 0, "", u"empty"_s},
        {"session: blank lines", "session", "\n  \n\t\n", 0, "", u"empty"_s},
        {"session: only metadata", "session", kMeta, 2, "", u"no header"_s},
        {"session: header, no rows", "session", kMeta + kHeader, 3, "", u"no data rows"_s},
        {"session: unknown column", "session", kMeta + QByteArray(kHeader).replace("d3_mm", "d4_mm") + kRow1, 3, "d4_mm", u"unknown column"_s},
        {"session: missing column", "session", kMeta + QByteArray(kHeader).replace(",length_mm", "") + rowCells8, 3, "", u"missing column"_s},
        {"session: repeated column", "session", kMeta + QByteArray(kHeader).replace("d2_mm", "d1_mm") + kRow1, 3, "d1_mm,d3", u"twice"_s},
        {"session: too few cells", "session", kMeta + kHeader + kRow1 + rowCells8, 5, "", u"cells"_s},
        {"session: NaN", "session", kMeta + kHeader + kRow1 + QByteArray(kRow2).replace("62.3", "nan"), 5, "nan", u"finite"_s},
        {"session: infinity", "session", kMeta + kHeader + QByteArray(kRow1).replace("990.5", "-inf") + kRow2, 4, "-inf", u"finite"_s},
        {"session: overflow", "session", kMeta + kHeader + QByteArray(kRow1).replace("955.9", "1e999") + kRow2, 4, "1e999", u"finite"_s},
        {"session: text in a cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", "74,6x") + kRow2, 4, "", u"cells"_s},
        {"session: unit suffix", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", "74.6mm") + kRow2, 4, "74.6mm", u"finite"_s},
        {"session: empty cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("-63.4", "") + kRow2, 4, ",29.7", u"empty cell"_s},
        {"session: duplicate rows", "session", kMeta + kHeader + kRow1 + kRow2 + kRow1, 6, "", u"line 6 repeats line 4"_s},
        {"session: zero length", "session", kMeta + kHeader + QByteArray(kRow1).replace("150.15", "0") + kRow2, 4, "0\n", u"positive"_s},
        {"session: bad centre", "session", "# centre_mm: 0,0\n" + kHeader + kRow1, 1, "", u"centre_mm"_s},
        {"session: missing centre", "session", "# ballbar_nominal_mm: 150\n" + kHeader + kRow1, 0, "", u"centre_mm"_s},
        {"session: bad bar length", "session", "# centre_mm: 0,0,1500\n# ballbar_nominal_mm: -3\n" + kHeader + kRow1, 2, "", u"ballbar_nominal_mm"_s},
        // A NUL byte is refused where it is: line and column.
        {"session: NUL byte", "session", kMeta + kHeader + kRow1 + QByteArray("\0", 1), 5, QByteArray("\0", 1), u"NUL"_s},
        {"session: NUL byte in a cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", QByteArray("74\0.6", 5)) + kRow2, 4,
         QByteArray("\0", 1), u"NUL"_s},
        {"session: NUL byte on the first line", "session", QByteArray("#\0", 2) + kMeta + kHeader + kRow1, 1, QByteArray("\0", 1), u"NUL"_s},
        // Columns count from the start of the line as it is in the file, leading blanks too.
        {"session: leading spaces", "session", kMeta + kHeader + "   " + QByteArray(kRow1).replace("74.6", "74.6mm") + kRow2, 4, "74.6mm",
         u"finite"_s},
        {"session: leading tab, blank before the cell", "session",
         kMeta + kHeader + "\t" + QByteArray(kRow1).replace("-63.4", "  x") + kRow2, 4, "x,", u"finite"_s},
        {"session: indented header", "session", kMeta + "  " + QByteArray(kHeader).replace("d3_mm", "d4_mm") + kRow1, 3, "d4_mm",
         u"unknown column"_s},
        {"session: over the size limit", "session", longComment + kMeta + kHeader + kRow1, 0, "", u"limit"_s},
        {"session: too many rows", "session", tooMany, 24, "", u"more than 20"_s},
        {"trace: empty", "trace", "", 0, "", u"empty"_s},
        {"trace: unknown direction", "trace", validTrace() + "5,0.1,up\n", 41, "up", u"ccw or cw"_s},
        {"trace: duplicate angle", "trace", validTrace() + "10,0.7,ccw\n", 41, "10,0.7", u"line 41 repeats line 6"_s},
        {"trace: same angle, other direction", "trace", validTrace() + "10,0.7,cw\n" + "10,0.8,cw\n", 42, "10,0.8", u"line 42 repeats line 41"_s},
        {"trace: NaN deviation", "trace", validTrace() + "5,NaN,cw\n", 41, "NaN", u"finite"_s},
        {"trace: deviation beyond radius", "trace", validTrace() + "5,150000,cw\n", 41, "150000", u"radius"_s},
        {"trace: missing radius", "trace", QByteArray(validTrace()).replace("# radius_mm: 150\n", ""), 0, "", u"radius_mm"_s},
        {"trace: unknown plane", "trace", QByteArray(validTrace()).replace("XY", "XZ"), 3, "", u"plane"_s},
        {"trace: unknown column", "trace", QByteArray(validTrace()).replace("direction\n", "dir\n"), 4, "dir", u"unknown column"_s},
    };
    for (const char* backend : {"sqlite", "postgresql"})
        for (const Case& c : cases)
            QTest::addRow("%s: %s", backend, c.name) << QString::fromLatin1(backend) << QString::fromLatin1(c.kind) << c.content
                                                     << c.line << c.cell << c.reason;
}

void TestImporters::refused()
{
    QFETCH(QString, kind);
    QFETCH(QByteArray, content);
    QFETCH(int, line);
    QFETCH(QByteArray, cell);
    QFETCH(QString, reason);
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profileId = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;
    const QList<qint64> before = counts(db);

    const QString path = scratch.filePath(u"input.csv"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(content);
    f.close();

    std::optional<StorageError> error;
    if (kind == u"session") {
        const auto imported = importSessionFile(db, path, profileId, {}, smallLimits());
        QVERIFY2(!imported, "a malformed session file was imported");
        error = imported.error();
    } else {
        auto record = readTraceForImport(path, smallLimits());
        QVERIFY2(!record, "a malformed trace file was accepted");
        error = fileRefused(record.error());
    }
    QCOMPARE(error->code, StorageError::Code::InvalidInput);
    QVERIFY(error->file);
    const FileError& where = *error->file;
    QVERIFY2(where.message.contains(reason, Qt::CaseInsensitive), qPrintable(where.toString()));
    QCOMPARE(where.file, path);
    QCOMPARE(where.line, line);
    if (!cell.isEmpty()) {
        const QByteArray text = content.split('\n').value(line - 1) + '\n';
        const int column = int(text.indexOf(cell)) + 1;
        QVERIFY(column > 0);
        QCOMPARE(where.column, column);
    }
    QVERIFY2(error->message.contains(path), qPrintable(error->message));
    QVERIFY(error->message.contains(u"nothing was stored"_s));
    QCOMPARE(counts(db), before);
}

void TestImporters::acceptedAfterRefusals()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profileId = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;
    const QString path = scratch.filePath(u"good.csv"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(kMeta + "# operator: J. Doe\n# note: after refusals\n" + kHeader + kRow1 + kRow2);
    f.close();
    const auto imported = importSessionFile(db, path, profileId, {}, smallLimits());
    QVERIFY2(imported, imported ? "" : qPrintable(imported.error().message));
    QCOMPARE(imported->measurements, 2);
    const auto s = SessionRepository(db).get(imported->sessionId);
    QCOMPARE(s->operatorName, u"J. Doe"_s); // from the metadata when --operator is not given
    QCOMPARE(s->notes.size(), 2);

    const QString trace = scratch.filePath(u"trace.csv"_s);
    QFile t(trace);
    QVERIFY(t.open(QIODevice::WriteOnly));
    t.write(validTrace());
    t.close();
    auto record = readTraceForImport(trace);
    QVERIFY(record);
    record->profileId = profileId;
    QVERIFY(CircularTestRepository(db).add(*record));
    QCOMPARE(CircularTestRepository(db).list()->front().sampleCount, 36);
}

void TestImporters::checksumIsOfTheFileBytes()
{
    // SHA-256 of "abc" (FIPS 180-2 test vector).
    QCOMPARE(sha256Hex("abc"), u"ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"_s);
    const auto a = sessionFromBytes(kMeta + kHeader + kRow1, u"a.csv"_s);
    const auto b = sessionFromBytes(kMeta + "# note: x\n" + kHeader + kRow1, u"a.csv"_s);
    QVERIFY(a && b);
    QCOMPARE(a->source.sha256, sha256Hex(kMeta + kHeader + kRow1));
    QVERIFY(a->source.sha256 != b->source.sha256);
}

void TestImporters::checksumOfFilesIsOneStream()
{
    // storage::sha256OfFiles (libcrypto) against Qt's own SHA-256 of the files' bytes joined:
    // an empty file, one across the 1 MiB read block, a small one; a missing file gives nothing.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QByteArray big((1 << 20) + 17, Qt::Uninitialized);
    for (qsizetype i = 0; i < big.size(); ++i)
        big[i] = static_cast<char>((i * 2654435761u) >> 13);
    const QList<QByteArray> contents{QByteArray(), big, QByteArrayLiteral("time_s,deviation_um\n0,1.5\n")};
    QStringList paths;
    QByteArray joined;
    for (int k = 0; k < contents.size(); ++k) {
        paths << dir.filePath(u"f%1"_s.arg(k));
        QFile f(paths.back());
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(contents[k]) == contents[k].size());
        joined += contents[k];
    }
    QCOMPARE(sha256OfFiles(paths), QString::fromLatin1(QCryptographicHash::hash(joined, QCryptographicHash::Sha256).toHex()));
    QCOMPARE(sha256OfFiles({paths[2]}), sha256Hex(contents[2]));
    QVERIFY(sha256OfFiles({paths[2], paths[1]}) != sha256OfFiles({paths[1], paths[2]}));
    QVERIFY(sha256OfFiles({paths[0], dir.filePath(u"missing"_s)}).isEmpty());
}

void TestImporters::assembledSessionIsMeasuredOnTheMachine()
{
    // A session `hybridcal assemble` wrote (its notes name the recordings and their SHA-256) is
    // stored as measured on the machine, with the recordings' checksum; without the checksum, or
    // without the "assembled" note, it stays an import of its file.
    const QByteArray sha = "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08";
    const QByteArray notes = "# source: assembled from recordings\n# machine_log: m.csv\n# ballbar_log: b-100.csv\n"
                             "# ballbar_log: b-300.csv\n# recordings_sha256: " + sha + "\n";
    const auto machine = sessionFromBytes(kMeta + notes + kHeader + kRow1, u"s.csv"_s);
    QVERIFY2(machine, machine ? "" : qPrintable(machine.error().toString()));
    QCOMPARE(machine->source.kind, SessionSource::Kind::Machine);
    QCOMPARE(machine->source.fileName, u"m.csv + b-100.csv + b-300.csv"_s);
    QCOMPARE(machine->source.sha256, QString::fromLatin1(sha));
    const auto badSha = sessionFromBytes(kMeta + QByteArray(notes).replace(sha, "xyz") + kHeader + kRow1, u"s.csv"_s);
    const auto notAssembled = sessionFromBytes(kMeta + QByteArray(notes).replace("assembled from recordings", "by hand") + kHeader + kRow1,
                                               u"s.csv"_s);
    for (const auto* imported : {&badSha, &notAssembled}) {
        QVERIFY(imported->has_value());
        QCOMPARE((*imported)->source.kind, SessionSource::Kind::Imported);
        QCOMPARE((*imported)->source.fileName, u"s.csv"_s);
    }
    const auto noShaWithRows = sessionFromBytes(kMeta + QByteArray(notes).replace("# recordings_sha256: " + sha + "\n", "") + kHeader + kRow1,
                                                u"s.csv"_s);
    QVERIFY(noShaWithRows);
    QCOMPARE(noShaWithRows->source.kind, SessionSource::Kind::Imported);
    QCOMPARE(noShaWithRows->source.sha256, sha256Hex(kMeta + QByteArray(notes).replace("# recordings_sha256: " + sha + "\n", "") + kHeader + kRow1));
}

void TestImporters::notARegularFileRefused()
{
    // A FIFO would block the reader for ever; a folder is no file either.
    QTemporaryDir dir;
    const QString fifo = dir.filePath(u"pipe.csv"_s);
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    for (const QString& path : {fifo, dir.path()}) {
        const auto session = readSessionForImport(path);
        QVERIFY(!session);
        QVERIFY2(session.error().message.contains(u"not a regular file"_s) || session.error().message.contains(u"folder"_s),
                 qPrintable(session.error().toString()));
        QVERIFY(!readTraceForImport(path));
    }
}

void TestImporters::messagesStayShort()
{
    // A huge or hostile cell is quoted cut to about 60 characters, on one line, without control
    // characters: the message is for a terminal or a dialog, not an echo of the file.
    QTemporaryDir dir;
    const QByteArray huge(10 * 1024 * 1024, 'x');
    const QByteArray hostile = "\x1b[31mred\rback\x7f\u2028" + QByteArray(200, 'y');
    struct Case {
        const char* name;
        const char* kind;
        QByteArray content;
    };
    const QList<Case> cases{
        {"10 MB quoted cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", "\"" + huge + "\"") + kRow2},
        {"10 MB cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", huge) + kRow2},
        {"10 MB column name", "session", kMeta + QByteArray(kHeader).replace("d3_mm", huge) + kRow1},
        {"10 MB centre", "session", "# centre_mm: 0,0," + huge + "\n" + kHeader + kRow1},
        {"10 MB bar length", "session", "# centre_mm: 0,0,1500\n# ballbar_nominal_mm: " + huge + "\n" + kHeader + kRow1},
        {"control characters in a cell", "session", kMeta + kHeader + QByteArray(kRow1).replace("74.6", hostile) + kRow2},
        {"10 MB direction", "trace", validTrace() + "5,0.1," + huge + "\n"},
        {"control characters in the plane", "trace", QByteArray(validTrace()).replace("# plane: XY", "# plane: " + hostile)},
    };
    for (const Case& c : cases) {
        const QString path = dir.filePath(u"input.csv"_s);
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(f.write(c.content), c.content.size());
        f.close();
        const QString message = qstrcmp(c.kind, "session") == 0 ? readSessionForImport(path).error().toString()
                                                                 : readTraceForImport(path).error().toString();
        const QString text = message.left(300);
        QVERIFY2(message.size() < path.size() + 200, qPrintable(u"%1: %2 characters: %3"_s.arg(QLatin1StringView(c.name)).arg(message.size()).arg(text)));
        QVERIFY2(message.contains(u"…"_s), qPrintable(text));
        for (const QChar ch : message)
            QVERIFY2(ch.category() != QChar::Other_Control && ch.category() != QChar::Other_Format && ch != QChar::LineSeparator,
                     qPrintable(u"%1: control character U+%2 in: %3"_s.arg(QLatin1StringView(c.name)).arg(int(ch.unicode()), 4, 16, QLatin1Char('0')).arg(text)));
    }
}

void TestImporters::unknownProfileMessage()
{
    // The name asked for may be anything pasted; the profiles held may be many: one short line,
    // a few names, no control characters.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    ProfileRepository profiles(db);
    auto paper = profiles.findByName(QString::fromUtf16(kPaperPrototypeName));
    QVERIFY(paper);
    for (int i = 0; i < 11; ++i) {
        MachineProfile p = *paper;
        p.name = u"Machine %1\twith a name that is long enough to need cutting when it is shown"_s.arg(i);
        QVERIFY2(profiles.add(p), "profile not added");
    }
    const QString asked = u"line one\nline two\x1b[2J"_s + QString(5000, u'z');
    const auto missing = profiles.findByName(asked);
    QVERIFY(!missing);
    QCOMPARE(missing.error().code, StorageError::Code::NotFound);
    const QString message = missing.error().message;
    QVERIFY2(message.size() < 600, qPrintable(message.left(700)));
    QVERIFY2(message.contains(u"and 7 more"_s), qPrintable(message)); // 12 held, 5 shown
    QVERIFY2(message.contains(u"line one?line two?[2Jzzz"_s), qPrintable(message));
    for (const QChar ch : message)
        QVERIFY2(ch.category() != QChar::Other_Control, qPrintable(message));
}

void TestImporters::failureMidWriteChangesNothing()
{
    // A valid file whose write fails half-way (a trigger refuses the 10th measurement row, as a
    // full disk or a lost server would): the session row and the first 9 measurements are
    // already written in the transaction and must all be rolled back.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profileId = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;
    const bool pg = backend == u"postgresql";
    if (pg) {
        QVERIFY(db.executeFixed(u"CREATE FUNCTION hc_test_fail_10th() RETURNS trigger LANGUAGE plpgsql AS "
                                "$$ BEGIN IF NEW.idx = 9 THEN RAISE EXCEPTION 'disk full (test)'; END IF; RETURN NEW; END $$"_s));
        QVERIFY(db.executeFixed(u"CREATE TRIGGER fail_10th BEFORE INSERT ON measurements FOR EACH ROW EXECUTE FUNCTION hc_test_fail_10th()"_s));
    } else {
        QVERIFY(db.executeFixed(u"CREATE TRIGGER fail_10th BEFORE INSERT ON measurements WHEN NEW.idx = 9 "
                                "BEGIN SELECT RAISE(ABORT, 'disk full (test)'); END"_s));
    }
    const QList<qint64> before = counts(db);
    QByteArray content = kMeta + "# note: written half-way\n" + kHeader;
    for (int i = 0; i < 20; ++i)
        content += QByteArray::number(0.01 * i) + ",-2.3,74.6,-63.4,29.7,990.5,955.9,991.2,150.15\n";
    const QString path = scratch.filePath(u"half.csv"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    QVERIFY(sessionFromBytes(content, path)); // the file itself is valid

    const auto imported = importSessionFile(db, path, profileId);
    QVERIFY2(!imported, "the import succeeded despite the failing write");
    QVERIFY2(imported.error().message.contains(u"disk full (test)"_s), qPrintable(imported.error().message));
    QCOMPARE(counts(db), before);

    // The connection is usable afterwards, and the same file imports once the obstacle is gone.
    QVERIFY(db.executeFixed(pg ? u"DROP TRIGGER fail_10th ON measurements"_s : u"DROP TRIGGER fail_10th"_s));
    const auto again = importSessionFile(db, path, profileId);
    QVERIFY2(again, again ? "" : qPrintable(again.error().message));
    QCOMPARE(again->measurements, 20);
    QCOMPARE(counts(db)[2], before[2] + 20);
}

void TestImporters::sessionsOnSeveralBars()
{
    // The per-pose bar column (issue 9): optional, strict, written back; without it every
    // pose is on the session's ballbar_nominal_mm.
    const QByteArray head = "# centre_mm: 0,0,1500\n# ballbar_nominal_mm: 150\n";
    const QByteArray header = "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm";
    auto parse = [&](const QByteArray& text) { return parseSession(text, u"s.csv"_s); };
    const auto old = parse(head + header + "\n1,2,1000,4,5,1000,1001,1002,150.001\n");
    QVERIFY(old);
    QVERIFY(!old->measurements[0].barNominalMm);
    QVERIFY(!formatSession(*old).contains(",bar_nominal_mm")); // the column, not ballbar_nominal_mm
    const auto mixed = parse(head + "bar_nominal_mm," + header + ",length_std_um,samples\n300,1,2,1000,4,5,1000,1001,1002,300.001,0.1,9\n"
                             "100,1,2,1000,4,6,1000,1001,1002,100.002,0.2,8\n");
    QVERIFY2(mixed, mixed ? "" : qPrintable(mixed.error().toString()));
    QCOMPARE(mixed->measurements[0].barNominalMm, std::optional(300.0));
    QCOMPARE(mixed->measurements[1].barNominalMm, std::optional(100.0));
    const QByteArray written = formatSession(*mixed);
    QVERIFY(written.contains(header + ",length_std_um,samples,bar_nominal_mm\n"));
    const auto again = parse(written);
    QVERIFY(again);
    QCOMPARE(again->measurements[1].barNominalMm, std::optional(100.0));
    QCOMPARE(formatSession(*again), written);
    // Some poses with a bar, some without (rows stored before or by hand): no bar is lost, the
    // others are written on the session's bar and read back so.
    model::MeasurementSession partly = *again;
    partly.measurements[0].barNominalMm.reset();
    const auto partlyBack = parse(formatSession(partly));
    QVERIFY(partlyBack);
    QCOMPARE(partlyBack->measurements[0].barNominalMm, std::optional(150.0));
    QCOMPARE(partlyBack->measurements[1].barNominalMm, std::optional(100.0));
    const auto zero = parse(head + header + ",bar_nominal_mm\n1,2,1000,4,5,1000,1001,1002,150.001,0\n");
    QVERIFY(!zero);
    QCOMPARE(zero.error().toString(), u"s.csv:4:37: column 'bar_nominal_mm': the ball-bar's nominal length must be positive"_s);
    const auto text = parse(head + header + ",bar_nominal_mm\n1,2,1000,4,5,1000,1001,1002,150.001,long\n");
    QVERIFY(!text);
    QVERIFY(text.error().toString().startsWith(u"s.csv:4:37: "_s));
}

void TestImporters::sessionOnSeveralBarsRoundTrips()
{
    // Stored with each pose's bar (schema 10) and exported with it, numerically identical.
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profileId = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;
    const QString path = scratch.filePath(u"bars.csv"_s), out = scratch.filePath(u"bars-out.csv"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# centre_mm: 0,0,1500\n# ballbar_nominal_mm: 100\n"
            "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm,bar_nominal_mm\n"
            "1,2,1000,4,5,1000,1001,1002,300.001,300\n1,2,1000,4,6,1000,1001,1002,100.002,100\n");
    f.close();
    const auto imported = importSessionFile(db, path, profileId);
    QVERIFY2(imported, imported ? "" : qPrintable(imported.error().message));
    const auto stored = SessionRepository(db).get(imported->sessionId);
    QVERIFY(stored);
    QCOMPARE(stored->rows[0].measurement.barNominalMm, std::optional(300.0));
    QCOMPARE(stored->rows[1].measurement.barNominalMm, std::optional(100.0));
    QVERIFY(exportSessionFile(db, imported->sessionId, out));
    const auto back = readSessionFile(out);
    QVERIFY2(back, back ? "" : qPrintable(back.error().toString()));
    QCOMPARE(back->measurements.size(), std::size_t{2});
    QCOMPARE(back->measurements[0].barNominalMm, std::optional(300.0));
    QCOMPARE(back->measurements[1].barNominalMm, std::optional(100.0));
    QCOMPARE(back->measurements[0].length, 300.001);
    QCOMPARE(back->nominalLength, 100.0);
}

QTEST_GUILESS_MAIN(TestImporters)
#include "tst_importers.moc"
