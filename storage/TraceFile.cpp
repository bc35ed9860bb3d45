#include "storage/TraceFile.h"

#include "storage/CsvReader.h"
#include "storage/DisplayText.h"
#include "storage/NumberFormat.h"
#include "storage/SessionFile.h"


#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

const std::vector<std::string_view>& traceColumns()
{
    static const std::vector<std::string_view> columns{"angle_deg", "radial_deviation_um", "direction"};
    return columns;
}

} // namespace

std::expected<model::CircularTrace, FileError> parseTrace(const QByteArray& bytes, const QString& fileName, const CsvLimits& limits)
{
    const CsvLimits traceLimits{std::min(limits.maxBytes, kTraceFileLimits.maxBytes),
                                std::min(limits.maxRows, kTraceFileLimits.maxRows)};
    auto csv = parseCsv(bytes, fileName, traceColumns(), traceLimits);
    if (!csv)
        return std::unexpected(csv.error());
    if (const auto repeated = csv->repeatedKey({"centre_mm", "radius_mm", "plane", "feed_mm_per_min"}))
        return std::unexpected(*repeated);
    model::CircularTrace trace;
    bool haveCentre = false, haveRadius = false, havePlane = false;
    for (const CsvContent::Meta& m : csv->metadata) {
        const QString value = displayText(m.value); // only quoted in messages
        if (m.key == "centre_mm") {
            const auto c = parseTriple(m.value);
            if (!c)
                return std::unexpected(FileError{fileName, m.line, 0, u"centre_mm: "_s + c.error()});
            trace.centre = Eigen::Vector3d((*c)[0], (*c)[1], (*c)[2]);
            haveCentre = true;
        } else if (m.key == "radius_mm") {
            const auto r = parseNumber(m.value);
            if (!r || *r <= 0)
                return std::unexpected(FileError{fileName, m.line, 0, u"radius_mm: '%1' is not a positive length in mm"_s.arg(value)});
            trace.radius = *r;
            haveRadius = true;
        } else if (m.key == "plane") {
            if (m.value == "XY")
                trace.plane = model::TestPlane::XY;
            else if (m.value == "YZ")
                trace.plane = model::TestPlane::YZ;
            else if (m.value == "ZX")
                trace.plane = model::TestPlane::ZX;
            else
                return std::unexpected(FileError{fileName, m.line, 0, u"plane: '%1' is not XY, YZ or ZX"_s.arg(value)});
            havePlane = true;
        } else if (m.key == "feed_mm_per_min") {
            const auto f = parseNumber(m.value);
            if (!f || *f <= 0)
                return std::unexpected(FileError{fileName, m.line, 0, u"feed_mm_per_min: '%1' is not a positive feed"_s.arg(value)});
            trace.feed = *f;
        } else {
            trace.notes.emplace_back(m.key, m.value);
        }
    }
    if (!haveCentre)
        return std::unexpected(FileError{fileName, 0, 0, u"missing required metadata '# centre_mm: x,y,z'"_s});
    if (!haveRadius)
        return std::unexpected(FileError{fileName, 0, 0, u"missing required metadata '# radius_mm: R'"_s});
    if (!havePlane)
        return std::unexpected(FileError{fileName, 0, 0, u"missing required metadata '# plane: XY|YZ|ZX'"_s});

    // A ball-bar records one radius per angle and direction: a repeated pair is a duplicated row.
    std::map<std::pair<int, double>, int> seen;
    trace.samples.reserve(csv->rows.size());
    for (const CsvContent::Row& row : csv->rows) {
        model::CircularTrace::Sample s;
        const auto angle = csv->number(row, 0, "angle_deg");
        if (!angle)
            return std::unexpected(angle.error());
        const auto dev = csv->number(row, 1, "radial_deviation_um");
        if (!dev)
            return std::unexpected(dev.error());
        if (std::abs(*dev) >= trace.radius * 1000.0)
            return std::unexpected(csv->errorAt(row, 1, u"column 'radial_deviation_um': %1 µm is not smaller than the radius"_s.arg(*dev)));
        const std::string_view d = row.cells[2];
        if (d == "ccw")
            s.direction = model::Direction::Ccw;
        else if (d == "cw")
            s.direction = model::Direction::Cw;
        else
            return std::unexpected(csv->errorAt(row, 2, u"column 'direction': '%1' is not ccw or cw"_s.arg(displayText(d))));
        if (const auto [it, inserted] = seen.emplace(std::pair(s.direction == model::Direction::Cw ? 1 : 0, *angle), row.line); !inserted)
            return std::unexpected(csv->errorAt(row, 0, u"duplicate row: line %1 repeats line %2 (the same angle %3° and direction %4)"_s.arg(row.line)
                                                            .arg(it->second)
                                                            .arg(*angle)
                                                            .arg(QString::fromUtf8(d.data(), static_cast<qsizetype>(d.size())))));
        s.angleDeg = *angle;
        s.deviationUm = *dev;
        trace.samples.push_back(s);
    }
    return trace;
}

std::expected<model::CircularTrace, FileError> readTraceFile(const QString& path)
{
    const auto bytes = readWholeFile(path, kTraceFileLimits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    return parseTrace(*bytes, path);
}

QByteArray formatTrace(const model::CircularTrace& t)
{
    QByteArray out = "# hybridcal circular test\n";
    out += centreMetadata(t.centre);
    out += metadataLine("radius_mm", formatNumber(t.radius));
    out += metadataLine("plane", model::planeName(t.plane));
    if (t.feed)
        out += metadataLine("feed_mm_per_min", formatNumber(*t.feed));
    out += notesMetadata(t.notes);
    out += "angle_deg,radial_deviation_um,direction\n";
    out.reserve(out.size() + static_cast<qsizetype>(t.samples.size()) * 48);
    for (const auto& s : t.samples) {
        out += formatNumber(s.angleDeg) + ',' + formatNumber(s.deviationUm) + ',';
        out += model::directionName(s.direction);
        out += '\n';
    }
    return out;
}

std::expected<void, FileError> writeTraceFile(const QString& path, const model::CircularTrace& trace)
{
    return writeFileAtomically(path, formatTrace(trace));
}

} // namespace hc::storage
