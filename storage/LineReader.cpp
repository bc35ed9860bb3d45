#include "storage/LineReader.h"

#include <cstring>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {
constexpr std::size_t kChunk = 1 << 20;

std::string_view trimBlanks(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}
} // namespace

LineReader::LineReader(const QString& path) : m_fileName(path), m_file(path)
{
    if (!m_file.open(QIODevice::ReadOnly)) {
        m_openError = FileError{path, 0, 0, u"cannot read: %1"_s.arg(m_file.errorString())};
        return;
    }
    if (!m_file.isSequential())
        m_size = m_file.size();
    m_buffer.resize(kChunk + static_cast<std::size_t>(kMaxLineBytes) + 1);
}

bool LineReader::fill()
{
    if (m_eof)
        return false;
    if (m_begin > 0) {
        std::memmove(m_buffer.data(), m_buffer.data() + m_begin, m_end - m_begin);
        m_end -= m_begin;
        m_begin = 0;
    }
    const qint64 n = m_file.read(m_buffer.data() + m_end, static_cast<qint64>(m_buffer.size() - m_end));
    if (n < 0)
        return false;
    if (n == 0) {
        m_eof = true;
        return false;
    }
    m_end += static_cast<std::size_t>(n);
    return true;
}

std::expected<bool, FileError> LineReader::next(std::string_view& line)
{
    if (m_openError)
        return std::unexpected(*m_openError);
    std::size_t scanned = m_begin;
    while (true) {
        const char* start = m_buffer.data() + m_begin;
        const auto* nl = static_cast<const char*>(std::memchr(m_buffer.data() + scanned, '\n', m_end - scanned));
        if (nl || m_eof) {
            const std::size_t length = nl ? static_cast<std::size_t>(nl - start) : m_end - m_begin;
            if (!nl && length == 0)
                return false;
            ++m_line;
            std::string_view text(start, length);
            const std::size_t consumed = length + (nl ? 1 : 0);
            m_begin += consumed;
            m_consumed += static_cast<qint64>(consumed);
            if (const void* nul = std::memchr(text.data(), '\0', text.size()))
                return std::unexpected(errorAt(static_cast<int>(static_cast<const char*>(nul) - text.data()) + 1,
                                               u"file is not text (a NUL byte)"_s));
            if (text.size() > static_cast<std::size_t>(kMaxLineBytes))
                return std::unexpected(errorAt(0, u"line is longer than %1 bytes"_s.arg(kMaxLineBytes)));
            if (m_line == 1 && text.starts_with("\xEF\xBB\xBF"))
                text.remove_prefix(3);
            if (!text.empty() && text.back() == '\r')
                text.remove_suffix(1);
            line = text;
            return true;
        }
        if (m_end - m_begin > static_cast<std::size_t>(kMaxLineBytes)) {
            ++m_line;
            return std::unexpected(errorAt(0, u"line is longer than %1 bytes"_s.arg(kMaxLineBytes)));
        }
        const std::size_t before = m_end - m_begin;
        if (!fill()) {
            if (!m_eof)
                return std::unexpected(FileError{m_fileName, m_line + 1, 0, u"cannot read: %1"_s.arg(m_file.errorString())});
        }
        scanned = m_begin + before;
    }
}

void splitCsvLine(std::string_view line, std::vector<std::string_view>& cells, std::vector<int>& columns)
{
    cells.clear();
    columns.clear();
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
        const std::string_view cell = trimBlanks(line.substr(begin, end - begin));
        cells.push_back(cell);
        columns.push_back(static_cast<int>(cell.data() - line.data()) + 1);
        if (comma == std::string_view::npos)
            break;
        begin = comma + 1;
    }
}

} // namespace hc::storage
