#include "solver/ToolPathCompensation.h"

#include "model/Units.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

namespace hc::solver {

using model::AxisBlock;
using model::AxisValues;
using model::ToolPathItem;

namespace {

constexpr double kArcsecPerRad = 648000.0 / std::numbers::pi;
/// Nominal |θ5| below which a failing inverse kinematics is put down to the singularity (deg).
constexpr double kSingularThetaDeg = 0.5;
/// Blocks inserted into one input segment at most (a chunk's blocks are held until merged).
constexpr int kMaxInsertedPerSegment = 100000;
/// A failing block of deviation r tolerances is split into ceil(sqrt(r) * margin) parts at once.
constexpr double kPartsMargin = 1.05;
/// Parts of one split at most (a part that still fails is split again).
constexpr int kMaxPartsAtOnce = 256;
/// Segments shorter than this (mm: turns of the tool on the spot) predict nothing.
constexpr double kPredictionMinLengthMm = 1e-3;

/// Spherical interpolation between two fixed unit vectors, with the sine of their angle once.
struct Slerp {
    Eigen::Vector3d a, b;
    double omega = 0, sinOmega = 0;
    Slerp(const Eigen::Vector3d& from, const Eigen::Vector3d& to) : a(from), b(to)
    {
        omega = std::atan2(a.cross(b).norm(), a.dot(b));
        sinOmega = std::sin(omega);
    }
    Eigen::Vector3d operator()(double t) const
    {
        if (omega < 1e-9) // nearly equal: the chord is the arc to 1e-27
            return (a + t * (b - a)).normalized();
        return (std::sin((1 - t) * omega) / sinOmega) * a + (std::sin(t * omega) / sinOmega) * b;
    }
};

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// sin and cos of a small angle |y| ≤ 1e-3 by their series, exact to rounding (the next terms
/// are below 1e-22 relative).
void smallSinCos(double y, double& s, double& c)
{
    const double y2 = y * y;
    s = y * (1 - y2 / 6 * (1 - y2 / 20 * (1 - y2 / 42)));
    c = 1 - y2 / 2 * (1 - y2 / 12 * (1 - y2 / 30));
}

/// The block check's samples of one slerp: the axis at u = k/12 (k = 0 … 12), and the axis at a
/// parameter t near such a sample. The sines of k ω/12 come from one sine and cosine of ω/12 by
/// the angle-addition recurrence (rounding grows by an ulp a step, to ~1e-15 at k = 12), the
/// axis at t from the nearest sample by the addition theorem with the small angle (t − u) ω.
class SlerpSamples {
public:
    static constexpr int kSteps = 12;

    explicit SlerpSamples(const Slerp& slerp) : m_slerp(slerp)
    {
        if (slerp.omega < 1e-9)
            return; // the chord is used (Slerp::operator())
        double s1, c1;
        ::sincos(slerp.omega / kSteps, &s1, &c1);
        m_sin[0] = 0;
        m_cos[0] = 1;
        for (std::size_t k = 1; k <= kSteps; ++k) {
            m_sin[k] = m_sin[k - 1] * c1 + m_cos[k - 1] * s1;
            m_cos[k] = m_cos[k - 1] * c1 - m_sin[k - 1] * s1;
        }
        m_inverseSin = 1.0 / slerp.sinOmega;
    }

    /// The axis at u = k / 12.
    Eigen::Vector3d at(int k) const
    {
        if (m_slerp.omega < 1e-9)
            return m_slerp(k / static_cast<double>(kSteps));
        const auto i = static_cast<std::size_t>(k), j = static_cast<std::size_t>(kSteps - k);
        return (m_sin[j] * m_inverseSin) * m_slerp.a + (m_sin[i] * m_inverseSin) * m_slerp.b;
    }

