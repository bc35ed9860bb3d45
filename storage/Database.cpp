#include "storage/Database.h"

#include "storage/DatabaseFiles.h"
#include "storage/DatabaseIdentification.h"
#include "storage/Schema.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStringList>
#include <QSqlError>
#include <QStandardPaths>
#include <QUrl>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

std::atomic<quint64> g_connectionCounter{0};

QString newConnectionName()
{
    return u"hybridcal-%1-%2"_s.arg(g_connectionCounter.fetch_add(1))
        .arg(reinterpret_cast<quintptr>(QThread::currentThread()), 0, 16);
}

/// Identifies the advisory lock that serialises migrations of one PostgreSQL database.
constexpr qint64 kMigrationLockKey = 0x4879627269644361; // "HybridCa"

bool isBusy(const QSqlError& e)
{
    const QString code = e.nativeErrorCode();
    // SQLITE_BUSY (5) only: another connection holds the lock. SQLITE_LOCKED (6) is a conflict
    // on the same connection, which no waiting resolves.
    return code == u"5" || e.text().contains(u"database is locked"_s) || e.text().contains(u"is busy"_s);
}

} // namespace

QString Database::displayLocation(const QString& location)
{
    if (!isPostgresUrl(location))
        return location;
    const QUrl url(location);
    if (url.isValid() && !url.host().isEmpty())
        return url.toString(QUrl::RemovePassword);
    // Not a URL Qt can take apart: drop anything between "user:" and "@" by hand.
    QString text = location;
    const qsizetype scheme = text.indexOf(u"://"_s) + 3;
    const qsizetype at = text.lastIndexOf(u'@');
    const qsizetype colon = text.indexOf(u':', scheme);
    if (at > scheme && colon > 0 && colon < at)
        text.remove(colon, at - colon);
    return text;
}

bool Database::isPostgresUrl(const QString& location)
{
    return location.startsWith(u"postgresql://"_s) || location.startsWith(u"postgres://"_s);
}

QString Database::defaultLocation()
{
    const QString env = qEnvironmentVariable("HYBRIDCAL_DB");
    if (!env.isEmpty())
        return env;
    QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (dir.isEmpty())
        dir = QDir::homePath() + u"/.local/share/HybridCal"_s;
    return dir + u"/hybridcal.sqlite"_s;
}

std::expected<Database, StorageError> Database::open(const QString& location)
{
    return open(location, Options{});
}

using detail::backupPath;
using detail::creationPath;
using detail::identifySqlite;
using detail::postgresShape;
using detail::removeStaleCreationFiles;
using detail::renameNoReplace;
using detail::setReadOnlyConnection;
using detail::Shape;
using detail::sqliteShape;
using detail::SqliteIdentity;
using detail::writable;

namespace {

/// A Qt connection removed when it goes out of scope.
class ScopedConnection final {
public:
    explicit ScopedConnection(const QString& driver) : m_name(newConnectionName() + u"-probe"_s)
    {
        m_db = QSqlDatabase::addDatabase(driver, m_name);
    }
    ~ScopedConnection()
    {
        m_db.close();
        m_db = QSqlDatabase();
        QSqlDatabase::removeDatabase(m_name);
    }
    ScopedConnection(const ScopedConnection&) = delete;
    ScopedConnection& operator=(const ScopedConnection&) = delete;
    QSqlDatabase& db() { return m_db; }

private:
    QString m_name;
    QSqlDatabase m_db;
};

/// Connect `db` (a QPSQL connection) to the database of a postgresql:// URL.
std::expected<void, StorageError> connectPostgres(QSqlDatabase& db, const QString& location)
{
    using Code = StorageError::Code;
    const QString display = Database::displayLocation(location);
    const QUrl url(location);
    const QString name = url.path().mid(1);
    if (!url.isValid() || url.host().isEmpty() || name.isEmpty())
        return std::unexpected(StorageError{Code::CannotOpen,
                                            u"'%1' is not a PostgreSQL URL of the form postgresql://user@host:port/name"_s.arg(display)});
    if (!QSqlDatabase::isDriverAvailable(u"QPSQL"_s))
        return std::unexpected(StorageError{Code::CannotOpen, u"the Qt PostgreSQL driver (QPSQL, Debian package libqt6sql6-psql) is not installed"_s});
    db.setHostName(url.host());
    db.setPort(url.port(5432));
    db.setDatabaseName(name);
    db.setUserName(url.userName());
    db.setPassword(url.password());
    db.setConnectOptions(u"connect_timeout=5"_s);
    if (!db.open()) {
        const QString reason = db.lastError().text().simplified();
        return std::unexpected(StorageError{Code::CannotOpen,
                                            u"cannot connect to PostgreSQL database '%1' at %2:%3 as '%4': %5"_s.arg(
                                                name, url.host(), QString::number(url.port(5432)), url.userName(), reason)});
    }
    return {};
}

} // namespace

