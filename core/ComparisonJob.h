#pragma once

// Comparing two stored calibrations (issue 12): what they predict over the workspace, with the
// combined uncertainty (solver/CalibrationComparison.h). `hybridcal compare` and the window's
// "Compare with..." both load and compare through here; the window on a worker (ComparisonJob).

#include "core/Job.h"
#include "solver/CalibrationComparison.h"
#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QJsonObject>

#include <expected>

namespace hc::storage {
class Database;
}

namespace hc::core {

/// A stored calibration with what the comparison needs: its session and its profile.
struct LoadedCalibration {
    storage::CalibrationRecord calibration;
    storage::SessionRecord session;
    storage::MachineProfile profile;
};
std::expected<LoadedCalibration, storage::StorageError> loadCalibration(storage::Database& db, qint64 calibrationId);

struct StoredComparison {
    qint64 calibrationA = 0, calibrationB = 0;
    QString profileA, profileB;
    solver::CalibrationComparisonResult result;
};

/// Compare `b` with `a`: refused (with the reason) when their profiles' nominal geometries differ.
Result<StoredComparison> compareLoaded(const LoadedCalibration& a, const LoadedCalibration& b,
                                       const solver::ComparisonOptions& options = {});

/// The comparison as the CLI prints it (conventions: snake_case keys, µm).
QJsonObject comparisonJson(const StoredComparison& comparison);

struct ComparisonJobParams {
    QString databaseLocation;
    qint64 calibrationA = 0, calibrationB = 0;
    solver::ComparisonOptions options;
};
using ComparisonJob = Job<StoredComparison, JobProgress>;
ComparisonJob* makeComparisonJob(ComparisonJobParams params, QObject* parent = nullptr);

} // namespace hc::core
