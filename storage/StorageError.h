#pragma once

#include "storage/FileError.h"

#include <QString>

#include <optional>

namespace hc::storage {

/// Why a storage operation did not happen, in words a user can act on. Nothing was written when
/// an operation returns one of these.
struct StorageError {
    enum class Code {
        CannotOpen,     ///< file not creatable, server unreachable, bad location
        NotADatabase,   ///< the file exists but is not a (HybridCal) database
        NewerSchema,    ///< written by a newer HybridCal
        NotFound,       ///< no such profile / session / calibration / test
        Conflict,       ///< a unique name already exists
        InUse,          ///< refused: other records depend on it
        InvalidInput,   ///< a file or value was refused before anything was written
        Busy,           ///< another writer held the database for too long
        ReadOnly,       ///< a write on a database that is read-only (no write access, or opened so)
        Sql,            ///< the database reported an error
    };
    StorageError() = default;
    StorageError(Code c, QString text, std::optional<FileError> where = std::nullopt)
        : code(c), message(std::move(text)), file(std::move(where))
    {
    }

    Code code = Code::Sql;
    QString message;
    std::optional<FileError> file; ///< for InvalidInput from a file: where

    QString toString() const { return message; }
};

} // namespace hc::storage
