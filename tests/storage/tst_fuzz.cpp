// Seeded random mutations of valid session, trace and parameter files through the readers: no
// crash, no hang, and no partial write. Every file the reader accepts is stored twice: first
// with a write that fails part-way (an SQL trigger raising on a chosen row), which must leave
// the database exactly as it was, then normally, which must store it whole. Accepted parameter
// files round-trip their values (write -> read gives the same).

#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ParameterFile.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"
#include "tests/storage/StorageTestSupport.h"
#include "tests/storage/TraceSamples.h"

#include <QFile>
#include <QJsonDocument>
#include <QSqlRecord>
#include <QTest>

#include <cstring>
#include <random>
#include <span>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

/// Tokens that break CSV files: special numbers, separators, markers of the format.
const char* const kCsvTokens[] = {"nan", "inf", "-inf", "1e999", "", ",", "\n", "#", "# centre_mm: 1,2", "ccw", "cw",
                                  "-0", "0x1p3", " ", "\r\n", "1e-320", "\xEF\xBB\xBF", "length_mm", ":", "\0"};
/// Tokens that break JSON files: structure, special numbers, strings, keys of the format.
const char* const kJsonTokens[] = {"nan", "1e999", "-", "", ".5", ",", ":", "{", "}", "[", "]", "\"", "null", "true",
                                   "1.", "-0", "1e-320", "\"dth1\": 1,", "\"serial\"", "\"uncertainty\"", "\\", "\n",
                                   " ", "\xEF\xBB\xBF", "\0", "3600.5", "9999", "\"format\": \"hybridcal-params/1\","};

