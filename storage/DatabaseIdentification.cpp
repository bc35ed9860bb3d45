#include "storage/DatabaseIdentification.h"

#include "storage/Database.h"

#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QUrl>

#include <unistd.h>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage::detail {

namespace {

/// Every table of `expected` is there with at least its columns.
bool contains(const Shape& actual, const Shape& expected)
{
    for (auto it = expected.begin(); it != expected.end(); ++it) {
        const auto found = actual.find(it.key());
        if (found == actual.end())
            return false;
        for (const QString& column : it.value())
            if (!found->contains(column))
                return false;
    }
    return true;
}

int pragmaValue(QSqlDatabase& db, const QString& pragma, bool* ok)
{
    QSqlQuery q(db);
    *ok = q.exec(u"PRAGMA "_s + pragma) && q.next();
    return *ok ? q.value(0).toInt() : 0;
}

} // namespace

/// The tables of an SQLite database with their sorted column names (SQLite's own excluded).
std::expected<Shape, QString> sqliteShape(QSqlDatabase& db)
{
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(u"SELECT m.name, p.name FROM sqlite_master AS m JOIN pragma_table_info(m.name) AS p "
                "WHERE m.type = 'table' AND m.name NOT LIKE 'sqlite_%' ORDER BY m.name, p.name"_s))
        return std::unexpected(q.lastError().text().simplified());
    Shape shape;
    while (q.next())
        shape[q.value(0).toString()].append(q.value(1).toString());
    for (QStringList& columns : shape)
        columns.sort(); // one order for every backend and collation
    return shape;
}

/// The tables (and views) of the current PostgreSQL schema with their sorted column names.
std::expected<Shape, QString> postgresShape(QSqlDatabase& db)
{
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(u"SELECT t.table_name, c.column_name FROM information_schema.tables AS t "
                "LEFT JOIN information_schema.columns AS c ON c.table_schema = t.table_schema AND c.table_name = t.table_name "
                "WHERE t.table_schema = current_schema() ORDER BY 1, 2"_s))
        return std::unexpected(q.lastError().text().simplified());
    Shape shape;
    while (q.next()) {
        QStringList& columns = shape[q.value(0).toString()];
        if (!q.value(1).isNull())
            columns.append(q.value(1).toString());
    }
    for (QStringList& columns : shape)
        columns.sort(); // the server's collation may order names differently from SQLite
    return shape;
}

/// Whether this process may write the file and create files beside it (-wal, -shm, journal,
/// backup). access() also says no on a read-only filesystem or an immutable file, even to root.
bool writable(const QString& path)
{
    const QByteArray file = QFile::encodeName(path);
    const QByteArray folder = QFile::encodeName(QFileInfo(path).absolutePath());
    return ::access(file.constData(), W_OK) == 0 && ::access(folder.constData(), W_OK) == 0;
}

/// A read-only connection to an SQLite file that creates nothing beside it: a WAL-mode file
/// whose -wal is absent (every change is in the file itself, no writer is connected) is read as
/// immutable, since a read-only WAL connection would otherwise create -wal and -shm (or fail in a
/// read-only folder). With a -wal there (a writer is connected, or one was killed), a plain
/// read-only connection shares that writer's -wal and -shm and sees its committed changes.
void setReadOnlyConnection(QSqlDatabase& db, const QString& path, bool walMode, int busyTimeoutMs)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool immutable = walMode && !QFileInfo::exists(absolute + u"-wal"_s);
    db.setDatabaseName(QUrl::fromLocalFile(absolute).toString(QUrl::FullyEncoded) + (immutable ? u"?mode=ro&immutable=1"_s : u"?mode=ro"_s));
    db.setConnectOptions(u"QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI;QSQLITE_BUSY_TIMEOUT=%1"_s.arg(busyTimeoutMs));
}


/// Identify an SQLite file on a read-only connection (see Database).
/// `unreadable` tells a file that could not be read (damaged, or changed under the read) from
/// one that was read and refused.
std::expected<SqliteIdentity, StorageError> identifySqlite(QSqlDatabase& db, const QString& display, bool* unreadable)
{
    using Code = StorageError::Code;
    const auto shape = sqliteShape(db); // the first read: a damaged header or page shows up here
    bool okId = false, okVersion = false;
    const qint32 applicationId = shape ? pragmaValue(db, u"application_id"_s, &okId) : 0;
    const int version = shape ? pragmaValue(db, u"user_version"_s, &okVersion) : 0;
    *unreadable = !shape || !okId || !okVersion;
    if (*unreadable)
        return std::unexpected(StorageError{Code::NotADatabase,
                                            u"'%1' is not a usable HybridCal database (%2); give another --db or restore a backup"_s.arg(
                                                display, shape ? db.lastError().text().simplified() : shape.error())});
    const StorageError foreign{Code::NotADatabase,
                               u"'%1' is an SQLite database of another program, not a HybridCal one; it was left as it is (give another --db)"_s.arg(display)};
    if (applicationId == Database::kApplicationId) {
        if (version > Database::kSchemaVersion)
            return std::unexpected(StorageError{Code::NewerSchema,
                                                u"'%1' was written by a newer HybridCal (schema version %2, this one knows up to %3); update HybridCal"_s.arg(
                                                    display)
                                                    .arg(version)
                                                    .arg(Database::kSchemaVersion)});
        if (version < 1)
            // Our application id with a version no HybridCal writes (0 or negative): not a file
            // this program made as it is; a version number means nothing here.
            return std::unexpected(StorageError{Code::NotADatabase,
                                                u"'%1' is marked as a HybridCal database but has no valid schema version (%2; versions start at 1); it was left as it is: restore a backup or give another --db"_s.arg(
                                                    display)
                                                    .arg(version)});
        if (!contains(*shape, Database::expectedTables(version)))
            return std::unexpected(StorageError{Code::NotADatabase,
                                                u"'%1' is a damaged HybridCal database (schema version %2 without all of its tables); restore a backup"_s.arg(
                                                    display)
                                                    .arg(version)});
        return SqliteIdentity{SqliteIdentity::Kind::Ours, version};
    }
    if (applicationId != 0)
        return std::unexpected(foreign);
    if (shape->isEmpty() && version == 0) {
        // Not even a view, index or trigger: nothing of anyone's to mix our tables into.
        QSqlQuery q(db);
        if (q.exec(u"SELECT count(*) FROM sqlite_master"_s) && q.next() && q.value(0).toLongLong() == 0)
            return SqliteIdentity{SqliteIdentity::Kind::Blank, 0};
        return std::unexpected(foreign);
    }
    if (version >= 1 && version <= Database::kSchemaVersion && *shape == Database::expectedTables(version))
        return SqliteIdentity{SqliteIdentity::Kind::Earlier, version};
    return std::unexpected(foreign);
}

} // namespace hc::storage::detail
