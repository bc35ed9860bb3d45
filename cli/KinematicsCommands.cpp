#include "cli/Commands.h"

#include "model/Units.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

QJsonArray violationsJson(const std::vector<model::LimitViolation>& violations)
{
    QJsonArray a;
    for (const model::LimitViolation& v : violations)
        a.append(QJsonObject{{u"limit"_s, QString::fromStdString(v.limit)},
                             {u"value"_s, v.value},
                             {u"min"_s, v.min},
                             {u"max"_s, v.max},
                             {u"excess"_s, v.excess},
                             {u"unit"_s, v.limit == "theta5" ? u"deg"_s : u"mm"_s}});
    return a;
}

} // namespace

CommandResult runForwardKinematics(const QStringList& words)
{
    const auto args = Arguments::parse(u"fk"_s, words, {u"joints"_s, u"params"_s});
    if (!args)
        return std::unexpected(args.error());
    const auto joints = args->numbers(u"joints"_s, 5);
    if (!joints)
        return std::unexpected(joints.error());
    const auto machine = machineFromParams(args->value(u"params"_s));
    if (!machine)
        return std::unexpected(machine.error());
    const model::JointReadings readings = model::readingsFromDegrees(*joints);
    const model::ToolPose pose = model::forwardKinematics(*machine, readings);
    const Eigen::Vector3d d = model::actuatorReadings(*machine, readings);
    if (!pose.q.allFinite() || !pose.w.allFinite() || !d.allFinite())
        return std::unexpected(CommandError{u"these joint readings give no finite pose (values far outside the machine)"_s});
    return QJsonObject{{u"q_mm"_s, jsonArray(pose.q)}, {u"w"_s, jsonArray(pose.w)}, {u"actuators_mm"_s, jsonArray(d)}};
}

CommandResult runInverseKinematics(const QStringList& words)
{
    const auto args = Arguments::parse(u"ik"_s, words, {u"pose"_s, u"params"_s, u"branch"_s, u"preferred-theta4"_s});
    if (!args)
        return std::unexpected(args.error());
    const auto pose = args->numbers(u"pose"_s, 6);
    if (!pose)
        return std::unexpected(pose.error());
    const auto branch = args->choice(u"branch"_s, {u"positive"_s, u"negative"_s});
    if (!branch)
        return std::unexpected(branch.error());
    const auto preferred = args->number(u"preferred-theta4"_s, 0.0, -1e6, 1e6);
    if (!preferred)
        return std::unexpected(preferred.error());
    const auto machine = machineFromParams(args->value(u"params"_s));
    if (!machine)
        return std::unexpected(machine.error());

    model::IkOptions options;
    options.branch = *branch == u"negative" ? model::Branch::Negative : model::Branch::Positive;
    options.preferredTheta4 = *preferred * model::kRadPerDeg;
    const Eigen::Vector3d q = pose->head<3>();
    const Eigen::Vector3d w = pose->tail<3>();
    // With all errors zero the compensated solution is the closed form itself (first iterate).
    const auto solution = model::compensatedInverseKinematics(*machine, q, w, options);
    if (!solution) {
        const int code = solution.error().code == model::ModelError::Code::NoConvergence ? 1 : 2;
        return std::unexpected(CommandError{QString::fromStdString(solution.error().message), code});
    }
    return QJsonObject{{u"joints"_s, jsonArray(model::readingsToDegrees(solution->joints))},
                       {u"actuators_mm"_s, jsonArray(solution->actuators)},
                       {u"within_limits"_s, solution->violations.empty()},
                       {u"violations"_s, violationsJson(solution->violations)}};
}

} // namespace hc::cli
