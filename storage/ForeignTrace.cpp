#include "storage/ForeignTrace.h"

#include "storage/DisplayText.h"
#include "storage/NumberFormat.h"
#include "storage/TraceFile.h"

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

struct Cell {
    std::string_view text;
    int column = 0; ///< 1-based character column of its first non-blank
};

/// The cells of one line. A blank delimiter takes a run of blanks as one separator.
std::vector<Cell> splitLine(std::string_view line, char delimiter)
{
    std::vector<Cell> cells;
    const char* start = line.data();
    if (delimiter == ' ') {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
                ++i;
            if (i >= line.size())
                break;
            const std::size_t b = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
                ++i;
            cells.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
        }
        return cells;
    }
    std::size_t begin = 0;
    while (true) {
        const std::size_t d = line.find(delimiter, begin);
        const std::size_t end = d == std::string_view::npos ? line.size() : d;
        std::string_view cell = line.substr(begin, end - begin);
        const std::string_view trimmed = trim(cell);
        const int column = static_cast<int>((trimmed.empty() ? cell.data() : trimmed.data()) - start) + 1;
        cells.push_back({trimmed, column});
        if (d == std::string_view::npos)
            break;
        begin = d + 1;
    }
    return cells;
}

/// Reads the rows one by one, keeping what the time mapping and the duplicate check need.
class RowReader {
public:
    RowReader(const QString& fileName, const ForeignTraceMapping& m) : m_file(fileName), m_map(m) {}

    std::expected<model::CircularTrace::Sample, FileError> read(int line, const std::vector<Cell>& cells)
    {
        int needed = std::max({m_map.angleColumn, m_map.timeColumn, m_map.deviationColumn, m_map.directionColumn});
        if (static_cast<int>(cells.size()) < needed)
            return std::unexpected(FileError{m_file, line, 0, u"the row has %1 column(s), the mapping reads column %2"_s.arg(cells.size()).arg(needed)});
        model::CircularTrace::Sample s;
        if (m_map.directionColumn > 0) {
            const Cell& c = cells[static_cast<std::size_t>(m_map.directionColumn - 1)];
            const QString text = qs(c.text);
            if (text == m_map.ccwValue)
                s.direction = model::Direction::Ccw;
            else if (text == m_map.cwValue)
                s.direction = model::Direction::Cw;
            else
                return std::unexpected(FileError{m_file, line, c.column, u"direction column %1: '%2' is neither '%3' (ccw) nor '%4' (cw)"_s
                                                                             .arg(m_map.directionColumn)
                                                                             .arg(displayText(text), displayText(m_map.ccwValue), displayText(m_map.cwValue))});
        } else {
            s.direction = m_map.fileDirection;
        }
        const auto dev = number(line, cells, m_map.deviationColumn, u"deviation"_s);
        if (!dev)
            return std::unexpected(dev.error());
        s.deviationUm = *dev * micrometresPer(m_map.unit);
        if (!std::isfinite(s.deviationUm) || std::abs(s.deviationUm) >= m_map.radius * 1000.0)
            return std::unexpected(FileError{m_file, line, cells[static_cast<std::size_t>(m_map.deviationColumn - 1)].column,
                                             u"deviation column %1: %2 µm is not smaller than the radius"_s.arg(m_map.deviationColumn).arg(s.deviationUm)});
        const int angleCellIndex = m_map.angleColumn > 0 ? m_map.angleColumn : m_map.timeColumn;
        if (m_map.angleColumn > 0) {
            const auto a = number(line, cells, m_map.angleColumn, u"angle"_s);
            if (!a)
                return std::unexpected(a.error());
            s.angleDeg = *a;
        } else {
            const auto t = number(line, cells, m_map.timeColumn, u"time"_s);
            if (!t)
                return std::unexpected(t.error());
            const int d = s.direction == model::Direction::Cw ? 1 : 0;
            if (m_lastTime[d] && *t < *m_lastTime[d])
                return std::unexpected(FileError{m_file, line, cells[static_cast<std::size_t>(m_map.timeColumn - 1)].column,
                                                 u"time column %1: %2 s is before the previous row of this direction (%3 s)"_s.arg(m_map.timeColumn)
                                                     .arg(*t)
                                                     .arg(*m_lastTime[d])});
            if (!m_firstTime[d])
                m_firstTime[d] = *t;
            m_lastTime[d] = *t;
            const double arcMm = *m_map.feed / 60.0 * (*t - *m_firstTime[d]);
            const double deg = arcMm / m_map.radius * 180.0 / std::numbers::pi;
            s.angleDeg = m_map.startAngleDeg + (d == 1 ? -deg : deg);
        }
        const int d = s.direction == model::Direction::Cw ? 1 : 0;
        if (const auto [it, inserted] = m_seen.emplace(std::pair(d, s.angleDeg), line); !inserted)
            return std::unexpected(FileError{m_file, line, cells[static_cast<std::size_t>(angleCellIndex - 1)].column,
                                             u"duplicate row: line %1 repeats line %2 (the same angle %3° and direction %4)"_s.arg(line)
                                                 .arg(it->second)
                                                 .arg(s.angleDeg)
                                                 .arg(QLatin1StringView(model::directionName(s.direction)))});
        return s;
    }

private:
    std::expected<double, FileError> number(int line, const std::vector<Cell>& cells, int column, const QString& what) const
    {
        const Cell& c = cells[static_cast<std::size_t>(column - 1)];
        std::string text(c.text);
        bool wrongSeparator = false;
        if (m_map.decimalComma) {
            wrongSeparator = text.find('.') != std::string::npos; // "1.5" in a decimal-comma file is not guessed at
            for (char& ch : text)
                if (ch == ',')
                    ch = '.';
        }
        const auto v = wrongSeparator ? std::nullopt : parseNumber(text);
        if (v)
            return *v;
        const QString shown = c.text.empty() ? u"an empty cell"_s : u"'"_s + displayText(qs(c.text)) + u"'"_s;
        return std::unexpected(FileError{m_file, line, c.column,
                                         u"%1 column %2: %3 is not a number%4"_s.arg(what)
                                             .arg(column)
                                             .arg(shown, m_map.decimalComma ? u" with a decimal comma"_s : QString())});
    }

