#include "storage/SessionFile.h"

#include "storage/AtomicFile.h"

#include "storage/CsvReader.h"
#include "storage/DisplayText.h"
#include "storage/NumberFormat.h"


#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

const std::vector<std::string_view>& sessionColumns()
{
    static const std::vector<std::string_view> columns{"theta1_deg", "theta2_deg", "t3_mm", "theta4_deg", "theta5_deg",
                                                       "d1_mm", "d2_mm", "d3_mm", "length_mm"};
    return columns;
}

const std::vector<std::string_view>& sessionOptionalColumns()
{
    static const std::vector<std::string_view> columns{"length_std_um", "samples", "bar_nominal_mm"};
    return columns;
}

std::expected<model::MeasurementSession, FileError> parseSession(const QByteArray& bytes, const QString& fileName, const CsvLimits& limits)
{
    const CsvLimits sessionLimits{std::min(limits.maxBytes, kSessionFileLimits.maxBytes),
                                  std::min(limits.maxRows, kSessionFileLimits.maxRows)};
    std::vector<std::string_view> columns = sessionColumns();
    columns.insert(columns.end(), sessionOptionalColumns().begin(), sessionOptionalColumns().end());
    auto csv = parseCsv(bytes, fileName, columns, sessionLimits, sessionOptionalColumns().size());
    if (!csv)
        return std::unexpected(csv.error());
    if (const auto repeated = csv->repeatedKey({"centre_mm", "ballbar_nominal_mm", "clock_offset_s"}))
        return std::unexpected(*repeated);
    const bool withStd = csv->present[9], withSamples = csv->present[10], withBar = csv->present[11];
    if (withStd != withSamples) {
        return std::unexpected(FileError{fileName, csv->headerLine, 0,
                                         u"column '%1' is given without '%2': the two go together"_s
                                             .arg(withStd ? u"length_std_um"_s : u"samples"_s, withStd ? u"samples"_s : u"length_std_um"_s)});
    }
    model::MeasurementSession session;
    bool haveCentre = false;
    for (const CsvContent::Meta& m : csv->metadata) {
        if (m.key == "centre_mm") {
            const auto c = parseTriple(m.value);
            if (!c)
                return std::unexpected(FileError{fileName, m.line, 0, u"centre_mm: "_s + c.error()});
            session.centre = Eigen::Vector3d((*c)[0], (*c)[1], (*c)[2]);
            haveCentre = true;
        } else if (m.key == "ballbar_nominal_mm") {
            const auto v = parseNumber(m.value);
            if (!v || *v <= 0)
                return std::unexpected(FileError{fileName, m.line, 0,
                                                 u"ballbar_nominal_mm: '%1' is not a positive length in mm"_s.arg(displayText(m.value))});
            session.nominalLength = *v;
        } else if (m.key == "clock_offset_s") {
            const auto v = parseNumber(m.value);
            if (!v)
                return std::unexpected(FileError{fileName, m.line, 0,
                                                 u"clock_offset_s: '%1' is not a finite number of seconds"_s.arg(displayText(m.value))});
            session.clockOffsetSeconds = *v;
        } else {
            session.notes.emplace_back(m.key, m.value);
        }
    }
    if (!haveCentre)
        return std::unexpected(FileError{fileName, 0, 0, u"missing required metadata '# centre_mm: x,y,z' (nominal ball-bar centre)"_s});

    const auto& names = columns;
    std::map<std::array<double, 5>, int> seen;
    session.measurements.reserve(csv->rows.size());
    for (const CsvContent::Row& row : csv->rows) {
        std::array<double, 9> v{};
        for (std::size_t k = 0; k < 9; ++k) {
            const auto n = csv->number(row, k, names[k]);
            if (!n)
                return std::unexpected(n.error());
            v[k] = *n;
        }
        if (v[8] <= 0)
            return std::unexpected(csv->errorAt(row, 8, u"column 'length_mm': the ball-bar length must be positive"_s));
        const std::array<double, 5> pose{v[0], v[1], v[2], v[3], v[4]};
        if (const auto [it, inserted] = seen.emplace(pose, row.line); !inserted)
            return std::unexpected(FileError{fileName, row.line, 0,
                                             u"duplicate pose: line %1 repeats line %2 (the same encoder readings)"_s.arg(row.line).arg(it->second)});
        model::Measurement meas;
        meas.encodersDeg << v[0], v[1], v[2], v[3], v[4];
        meas.actuators = Eigen::Vector3d(v[5], v[6], v[7]);
        meas.length = v[8];
        if (withStd) {
            const auto sd = csv->number(row, 9, names[9]);
            if (!sd)
                return std::unexpected(sd.error());
            if (*sd < 0)
                return std::unexpected(csv->errorAt(row, 9, u"column 'length_std_um': a standard deviation cannot be negative"_s));
            const auto count = csv->number(row, 10, names[10]);
            if (!count)
                return std::unexpected(count.error());
            if (*count < 1 || *count > 9.0e15 || std::floor(*count) != *count)
                return std::unexpected(csv->errorAt(row, 10, u"column 'samples': '%1' is not a positive whole number of samples"_s
                                                                 .arg(displayText(row.cells[10]))));
            meas.lengthStdUm = *sd;
            meas.samples = static_cast<std::int64_t>(*count);
        }
        if (withBar) {
            const auto bar = csv->number(row, 11, names[11]);
            if (!bar)
                return std::unexpected(bar.error());
            if (*bar <= 0)
                return std::unexpected(csv->errorAt(row, 11, u"column 'bar_nominal_mm': the ball-bar's nominal length must be positive"_s));
            meas.barNominalMm = *bar;
        }
        session.measurements.push_back(meas);
    }
    return session;
}

