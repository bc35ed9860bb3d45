#pragma once

// Text read from a file or given on the command line, fit to be quoted in a one-line message:
// control characters shown as '?', and cut to a few dozen characters (a 10 MB cell or a pasted
// file is not echoed back whole).

#include <QChar>
#include <QString>
#include <QStringList>
#include <QStringView>

#include <algorithm>
#include <string_view>

namespace hc::storage {

/// How many characters of a quoted value a message shows.
inline constexpr qsizetype kQuotedChars = 60;

/// `text` with every control or format character (line breaks, tabs, NUL, ESC, bidi overrides)
/// as '?', cut after `maxChars` characters with "…".
inline QString displayText(QStringView text, qsizetype maxChars = kQuotedChars)
{
    qsizetype keep = std::min(text.size(), maxChars);
    if (keep < text.size() && keep > 0 && text[keep - 1].isHighSurrogate())
        --keep; // never cut a character in two
    QString shown = text.left(keep).toString();
    for (QChar& c : shown)
        if (c.category() == QChar::Other_Control || c.category() == QChar::Other_Format || c == QChar::LineSeparator ||
            c == QChar::ParagraphSeparator)
            c = u'?';
    if (keep < text.size())
        shown += QStringLiteral("…");
    return shown;
}

/// The same for UTF-8 bytes (a cell of a file); only the first bytes are decoded.
inline QString displayText(std::string_view utf8, qsizetype maxChars = kQuotedChars)
{
    // Four bytes per character at most: enough to show maxChars characters and to see that more follow.
    const std::size_t head = std::min(utf8.size(), static_cast<std::size_t>(4 * maxChars + 4));
    const QString decoded = QString::fromUtf8(utf8.data(), static_cast<qsizetype>(head));
    QString shown = displayText(QStringView(decoded), maxChars);
    if (head < utf8.size() && !shown.endsWith(QStringLiteral("…")))
        shown += QStringLiteral("…");
    return shown;
}

/// At most `maxNames` of `names`, each quoted with displayText, then "and N more".
inline QString displayList(const QStringList& names, qsizetype maxNames = 5)
{
    QStringList shown;
    for (qsizetype i = 0; i < names.size() && i < maxNames; ++i)
        shown << QLatin1Char('\'') + displayText(QStringView(names[i])) + QLatin1Char('\'');
    QString out = shown.join(QStringLiteral(", "));
    if (names.size() > maxNames)
        out += QStringLiteral(" and %1 more").arg(names.size() - maxNames);
    return out;
}

} // namespace hc::storage
