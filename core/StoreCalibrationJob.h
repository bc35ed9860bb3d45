#pragma once

#include "core/CalibrationStore.h"
#include "core/Job.h"

namespace hc::core {

/// storeCalibration() on a worker with its own connection to `databaseLocation` (the wizard's
/// final save). One transaction: canceled before it, nothing is stored; once it has committed,
/// the job reports the ids (CancelPolicy::KeepCommitted).
struct StoreCalibrationJobParams {
    QString databaseLocation;
    qint64 profileId = 0;
    SessionToStore session;
    solver::CalibrationSummary summary;
    QJsonObject report;
    QList<CircularTestToStore> tests;
    /// Run on the worker as the transaction's last step (see storeCalibration()).
    BeforeCommit beforeCommit;
    /// The staged files hold the parameter file: stored as "compensation exported".
    bool compensationExported = false;
};

using StoreCalibrationJob = Job<StoredCalibration, JobProgress>;
StoreCalibrationJob* makeStoreCalibrationJob(StoreCalibrationJobParams params, QObject* parent = nullptr);

} // namespace hc::core
