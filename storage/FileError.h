#pragma once

#include <QString>

namespace hc::storage {

/// Why a file could not be read or written: where (file, line, column; 0 = not applicable) and
/// what, in words a user can act on.
struct FileError {
    QString file;
    int line = 0;
    int column = 0;
    QString message;

    QString toString() const
    {
        QString where = file;
        if (line > 0)
            where += QLatin1Char(':') + QString::number(line);
        if (column > 0)
            where += QLatin1Char(':') + QString::number(column);
        return where.isEmpty() ? message : where + QStringLiteral(": ") + message;
    }
};

} // namespace hc::storage
