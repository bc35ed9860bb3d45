// Data that must not be lost or altered (issue 13): a refused database is left byte for byte as
// it was (no WAL switch, no partial migration, no -wal/-shm files); empty files are not taken
// over; databases of earlier HybridCal versions are still recognised, backed up before their
// first migration and then stamped as ours; a read-only database can be read; PostgreSQL
// checks the identity before any DDL; export keeps the operator and notes an import stored; an
// import refused for an unknown profile creates nothing.

#include "storage/ProfileFile.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "tests/SmallDisk.h"
#include "tests/storage/StorageTestSupport.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <sys/wait.h>
#include <unistd.h>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

const QString kSession = test::testDataPath(u"reference/session-paper-32.csv"_s);

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

/// Every name in the folder of `path`, sorted: a refusal must not leave -wal, -shm, -journal or
/// backup files next to it.
QStringList folderContent(const QString& path)
{
    QDir dir = QFileInfo(path).absoluteDir();
    QStringList names = dir.entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden, QDir::Name);
    return names;
}

/// Run raw SQL on an SQLite file outside HybridCal (another program, or an older HybridCal).
bool rawSqlite(const QString& path, const QStringList& statements)
{
    bool ok = true;
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QSQLITE"_s, u"raw-safety"_s);
        raw.setDatabaseName(path);
        ok = raw.open();
        QSqlQuery q(raw);
        for (const QString& s : statements)
            if (ok && !q.exec(s)) {
                qWarning("%s: %s", qPrintable(s), qPrintable(q.lastError().text()));
                ok = false;
            }
        q.finish();
        raw.close();
    }
    QSqlDatabase::removeDatabase(u"raw-safety"_s);
    return ok;
}

/// One integer pragma read outside HybridCal.
int rawPragma(const QString& path, const QString& pragma)
{
    int value = -1;
    {
        // Read-write on purpose: a read-only connection to a WAL file would leave -wal and -shm
        // behind, which the folder checks would see.
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QSQLITE"_s, u"raw-pragma"_s);
        raw.setDatabaseName(path);
        if (raw.open()) {
            QSqlQuery q(raw);
            if (q.exec(u"PRAGMA "_s + pragma) && q.next())
                value = q.value(0).toInt();
        }
        raw.close();
    }
    QSqlDatabase::removeDatabase(u"raw-pragma"_s);
    return value;
}

/// The version-1 schema as an earlier HybridCal wrote it (application_id 0): the shipped fixture.
QString copyV1Fixture(const QTemporaryDir& dir, const QString& name)
{
    const QString path = dir.filePath(name);
    if (!QFile::copy(test::testDataPath(u"storage/v1.sqlite"_s), path))
        return {};
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return path;
}

/// A database this HybridCal made at the latest version, turned into what an earlier version
/// left behind (no application_id), closed and checkpointed into the one file.
QString legacyLatest(const QTemporaryDir& dir, const QString& name)
{
    const QString path = dir.filePath(name);
    {
        auto db = Database::open(path);
        if (!db)
            return {};
        const auto imported = importSessionFile(*db, kSession, ProfileRepository(*db).findByName(QString::fromUtf16(kPaperPrototypeName))->id);
        if (!imported)
            return {};
    }
    if (!rawSqlite(path, {u"PRAGMA application_id = 0"_s, u"PRAGMA wal_checkpoint(TRUNCATE)"_s}))
        return {};
    return path;
}

