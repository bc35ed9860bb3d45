#pragma once

#include "model/CircularTrace.h"

#include <QImage>
#include <QString>

#include <cmath>
#include <numbers>

namespace hc::uitest {

/// A ball-bar trace with a centre offset (ox, oy) µm, a two-lobe form error and a little
/// reversal between the directions, so that every figure is non-trivial.
inline model::CircularTrace trace(double ox, double oy, double lobeUm, int perDirection = 360)
{
    model::CircularTrace t;
    t.centre = Eigen::Vector3d(0, 0, 1550);
    t.radius = 150;
    t.feed = 1000;
    for (auto dir : {model::Direction::Ccw, model::Direction::Cw})
        for (int k = 0; k < perDirection; ++k) {
            const double angle = 360.0 * k / perDirection;
            const double a = angle * std::numbers::pi / 180.0;
            const double dev = ox * std::cos(a) + oy * std::sin(a) + lobeUm * std::cos(2 * a) + (dir == model::Direction::Cw ? 0.4 : -0.4);
            t.samples.push_back({angle, dev, dir});
        }
    return t;
}

/// The error text of an expected, or nothing (QVERIFY2 evaluates its message eagerly).
template <class Expected>
QString errorOf(const Expected& e)
{
    if (e)
        return {};
    return e.error();
}

/// Pixels of `image` within `tolerance` of `colour` in every channel.
inline int countColour(const QImage& image, const QColor& colour, int tolerance = 40)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) < tolerance && std::abs(c.green() - colour.green()) < tolerance &&
                std::abs(c.blue() - colour.blue()) < tolerance)
                ++n;
        }
    return n;
}

} // namespace hc::uitest
