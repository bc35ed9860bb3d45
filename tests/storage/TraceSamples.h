#pragma once

#include "model/CircularTrace.h"

#include <cmath>
#include <numbers>

namespace hc::test {

/// A synthetic ball-bar trace: `perDirection` samples per direction over 360°, an elliptic
/// deviation of a few µm with a centre offset, so the figures are not trivial.
inline model::CircularTrace syntheticTrace(int perDirection)
{
    model::CircularTrace t;
    t.centre = Eigen::Vector3d(0, 0, 1550);
    t.radius = 150;
    t.plane = model::TestPlane::XY;
    t.feed = 1000;
    t.notes.emplace_back("operator", "test");
    t.samples.reserve(static_cast<std::size_t>(2 * perDirection));
    for (int d = 0; d < 2; ++d)
        for (int k = 0; k < perDirection; ++k) {
            const double angle = 360.0 * k / perDirection;
            const double a = angle * std::numbers::pi / 180.0;
            model::CircularTrace::Sample s;
            s.angleDeg = angle;
            s.deviationUm = 3.0 * std::cos(2 * a) + 1.5 * std::sin(a) + (d == 0 ? 0.25 : -0.25) + 0.01 * std::sin(37 * a);
            s.direction = d == 0 ? model::Direction::Ccw : model::Direction::Cw;
            t.samples.push_back(s);
        }
    return t;
}

} // namespace hc::test