bool runQuietly(const QString& program, const QStringList& args)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    return p.waitForFinished(20000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

/// A private tmpfs that can be switched to read-only: even root cannot write there.
class ReadOnlyMount final {
public:
    ReadOnlyMount()
    {
        if (::geteuid() != 0 || !m_dir.isValid())
            return;
        m_mounted = runQuietly(u"mount"_s, {u"-t"_s, u"tmpfs"_s, u"-o"_s, u"size=4m"_s, u"tmpfs"_s, m_dir.path()});
    }
    ~ReadOnlyMount()
    {
        if (m_mounted)
            runQuietly(u"umount"_s, {m_dir.path()});
    }
    ReadOnlyMount(const ReadOnlyMount&) = delete;
    ReadOnlyMount& operator=(const ReadOnlyMount&) = delete;
    bool mounted() const { return m_mounted; }
    QString filePath(const QString& name) const { return m_dir.filePath(name); }
    bool makeReadOnly() { return runQuietly(u"mount"_s, {u"-o"_s, u"remount,ro"_s, m_dir.path()}); }

private:
    QTemporaryDir m_dir;
    bool m_mounted = false;
};

/// What a read-only database must still give, and how a write on it must fail.
void verifyReadableNotWritable(Database& db, const QString& path)
{
    const auto sessions = SessionRepository(db).list();
    QVERIFY2(sessions, sessions ? "" : qPrintable(sessions.error().message));
    QCOMPARE(sessions->size(), 1);
    QCOMPARE(sessions->front().measurements, 32);
    QVERIFY(SessionRepository(db).get(sessions->front().id));
    MachineProfile p = *defaultMachineProfile();
    p.name = u"Another machine"_s;
    const auto added = ProfileRepository(db).add(p);
    QVERIFY(!added);
    QVERIFY2(added.error().message.contains(u"read-only"_s), qPrintable(added.error().message));
    QVERIFY2(added.error().message.contains(path), qPrintable(added.error().message));
}

} // namespace

class TestDatabaseSafety final : public QObject {
    Q_OBJECT
private slots:
    void refusedDatabaseUntouched_data();
    void refusedDatabaseUntouched();
    void emptySqliteOfOursIsInitialised();
    void newDatabaseIsStampedAndComplete();
    void earlierVersionsOpenWithBackup();
    void earlierLatestVersionIsStamped();
    void readOnlyOption();
    void readOnlyOptionRefusesUpgrade();
    void readOnlyOnEveryBackend_data() { test::addBackendRows(); }
    void readOnlyOnEveryBackend();
    void unwritableFileCanBeListed();
    void readOnlyFilesystemCanBeListed();
    void postgresIdentityBeforeDdl();
    void exportKeepsOperatorAndNotes_data() { test::addBackendRows(); }
    void exportKeepsOperatorAndNotes();
    void refusedImportCreatesNothing();
    void staleCreationFilesAreRemoved();
    void backupOnFullDiskChangesNothing_data();
    void backupOnFullDiskChangesNothing();
};

void TestDatabaseSafety::refusedDatabaseUntouched_data()
{
    // Each row: statements that make the file (run by "another program"), and a word the
    // refusal must contain.
    QTest::addColumn<QStringList>("make");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("says");
    const QString things = u"CREATE TABLE things (id INTEGER PRIMARY KEY, name TEXT)"_s;
    const QString row = u"INSERT INTO things (name) VALUES ('keep me')"_s;
    const int foreign = int(StorageError::Code::NotADatabase);
    QTest::newRow("foreign, user_version 0") << QStringList{things, row} << foreign << u"another program"_s;
    for (int v = 1; v <= Database::kSchemaVersion; ++v)
        QTest::addRow("foreign, user_version %d", v) << QStringList{things, row, u"PRAGMA user_version = %1"_s.arg(v)} << foreign
                                                     << u"another program"_s;
    QTest::newRow("foreign, user_version 99") << QStringList{things, row, u"PRAGMA user_version = 99"_s} << foreign << u"another program"_s;
    // Our table names, but not our columns: still not ours.
    QTest::newRow("look-alike tables, user_version 4")
        << QStringList{u"CREATE TABLE profiles (id INTEGER PRIMARY KEY, name TEXT)"_s, u"CREATE TABLE sessions (id INTEGER PRIMARY KEY)"_s,
                       u"CREATE TABLE measurements (x REAL)"_s, u"CREATE TABLE calibrations (x REAL)"_s,
                       u"CREATE TABLE circular_tests (x REAL)"_s, u"CREATE TABLE session_notes (x REAL)"_s,
                       u"PRAGMA user_version = 4"_s}
        << foreign << u"another program"_s;
    QTest::newRow("only a view, no table") << QStringList{u"CREATE VIEW answer AS SELECT 42 AS value"_s} << foreign << u"another program"_s;
    QTest::newRow("empty, another application_id") << QStringList{u"PRAGMA application_id = 1234567"_s, u"VACUUM"_s} << foreign
                                                   << u"another program"_s;
    QTest::newRow("foreign, another application_id") << QStringList{things, row, u"PRAGMA application_id = 1234567"_s} << foreign
                                                     << u"another program"_s;
    // Our mark with a version no HybridCal writes: said as it is, not as "schema version -1".
    QTest::newRow("our application_id, user_version -1")
        << QStringList{things, row, u"PRAGMA application_id = %1"_s.arg(Database::kApplicationId), u"PRAGMA user_version = -1"_s}
        << foreign << u"no valid schema version (-1; versions start at 1)"_s;
    QTest::newRow("foreign WAL file, user_version 2")
        << QStringList{u"PRAGMA journal_mode = WAL"_s, things, row, u"PRAGMA user_version = 2"_s} << foreign << u"another program"_s;
}

