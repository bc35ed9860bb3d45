#include "storage/AtomicFile.h"

#include <QFileInfo>
#include <QSaveFile>

#include <memory>
#include <vector>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

FileError writeError(const QString& path, const QSaveFile& file, const QString& suffix = {})
{
    return FileError{path, 0, 0, u"cannot write: %1%2"_s.arg(file.errorString(), suffix)};
}

/// Open unbuffered, so that every write reaches the file system and reports its own error (a
/// buffered write of a small file would only fail in the flush of commit()).
std::expected<std::unique_ptr<QSaveFile>, FileError> writeTemporary(const QString& path, const QByteArray& bytes,
                                                                   const QString& suffix)
{
    if (auto target = checkOutputTarget(path); !target)
        return std::unexpected(target.error());
    auto file = std::make_unique<QSaveFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return std::unexpected(writeError(path, *file, suffix));
    qint64 written = 0;
    while (written < bytes.size()) {
        const qint64 n = file->write(bytes.constData() + written, bytes.size() - written);
        if (n <= 0)
            return std::unexpected(writeError(path, *file, suffix));
        written += n;
    }
    if (!file->flush())
        return std::unexpected(writeError(path, *file, suffix));
    return file;
}

} // namespace

std::expected<void, FileError> checkOutputTarget(const QString& path)
{
    const QFileInfo info(path);
    if (info.exists() && !info.isFile())
        return std::unexpected(FileError{path, 0, 0, u"is not a regular file; an output never replaces a folder, FIFO or device"_s});
    return {};
}

std::expected<void, FileError> writeFileAtomically(const QString& path, const QByteArray& bytes)
{
    auto file = writeTemporary(path, bytes, {});
    if (!file)
        return std::unexpected(file.error());
    if (!(*file)->commit())
        return std::unexpected(writeError(path, **file));
    return {};
}

std::expected<void, FileError> writeFilesAtomically(const QList<QPair<QString, QByteArray>>& files)
{
    std::vector<std::unique_ptr<QSaveFile>> pending;
    for (const auto& [path, bytes] : files) {
        auto file = writeTemporary(path, bytes, u" (no file was written)"_s);
        if (!file)
            return std::unexpected(file.error()); // the QSaveFiles written so far discard their temporaries
        pending.push_back(std::move(*file));
    }
    for (auto& file : pending)
        if (!file->commit())
            return std::unexpected(writeError(file->fileName(), *file));
    return {};
}

AtomicStreamWriter::AtomicStreamWriter(QString path, qsizetype bufferBytes)
    : m_path(std::move(path)), m_capacity(bufferBytes)
{
    m_buffer.reserve(m_capacity);
}

AtomicStreamWriter::~AtomicStreamWriter() = default; // an uncommitted QSaveFile removes its temporary

std::expected<void, FileError> AtomicStreamWriter::open()
{
    if (auto target = checkOutputTarget(m_path); !target)
        return std::unexpected(target.error());
    m_file = std::make_unique<QSaveFile>(m_path);
    if (!m_file->open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        m_error = writeError(m_path, *m_file);
        return std::unexpected(*m_error);
    }
    return {};
}

std::expected<void, FileError> AtomicStreamWriter::flushBuffer()
{
    if (m_error)
        return std::unexpected(*m_error);
    if (!m_file) {
        m_error = FileError{m_path, 0, 0, u"cannot write: the file was not opened"_s};
        return std::unexpected(*m_error);
    }
    qint64 written = 0;
    while (written < m_buffer.size()) {
        const qint64 n = m_file->write(m_buffer.constData() + written, m_buffer.size() - written);
        if (n <= 0) {
            m_error = writeError(m_path, *m_file);
            return std::unexpected(*m_error);
        }
        written += n;
    }
    m_buffer.clear();
    return {};
}

std::expected<void, FileError> AtomicStreamWriter::write(QByteArrayView bytes)
{
    if (m_error)
        return std::unexpected(*m_error);
    m_buffer.append(bytes);
    m_total += bytes.size();
    if (m_buffer.size() >= m_capacity)
        return flushBuffer();
    return {};
}

std::expected<void, FileError> AtomicStreamWriter::commit()
{
    if (auto flushed = flushBuffer(); !flushed)
        return flushed;
    if (!m_file->flush() || !m_file->commit()) {
        m_error = writeError(m_path, *m_file);
        return std::unexpected(*m_error);
    }
    m_file.reset();
    return {};
}

} // namespace hc::storage
