#pragma once

// Storing a calibration: its session (new or already stored), the calibration record and the
// circular tests that go with it, in one write transaction. The wizard's Save page and
// `calibrate --session ID` both store through here.

#include "solver/Identification.h"
#include "storage/Records.h"

#include <QJsonObject>
#include <QList>
#include <QString>

#include <expected>
#include <functional>
#include <variant>

namespace hc::storage {
class Database;
}

namespace hc::core {

/// A circular test stored with the calibration. `verifiesCalibration`: the test after
/// compensation, linked to the new calibration. A record with an id is already stored: it is
/// linked (when it verifies), not stored again.
struct CircularTestToStore {
    storage::CircularTestRecord record;
    bool verifiesCalibration = false;
};

/// A session to store first, or the id of one already in the database.
using SessionToStore = std::variant<storage::SessionRecord, qint64>;

struct StoredCalibration {
    qint64 sessionId = 0;
    qint64 calibrationId = 0;
    QList<qint64> circularTestIds; ///< in the order given
};

/// The calibration record of `summary` for session `sessionId`; `report` is stored as the
/// record's report JSON.
storage::CalibrationRecord calibrationRecord(qint64 sessionId, const solver::CalibrationSummary& summary, const QJsonObject& report);

/// Store the session (when new), the calibration and the circular tests of machine profile
/// `profileId` in one transaction: everything is stored or, on any failure, nothing. Returns the
/// ids written, or the storage's message. `beforeCommit`, when given, is the last step inside the
/// transaction (the Save page puts its staged files in place there): its failure rolls the
/// records back. `compensationExported`: the staged files hold the calibration's parameter file
/// (the compensation the controller loads), so it is stored in that state.
using BeforeCommit = std::function<std::expected<void, QString>()>;
std::expected<StoredCalibration, QString> storeCalibration(storage::Database& db, qint64 profileId, const SessionToStore& session,
                                                           const solver::CalibrationSummary& summary, const QJsonObject& report,
                                                           const QList<CircularTestToStore>& tests = {},
                                                           const BeforeCommit& beforeCommit = {}, bool compensationExported = false);

} // namespace hc::core