void TestDatabaseSafety::refusedDatabaseUntouched()
{
    QFETCH(QStringList, make);
    QFETCH(int, code);
    QFETCH(QString, says);
    QTemporaryDir dir;
    const QString path = dir.filePath(u"other.sqlite"_s);
    QVERIFY(rawSqlite(path, make));
    const QByteArray before = fileBytes(path);
    const QStringList folder = folderContent(path);
    QCOMPARE(folder, QStringList{u"other.sqlite"_s});
    for (const bool readOnly : {false, true}) {
        Database::Options options;
        options.readOnly = readOnly;
        const auto db = Database::open(path, options);
        QVERIFY2(!db, "another program's database was opened");
        QCOMPARE(int(db.error().code), code);
        QVERIFY2(db.error().message.contains(says), qPrintable(db.error().message));
        QVERIFY2(db.error().message.contains(path), qPrintable(db.error().message));
        QVERIFY2(!db.error().message.contains(u'\n'), qPrintable(db.error().message));
        // Byte for byte as it was (no WAL switch, no table, no version bump), nothing beside it.
        QVERIFY2(fileBytes(path) == before, "the refused file was changed");
        QCOMPARE(folderContent(path), folder);
    }
}

void TestDatabaseSafety::emptySqliteOfOursIsInitialised()
{
    QTemporaryDir dir;
    // A 0-byte file is not a database to take over (a mistyped --db notes.txt).
    const QString empty = dir.filePath(u"notes.txt"_s);
    {
        QFile f(empty);
        QVERIFY(f.open(QIODevice::WriteOnly));
    }
    const auto refused = Database::open(empty);
    QVERIFY2(!refused, "an empty file was taken over");
    QCOMPARE(refused.error().code, StorageError::Code::NotADatabase);
    QVERIFY2(refused.error().message.contains(u"empty"_s), qPrintable(refused.error().message));
    QVERIFY2(refused.error().message.contains(empty), qPrintable(refused.error().message));
    QVERIFY(!refused.error().message.contains(u'\n'));
    QCOMPARE(QFileInfo(empty).size(), 0);
    QCOMPARE(folderContent(empty), QStringList{u"notes.txt"_s});

    // An SQLite file with no tables and no application id holds nothing to lose: it becomes a
    // HybridCal database (as an interrupted first start of an earlier version left it).
    const QString blank = dir.filePath(u"blank.sqlite"_s);
    QVERIFY(rawSqlite(blank, {u"PRAGMA journal_mode = WAL"_s}));
    QVERIFY(QFileInfo(blank).size() > 0);
    HC_OPEN(db, blank);
    QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    QVERIFY(ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName)));
}

