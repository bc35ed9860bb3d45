#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hc::model {

enum class TestPlane { XY, YZ, ZX };
enum class Direction { Ccw, Cw };

/// A circular-test trace as a ball-bar records it (conventions §4): the radial deviation from the
/// nominal radius at each angle of the test plane, per direction.
struct CircularTrace {
    struct Sample {
        double angleDeg = 0;     ///< angle in the test plane, from its first axis
        double deviationUm = 0;  ///< measured radius − nominal radius
        Direction direction = Direction::Ccw;
    };
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1550); ///< instrument centre ball (mm)
    double radius = 150.0;                                ///< nominal radius (mm)
    TestPlane plane = TestPlane::XY;
    std::optional<double> feed;                           ///< mm/min
    std::vector<Sample> samples;
    std::vector<std::pair<std::string, std::string>> notes;
};

inline const char* planeName(TestPlane p) { return p == TestPlane::XY ? "XY" : p == TestPlane::YZ ? "YZ" : "ZX"; }
inline const char* directionName(Direction d) { return d == Direction::Ccw ? "ccw" : "cw"; }

} // namespace hc::model
