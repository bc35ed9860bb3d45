#include "core/TraceImport.h"

#include "storage/Importers.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

storage::CircularFigures circularFigures(const solver::CircularAnalysis& a)
{
    storage::CircularFigures f;
    f.G_um = a.G_um;
    f.G_bidirectional_um = a.G_bidirectional_um;
    f.minimumZoneG_um = a.minimumZoneG_um;
    f.F_max_um = a.F_max_um;
    f.F_min_um = a.F_min_um;
    f.centreOffsetXUm = a.centreOffsetUm.x();
    f.centreOffsetYUm = a.centreOffsetUm.y();
    f.hysteresis_um = a.hysteresis_um;
    return f;
}

namespace {

std::expected<storage::CircularTestRecord, QString> analysed(storage::CircularTestRecord record, const QString& path)
{
    const auto analysis = solver::analyseTrace(record.trace);
    if (!analysis)
        return std::unexpected(u"%1: cannot compute the ISO 230-4 figures: %2 (nothing was stored)"_s.arg(
            path, QString::fromStdString(analysis.error().message)));
    record.figures = circularFigures(*analysis);
    return record;
}

} // namespace

std::expected<storage::CircularTestRecord, QString> prepareForeignTraceImport(const QString& path, const storage::ForeignTraceMapping& mapping,
                                                                              const QString& secondPath)
{
    auto record = storage::readForeignTraceForImport(path, mapping, secondPath);
    if (!record)
        return std::unexpected(record.error().toString());
    return analysed(std::move(*record), path);
}

std::expected<storage::CircularTestRecord, QString> prepareTraceImport(const QString& path)
{
    auto record = storage::readTraceForImport(path);
    if (!record)
        return std::unexpected(record.error().toString());
    const auto analysis = solver::analyseTrace(record->trace);
    if (!analysis)
        return std::unexpected(u"%1: cannot compute the ISO 230-4 figures: %2 (nothing was stored)"_s.arg(
            path, QString::fromStdString(analysis.error().message)));
    record->figures = circularFigures(*analysis);
    return std::move(*record);
}

} // namespace hc::core