void TestDatabaseSafety::newDatabaseIsStampedAndComplete()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"sub/folder/new.sqlite"_s);
    {
        HC_OPEN(db, path);
        QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
    }
    QCOMPARE(rawPragma(path, u"application_id"_s), int(Database::kApplicationId));
    QCOMPARE(rawPragma(path, u"user_version"_s), Database::kSchemaVersion);
    // Created whole: no temporary or backup file is left beside it.
    QCOMPARE(folderContent(path), QStringList{u"new.sqlite"_s});
}

void TestDatabaseSafety::earlierVersionsOpenWithBackup()
{
    // The shipped version-1 file of an earlier HybridCal has no application id: it is recognised
    // by its tables and columns, copied to NAME.bak-v1 before its first migration, upgraded and
    // then carries our application id.
    QTemporaryDir dir;
    const QString path = copyV1Fixture(dir, u"v1.sqlite"_s);
    QVERIFY(!path.isEmpty());
    QCOMPARE(rawPragma(path, u"application_id"_s), 0);
    QCOMPARE(rawPragma(path, u"user_version"_s), 1);
    const auto rowsOf = [](const QString& file) {
        QStringList rows;
        QSqlDatabase raw = QSqlDatabase::addDatabase(u"QSQLITE"_s, u"rows"_s);
        raw.setDatabaseName(file);
        raw.setConnectOptions(u"QSQLITE_OPEN_READONLY"_s);
        if (raw.open()) {
            QSqlQuery q(raw);
            if (q.exec(u"SELECT id, operator_name, notes_text FROM sessions ORDER BY id"_s))
                while (q.next())
                    rows << q.value(0).toString() + u'|' + q.value(1).toString() + u'|' + q.value(2).toString();
            q.finish();
            raw.close();
        }
        raw = QSqlDatabase();
        QSqlDatabase::removeDatabase(u"rows"_s);
        return rows;
    };
    const QStringList original = rowsOf(path);
    QCOMPARE(original.size(), 1);
    {
        HC_OPEN(db, path);
        QCOMPARE(*db.schemaVersion(), Database::kSchemaVersion);
        QCOMPARE(SessionRepository(db).list()->size(), 1);
    }
    QCOMPARE(rawPragma(path, u"application_id"_s), int(Database::kApplicationId));
    const QString backup = path + u".bak-v1"_s;
    QVERIFY2(QFile::exists(backup), qPrintable(folderContent(path).join(u", "_s)));
    QCOMPARE(rawPragma(backup, u"user_version"_s), 1);
    QCOMPARE(rawPragma(backup, u"application_id"_s), 0);
    QCOMPARE(rowsOf(backup), original); // the copy holds the version-1 content
    // The next open has nothing to migrate and makes no further copy.
    QVERIFY(Database::open(path));
    QCOMPARE(folderContent(path), (QStringList{u"v1.sqlite"_s, u"v1.sqlite.bak-v1"_s}));
}

void TestDatabaseSafety::earlierLatestVersionIsStamped()
{
    QTemporaryDir dir;
    const QString path = legacyLatest(dir, u"v4.sqlite"_s);
    QVERIFY(!path.isEmpty());
    QCOMPARE(rawPragma(path, u"application_id"_s), 0);
    {
        HC_OPEN(db, path);
        QCOMPARE(SessionRepository(db).list()->size(), 1);
    }
    QCOMPARE(rawPragma(path, u"application_id"_s), int(Database::kApplicationId));
    QCOMPARE(folderContent(path), QStringList{u"v4.sqlite"_s}); // nothing to migrate: no backup
}

void TestDatabaseSafety::readOnlyOption()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"history.sqlite"_s);
    {
        HC_OPEN(db, path);
        QVERIFY(importSessionFile(db, kSession, ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id));
    }
    const QByteArray before = fileBytes(path);
    QCOMPARE(folderContent(path), QStringList{u"history.sqlite"_s});
    Database::Options options;
    options.readOnly = true;
    {
        auto db = Database::open(path, options);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        QVERIFY(db->isReadOnly());
        verifyReadableNotWritable(*db, path);
    }
    QVERIFY2(fileBytes(path) == before, "a read-only open changed the file");
    QCOMPARE(folderContent(path), QStringList{u"history.sqlite"_s});
}