const QMap<QString, QStringList>& Database::expectedTables(int version)
{
    // Our migrations, run once on an in-memory database: the shapes cannot drift from them.
    static const std::vector<Shape> shapes = [] {
        std::vector<Shape> out(kSchemaVersion + 1);
        Database memory;
        memory.m_name = newConnectionName() + u"-shapes"_s;
        memory.m_displayLocation = u":memory:"_s;
        memory.m_thread = QThread::currentThread();
        memory.m_db = QSqlDatabase::addDatabase(u"QSQLITE"_s, memory.m_name);
        memory.m_db.setDatabaseName(u":memory:"_s);
        if (!memory.m_db.open())
            qFatal("HybridCal: cannot open an in-memory SQLite database: %s", qPrintable(memory.m_db.lastError().text()));
        for (int v = 1; v <= kSchemaVersion; ++v) {
            const auto migrated = memory.migrate(v);
            const auto shape = migrated ? sqliteShape(memory.m_db) : std::unexpected(migrated.error().message);
            if (!shape)
                qFatal("HybridCal: the schema of version %d cannot be built: %s", v, qPrintable(shape.error()));
            out[static_cast<std::size_t>(v)] = *shape;
        }
        return out;
    }();
    static const Shape none;
    return version >= 1 && version <= kSchemaVersion ? shapes[static_cast<std::size_t>(version)] : none;
}

std::expected<bool, StorageError> Database::holdsData(const QString& location)
{
    if (!isPostgresUrl(location))
        return QFileInfo::exists(location);
    ScopedConnection probe(u"QPSQL"_s);
    if (auto connected = connectPostgres(probe.db(), location); !connected)
        return std::unexpected(connected.error());
    const auto shape = postgresShape(probe.db());
    if (!shape)
        return std::unexpected(StorageError{StorageError::Code::Sql, u"listing the tables of '%1': %2"_s.arg(displayLocation(location), shape.error())});
    return !shape->isEmpty();
}

std::expected<Database, StorageError> Database::open(const QString& location, const Options& options)
{
    using Code = StorageError::Code;
    if (location.trimmed().isEmpty())
        return std::unexpected(StorageError{Code::CannotOpen, u"no database given (--db FILE.sqlite or postgresql://user@host:port/name)"_s});
    if (options.targetVersion < 1 || options.targetVersion > kSchemaVersion)
        return std::unexpected(StorageError{Code::CannotOpen, u"schema version %1 does not exist"_s.arg(options.targetVersion)});

    Database db;
    db.m_displayLocation = displayLocation(location); // never the password: it goes into messages
    db.m_thread = QThread::currentThread();
    db.m_name = newConnectionName();

    if (!isPostgresUrl(location)) {
        db.m_backend = Backend::Sqlite;
        if (auto opened = db.openSqlite(location, options); !opened)
            return std::unexpected(opened.error());
        return db;
    }
    db.m_backend = Backend::Postgres;
    db.m_db = QSqlDatabase::addDatabase(u"QPSQL"_s, db.m_name);
    if (auto connected = connectPostgres(db.m_db, location); !connected)
        return std::unexpected(connected.error());
    if (auto configured = db.configurePostgres(options); !configured)
        return std::unexpected(configured.error());
    return db;
}

