#pragma once

// Internal to storage/ (Database.cpp only): the files an SQLite database makes beside itself --
// the backup copy before a migration, the file a new database is built in before it is renamed
// into place, and what a creation killed midway left behind.

#include <QString>

namespace hc::storage::detail {

/// NAME.bak-vN, or NAME.bak-vN-2, -3 … when an earlier copy of that version is there.
QString backupPath(const QString& path, int version);

/// Where a new SQLite file is built before it is renamed into place: .NAME.creating-PID-N.
QString creationPath(const QString& path);

/// Remove the creation files of `path` (and their -journal) whose process no longer runs, or
/// runs but started after the file was written (a reused PID). A creation in progress stays.
void removeStaleCreationFiles(const QString& path);

/// Move `from` to `to` unless `to` exists (atomic; never replaces). errno on failure.
bool renameNoReplace(const QString& from, const QString& to);

} // namespace hc::storage::detail
