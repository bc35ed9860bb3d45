#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>
#include <QVariant>

#include <expected>
#include <initializer_list>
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
    /// Every result, by session then oldest first: one query however many sessions there are.
    std::expected<QList<CalibrationRecord>, StorageError> list();
    /// The newest result of a session, if any.
    std::expected<std::optional<CalibrationRecord>, StorageError> latest(qint64 sessionId);
    std::expected<CalibrationRecord, StorageError> get(qint64 id);
    /// Apply `event` to calibration `id` (storage/CalibrationLifecycle.h) and give its new state.
    /// An illegal transition is refused with Code::InvalidInput and changes nothing. Joins the
    /// caller's write transaction when there is one.
    std::expected<CalibrationState, StorageError> apply(qint64 id, CalibrationEvent event, const QString& reason = {});

private:
    /// `clause` is fixed text of this class (never user input); values are bound.
    std::expected<QList<CalibrationRecord>, StorageError> listWhere(const QString& clause, std::initializer_list<QVariant> values);

    Database& m_db;
};

} // namespace hc::storage
