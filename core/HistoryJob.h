#pragma once

// A machine's history (issue 12): its sessions, calibrations and circular tests in date order,
// and the diagnostic figures of every stored trace (solver/Diagnostics on the samples), read
// and computed on a worker for the history page.

#include "core/Job.h"
#include "solver/Diagnostics.h"
#include "storage/Records.h"

#include <QList>

#include <array>
#include <optional>

namespace hc::storage {
class Database;
}

namespace hc::core {

/// The figures of one test's diagnostics that the history plots (null when the test cannot
/// show them; `reason` says why when the whole diagnosis was refused).
struct TestTrend {
    std::array<std::optional<double>, 5> backlash; ///< b_a, µm or arcsec
    std::array<std::optional<double>, 5> lagMs;    ///< relative servo lag
    std::array<std::optional<double>, 5> cyclicUm; ///< d1..d3 in actuator mode
    std::optional<double> squarenessUmPerM, servoMismatchUm;
    std::array<bool, 5> angle{};                   ///< an axis in arc seconds
    std::array<QString, 5> axisNames;
    QString reason;
};

struct MachineHistory {
    storage::MachineProfile profile;
    QList<storage::SessionSummary> sessions;          ///< oldest first
    QList<storage::CalibrationRecord> calibrations;   ///< of the profile's sessions, oldest first
    QList<storage::CircularTestRecord> tests;         ///< oldest first (figures; no samples)
    QList<TestTrend> trends;                          ///< one per test
};

/// Diagnose one stored test (samples loaded) on its machine.
TestTrend trendOf(const storage::CircularTestRecord& test, const model::MachineGeometry& geometry);

/// Read the history of profile `profileId`; `cancel` (may be null) stops between tests.
Result<MachineHistory> loadHistory(storage::Database& db, qint64 profileId, const std::atomic_bool* cancel = nullptr);

struct HistoryJobParams {
    QString databaseLocation;
    qint64 profileId = 0;
};
using HistoryJob = Job<MachineHistory, JobProgress>;
HistoryJob* makeHistoryJob(HistoryJobParams params, QObject* parent = nullptr);

} // namespace hc::core
