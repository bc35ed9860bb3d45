#include "solver/MeasurementProgram.h"

#include "model/SerialChain.h"
#include "model/Units.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>

namespace hc::solver {

namespace {

/// A great-circle interpolation between unit vectors: u(s) = cos(sΩ) u0 + sin(sΩ) v, with v the
/// unit direction of u1 perpendicular to u0. Opposite vectors have no unique great circle: it
/// then runs through `via` (its part perpendicular to u0).
struct GreatCircle {
    Eigen::Vector3d u0, v;
    double omega = 0; ///< rad

    GreatCircle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& via) : u0(a.normalized())
    {
        const Eigen::Vector3d u1 = b.normalized();
        omega = std::atan2(u0.cross(u1).norm(), u0.dot(u1));
        Eigen::Vector3d perpendicular = u1 - u0.dot(u1) * u0;
        if (perpendicular.norm() < 1e-9) {
            perpendicular = via - u0.dot(via) * u0;
            if (perpendicular.norm() < 1e-9)
                perpendicular = u0.unitOrthogonal();
        }
        v = perpendicular.normalized();
    }
    Eigen::Vector3d at(double s) const { return std::cos(s * omega) * u0 + std::sin(s * omega) * v; }
};

double theta4Step(double a, double b) { return std::abs(std::remainder(b - a, 360.0)); }

/// One commanded point: axis values and the central-leg readings (seed of the parallel FK).
struct AxisPoint {
    model::AxisValues axes;
    model::JointReadings readings;
};

std::optional<model::LimitViolation> firstViolation(const model::MachineGeometry& g, const model::AxisValues& axes)
{
    const auto v = model::axisLimitViolations(g, axes);
    if (v.empty())
        return std::nullopt;
    return v.front();
}

} // namespace

std::string ProgramOptions::validate() const
{
    if (!(dwellSeconds >= 0 && dwellSeconds <= 3600))
        return fmt::format("the dwell must be in [0, 3600] s (got {:g})", dwellSeconds);
    if (!(rangeMm > 0 && rangeMm <= 10))
        return fmt::format("the ball-bar range margin must be in (0, 10] mm (got {:g})", rangeMm);
    if (!(feedMmPerMin > 0 && feedMmPerMin <= 1e5))
        return fmt::format("the feed must be in (0, 100000] mm/min (got {:g})", feedMmPerMin);
    if (std::string why = model::captureCodeProblem(captureCode); !why.empty())
        return why;
    if (!(rapid.actuatorMmPerMin > 0 && rapid.wristDegPerMin > 0))
        return "the rapid rates must be positive";
    if (checkPoints < 1 || checkPoints > 1000)
        return fmt::format("check points per segment must be in [1, 1000] (got {})", checkPoints);
    return {};
}

double axisTravel(const model::MachineGeometry& g, const model::AxisValues& a, const model::AxisValues& b)
{
    const double lever = g.L2 * model::kRadPerDeg; // mm of tip arc per degree of wrist
    return (b.head<3>() - a.head<3>()).cwiseAbs().sum() + lever * (theta4Step(a[3], b[3]) + std::abs(b[4] - a[4]));
}

