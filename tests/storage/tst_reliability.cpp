// Crash safety and concurrency on one SQLite file: a writer killed with SIGKILL inside an open
// import transaction leaves an intact database holding each session whole or not at all;
// readers keep reading while a writer holds the write lock (WAL); two writers serialise without
// "database is locked" failures.
//
// The test runs itself as the child writer: `storage_tst_reliability --child-writer DB FILE N`.

#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "tests/storage/StorageTestSupport.h"

#include <QFile>
#include <QMutex>
#include <QProcess>
#include <QRandomGenerator>
#include <QTest>
#include <QThread>

#include <cstdio>
#include <cstdlib>
#include <memory>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

/// A valid session of `rows` distinct poses.
QByteArray bigSession(int rows)
{
    model::MeasurementSession s;
    s.centre = Eigen::Vector3d(0, 0, 1500);
    s.nominalLength = 150;
    for (int i = 0; i < rows; ++i) {
        model::Measurement m;
        m.encodersDeg << 0.001 * i, -0.002 * i, 50 + 1e-4 * i, 0.5 * (i % 720), 10 + 1e-3 * (i % 997);
        m.actuators = Eigen::Vector3d(950 + 1e-3 * i, 960, 970);
        m.length = 150 + 1e-6 * i;
        s.measurements.push_back(m);
    }
    return formatSession(s);
}

QString writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

qint64 prototype(Database& db) { return ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id; }

/// Child process: commit `commits` imports of the file, announcing each ("committed N"); then
/// import it once more inside an open transaction, say "mid" with all its rows written but not
/// committed, and wait there to be killed.
int childWriter(const QString& dbPath, const QString& file, int commits)
{
    auto db = Database::open(dbPath);
    if (!db) {
        std::fprintf(stderr, "child: %s\n", qPrintable(db.error().message));
        return 3;
    }
    const qint64 profile = prototype(*db);
    for (int n = 1; n <= commits; ++n) {
        const auto imported = importSessionFile(*db, file, profile);
        if (!imported) {
            std::fprintf(stderr, "child: %s\n", qPrintable(imported.error().message));
            return 4;
        }
        std::fprintf(stdout, "committed %d\n", n);
        std::fflush(stdout);
    }
    const auto never = db->write([&]() -> std::expected<void, StorageError> {
        const auto imported = importSessionFile(*db, file, profile); // joins the open transaction
        if (!imported)
            return std::unexpected(imported.error());
        std::fprintf(stdout, "mid\n");
        std::fflush(stdout);
        QThread::sleep(600); // the parent kills us here, inside the transaction
        return {};
    });
    std::fprintf(stderr, "child: not killed (%s)\n", never ? "committed" : qPrintable(never.error().message));
    return 5;
}

/// Integrity of the file and all-or-nothing sessions.
void verifyIntact(const QString& path, int expectedRows, qint64 atLeastSessions)
{
    HC_OPEN(db, path);
    auto check = db.run(u"PRAGMA integrity_check"_s);
    QVERIFY(check && check->next());
    QCOMPARE(check->value(0).toString(), u"ok"_s);
    check->finish();
    auto partial = db.run(u"SELECT count(*) FROM sessions s WHERE measurement_count <> ? OR measurement_count <> "
                          "(SELECT count(*) FROM measurements m WHERE m.session_id = s.id)"_s,
                          {expectedRows});
    QVERIFY(partial && partial->next());
    QCOMPARE(partial->value(0).toLongLong(), 0);
    partial->finish();
    auto orphans = db.run(u"SELECT count(*) FROM measurements m WHERE NOT EXISTS (SELECT 1 FROM sessions s WHERE s.id = m.session_id)"_s);
    QVERIFY(orphans && orphans->next());
    QCOMPARE(orphans->value(0).toLongLong(), 0);
    orphans->finish();
    const auto sessions = SessionRepository(db).list();
    QVERIFY(sessions);
    QVERIFY2(sessions->size() >= atLeastSessions, qPrintable(u"%1 sessions, %2 were committed"_s.arg(sessions->size()).arg(atLeastSessions)));
}

} // namespace

class TestReliability final : public QObject {
    Q_OBJECT
private slots:
    void killedWriterLeavesWholeSessions();
    void readersWhileWriterImports();
    void twoWritersSerialise();
};

void TestReliability::killedWriterLeavesWholeSessions()
{
    QTemporaryDir dir;
    const QString dbPath = dir.filePath(u"crash.sqlite"_s);
    constexpr int kRows = 20000;
    const QString file = writeFile(dir.filePath(u"big.csv"_s), bigSession(kRows));
    QVERIFY(Database::open(dbPath).has_value()); // create the schema before the writers start

    QRandomGenerator random(4242); // fixed seed: the same rounds every run
    qint64 committed = 0;
    for (int round = 0; round < 4; ++round) {
        const int commits = random.bounded(0, 3);
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {u"--child-writer"_s, dbPath, file, QString::number(commits)});
        QVERIFY(child.waitForStarted());
        // Kill only once the child says it is inside the open transaction with its rows written.
        QByteArray out;
        while (!out.contains("mid\n") && child.state() == QProcess::Running && child.waitForReadyRead(60000))
            out += child.readAllStandardOutput();
        QVERIFY2(out.contains("mid\n"), "the child writer never reached the middle of its transaction");
        child.kill(); // SIGKILL
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QCOMPARE(out.count("committed"), commits);
        committed += commits;
        verifyIntact(dbPath, kRows, committed);
        if (QTest::currentTestFailed())
            return;
        // Exactly the committed sessions: none of the killed transaction is left.
        HC_OPEN(db, dbPath);
        QCOMPARE(SessionRepository(db).list()->size(), committed);
    }
}