void TestDatabaseSafety::readOnlyOptionRefusesUpgrade()
{
    QTemporaryDir dir;
    const QString path = copyV1Fixture(dir, u"v1.sqlite"_s);
    const QByteArray before = fileBytes(path);
    Database::Options options;
    options.readOnly = true;
    const auto db = Database::open(path, options);
    QVERIFY(!db);
    QVERIFY2(db.error().message.contains(u"read-only"_s), qPrintable(db.error().message));
    QVERIFY(fileBytes(path) == before);
    QCOMPARE(folderContent(path), QStringList{u"v1.sqlite"_s});
}

void TestDatabaseSafety::readOnlyOnEveryBackend()
{
    HC_SCRATCH_DATABASE(scratch);
    Database::Options options;
    options.readOnly = true;
    {
        // Nothing there yet: a read-only open creates nothing.
        const auto none = Database::open(scratch.location(), options);
        QVERIFY(!none);
        QVERIFY(Database::holdsData(scratch.location()).value_or(true) == false);
    }
    {
        HC_OPEN(db, scratch.location());
        QVERIFY(importSessionFile(db, kSession, ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id));
    }
    auto db = Database::open(scratch.location(), options);
    QVERIFY2(db, db ? "" : qPrintable(db.error().message));
    QVERIFY(db->isReadOnly());
    verifyReadableNotWritable(*db, Database::displayLocation(scratch.location()));
    // Not through write() either: the connection itself refuses.
    const auto raw = db->run(u"DELETE FROM measurements"_s);
    QVERIFY(!raw);
    QCOMPARE(raw.error().code, StorageError::Code::ReadOnly);
    QVERIFY2(raw.error().message.contains(u"read-only"_s), qPrintable(raw.error().message));
    QCOMPARE(SessionRepository(db.value()).list()->front().measurements, 32);
}

void TestDatabaseSafety::unwritableFileCanBeListed()
{
    if (::geteuid() == 0)
        QSKIP("running as root, which ignores file permissions (readOnlyOption and readOnlyFilesystemCanBeListed cover this)");
    QTemporaryDir dir;
    const QString folder = dir.filePath(u"locked"_s);
    QVERIFY(QDir().mkpath(folder));
    const QString path = folder + u"/history.sqlite"_s;
    {
        HC_OPEN(db, path);
        QVERIFY(importSessionFile(db, kSession, ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id));
    }
    QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther));
    QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner | QFileDevice::ReadGroup |
                                              QFileDevice::ExeGroup | QFileDevice::ReadOther | QFileDevice::ExeOther));
    const QByteArray before = fileBytes(path);
    {
        auto db = Database::open(path); // no option: the file says it cannot be written
        if (db) {
            QVERIFY(db->isReadOnly());
            verifyReadableNotWritable(*db, path);
        }
        QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
    }
    QVERIFY(fileBytes(path) == before);
}

void TestDatabaseSafety::readOnlyFilesystemCanBeListed()
{
    if (::geteuid() != 0)
        QSKIP("needs root to mount a private read-only tmpfs (unwritableFileCanBeListed covers other users)");
    ReadOnlyMount mount;
    if (!mount.mounted())
        QSKIP("mounting a tmpfs is not allowed here (container without CAP_SYS_ADMIN)");
    const QString path = mount.filePath(u"history.sqlite"_s);
    {
        HC_OPEN(db, path);
        QVERIFY(importSessionFile(db, kSession, ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id));
    }
    QVERIFY(mount.makeReadOnly());
    auto db = Database::open(path); // root, and still not writable: opened read-only
    QVERIFY2(db, db ? "" : qPrintable(db.error().message));
    QVERIFY(db->isReadOnly());
    verifyReadableNotWritable(*db, path);
}

