#pragma once

// Tool paths for the tests and the benchmark of `compensate`, in the work-piece frame = frame A
// (the machine's working region around (0, 0, 1550); the tool tilted as a five-axis CAM path
// would tilt it). The tool vector is the CAM's: tip towards spindle, −w.

#include "model/ToolPath.h"

#include <Eigen/Core>

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cmath>
#include <vector>

namespace hc::test {

inline constexpr double kPathPi = 3.14159265358979323846;

/// Approach vector tilted by `tiltDeg` from frame A's z towards azimuth `azimuthDeg`; the CAM tool vector is its opposite.
inline Eigen::Vector3d camToolVector(double tiltDeg, double azimuthDeg)
{
    const double t = tiltDeg * kPathPi / 180, a = azimuthDeg * kPathPi / 180;
    return -Eigen::Vector3d(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
}

inline model::ToolPathItem pathPoint(const Eigen::Vector3d& q, const Eigen::Vector3d& toolVector, double feed, int line)
{
    model::ToolPathItem item;
    item.position = q;
    item.toolVector = toolVector;
    item.feedMmPerMin = feed;
    item.line = line;
    return item;
}

/// A helix about (0, 0, zMid): radius `radius`, `turns` turns rising 40 mm, the tool tilted
/// outwards by 5° … 25° (changing along the path).
inline std::vector<model::ToolPathItem> helixPath(int points, double radius = 60, double turns = 2, double zMid = 1550,
                                                  double feed = 2000)
{
    std::vector<model::ToolPathItem> path;
    for (int k = 0; k < points; ++k) {
        const double s = static_cast<double>(k) / (points - 1);
        const double phi = 2 * kPathPi * turns * s;
        const Eigen::Vector3d q(radius * std::cos(phi), radius * std::sin(phi), zMid - 20 + 40 * s);
        const double tilt = 15 + 10 * std::sin(3 * phi);
        path.push_back(pathPoint(q, camToolVector(tilt, phi * 180 / kPathPi), feed, k + 2));
    }
    return path;
}

/// A long path of closely spaced points: the helix of radius 60 mm with `spacing` mm between
/// neighbouring points.
inline std::vector<model::ToolPathItem> denseHelixPath(int points, double spacing = 0.1)
{
    return helixPath(points, 60, points * spacing / (2 * kPathPi * 60));
}

/// `items` as a hybridcal tool-path CSV with the feed column (positions to 1e-9 mm, tool vectors
/// to 1e-12).
inline QByteArray toolPathCsv(const std::vector<model::ToolPathItem>& items)
{
    QByteArray t = "# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n";
    for (const auto& p : items)
        t += QByteArray::number(p.position.x(), 'f', 9) + ',' + QByteArray::number(p.position.y(), 'f', 9) + ','
             + QByteArray::number(p.position.z(), 'f', 9) + ',' + QByteArray::number(p.toolVector.x(), 'f', 12) + ','
             + QByteArray::number(p.toolVector.y(), 'f', 12) + ',' + QByteArray::number(p.toolVector.z(), 'f', 12) + ','
             + QByteArray::number(p.feedMmPerMin) + '\n';
    return t;
}

/// toolPathCsv(items) written to `path`; returns `path`.
inline QString writeToolPathCsv(const QString& path, const std::vector<model::ToolPathItem>& items)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(toolPathCsv(items)) < 0)
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

/// A spiral on a cone frustum (radius 80 → 40 mm over 50 mm height), the tool along the
/// frustum's generatrix (tilt atan(40/50)/2 outwards), azimuth following the tip: five axes move.
inline std::vector<model::ToolPathItem> coneFrustumPath(int points, double feed = 1500)
{
    std::vector<model::ToolPathItem> path;
    const double tilt = 0.5 * std::atan2(40.0, 50.0) * 180 / kPathPi;
    for (int k = 0; k < points; ++k) {
        const double s = static_cast<double>(k) / (points - 1);
        const double phi = 2 * kPathPi * 3 * s;
        const double r = 80 - 40 * s;
        const Eigen::Vector3d q(r * std::cos(phi), r * std::sin(phi), 1545 + 50 * s);
        path.push_back(pathPoint(q, camToolVector(tilt, phi * 180 / kPathPi + 180), feed, k + 2));
    }
    return path;
}

/// A circle with the tool tilted 15° towards the tip's azimuth, two turns: θ4 passes ±180° (twice).
inline std::vector<model::ToolPathItem> theta4CrossingPath(int points, double feed = 2000)
{
    std::vector<model::ToolPathItem> path;
    for (int k = 0; k < points; ++k) {
        const double s = static_cast<double>(k) / (points - 1);
        const double phi = 4 * kPathPi * s + 0.3;
        const Eigen::Vector3d q(50 * std::cos(phi), 50 * std::sin(phi), 1550);
        path.push_back(pathPoint(q, camToolVector(15, phi * 180 / kPathPi), feed, k + 2));
    }
    return path;
}

/// A straight line along x with the tool tilted from `fromDeg` to `toDeg` away from the central
/// leg's direction (the singularity sin θ5 = 0 is the tool along the leg: w ∥ q when the wrist
/// centre q − L2 w lies on the leg through the origin), always in the plane of the leg and y; a
/// negative tilt lies on the other side: through 0 the path passes the singularity.
inline std::vector<model::ToolPathItem> tiltSweepPath(int points, double fromDeg, double toDeg, double xFrom = -40, double xTo = 40,
                                                     double feed = 2000)
{
    std::vector<model::ToolPathItem> path;
    for (int k = 0; k < points; ++k) {
        const double s = static_cast<double>(k) / (points - 1);
        const Eigen::Vector3d q(xFrom + (xTo - xFrom) * s, 10, 1550);
        const Eigen::Vector3d leg = q.normalized();
        const Eigen::Vector3d side = (Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(leg) * leg).normalized();
        const double t = (fromDeg + (toDeg - fromDeg) * s) * kPathPi / 180;
        path.push_back(pathPoint(q, -(std::cos(t) * leg + std::sin(t) * side), feed, k + 2));
    }
    return path;
}

/// A vertical line from z 1550 up to 2600 mm, vertical tool: it leaves the actuator strokes.
inline std::vector<model::ToolPathItem> strokeLeavingPath(double feed = 2000)
{
    std::vector<model::ToolPathItem> path;
    for (int k = 0; k <= 105; ++k)
        path.push_back(pathPoint(Eigen::Vector3d(20, 0, 1550 + 10.0 * k), Eigen::Vector3d(0, 0, -1), feed, k + 2));
    return path;
}

} // namespace hc::test
