#include "core/ComparisonJob.h"

#include "core/Tr.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QJsonArray>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

solver::ComparedCalibration comparedOf(const LoadedCalibration& c)
{
    solver::ComparedCalibration compared;
    compared.estimate = c.calibration.estimate;
    compared.session.centre = c.session.centre;
    compared.session.nominalLength = c.session.barLengthMm;
    for (qsizetype i = 0; i < c.session.rows.size(); ++i) {
        compared.session.measurements.push_back(c.session.rows[i].measurement);
        if (c.session.rows[i].excluded)
            compared.excludedRows.push_back(static_cast<int>(i) + 1);
    }
    return compared;
}

QJsonArray quantitiesJson(const std::array<solver::ComparedQuantity, 3>& quantities)
{
    QJsonArray list;
    for (const solver::ComparedQuantity& q : quantities)
        list.append(QJsonObject{{u"name"_s, QString::fromStdString(q.name)},
                                {u"max_um"_s, q.maxUm},
                                {u"rms_um"_s, q.rmsUm},
                                {u"max_sigma_um"_s, q.maxSigmaUm},
                                {u"max_ratio"_s, q.maxRatio},
                                {u"exceeds"_s, q.exceeds}});
    return list;
}

QJsonObject covarianceJson(qint64 id, const solver::CalibrationCovariance& c)
{
    return QJsonObject{{u"calibration_id"_s, id},
                       {u"poses"_s, c.poses},
                       {u"stage1_rank"_s, c.stage1Rank},
                       {u"stage2_rank"_s, c.stage2Rank},
                       {u"sigma_hat_um"_s, QJsonArray{c.sigmaHat1Um, c.sigmaHat2Um}}};
}

} // namespace

std::expected<LoadedCalibration, storage::StorageError> loadCalibration(storage::Database& db, qint64 calibrationId)
{
    auto calibration = storage::CalibrationRepository(db).get(calibrationId);
    if (!calibration)
        return std::unexpected(calibration.error());
    auto session = storage::SessionRepository(db).get(calibration->sessionId);
    if (!session)
        return std::unexpected(session.error());
    auto profile = storage::ProfileRepository(db).get(session->profileId);
    if (!profile)
        return std::unexpected(profile.error());
    return LoadedCalibration{std::move(*calibration), std::move(*session), std::move(*profile)};
}

Result<StoredComparison> compareLoaded(const LoadedCalibration& a, const LoadedCalibration& b, const solver::ComparisonOptions& options)
{
    if (!(a.profile.geometry == b.profile.geometry))
        return std::unexpected(Tr::tr("calibrations %1 and %2 are of machines with different nominal geometry (%3, %4): their predictions cannot be compared")
                                   .arg(a.calibration.id)
                                   .arg(b.calibration.id)
                                   .arg(a.profile.name, b.profile.name));
    auto result = solver::compareCalibrations(a.profile.geometry, comparedOf(a), comparedOf(b), options);
    if (!result)
        return std::unexpected(QString::fromStdString(result.error().message));
    return StoredComparison{a.calibration.id, b.calibration.id, a.profile.name, b.profile.name, std::move(*result)};
}

QJsonObject comparisonJson(const StoredComparison& c)
{
    const solver::CalibrationComparisonResult& r = c.result;
    return QJsonObject{
        {u"calibration"_s, c.calibrationA},
        {u"with"_s, c.calibrationB},
        {u"profiles"_s, QJsonArray{c.profileA, c.profileB}},
        {u"poses"_s, static_cast<qint64>(r.poses.size())},
        {u"confidence"_s, r.confidence},
        {u"bound"_s, r.bound},
        {u"exceeds"_s, r.exceeds},
        {u"actuators"_s, quantitiesJson(r.actuators)},
        {u"tip"_s, quantitiesJson(r.tip)},
        {u"alignment"_s, QJsonObject{{u"rotation_arcsec"_s, r.rotationArcsec},
                                     {u"translation_um"_s, QJsonArray{r.alignment.t.x(), r.alignment.t.y(), r.alignment.t.z()}},
                                     {u"rms_um"_s, r.alignment.rmsError}}},
        {u"uncertainty"_s, QJsonObject{{u"source"_s, u"recomputed from each calibration's session, linearised at its estimate (the store keeps only 1 sigma)"_s},
                                       {u"calibrations"_s, QJsonArray{covarianceJson(c.calibrationA, r.covarianceA),
                                                                      covarianceJson(c.calibrationB, r.covarianceB)}}}},
    };
}

ComparisonJob* makeComparisonJob(ComparisonJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<StoredComparison> {
        context.report({0, 2, Tr::tr("reading the calibrations")});
        storage::Database::Options options;
        options.createIfMissing = false;
        auto db = storage::Database::open(params.databaseLocation, options);
        if (!db)
            return std::unexpected(db.error().message);
        auto a = loadCalibration(*db, params.calibrationA);
        if (!a)
            return std::unexpected(a.error().toString());
        auto b = loadCalibration(*db, params.calibrationB);
        if (!b)
            return std::unexpected(b.error().toString());
        if (context.isCanceled())
            return std::unexpected(Tr::tr("canceled"));
        context.report({1, 2, Tr::tr("comparing the predictions")});
        return compareLoaded(*a, *b, params.options);
    };
    auto* job = new ComparisonJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("comparisonJob"));
    return job;
}

} // namespace hc::core
