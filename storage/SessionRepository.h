#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>

#include <expected>
#include <optional>

namespace hc::storage {

class Database;

/// Measurement sessions with their rows and notes. A session is written in one transaction:
/// it is stored whole or not at all.
class SessionRepository final {
public:
    explicit SessionRepository(Database& db) : m_db(db) {}

    /// Store a session (profile `profileId`, at least one row); returns its id.
    std::expected<qint64, StorageError> add(const SessionRecord& session);
    /// All sessions (of one profile if given), oldest first, with their latest calibration.
    std::expected<QList<SessionSummary>, StorageError> list(std::optional<qint64> profileId = std::nullopt);
    /// One session with its rows and notes.
    std::expected<SessionRecord, StorageError> get(qint64 id);
    /// The ids of the stored sessions imported from a file with this SHA-256 (hex), oldest first.
    std::expected<QList<qint64>, StorageError> findBySha256(const QString& sha256);
    /// Exclude (or re-include) one measurement from identification, with a reason.
    std::expected<void, StorageError> setExcluded(qint64 sessionId, int index, bool excluded, const QString& reason);
    /// Delete a session with its rows and calibrations.
    std::expected<void, StorageError> remove(qint64 id);

private:
    Database& m_db;
};

} // namespace hc::storage
