#pragma once

#include <QHash>
#include <QSet>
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

/// Options of one command: `--name value` (or `--name=value`), `--flag`, and positionals.
/// Values may start with '-' (negative numbers), so every valued option takes the next word.
class Arguments final {
public:
    static std::expected<Arguments, CommandError> parse(const QString& command, const QStringList& words,
                                                        const QStringList& valued, const QStringList& flags = {},
                                                        int maxPositionals = 0);

    bool has(const QString& name) const { return m_values.contains(name) || m_flags.contains(name); }
    QString value(const QString& name, const QString& fallback = {}) const { return m_values.value(name, fallback); }
    const QStringList& positionals() const { return m_positionals; }

    std::expected<QString, CommandError> required(const QString& name) const;
    /// A comma-separated list of exactly `count` finite numbers.
    std::expected<Eigen::VectorXd, CommandError> numbers(const QString& name, int count) const;
    std::expected<double, CommandError> number(const QString& name, double fallback, double min, double max) const;
    std::expected<int, CommandError> integer(const QString& name, int fallback, int min, int max) const;
    std::expected<quint64, CommandError> seed(const QString& name, quint64 fallback) const;
    /// One of `choices` (the first is the default).
    std::expected<QString, CommandError> choice(const QString& name, const QStringList& choices) const;

private:
    QString m_command;
    QHash<QString, QString> m_values;
    QSet<QString> m_flags;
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
