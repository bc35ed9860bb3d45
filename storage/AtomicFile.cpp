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

} // namespace hc::storage
