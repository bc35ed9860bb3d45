#include "cli/Commands.h"

#include "storage/AtomicFile.h"
#include "storage/ParameterFile.h"

#include <QJsonDocument>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

QList<CommandInfo>& mutableTable()
{
    static QList<CommandInfo> table{
        forwardKinematicsCommand(), inverseKinematicsCommand(), simulateCommand(), calibrateCommand(),
        circleCommand(), monteCarloCommand(), diagnoseCommand(), compensateCommand(), runProgramCommand(), programCommand(),
        simulateRecordingsCommand(), assembleCommand(),
        profilesCommand(), importSessionCommand(), sessionsCommand(), exportSessionCommand(), importTraceCommand(),
        compareCommand(),
        calibrationStateCommand(),
    };
    return table;
}

} // namespace

const QList<CommandInfo>& commandTable()
{
    return mutableTable();
}

void registerCommand(const CommandInfo& command)
{
    mutableTable().append(command);
}

const CommandInfo* findCommand(const QString& name)
{
    for (const CommandInfo& c : commandTable())
        if (c.spec.name == name)
            return &c;
    return nullptr;
}

QString usage()
{
    qsizetype width = 0;
    for (const CommandInfo& c : commandTable())
        width = std::max(width, c.spec.name.size());
    QString text = u"usage: hybridcal [COMMAND [OPTIONS]]\n"
                   u"Without a command the workstation window opens. `hybridcal COMMAND --help` lists a command's options.\n"
                   u"Commands:\n"_s;
    for (const CommandInfo& c : commandTable())
        text += u"  %1  %2\n"_s.arg(c.spec.name.leftJustified(width), c.spec.summary);
    return text;
}

namespace {

/// The result on stdout, checked as a file is: a stdout redirected onto a full disk is an error
/// (exit 1, one line), not a truncated result with exit 0.
int writeStdout(const CommandInfo& command, const QByteArray& bytes)
{
    errno = 0;
    const std::size_t written = std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
    if (std::fflush(stdout) == 0 && written == static_cast<std::size_t>(bytes.size()) && !std::ferror(stdout))
        return 0;
    const QString reason = errno != 0 ? QString::fromLocal8Bit(std::strerror(errno)) : u"write error"_s;
    std::fputs(qPrintable(u"hybridcal %1: cannot write the result to standard output: %2\n"_s.arg(command.spec.name, reason)), stderr);
    return 1;
}

} // namespace

int runCommand(const CommandInfo& command, const QStringList& words)
{
    CommandResult result = std::unexpected(CommandError{});
    try {
        const auto args = Arguments::parse(command.spec, words);
        if (args && args->helpRequested()) {
            return writeStdout(command, helpText(command.spec).toUtf8());
        }
        result = args ? command.run(*args) : std::unexpected(args.error());
    } catch (const std::exception& e) {
        // Nothing below should throw; if it does (memory exhausted), say so in one line.
        result = std::unexpected(CommandError{u"internal error: %1"_s.arg(QString::fromLocal8Bit(e.what())), 1});
    }
    if (!result) {
        std::fputs(qPrintable(u"hybridcal %1: %2\n"_s.arg(command.spec.name, result.error().message)), stderr);
        return result.error().exitCode;
    }
    const QJsonDocument document = result->isArray() ? QJsonDocument(result->toArray()) : QJsonDocument(result->toObject());
    return writeStdout(command, document.toJson(QJsonDocument::Indented));
}

std::expected<void, CommandError> checkOutputTargets(const Arguments& args, const QStringList& options)
{
    for (const QString& option : options)
        if (args.has(option))
            if (const auto target = storage::checkOutputTarget(args.value(option)); !target)
                return std::unexpected(CommandError{target.error().toString()});
    return {};
}

QJsonArray jsonArray(const Eigen::VectorXd& v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(v[i]);
    return a;
}

std::expected<model::Machine, CommandError> machineFromParams(const QString& paramsPath)
{
    model::Machine machine;
    if (paramsPath.isEmpty())
        return machine;
    const auto content = storage::readParameterFile(paramsPath);
    if (!content)
        return std::unexpected(CommandError{content.error().toString()});
    machine.errors = content->values;
    return machine;
}

std::expected<model::Machine, CommandError> loadModel(const Arguments& args, const QString& option, ModelOption presence)
{
    if (presence == ModelOption::NominalWhenAbsent)
        return machineFromParams(args.value(option));
    const auto path = args.required(option);
    if (!path)
        return std::unexpected(path.error());
    return machineFromParams(*path);
}

} // namespace hc::cli