std::expected<void, StorageError> Database::createSqlite(const QString& location, const Options& options)
{
    using Code = StorageError::Code;
    const QFileInfo info(location);
    if (!QDir().mkpath(info.absolutePath()))
        return std::unexpected(StorageError{Code::CannotOpen, u"cannot create the folder '%1'"_s.arg(info.absolutePath())});
    removeStaleCreationFiles(location);
    const QString building = creationPath(location);
    const auto discard = [&] {
        QFile::remove(building);
        QFile::remove(building + u"-journal"_s);
    };
    {
        Database fresh;
        fresh.m_backend = Backend::Sqlite;
        fresh.m_displayLocation = m_displayLocation;
        fresh.m_thread = m_thread;
        fresh.m_name = newConnectionName();
        fresh.m_db = QSqlDatabase::addDatabase(u"QSQLITE"_s, fresh.m_name);
        fresh.m_db.setDatabaseName(building);
        if (!fresh.m_db.open()) {
            const QString reason = fresh.m_db.lastError().text();
            fresh.close();
            discard();
            return std::unexpected(StorageError{Code::CannotOpen, u"cannot create '%1': %2"_s.arg(location, reason)});
        }
        auto made = fresh.migrate(options.targetVersion);
        if (made)
            made = fresh.stampApplicationId();
        if (!made) {
            fresh.close();
            discard();
            return std::unexpected(StorageError{made.error().code, u"cannot create '%1': %2"_s.arg(location, made.error().message)});
        }
    }
    if (!renameNoReplace(building, location)) {
        const int error = errno;
        discard();
        if (error != EEXIST) // EEXIST: another process created it meanwhile, which is as good
            return std::unexpected(StorageError{Code::CannotOpen, u"cannot create '%1': %2"_s.arg(location, QString::fromLocal8Bit(std::strerror(error)))});
    }
    return {};
}