void TestDatabaseSafety::postgresIdentityBeforeDdl()
{
    const QString backend = u"postgresql"_s;
    hc::test::ScratchDatabase scratch(backend);
    if (!scratch.available()) {
        if (hc::test::postgresRequired())
            QFAIL("HYBRIDCAL_REQUIRE_PG=1 but HYBRIDCAL_TEST_PG is not set");
        QSKIP("PostgreSQL: set HYBRIDCAL_TEST_PG=postgresql://user@host:port/db (scripts/postgres.sh does)");
    }
    const QUrl url(scratch.location());
    const auto raw = [&](const QStringList& statements, QStringList* tables) {
        bool ok = true;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(u"QPSQL"_s, u"pg-raw"_s);
            db.setHostName(url.host());
            db.setPort(url.port(5432));
            db.setUserName(url.userName());
            db.setDatabaseName(url.path().mid(1));
            ok = db.open();
            QSqlQuery q(db);
            for (const QString& s : statements)
                ok = ok && q.exec(s);
            if (tables && ok && q.exec(u"SELECT table_name FROM information_schema.tables WHERE table_schema = current_schema() ORDER BY 1"_s))
                while (q.next())
                    *tables << q.value(0).toString();
            q.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(u"pg-raw"_s);
        return ok;
    };
    // Another program's database that happens to have a table named like our version table.
    QVERIFY(raw({u"CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount NUMERIC)"_s,
                 u"CREATE TABLE hybridcal_schema (version INTEGER NOT NULL)"_s, u"INSERT INTO hybridcal_schema VALUES (4)"_s},
                nullptr));
    QStringList before;
    QVERIFY(raw({}, &before));
    for (const int target : {2, 4}) {
        QVERIFY(raw({u"UPDATE hybridcal_schema SET version = %1"_s.arg(target)}, nullptr));
        const auto db = Database::open(scratch.location());
        QVERIFY2(!db, "another program's PostgreSQL database was opened");
        QCOMPARE(db.error().code, StorageError::Code::NotADatabase);
        QVERIFY2(db.error().message.contains(u"another program"_s), qPrintable(db.error().message));
        QStringList after;
        QVERIFY(raw({}, &after));
        QCOMPARE(after, before);
    }
}

void TestDatabaseSafety::exportKeepsOperatorAndNotes()
{
    HC_SCRATCH_DATABASE(scratch);
    HC_OPEN(db, scratch.location());
    const qint64 profile = ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id;
    const QByteArray header = "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n"
                              "0.1,-2.3,74.6,-63.4,29.7,990.5,955.9,991.2,150.15\n"
                              "0.2,-2.4,62.3,-133.8,16.8,980.3,945.2,977.8,149.98\n";
    struct Case {
        QByteArray meta;
        QString operatorOption;
        QString expectedOperator;
    };
    const QList<Case> cases{
        {"# operator: J. Doe\n# note: first run\n# note: second line, with a comma\n# empty:\n", QString(), u"J. Doe"_s},
        {"# note: no operator in the file\n", u"QA"_s, u"QA"_s},
        {"# operator: J. Doe\n# temperature_note: 20.5 C\n", u"M. Müller"_s, u"M. Müller"_s},
    };
    for (const Case& c : cases) {
        const QString in = scratch.filePath(u"in.csv"_s);
        QVERIFY(writeFileAtomically(in, "# centre_mm: 0,0,1500\n" + c.meta + header));
        const auto first = importSessionFile(db, in, profile, c.operatorOption);
        QVERIFY2(first, first ? "" : qPrintable(first.error().message));
        const auto stored = SessionRepository(db).get(first->sessionId);
        QVERIFY(stored);
        QCOMPARE(stored->operatorName, c.expectedOperator);

        const QString out = scratch.filePath(u"out.csv"_s);
        QVERIFY(exportSessionFile(db, first->sessionId, out));
        const auto second = importSessionFile(db, out, profile); // no --operator: from the file
        QVERIFY2(second, second ? "" : qPrintable(second.error().message));
        const auto again = SessionRepository(db).get(second->sessionId);
        QVERIFY(again);
        QCOMPARE(again->operatorName, c.expectedOperator);
        // Every note the first import stored comes back, in order; the operator note says who
        // the stored operator is.
        QList<QPair<QString, QString>> expected = stored->notes;
        bool haveOperator = false;
        for (auto& [key, value] : expected)
            if (key == u"operator"_s && !haveOperator) {
                value = c.expectedOperator;
                haveOperator = true;
            }
        if (!haveOperator)
            expected.prepend({u"operator"_s, c.expectedOperator});
        QCOMPARE(again->notes, expected);
        // And a second export is the same file as the first.
        const QString out2 = scratch.filePath(u"out2.csv"_s);
        QVERIFY(exportSessionFile(db, second->sessionId, out2));
        QCOMPARE(fileBytes(out2), fileBytes(out));
    }
}

