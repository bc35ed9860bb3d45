#include "cli/Arguments.h"

#include "storage/NumberFormat.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

std::optional<double> parseDouble(const QString& text)
{
    const QByteArray cell = text.toUtf8();
    return storage::parseNumber(std::string_view(cell.constData(), static_cast<std::size_t>(cell.size())));
}

/// How an option is written on the command line: `--name`, or `-x` for a one-letter word
/// (QCommandLineParser reads `-xy` as the short options x and y).
QString spelled(const QString& name) { return name.size() == 1 ? u"-"_s + name : u"--"_s + name; }

/// `[min, max]`, as the help and the refusals write it.
QString rangeText(const NumberRange& r)
{
    if (r.integer)
        return u"[%1, %2]"_s.arg(static_cast<int>(r.min)).arg(static_cast<int>(r.max));
    return u"[%1, %2]"_s.arg(r.min).arg(r.max);
}

/// The help's left column: `--name VALUE`.
QString optionColumn(const OptionSpec& o) { return o.isFlag() ? u"--"_s + o.name : u"--%1 %2"_s.arg(o.name, o.valueName); }

} // namespace

OptionSpec valueOption(const QString& name, const QString& valueName, const QString& description, const QString& defaultValue)
{
    return OptionSpec{.name = name, .valueName = valueName, .description = description, .defaultValue = defaultValue};
}

OptionSpec requiredOption(const QString& name, const QString& valueName, const QString& description)
{
    return OptionSpec{.name = name, .valueName = valueName, .description = description, .required = true};
}

OptionSpec choiceOption(const QString& name, const QStringList& choices, const QString& description)
{
    return OptionSpec{.name = name, .valueName = choices.join(u'|'), .description = description, .defaultValue = choices.front(),
                      .choices = choices};
}

OptionSpec realOption(const QString& name, const QString& valueName, const QString& description, double defaultValue, double min,
                      double max)
{
    return OptionSpec{.name = name, .valueName = valueName, .description = description, .defaultValue = numberText(defaultValue),
                      .range = NumberRange{.min = min, .max = max, .integer = false}};
}

OptionSpec integerOption(const QString& name, const QString& valueName, const QString& description, int defaultValue, int min, int max)
{
    return OptionSpec{.name = name, .valueName = valueName, .description = description, .defaultValue = QString::number(defaultValue),
                      .range = NumberRange{.min = static_cast<double>(min), .max = static_cast<double>(max), .integer = true}};
}

OptionSpec repeatable(OptionSpec option)
{
    option.repeatable = true;
    return option;
}

OptionSpec mandatory(OptionSpec option)
{
    option.required = true;
    option.defaultValue.clear();
    return option;
}

OptionSpec flagOption(const QString& name, const QString& description) { return OptionSpec{.name = name, .valueName = {}, .description = description}; }

QString numberText(double value) { return QString::fromLatin1(storage::formatNumber(value)); }

QString numbersText(const Eigen::VectorXd& values)
{
    QStringList parts;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        parts << numberText(values[i]);
    return parts.join(u',');
}

const OptionSpec* CommandSpec::option(const QString& name) const
{
    const auto it = std::find_if(options.begin(), options.end(), [&](const OptionSpec& o) { return o.name == name; });
    return it == options.end() ? nullptr : &*it;
}

QString synopsis(const CommandSpec& spec)
{
    QStringList words{spec.name};
    for (const OptionSpec& o : spec.options)
        if (o.required)
            words << optionColumn(o);
    for (const OptionSpec& o : spec.options)
        if (!o.required)
            words << u"[%1]"_s.arg(optionColumn(o));
    if (!spec.positional.isEmpty())
        words << spec.positional;
    return words.join(u' ');
}

