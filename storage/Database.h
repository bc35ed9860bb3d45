#pragma once

#include "storage/StorageError.h"

#include <QMap>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QStringList>
#include <QThread>
#include <QVariant>

#include <expected>
#include <initializer_list>
#include <optional>
#include <utility>
#include <type_traits>

namespace hc::storage {

enum class Backend { Sqlite, Postgres };

/// One open connection to the workstation database: an SQLite file or a PostgreSQL server
/// (`postgresql://user[:password]@host[:port]/name`). Each `Database` owns its own uniquely named
/// Qt connection and belongs to the thread that opened it: a worker thread opens its own
/// (architecture.md, "each thread its own named connection").
///
/// Opening first identifies the database, reading only (SQLite: a read-only connection that
/// creates no -wal/-shm files), and changes nothing of a database it refuses:
///   - SQLite `PRAGMA application_id` is `kApplicationId` (set when we create a file): ours.
///     `user_version` above `kSchemaVersion` is a newer HybridCal's; the tables of the version
///     must be there.
///   - application_id 0 is how earlier HybridCal versions left their files: the file is ours
///     only when `user_version` is 1…kSchemaVersion and its tables and their columns are exactly
///     those of that version (expectedTables(), made by running our own migrations on an
///     in-memory database). Such a file gets our application id on its first writable open.
///     Application id 0 with no table at all (an interrupted first start) holds nothing to lose
///     and becomes a new HybridCal database.
///   - Anything else (another application id, other tables, an empty 0-byte file, not SQLite)
///     is refused untouched.
///   - PostgreSQL (no application id): an empty database, or `hybridcal_schema` plus exactly the
///     tables and columns of its version; anything else is refused before any DDL.
/// Only then is the connection configured (WAL, synchronous, foreign keys) and the schema brought
/// to the target version, one transaction per step; before the first step an existing SQLite
/// file is copied to `FILE.bak-vN` (VACUUM INTO; N = the version it had). A new SQLite file is
/// built under a temporary name and renamed into place when complete, so that no half-made or
/// empty database file is ever left behind. A new database gets the paper's prototype profile.
///
/// A database the user cannot write (file or folder not writable, read-only filesystem) or one
/// opened with Options::readOnly is opened read-only: reading works, every write is refused with
/// StorageError::Code::ReadOnly ("… is read-only …"), and a schema that would need an upgrade is
/// refused.
class Database final {
public:
    static constexpr int kSchemaVersion = 11;
    /// PRAGMA application_id of every SQLite file HybridCal creates: 'HYBC'.
    static constexpr qint32 kApplicationId = 0x48594243;

    struct Options {
        int targetVersion = kSchemaVersion; ///< migrate up to this version (fixtures, tests)
        int busyTimeoutMs = 30000;          ///< how long a writer waits for another (SQLite)
        /// false: a missing SQLite file is refused instead of created (commands that only
        /// read or add to an existing history, so that a mistyped --db creates nothing).
        bool createIfMissing = true;
        /// true: never write (no WAL switch, no migration, no -wal/-shm files where none are);
        /// writes fail with Code::ReadOnly. Set automatically when the file cannot be written.
        bool readOnly = false;
    };

    static std::expected<Database, StorageError> open(const QString& location);
    static std::expected<Database, StorageError> open(const QString& location, const Options& options);
    /// `$HYBRIDCAL_DB`, else `hybridcal.sqlite` in the user's application-data folder.
    static QString defaultLocation();
    static bool isPostgresUrl(const QString& location);
    /// Whether `location` already holds something open() would not create: an SQLite file that
    /// exists (whatever it holds), a PostgreSQL database with any table. Reads only.
    static std::expected<bool, StorageError> holdsData(const QString& location);
    /// The tables of schema `version` (1…kSchemaVersion) with their sorted column names, as our
    /// migrations make them; how files of earlier HybridCal versions are recognised.
    static const QMap<QString, QStringList>& expectedTables(int version);

    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    Backend backend() const { return m_backend; }
    /// Opened read-only (Options::readOnly, or the database cannot be written).
    bool isReadOnly() const { return m_readOnly; }
    /// Where the database is, for messages: the file, or the URL without its password.
    const QString& location() const { return m_displayLocation; }
    /// `location` as shown to a user: a PostgreSQL URL loses its password.
    static QString displayLocation(const QString& location);
    /// The Qt connection, for tests and diagnostics; only the opening thread may use it (the
    /// statement functions below return an error when another thread calls them).
    QSqlDatabase& connection();

    /// Current schema version (PRAGMA user_version; a one-row table on PostgreSQL).
    std::expected<int, StorageError> schemaVersion();
    /// Bring the schema up to `target` (≤ kSchemaVersion), one transaction per step.
    std::expected<void, StorageError> migrate(int target = kSchemaVersion);