std::expected<void, StorageError> Database::openSqlite(const QString& location, const Options& options)
{
    using Code = StorageError::Code;
    if (!QSqlDatabase::isDriverAvailable(u"QSQLITE"_s))
        return std::unexpected(StorageError{Code::CannotOpen, u"the Qt SQLite driver (QSQLITE, Debian package libqt6sql6-sqlite) is not installed"_s});
    const QFileInfo info(location);
    if (info.isDir())
        return std::unexpected(StorageError{Code::CannotOpen, u"'%1' is a folder, not a database file"_s.arg(location)});
    if (!info.exists()) {
        if (!options.createIfMissing || options.readOnly)
            return std::unexpected(StorageError{Code::NotFound, u"no HybridCal database at %1; check --db"_s.arg(location)});
        if (auto created = createSqlite(location, options); !created)
            return created;
    }

    // Identify before the driver writes anything: not SQLite, empty, another program's, newer.
    QByteArray header;
    {
        QFile file(location);
        if (!file.open(QIODevice::ReadOnly))
            return std::unexpected(StorageError{Code::CannotOpen, u"cannot read '%1': %2"_s.arg(location, file.errorString())});
        header = file.read(100);
    }
    if (header.isEmpty())
        return std::unexpected(StorageError{Code::NotADatabase,
                                            u"'%1' is an empty file, not a HybridCal database; give another --db or remove the file"_s.arg(location)});
    if (!header.startsWith(QByteArray("SQLite format 3\0", 16)))
        return std::unexpected(StorageError{Code::NotADatabase,
                                            u"'%1' is not a HybridCal database (not an SQLite file); give another --db or move the file away"_s.arg(location)});
    // SQLite opens a file through its WAL when the write version (byte 19) says so, and marks
    // WAL files with 2 in the read version (byte 18) as well; either makes it a WAL file here,
    // so that no read-only connection creates a -wal/-shm pair beside a damaged header.
    const bool walMode = header.size() > 19 && (header.at(18) == 2 || header.at(19) == 2);
    const bool readOnly = options.readOnly || !writable(location);
    {
        ScopedConnection probe(u"QSQLITE"_s);
        setReadOnlyConnection(probe.db(), location, walMode, options.busyTimeoutMs);
        if (!probe.db().open())
            return std::unexpected(StorageError{Code::CannotOpen, u"cannot open '%1': %2"_s.arg(location, probe.db().lastError().text())});
        bool unreadable = false;
        auto identity = identifySqlite(probe.db(), m_displayLocation, &unreadable);
        if (unreadable && walMode) {
            // Read as immutable, the file may have been checkpointed into by a writer that
            // started meanwhile: once more, with the WAL's locking if that writer is still
            // connected (its -wal is there), else immutable again (it has finished). Never a
            // plain read-only connection without a -wal: it would create an empty -wal/-shm pair
            // beside a file that is then refused as damaged.
            probe.db().close();
            setReadOnlyConnection(probe.db(), location, walMode, options.busyTimeoutMs);
            if (probe.db().open())
                identity = identifySqlite(probe.db(), m_displayLocation, &unreadable);
        }
        if (!identity)
            return std::unexpected(identity.error());
        if (identity->version < options.targetVersion) {
            if (readOnly)
                return std::unexpected(StorageError{Code::ReadOnly,
                                                    u"'%1' is read-only, and its schema version %2 needs an upgrade to %3 first; open it once with write access"_s.arg(
                                                        m_displayLocation)
                                                        .arg(identity->version)
                                                        .arg(options.targetVersion)});
            if (identity->kind != SqliteIdentity::Kind::Blank) {
                // A copy of the file as it was, before the first step changes it.
                const QString backup = backupPath(location, identity->version);
                QSqlQuery q(probe.db());
                if (!q.prepare(u"VACUUM INTO ?"_s) || (q.addBindValue(backup), !q.exec())) {
                    const QString reason = q.lastError().text().simplified();
                    QFile::remove(backup);
                    return std::unexpected(StorageError{Code::CannotOpen,
                                                        u"cannot copy '%1' to %2 before upgrading it from schema version %3 (%4); nothing was changed"_s.arg(
                                                            m_displayLocation, backup)
                                                            .arg(identity->version)
                                                            .arg(reason)});
                }
            }
        }
    }

    m_readOnly = readOnly;
    if (!readOnly)
        removeStaleCreationFiles(location); // ours to tidy only once the file is known to be ours
    m_db = QSqlDatabase::addDatabase(u"QSQLITE"_s, m_name);
    if (readOnly) {
        setReadOnlyConnection(m_db, location, walMode, options.busyTimeoutMs);
    } else {
        m_db.setDatabaseName(location);
        m_db.setConnectOptions(u"QSQLITE_BUSY_TIMEOUT=%1"_s.arg(options.busyTimeoutMs));
    }
    if (!m_db.open())
        return std::unexpected(StorageError{Code::CannotOpen, u"cannot open '%1': %2"_s.arg(location, m_db.lastError().text())});
    QStringList pragmas{u"PRAGMA foreign_keys = ON"_s, u"PRAGMA busy_timeout = %1"_s.arg(options.busyTimeoutMs)};
    if (!readOnly)
        pragmas << u"PRAGMA journal_mode = WAL"_s << u"PRAGMA synchronous = NORMAL"_s;
    for (const QString& pragma : pragmas) {
        QSqlQuery q(m_db);
        if (!q.exec(pragma))
            return std::unexpected(StorageError{isBusy(q.lastError()) ? Code::Busy : Code::NotADatabase,
                                                u"cannot use '%1' as a database (%2): %3"_s.arg(m_displayLocation, pragma, q.lastError().text())});
    }
    if (readOnly)
        return {};
    if (auto migrated = migrate(options.targetVersion); !migrated)
        return migrated;
    return stampApplicationId();
}

std::expected<void, StorageError> Database::stampApplicationId()
{
    QSqlQuery q(m_db);
    if (!q.exec(u"PRAGMA application_id"_s) || !q.next())
        return std::unexpected(sqlError(q.lastError(), u"reading the application id of '%1'"_s.arg(m_displayLocation)));
    if (q.value(0).toInt() == kApplicationId)
        return {};
    q.finish();
    // PRAGMA takes no parameters; the value is our constant.
    return write([&] { return executeFixed(u"PRAGMA application_id = %1"_s.arg(kApplicationId)); });
}