    QString m_file;
    const ForeignTraceMapping& m_map;
    std::optional<double> m_firstTime[2];
    std::optional<double> m_lastTime[2];
    std::map<std::pair<int, double>, int> m_seen;
};

/// Calls `row(lineNumber, line)` for every non-blank line after the skipped ones; stops when it
/// returns false.
template <typename F>
void forEachRow(const QByteArray& bytes, int skipLines, F&& row)
{
    const std::string_view all(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    std::size_t pos = 0;
    int lineNumber = 0;
    while (pos < all.size()) {
        const std::size_t nl = all.find('\n', pos);
        const std::size_t end = nl == std::string_view::npos ? all.size() : nl;
        const std::string_view line = all.substr(pos, end - pos);
        pos = end + 1;
        ++lineNumber;
        if (lineNumber <= skipLines || trim(line).empty())
            continue;
        if (!row(lineNumber, line))
            return;
    }
}

} // namespace

double micrometresPer(DeviationUnit unit)
{
    switch (unit) {
    case DeviationUnit::Micrometre: return 1.0;
    case DeviationUnit::Millimetre: return 1000.0;
    case DeviationUnit::Inch: return 25400.0;
    }
    return 1.0;
}

std::optional<QString> mappingProblem(const ForeignTraceMapping& m)
{
    if (m.delimiter != ',' && m.delimiter != ';' && m.delimiter != '\t' && m.delimiter != ' ')
        return u"the delimiter must be ',', ';', a tab or blanks"_s;
    if (m.decimalComma && m.delimiter == ',')
        return u"a decimal comma needs another delimiter than ','"_s;
    if (m.skipLines < 0)
        return u"the number of header lines to skip cannot be negative"_s;
    if (m.angleColumn < 0 || m.timeColumn < 0 || m.deviationColumn < 0 || m.directionColumn < 0)
        return u"a column number cannot be negative"_s;
    if (m.deviationColumn == 0)
        return u"the mapping needs the deviation column"_s;
    if ((m.angleColumn == 0) == (m.timeColumn == 0))
        return u"the mapping needs either an angle column or a time column (not both)"_s;
    const int position = m.angleColumn > 0 ? m.angleColumn : m.timeColumn;
    if (position == m.deviationColumn || (m.directionColumn > 0 && (m.directionColumn == position || m.directionColumn == m.deviationColumn)))
        return u"two quantities are mapped to the same column"_s;
    if (m.directionColumn > 0 && (m.ccwValue.isEmpty() || m.cwValue.isEmpty() || m.ccwValue == m.cwValue))
        return u"the ccw and cw values of the direction column must be two different texts"_s;
    if (!(m.radius > 0) || !std::isfinite(m.radius))
        return u"the radius must be a positive length in mm"_s;
    if (m.feed && (!(*m.feed > 0) || !std::isfinite(*m.feed)))
        return u"the feed must be positive"_s;
    if (m.timeColumn > 0 && !m.feed)
        return u"a time column needs the feed (angle = feed × time / radius)"_s;
    if (!std::isfinite(m.startAngleDeg) || !m.centre.allFinite())
        return u"the start angle and the centre must be finite"_s;
    return std::nullopt;
}

