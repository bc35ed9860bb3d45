#include "model/AxisProgram.h"

#include "model/SerialChain.h"
#include "model/Units.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace hc::model {

std::string AxisLetters::problem() const
{
    constexpr std::string_view reserved = "GMFPNSTO";
    for (std::size_t i = 0; i < letters.size(); ++i) {
        const char c = letters[i];
        if (c < 'A' || c > 'Z')
            return std::string("axis letter '") + c + "' is not an upper-case letter";
        if (reserved.find(c) != std::string_view::npos)
            return std::string("axis letter '") + c + "' is a word the program uses itself (G M F P N S T O)";
        for (std::size_t j = 0; j < i; ++j)
            if (letters[j] == c)
                return std::string("axis letter '") + c + "' is given to two axes";
    }
    return {};
}

std::string captureCodeProblem(std::string_view code)
{
    const std::string shown(code.substr(0, 20));
    if (code.size() < 2 || code.size() > 6 || code[0] != 'M'
        || !std::all_of(code.begin() + 1, code.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return "the capture code must be one M word such as M100 (got '" + shown + "')";
    int number = 0;
    for (const char c : code.substr(1))
        number = 10 * number + (c - '0');
    if (number == 0 || number == 1 || number == 2 || number == 30)
        return "the capture code " + shown + " stops or ends the program; use the instrument's M code (e.g. M100)";
    return {};
}

AxisValues axisValues(const IkSolution& solution, std::optional<double> previousTheta4Deg)
{
    AxisValues a;
    a.head<3>() = solution.actuators;
    double theta4 = solution.joints[Theta4] * kDegPerRad;
    if (previousTheta4Deg) {
        // The nearest representative of θ4 (mod 360°) to the previous block: never a jump of
        // more than 180° in A.
        theta4 = *previousTheta4Deg + std::remainder(theta4 - *previousTheta4Deg, 360.0);
    }
    a[3] = theta4;
    a[4] = solution.joints[Theta5] * kDegPerRad;
    return a;
}

double blockSeconds(const AxisBlock& block, const AxisValues& from, const RapidRates& rates)
{
    switch (block.kind) {
    case AxisBlock::Kind::Feed:
        return block.inverseTimeFeed > 0 ? 60.0 / block.inverseTimeFeed : 0.0;
    case AxisBlock::Kind::Rapid: {
        const AxisValues d = (block.axes - from).cwiseAbs();
        const double actuator = d.head<3>().maxCoeff() / rates.actuatorMmPerMin;
        const double wrist = d.tail<2>().maxCoeff() / rates.wristDegPerMin;
        return 60.0 * std::max(actuator, wrist);
    }
    case AxisBlock::Kind::Dwell:
        return block.dwellSeconds;
    case AxisBlock::Kind::Code:
    case AxisBlock::Kind::Comment:
        return 0.0;
    }
    return 0.0;
}

std::expected<ToolPose, ModelError> toolPoseAtAxes(const Machine& machine, const AxisValues& axes,
                                                   const std::optional<Eigen::Vector3d>& seed,
                                                   Eigen::Vector3d* centralLeg)
{
    if (!axes.allFinite())
        return std::unexpected(ModelError{ModelError::Code::InvalidInput, "axis values are not finite numbers"});
    auto parallel = parallelForwardKinematics(machine, axes.head<3>(), seed);
    if (!parallel)
        return std::unexpected(parallel.error());
    if (centralLeg)
        *centralLeg = parallel->centralLeg;
    JointReadings readings;
    readings.head<3>() = parallel->centralLeg;
    readings[Theta4] = axes[3] * kRadPerDeg;
    readings[Theta5] = axes[4] * kRadPerDeg;
    return forwardKinematics(machine, readings);
}

std::vector<LimitViolation> axisLimitViolations(const MachineGeometry& geometry, const AxisValues& axes)
{
    JointReadings readings = JointReadings::Zero();
    readings[Theta4] = axes[3] * kRadPerDeg;
    readings[Theta5] = axes[4] * kRadPerDeg;
    return checkLimits(geometry, readings, axes.head<3>());
}

} // namespace hc::model
