#include "storage/RecordingFiles.h"

#include "storage/AtomicFile.h"
#include "storage/DisplayText.h"
#include "storage/NumberFormat.h"

#include <QFileInfo>

#include <algorithm>
#include <charconv>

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

bool plainKey(std::string_view key)
{
    return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
}

constexpr std::string_view kMachineTitle = "hybridcal machine log";
constexpr std::string_view kBallbarTitle = "hybridcal ballbar log";

} // namespace

const std::vector<std::string_view>& machineLogColumns()
{
    static const std::vector<std::string_view> columns{"time_s", "theta1_deg", "theta2_deg", "t3_mm", "theta4_deg",
                                                       "theta5_deg", "d1_mm", "d2_mm", "d3_mm"};
    return columns;
}

const std::vector<std::string_view>& ballbarLogColumns()
{
    static const std::vector<std::string_view> columns{"time_s", "deviation_um"};
    return columns;
}

RecordingReader::RecordingReader(const QString& path, const std::vector<std::string_view>& columns, std::string_view title,
                                 std::string_view otherTitle)
    : m_path(path), m_columns(columns), m_title(title), m_otherTitle(otherTitle)
{
}

RecordingReader::~RecordingReader() = default;

int RecordingReader::lineNumber() const { return m_lines ? m_lines->lineNumber() : 0; }

std::expected<bool, FileError> RecordingReader::takeMetadata(std::string_view, std::string_view, int)
{
    return false;
}

std::expected<bool, FileError> RecordingReader::nextLine(std::string_view& line, bool& comment)
{
    while (true) {
        std::string_view raw;
        const auto more = m_lines->next(raw);
        if (!more)
            return std::unexpected(more.error());
        if (!*more)
            return false;
        const std::string_view text = trim(raw);
        if (text.empty())
            continue;
        comment = text.front() == '#';
        line = raw;
        if (!comment)
            return true;
        const std::string_view body = trim(text.substr(1));
        if (!m_titleChecked) {
            // The first comment may name the kind: a ball-bar log given as the machine log (or
            // the reverse) is named as such rather than refused for its columns.
            m_titleChecked = true;
            if (body == m_otherTitle)
                return std::unexpected(m_lines->errorAt(1, u"this is a %1, not a %2"_s.arg(qs(m_otherTitle.substr(10)), qs(m_title.substr(10)))));
        }
        const std::size_t colon = body.find(':');
        if (colon == std::string_view::npos)
            continue;
        const std::string_view key = trim(body.substr(0, colon));
        if (!plainKey(key))
            continue;
        const std::string_view value = trim(body.substr(colon + 1));
        const auto taken = takeMetadata(key, value, m_lines->lineNumber());
        if (!taken)
            return std::unexpected(taken.error());
        if (!*taken)
            m_notes.emplace_back(std::string(key), std::string(value));
    }
}

std::expected<void, FileError> RecordingReader::open()
{
    if (m_opened)
        return {};
    // A FIFO, device or folder would block or never end: only regular files are read.
    const QFileInfo info(m_path);
    if (info.exists() && !info.isFile())
        return std::unexpected(FileError{m_path, 0, 0, info.isDir() ? u"is a folder, not a file"_s : u"is not a regular file (a pipe or device?)"_s});
    m_lines = std::make_unique<LineReader>(m_path);
    if (m_lines->openError())
        return std::unexpected(*m_lines->openError());
    std::string_view line;
    bool comment = false;
    const auto header = nextLine(line, comment);
    if (!header)
        return std::unexpected(header.error());
    if (!*header)
        return std::unexpected(FileError{m_path, m_lines->lineNumber(), 0, u"no header row"_s});
    QStringList names;
    for (const std::string_view c : m_columns)
        names << qs(c);
    splitCsvLine(line, m_cells, m_starts);
    m_mapping.assign(m_cells.size(), -1);
    std::vector<bool> found(m_columns.size(), false);
    for (std::size_t i = 0; i < m_cells.size(); ++i) {
        const auto it = std::find(m_columns.begin(), m_columns.end(), m_cells[i]);
        if (it == m_columns.end())
            return std::unexpected(m_lines->errorAt(m_starts[i], u"unknown column '%1' (expected %2)"_s.arg(displayText(m_cells[i]), names.join(u','))));
        const auto k = static_cast<std::size_t>(it - m_columns.begin());
        if (found[k])
            return std::unexpected(m_lines->errorAt(m_starts[i], u"column '%1' appears twice"_s.arg(displayText(m_cells[i]))));
        found[k] = true;
        m_mapping[i] = static_cast<int>(k);
    }
    for (std::size_t k = 0; k < m_columns.size(); ++k)
        if (!found[k])
            return std::unexpected(m_lines->errorAt(0, u"missing column '%1'"_s.arg(qs(m_columns[k]))));
    if (const auto checked = checkHeader(); !checked)
        return std::unexpected(checked.error());
    m_opened = true;
    return {};
}