std::vector<int> shortTravelOrder(const std::vector<model::AxisValues>& axes, const model::MachineGeometry& g)
{
    const int n = static_cast<int>(axes.size());
    if (n <= 2) {
        std::vector<int> order(static_cast<std::size_t>(n));
        std::iota(order.begin(), order.end(), 0);
        return order;
    }
    Eigen::MatrixXd d(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j)
            d(i, j) = d(j, i) = axisTravel(g, axes[static_cast<std::size_t>(i)], axes[static_cast<std::size_t>(j)]);
    const auto length = [&](const std::vector<int>& p) {
        double l = 0;
        for (std::size_t k = 1; k < p.size(); ++k)
            l += d(p[k - 1], p[k]);
        return l;
    };
    // Nearest neighbour from up to 16 starts spread over the plan; the shortest is improved.
    std::vector<int> best;
    double bestLength = 0;
    const int starts = std::min(n, 16);
    for (int s = 0; s < starts; ++s) {
        std::vector<int> path{s * n / starts};
        std::vector<bool> used(static_cast<std::size_t>(n), false);
        used[static_cast<std::size_t>(path.front())] = true;
        for (int k = 1; k < n; ++k) {
            int next = -1;
            for (int j = 0; j < n; ++j)
                if (!used[static_cast<std::size_t>(j)] && (next < 0 || d(path.back(), j) < d(path.back(), next)))
                    next = j;
            used[static_cast<std::size_t>(next)] = true;
            path.push_back(next);
        }
        const double l = length(path);
        if (best.empty() || l < bestLength) {
            best = path;
            bestLength = l;
        }
    }
    // 2-opt on the open path: reverse p[i..j] while that shortens it (the ends are free).
    std::vector<int>& p = best;
    for (int pass = 0; pass < 200; ++pass) {
        bool improved = false;
        for (int i = 0; i + 1 < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                double delta = 0;
                if (i > 0)
                    delta += d(p[static_cast<std::size_t>(i - 1)], p[static_cast<std::size_t>(j)])
                             - d(p[static_cast<std::size_t>(i - 1)], p[static_cast<std::size_t>(i)]);
                if (j + 1 < n)
                    delta += d(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j + 1)])
                             - d(p[static_cast<std::size_t>(j)], p[static_cast<std::size_t>(j + 1)]);
                if (delta < -1e-9) {
                    std::reverse(p.begin() + i, p.begin() + j + 1);
                    improved = true;
                }
            }
        if (!improved)
            break;
    }
    return p;
}

