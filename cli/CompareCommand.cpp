#include "cli/Commands.h"

#include "core/ComparisonJob.h"
#include "storage/Database.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

std::expected<qint64, CommandError> calibrationId(const Arguments& args, const QString& option)
{
    bool ok = false;
    const qint64 id = args.value(option).toLongLong(&ok);
    if (!ok || id <= 0)
        return std::unexpected(CommandError{u"--%1 '%2' is not a calibration id"_s.arg(option, args.value(option))});
    return id;
}

CommandResult runCompare(const Arguments& args)
{
    const auto a = calibrationId(args, u"calibration"_s);
    if (!a)
        return std::unexpected(a.error());
    const auto b = calibrationId(args, u"with"_s);
    if (!b)
        return std::unexpected(b.error());
    const auto confidence = args.number(u"confidence"_s);
    if (!confidence)
        return std::unexpected(confidence.error());
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    const auto first = core::loadCalibration(*db, *a);
    if (!first)
        return std::unexpected(storageFailure(first.error()));
    const auto second = core::loadCalibration(*db, *b);
    if (!second)
        return std::unexpected(storageFailure(second.error()));
    solver::ComparisonOptions options;
    options.confidence = *confidence;
    const auto comparison = core::compareLoaded(*first, *second, options);
    if (!comparison)
        return std::unexpected(CommandError{comparison.error(), 1});
    return core::comparisonJson(*comparison);
}

} // namespace

CommandInfo compareCommand()
{
    return {{.name = u"compare"_s,
             .summary = u"compare what two stored calibrations predict over the workspace, against their combined uncertainty"_s,
             .options = {requiredOption(u"calibration"_s, u"ID"_s, u"the first calibration's id"_s),
                         requiredOption(u"with"_s, u"ID"_s, u"the calibration to compare it with"_s),
                         realOption(u"confidence"_s, u"P"_s, u"the confidence of the simultaneous bound on |B - A| / sigma"_s, 0.99, 0.5,
                                    0.9999),
                         databaseOption()}},
            &runCompare};
}

} // namespace hc::cli