std::expected<bool, FileError> RecordingReader::nextValues(double* values)
{
    if (!m_opened)
        if (const auto opened = open(); !opened)
            return std::unexpected(opened.error());
    std::string_view line;
    bool comment = false;
    const auto more = nextLine(line, comment);
    if (!more)
        return std::unexpected(more.error());
    if (!*more) {
        if (m_rows == 0)
            return std::unexpected(FileError{m_path, m_lines->lineNumber(), 0, u"no data rows after the header"_s});
        return false;
    }
    splitCsvLine(line, m_cells, m_starts);
    if (m_cells.size() != m_mapping.size())
        return std::unexpected(m_lines->errorAt(0, u"%1 cells in this row, the header has %2"_s.arg(m_cells.size()).arg(m_mapping.size())));
    for (std::size_t i = 0; i < m_cells.size(); ++i) {
        const auto k = static_cast<std::size_t>(m_mapping[i]);
        const auto v = parseNumber(m_cells[i]);
        if (!v) {
            const QString what = m_cells[i].empty() ? u"an empty cell"_s : u"'"_s + displayText(m_cells[i]) + u"'"_s;
            return std::unexpected(m_lines->errorAt(m_starts[i], u"column '%1': %2 is not a finite number"_s.arg(qs(m_columns[k]), what)));
        }
        values[k] = *v;
    }
    // Column 0 is time_s: strictly increasing (the assembly consumes both logs in time order).
    if (m_rows > 0 && !(values[0] > m_lastTime)) {
        const auto timeColumn = static_cast<std::size_t>(std::find(m_mapping.begin(), m_mapping.end(), 0) - m_mapping.begin());
        return std::unexpected(m_lines->errorAt(m_starts[timeColumn], u"time %1 s is not after the previous row's %2 s (line %3): times must increase strictly"_s
                                                                          .arg(QString::number(values[0], 'g', 12), QString::number(m_lastTime, 'g', 12))
                                                                          .arg(m_lastTimeLine)));
    }
    m_lastTime = values[0];
    m_lastTimeLine = m_lines->lineNumber();
    ++m_rows;
    return true;
}

MachineLogReader::MachineLogReader(const QString& path) : RecordingReader(path, machineLogColumns(), kMachineTitle, kBallbarTitle) {}

std::expected<bool, FileError> MachineLogReader::next(model::MachineSample& sample)
{
    double v[1 + model::kMachineReadingCount];
    const auto more = nextValues(v);
    if (!more || !*more)
        return more;
    sample.time = v[0];
    std::copy(v + 1, v + 1 + model::kMachineReadingCount, sample.readings.begin());
    return true;
}

BallbarLogReader::BallbarLogReader(const QString& path) : RecordingReader(path, ballbarLogColumns(), kBallbarTitle, kMachineTitle) {}

std::expected<bool, FileError> BallbarLogReader::takeMetadata(std::string_view key, std::string_view value, int line)
{
    if (key != "ballbar_calibrated_mm")
        return false;
    if (m_calibratedLine > 0)
        return std::unexpected(FileError{fileName(), line, 1, u"metadata 'ballbar_calibrated_mm' given twice (first on line %1)"_s.arg(m_calibratedLine)});
    const auto v = parseNumber(value);
    if (!v || *v <= 0)
        return std::unexpected(FileError{fileName(), line, 0,
                                         u"ballbar_calibrated_mm: '%1' is not a positive length in mm"_s.arg(displayText(value))});
    m_calibrated = *v;
    m_calibratedLine = line;
    return true;
}