    /// The axis at t, given the sample k / 12 near it.
    Eigen::Vector3d near(int k, double t) const
    {
        const double y = (t - k / static_cast<double>(kSteps)) * m_slerp.omega;
        if (m_slerp.omega < 1e-9 || std::abs(y) > 1e-3)
            return m_slerp(t);
        double sy, cy;
        smallSinCos(y, sy, cy);
        const auto i = static_cast<std::size_t>(k), j = static_cast<std::size_t>(kSteps - k);
        // sin((1 − t) ω) = sin((1 − u) ω − y), sin(t ω) = sin(u ω + y).
        const double wa = m_sin[j] * cy - m_cos[j] * sy;
        const double wb = m_sin[i] * cy + m_cos[i] * sy;
        return (wa * m_inverseSin) * m_slerp.a + (wb * m_inverseSin) * m_slerp.b;
    }

private:
    const Slerp& m_slerp;
    std::array<double, kSteps + 1> m_sin{}, m_cos{};
    double m_inverseSin = 0;
};

} // namespace

Eigen::Matrix3d WorkpieceFrame::rotation() const
{
    const Eigen::Vector3d r = rotationDeg * model::kRadPerDeg;
    return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY())
            * Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return Slerp(a, b)(t); }

std::string ToolPathCompensationOptions::validate() const
{
    if (!(toleranceUm >= 0.01 && toleranceUm <= 1e4))
        return "the tolerance must lie within 0.01 … 10000 µm";
    if (!(angleToleranceArcsec >= 0.01 && angleToleranceArcsec <= 36000))
        return "the angle tolerance must lie within 0.01 … 36000 arc seconds";
    if (threads < 1 || threads > 256)
        return "threads must lie within 1 … 256";
    if (!(defaultFeedMmPerMin > 0))
        return "the default feed must be positive";
    if (chunkItems < 1 || maxDepth < 1 || maxDepth > 40 || !(maxTheta4StepDeg > 0 && maxTheta4StepDeg < 180))
        return "invalid chunk size, bisection depth or θ4 step";
    if (!frame.origin.allFinite() || !frame.rotationDeg.allFinite())
        return "the work-piece frame must be finite";
    return {};
}

// Why two interior poses are enough. Both ends of a block are exact inverse-kinematics solutions
// (1e-9 mm on the model), so the deviation of the interpolated motion from the intended one,
// d(u) for u in [0, 1] along the block, vanishes at the ends: d(u) = u(1−u) g(u) with g smooth
// (the kinematics are analytic away from the singularity, which is refused). For a block of
// length h the quadratic part u(1−u) g is of order h², the variation of g along the block adds
// order h³ and its curvature order h⁴. The poses at u = 1/3 and 2/3 fix g to first order (a line
// through the two values), so the fitted deviation u(1−u)(g(1/3) + (g(2/3) − g(1/3))(3u − 1))
// is exact to order h³ and the remainder, of order h⁴, is smaller than the fitted part by the
// factor h / (the length over which the kinematics bend), which bisection makes small: halving
// a block divides the fitted part by 4 and the remainder by 16. The fit is evaluated at
// u = k/12, where its maximum lies within 1 % of the continuous one (a parabola's top is flat),
// and the distance to the intended segment and the axis angle are taken there.
// tests/solver/tst_toolpath checks the bound independently at 200 points of every block.
BlockDeviation blockDeviation(const model::Machine& machine, const AxisValues& from, const AxisValues& to,
                              const Eigen::Vector3d& centralLegFrom, const Eigen::Vector3d& centralLegTo, const IntendedPose& start,
                              const IntendedPose& end)
{
    BlockDeviation result;
    const Slerp slerpAxis(start.w, end.w);
    const SlerpSamples axis(slerpAxis);
    constexpr int samples[2] = {SlerpSamples::kSteps / 3, 2 * SlerpSamples::kSteps / 3};
    std::array<Eigen::Vector3d, 2> gq, gw;
    for (std::size_t k = 0; k < 2; ++k) {
        const double u = samples[k] / static_cast<double>(SlerpSamples::kSteps);
        const AxisValues axes = from + u * (to - from);
        const Eigen::Vector3d seed = centralLegFrom + u * (centralLegTo - centralLegFrom);
        const auto pose = model::toolPoseAtAxes(machine, axes, seed);
        if (!pose)
            return result;
        const double weight = 1.0 / (u * (1 - u));
        gq[k] = (pose->q - (start.q + u * (end.q - start.q))) * weight;
        gw[k] = (pose->w - axis.at(samples[k])) * weight;
    }
    const Eigen::Vector3d chord = end.q - start.q;
    const double chordLength2 = chord.squaredNorm();
    // The angle between unit vectors a, b is 2 asin(|a − b| / 2), increasing with |a − b|: the
    // largest |a − b| gives the largest angle with one inverse sine instead of one per point.
    double chordMax = 0, axisChordMax = 0;
    for (int k = 1; k < SlerpSamples::kSteps; ++k) {
        const double u = k / static_cast<double>(SlerpSamples::kSteps);
        const double p = u * (1 - u), slope = 3 * u - 1;
        const Eigen::Vector3d tip = start.q + u * chord + p * (gq[0] + slope * (gq[1] - gq[0]));
        const Eigen::Vector3d w = (axis.at(k) + p * (gw[0] + slope * (gw[1] - gw[0]))).normalized();
        // The nearest point of the intended segment, and the intended axis there.
        double t = u;
        if (chordLength2 > 1e-18)
            t = std::clamp((tip - start.q).dot(chord) / chordLength2, 0.0, 1.0);
        chordMax = std::max(chordMax, (tip - (start.q + t * chord)).norm());
        axisChordMax = std::max(axisChordMax, (w - axis.near(k, t)).norm());
    }
    result.chordUm = chordMax / model::kMmPerUm;
    result.angleArcsec = 2 * std::asin(std::min(axisChordMax / 2, 1.0)) * kArcsecPerRad;
    result.ok = true;
    return result;
}

