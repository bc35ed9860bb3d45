#include "storage/CsvReader.h"

#include "storage/DisplayText.h"
#include "storage/NumberFormat.h"

#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>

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

/// Cells of one line with the 1-based column at which each starts: its first character that is
/// not a blank, counted from `lineStart`, the line as it is in the file (leading blanks count).
void splitLine(std::string_view line, const char* lineStart, std::vector<std::string_view>& cells, std::vector<int>& starts)
{
    cells.clear();
    starts.clear();
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
        const std::string_view cell = trim(line.substr(begin, end - begin));
        cells.push_back(cell);
        starts.push_back(static_cast<int>(cell.data() - lineStart) + 1);
        if (comma == std::string_view::npos)
            break;
        begin = comma + 1;
    }
}

} // namespace

FileError CsvContent::errorAt(const Row& row, std::size_t index, const QString& message) const
{
    return {fileName, row.line, index < row.columns.size() ? row.columns[index] : 0, message};
}

std::expected<double, FileError> CsvContent::number(const Row& row, std::size_t index, std::string_view columnName) const
{
    const std::string_view cell = row.cells[index];
    if (const auto v = parseNumber(cell))
        return *v;
    const QString what = cell.empty() ? u"an empty cell"_s : u"'"_s + displayText(cell) + u"'"_s;
    return std::unexpected(errorAt(row, index,
                                   u"column '%1': %2 is not a finite number"_s.arg(qs(columnName), what)));
}

std::optional<FileError> CsvContent::repeatedKey(const std::vector<std::string_view>& known) const
{
    for (std::size_t i = 0; i < metadata.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (metadata[i].key == metadata[j].key && std::find(known.begin(), known.end(), metadata[i].key) != known.end())
                return FileError{fileName, metadata[i].line, 1,
                                 u"metadata '%1' given twice (first on line %2)"_s.arg(displayText(metadata[i].key)).arg(metadata[j].line)};
    return std::nullopt;
}

const CsvContent::Meta* CsvContent::meta(std::string_view key) const
{
    for (const Meta& m : metadata)
        if (m.key == key)
            return &m;
    return nullptr;
}

std::expected<CsvContent, FileError> parseCsv(QByteArray bytes, const QString& fileName,
                                              const std::vector<std::string_view>& columns, const CsvLimits& limits,
                                              std::size_t optionalColumns)
{
    CsvContent content;
    content.fileName = fileName;
    if (bytes.size() > limits.maxBytes)
        return std::unexpected(FileError{fileName, 0, 0,
                                         u"file is %1 bytes, larger than the %2-byte limit"_s.arg(bytes.size()).arg(limits.maxBytes)});
    if (bytes.trimmed().isEmpty())
        return std::unexpected(FileError{fileName, 0, 0, u"file is empty"_s});
    if (const qsizetype nul = bytes.indexOf('\0'); nul >= 0) {
        const qsizetype lineStart = bytes.lastIndexOf('\n', nul) + 1; // 0 when on the first line
        const auto line = static_cast<int>(QByteArrayView(bytes).first(lineStart).count('\n')) + 1;
        return std::unexpected(FileError{fileName, line, static_cast<int>(nul - lineStart) + 1, u"file is not text (a NUL byte)"_s});
    }
    content.bytes = std::move(bytes);
    const std::string_view text(content.bytes.constData(), static_cast<std::size_t>(content.bytes.size()));

    QStringList names;
    for (const std::string_view c : columns)
        names << qs(c);
    const QString expected = names.join(u',');
    std::vector<int> mapping; // header position → expected column index
    std::vector<std::string_view> cells;
    std::vector<int> starts;
    std::size_t pos = 0;
    int lineNo = 0;
    bool headerSeen = false;
    if (text.starts_with("\xEF\xBB\xBF"))
        pos = 3; // UTF-8 byte-order mark
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        ++lineNo;
        const std::string_view line = trim(raw);
        if (line.empty())
            continue;
        if (line.front() == '#') {
            std::string_view body = trim(line.substr(1));
            const std::size_t colon = body.find(':');
            if (colon != std::string_view::npos) {
                const std::string_view key = trim(body.substr(0, colon));
                const bool plainKey = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
                });
                if (plainKey)
                    content.metadata.push_back({std::string(key), std::string(trim(body.substr(colon + 1))), lineNo});
            }
            continue;
        }
        splitLine(line, raw.data(), cells, starts);
        if (!headerSeen) {
            headerSeen = true;
            mapping.assign(cells.size(), -1);
            std::vector<bool> found(columns.size(), false);
            for (std::size_t i = 0; i < cells.size(); ++i) {
                const auto it = std::find(columns.begin(), columns.end(), cells[i]);
                if (it == columns.end())
                    return std::unexpected(FileError{fileName, lineNo, starts[i],
                                                     u"unknown column '%1' (expected %2)"_s.arg(displayText(cells[i], 40), expected)});
                const auto k = static_cast<std::size_t>(it - columns.begin());
                if (found[k])
                    return std::unexpected(FileError{fileName, lineNo, starts[i], u"column '%1' appears twice"_s.arg(displayText(cells[i]))});
                found[k] = true;
                mapping[i] = static_cast<int>(k);
            }
            for (std::size_t k = 0; k + optionalColumns < columns.size(); ++k)
                if (!found[k])
                    return std::unexpected(FileError{fileName, lineNo, 0, u"missing column '%1'"_s.arg(qs(columns[k]))});
            content.present = found;
            content.headerLine = lineNo;
            continue;
        }
        if (cells.size() != mapping.size())
            return std::unexpected(FileError{fileName, lineNo, 0,
                                             u"%1 cells in this row, the header has %2"_s.arg(cells.size()).arg(mapping.size())});
        if (content.rows.size() >= limits.maxRows)
            return std::unexpected(FileError{fileName, lineNo, 0, u"more than %1 data rows"_s.arg(limits.maxRows)});
        CsvContent::Row row;
        row.line = lineNo;
        row.cells.resize(columns.size());
        row.columns.resize(columns.size());
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const auto k = static_cast<std::size_t>(mapping[i]);
            row.cells[k] = cells[i];
            row.columns[k] = starts[i];
        }
        content.rows.push_back(std::move(row));
    }
    if (!headerSeen)
        return std::unexpected(FileError{fileName, lineNo, 0, u"no header row"_s});
    if (content.rows.empty())
        return std::unexpected(FileError{fileName, lineNo, 0, u"no data rows after the header"_s});
    return content;
}