std::expected<void, FileError> BallbarLogReader::checkHeader()
{
    if (m_calibratedLine == 0)
        return std::unexpected(FileError{fileName(), 0, 0,
                                         u"missing required metadata '# ballbar_calibrated_mm: L' (the calibrated bar length, before the header)"_s});
    return {};
}

std::expected<bool, FileError> BallbarLogReader::next(model::BallbarSample& sample)
{
    double v[2];
    const auto more = nextValues(v);
    if (!more || !*more)
        return more;
    sample.time = v[0];
    sample.deviationUm = v[1];
    return true;
}

struct RecordingWriter::Impl {
    Impl(const QString& path, bool staged) : out(path), staged(staged) {}
    AtomicStreamWriter out;
    bool staged = false;
    QByteArray line;
};

RecordingWriter::RecordingWriter(const QString& path, bool staged) : m_impl(std::make_unique<Impl>(path, staged)) {}
RecordingWriter::~RecordingWriter() = default;

namespace {

/// 12 significant digits (conventions §4): 1 nm at a metre, 1e-9 s at an hour.
void appendNumber(QByteArray& out, double value)
{
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 12);
    out.append(buffer, static_cast<qsizetype>(r.ptr - buffer));
}

QByteArray metadataText(const std::vector<std::pair<std::string, std::string>>& metadata)
{
    QByteArray out;
    for (const auto& [key, value] : metadata) {
        QByteArray text = QByteArray::fromStdString(value);
        text.replace('\n', ' ').replace('\r', ' ');
        out += "# " + QByteArray::fromStdString(key) + ": " + text + '\n';
    }
    return out;
}

QByteArray headerRow(const std::vector<std::string_view>& columns)
{
    QByteArray out;
    for (const std::string_view c : columns) {
        if (!out.isEmpty())
            out += ',';
        out.append(c.data(), static_cast<qsizetype>(c.size()));
    }
    return out + '\n';
}

} // namespace

std::expected<void, FileError> RecordingWriter::open(QByteArray head)
{
    if (const auto opened = m_impl->staged ? m_impl->out.openForStaging() : m_impl->out.open(); !opened)
        return opened;
    return m_impl->out.write(head);
}

std::expected<void, FileError> RecordingWriter::openMachineLog(const std::vector<std::pair<std::string, std::string>>& metadata)
{
    return open("# " + QByteArray(kMachineTitle.data(), static_cast<qsizetype>(kMachineTitle.size())) + '\n' + metadataText(metadata)
                + headerRow(machineLogColumns()));
}

std::expected<void, FileError> RecordingWriter::openBallbarLog(double calibratedLengthMm,
                                                               const std::vector<std::pair<std::string, std::string>>& metadata)
{
    return open("# " + QByteArray(kBallbarTitle.data(), static_cast<qsizetype>(kBallbarTitle.size())) + '\n'
                + "# ballbar_calibrated_mm: " + formatNumber(calibratedLengthMm) + '\n' + metadataText(metadata)
                + headerRow(ballbarLogColumns()));
}

std::expected<void, FileError> RecordingWriter::write(const model::MachineSample& sample)
{
    QByteArray& line = m_impl->line;
    line.clear();
    appendNumber(line, sample.time);
    for (const double v : sample.readings) {
        line += ',';
        appendNumber(line, v);
    }
    line += '\n';
    ++m_rows;
    return m_impl->out.write(line);
}

std::expected<void, FileError> RecordingWriter::write(const model::BallbarSample& sample)
{
    QByteArray& line = m_impl->line;
    line.clear();
    appendNumber(line, sample.time);
    line += ',';
    appendNumber(line, sample.deviationUm);
    line += '\n';
    ++m_rows;
    return m_impl->out.write(line);
}

std::expected<void, FileError> RecordingWriter::commit()
{
    return m_impl->out.commit();
}

std::expected<void, FileError> RecordingWriter::stageInto(StagedFiles& files)
{
    return m_impl->out.stageInto(files);
}

} // namespace hc::storage
