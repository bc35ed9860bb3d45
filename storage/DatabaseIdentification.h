#pragma once

// Internal to storage/ (Database.cpp only): what an existing database is, found read-only
// before anything writes to it -- the tables and columns it holds, our application id and schema
// version, or another program's file -- and the read-only SQLite connection that creates nothing
// beside the file.

#include "storage/StorageError.h"

#include <QMap>
#include <QSqlDatabase>
#include <QString>
#include <QStringList>

#include <expected>

namespace hc::storage::detail {

/// Table name → its sorted column names.
using Shape = QMap<QString, QStringList>;

/// The tables of an SQLite database with their sorted column names (SQLite's own excluded).
std::expected<Shape, QString> sqliteShape(QSqlDatabase& db);

/// The tables (and views) of the current PostgreSQL schema with their sorted column names.
std::expected<Shape, QString> postgresShape(QSqlDatabase& db);

/// Whether this process may write the file and create files beside it (-wal, -shm, journal,
/// backup).
bool writable(const QString& path);

/// Point `db` (a QSQLITE connection, not open) at `path` read-only, creating nothing beside it:
/// immutable for a WAL-mode file (`walMode`) without a -wal, else a plain read-only connection.
void setReadOnlyConnection(QSqlDatabase& db, const QString& path, bool walMode, int busyTimeoutMs);

/// What a file turned out to be.
struct SqliteIdentity {
    enum class Kind { Ours, Earlier, Blank } kind = Kind::Blank;
    int version = 0;
};

/// Identify an SQLite file on a read-only connection (see Database): ours (with its version),
/// an earlier HybridCal file without our application id, or a blank one; otherwise the one-line
/// refusal. `unreadable` tells a file that could not be read (damaged, or changed under the
/// read) from one that was read and refused.
std::expected<SqliteIdentity, StorageError> identifySqlite(QSqlDatabase& db, const QString& display, bool* unreadable);

} // namespace hc::storage::detail
