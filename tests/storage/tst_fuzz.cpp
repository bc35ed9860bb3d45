// Seeded random mutations of valid session and trace files through the importers: no crash,
// no hang, and no partial write (a refused input leaves the database as it was, an accepted
// one is stored whole).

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
#include <QTest>

#include <cstring>
#include <random>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

/// One random edit of the kinds that break real files: stray characters, lost or doubled
/// lines, cut-off files, special numbers.
void mutate(QByteArray& bytes, std::mt19937_64& rng)
{
    auto pick = [&](qsizetype n) { return n <= 0 ? qsizetype(0) : qsizetype(rng() % quint64(n)); };
    static const char* const tokens[] = {"nan", "inf", "-inf", "1e999", "", ",", "\n", "#", "# centre_mm: 1,2", "ccw", "cw",
                                         "-0", "0x1p3", " ", "\r\n", "1e-320", "\xEF\xBB\xBF", "length_mm", ":", "\0"};
    switch (rng() % 8) {
    case 0: // flip a byte
        if (!bytes.isEmpty())
            bytes[pick(bytes.size())] = char(rng() & 0xff);
        break;
    case 1: { // insert a token
        const char* t = tokens[rng() % std::size(tokens)];
        bytes.insert(pick(bytes.size() + 1), QByteArray(t, t[0] == '\0' ? 1 : qsizetype(std::strlen(t))));
        break;
    }
    case 2: { // delete a range
        const qsizetype at = pick(bytes.size());
        bytes.remove(at, pick(24) + 1);
        break;
    }
    case 3: { // duplicate a line
        QList<QByteArray> lines = bytes.split('\n');
        const qsizetype i = pick(lines.size());
        lines.insert(i, lines.value(i));
        bytes = lines.join('\n');
        break;
    }
    case 4: { // swap two lines
        QList<QByteArray> lines = bytes.split('\n');
        if (lines.size() > 1)
            lines.swapItemsAt(pick(lines.size()), pick(lines.size()));
        bytes = lines.join('\n');
        break;
    }
    case 5: // truncate
        bytes.truncate(pick(bytes.size() + 1));
        break;
    case 6: { // replace a digit run by a token
        const qsizetype at = pick(bytes.size());
        qsizetype end = at;
        while (end < bytes.size() && ((bytes[end] >= '0' && bytes[end] <= '9') || bytes[end] == '.'))
            ++end;
        const char* t = tokens[rng() % 5];
        bytes.replace(at, end - at, QByteArray(t));
        break;
    }
    default: // drop a cell separator
        if (const qsizetype comma = bytes.indexOf(',', pick(bytes.size())); comma >= 0)
            bytes.remove(comma, 1);
        break;
    }
}

qint64 rowsIn(Database& db, const QString& table)
{
    auto q = db.run(u"SELECT count(*) FROM "_s + table);
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

} // namespace

class TestFuzz final : public QObject {
    Q_OBJECT
private slots:
    void mutatedFiles_data();
    void mutatedFiles();
};

void TestFuzz::mutatedFiles_data()
{
    QTest::addColumn<QString>("backend");
    QTest::addColumn<int>("inputs");
    QTest::newRow("sqlite") << u"sqlite"_s << 2000;
    QTest::newRow("postgresql") << u"postgresql"_s << 400;
}

void TestFuzz::mutatedFiles()
{
    QFETCH(int, inputs);
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profile = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;

    QFile sessionFile(test::testDataPath(u"reference/session-paper-32.csv"_s));
    QVERIFY(sessionFile.open(QIODevice::ReadOnly));
    const QByteArray session = sessionFile.readAll();
    const QByteArray trace = formatTrace(test::syntheticTrace(40));

    std::mt19937_64 rng(20240617); // fixed seed: every run sees the same inputs
    int acceptedSessions = 0, acceptedTraces = 0;
    for (int n = 0; n < inputs; ++n) {
        const bool isSession = n % 2 == 0;
        QByteArray bytes = isSession ? session : trace;
        const int edits = 1 + int(rng() % 4);
        for (int e = 0; e < edits; ++e)
            mutate(bytes, rng);

        const qint64 sessionsBefore = rowsIn(db, u"sessions"_s), rowsBefore = rowsIn(db, u"measurements"_s);
        const qint64 testsBefore = rowsIn(db, u"circular_tests"_s);
        if (isSession) {
            auto record = sessionFromBytes(bytes, u"fuzz.csv"_s);
            if (record) {
                record->profileId = profile;
                const auto id = SessionRepository(db).add(*record);
                QVERIFY2(id, qPrintable(id ? QString() : id.error().message));
                ++acceptedSessions;
                QCOMPARE(rowsIn(db, u"measurements"_s), rowsBefore + record->rows.size());
                QCOMPARE(SessionRepository(db).get(*id)->rows.size(), record->rows.size());
            } else {
                QVERIFY(!record.error().message.isEmpty());
                QCOMPARE(rowsIn(db, u"sessions"_s), sessionsBefore);
                QCOMPARE(rowsIn(db, u"measurements"_s), rowsBefore);
            }
        } else {
            auto record = traceFromBytes(bytes, u"fuzz.csv"_s);
            if (record) {
                record->profileId = profile;
                const auto id = CircularTestRepository(db).add(*record);
                QVERIFY2(id, qPrintable(id ? QString() : id.error().message));
                ++acceptedTraces;
                QCOMPARE(CircularTestRepository(db).get(*id)->trace.samples.size(), record->trace.samples.size());
            } else {
                QVERIFY(!record.error().message.isEmpty());
                QCOMPARE(rowsIn(db, u"circular_tests"_s), testsBefore);
            }
        }
        if (QTest::currentTestFailed()) {
            qWarning("input %d:\n%s", n, bytes.left(2000).constData());
            return;
        }
    }
    qInfo("%d inputs: %d sessions and %d traces accepted, the rest refused", inputs, acceptedSessions, acceptedTraces);
    QVERIFY(acceptedSessions > 0 && acceptedSessions < inputs / 2); // the mutator both keeps and breaks files
}

QTEST_GUILESS_MAIN(TestFuzz)
#include "tst_fuzz.moc"
