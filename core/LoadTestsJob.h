#pragma once

#include "core/Job.h"
#include "storage/Records.h"

#include <QList>

#include <optional>

namespace hc::core {

/// Stored circular tests with their samples (a 200 000-sample trace is megabytes), and the
/// calibration each "after" test verifies, read on a worker's own connection for the viewer.
struct LoadTestsJobParams {
    QString databaseLocation;
    QList<qint64> testIds;
};

struct LoadedTests {
    QList<storage::CircularTestRecord> tests;
    /// For each test, the calibration it verifies (if any, and if still stored).
    QList<std::optional<storage::CalibrationRecord>> calibrations;
};

using LoadTestsJob = Job<LoadedTests, JobProgress>;
LoadTestsJob* makeLoadTestsJob(LoadTestsJobParams params, QObject* parent = nullptr);

} // namespace hc::core
