#include "storage/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTemporaryFile>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#include <memory>
#include <utility>
#include <vector>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

/// What a staged file gets before it replaces `target`: the permissions of the file it
/// replaces (a 0600 log stays 0600), or rw-r--r-- for a new one.
QFileDevice::Permissions replacementPermissions(const QString& target)
{
    constexpr QFileDevice::Permissions kMask = QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner
                                               | QFileDevice::ReadGroup | QFileDevice::WriteGroup | QFileDevice::ExeGroup
                                               | QFileDevice::ReadOther | QFileDevice::WriteOther | QFileDevice::ExeOther;
    const QFileInfo existing(target);
    if (existing.exists() && existing.isFile())
        return existing.permissions() & kMask;
    return QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther;
}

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

namespace {

QString systemError()
{
    return QString::fromLocal8Bit(std::strerror(errno));
}

/// A free name beside `path` (the temporary is made and removed: link() and rename() then
/// create it).
QString freeNameBeside(const QString& path, const QString& tag)
{
    QTemporaryFile probe(path + u".hc-"_s + tag + u"-XXXXXX"_s);
    if (!probe.open())
        return {};
    return probe.fileName(); // removed when probe goes
}

} // namespace

StagedFiles::~StagedFiles()
{
    if (!m_committed) {
        discardTemporaries();
        removeFolders();
    } else {
        finish();
    }
}

std::expected<void, FileError> StagedFiles::stage(const QString& path, const QByteArray& bytes)
{
    if (m_committed)
        return std::unexpected(FileError{path, 0, 0, u"cannot write: the files were already saved"_s});
    if (auto target = checkOutputTarget(path); !target)
        return std::unexpected(target.error());
    // The missing folders, outermost last, so that a failure removes exactly what was made.
    const QFileInfo info(path);
    QStringList missing;
    for (QString dir = info.absolutePath(); !QFileInfo::exists(dir);) {
        missing.append(dir);
        const QString parent = QFileInfo(dir).absolutePath();
        if (parent == dir)
            break; // the root
        dir = parent;
    }
    if (!missing.isEmpty() && !QDir().mkpath(info.absolutePath()))
        return std::unexpected(FileError{path, 0, 0, u"cannot write: the folder %1 cannot be created"_s.arg(QDir::toNativeSeparators(info.absolutePath()))});
    const auto removeMissing = [&missing]() {
        for (const QString& folder : std::as_const(missing))
            QDir().rmdir(folder);
    };
    QTemporaryFile file(info.absoluteFilePath() + u".hc-new-XXXXXX"_s);
    if (!file.open()) {
        const QString why = file.errorString();
        removeMissing();
        return std::unexpected(FileError{path, 0, 0, u"cannot write: %1 (nothing was saved)"_s.arg(why)});
    }
    const auto fail = [&](const QString& why) {
        file.close();
        file.remove();
        removeMissing();
        return std::unexpected(FileError{path, 0, 0, u"cannot write: %1 (nothing was saved)"_s.arg(why)});
    };
    qint64 written = 0;
    while (written < bytes.size()) {
        const qint64 n = file.write(bytes.constData() + written, bytes.size() - written);
        if (n <= 0)
            return fail(file.errorString());
        written += n;
    }
    if (!file.flush())
        return fail(file.errorString());
    if (::fsync(file.handle()) != 0)
        return fail(systemError());
    // The permissions of the file replaced (or of a new file), not the 0600 of a temporary.
    if (!file.setPermissions(replacementPermissions(info.absoluteFilePath())))
        return fail(file.errorString());
    file.setAutoRemove(false);
    file.close();
    m_createdFolders = missing + m_createdFolders; // deepest first
    m_files.append(Entry{info.absoluteFilePath(), file.fileName(), {}, false});
    return {};
}

std::expected<void, FileError> StagedFiles::adopt(const QString& path, const QString& temporary)
{
    if (m_committed)
        return std::unexpected(FileError{path, 0, 0, u"cannot write: the files were already saved"_s});
    if (auto target = checkOutputTarget(path); !target) {
        QFile::remove(temporary);
        return std::unexpected(target.error());
    }
    m_files.append(Entry{QFileInfo(path).absoluteFilePath(), temporary, {}, false});
    return {};
}

std::expected<void, FileError> StagedFiles::commit()
{
    if (m_committed)
        return {};
    for (Entry& e : m_files) {
        const QString path = e.target;
        const QByteArray target = QFile::encodeName(path);
        if (QFileInfo::exists(path)) {
            e.backup = freeNameBeside(e.target, u"old"_s);
            if (e.backup.isEmpty() || ::link(target.constData(), QFile::encodeName(e.backup).constData()) != 0) {
                const QString why = e.backup.isEmpty() ? u"no room for the previous version"_s : systemError();
                e.backup.clear();
                undo();
                return std::unexpected(FileError{path, 0, 0, u"cannot replace: %1 (nothing was saved)"_s.arg(why)});
            }
        }
        if (std::rename(QFile::encodeName(e.temporary).constData(), target.constData()) != 0) {
            const QString why = systemError();
            undo();
            return std::unexpected(FileError{path, 0, 0, u"cannot replace: %1 (nothing was saved)"_s.arg(why)});
        }
        e.placed = true;
    }
    m_committed = true;
    return {};
}