void TestDatabaseSafety::refusedImportCreatesNothing()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"new/folder/history.sqlite"_s);
    const auto refused = checkImportProfile(path, u"nope"_s);
    QVERIFY2(!refused, "an import for an unknown profile into a new database was allowed");
    QCOMPARE(refused.error().code, StorageError::Code::NotFound);
    QVERIFY2(refused.error().message.contains(u"no machine profile named 'nope'"_s), qPrintable(refused.error().message));
    QVERIFY2(refused.error().message.contains(QString::fromUtf16(kPaperPrototypeName)), qPrintable(refused.error().message));
    QVERIFY2(!QFileInfo::exists(dir.filePath(u"new"_s)), "a refused import created folders");

    // The profile every new database holds may start a history.
    QVERIFY(checkImportProfile(path, QString::fromUtf16(kPaperPrototypeName)));
    QVERIFY(!QFileInfo::exists(dir.filePath(u"new"_s))); // a check only: still nothing created

    // An existing database is asked when it is opened (it may hold the profile).
    const QString existing = dir.filePath(u"existing.sqlite"_s);
    QVERIFY(Database::open(existing));
    QVERIFY(checkImportProfile(existing, u"nope"_s));
}

namespace {

/// The PID of a process that has ended (a child that exited and was reaped).
qint64 deadPid()
{
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

bool plant(const QString& path, const QDateTime& modified)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write("SQLite format 3\0half-built", 26) != 26)
        return false;
    f.close();
    return f.open(QIODevice::ReadWrite) && f.setFileTime(modified, QFileDevice::FileModificationTime);
}

} // namespace

void TestDatabaseSafety::staleCreationFilesAreRemoved()
{
    // A creation killed midway leaves .NAME.creating-PID-N (and its -journal). The next writable
    // open removes those of processes that no longer run, and of a live PID that started after
    // the file was written (a reused PID); a creation that may still be running is left alone.
    QTemporaryDir dir;
    const QString path = dir.filePath(u"history.sqlite"_s);
    const qint64 dead = deadPid();
    QVERIFY(dead > 0);
    const QString me = QString::number(QCoreApplication::applicationPid());
    const QDateTime now = QDateTime::currentDateTime();
    const QString killed = dir.filePath(u".history.sqlite.creating-%1-3"_s.arg(dead));
    const QString killedJournal = killed + u"-journal"_s;
    const QString reused = dir.filePath(u".history.sqlite.creating-%1-9"_s.arg(me)); // written before this process began
    const QString running = dir.filePath(u".history.sqlite.creating-%1-4000"_s.arg(me));
    const QString foreign = dir.filePath(u".history.sqlite.creating-notes"_s); // not a name we make
    QVERIFY(plant(killed, now.addSecs(-60)));
    QVERIFY(plant(killedJournal, now.addSecs(-60)));
    QVERIFY(plant(reused, now.addDays(-3)));
    QVERIFY(plant(running, now));
    QVERIFY(plant(foreign, now.addDays(-3)));

    {
        HC_OPEN(db, path); // creates the database
        QVERIFY(ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName)));
    }
    QVERIFY2(!QFile::exists(killed), qPrintable(folderContent(path).join(u", "_s)));
    QVERIFY(!QFile::exists(killedJournal));
    QVERIFY2(!QFile::exists(reused), "the file of a reused PID was kept");
    QVERIFY2(QFile::exists(running), "a creation that may be running was removed");
    QVERIFY(QFile::exists(foreign));

    // Beside an existing database, a writable open tidies up as well; a read-only one does not.
    QVERIFY(plant(killed, now.addSecs(-60)));
    {
        Database::Options readOnly;
        readOnly.readOnly = true;
        auto db = Database::open(path, readOnly);
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
    }
    QVERIFY2(QFile::exists(killed), "a read-only open removed a file");
    {
        HC_OPEN(db, path);
        QVERIFY(!db.isReadOnly());
    }
    QVERIFY(!QFile::exists(killed));
    QVERIFY(QFile::exists(running));
}

