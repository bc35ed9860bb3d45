#pragma once

#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <expected>
#include <optional>

namespace hc::cli {

/// A command-line failure: the one-line reason printed on stderr and the exit code
/// (2 = bad input, 1 = the computation itself failed).
struct CommandError {
    QString message;
    int exitCode = 2;
};

/// The accepted interval of a number option (both ends included).
struct NumberRange {
    double min = 0;
    double max = 0;
    bool integer = false; ///< an integer option (printed and parsed as one)
};

/// One option of a command. A command's table of these is the single source of both what its
/// parser accepts and what its `--help` prints.
struct OptionSpec {
    QString name;        ///< without the leading "--"
    QString valueName;   ///< `--name VALUE`; empty: a flag, which takes no value
    QString description; ///< one line for the help
    QString defaultValue = {}; ///< the value when the option is absent (parsed like a given one), shown in the help
    QStringList choices = {};  ///< if set, the only accepted values
    bool required = false;     ///< refused before the command runs when absent
    std::optional<NumberRange> range = {}; ///< a number option's accepted interval, shown in the help
    bool repeatable = false;   ///< may be given more than once (values() gives them in order)

    bool isFlag() const { return valueName.isEmpty(); }
};

/// A valued option with a default.
OptionSpec valueOption(const QString& name, const QString& valueName, const QString& description, const QString& defaultValue = {});
/// A valued option that must be given.
OptionSpec requiredOption(const QString& name, const QString& valueName, const QString& description);
/// A valued option that accepts only `choices`; the first is the default.
OptionSpec choiceOption(const QString& name, const QStringList& choices, const QString& description);
/// A number option within [min, max].
OptionSpec realOption(const QString& name, const QString& valueName, const QString& description, double defaultValue, double min,
                      double max);
/// An integer option within [min, max].
OptionSpec integerOption(const QString& name, const QString& valueName, const QString& description, int defaultValue, int min, int max);
/// `option`, but one that must be given (no default).
OptionSpec mandatory(OptionSpec option);
/// `option`, but one that may be given several times.
OptionSpec repeatable(OptionSpec option);
/// A flag (no value).
OptionSpec flagOption(const QString& name, const QString& description);
/// The shortest text that reads back as exactly `value` (a default in a table).
QString numberText(double value);
/// `x,y,z` in numberText form.
QString numbersText(const Eigen::VectorXd& values);

/// A command's name, one-line summary, positional argument and option table.
struct CommandSpec {
    QString name;
    QString summary;          ///< one line, for `hybridcal --help`
    QString positional = {};  ///< e.g. "S.csv": the command takes at most one positional argument; empty: none
    QString details = {};     ///< further lines for `hybridcal CMD --help`
    QList<OptionSpec> options = {};

    const OptionSpec* option(const QString& name) const;
};

/// `hybridcal CMD --help`, produced from the table.
QString helpText(const CommandSpec& spec);
/// The one-line synopsis `CMD --required V [--optional V] [--flag] [POSITIONAL]`.
QString synopsis(const CommandSpec& spec);

/// A command's words parsed by QCommandLineParser against its table. `--name value` and
/// `--name=value` both work, and a value may start with '-' (negative numbers: `--centre
/// -5,0,1500`). Unknown, repeated (unless repeatable) and valueless options, a value given to a flag, extra
/// positionals, a missing required option and a value outside `choices` are refused (exit 2,
/// one line naming the option).
class Arguments final {
public:
    /// `spec` (a command's table) must outlive the result.
    static std::expected<Arguments, CommandError> parse(const CommandSpec& spec, const QStringList& words);

    /// `-h` or `--help` was given (the other words are then not checked).
    bool helpRequested() const { return m_help; }
    /// The option was given on the command line.
    bool has(const QString& name) const;
    /// The given value, else the table's default.
    QString value(const QString& name) const;
    /// A repeatable option's values in the order given (the default alone when absent).
    QStringList values(const QString& name) const;
    const QStringList& positionals() const { return m_positionals; }

    /// The given value, else the table's default, else "--NAME is required".
    std::expected<QString, CommandError> required(const QString& name) const;
    /// A comma-separated list of exactly `count` finite numbers.
    std::expected<Eigen::VectorXd, CommandError> numbers(const QString& name, int count) const;
    /// A comma-separated list of one or more finite numbers.
    std::expected<std::vector<double>, CommandError> numberList(const QString& name) const;
    /// A finite number within the table's range.
    std::expected<double, CommandError> number(const QString& name) const;
    /// An integer within the table's range.
    std::expected<int, CommandError> integer(const QString& name) const;
    std::expected<quint64, CommandError> seed(const QString& name) const;

private:
    /// The option's table entry; an option that is not in the table is a programming error.
    const OptionSpec& declared(const QString& name) const;
    /// The declared range of a number option (of an integer one when `integer`).
    NumberRange declaredRange(const QString& name, bool integer) const;

    const CommandSpec* m_spec = nullptr;
    bool m_help = false;
    QHash<QString, QString> m_values; ///< the given ones
    QHash<QString, QStringList> m_lists; ///< the given ones of repeatable options
    QStringList m_flags;
    QStringList m_positionals;
};

/// The first error among several parsed values, if any.
template <typename... Expected>
std::optional<CommandError> firstError(const Expected&... values)
{
    std::optional<CommandError> error;
    ((error = error ? error : (values.has_value() ? std::nullopt : std::optional<CommandError>(values.error()))), ...);
    return error;
}

} // namespace hc::cli
