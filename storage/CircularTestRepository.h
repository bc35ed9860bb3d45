#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>

#include <expected>
#include <optional>

namespace hc::storage {

class Database;

/// A calibration's circular tests: the latest "before" test of the same profile not newer than
/// the calibration, and the latest test that verifies it. The role is stored with each test
/// (schema 4): a test stored with a calibration stays an "after" test when that calibration is
/// deleted (its calibration_id becomes NULL, the test and its samples are kept).
struct CircularTestPair {
    std::optional<CircularTestRecord> before;
    std::optional<CircularTestRecord> after;
};

/// Circular tests with their samples (one packed BLOB per test, up to 200 000 samples) and
/// ISO 230-4 figures.
class CircularTestRepository final {
public:
    explicit CircularTestRepository(Database& db) : m_db(db) {}

    /// Store a test; with `calibrationId` it is an "after" test of that calibration, which must
    /// belong to a session of the test's profile and is then verified (a rejected calibration
    /// is refused, nothing is stored).
    std::expected<qint64, StorageError> add(const CircularTestRecord& test);
    /// Tests (of one profile if given), oldest first, without their samples.
    std::expected<QList<CircularTestRecord>, StorageError> list(std::optional<qint64> profileId = std::nullopt);
    /// One test with all its samples.
    std::expected<CircularTestRecord, StorageError> get(qint64 id);
    std::expected<CircularTestPair, StorageError> pairForCalibration(qint64 calibrationId);
    /// Link a stored test (imported days later, say) to calibration `calibrationId` as its
    /// "after" test, and mark the calibration verified, in one transaction. Refused: a test of
    /// another profile, one that already verifies another calibration, a rejected calibration.
    std::expected<void, StorageError> linkToCalibration(qint64 testId, qint64 calibrationId);
    /// The ids of the stored tests imported from a file with this SHA-256 (hex), oldest first.
    std::expected<QList<qint64>, StorageError> findBySha256(const QString& sha256);

private:
    std::expected<qint64, StorageError> insertTest(const CircularTestRecord& test, const QByteArray& blob);
    std::expected<std::optional<CircularTestRecord>, StorageError> first(const QString& where, std::initializer_list<QVariant> values);
    Database& m_db;
};

} // namespace hc::storage