void TestReliability::readersWhileWriterImports()
{
    // Deterministic: connection A holds the write lock (BEGIN IMMEDIATE) with a whole session's
    // rows inserted but not committed; connection B must still read, at once, the committed
    // state (WAL) and never the uncommitted rows.
    QTemporaryDir dir;
    const QString dbPath = dir.filePath(u"readers.sqlite"_s);
    constexpr int kRows = 2000;
    const QString file = writeFile(dir.filePath(u"s.csv"_s), bigSession(kRows));
    HC_OPEN(writer, dbPath);
    const qint64 profile = prototype(writer);
    const auto first = importSessionFile(writer, file, profile);
    QVERIFY(first);

    Database::Options impatient;
    impatient.busyTimeoutMs = 100; // a reader that had to wait for the writer would fail here
    auto readerOpened = Database::open(dbPath, impatient);
    QVERIFY2(readerOpened, readerOpened ? "" : qPrintable(readerOpened.error().message));
    Database& reader = *readerOpened;
    SessionRepository readerSessions(reader);

    int readsDuringWrite = 0;
    const auto written = writer.write([&]() -> std::expected<void, StorageError> {
        const auto second = importSessionFile(writer, file, profile); // inside A's open transaction
        if (!second)
            return std::unexpected(second.error());
        for (int i = 0; i < 3; ++i) {
            const auto list = readerSessions.list();
            if (!list)
                return std::unexpected(list.error());
            if (list->size() != 1)
                return std::unexpected(StorageError{StorageError::Code::Sql, u"the reader saw %1 sessions, 1 is committed"_s.arg(list->size())});
            const auto s = readerSessions.get(first->sessionId);
            if (!s)
                return std::unexpected(s.error());
            if (s->rows.size() != kRows)
                return std::unexpected(StorageError{StorageError::Code::Sql, u"the reader saw a partial session"_s});
            auto rows = reader.run(u"SELECT count(*) FROM measurements"_s);
            if (!rows || !rows->next() || rows->value(0).toInt() != kRows)
                return std::unexpected(StorageError{StorageError::Code::Sql, u"the reader saw uncommitted measurements"_s});
            ++readsDuringWrite;
        }
        return {};
    });
    QVERIFY2(written, written ? "" : qPrintable(written.error().message));
    QCOMPARE(readsDuringWrite, 3);

    // After the commit the reader sees both sessions, whole.
    const auto list = readerSessions.list();
    QVERIFY(list);
    QCOMPARE(list->size(), 2);
    for (const SessionSummary& summary : *list)
        QCOMPARE(readerSessions.get(summary.id)->rows.size(), kRows);
}

void TestReliability::twoWritersSerialise()
{
    QTemporaryDir dir;
    const QString dbPath = dir.filePath(u"writers.sqlite"_s);
    const QString file = writeFile(dir.filePath(u"s.csv"_s), bigSession(500));
    QVERIFY(Database::open(dbPath).has_value()); // create the schema before the writers start

    QMutex mutex;
    QStringList failures;
    constexpr int kPerWriter = 20;
    auto work = [&] {
        auto db = Database::open(dbPath);
        if (!db) {
            QMutexLocker lock(&mutex);
            failures << db.error().message;
            return;
        }
        const qint64 profile = prototype(*db);
        for (int i = 0; i < kPerWriter; ++i) {
            const auto r = importSessionFile(*db, file, profile);
            std::optional<StorageError> error = r ? std::nullopt : std::optional<StorageError>(r.error());
            if (r) {
                CalibrationRecord c;
                c.sessionId = r->sessionId;
                if (auto cal = CalibrationRepository(*db).add(c); !cal)
                    error = cal.error();
            }
            if (error) {
                QMutexLocker lock(&mutex);
                failures << error->message;
            }
        }
    };
    // Waited for without a timeout (CTest's timeout bounds a hang): returning early would destroy
    // running threads whose work refers to this frame.
    const std::unique_ptr<QThread> a(QThread::create(work));
    const std::unique_ptr<QThread> b(QThread::create(work));
    a->start();
    b->start();
    a->wait();
    b->wait();
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(u"; "_s)));
    HC_OPEN(db, dbPath);
    const auto sessions = SessionRepository(db).list();
    QCOMPARE(sessions->size(), 2 * kPerWriter);
    for (const SessionSummary& s : *sessions) {
        QCOMPARE(s.measurements, 500);
        QVERIFY(s.latestCalibrationId);
    }
}

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc == 5 && qstrcmp(argv[1], "--child-writer") == 0)
        return childWriter(QString::fromLocal8Bit(argv[2]), QString::fromLocal8Bit(argv[3]), std::atoi(argv[4]));
    TestReliability test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_reliability.moc"
