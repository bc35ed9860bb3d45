#pragma once

// One item of a tool path as the readers of machine-io §4 yield it and the compensation consumes
// it: a point (tool tip and tool vector in the work-piece frame, with its feed or as a rapid), or
// something passed through unchanged in place (M/S/T words, a dwell, a comment).

#include <Eigen/Core>

#include <string>

namespace hc::model {

struct ToolPathItem {
    enum class Kind {
        Point,   ///< move to `position` with tool vector `toolVector`
        Code,    ///< M, S, T words (`text`, e.g. "M03 S12000"), copied as a block of their own
        Dwell,   ///< G04 P`dwellSeconds`
        Comment, ///< `text`, copied as a comment
    };
    Kind kind = Kind::Point;
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< tool tip (mm, work-piece frame)
    Eigen::Vector3d toolVector = Eigen::Vector3d::UnitZ(); ///< CAM's (i, j, k): tip towards spindle, not zero
    double feedMmPerMin = 0; ///< programmed tool-tip feed of the motion to this point; 0: none given
    bool rapid = false;      ///< G00 / APT RAPID: a rapid to this point
    double dwellSeconds = 0;
    std::string text;
    int line = 0;            ///< 1-based line of the input it came from
};

} // namespace hc::model
