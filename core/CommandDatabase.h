#pragma once

#include "storage/Database.h"
#include "storage/StorageError.h"

#include <QString>

#include <expected>
#include <optional>

namespace hc::core {

/// Whether opening a database for a command may create it.
enum class DatabaseCreation {
    MustExist, ///< a missing SQLite file that was named (--db, $HYBRIDCAL_DB) is refused
    MayCreate, ///< the importers: that is how a user starts a history (after the file was validated)
};

/// The database a command works on: `location` (the command's --db) if given, else
/// `$HYBRIDCAL_DB`, else `hybridcal.sqlite` in the user's application-data folder. Only
/// `MayCreate` creates a missing database that was named explicitly, so that a mistyped
/// location creates nothing; the built-in default location is created on first use, so that a
/// new workstation lists the prototype's profile.
std::expected<storage::Database, storage::StorageError> openCommandDatabase(const std::optional<QString>& location, DatabaseCreation creation);

} // namespace hc::core