std::expected<model::CircularTrace, FileError> parseForeignTrace(const QByteArray& bytes, const QString& fileName,
                                                                 const ForeignTraceMapping& mapping)
{
    if (const auto problem = mappingProblem(mapping))
        return std::unexpected(FileError{fileName, 0, 0, *problem});
    if (bytes.size() > kTraceFileLimits.maxBytes)
        return std::unexpected(FileError{fileName, 0, 0, u"the file is larger than %1 bytes"_s.arg(kTraceFileLimits.maxBytes)});
    model::CircularTrace trace;
    trace.centre = mapping.centre;
    trace.radius = mapping.radius;
    trace.plane = mapping.plane;
    trace.feed = mapping.feed;
    RowReader reader(fileName, mapping);
    std::optional<FileError> error;
    forEachRow(bytes, mapping.skipLines, [&](int line, std::string_view text) {
        if (trace.samples.size() >= kTraceFileLimits.maxRows) {
            error = FileError{fileName, line, 0, u"more than %1 samples"_s.arg(kTraceFileLimits.maxRows)};
            return false;
        }
        auto sample = reader.read(line, splitLine(text, mapping.delimiter));
        if (!sample) {
            error = sample.error();
            return false;
        }
        trace.samples.push_back(*sample);
        return true;
    });
    if (error)
        return std::unexpected(*error);
    if (trace.samples.empty())
        return std::unexpected(FileError{fileName, 0, 0, u"no rows after the %1 skipped header line(s)"_s.arg(mapping.skipLines)});
    return trace;
}

std::vector<ForeignPreviewRow> previewForeignTrace(const QByteArray& bytes, const QString& fileName,
                                                   const ForeignTraceMapping& mapping, int maxRows)
{
    std::vector<ForeignPreviewRow> rows;
    const auto problem = mappingProblem(mapping);
    RowReader reader(fileName, mapping);
    forEachRow(bytes, mapping.skipLines, [&](int line, std::string_view text) {
        if (static_cast<int>(rows.size()) >= maxRows)
            return false;
        ForeignPreviewRow row;
        row.line = line;
        const auto cells = splitLine(text, mapping.delimiter);
        for (const Cell& c : cells)
            row.cells.append(qs(c.text));
        if (problem) {
            row.error = FileError{fileName, 0, 0, *problem};
        } else if (auto sample = reader.read(line, cells)) {
            row.sample = *sample;
        } else {
            row.error = sample.error();
        }
        rows.push_back(std::move(row));
        return true;
    });
    return rows;
}

std::expected<void, FileError> appendDirection(model::CircularTrace& trace, const model::CircularTrace& other, const QString& otherFileName)
{
    std::map<std::pair<int, double>, std::size_t> seen;
    for (std::size_t i = 0; i < trace.samples.size(); ++i)
        seen.emplace(std::pair(trace.samples[i].direction == model::Direction::Cw ? 1 : 0, trace.samples[i].angleDeg), i);
    for (const auto& s : other.samples)
        if (seen.contains(std::pair(s.direction == model::Direction::Cw ? 1 : 0, s.angleDeg)))
            return std::unexpected(FileError{otherFileName, 0, 0, u"both files hold the angle %1° in direction %2"_s.arg(s.angleDeg).arg(
                                                                       QLatin1StringView(model::directionName(s.direction)))});
    if (trace.samples.size() + other.samples.size() > kTraceFileLimits.maxRows)
        return std::unexpected(FileError{otherFileName, 0, 0, u"the two files hold more than %1 samples"_s.arg(kTraceFileLimits.maxRows)});
    trace.samples.insert(trace.samples.end(), other.samples.begin(), other.samples.end());
    return {};
}

} // namespace hc::storage