std::expected<QByteArray, FileError> readWholeFile(const QString& path, qint64 maxBytes)
{
    // A FIFO, device or socket would block or never end: only regular files are read.
    const QFileInfo info(path);
    if (info.exists() && !info.isFile())
        return std::unexpected(FileError{path, 0, 0, info.isDir() ? u"is a folder, not a file"_s : u"is not a regular file (a pipe or device?)"_s});
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::unexpected(FileError{path, 0, 0, u"cannot open: %1"_s.arg(file.errorString())});
    if (file.size() > maxBytes)
        return std::unexpected(FileError{path, 0, 0, u"file is %1 bytes, larger than the %2-byte limit"_s.arg(file.size()).arg(maxBytes)});
    // Read one byte past the limit: a file that grows while it is read is refused too.
    QByteArray bytes = file.read(maxBytes + 1);
    if (bytes.size() > maxBytes)
        return std::unexpected(FileError{path, 0, 0, u"file is larger than the %1-byte limit"_s.arg(maxBytes)});
    return bytes;
}

std::expected<CsvContent, FileError> readCsvFile(const QString& path, const std::vector<std::string_view>& columns,
                                                 const CsvLimits& limits)
{
    auto bytes = readWholeFile(path, limits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    return parseCsv(std::move(*bytes), path, columns, limits);
}

QByteArray metadataLine(const char* key, const QByteArray& value)
{
    return QByteArray("# ") + key + ": " + value + '\n';
}

QByteArray centreMetadata(const Eigen::Vector3d& c)
{
    return metadataLine("centre_mm", formatNumber(c.x()) + ',' + formatNumber(c.y()) + ',' + formatNumber(c.z()));
}

QByteArray notesMetadata(const std::vector<std::pair<std::string, std::string>>& notes)
{
    QByteArray out;
    for (const auto& [key, value] : notes) {
        // A note is one line: a line break inside it would end the metadata early.
        QByteArray text = QByteArray::fromStdString(value);
        text.replace('\n', ' ').replace('\r', ' ');
        out += metadataLine(key.c_str(), text);
    }
    return out;
}

std::expected<std::array<double, 3>, QString> parseTriple(std::string_view text)
{
    std::array<double, 3> v{};
    std::size_t begin = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', begin);
        if ((i < 2) == (comma == std::string_view::npos))
            return std::unexpected(u"'%1' is not three comma-separated numbers x,y,z"_s.arg(displayText(text)));
        const std::string_view cell = text.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
        const auto n = parseNumber(cell);
        if (!n)
            return std::unexpected(u"'%1' is not a finite number (in '%2')"_s.arg(displayText(trim(cell)), displayText(text)));
        v[static_cast<std::size_t>(i)] = *n;
        begin = comma + 1;
    }
    return v;
}

} // namespace hc::storage