std::expected<model::MeasurementSession, FileError> readSessionFile(const QString& path)
{
    const auto bytes = readWholeFile(path, kSessionFileLimits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    return parseSession(*bytes, path);
}

QByteArray formatSession(const model::MeasurementSession& s)
{
    QByteArray out = "# hybridcal session\n";
    out += centreMetadata(s.centre);
    if (s.nominalLength > 0)
        out += metadataLine("ballbar_nominal_mm", formatNumber(s.nominalLength));
    if (s.clockOffsetSeconds)
        out += metadataLine("clock_offset_s", formatNumber(*s.clockOffsetSeconds));
    out += notesMetadata(s.notes);
    const bool withStd = !s.measurements.empty() && std::all_of(s.measurements.begin(), s.measurements.end(), [](const model::Measurement& m) {
        return m.lengthStdUm.has_value() && m.samples.has_value();
    });
    // Any pose on a named bar: the column for all (the others on the session's bar), so that no
    // pose's bar is lost when only some have one.
    const bool withBar = std::any_of(s.measurements.begin(), s.measurements.end(), [](const model::Measurement& m) {
        return m.barNominalMm.has_value();
    }) && (s.nominalLength > 0 || std::all_of(s.measurements.begin(), s.measurements.end(), [](const model::Measurement& m) {
        return m.barNominalMm.has_value();
    }));
    std::vector<std::string_view> columns = sessionColumns();
    if (withStd)
        columns.insert(columns.end(), sessionOptionalColumns().begin(), sessionOptionalColumns().begin() + 2);
    if (withBar)
        columns.push_back(sessionOptionalColumns()[2]);
    bool first = true;
    for (const std::string_view c : columns) {
        if (!first)
            out += ',';
        out += QByteArray(c.data(), static_cast<qsizetype>(c.size()));
        first = false;
    }
    out += '\n';
    for (const model::Measurement& m : s.measurements) {
        for (int k = 0; k < 5; ++k)
            out += formatNumber(m.encodersDeg[k]) + ',';
        for (int k = 0; k < 3; ++k)
            out += formatNumber(m.actuators[k]) + ',';
        out += formatNumber(m.length);
        if (withStd)
            out += ',' + formatNumber(*m.lengthStdUm) + ',' + QByteArray::number(static_cast<qlonglong>(*m.samples));
        if (withBar)
            out += ',' + formatNumber(m.barNominalMm.value_or(s.nominalLength));
        out += '\n';
    }
    return out;
}

std::expected<void, FileError> writeSessionFile(const QString& path, const model::MeasurementSession& session)
{
    return writeFileAtomically(path, formatSession(session));
}

} // namespace hc::storage