// ---------------------------------------------------------------------------------------------

namespace {

/// A solved pose: its inverse kinematics and its axis values (θ4 unwrapped in the chunk's frame).
struct Solution {
    model::IkSolution ik;
    AxisValues axes;
};

/// A pose along an input segment at parameter s.
struct Node {
    double s = 0;
    IntendedPose pose;
    Solution solution;
};

std::string limitText(const model::LimitViolation& v)
{
    if (v.limit == "theta5")
        return fmt::format("θ5 = {:.4f}° is beyond the wrist limit ±{:g}°", v.value, v.max);
    return fmt::format("{} = {:.4f} mm is outside the stroke [{:g}, {:g}] mm", v.limit, v.value, v.min, v.max);
}

} // namespace

struct ToolPathCompensator::Chunk {
    std::optional<ToolPathItem> start; ///< the point before the first one here (frame A), already placed by the previous chunk
    std::vector<ToolPathItem> items;   ///< points in frame A (position = q, toolVector = w)
};

struct ToolPathCompensator::ChunkResult {
    std::vector<AxisBlock> blocks;
    std::optional<ToolPathError> error;
    std::optional<Solution> start; ///< the start's solution as computed here (nullopt: it failed)
    std::optional<Solution> last;  ///< the last point's solution
    double maxChordUm = 0;
    double maxAngleArcsec = 0;
    std::int64_t inserted = 0;
};

namespace {

/// One chunk of the path, independent of every other: the same input (and the same given
/// start) gives the same blocks bit for bit, whichever thread runs it.
class ChunkSolver {
public:
    ChunkSolver(const model::Machine& machine, const ToolPathCompensationOptions& options, ToolPathCompensator::ChunkResult& result)
        : m_machine(machine), m_options(options), m_result(result)
    {
    }

    void run(const ToolPathCompensator::Chunk& chunk, const Solution* givenStart)
    {
        std::optional<Node> previous;
        std::optional<Seed> beforePrevious; // the input point before `previous`, when in this chunk
        if (chunk.start) {
            Node start;
            start.s = 1;
            start.pose = {chunk.start->position, chunk.start->toolVector};
            if (givenStart) {
                start.solution = *givenStart;
            } else {
                auto solved = solve(start.pose, std::nullopt, chunk.start->line, chunk.start->line);
                if (!solved)
                    return; // the merge recomputes with the previous chunk's solution
                start.solution = *solved;
            }
            m_result.start = start.solution;
            previous = start;
        }
        for (const ToolPathItem& item : chunk.items) {
            if (item.kind != ToolPathItem::Kind::Point) {
                m_result.blocks.push_back(passThrough(item));
                continue;
            }
            Node end;
            end.s = 1;
            end.pose = {item.position, item.toolVector};
            const int fromLine = previous ? m_fromLine : item.line;
            auto solved = solve(end.pose, previous ? std::optional<Solution>(previous->solution) : std::nullopt, fromLine, item.line,
                                previous && beforePrevious ? extrapolatedCorrection(*beforePrevious, *previous, end.pose) : std::nullopt);
            if (!solved)
                return;
            end.solution = *solved;
            if (!previous) {
                // The first point: reached by a rapid from wherever the machine stands.
                AxisBlock block;
                block.kind = AxisBlock::Kind::Rapid;
                block.axes = end.solution.axes;
                m_result.blocks.push_back(block);
            } else if (!segment(*previous, end, item)) {
                return;
            }
            if (previous)
                beforePrevious = Seed{previous->pose.q, previous->solution.ik.correction};
            previous = end;
            m_fromLine = item.line;
            m_result.last = end.solution;
        }
    }

