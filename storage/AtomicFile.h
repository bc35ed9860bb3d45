#pragma once

// Every file the program writes goes through here: written to a temporary file beside the
// target, checked write by write, synced, and only then renamed over the target (QSaveFile), so
// a failed write -- a full disk, a read-only folder -- leaves the old file as it was.

#include "storage/FileError.h"

#include <QByteArray>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

#include <expected>
#include <memory>
#include <optional>

class QFileDevice;
class QSaveFile;
class QTemporaryFile;

namespace hc::storage {

/// Refuses a target that exists and is not a regular file (a FIFO, a device, a folder): an output
/// never replaces one.
std::expected<void, FileError> checkOutputTarget(const QString& path);

/// Write `bytes` to `path` atomically.
std::expected<void, FileError> writeFileAtomically(const QString& path, const QByteArray& bytes);
/// Write several files together: all are written to temporary files first, and none replaces
/// its target unless every one was written.
std::expected<void, FileError> writeFilesAtomically(const QList<QPair<QString, QByteArray>>& files);

/// Files saved all or nothing, in two steps, so that another write (a database transaction) can
/// sit between them: stage() writes each file completely to a temporary beside its target
/// (creating missing folders), commit() puts every one in place -- or, when one fails, restores
/// the targets as they were -- and rollback() undoes a commit whose partner write failed.
/// Until finish() the previous versions of replaced files are kept to restore. Destroyed without
/// commit(), or rolled back, nothing of it remains: no temporary, no new file, no folder it made.
/// Only file-system calls: a commit may run on another thread than the stage (not concurrently).
class StagedFiles final {
public:
    StagedFiles() = default;
    ~StagedFiles();
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;

    /// Write `bytes` to a temporary beside `path`; on failure nothing of this file remains.
    std::expected<void, FileError> stage(const QString& path, const QByteArray& bytes);
    /// Take over `temporary`, a complete and synced file beside `path` (AtomicStreamWriter::
    /// stageInto): from now on it is this object's to place or remove.
    std::expected<void, FileError> adopt(const QString& path, const QString& temporary);
    /// Every staged file replaces its target, or (on the first failure) none does.
    std::expected<void, FileError> commit();
    /// After commit(): the targets return to what they were (new files and folders removed).
    void rollback();
    /// After commit(): the previous versions are dropped; the files stay.
    void finish();
    bool committed() const { return m_committed; }
    qsizetype size() const { return m_files.size(); }

private:
    struct Entry {
        QString target;
        QString temporary;
        QString backup; ///< the previous target (hard link), when there was one
        bool placed = false;
    };
    void undo();
    void discardTemporaries();
    void removeFolders();

    QList<Entry> m_files;
    QStringList m_createdFolders; ///< deepest first
    bool m_committed = false;
};

/// A file written as a stream (programs of a million blocks): bytes are collected in a buffer
/// of `bufferBytes` and written when it fills, each write checked; nothing replaces the target
/// until commit() succeeds, and a writer destroyed without commit leaves the target as it was.
/// Several streams saved together (all or nothing): openForStaging() instead of open(), then
/// stageInto() one StagedFiles for each and its commit() (StagedFiles: every target replaced, or
/// on a failure every one restored).
class AtomicStreamWriter final {
public:
    explicit AtomicStreamWriter(QString path, qsizetype bufferBytes = 1 << 20);
    ~AtomicStreamWriter();
    AtomicStreamWriter(const AtomicStreamWriter&) = delete;
    AtomicStreamWriter& operator=(const AtomicStreamWriter&) = delete;

    /// Opens the temporary file (refusing a target that is not a regular file).
    std::expected<void, FileError> open();
    /// Appends bytes; an error as soon as a write fails (later calls keep returning it).
    std::expected<void, FileError> write(QByteArrayView bytes);
    /// Opens a temporary beside the target for stageInto() (refusing a target that is not a regular file).
    std::expected<void, FileError> openForStaging();
    /// Writes what is buffered, syncs and renames over the target.
    std::expected<void, FileError> commit();
    /// After openForStaging(): writes what is buffered, syncs, and hands the temporary to
    /// `files` (nothing replaced yet). On a failure the temporary is removed.
    std::expected<void, FileError> stageInto(StagedFiles& files);
    qint64 bytesWritten() const { return m_total; }

private:
    std::expected<void, FileError> flushBuffer();
    QFileDevice* device() const;

    QString m_path;
    std::unique_ptr<QSaveFile> m_file;
    std::unique_ptr<QTemporaryFile> m_staged;
    QByteArray m_buffer;
    qsizetype m_capacity;
    qint64 m_total = 0;
    std::optional<FileError> m_error;
};

} // namespace hc::storage
