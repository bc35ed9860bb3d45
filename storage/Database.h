#pragma once

#include "storage/StorageError.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QThread>
#include <QVariant>

#include <expected>
#include <initializer_list>
#include <type_traits>

namespace hc::storage {

enum class Backend { Sqlite, Postgres };

/// One open connection to the workstation database: an SQLite file or a PostgreSQL server
/// (`postgresql://user[:password]@host[:port]/name`). Each `Database` owns its own uniquely named
/// Qt connection and belongs to the thread that opened it: a worker thread opens its own
/// (architecture.md, "each thread its own named connection").
///
/// Opening brings the schema to `kSchemaVersion` with stepwise migrations, each in a
/// transaction; a new database gets the paper's prototype profile.
class Database final {
public:
    static constexpr int kSchemaVersion = 4;

    struct Options {
        int targetVersion = kSchemaVersion; ///< migrate up to this version (fixtures, tests)
        int busyTimeoutMs = 30000;          ///< how long a writer waits for another (SQLite)
        /// false: a missing SQLite file is refused instead of created (commands that only
        /// read or add to an existing history, so that a mistyped --db creates nothing).
        bool createIfMissing = true;
    };

    static std::expected<Database, StorageError> open(const QString& location);
    static std::expected<Database, StorageError> open(const QString& location, const Options& options);
    /// `$HYBRIDCAL_DB`, else `hybridcal.sqlite` in the user's application-data folder.
    static QString defaultLocation();
    static bool isPostgresUrl(const QString& location);

    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    Backend backend() const { return m_backend; }
    const QString& location() const { return m_location; }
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
            ++m_transactionDepth;
            Result r = body();
            --m_transactionDepth;
            if (!r)
                m_rollbackOnly = true;
            return r;
        }
        if (auto begun = beginWrite(); !begun)
            return std::unexpected(begun.error());
        m_transactionDepth = 1;
        m_rollbackOnly = false;
        Result r = body();
        m_transactionDepth = 0;
        if (!r || m_rollbackOnly) {
            rollback();
            if (r)
                return std::unexpected(StorageError{StorageError::Code::Sql, QStringLiteral("a nested write failed; nothing was written")});
            return r;
        }
        if (auto committed = commit(); !committed)
            return std::unexpected(committed.error());
        return r;
    }

    /// An error value from a failed statement, naming what was being done.
    StorageError sqlError(const QSqlError& error, const QString& what) const;

private:
    Database() = default;
    std::expected<void, StorageError> configure(const Options& options);
    std::expected<void, StorageError> migrateStep(int from);
    std::expected<void, StorageError> setSchemaVersion(int version);
    std::expected<void, StorageError> beginWrite();
    std::expected<void, StorageError> commit();
    void rollback();
    void close();

    QString m_name;
    QString m_location;
    Backend m_backend = Backend::Sqlite;
    QSqlDatabase m_db;
    QThread* m_thread = nullptr;
    int m_transactionDepth = 0;
    bool m_rollbackOnly = false;
};

} // namespace hc::storage