    int m_fromLine = 0; ///< line of the segment's start point

private:
    /// What an input point leaves for the extrapolated seed of the next but one.
    struct Seed {
        Eigen::Vector3d q;
        model::JointReadings correction;
    };

    /// The inverse kinematics' correction (compensated minus nominal joints) changes smoothly along
    /// the path: continued linearly from the two input points before `pose` (per mm of the tip's
    /// travel), it seeds the next input point a Newton step closer than the previous correction
    /// alone (that is off by the change over a whole segment). None where the two are not a
    /// usable base: the tip did not move, the next step is far longer, or the correction jumps
    /// (near the singularity the errors decide θ4).
    static std::optional<model::JointReadings> extrapolatedCorrection(const Seed& beforePrevious, const Node& previous,
                                                                      const IntendedPose& pose)
    {
        const double before = (previous.pose.q - beforePrevious.q).norm();
        const double ahead = (pose.q - previous.pose.q).norm();
        if (!(before > 1e-6) || ahead > 2 * before)
            return std::nullopt;
        const model::JointReadings change = previous.solution.ik.correction - beforePrevious.correction;
        if (!(change.cwiseAbs().maxCoeff() < 1e-3))
            return std::nullopt;
        return model::JointReadings(previous.solution.ik.correction + (ahead / before) * change);
    }

    static AxisBlock passThrough(const ToolPathItem& item)
    {
        AxisBlock block;
        block.line = item.line;
        block.text = item.text;
        switch (item.kind) {
        case ToolPathItem::Kind::Code:
            block.kind = AxisBlock::Kind::Code;
            break;
        case ToolPathItem::Kind::Dwell:
            block.kind = AxisBlock::Kind::Dwell;
            block.dwellSeconds = item.dwellSeconds;
            break;
        case ToolPathItem::Kind::Comment:
        case ToolPathItem::Kind::Point:
            block.kind = AxisBlock::Kind::Comment;
            break;
        }
        return block;
    }

    void fail(ToolPathError::Kind kind, int line, std::string message)
    {
        m_result.error = ToolPathError{kind, line, std::move(message)};
    }

