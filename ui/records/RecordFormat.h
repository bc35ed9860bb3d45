#pragma once

#include "storage/DateText.h"

#include <QDateTime>
#include <QLocale>
#include <QString>

namespace hc::ui {

/// How the record pages print values: numbers in the user's locale with their unit symbol
/// (unit symbols are not translated), times local and short.
inline QString formatMillimetres(double value, int decimals = 1)
{
    return QLocale().toString(value, 'f', decimals) + QStringLiteral(" mm");
}

inline QString formatMicrometres(double value)
{
    return QLocale().toString(value, 'f', 2) + QStringLiteral(" µm");
}

/// The one rule for times on screen (storage/DateText.h): local, short, with the zone.
inline QString formatWhen(const QDateTime& time)
{
    return storage::displayTime(time);
}

} // namespace hc::ui
