#include "storage/DatabaseFiles.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QList>
#include <QStringList>

#include <atomic>
#include <cerrno>
#include <optional>

#include <fcntl.h>
#include <signal.h>
#include <cstdio> // renameat2, RENAME_NOREPLACE
#include <unistd.h>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage::detail {

namespace {

/// Tells apart the creation files of one process (PID-N).
std::atomic<quint64> g_creationCounter{0};

/// When process `pid` started (seconds since the epoch), or nullopt when no such process runs.
std::optional<double> processStart(qint64 pid)
{
    if (pid <= 0)
        return std::nullopt;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)
        return std::nullopt; // ESRCH: no such process
    // /proc/PID/stat field 22: the start in clock ticks after boot; /proc/stat btime: the boot.
    QFile stat(u"/proc/%1/stat"_s.arg(pid));
    QFile boot(u"/proc/stat"_s);
    if (!stat.open(QIODevice::ReadOnly) || !boot.open(QIODevice::ReadOnly))
        return 0.0; // alive, start unknown: as old as can be, so that its files are kept
    const QByteArray line = stat.readAll();
    const qsizetype close = line.lastIndexOf(')'); // the command name may hold spaces
    const QList<QByteArray> fields = line.mid(close + 2).split(' '); // fields[0] is field 3
    bool okTicks = false, okBoot = false;
    const double ticks = fields.size() > 19 ? fields[19].toDouble(&okTicks) : 0.0;
    double bootTime = 0;
    for (const QByteArray& bootLine : boot.readAll().split('\n'))
        if (bootLine.startsWith("btime "))
            bootTime = bootLine.mid(6).trimmed().toDouble(&okBoot);
    if (!okTicks || !okBoot)
        return 0.0;
    return bootTime + ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

} // namespace

/// NAME.bak-vN, or NAME.bak-vN-2, -3 … when an earlier copy of that version is there.
QString backupPath(const QString& path, int version)
{
    const QString base = u"%1.bak-v%2"_s.arg(path).arg(version);
    QString candidate = base;
    for (int n = 2; QFileInfo::exists(candidate); ++n)
        candidate = u"%1-%2"_s.arg(base).arg(n);
    return candidate;
}

/// Where a new SQLite file is built before it is renamed into place.
QString creationPath(const QString& path)
{
    const QFileInfo info(path);
    return info.absolutePath() + u"/."_s + info.fileName() + u".creating-%1-%2"_s.arg(QCoreApplication::applicationPid()).arg(g_creationCounter.fetch_add(1));
}

/// Remove what a creation of `path` killed midway left behind: `.NAME.creating-PID-N` (and its
/// -journal) whose process no longer runs, or runs but started after the file was last written
/// (the PID was reused: the file is not that process's). A creation still in progress, in this
/// process or another, is left alone; it renames its file into place or removes it.
void removeStaleCreationFiles(const QString& path)
{
    const QFileInfo info(path);
    const QString prefix = u"."_s + info.fileName() + u".creating-"_s;
    QDir dir = info.absoluteDir();
    const QFileInfoList candidates = dir.entryInfoList({prefix + u"*"_s}, QDir::Files | QDir::Hidden | QDir::System);
    for (const QFileInfo& file : candidates) {
        // PID-N, or PID-N-journal
        const QStringList parts = file.fileName().mid(prefix.size()).split(u'-');
        bool okPid = false, okCounter = false;
        const qint64 pid = parts.value(0).toLongLong(&okPid);
        parts.value(1).toULongLong(&okCounter);
        const bool journal = parts.size() == 3 && parts[2] == u"journal";
        if (!okPid || !okCounter || !(parts.size() == 2 || journal))
            continue; // not a name this program makes
        const auto started = processStart(pid);
        const double written = static_cast<double>(file.lastModified().toMSecsSinceEpoch()) / 1000.0;
        // 2 s of slack: the tick resolution of the start time and of the file's time stamp.
        if (!started || *started > written + 2.0)
            QFile::remove(file.absoluteFilePath());
    }
}

/// Move `from` to `to` unless `to` exists (atomic; never replaces). errno on failure.
bool renameNoReplace(const QString& from, const QString& to)
{
    const QByteArray a = QFile::encodeName(from);
    const QByteArray b = QFile::encodeName(to);
    if (::renameat2(AT_FDCWD, a.constData(), AT_FDCWD, b.constData(), RENAME_NOREPLACE) == 0)
        return true;
    if (errno != EINVAL && errno != ENOSYS)
        return false;
    // A filesystem without RENAME_NOREPLACE: link() refuses an existing target just as well.
    if (::link(a.constData(), b.constData()) != 0)
        return false;
    ::unlink(a.constData());
    return true;
}

} // namespace hc::storage::detail
