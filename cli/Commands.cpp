#include "cli/Commands.h"

#include "storage/ParameterFile.h"

#include <QJsonDocument>

#include <cstdio>
#include <exception>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {


namespace {

QList<CommandInfo>& mutableTable()
{
    static QList<CommandInfo> table{
        {u"fk"_s, u"fk --joints θ1,θ2,t3,θ4,θ5 [--params P.json]"_s, &runForwardKinematics},
        {u"ik"_s, u"ik --pose x,y,z,wx,wy,wz [--params P.json] [--branch positive|negative]"_s, &runInverseKinematics},
        {u"simulate"_s,
         u"simulate --errors paper|random|P.json [--seed N] [--points N] [--radius mm] [--centre x,y,z] [--tilt-deg deg] "
         "[--noise-um a] [--noise uniform|gaussian] [--plan paper|optimal] [--error-bound-arcsec a] [--error-bound-um a] --out S.csv [--truth-out T.json]"_s,
         &runSimulate},
        {u"calibrate"_s, u"calibrate S.csv --out M.json [--report R.json] [--repeat N] [--loss none|huber|cauchy] | calibrate --session ID [--db DB]"_s,
         &runCalibrate},
        {u"circle"_s,
         u"circle --truth T.json [--model M.json] [--centre x,y,z] [--radius mm] [--points N] [--mode actuators|central-leg] "
         "[--out trace.csv] [--allow-out-of-stroke]"_s,
         &runCircle},
        {u"montecarlo"_s, u"montecarlo --runs N [--threads T] [--seed N] [--points N] [--plan paper|optimal] [--circle-points N]"_s, &runMonteCarlo},
        {u"profiles"_s, u"profiles [--db FILE.sqlite|postgresql://user@host:port/name]"_s, &runProfiles},
        {u"import"_s, u"import S.csv --profile NAME [--operator X] [--db DB]"_s, &runImportSession},
        {u"sessions"_s, u"sessions [--profile NAME] [--db DB]"_s, &runSessions},
        {u"export"_s, u"export --session ID --out S.csv [--db DB]"_s, &runExportSession},
        {u"import-trace"_s, u"import-trace T.csv --profile NAME [--calibration ID] [--label L] [--db DB]"_s, &runImportTrace},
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
        if (c.name == name)
            return &c;
    return nullptr;
}

QString usage()
{
    QString text = u"usage: hybridcal [COMMAND [OPTIONS]]\nWithout a command the workstation window opens. Commands:\n"_s;
    for (const CommandInfo& c : commandTable())
        text += u"  "_s + c.synopsis + u'\n';
    return text;
}

int runCommand(const CommandInfo& command, const QStringList& words)
{
    if (words.contains(u"--help"_s) || words.contains(u"-h"_s)) {
        std::fprintf(stdout, "usage: hybridcal %s\n", qPrintable(command.synopsis));
        return 0;
    }
    CommandResult result = std::unexpected(CommandError{});
    try {
        result = command.run(words);
    } catch (const std::exception& e) {
        // Nothing below should throw; if it does (memory exhausted), say so in one line.
        result = std::unexpected(CommandError{QStringLiteral("internal error: %1").arg(QString::fromLocal8Bit(e.what())), 1});
    }
    if (!result) {
        std::fprintf(stderr, "hybridcal %s: %s\n", qPrintable(command.name), qPrintable(result.error().message));
        return result.error().exitCode;
    }
    const QJsonDocument document = result->isArray() ? QJsonDocument(result->toArray()) : QJsonDocument(result->toObject());
    const QByteArray json = document.toJson(QJsonDocument::Indented);
    std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), stdout);
    std::fflush(stdout);
    return 0;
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

} // namespace hc::cli
