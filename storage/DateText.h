#pragma once

// One rule for every date and time the program stores, writes or shows (README, "Dates"):
// - stored in UTC (the database keeps ISO 8601 text ending in 'Z');
// - written in files and JSON as ISO 8601 UTC with milliseconds: 2026-12-16T21:14:29.123Z;
// - shown on screen and in the PDF report in the computer's local time, in the language's short
//   format, with the zone: "16.12.26 22:14 CET".
// An imported trace's date is the date recorded in the file (`# date:` metadata) when it has one,
// else the time of the import (storage/Importers: the same for the viewer and the database).

#include <QDateTime>
#include <QLocale>
#include <QString>

#include <cstdlib>

namespace hc::storage {

/// ISO 8601 in UTC with milliseconds, for files, JSON and the database; empty when invalid.
inline QString isoTime(const QDateTime& t)
{
    return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ")) : QString();
}

/// The time on screen and in reports: local time, the locale's short format, and the zone;
/// empty when invalid (the caller says "not recorded").
inline QString displayTime(const QDateTime& t, const QLocale& locale = QLocale())
{
    if (!t.isValid())
        return {};
    const QDateTime local = t.toLocalTime();
    QString zone = local.timeZoneAbbreviation();
    if (zone.isEmpty()) { // no name for the zone: its offset
        const int minutes = local.offsetFromUtc() / 60;
        zone = QStringLiteral("UTC%1%2:%3")
                   .arg(minutes < 0 ? QLatin1Char('-') : QLatin1Char('+'))
                   .arg(std::abs(minutes) / 60, 2, 10, QLatin1Char('0'))
                   .arg(std::abs(minutes) % 60, 2, 10, QLatin1Char('0'));
    }
    return locale.toString(local, QLocale::ShortFormat) + QLatin1Char(' ') + zone;
}

} // namespace hc::storage
