#include "ui/NumberList.h"

#include <QRegularExpression>
#include <QStringList>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

std::optional<QList<double>> parseNumberList(const QString& text, const QLocale& locale)
{
    QLocale strict = locale;
    strict.setNumberOptions(QLocale::RejectGroupSeparator); // "1.500" is not 1500 in German
    const bool commaDecimal = locale.decimalPoint() == u","_s;
    static const QRegularExpression semicolon(u";"_s), semicolonOrComma(u"[;,]"_s);
    QList<double> values;
    for (const QString& raw : text.split(commaDecimal ? semicolon : semicolonOrComma, Qt::SkipEmptyParts)) {
        const QString part = raw.trimmed();
        if (part.isEmpty())
            continue;
        // Strictly the locale's notation: a German "1.500" is neither 1500 nor 1.5, but refused.
        bool ok = false;
        const double v = strict.toDouble(part, &ok);
        if (!ok)
            return std::nullopt;
        values << v;
    }
    return values;
}

QString formatNumberList(const QList<double>& values, const QLocale& locale)
{
    QLocale plain = locale;
    plain.setNumberOptions(QLocale::OmitGroupSeparator);
    QStringList parts;
    for (const double v : values)
        parts << plain.toString(v, 'g', 12);
    return parts.join(u"; "_s);
}

} // namespace hc::ui