QString helpText(const CommandSpec& spec)
{
    QString text = u"usage: hybridcal %1\n%2\n"_s.arg(synopsis(spec), spec.summary);
    if (!spec.details.isEmpty())
        text += u"\n%1\n"_s.arg(spec.details);
    QList<QPair<QString, QString>> rows;
    for (const OptionSpec& o : spec.options) {
        QString description = o.description;
        if (o.range)
            description += u" %1"_s.arg(rangeText(*o.range));
        if (o.required)
            description += u" (required)"_s;
        else if (!o.defaultValue.isEmpty())
            description += u" (default %1)"_s.arg(o.defaultValue);
        if (o.repeatable)
            description += u" (may be repeated)"_s;
        rows.append({optionColumn(o), description});
    }
    rows.append({u"-h, --help"_s, u"this help"_s});
    qsizetype width = 0;
    for (const auto& row : rows)
        width = std::max(width, row.first.size());
    text += u"\noptions:\n"_s;
    for (const auto& row : rows)
        text += u"  %1  %2\n"_s.arg(row.first.leftJustified(width), row.second);
    return text;
}

std::expected<Arguments, CommandError> Arguments::parse(const CommandSpec& spec, const QStringList& words)
{
    QCommandLineParser parser;
    // Everything after the command name is parsed here: `-5` and `--centre -5,0,1` are read as
    // QCommandLineParser reads them (a valued option always takes the next word, whatever it
    // starts with), a lone `--` ends the options.
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsCompactedShortOptions);
    parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
    const QCommandLineOption help(QStringList{u"h"_s, u"help"_s}, u"this help"_s);
    parser.addOption(help);
    for (const OptionSpec& o : spec.options) {
        QCommandLineOption option(o.name, o.description, o.valueName);
        if (!o.defaultValue.isEmpty())
            option.setDefaultValue(o.defaultValue);
        if (!parser.addOption(option))
            qFatal("the option table of %s declares --%s twice", qPrintable(spec.name), qPrintable(o.name));
    }

    Arguments a;
    a.m_spec = &spec;
    const bool parsed = parser.parse(QStringList{u"hybridcal-"_s + spec.name} + words);
    a.m_help = parser.isSet(help);
    if (a.m_help)
        return a;
    if (!parsed) {
        if (const QStringList unknown = parser.unknownOptionNames(); !unknown.isEmpty()) {
            QStringList known;
            for (const OptionSpec& o : spec.options)
                known << u"--"_s + o.name;
            return std::unexpected(CommandError{u"unknown option %1 (known: %2)"_s.arg(spelled(unknown.front()), known.join(u", "))});
        }
        // QCommandLineParser's two other refusals, named as the rest of the command line names them.
        for (const QString& w : words)
            if (w.startsWith(u"--") && w.contains(u'='))
                if (const OptionSpec* o = spec.option(w.mid(2).section(u'=', 0, 0)); o && o->isFlag())
                    return std::unexpected(CommandError{u"option --%1 takes no value"_s.arg(o->name)});
        if (!words.isEmpty() && words.back().startsWith(u"--"))
            if (const OptionSpec* o = spec.option(words.back().mid(2)); o && !o->isFlag())
                return std::unexpected(CommandError{u"option --%1 needs a value"_s.arg(o->name)});
        return std::unexpected(CommandError{parser.errorText()});
    }

    const QStringList found = parser.optionNames();
    for (const OptionSpec& o : spec.options) {
        const auto given = std::count(found.begin(), found.end(), o.name);
        if (given > 1 && !o.repeatable)
            return std::unexpected(CommandError{u"option --%1 given twice"_s.arg(o.name)});
        if (given == 0)
            continue;
        if (o.isFlag()) {
            a.m_flags << o.name;
            continue;
        }
        const QString v = parser.value(o.name);
        if (!o.choices.isEmpty() && !o.choices.contains(v))
            return std::unexpected(CommandError{u"--%1 must be one of %2, not '%3'"_s.arg(o.name, o.choices.join(u'|'), v)});
        a.m_values.insert(o.name, v);
        if (o.repeatable)
            a.m_lists.insert(o.name, parser.values(o.name));
    }
    a.m_positionals = parser.positionalArguments();
    const qsizetype maxPositionals = spec.positional.isEmpty() ? 0 : 1;
    if (a.m_positionals.size() > maxPositionals)
        return std::unexpected(CommandError{u"unexpected argument '%1'"_s.arg(a.m_positionals[maxPositionals])});
    for (const OptionSpec& o : spec.options)
        if (o.required && !a.m_values.contains(o.name))
            return std::unexpected(CommandError{u"--%1 is required"_s.arg(o.name)});
    return a;
}

