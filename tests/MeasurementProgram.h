#pragma once

// A plain measurement program for the tests and benchmarks of the recordings (machine-io §2
// shape, deliberately simple; `hybridcal program` is the real one): the plan's poses by nominal
// inverse kinematics, θ4 unwrapped, transits along the sphere in short feed blocks so that the
// bar stays within range, `M00` before pose 1, then per pose `G04 P<dwell>` and `M100 (pose k)`.

#include "model/AxisProgram.h"
#include "model/Kinematics.h"
#include "solver/Planning.h"
#include "storage/AxisProgramFile.h"

#include <Eigen/Geometry>

#include <QString>

#include <algorithm>
#include <cmath>
#include <expected>
#include <string>
#include <vector>

namespace hc::test {

struct ProgramOptions {
    solver::PlanOptions plan;
    double dwellSeconds = 2.0;
    std::vector<std::pair<int, double>> dwellOverrides; ///< pose (1-based) → its dwell
    double feedMmPerMin = 1000.0;
    double stepMm = 5.0;             ///< transit blocks at most this long on the sphere
    std::vector<int> order;          ///< poses (1-based) in visiting order, repeats allowed; empty: plan order
};

struct WrittenProgram {
    std::vector<solver::TargetPose> poses; ///< the plan, pose k at k − 1
    std::vector<model::AxisValues> axes;   ///< commanded axes of each pose
    qint64 blocks = 0;
};

inline Eigen::Vector3d slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double u)
{
    const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    if (angle < 1e-12)
        return a.normalized();
    return (std::sin((1 - u) * angle) * a.normalized() + std::sin(u * angle) * b.normalized()) / std::sin(angle);
}

inline std::expected<WrittenProgram, QString> writeMeasurementProgram(const QString& path, const ProgramOptions& o)
{
    const model::Machine nominal;
    auto plan = solver::planMeasurements(nominal.geometry, o.plan);
    if (!plan)
        return std::unexpected(QString::fromStdString(plan.error().message));
    WrittenProgram written;
    written.poses = plan->poses;
    std::vector<int> order = o.order;
    if (order.empty())
        for (int k = 1; k <= static_cast<int>(plan->poses.size()); ++k)
            order.push_back(k);

    storage::AxisProgramWriter writer(path);
    const auto opened = writer.open({"measurement",
                                     {{"centre_mm", std::to_string(o.plan.centre.x()) + "," + std::to_string(o.plan.centre.y()) + "," +
                                                        std::to_string(o.plan.centre.z())},
                                      {"bar_mm", std::to_string(o.plan.radius)}}});
    if (!opened)
        return std::unexpected(opened.error().toString());
    std::optional<double> theta4;
    auto solve = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& w) -> std::expected<model::AxisValues, QString> {
        model::IkOptions ik;
        if (theta4)
            ik.preferredTheta4 = *theta4 * M_PI / 180.0;
        const auto s = model::compensatedInverseKinematics(nominal, q, w, ik);
        if (!s)
            return std::unexpected(QString::fromStdString(s.error().message));
        const model::AxisValues a = model::axisValues(*s, theta4);
        theta4 = a[3];
        return a;
    };
    std::vector<model::AxisValues> poseAxes(plan->poses.size());
    auto put = [&](const model::AxisBlock& b) -> std::expected<void, QString> {
        if (auto w = writer.write(b); !w)
            return std::unexpected(w.error().toString());
        return {};
    };
    std::optional<solver::TargetPose> at;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const solver::TargetPose& target = plan->poses[static_cast<std::size_t>(order[i] - 1)];
        if (!at) {
            const auto a = solve(target.q, target.w);
            if (!a)
                return std::unexpected(a.error());
            model::AxisBlock rapid;
            rapid.kind = model::AxisBlock::Kind::Rapid;
            rapid.axes = *a;
            if (auto r = put(rapid); !r)
                return std::unexpected(r.error());
            model::AxisBlock stop;
            stop.kind = model::AxisBlock::Kind::Code;
            stop.text = "M00";
            stop.comment = "attach the ball-bar";
            if (auto r = put(stop); !r)
                return std::unexpected(r.error());
            poseAxes[static_cast<std::size_t>(order[i] - 1)] = *a;
        } else {
            const Eigen::Vector3d c = o.plan.centre;
            const Eigen::Vector3d from = at->q - c, to = target.q - c;
            const double arc = o.plan.radius * std::acos(std::clamp(from.normalized().dot(to.normalized()), -1.0, 1.0));
            const double turn = std::acos(std::clamp(at->w.dot(target.w), -1.0, 1.0)) * 180.0 / M_PI;
            const int n = std::max({1, static_cast<int>(std::ceil(arc / o.stepMm)), static_cast<int>(std::ceil(turn / 2.0))});
            Eigen::Vector3d previous = at->q;
            for (int s = 1; s <= n; ++s) {
                const double u = static_cast<double>(s) / n;
                const Eigen::Vector3d q = c + o.plan.radius * slerp(from, to, u);
                const Eigen::Vector3d w = slerp(at->w, target.w, u).normalized();
                const auto a = solve(q, w);
                if (!a)
                    return std::unexpected(a.error());
                model::AxisBlock feed;
                feed.kind = model::AxisBlock::Kind::Feed;
                feed.axes = *a;
                const double minutes = std::max((q - previous).norm() / o.feedMmPerMin, 0.1 / 60.0);
                feed.inverseTimeFeed = 1.0 / minutes;
                previous = q;
                if (auto r = put(feed); !r)
                    return std::unexpected(r.error());
                if (s == n)
                    poseAxes[static_cast<std::size_t>(order[i] - 1)] = *a;
            }
        }
        model::AxisBlock dwell;
        dwell.kind = model::AxisBlock::Kind::Dwell;
        dwell.dwellSeconds = o.dwellSeconds;
        for (const auto& [pose, seconds] : o.dwellOverrides)
            if (pose == order[i])
                dwell.dwellSeconds = seconds;
        model::AxisBlock capture;
        capture.kind = model::AxisBlock::Kind::Code;
        capture.text = "M100";
        capture.comment = "pose " + std::to_string(order[i]);
        if (auto r = put(dwell); !r)
            return std::unexpected(r.error());
        if (auto r = put(capture); !r)
            return std::unexpected(r.error());
        at = target;
    }
    if (auto c = writer.commit(); !c)
        return std::unexpected(c.error().toString());
    written.axes = poseAxes;
    written.blocks = writer.blocksWritten();
    return written;
}

} // namespace hc::test