    /// Compensated inverse kinematics of an intended pose on the positive branch, θ4 seeded with
    /// and unwrapped against the previous solution; limits checked (the interpolated motion
    /// between two solutions within the limits stays within them: the limits are a box in the
    /// axis words).
    std::optional<Solution> solve(const IntendedPose& pose, const std::optional<Solution>& previous, int fromLine, int line,
                                  const std::optional<model::JointReadings>& seedCorrection = std::nullopt)
    {
        model::IkOptions ik;
        ik.branch = model::Branch::Positive;
        ik.preferredTheta4 = previous ? previous->ik.joints[model::Theta4] : 0.0;
        if (seedCorrection)
            ik.seedCorrection = seedCorrection;
        else if (previous)
            ik.seedCorrection = previous->ik.correction; // the compensation changes slowly along the path
        auto solved = model::compensatedInverseKinematics(m_machine, pose.q, pose.w, ik);
        const std::string where = fromLine != line ? fmt::format("between lines {} and {}", fromLine, line) : fmt::format("line {}", line);
        if (!solved) {
            if (solved.error().code == model::ModelError::Code::NoConvergence) {
                // Within the errors' reach of sin θ5 = 0, θ4 turns as fast as the errors make it:
                // there the iteration may fail. That is the singularity, not a failure of the model.
                const auto nominal = model::nominalInverseKinematics(m_machine.geometry, pose.q, pose.w, ik);
                if (nominal && std::abs((*nominal)[model::Theta5]) * model::kDegPerRad < kSingularThetaDeg) {
                    fail(ToolPathError::Kind::Input, line,
                         fmt::format("{}: the tool axis passes through the singularity (sin θ5 ≈ 0, θ5 = {:.6f}°) where θ4 is not defined",
                                     where, (*nominal)[model::Theta5] * model::kDegPerRad));
                    return std::nullopt;
                }
            }
            const bool input = solved.error().code != model::ModelError::Code::NoConvergence;
            fail(input ? ToolPathError::Kind::Input : ToolPathError::Kind::Computation, line,
                 fmt::format("{}: the pose cannot be reached on the model: {}", where, solved.error().message));
            return std::nullopt;
        }
        if (!solved->violations.empty()) {
            fail(ToolPathError::Kind::Input, line,
                 fmt::format("{}: the tool path leaves the machine's limits at ({:.3f}, {:.3f}, {:.3f}) mm: {}", where, pose.q.x(), pose.q.y(),
                             pose.q.z(), limitText(solved->violations.front())));
            return std::nullopt;
        }
        Solution s;
        s.axes = model::axisValues(*solved, previous ? std::optional<double>(previous->axes[3]) : std::nullopt);
        s.ik = std::move(*solved);
        s.ik.violations.clear();
        return s;
    }

    /// The blocks from `a` to the input point `item` (`b`), subdivided where needed.
    bool segment(const Node& a, const Node& b, const ToolPathItem& item)
    {
        const Eigen::Vector3d dq = b.pose.q - a.pose.q;
        const double turn = angleBetween(a.pose.w, b.pose.w);
        if (dq.norm() < 1e-9 && turn < 1e-12)
            return true; // the same pose again: no motion
        if (turn > std::numbers::pi - 1e-6) {
            fail(ToolPathError::Kind::Input, item.line,
                 fmt::format("line {}: the tool vector reverses (turns by 180°) within one segment; its path is undefined", item.line));
            return false;
        }
        m_segmentStart = a.pose;
        m_segmentEnd = b.pose;
        m_segmentSlerp.emplace(a.pose.w, b.pose.w);
        m_item = &item;
        m_insertedInSegment = 0;
        Node from = a, to = b;
        from.s = 0;
        to.s = 1;
        // The previous segment predicts how many parts this one needs (the deviation scales with
        // the square of the length): when it needed more than one, the check of the whole segment,
        // which would fail, is skipped and the segment is split at once. Every part is checked.
        const double length = dq.norm();
        int parts = 1;
        if (m_predictedRatio > 1 && m_predictedLength > kPredictionMinLengthMm && length > kPredictionMinLengthMm)
            parts = partsFor(m_predictedRatio * (length / m_predictedLength) * (length / m_predictedLength));
        m_topRatio = 0;
        const bool ok = parts > 1 ? split(from, to, 0, parts, true) : refine(from, to, 0, true);
        m_predictedRatio = m_topRatio;
        m_predictedLength = length;
        return ok;
    }

    IntendedPose intendedAt(double s) const
    {
        return {m_segmentStart.q + s * (m_segmentEnd.q - m_segmentStart.q), (*m_segmentSlerp)(s)};
    }

    /// Parts into which a block whose deviation is `ratio` times the tolerance is split so that
    /// each part, at a deviation of ratio / parts², stays within it with a margin.
    static int partsFor(double ratio)
    {
        const double n = std::ceil(std::sqrt(ratio) * kPartsMargin);
        return n >= kMaxPartsAtOnce ? kMaxPartsAtOnce : std::max(2, static_cast<int>(n));
    }