    /// A prepared statement on this connection (placeholders `?`).
    std::expected<QSqlQuery, StorageError> prepare(const QString& sql);
    /// Bind `values` in order and execute.
    std::expected<void, StorageError> exec(QSqlQuery& query, std::initializer_list<QVariant> values = {});
    /// Prepare, bind, execute.
    std::expected<QSqlQuery, StorageError> run(const QString& sql, std::initializer_list<QVariant> values = {});
    /// Prepare, bind, execute a query of one integer column (ids) and give its values in order.
    std::expected<QList<qint64>, StorageError> ids(const QString& sql, std::initializer_list<QVariant> values = {});
    /// Execute a fixed statement of ours without values (schema DDL, which PostgreSQL cannot
    /// prepare). Never for text that comes from a user or a file.
    std::expected<void, StorageError> executeFixed(const QString& sql);
    /// Execute an INSERT … RETURNING id and give the new id.
    std::expected<qint64, StorageError> insert(const QString& sql, std::initializer_list<QVariant> values);

    /// Run `body` (returning std::expected<T, StorageError>) in one write transaction: committed
    /// when it succeeds, rolled back when it fails. On SQLite the transaction takes the write lock
    /// up front (BEGIN IMMEDIATE), so that concurrent writers queue behind the busy timeout
    /// instead of failing. Nested calls join the outer transaction.
    template <class Body>
    auto write(Body&& body) -> std::invoke_result_t<Body&>
    {
        using Result = std::invoke_result_t<Body&>;
        if (m_transactionDepth > 0) {
            // Nested: join the outer transaction. The guard restores the depth even when
            // `body` throws, and a failure (or exception) dooms the outer transaction.
            NestedGuard guard(*this);
            Result r = body();
            if (!r)
                guard.failed(r.error());
            guard.done();
            return r;
        }
        if (auto begun = beginWrite(); !begun)
            return std::unexpected(begun.error());
        // Rolls back and resets the state if `body` throws: the connection never stays inside
        // a transaction nobody will finish.
        OuterGuard guard(*this);
        Result r = body();
        std::optional<StorageError> nestedError = guard.finish();
        if (!r || nestedError) {
            rollback();
            if (r) // the body ignored a failed nested write: report that write's own error
                return std::unexpected(std::move(*nestedError));
            return r;
        }
        if (auto committed = commit(); !committed)
            return std::unexpected(committed.error());
        return r;
    }

    /// An error value from a failed statement, naming what was being done.
    StorageError sqlError(const QSqlError& error, const QString& what) const;

private:
    /// Depth bookkeeping of a nested write(), exception-safe.
    class NestedGuard final {
    public:
        explicit NestedGuard(Database& db) : m_db(db) { ++m_db.m_transactionDepth; }
        ~NestedGuard()
        {
            --m_db.m_transactionDepth;
            if (!m_done) // body threw
                m_db.markRollbackOnly(StorageError{StorageError::Code::Sql, QStringLiteral("a nested write was interrupted by an exception")});
        }
        NestedGuard(const NestedGuard&) = delete;
        NestedGuard& operator=(const NestedGuard&) = delete;
        void failed(const StorageError& e) { m_db.markRollbackOnly(e); }
        void done() { m_done = true; }

    private:
        Database& m_db;
        bool m_done = false;
    };
    /// The outermost write(): resets depth and the doomed flag, rolls back when body threw.
    class OuterGuard final {
    public:
        explicit OuterGuard(Database& db) : m_db(db)
        {
            m_db.m_transactionDepth = 1;
            m_db.m_firstNestedError.reset();
        }
        ~OuterGuard()
        {
            if (m_active) { // body threw
                m_db.m_transactionDepth = 0;
                m_db.m_firstNestedError.reset();
                m_db.rollback();
            }
        }
        OuterGuard(const OuterGuard&) = delete;
        OuterGuard& operator=(const OuterGuard&) = delete;
        /// Leave the transaction state; the first error of a failed nested write, if any.
        std::optional<StorageError> finish()
        {
            m_active = false;
            m_db.m_transactionDepth = 0;
            return std::exchange(m_db.m_firstNestedError, std::nullopt);
        }

    private:
        Database& m_db;
        bool m_active = true;
    };
    /// The first failure of a nested write is the one the outer write reports.
    void markRollbackOnly(const StorageError& e)
    {
        if (!m_firstNestedError)
            m_firstNestedError = e;
    }

    Database() = default;
    std::expected<void, StorageError> openSqlite(const QString& location, const Options& options);
    std::expected<void, StorageError> createSqlite(const QString& location, const Options& options);
    std::expected<void, StorageError> configurePostgres(const Options& options);
    std::expected<void, StorageError> stampApplicationId();
    std::expected<void, StorageError> migrateStep(int from);
    std::expected<void, StorageError> setSchemaVersion(int version);
    std::expected<void, StorageError> beginWrite();
    std::expected<void, StorageError> checkThread() const;
    std::expected<void, StorageError> commit();
    void rollback();
    void close();

    QString m_name;
    QString m_displayLocation;
    Backend m_backend = Backend::Sqlite;
    QSqlDatabase m_db;
    QThread* m_thread = nullptr;
    int m_transactionDepth = 0;
    bool m_readOnly = false;
    std::optional<StorageError> m_firstNestedError; ///< set: the outer write must roll back
};

} // namespace hc::storage
