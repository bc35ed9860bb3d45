#pragma once

// What the complete report of a stored calibration (issue 12, "A complete report") is made
// from: the calibration, its session and profile, and the circular tests that belong to it. Read
// here (QtCore), drawn by ui/report (QtGui).

#include "core/Job.h"
#include "storage/Records.h"

#include <QList>
#include <QString>

#include <optional>

namespace hc::storage {
class Database;
}

namespace hc::core {

struct CalibrationReportData {
    storage::CalibrationRecord calibration;
    storage::SessionRecord session;    ///< with its rows (the pose count, the excluded ones)
    storage::MachineProfile profile;
    /// The profile's latest "before" test not newer than the calibration, if any.
    std::optional<storage::CircularTestRecord> before;
    /// The tests that verify the calibration (linked to it), oldest first, with their samples.
    QList<storage::CircularTestRecord> after;
};

/// Everything the report of calibration `calibrationId` needs. Fails with one line naming what
/// is missing ("unknown calibration id 7") or what the database said.
Result<CalibrationReportData> loadCalibrationReportData(storage::Database& db, qint64 calibrationId);

struct CalibrationReportJobParams {
    QString databaseLocation;
    qint64 calibrationId = 0;
};

/// loadCalibrationReportData on a worker's own connection (the window stays responsive while
/// megabytes of samples are read); the PDF is then drawn on the UI thread.
using CalibrationReportJob = Job<CalibrationReportData, JobProgress>;
CalibrationReportJob* makeCalibrationReportJob(CalibrationReportJobParams params, QObject* parent = nullptr);

} // namespace hc::core