void TestDatabaseSafety::backupOnFullDiskChangesNothing_data()
{
    QTest::addColumn<int>("freeBytes");
    QTest::newRow("disk full") << 0;
    QTest::newRow("room for part of the copy") << 12 * 1024;
}

void TestDatabaseSafety::backupOnFullDiskChangesNothing()
{
    // The copy NAME.bak-vN before the first migration fails for lack of space: the migration does
    // not run, the file stays byte-identical, no partial copy (nor -journal, -wal, -shm) remains,
    // and the message is one line that names the copy.
    QFETCH(int, freeBytes);
    QTemporaryDir dir;
    const QString mountPoint = dir.filePath(u"disk"_s);
    QVERIFY(QDir().mkpath(mountPoint));
    // 1 MB: with room again, the file, its copy and the WAL of every migration step fit.
    test::SmallDisk disk(mountPoint, 1024);
    if (!disk.mounted())
        QSKIP(qPrintable(disk.whyNot()));
    const QString path = mountPoint + u"/v1.sqlite"_s;
    QVERIFY(QFile::copy(test::testDataPath(u"storage/v1.sqlite"_s), path));
    QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner));
    const QByteArray before = fileBytes(path);
    {
        // Room for `freeBytes` only: a reserve of that size, removed once the rest is full.
        QFile reserve(mountPoint + u"/reserve"_s);
        QVERIFY(reserve.open(QIODevice::WriteOnly));
        QCOMPARE(reserve.write(QByteArray(freeBytes, 'r')), qint64(freeBytes));
        reserve.close();
        QVERIFY2(disk.fill(u"filler"_s), "the tmpfs did not fill up");
        QVERIFY(reserve.remove());
    }
    const QStringList folder = folderContent(path);

    const auto db = Database::open(path);
    QVERIFY2(!db, "a database was opened and upgraded without its backup copy");
    const QString message = db.error().message;
    QVERIFY2(!message.contains(u'\n'), qPrintable(message));
    QVERIFY2(message.contains(path + u".bak-v1"_s), qPrintable(message));
    QVERIFY2(message.contains(u"nothing was changed"_s), qPrintable(message));
    QVERIFY2(message.size() < 400, qPrintable(message));
    QVERIFY2(fileBytes(path) == before, "the database was changed although its backup failed");
    QCOMPARE(folderContent(path), folder); // no partial backup, nothing beside the file

    // With room again, the same file is copied and upgraded.
    QVERIFY(QFile::remove(mountPoint + u"/filler"_s));
    {
        auto upgraded = Database::open(path);
        QVERIFY2(upgraded, upgraded ? "" : qPrintable(upgraded.error().message));
        QCOMPARE(*upgraded->schemaVersion(), Database::kSchemaVersion);
    }
    QCOMPARE(rawPragma(path + u".bak-v1"_s, u"user_version"_s), 1);
}

QTEST_GUILESS_MAIN(TestDatabaseSafety)
#include "tst_databasesafety.moc"
