#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>

#include <expected>
#include <optional>

namespace hc::storage {

class Database;

/// A calibration's circular tests: the latest one before it (no calibration, same profile, not
/// newer than the calibration) and the latest one that verifies it.
struct CircularTestPair {
    std::optional<CircularTestRecord> before;
    std::optional<CircularTestRecord> after;
};

/// Circular tests with their samples (one packed BLOB per test, up to 200 000 samples) and
/// ISO 230-4 figures.
class CircularTestRepository final {
public:
    explicit CircularTestRepository(Database& db) : m_db(db) {}

    std::expected<qint64, StorageError> add(const CircularTestRecord& test);
    /// Tests (of one profile if given), oldest first, without their samples.
    std::expected<QList<CircularTestRecord>, StorageError> list(std::optional<qint64> profileId = std::nullopt);
    /// One test with all its samples.
    std::expected<CircularTestRecord, StorageError> get(qint64 id);
    std::expected<CircularTestPair, StorageError> pairForCalibration(qint64 calibrationId);

private:
    std::expected<std::optional<CircularTestRecord>, StorageError> first(const QString& where, std::initializer_list<QVariant> values);
    Database& m_db;
};

} // namespace hc::storage
