#pragma once

// Every file the program writes goes through here: written to a temporary file beside the
// target, checked write by write, synced, and only then renamed over the target (QSaveFile), so
// a failed write -- a full disk, a read-only folder -- leaves the old file as it was.

#include "storage/FileError.h"

#include <QByteArray>
#include <QList>
#include <QPair>
#include <QString>

#include <expected>

namespace hc::storage {

/// Refuses a target that exists and is not a regular file (a FIFO, a device, a folder): an output
/// never replaces one.
std::expected<void, FileError> checkOutputTarget(const QString& path);

/// Write `bytes` to `path` atomically.
std::expected<void, FileError> writeFileAtomically(const QString& path, const QByteArray& bytes);
/// Write several files together: all are written to temporary files first, and none replaces
/// its target unless every one was written.
std::expected<void, FileError> writeFilesAtomically(const QList<QPair<QString, QByteArray>>& files);

} // namespace hc::storage