void StagedFiles::undo()
{
    for (Entry& e : m_files) {
        const QByteArray target = QFile::encodeName(e.target);
        if (e.placed) {
            if (!e.backup.isEmpty())
                std::rename(QFile::encodeName(e.backup).constData(), target.constData());
            else
                QFile::remove(e.target);
            e.placed = false;
        } else if (!e.backup.isEmpty()) {
            QFile::remove(e.backup);
        }
        e.backup.clear();
    }
    discardTemporaries();
    removeFolders();
}

void StagedFiles::rollback()
{
    if (!m_committed)
        return;
    undo();
    m_committed = false;
}

void StagedFiles::finish()
{
    for (Entry& e : m_files)
        if (!e.backup.isEmpty())
            QFile::remove(std::exchange(e.backup, QString()));
    m_files.clear();
    m_createdFolders.clear();
}

void StagedFiles::discardTemporaries()
{
    for (Entry& e : m_files)
        if (!e.placed && !e.temporary.isEmpty())
            QFile::remove(e.temporary);
    m_files.clear();
}

void StagedFiles::removeFolders()
{
    for (const QString& folder : std::as_const(m_createdFolders))
        QDir().rmdir(folder); // only when empty
    m_createdFolders.clear();
}

AtomicStreamWriter::AtomicStreamWriter(QString path, qsizetype bufferBytes)
    : m_path(std::move(path)), m_capacity(bufferBytes)
{
    m_buffer.reserve(m_capacity);
}

AtomicStreamWriter::~AtomicStreamWriter() = default; // an uncommitted QSaveFile or QTemporaryFile removes its temporary

QFileDevice* AtomicStreamWriter::device() const
{
    if (m_file)
        return m_file.get();
    return m_staged.get();
}

std::expected<void, FileError> AtomicStreamWriter::openForStaging()
{
    if (auto target = checkOutputTarget(m_path); !target)
        return std::unexpected(target.error());
    m_staged = std::make_unique<QTemporaryFile>(QFileInfo(m_path).absoluteFilePath() + u".hc-new-XXXXXX"_s);
    if (!m_staged->open()) {
        m_error = FileError{m_path, 0, 0, u"cannot write: %1"_s.arg(m_staged->errorString())};
        m_staged.reset();
        return std::unexpected(*m_error);
    }
    return {};
}

std::expected<void, FileError> AtomicStreamWriter::stageInto(StagedFiles& files)
{
    if (!m_staged) {
        m_error = FileError{m_path, 0, 0, u"cannot write: the file was not opened for staging"_s};
        return std::unexpected(*m_error);
    }
    if (auto flushed = flushBuffer(); !flushed)
        return flushed;
    const auto fail = [&](const QString& why) {
        m_error = FileError{m_path, 0, 0, u"cannot write: %1"_s.arg(why)};
        m_staged.reset(); // removes the temporary
        return std::unexpected(*m_error);
    };
    if (!m_staged->flush())
        return fail(m_staged->errorString());
    if (::fsync(m_staged->handle()) != 0)
        return fail(systemError());
    // The permissions of the file replaced or of a new file, not the 0600 of a temporary (as StagedFiles::stage).
    if (!m_staged->setPermissions(replacementPermissions(m_path)))
        return fail(m_staged->errorString());
    const QString temporary = m_staged->fileName();
    m_staged->setAutoRemove(false);
    m_staged->close();
    m_staged.reset();
    if (auto adopted = files.adopt(m_path, temporary); !adopted) { // adopt removes it
        m_error = adopted.error();
        return std::unexpected(*m_error);
    }
    return {};
}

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
    QFileDevice* file = device();
    if (!file) {
        m_error = FileError{m_path, 0, 0, u"cannot write: the file was not opened"_s};
        return std::unexpected(*m_error);
    }
    qint64 written = 0;
    while (written < m_buffer.size()) {
        const qint64 n = file->write(m_buffer.constData() + written, m_buffer.size() - written);
        if (n <= 0) {
            m_error = FileError{m_path, 0, 0, u"cannot write: %1"_s.arg(file->errorString())};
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
    if (!m_file) {
        m_error = FileError{m_path, 0, 0, u"cannot write: the file was opened for staging (stageInto)"_s};
        return std::unexpected(*m_error);
    }
    if (!m_file->flush() || !m_file->commit()) {
        m_error = writeError(m_path, *m_file);
        return std::unexpected(*m_error);
    }
    m_file.reset();
    return {};
}

} // namespace hc::storage
