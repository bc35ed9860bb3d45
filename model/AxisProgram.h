#pragma once

// The five commanded axes of an axis program (machine-io §1): the actuator readings d1, d2, d3
// (mm) and the wrist θ4, θ5 (deg; θ4 unwrapped). The controller interpolates these linearly
// between blocks; these functions give the tool pose a machine reaches at any such axis values,
// and turn an inverse-kinematics solution into the axis values to command.

#include "model/Kinematics.h"

#include <Eigen/Core>

#include <array>
#include <expected>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::model {

/// d1, d2, d3 (mm), θ4, θ5 (deg) in program units.
using AxisValues = Eigen::Matrix<double, 5, 1>;

/// The address letters of the five axes (machine profile fields; defaults of machine-io §1).
struct AxisLetters {
    std::array<char, 5> letters{'U', 'V', 'W', 'A', 'B'}; ///< d1, d2, d3, θ4, θ5

    /// Empty when usable: five distinct upper-case letters other than the words a program
    /// uses for itself (G M F P N S T O); otherwise why not.
    std::string problem() const;
};

/// Empty when `code` can be the capture code of a measurement program (an M word such as M100 that
/// makes the instrument record a pose); otherwise why not (not an M word, or one that stops or
/// ends the program: M00 M01 M02 M30).
std::string captureCodeProblem(std::string_view code);

/// One block of an axis program, as written and as read back.
struct AxisBlock {
    enum class Kind {
        Rapid,   ///< G00 to `axes`
        Feed,    ///< G01 to `axes` at inverse-time feed `inverseTimeFeed` (1/min, G93)
        Dwell,   ///< G04 P`dwellSeconds`
        Code,    ///< a block of M, S or T words (`text`, e.g. "M100" or "M00" or "S12000 M03")
        Comment, ///< a comment line (`text` without the parentheses)
    };
    Kind kind = Kind::Feed;
    AxisValues axes = AxisValues::Zero();
    double inverseTimeFeed = 0;
    double dwellSeconds = 0;
    std::string text;    ///< Code: the words; Comment: the comment
    std::string comment; ///< optional trailing comment of a motion or code block, e.g. "pose 3"
    int line = 0;        ///< 1-based line in the file it was read from (0 when not read)
};

/// How fast the controller moves each axis in a rapid (G00): every axis at most at its rate,
/// all arriving together (the slowest sets the time).
struct RapidRates {
    double actuatorMmPerMin = 10000.0;
    double wristDegPerMin = 7200.0;
};

/// Seconds a block takes, coming from the axis values `from`: G01 60 / F (inverse time), G00 the
/// slowest axis at its rapid rate, G04 its dwell; comments and M/S/T blocks take no time.
double blockSeconds(const AxisBlock& block, const AxisValues& from, const RapidRates& rates = {});

/// Axis values of a solution: d1..d3 from the actuator readings, θ4 unwrapped to lie within
/// 180° of `previousTheta4Deg` (when given), θ5 in degrees.
AxisValues axisValues(const IkSolution& solution, std::optional<double> previousTheta4Deg = std::nullopt);

/// Where the machine puts the tool at commanded axis values: parallel forward kinematics of
/// the actuator readings (seeded with the central-leg readings θ1, θ2, t3 of a nearby pose when
/// given, which makes interpolation along a path fast and keeps the branch), then the serial
/// chain. `centralLeg`, when given, receives the central-leg readings found.
std::expected<ToolPose, ModelError> toolPoseAtAxes(const Machine& machine, const AxisValues& axes,
                                                   const std::optional<Eigen::Vector3d>& seed = std::nullopt,
                                                   Eigen::Vector3d* centralLeg = nullptr);

/// The strokes and the wrist limit at axis values (the actuator strokes and |θ5| ≤ limit):
/// linear interpolation between two blocks stays inside whenever both ends are.
std::vector<LimitViolation> axisLimitViolations(const MachineGeometry& geometry, const AxisValues& axes);

} // namespace hc::model
