#include "cli/Arguments.h"

#include "storage/NumberFormat.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

std::expected<Arguments, CommandError> Arguments::parse(const QString& command, const QStringList& words,
                                                        const QStringList& valued, const QStringList& flags,
                                                        int maxPositionals)
{
    Arguments a;
    a.m_command = command;
    for (qsizetype i = 0; i < words.size(); ++i) {
        const QString& w = words[i];
        if (w.startsWith(u"--")) {
            QString name = w.mid(2);
            std::optional<QString> inlineValue;
            if (const qsizetype eq = name.indexOf(u'='); eq >= 0) {
                inlineValue = name.mid(eq + 1);
                name = name.left(eq);
            }
            if (valued.contains(name)) {
                if (a.m_values.contains(name))
                    return std::unexpected(CommandError{u"option --%1 given twice"_s.arg(name)});
                if (inlineValue) {
                    a.m_values.insert(name, *inlineValue);
                } else {
                    if (i + 1 >= words.size())
                        return std::unexpected(CommandError{u"option --%1 needs a value"_s.arg(name)});
                    a.m_values.insert(name, words[++i]);
                }
            } else if (flags.contains(name)) {
                if (inlineValue)
                    return std::unexpected(CommandError{u"option --%1 takes no value"_s.arg(name)});
                a.m_flags.insert(name);
            } else {
                QStringList known;
                for (const QString& v : valued)
                    known << u"--"_s + v;
                for (const QString& f : flags)
                    known << u"--"_s + f;
                return std::unexpected(CommandError{u"unknown option --%1 (known: %2)"_s.arg(name, known.join(u", "))});
            }
        } else {
            if (a.m_positionals.size() >= maxPositionals)
                return std::unexpected(CommandError{u"unexpected argument '%1'"_s.arg(w)});
            a.m_positionals << w;
        }
    }
    return a;
}

std::expected<QString, CommandError> Arguments::required(const QString& name) const
{
    if (!m_values.contains(name))
        return std::unexpected(CommandError{u"--%1 is required"_s.arg(name)});
    return m_values.value(name);
}

std::expected<Eigen::VectorXd, CommandError> Arguments::numbers(const QString& name, int count) const
{
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    const QStringList parts = text->split(u',');
    if (parts.size() != count)
        return std::unexpected(CommandError{u"--%1 needs %2 comma-separated numbers, got %3 ('%4')"_s.arg(name).arg(count).arg(parts.size()).arg(*text)});
    Eigen::VectorXd v(count);
    for (int i = 0; i < count; ++i) {
        const QByteArray cell = parts[i].toUtf8();
        const auto n = storage::parseNumber(std::string_view(cell.constData(), static_cast<std::size_t>(cell.size())));
        if (!n)
            return std::unexpected(CommandError{u"--%1 value %2 ('%3') is not a finite number"_s.arg(name).arg(i + 1).arg(parts[i])});
        v[i] = *n;
    }
    return v;
}

std::expected<double, CommandError> Arguments::number(const QString& name, double fallback, double min, double max) const
{
    if (!m_values.contains(name))
        return fallback;
    const QByteArray cell = m_values.value(name).toUtf8();
    const auto n = storage::parseNumber(std::string_view(cell.constData(), static_cast<std::size_t>(cell.size())));
    if (!n)
        return std::unexpected(CommandError{u"--%1 '%2' is not a finite number"_s.arg(name, m_values.value(name))});
    if (*n < min || *n > max)
        return std::unexpected(CommandError{u"--%1 %2 is outside [%3, %4]"_s.arg(name).arg(*n).arg(min).arg(max)});
    return *n;
}

std::expected<int, CommandError> Arguments::integer(const QString& name, int fallback, int min, int max) const
{
    if (!m_values.contains(name))
        return fallback;
    bool ok = false;
    const int v = m_values.value(name).toInt(&ok);
    if (!ok)
        return std::unexpected(CommandError{u"--%1 '%2' is not an integer"_s.arg(name, m_values.value(name))});
    if (v < min || v > max)
        return std::unexpected(CommandError{u"--%1 %2 is outside [%3, %4]"_s.arg(name).arg(v).arg(min).arg(max)});
    return v;
}

std::expected<quint64, CommandError> Arguments::seed(const QString& name, quint64 fallback) const
{
    if (!m_values.contains(name))
        return fallback;
    bool ok = false;
    const quint64 v = m_values.value(name).toULongLong(&ok);
    if (!ok)
        return std::unexpected(CommandError{u"--%1 '%2' is not a non-negative integer"_s.arg(name, m_values.value(name))});
    return v;
}

std::expected<QString, CommandError> Arguments::choice(const QString& name, const QStringList& choices) const
{
    if (!m_values.contains(name))
        return choices.front();
    const QString v = m_values.value(name);
    if (!choices.contains(v))
        return std::unexpected(CommandError{u"--%1 must be one of %2, not '%3'"_s.arg(name, choices.join(u'|'), v)});
    return v;
}

} // namespace hc::cli