const OptionSpec& Arguments::declared(const QString& name) const
{
    const OptionSpec* o = m_spec ? m_spec->option(name) : nullptr;
    if (!o)
        qFatal("%s reads --%s, which its option table does not declare", m_spec ? qPrintable(m_spec->name) : "?", qPrintable(name));
    return *o;
}

bool Arguments::has(const QString& name) const
{
    return declared(name).isFlag() ? m_flags.contains(name) : m_values.contains(name);
}

QString Arguments::value(const QString& name) const { return m_values.value(name, declared(name).defaultValue); }

QStringList Arguments::values(const QString& name) const
{
    if (const auto it = m_lists.constFind(name); it != m_lists.constEnd())
        return *it;
    const QString v = value(name);
    return v.isEmpty() ? QStringList{} : QStringList{v};
}

std::expected<QString, CommandError> Arguments::required(const QString& name) const
{
    const QString v = value(name);
    if (v.isEmpty() && !m_values.contains(name))
        return std::unexpected(CommandError{u"--%1 is required"_s.arg(name)});
    return v;
}

std::expected<Eigen::VectorXd, CommandError> Arguments::numbers(const QString& name, int count) const
{
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    const QStringList parts = text->split(u',');
    if (parts.size() != count)
        return std::unexpected(
            CommandError{u"--%1 needs %2 comma-separated numbers, got %3 ('%4')"_s.arg(name).arg(count).arg(parts.size()).arg(*text)});
    Eigen::VectorXd v(count);
    for (int i = 0; i < count; ++i) {
        const auto n = parseDouble(parts[i]);
        if (!n)
            return std::unexpected(CommandError{u"--%1 value %2 ('%3') is not a finite number"_s.arg(name).arg(i + 1).arg(parts[i])});
        v[i] = *n;
    }
    return v;
}

std::expected<std::vector<double>, CommandError> Arguments::numberList(const QString& name) const
{
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    std::vector<double> v;
    const QStringList parts = text->split(u',');
    for (qsizetype i = 0; i < parts.size(); ++i) {
        const auto n = parseDouble(parts[i]);
        if (!n)
            return std::unexpected(CommandError{u"--%1 value %2 ('%3') is not a finite number"_s.arg(name).arg(i + 1).arg(parts[i])});
        v.push_back(*n);
    }
    return v;
}

NumberRange Arguments::declaredRange(const QString& name, bool integer) const
{
    const OptionSpec& o = declared(name);
    if (!o.range || o.range->integer != integer)
        qFatal("%s reads --%s as %s, which its option table does not declare", qPrintable(m_spec->name), qPrintable(name),
               integer ? "an integer" : "a number");
    return *o.range;
}

std::expected<double, CommandError> Arguments::number(const QString& name) const
{
    const NumberRange range = declaredRange(name, false);
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    const auto n = parseDouble(*text);
    if (!n)
        return std::unexpected(CommandError{u"--%1 '%2' is not a finite number"_s.arg(name, *text)});
    if (*n < range.min || *n > range.max)
        return std::unexpected(CommandError{u"--%1 %2 is outside %3"_s.arg(name).arg(*n).arg(rangeText(range))});
    return *n;
}

std::expected<int, CommandError> Arguments::integer(const QString& name) const
{
    const NumberRange range = declaredRange(name, true);
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    bool ok = false;
    const int v = text->toInt(&ok);
    if (!ok)
        return std::unexpected(CommandError{u"--%1 '%2' is not an integer"_s.arg(name, *text)});
    if (v < range.min || v > range.max)
        return std::unexpected(CommandError{u"--%1 %2 is outside %3"_s.arg(name).arg(v).arg(rangeText(range))});
    return v;
}

std::expected<quint64, CommandError> Arguments::seed(const QString& name) const
{
    const auto text = required(name);
    if (!text)
        return std::unexpected(text.error());
    bool ok = false;
    const quint64 v = text->toULongLong(&ok);
    if (!ok)
        return std::unexpected(CommandError{u"--%1 '%2' is not a non-negative integer"_s.arg(name, *text)});
    return v;
}

} // namespace hc::cli
