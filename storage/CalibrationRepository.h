#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>

#include <expected>
#include <optional>

namespace hc::storage {

class Database;

/// Calibration results, each stored with the session it was computed from.
class CalibrationRepository final {
public:
    explicit CalibrationRepository(Database& db) : m_db(db) {}

    /// Store a result for `record.sessionId`; returns its id. `created` defaults to now and
    /// `softwareVersion` to this build's version.
    std::expected<qint64, StorageError> add(const CalibrationRecord& record);
    /// The results of one session, oldest first.
    std::expected<QList<CalibrationRecord>, StorageError> listForSession(qint64 sessionId);
    /// The newest result of a session, if any.
    std::expected<std::optional<CalibrationRecord>, StorageError> latest(qint64 sessionId);
    std::expected<CalibrationRecord, StorageError> get(qint64 id);

private:
    Database& m_db;
};

} // namespace hc::storage