std::expected<void, StorageError> Database::configurePostgres(const Options& options)
{
    using Code = StorageError::Code;
    QSqlQuery q(m_db);
    q.exec(u"SET client_min_messages TO WARNING"_s);
    if (options.readOnly) {
        m_readOnly = true;
        if (!q.exec(u"SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY"_s))
            return std::unexpected(sqlError(q.lastError(), u"opening '%1' read-only"_s.arg(m_displayLocation)));
    }
    q.finish();
    // Identify before any DDL (migration 1 would mix our tables into another program's).
    auto shape = postgresShape(m_db);
    if (!shape)
        return std::unexpected(StorageError{Code::Sql, u"listing the tables of '%1': %2"_s.arg(m_displayLocation, shape.error())});
    int version = 0;
    if (shape->contains(u"hybridcal_schema"_s)) {
        const auto v = schemaVersion();
        if (!v)
            return std::unexpected(v.error());
        version = *v;
        if (version > kSchemaVersion)
            return std::unexpected(StorageError{Code::NewerSchema,
                                                u"'%1' was written by a newer HybridCal (schema version %2, this one knows up to %3); update HybridCal"_s.arg(
                                                    m_displayLocation)
                                                    .arg(version)
                                                    .arg(kSchemaVersion)});
        const QStringList versionColumns = shape->take(u"hybridcal_schema"_s);
        if (versionColumns != QStringList{u"version"_s} || version < 1 || *shape != expectedTables(version))
            version = -1;
    } else if (!shape->isEmpty()) {
        version = -1;
    }
    if (version < 0)
        return std::unexpected(StorageError{Code::NotADatabase,
                                            u"the PostgreSQL database '%1' holds %2 table(s) of another program, not a HybridCal "
                                            "history; it was left as it is (give an empty database or another --db)"_s.arg(m_displayLocation)
                                                .arg(shape->size())});
    if (version < options.targetVersion && m_readOnly)
        return std::unexpected(StorageError{Code::ReadOnly,
                                            version == 0 ? u"the PostgreSQL database '%1' is empty, and opened read-only"_s.arg(m_displayLocation)
                                                         : u"'%1' is opened read-only, and its schema version %2 needs an upgrade to %3 first"_s.arg(
                                                               m_displayLocation)
                                                               .arg(version)
                                                               .arg(options.targetVersion)});
    if (m_readOnly)
        return {};
    return migrate(options.targetVersion);
}

Database::Database(Database&& other) noexcept
    : m_name(std::exchange(other.m_name, QString())),
      m_displayLocation(std::move(other.m_displayLocation)),
      m_backend(other.m_backend),
      m_db(std::exchange(other.m_db, QSqlDatabase())),
      m_thread(other.m_thread),
      m_transactionDepth(other.m_transactionDepth),
      m_readOnly(other.m_readOnly),
      m_firstNestedError(std::move(other.m_firstNestedError))
{
}

Database& Database::operator=(Database&& other) noexcept
{
    if (this != &other) {
        close();
        m_name = std::exchange(other.m_name, QString());
        m_displayLocation = std::move(other.m_displayLocation);
        m_backend = other.m_backend;
        m_db = std::exchange(other.m_db, QSqlDatabase());
        m_thread = other.m_thread;
        m_transactionDepth = other.m_transactionDepth;
        m_readOnly = other.m_readOnly;
        m_firstNestedError = std::move(other.m_firstNestedError);
    }
    return *this;
}

Database::~Database() { close(); }

void Database::close()
{
    if (m_name.isEmpty())
        return;
    if (m_db.isOpen())
        m_db.close();
    m_db = QSqlDatabase();
    QSqlDatabase::removeDatabase(m_name);
    m_name.clear();
}

QSqlDatabase& Database::connection()
{
    return m_db;
}

std::expected<void, StorageError> Database::checkThread() const
{
    // Qt's SQL connections belong to the thread that opened them; using one elsewhere corrupts
    // driver state. A returned error (not an assertion, absent in release builds) says so.
    if (QThread::currentThread() != m_thread)
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"the database connection to '%1' was used from a thread that did not open it; "
                                            "each thread must open its own (Database::open)"_s.arg(m_displayLocation)});
    return {};
}