std::expected<MeasurementProgram, SolverError> buildMeasurementProgram(const model::MachineGeometry& g, const MeasurementPlan& plan,
                                                                       const Eigen::Vector3d& centre, double bar,
                                                                       const ProgramOptions& o)
{
    using model::AxisBlock;
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    if (plan.poses.empty() || plan.poses.size() != plan.readings.size())
        return std::unexpected(SolverError{"the plan has no poses"});
    if (!centre.allFinite() || !(bar > 0))
        return std::unexpected(SolverError{"the ball-bar centre and length must be finite, the length positive"});
    const model::Machine nominal{g, {}};
    const double tolerance = 0.99 * o.rangeMm; // headroom between the checked points and for the words' six decimals

    // Nominal IK of an intended pose, θ4 unwrapped next to `previousTheta4Deg`.
    const auto solve = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& w,
                           std::optional<double> previousTheta4Deg) -> std::expected<AxisPoint, std::string> {
        model::IkOptions ik;
        if (previousTheta4Deg)
            ik.preferredTheta4 = *previousTheta4Deg * model::kRadPerDeg;
        const auto r = model::nominalInverseKinematics(g, q, w, ik);
        if (!r)
            return std::unexpected(r.error().message);
        model::IkSolution s;
        s.joints = *r;
        s.actuators = model::actuatorReadings(nominal, *r);
        AxisPoint p;
        p.axes = model::axisValues(s, previousTheta4Deg);
        p.readings = *r;
        p.readings[model::Theta4] = p.axes[3] * model::kRadPerDeg;
        return p;
    };

    // Checked poses and their order.
    const int n = static_cast<int>(plan.poses.size());
    if (!plan.barLengths.empty() && plan.barLengths.size() != plan.poses.size())
        return std::unexpected(SolverError{"the plan's bar lengths do not match its poses"});
    const auto barOf = [&](int k) { return plan.barLengths.empty() ? bar : plan.barLengths[static_cast<std::size_t>(k)]; };
    std::vector<model::AxisValues> planAxes;
    for (int k = 0; k < n; ++k) {
        const TargetPose& t = plan.poses[static_cast<std::size_t>(k)];
        if (!(barOf(k) > 0))
            return std::unexpected(SolverError{fmt::format("plan pose {}: the bar length must be positive", k + 1)});
        if (std::abs((t.q - centre).norm() - barOf(k)) > o.rangeMm)
            return std::unexpected(SolverError{fmt::format("plan pose {} is {:.3f} mm from the centre, not on the {:g} mm sphere",
                                                           k + 1, (t.q - centre).norm(), barOf(k))});
        const auto p = solve(t.q, t.w, std::nullopt);
        if (!p)
            return std::unexpected(SolverError{fmt::format("plan pose {}: {}", k + 1, p.error())});
        if (const auto v = firstViolation(g, p->axes))
            return std::unexpected(SolverError{fmt::format("plan pose {} is outside the machine's limits: {} = {:.3f}, allowed [{:g}, {:g}]",
                                                           k + 1, v->limit, v->value, v->min, v->max)});
        planAxes.push_back(p->axes);
    }
    MeasurementProgram program;
    // The poses bar by bar (shortest first), each group in a short-travel order of its own.
    std::vector<double> bars;
    for (int k = 0; k < n; ++k)
        bars.push_back(barOf(k));
    std::sort(bars.begin(), bars.end());
    bars.erase(std::unique(bars.begin(), bars.end()), bars.end());
    std::vector<int> order;
    for (const double groupBar : bars) {
        std::vector<int> members;
        std::vector<model::AxisValues> axes;
        for (int k = 0; k < n; ++k)
            if (barOf(k) == groupBar) {
                members.push_back(k);
                axes.push_back(planAxes[static_cast<std::size_t>(k)]);
            }
        const std::vector<int> local = shortTravelOrder(axes, g);
        const int m = static_cast<int>(members.size());
        // The plain nearest-neighbour order from the group's first pose, for comparison.
        std::vector<bool> used(static_cast<std::size_t>(m), false);
        int at = 0;
        used[0] = true;
        for (int k = 1; k < m; ++k) {
            int next = -1;
            for (int j = 0; j < m; ++j)
                if (!used[static_cast<std::size_t>(j)]
                    && (next < 0 || axisTravel(g, axes[static_cast<std::size_t>(at)], axes[static_cast<std::size_t>(j)])
                                        < axisTravel(g, axes[static_cast<std::size_t>(at)], axes[static_cast<std::size_t>(next)])))
                    next = j;
            program.nearestNeighbourMetric += axisTravel(g, axes[static_cast<std::size_t>(at)], axes[static_cast<std::size_t>(next)]);
            used[static_cast<std::size_t>(next)] = true;
            at = next;
        }
        for (std::size_t k = 1; k < local.size(); ++k)
            program.travelMetric += axisTravel(g, axes[static_cast<std::size_t>(local[k - 1])], axes[static_cast<std::size_t>(local[k])]);
        for (const int j : local)
            order.push_back(members[static_cast<std::size_t>(j)]);
    }

    const auto addPose = [&](int k, const AxisPoint& at, const TargetPose& t, int planIndex) {
        ProgramPose pose;
        pose.planIndex = planIndex;
        pose.pose = t;
        pose.readings = at.readings;
        pose.axes = at.axes;
        pose.barMm = barOf(planIndex);
        program.poses.push_back(pose);
        AxisBlock dwell;
        dwell.kind = AxisBlock::Kind::Dwell;
        dwell.dwellSeconds = o.dwellSeconds;
        program.blocks.push_back(dwell);
        AxisBlock capture;
        capture.kind = AxisBlock::Kind::Code;
        capture.text = o.captureCode;
        capture.comment = fmt::format("pose {}", k);
        program.blocks.push_back(capture);
        program.runSeconds += o.dwellSeconds;
    };

    // Pose 1: a rapid (nothing attached yet), the operator stop, dwell, capture.
    const TargetPose& first = plan.poses[static_cast<std::size_t>(order.front())];
    auto current = solve(first.q, first.w, std::nullopt);
    if (!current)
        return std::unexpected(SolverError{current.error()});
    {
        AxisBlock rapid;
        rapid.kind = AxisBlock::Kind::Rapid;
        rapid.axes = current->axes;
        rapid.comment = "pose 1, before the ball-bar is attached";
        program.blocks.push_back(rapid);
        AxisBlock stop;
        stop.kind = AxisBlock::Kind::Code;
        stop.text = "M00";
        stop.comment = bars.size() > 1 ? fmt::format("attach the {:.12g} mm bar", barOf(order.front())) : std::string("attach the ball-bar");
        program.blocks.push_back(stop);
        ++program.operatorStops;
        ++program.motionBlocks;
    }
    addPose(1, *current, first, order.front());

    const Eigen::Vector3d up(0, 0, 1);
    // One transit along the sphere from `a` (commanded at `start`) to `b`, appending its blocks;
    // the error says where it fails and whether on the limits (then another route may do).
    struct TransitFailure {
        std::string message;
        bool limits = false;
    };
    const auto transit = [&](const TargetPose& a, const TargetPose& b, const AxisPoint& start, const std::string& label,
                             AxisPoint& end, double bar) -> std::expected<void, TransitFailure> {
        const GreatCircle tip(a.q - centre, b.q - centre, up);
        const GreatCircle axis(a.w, b.w, up);
        const auto intended = [&](double s) { return std::pair{Eigen::Vector3d(centre + bar * tip.at(s)), axis.at(s)}; };
        const auto where = [&](double s) { return fmt::format("{} ({:.1f} % of the way)", label, 100.0 * s); };
        double s0 = 0;
        AxisPoint p0 = start;
        std::vector<double> pending{1.0};
        int segments = 0;
        while (!pending.empty()) {
            const double s1 = pending.back();
            const auto [q1, w1] = intended(s1);
            const auto p1 = solve(q1, w1, p0.axes[3]);
            if (!p1)
                return std::unexpected(TransitFailure{fmt::format("{}: {}", where(s1), p1.error()), true});
            if (const auto v = firstViolation(g, p1->axes))
                return std::unexpected(TransitFailure{fmt::format("the ball-bar transit leaves the machine's limits {}: {} = {:.3f}, "
                                                                  "allowed [{:g}, {:g}]",
                                                                  where(s1), v->limit, v->value, v->min, v->max),
                                                      true});
            // Linear interpolation of the axis words, checked at interior points.
            double worst = 0;
            bool reached = true;
            for (int j = 1; j <= o.checkPoints; ++j) {
                const double t = static_cast<double>(j) / (o.checkPoints + 1);
                const model::AxisValues x = p0.axes + t * (p1->axes - p0.axes);
                const auto tool = model::toolPoseAtAxes(nominal, x, Eigen::Vector3d(p0.readings.head<3>()));
                if (!tool) {
                    reached = false;
                    break;
                }
                worst = std::max(worst, std::abs((tool->q - centre).norm() - bar));
            }
            if (!reached || worst > tolerance) {
                if (s1 - s0 < 1e-7)
                    return std::unexpected(
                        TransitFailure{fmt::format("the ball-bar cannot be kept within ±{:g} mm {}", o.rangeMm, where(s1)), false});
                pending.push_back(0.5 * (s0 + s1));
                continue;
            }
            pending.pop_back();
            AxisBlock feed;
            feed.kind = AxisBlock::Kind::Feed;
            feed.axes = p1->axes;
            const double pathMm = bar * tip.omega * (s1 - s0);
            AxisBlock asRapid;
            asRapid.kind = AxisBlock::Kind::Rapid;
            asRapid.axes = p1->axes;
            // The tool-tip path at the programmed feed, but never faster than the axes' rates.
            const double seconds = std::max({60.0 * pathMm / o.feedMmPerMin, model::blockSeconds(asRapid, p0.axes, o.rapid), 1e-3});
            feed.inverseTimeFeed = 60.0 / seconds;
            program.blocks.push_back(feed);
            program.pathMm += pathMm;
            program.runSeconds += seconds;
            program.maxRangeDeviationMm = std::max(program.maxRangeDeviationMm, worst);
            ++program.motionBlocks;
            ++segments;
            s0 = s1;
            p0 = *p1;
        }
        program.insertedBlocks += segments - 1;
        end = p0;
        return {};
    };

    // Where a direct transit would leave the limits, the tool goes over the top of the sphere
    // (tip straight above the centre, tool vertical: the middle of the workspace).
    for (int k = 1; k < n; ++k) {
        const TargetPose& a = plan.poses[static_cast<std::size_t>(order[static_cast<std::size_t>(k - 1)])];
        const int toIndex = order[static_cast<std::size_t>(k)];
        const TargetPose& b = plan.poses[static_cast<std::size_t>(toIndex)];
        const double fromBar = barOf(order[static_cast<std::size_t>(k - 1)]), toBar = barOf(toIndex);
        if (fromBar != toBar) {
            // A bar change: off with the bar, a rapid to the next pose (nothing attached), the new bar on.
            AxisBlock remove;
            remove.kind = AxisBlock::Kind::Code;
            remove.text = "M00";
            remove.comment = fmt::format("remove the {:.12g} mm bar", fromBar);
            program.blocks.push_back(remove);
            const auto next = solve(b.q, b.w, current->axes[3]);
            if (!next)
                return std::unexpected(SolverError{fmt::format("pose {}: {}", k + 1, next.error())});
            AxisBlock rapid;
            rapid.kind = AxisBlock::Kind::Rapid;
            rapid.axes = next->axes;
            rapid.comment = fmt::format("pose {}, before the {:.12g} mm bar is attached", k + 1, toBar);
            program.blocks.push_back(rapid);
            ++program.motionBlocks;
            // The rapid is part of the run and of the travel: its time at the axes' rates, and the
            // tip's path under linear interpolation of the axis words (sampled; the tip leaves the
            // sphere, nothing being attached).
            const double rapidSeconds = model::blockSeconds(rapid, current->axes, o.rapid);
            double rapidPathMm = 0;
            {
                constexpr int kSamples = 64;
                Eigen::Vector3d previous = a.q;
                Eigen::Vector3d seed = current->readings.head<3>();
                for (int j = 1; j <= kSamples; ++j) {
                    const double t = static_cast<double>(j) / kSamples;
                    Eigen::Vector3d tipAt = b.q;
                    if (j < kSamples) {
                        Eigen::Vector3d leg;
                        const auto tool = model::toolPoseAtAxes(nominal, current->axes + t * (next->axes - current->axes), seed, &leg);
                        if (!tool)
                            continue; // a sample the model cannot place: the chord to the next one instead
                        tipAt = tool->q;
                        seed = leg;
                    }
                    rapidPathMm += (tipAt - previous).norm();
                    previous = tipAt;
                }
            }
            program.runSeconds += rapidSeconds;
            program.pathMm += rapidPathMm;
            program.barChangeSeconds += rapidSeconds;
            program.barChangePathMm += rapidPathMm;
            ++program.barChanges;
            program.operatorStops += 2;
            AxisBlock change;
            change.kind = AxisBlock::Kind::Code;
            change.text = "M00";
            change.comment = fmt::format("change to the {:.12g} mm bar", toBar);
            program.blocks.push_back(change);
            current = *next;
            addPose(k + 1, *current, b, toIndex);
            continue;
        }
        const double bar = toBar;
        TargetPose top;
        top.q = centre + bar * up;
        top.w = up;
        const std::string label = fmt::format("on the transit from pose {} to pose {}", k, k + 1);
        // Undo a failed attempt completely before another route (the transit only appends
        // blocks and adds to the totals).
        struct Mark {
            std::size_t blocks;
            double pathMm, runSeconds, maxRangeDeviationMm;
            int motionBlocks, insertedBlocks;
        };
        const Mark mark{program.blocks.size(), program.pathMm, program.runSeconds, program.maxRangeDeviationMm,
                        program.motionBlocks, program.insertedBlocks};
        const auto undo = [&program, &mark] {
            program.blocks.resize(mark.blocks);
            program.pathMm = mark.pathMm;
            program.runSeconds = mark.runSeconds;
            program.maxRangeDeviationMm = mark.maxRangeDeviationMm;
            program.motionBlocks = mark.motionBlocks;
            program.insertedBlocks = mark.insertedBlocks;
        };
        AxisPoint end;
        auto direct = transit(a, b, *current, label, end, bar);
        if (!direct && direct.error().limits) {
            undo();
            AxisPoint middle;
            auto first = transit(a, top, *current, label + " over the top", middle, bar);
            auto second = first ? transit(top, b, middle, label + " over the top", end, bar) : first;
            if (!second) {
                undo();
                return std::unexpected(SolverError{direct.error().message + "; over the top of the sphere: " + second.error().message});
            }
            ++program.detours;
            direct = second;
        }
        if (!direct)
            return std::unexpected(SolverError{direct.error().message});
        current = end;
        addPose(k + 1, *current, b, toIndex);
    }
    return program;
}

} // namespace hc::solver