    /// Block [a, b] checked; when it fails, split into parts predicted from its deviation (each
    /// checked in turn, and split further when it fails). `top`: a part of the segment's first split
    /// (its deviation, scaled to the whole segment, predicts the next segment).
    bool refine(const Node& a, const Node& b, int depth, bool top)
    {
        const BlockDeviation deviation =
            blockDeviation(m_machine, a.solution.axes, b.solution.axes, a.solution.ik.joints.head<3>(), b.solution.ik.joints.head<3>(),
                           a.pose, b.pose);
        const double theta4Step = std::abs(b.solution.axes[3] - a.solution.axes[3]);
        const double ratio = std::max(deviation.chordUm / m_options.toleranceUm, deviation.angleArcsec / m_options.angleToleranceArcsec);
        if (top && deviation.ok) {
            const double scale = 1.0 / (b.s - a.s);
            m_topRatio = std::max(m_topRatio, ratio * scale * scale);
        }
        if (deviation.ok && deviation.chordUm <= m_options.toleranceUm && deviation.angleArcsec <= m_options.angleToleranceArcsec
            && theta4Step <= m_options.maxTheta4StepDeg) {
            writeBlock(a, b);
            m_result.maxChordUm = std::max(m_result.maxChordUm, deviation.chordUm);
            m_result.maxAngleArcsec = std::max(m_result.maxAngleArcsec, deviation.angleArcsec);
            return true;
        }
        const int line = m_item->line;
        if (depth >= m_options.maxDepth) {
            if (theta4Step > m_options.maxTheta4StepDeg) {
                const double theta5 = std::min(std::abs(a.solution.axes[4]), std::abs(b.solution.axes[4]));
                fail(ToolPathError::Kind::Input, line,
                     fmt::format("between lines {} and {}: the tool axis passes through the singularity (sin θ5 ≈ 0, θ5 = {:.6f}°) "
                                 "where θ4 would jump by {:.1f}°",
                                 m_fromLine, line, theta5, theta4Step));
            } else {
                fail(ToolPathError::Kind::Computation, line,
                     fmt::format("between lines {} and {}: the model's motion cannot be kept within the tolerance by {} bisections "
                                 "(deviation {:.3g} µm, {:.3g} arcsec)",
                                 m_fromLine, line, m_options.maxDepth, deviation.chordUm, deviation.angleArcsec));
            }
            return false;
        }
        // Within the tolerance but for θ4's step, or not evaluable: bisect (a jump of θ4 through
        // the singularity does not shrink with the block, a deviation does).
        const bool predictable = deviation.ok && ratio > 1 && std::isfinite(ratio);
        int parts = predictable ? partsFor(ratio) : 2;
        // Never finer than maxDepth bisections of the segment allow.
        const int levelsLeft = m_options.maxDepth - depth;
        if (levelsLeft < 30)
            parts = std::min(parts, 1 << levelsLeft);
        return split(a, b, depth, parts, false);
    }

    /// [a, b] in `parts` equal parts (of the segment parameter), each refined.
    bool split(const Node& a, const Node& b, int depth, int parts, bool top)
    {
        int levels = 0;
        while ((1 << levels) < parts)
            ++levels;
        Node previous = a;
        for (int k = 1; k <= parts; ++k) {
            if (k == parts) {
                if (!refine(previous, b, depth + levels, top))
                    return false;
                break;
            }
            if (++m_insertedInSegment > kMaxInsertedPerSegment) {
                // Bounded memory: a chunk's blocks are held until merged.
                fail(ToolPathError::Kind::Computation, m_item->line,
                     fmt::format("between lines {} and {}: more than {} blocks would be needed for one segment of the path", m_fromLine,
                                 m_item->line, kMaxInsertedPerSegment));
                return false;
            }
            Node next;
            next.s = a.s + (b.s - a.s) * k / parts;
            next.pose = intendedAt(next.s);
            auto solved = solve(next.pose, previous.solution, m_fromLine, m_item->line);
            if (!solved)
                return false;
            next.solution = *solved;
            ++m_result.inserted;
            if (!refine(previous, next, depth + levels, top))
                return false;
            previous = std::move(next);
        }
        return true;
    }

    void writeBlock(const Node& a, const Node& b)
    {
        AxisBlock block;
        block.axes = b.solution.axes;
        if (m_item->rapid) {
            block.kind = AxisBlock::Kind::Rapid;
        } else {
            block.kind = AxisBlock::Kind::Feed;
            const double feed = m_item->feedMmPerMin > 0 ? m_item->feedMmPerMin : m_options.defaultFeedMmPerMin;
            // Inverse time: F = 1 / block minutes = feed / tool-tip length. A block that only turns
            // the tool takes its feed in degrees per minute, as controllers do for orientation moves.
            const double length = (b.pose.q - a.pose.q).norm();
            const double degrees = angleBetween(a.pose.w, b.pose.w) * model::kDegPerRad;
            block.inverseTimeFeed = feed / (length > 1e-6 ? length : std::max(degrees, 1e-9));
        }
        m_result.blocks.push_back(block);
    }

