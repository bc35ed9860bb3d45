#pragma once

// A real, small file system for the tests of full disks: a 200 kB tmpfs mounted on a folder for
// the life of the object. Mounting needs root (the CI runs the suite as root); where it is not
// allowed, mounted() is false and whyNot() says why, for a QSKIP.

#include <QByteArray>
#include <QFile>
#include <QString>

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hc::test {

/// A real, small file system: a tmpfs of `kilobytes` (200 kB unless given) mounted on `dir`,
/// unmounted at the end.
class SmallDisk {
public:
    explicit SmallDisk(const QString& dir, int kilobytes = 200) : m_dir(dir)
    {
        if (::geteuid() != 0) {
            m_why = QStringLiteral("not root: mounting a 200 kB tmpfs needs root (the CI runs the suite as root)");
            return;
        }
        if (::mount("tmpfs", QFile::encodeName(dir).constData(), "tmpfs", MS_NOSUID | MS_NODEV,
                    QByteArray("size=" + QByteArray::number(kilobytes) + "k,mode=0700").constData()) != 0) {
            m_why = QStringLiteral("cannot mount a tmpfs on %1: %2").arg(dir, QString::fromLocal8Bit(std::strerror(errno)));
            return;
        }
        m_mounted = true;
    }
    ~SmallDisk()
    {
        if (m_mounted)
            ::umount2(QFile::encodeName(m_dir).constData(), MNT_DETACH);
    }
    SmallDisk(const SmallDisk&) = delete;
    SmallDisk& operator=(const SmallDisk&) = delete;

    bool mounted() const { return m_mounted; }

    /// Remount it read-only (a read-only folder even for root, who ignores permissions).
    bool makeReadOnly()
    {
        return m_mounted && ::mount(nullptr, QFile::encodeName(m_dir).constData(), nullptr, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, nullptr) == 0;
    }
    QString whyNot() const { return m_why; }

    /// Fill it to the last block with `name`; false when it did not fill up.
    bool fill(const QString& name)
    {
        QFile f(m_dir + QLatin1Char('/') + name);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
            return false;
        const QByteArray block(4096, 'f');
        for (int i = 0; i < 10000; ++i)
            if (f.write(block) != block.size())
                break;
        // The tail of the last page: single bytes until even those are refused.
        while (f.write("f", 1) == 1) {
        }
        f.close();
        QFile probe(m_dir + QStringLiteral("/probe"));
        const bool full = probe.open(QIODevice::WriteOnly | QIODevice::Unbuffered) && probe.write("x", 1) != 1;
        probe.close();
        probe.remove();
        return full;
    }

private:
    QString m_dir;
    bool m_mounted = false;
    QString m_why;
};

} // namespace hc::test
