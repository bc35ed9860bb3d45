#pragma once

// Whole-file reads and writes for the tests (inputs to write, outputs to compare), in one place.

#include <QByteArray>
#include <QFile>
#include <QString>

namespace hc::test {

/// The bytes of `path`; empty when it cannot be read (a test compares or searches them).
inline QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Replace `path` with `bytes`; false unless every byte was written.
inline bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

} // namespace hc::test