    const model::Machine& m_machine;
    const ToolPathCompensationOptions& m_options;
    ToolPathCompensator::ChunkResult& m_result;
    IntendedPose m_segmentStart, m_segmentEnd;
    std::optional<Slerp> m_segmentSlerp;
    const ToolPathItem* m_item = nullptr;
    int m_insertedInSegment = 0;
    double m_predictedRatio = 0;  ///< the previous segment's deviation as a whole (tolerances), estimated from its parts
    double m_predictedLength = 0; ///< and its length (mm)
    double m_topRatio = 0;        ///< the same for the segment being subdivided
};

ToolPathCompensator::ChunkResult solveChunk(const model::Machine& machine, const ToolPathCompensationOptions& options,
                                            const ToolPathCompensator::Chunk& chunk, const Solution* givenStart)
{
    ToolPathCompensator::ChunkResult result;
    ChunkSolver solver(machine, options, result);
    if (chunk.start)
        solver.m_fromLine = chunk.start->line;
    solver.run(chunk, givenStart);
    return result;
}

/// The same solution to within the inverse kinematics' convergence (a start solved from the
/// nominal seed and the previous chunk's end solved from its predecessor's correction differ by
/// rounding; a start on the singularity, where the previous θ4 decides, differs by far more).
bool sameSolution(const Solution& a, const Solution& b)
{
    constexpr double kSame = 1e-8; // rad, mm
    return (a.ik.joints - b.ik.joints).cwiseAbs().maxCoeff() <= kSame && (a.ik.actuators - b.ik.actuators).cwiseAbs().maxCoeff() <= kSame;
}

} // namespace

struct ToolPathCompensator::MergeState {
    ToolPathCompensationSummary summary;
    std::optional<Solution> last;        ///< the last point written, θ4 absolute
    std::optional<AxisValues> lastAxes;  ///< axes of the last motion block (for the run time)
    std::optional<ToolPathItem> lastPoint; ///< the last point added (frame A): the next chunk's start
};

ToolPathCompensator::ToolPathCompensator(model::Machine machine, ToolPathCompensationOptions options, BlockSink sink)
    : m_machine(std::move(machine)), m_options(std::move(options)), m_sink(std::move(sink)), m_current(std::make_unique<Chunk>()),
      m_state(std::make_unique<MergeState>())
{
    if (const std::string problem = m_options.validate(); !problem.empty())
        m_error = ToolPathError{ToolPathError::Kind::Input, 0, problem};
}

ToolPathCompensator::~ToolPathCompensator()
{
    for (auto& f : m_pending)
        if (f.valid() && f.wait_for(std::chrono::seconds(0)) != std::future_status::deferred)
            f.wait();
}

std::expected<void, ToolPathError> ToolPathCompensator::add(const ToolPathItem& input)
{
    if (m_error)
        return std::unexpected(*m_error);
    ToolPathItem item = input;
    ++m_state->summary.inputItems;
    if (item.kind == ToolPathItem::Kind::Point) {
        ++m_state->summary.inputPoints;
        if (!item.position.allFinite() || !item.toolVector.allFinite() || !(item.toolVector.norm() > 1e-12)) {
            m_error = ToolPathError{ToolPathError::Kind::Input, item.line, fmt::format("line {}: no finite position and tool vector", item.line)};
            return std::unexpected(*m_error);
        }
        item.position = m_options.frame.toFrameA(input.position);
        item.toolVector = m_options.frame.approach(input.toolVector);
    }
    m_current->items.push_back(std::move(item));
    if (static_cast<int>(m_current->items.size()) >= m_options.chunkItems)
        return submitChunk();
    return {};
}