/// One random edit of the kinds that break real files: stray characters, lost or doubled
/// lines, cut-off files, special numbers.
void mutate(QByteArray& bytes, std::mt19937_64& rng, std::span<const char* const> tokens)
{
    auto pick = [&](qsizetype n) { return n <= 0 ? qsizetype(0) : qsizetype(rng() % quint64(n)); };
    switch (rng() % 8) {
    case 0: // flip a byte
        if (!bytes.isEmpty())
            bytes[pick(bytes.size())] = char(rng() & 0xff);
        break;
    case 1: { // insert a token
        const char* t = tokens[rng() % tokens.size()];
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
        const char* t = tokens[rng() % 5]; // the special numbers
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

/// Every row of every table, each as one line of its values (exact: doubles with 17 digits,
/// blobs in hex), the rows of a table sorted: equal snapshots mean equal database content.
QStringList snapshot(Database& db)
{
    QStringList out;
    QStringList tables = db.connection().tables(QSql::Tables);
    tables.sort();
    for (const QString& table : tables) {
        auto q = db.run(u"SELECT * FROM "_s + table); // names from the database itself
        if (!q) {
            out.append(table + u": "_s + q.error().message);
            continue;
        }
        QStringList rows;
        while (q->next()) {
            QStringList cells;
            for (int c = 0; c < q->record().count(); ++c) {
                const QVariant v = q->value(c);
                if (v.isNull())
                    cells.append(u"NULL"_s);
                else if (v.typeId() == QMetaType::QByteArray)
                    cells.append(u"x"_s + QString::fromLatin1(v.toByteArray().toHex()));
                else if (v.typeId() == QMetaType::Double)
                    cells.append(QString::number(v.toDouble(), 'g', 17));
                else
                    cells.append(v.toString());
            }
            rows.append(table + u"|"_s + cells.join(u'|'));
        }
        rows.sort();
        out.append(table + u": "_s + QString::number(rows.size()) + u" rows"_s);
        out.append(rows);
    }
    return out;
}

/// A write that fails part-way: while alive, inserting the row of `table` that `condition`
/// selects (SQL over NEW) raises "injected write failure" inside the database.
class InjectedFailure final {
public:
    InjectedFailure(Database& db, const QString& table, const QString& condition) : m_db(db), m_table(table)
    {
        // Table names and conditions are the test's own constants and numbers.
        const QString sql = db.backend() == Backend::Sqlite
            ? u"CREATE TEMP TRIGGER hc_fuzz_fail BEFORE INSERT ON %1 WHEN %2 "
              "BEGIN SELECT RAISE(ABORT, 'injected write failure'); END"_s.arg(table, condition)
            : u"CREATE TRIGGER hc_fuzz_fail BEFORE INSERT ON %1 FOR EACH ROW WHEN (%2) EXECUTE FUNCTION hc_fuzz_fail()"_s.arg(
                  table, condition);
        auto created = db.executeFixed(sql);
        m_armed = created.has_value();
        if (!created)
            m_error = created.error().message;
    }
    ~InjectedFailure()
    {
        if (m_armed)
            (void)m_db.executeFixed(m_db.backend() == Backend::Sqlite ? u"DROP TRIGGER temp.hc_fuzz_fail"_s
                                                                      : u"DROP TRIGGER hc_fuzz_fail ON "_s + m_table);
    }
    InjectedFailure(const InjectedFailure&) = delete;
    InjectedFailure& operator=(const InjectedFailure&) = delete;
    bool armed() const { return m_armed; }
    const QString& error() const { return m_error; }

    /// The trigger function PostgreSQL triggers call (once per database).
    static std::expected<void, StorageError> prepare(Database& db)
    {
        if (db.backend() == Backend::Sqlite)
            return {};
        return db.executeFixed(u"CREATE OR REPLACE FUNCTION hc_fuzz_fail() RETURNS trigger LANGUAGE plpgsql AS "
                               "$$ BEGIN RAISE EXCEPTION 'injected write failure'; END $$"_s);
    }

private:
    Database& m_db;
    QString m_table;
    QString m_error;
    bool m_armed = false;
};

/// The write failed because of the injection, not for some other reason.
bool failedByInjection(const StorageError& e) { return e.message.contains(u"injected write failure"_s); }

} // namespace

class TestFuzz final : public QObject {
    Q_OBJECT
private slots:
    void mutatedFiles_data();
    void mutatedFiles();
    void mutatedParameterFiles();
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
    const auto prepared = InjectedFailure::prepare(db);
    QVERIFY2(prepared, qPrintable(prepared ? QString() : prepared.error().message));

    QFile sessionFile(test::testDataPath(u"reference/session-paper-32.csv"_s));
    QVERIFY(sessionFile.open(QIODevice::ReadOnly));
    const QByteArray session = sessionFile.readAll();
    const QByteArray trace = formatTrace(test::syntheticTrace(40));
    // The seeds are valid, and the session has notes, so that a session_notes insert can be the one that fails.
    const auto seedSession = sessionFromBytes(session, u"fuzz.csv"_s);
    QVERIFY(seedSession && !seedSession->notes.isEmpty() && traceFromBytes(trace, u"fuzz.csv"_s));

    std::mt19937_64 rng(20240617); // fixed seed: every run sees the same inputs
    int acceptedSessions = 0, acceptedTraces = 0, failedNotes = 0, failedRows = 0;
    // The latest stored records stay (the failing writes run beside them); older ones are
    // deleted so that the database, and the snapshot of it, stays small.
    constexpr qsizetype kKept = 6;
    QList<qint64> keptSessions, keptTests;
    for (int n = 0; n < inputs; ++n) {
        const bool isSession = n % 2 == 0;
        QByteArray bytes = isSession ? session : trace;
        // Every tenth input is the valid file itself; the others get one to four edits.
        const int edits = n % 10 < 2 ? 0 : 1 + int(rng() % 4);
        for (int e = 0; e < edits; ++e)
            mutate(bytes, rng, kCsvTokens);

        if (isSession) {
            auto record = sessionFromBytes(bytes, u"fuzz.csv"_s);
            if (!record) {
                QVERIFY(!record.error().message.isEmpty());
                continue;
            }
            ++acceptedSessions;
            // First a write that fails at a random row of the session, its measurements or notes.
            const QStringList before = snapshot(db);
            {
                const int target = int(rng() % 3);
                const qsizetype rows = record->rows.size(), notes = record->notes.size();
                const bool onNotes = target == 2 && notes > 0;
                const bool onRow = target == 1 && rows > 0;
                const QString table = onNotes ? u"session_notes"_s : onRow ? u"measurements"_s : u"sessions"_s;
                const QString condition = onNotes ? u"NEW.ord = %1"_s.arg(rng() % quint64(notes))
                                          : onRow ? u"NEW.idx = %1"_s.arg(rng() % quint64(rows))
                                                  : u"NEW.measurement_count = %1"_s.arg(rows);
                failedNotes += onNotes;
                failedRows += onRow;
                const InjectedFailure failure(db, table, condition);
                QVERIFY2(failure.armed(), qPrintable(failure.error()));
                const auto refused = storeSession(db, *record, profile);
                QVERIFY2(!refused, "the injected failure must stop the import");
                QVERIFY2(failedByInjection(refused.error()), qPrintable(refused.error().message));
            }
            QCOMPARE(snapshot(db), before);
            // Then the same record without the failure: stored whole.
            const qint64 rowsBefore = rowsIn(db, u"measurements"_s);
            const auto stored = storeSession(db, *record, profile);
            QVERIFY2(stored, qPrintable(stored ? QString() : stored.error().message));
            QCOMPARE(rowsIn(db, u"measurements"_s), rowsBefore + record->rows.size());
            const auto back = SessionRepository(db).get(stored->sessionId);
            QVERIFY(back.has_value());
            QCOMPARE(back->rows.size(), record->rows.size());
            QCOMPARE(back->notes, record->notes);
            keptSessions.append(stored->sessionId);
            if (keptSessions.size() > kKept) {
                const auto removed = SessionRepository(db).remove(keptSessions.takeFirst());
                QVERIFY2(removed, qPrintable(removed ? QString() : removed.error().message));
            }
        } else {
            auto record = traceFromBytes(bytes, u"fuzz.csv"_s);
            if (!record) {
                QVERIFY(!record.error().message.isEmpty());
                continue;
            }
            ++acceptedTraces;
            record->profileId = profile;
            const QStringList before = snapshot(db);
            {
                const InjectedFailure failure(db, u"circular_tests"_s, u"NEW.sample_count = %1"_s.arg(record->trace.samples.size()));
                QVERIFY2(failure.armed(), qPrintable(failure.error()));
                const auto refused = CircularTestRepository(db).add(*record);
                QVERIFY2(!refused, "the injected failure must stop the import");
                QVERIFY2(failedByInjection(refused.error()), qPrintable(refused.error().message));
            }
            QCOMPARE(snapshot(db), before);
            const auto id = CircularTestRepository(db).add(*record);
            QVERIFY2(id, qPrintable(id ? QString() : id.error().message));
            QCOMPARE(CircularTestRepository(db).get(*id)->trace.samples.size(), record->trace.samples.size());
            keptTests.append(*id);
            if (keptTests.size() > kKept)
                QVERIFY(db.run(u"DELETE FROM circular_tests WHERE id = ?"_s, {keptTests.takeFirst()}).has_value());
        }
        if (QTest::currentTestFailed()) {
            qWarning("input %d:\n%s", n, bytes.left(2000).constData());
            return;
        }
    }
    qInfo("%d inputs: %d sessions and %d traces accepted (each first refused by a failing write: %d at a measurement, "
          "%d at a note), the rest refused",
          inputs, acceptedSessions, acceptedTraces, failedRows, failedNotes);
    QVERIFY(acceptedSessions > inputs / 20 && acceptedSessions < inputs / 2); // the mutator both keeps and breaks files
    QVERIFY(acceptedTraces > inputs / 20);
    QVERIFY(failedRows > 0 && failedNotes > 0);
}

void TestFuzz::mutatedParameterFiles()
{
    QFile truthFile(test::testDataPath(u"reference/truth-paper.json"_s));
    QVERIFY(truthFile.open(QIODevice::ReadOnly));
    ParameterFileContent full;
    for (int i = 0; i < model::kParameterCount; ++i)
        full.values.at(i) = (i % 7 - 3) * 1.7 + i / 13.0;
    full.uncertainty = full.values;
    for (int i = 0; i < model::kParameterCount; ++i)
        full.uncertainty->at(i) = 0.01 + i / 97.0;
    full.metadata = QJsonObject{{u"kind"_s, u"identified model"_s}, {u"stage1_rank"_s, 18}};
    const QByteArray seeds[] = {truthFile.readAll(), formatParameters(full)};
    for (const QByteArray& seed : seeds)
        QVERIFY(parseParameters(seed, u"seed.json"_s).has_value());

    // Values of a group object of the JSON document, by catalogue index (missing: zero).
    auto valuesIn = [](const QJsonObject& groups) {
        model::ErrorParameters p;
        for (const char* group : {"serial", "centre", "legs"}) {
            const QJsonObject g = groups.value(QLatin1StringView(group)).toObject();
            for (auto it = g.begin(); it != g.end(); ++it)
                if (const auto index = model::parameterIndex(it.key().toStdString()))
                    p.at(*index) = it.value().toDouble();
        }
        return p;
    };

    std::mt19937_64 rng(20241216);
    constexpr int kInputs = 4000;
    int accepted = 0;
    for (int n = 0; n < kInputs; ++n) {
        QByteArray bytes = seeds[n % 2];
        const int edits = 1 + int(rng() % 3);
        for (int e = 0; e < edits; ++e)
            mutate(bytes, rng, kJsonTokens);
        const auto content = parseParameters(bytes, u"fuzz.json"_s);
        if (!content) {
            QVERIFY(!content.error().message.isEmpty());
            continue;
        }
        ++accepted;
        // What was read is what the file says (an independent reading of the same JSON) ...
        const QJsonDocument doc = QJsonDocument::fromJson(bytes.startsWith("\xEF\xBB\xBF") ? bytes.mid(3) : bytes);
        QVERIFY2(doc.isObject(), "an accepted file is a JSON object");
        QVERIFY(content->values == valuesIn(doc.object()));
        QCOMPARE(content->uncertainty.has_value(), doc.object().contains(u"uncertainty"_s));
        if (content->uncertainty)
            QVERIFY(*content->uncertainty == valuesIn(doc.object().value(u"uncertainty"_s).toObject()));
        QCOMPARE(content->metadata, doc.object().value(u"metadata"_s).toObject());
        // ... and writing it gives a file that reads back the same values, written the same way.
        const QByteArray written = formatParameters(*content);
        const auto back = parseParameters(written, u"written.json"_s);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QVERIFY(back->values == content->values);
        QCOMPARE(back->uncertainty.has_value(), content->uncertainty.has_value());
        if (back->uncertainty)
            QVERIFY(*back->uncertainty == *content->uncertainty);
        QCOMPARE(back->metadata, content->metadata);
        QCOMPARE(formatParameters(*back), written);
        if (QTest::currentTestFailed()) {
            qWarning("input %d:\n%s", n, bytes.left(3000).constData());
            return;
        }
    }
    qInfo("%d parameter files: %d accepted and round-tripped, the rest refused", kInputs, accepted);
    QVERIFY(accepted >= 50 && accepted < kInputs / 2); // the mutator both keeps and breaks files
}

QTEST_GUILESS_MAIN(TestFuzz)
#include "tst_fuzz.moc"
