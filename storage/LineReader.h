#pragma once

// Streaming text input for the large files (machine and ball-bar logs, tool paths, axis
// programs): one line at a time with its number, in constant memory, refusing what is not text.

#include "storage/FileError.h"

#include <QFile>
#include <QString>

#include <expected>
#include <optional>
#include <string_view>
#include <vector>

namespace hc::storage {

class LineReader final {
public:
    /// Longest line accepted (a longer one is an error with its line number).
    static constexpr qsizetype kMaxLineBytes = 64 * 1024;

    /// Opens `path`; check `openError()` before reading.
    explicit LineReader(const QString& path);

    /// The reason the file could not be opened, or nullopt when it is open.
    const std::optional<FileError>& openError() const { return m_openError; }
    /// The next line without its line break (and without a trailing '\r'; a UTF-8 byte-order
    /// mark on line 1 is dropped). false at the end of the file; an error for a NUL byte, an
    /// over-long line or a read failure. The view is valid until the next call.
    std::expected<bool, FileError> next(std::string_view& line);
    /// 1-based number of the line last returned.
    int lineNumber() const { return m_line; }
    /// Bytes consumed so far and the file's size (for progress).
    qint64 position() const { return m_consumed; }
    qint64 size() const { return m_size; }
    const QString& fileName() const { return m_fileName; }
    /// An error located at `column` (1-based) of the current line.
    FileError errorAt(int column, const QString& message) const { return {m_fileName, m_line, column, message}; }

private:
    bool fill();

    QString m_fileName;
    QFile m_file;
    std::optional<FileError> m_openError;
    std::vector<char> m_buffer;
    std::size_t m_begin = 0; ///< first unconsumed byte in m_buffer
    std::size_t m_end = 0;   ///< end of valid bytes in m_buffer
    bool m_eof = false;
    int m_line = 0;
    qint64 m_consumed = 0;
    qint64 m_size = 0;
};

/// Cells of a comma-separated line with the 1-based column at which each starts (its first
/// character that is not a blank; leading blanks count). Cells are trimmed of blanks.
void splitCsvLine(std::string_view line, std::vector<std::string_view>& cells, std::vector<int>& columns);

} // namespace hc::storage