std::expected<void, ToolPathError> ToolPathCompensator::submitChunk()
{
    auto chunk = std::move(m_current);
    m_current = std::make_unique<Chunk>();
    chunk->start = m_state->lastPoint;
    for (auto it = chunk->items.rbegin(); it != chunk->items.rend(); ++it)
        if (it->kind == ToolPathItem::Kind::Point) {
            m_state->lastPoint = *it;
            break;
        }
    const Chunk* raw = chunk.get();
    const auto policy = m_options.threads > 1 ? std::launch::async : std::launch::deferred;
    m_pending.push_back(std::async(policy, [this, raw] { return solveChunk(m_machine, m_options, *raw, nullptr); }));
    m_pendingChunks.push_back(std::move(chunk));
    // Bounded memory: at most two chunks per thread in flight.
    while (static_cast<int>(m_pending.size()) > (m_options.threads > 1 ? 2 * m_options.threads : 0))
        if (auto merged = mergeOldest(); !merged)
            return merged;
    return {};
}

std::expected<void, ToolPathError> ToolPathCompensator::mergeOldest()
{
    ChunkResult result = m_pending.front().get();
    m_pending.pop_front();
    const std::unique_ptr<Chunk> chunk = std::move(m_pendingChunks.front());
    m_pendingChunks.pop_front();
    MergeState& state = *m_state;
    double offset = 0;
    if (chunk->start && state.last) {
        if (result.start && sameSolution(*result.start, *state.last)) {
            // The worker started where the previous chunk ended: only θ4's turns may differ.
            offset = 360.0 * std::round((state.last->axes[3] - result.start->axes[3]) / 360.0);
        } else {
            // Its start differs from the previous chunk's end (a start on the singularity, where the
            // previous θ4 decides): solve the chunk again from that end. The same on any thread count.
            result = solveChunk(m_machine, m_options, *chunk, &*state.last);
        }
    }
    if (result.error) {
        m_error = result.error;
        return std::unexpected(*m_error);
    }
    for (AxisBlock& block : result.blocks) {
        const bool motion = block.kind == AxisBlock::Kind::Rapid || block.kind == AxisBlock::Kind::Feed;
        if (motion) {
            block.axes[3] += offset;
            if (state.lastAxes)
                state.summary.runSeconds += model::blockSeconds(block, *state.lastAxes, m_options.rapidRates);
            state.lastAxes = block.axes;
            ++state.summary.motionBlocks;
        } else {
            state.summary.runSeconds += model::blockSeconds(block, block.axes, m_options.rapidRates);
        }
        if (auto written = m_sink(block); !written) {
            m_error = ToolPathError{ToolPathError::Kind::Output, 0, written.error()};
            return std::unexpected(*m_error);
        }
        ++state.summary.outputBlocks;
    }
    if (result.last) {
        result.last->axes[3] += offset;
        state.last = result.last;
    }
    state.summary.insertedBlocks += result.inserted;
    state.summary.maxChordDeviationUm = std::max(state.summary.maxChordDeviationUm, result.maxChordUm);
    state.summary.maxAngleDeviationArcsec = std::max(state.summary.maxAngleDeviationArcsec, result.maxAngleArcsec);
    return {};
}

std::expected<ToolPathCompensationSummary, ToolPathError> ToolPathCompensator::finish()
{
    if (m_error)
        return std::unexpected(*m_error);
    if (!m_current->items.empty())
        if (auto submitted = submitChunk(); !submitted)
            return std::unexpected(submitted.error());
    while (!m_pending.empty())
        if (auto merged = mergeOldest(); !merged)
            return std::unexpected(merged.error());
    if (m_state->summary.inputPoints == 0) {
        m_error = ToolPathError{ToolPathError::Kind::Input, 0, "the tool path has no points"};
        return std::unexpected(*m_error);
    }
    return m_state->summary;
}

std::expected<ToolPathCompensationSummary, ToolPathError> compensateToolPath(const model::Machine& machine,
                                                                             const std::vector<ToolPathItem>& items,
                                                                             const ToolPathCompensationOptions& options,
                                                                             const ToolPathCompensator::BlockSink& sink)
{
    ToolPathCompensator compensator(machine, options, sink);
    for (const ToolPathItem& item : items)
        if (auto added = compensator.add(item); !added)
            return std::unexpected(added.error());
    return compensator.finish();
}

} // namespace hc::solver