namespace {
/// "INSERT INTO measurements …": what a statement was doing, for its error message.
QString statementSummary(const QString& sql)
{
    const QString simple = sql.simplified();
    const QStringList words = simple.split(u' ');
    QString head = words.mid(0, 4).join(u' ');
    return words.size() > 4 ? head + u" …"_s : head;
}
} // namespace

StorageError Database::sqlError(const QSqlError& error, const QString& what) const
{
    using Code = StorageError::Code;
    const QString code = error.nativeErrorCode();
    const QString text = error.text().simplified();
    if (isBusy(error))
        return {Code::Busy, u"%1: the database stayed locked by another writer; try again (%2)"_s.arg(what, text), std::nullopt};
    if (code == u"8" || code == u"25006" || text.contains(u"readonly database"_s))
        return {Code::ReadOnly, u"%1: '%2' is read-only (no write access, or opened read-only) (%3)"_s.arg(what, m_displayLocation, text), std::nullopt};
    if (code == u"23505" || text.contains(u"UNIQUE constraint failed"_s))
        return {Code::Conflict, u"%1: the name is already taken (%2)"_s.arg(what, text), std::nullopt};
    if (code == u"23503" || text.contains(u"FOREIGN KEY constraint failed"_s))
        return {Code::InUse, u"%1: other records refer to it or it refers to a missing record (%2)"_s.arg(what, text), std::nullopt};
    return {Code::Sql, u"%1: %2"_s.arg(what, text), std::nullopt};
}

std::expected<QSqlQuery, StorageError> Database::prepare(const QString& sql)
{
    if (auto owned = checkThread(); !owned)
        return std::unexpected(owned.error());
    QSqlQuery query(m_db);
    query.setForwardOnly(true);
    if (!query.prepare(sql))
        return std::unexpected(sqlError(query.lastError(), u"preparing %1 on '%2'"_s.arg(statementSummary(sql), m_displayLocation)));
    return query;
}

std::expected<void, StorageError> Database::exec(QSqlQuery& query, std::initializer_list<QVariant> values)
{
    int i = 0;
    for (const QVariant& v : values)
        query.bindValue(i++, v);
    if (auto owned = checkThread(); !owned)
        return owned;
    if (!query.exec())
        return std::unexpected(sqlError(query.lastError(), u"%1 on '%2' failed"_s.arg(statementSummary(query.lastQuery()), m_displayLocation)));
    return {};
}

std::expected<QSqlQuery, StorageError> Database::run(const QString& sql, std::initializer_list<QVariant> values)
{
    auto query = prepare(sql);
    if (!query)
        return query;
    if (auto done = exec(*query, values); !done)
        return std::unexpected(done.error());
    return query;
}

std::expected<QList<qint64>, StorageError> Database::ids(const QString& sql, std::initializer_list<QVariant> values)
{
    auto q = run(sql, values);
    if (!q)
        return std::unexpected(q.error());
    QList<qint64> out;
    while (q->next())
        out.append(q->value(0).toLongLong());
    return out;
}

std::expected<void, StorageError> Database::executeFixed(const QString& sql)
{
    if (auto owned = checkThread(); !owned)
        return owned;
    QSqlQuery query(m_db);
    if (!query.exec(sql))
        return std::unexpected(sqlError(query.lastError(), u"%1 on '%2' failed"_s.arg(statementSummary(sql), m_displayLocation)));
    return {};
}

std::expected<qint64, StorageError> Database::insert(const QString& sql, std::initializer_list<QVariant> values)
{
    auto query = run(sql + u" RETURNING id"_s, values);
    if (!query)
        return std::unexpected(query.error());
    if (!query->next())
        return std::unexpected(StorageError{StorageError::Code::Sql, u"the database did not return the new record's id"_s});
    const qint64 id = query->value(0).toLongLong();
    query->finish(); // an unfinished INSERT … RETURNING would keep the transaction from committing
    return id;
}

