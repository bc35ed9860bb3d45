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


OptionSpec paramsOption()
{
    return valueOption(u"params"_s, u"P.json"_s, u"the machine's error parameters (default: the nominal machine)"_s);
}

CommandResult runForwardKinematics(const Arguments& args)
{
    const auto joints = args.numbers(u"joints"_s, 5);
    if (!joints)
        return std::unexpected(joints.error());
    const auto machine = loadModel(args, u"params"_s);
    if (!machine)
        return std::unexpected(machine.error());
    const model::JointReadings readings = model::readingsFromDegrees(*joints);
    const model::ToolPose pose = model::forwardKinematics(*machine, readings);
    const Eigen::Vector3d d = model::actuatorReadings(*machine, readings);
    if (!pose.q.allFinite() || !pose.w.allFinite() || !d.allFinite())
        return std::unexpected(CommandError{u"these joint readings give no finite pose (values far outside the machine)"_s});
    return QJsonObject{{u"q_mm"_s, jsonArray(pose.q)}, {u"w"_s, jsonArray(pose.w)}, {u"actuators_mm"_s, jsonArray(d)}};
}

CommandResult runInverseKinematics(const Arguments& args)
{
    const auto pose = args.numbers(u"pose"_s, 6);
    if (!pose)
        return std::unexpected(pose.error());
    const auto preferred = args.number(u"preferred-theta4"_s);
    if (!preferred)
        return std::unexpected(preferred.error());
    const auto machine = loadModel(args, u"params"_s);
    if (!machine)
        return std::unexpected(machine.error());

    model::IkOptions options;
    options.branch = args.value(u"branch"_s) == u"negative" ? model::Branch::Negative : model::Branch::Positive;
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

} // namespace

CommandInfo forwardKinematicsCommand()
{
    return {{.name = u"fk"_s,
             .summary = u"forward kinematics: tool tip, approach and actuator readings from the joint readings"_s,
             .options = {requiredOption(u"joints"_s, u"θ1,θ2,t3,θ4,θ5"_s, u"joint readings (deg, deg, mm, deg, deg)"_s), paramsOption()}},
            &runForwardKinematics};
}

CommandInfo inverseKinematicsCommand()
{
    return {{.name = u"ik"_s,
             .summary = u"inverse kinematics: joint and actuator readings for a tool pose, with the limits it violates"_s,
             .details = u"With --params the compensated solution on that model."_s,
             .options = {requiredOption(u"pose"_s, u"x,y,z,wx,wy,wz"_s, u"tool-tip position (mm) and unit approach vector"_s), paramsOption(),
                         choiceOption(u"branch"_s, {u"positive"_s, u"negative"_s}, u"wrist branch (sign of θ5)"_s),
                         realOption(u"preferred-theta4"_s, u"deg"_s, u"θ4 to take where the wrist is singular (tool along the axis)"_s,
                                    0.0, -1e6, 1e6)}},
            &runInverseKinematics};
}

} // namespace hc::cli
