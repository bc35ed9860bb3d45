#pragma once

// Lists of numbers typed by the user in the window (bar lengths): in the user's notation, with
// the locale's decimal separator ("150,5" in German). The command line and the files keep the
// C notation.

#include <QList>
#include <QLocale>
#include <QString>

#include <optional>

namespace hc::ui {

/// The numbers of `text`, separated by ';' (and by ',' where `locale`'s decimal separator is not
/// ','), each in `locale`'s notation without group separators. Nothing when a part is not a
/// number in that notation; an empty list for blank text.
std::optional<QList<double>> parseNumberList(const QString& text, const QLocale& locale = QLocale());

/// `values` in `locale`'s notation, joined by "; " (what parseNumberList reads back).
QString formatNumberList(const QList<double>& values, const QLocale& locale = QLocale());

} // namespace hc::ui