std::expected<int, StorageError> Database::schemaVersion()
{
    if (auto owned = checkThread(); !owned)
        return std::unexpected(owned.error());
    QSqlQuery q(m_db);
    if (m_backend == Backend::Sqlite) {
        if (!q.exec(u"PRAGMA user_version"_s) || !q.next())
            return std::unexpected(sqlError(q.lastError(), u"reading the schema version of '%1'"_s.arg(m_displayLocation)));
        return q.value(0).toInt();
    }
    if (!q.exec(u"SELECT to_regclass('hybridcal_schema') IS NOT NULL"_s) || !q.next())
        return std::unexpected(sqlError(q.lastError(), u"reading the schema version of '%1'"_s.arg(m_displayLocation)));
    if (!q.value(0).toBool())
        return 0;
    if (!q.exec(u"SELECT version FROM hybridcal_schema"_s))
        return std::unexpected(sqlError(q.lastError(), u"reading the schema version of '%1'"_s.arg(m_displayLocation)));
    return q.next() ? q.value(0).toInt() : 0;
}

std::expected<void, StorageError> Database::setSchemaVersion(int version)
{
    if (m_backend == Backend::Sqlite) {
        // PRAGMA takes no parameters; the value is a small integer of ours, never user text.
        QSqlQuery q(connection());
        if (!q.exec(u"PRAGMA user_version = %1"_s.arg(version)))
            return std::unexpected(sqlError(q.lastError(), u"setting the schema version"_s));
        return {};
    }
    if (auto r = executeFixed(u"CREATE TABLE IF NOT EXISTS hybridcal_schema (version INTEGER NOT NULL)"_s); !r)
        return r;
    if (auto r = executeFixed(u"DELETE FROM hybridcal_schema"_s); !r)
        return r;
    if (auto r = run(u"INSERT INTO hybridcal_schema (version) VALUES (?)"_s, {version}); !r)
        return std::unexpected(r.error());
    return {};
}

std::expected<void, StorageError> Database::migrate(int target)
{
    while (true) {
        const auto current = schemaVersion();
        if (!current)
            return std::unexpected(current.error());
        if (*current >= target)
            return {};
        // Each step in its own transaction; another process may have run it meanwhile, so the
        // version is read again under the write lock.
        auto stepped = write([&]() -> std::expected<void, StorageError> {
            if (m_backend == Backend::Postgres)
                if (auto locked = run(u"SELECT pg_advisory_xact_lock(?)"_s, {kMigrationLockKey}); !locked)
                    return std::unexpected(locked.error());
            const auto v = schemaVersion();
            if (!v)
                return std::unexpected(v.error());
            if (*v >= target)
                return {};
            if (auto applied = applyMigration(*this, *v + 1); !applied)
                return applied;
            return setSchemaVersion(*v + 1);
        });
        if (!stepped)
            return std::unexpected(StorageError{stepped.error().code,
                                                u"upgrading '%1' from schema version %2 failed, nothing was changed: %3"_s.arg(
                                                    m_displayLocation)
                                                    .arg(*current)
                                                    .arg(stepped.error().message)});
    }
}

std::expected<void, StorageError> Database::beginWrite()
{
    if (auto owned = checkThread(); !owned)
        return owned;
    if (m_readOnly)
        return std::unexpected(StorageError{StorageError::Code::ReadOnly,
                                            u"'%1' is read-only (no write access, or opened read-only): nothing can be stored in it"_s.arg(m_displayLocation)});
    // One attempt: the busy timeout already waits up to busyTimeoutMs for another writer, and
    // SQLITE_LOCKED (a conflict on this very connection) would only fail again.
    const QString begin = m_backend == Backend::Sqlite ? u"BEGIN IMMEDIATE"_s : u"BEGIN"_s;
    QSqlQuery q(m_db);
    if (q.exec(begin))
        return {};
    return std::unexpected(sqlError(q.lastError(), u"starting a write transaction on '%1'"_s.arg(m_displayLocation)));
}

std::expected<void, StorageError> Database::commit()
{
    QSqlQuery q(connection());
    if (q.exec(u"COMMIT"_s))
        return {};
    const StorageError error = sqlError(q.lastError(), u"committing to '%1'"_s.arg(m_displayLocation));
    rollback();
    return std::unexpected(error);
}

void Database::rollback()
{
    QSqlQuery q(connection());
    q.exec(u"ROLLBACK"_s);
}

} // namespace hc::storage
