#pragma once

#include "core/Job.h"
#include "storage/Records.h"

#include <QList>
#include <QString>

namespace hc::core {

/// The wizard's Verify step for a reopened calibration: its circular tests after compensation
/// linked to it -- a stored one (id set) is linked, one imported from a file here (id 0) is
/// analysed and stored as the calibration's "after" test -- on a worker with its own connection
/// to `databaseLocation`, in one transaction: a test that cannot be analysed or linked refuses
/// them all with the reason and nothing is stored.
struct LinkAfterTestParams {
    QString databaseLocation;
    qint64 profileId = 0;
    qint64 calibrationId = 0;
    QList<storage::CircularTestRecord> tests;
};

/// The tests as stored: ids, figures and the calibration set, in the order given.
using LinkAfterTestJob = Job<QList<storage::CircularTestRecord>, JobProgress>;
/// The work itself (the job runs it on a worker): opens its own connection to the database.
Result<QList<storage::CircularTestRecord>> linkAfterTests(const LinkAfterTestParams& params, const std::atomic_bool* cancel = nullptr);
/// CancelPolicy::KeepCommitted: once the transaction has committed, the job reports the tests.
LinkAfterTestJob* makeLinkAfterTestJob(LinkAfterTestParams params, QObject* parent = nullptr);

} // namespace hc::core
