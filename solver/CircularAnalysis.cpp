#include "solver/CircularAnalysis.h"

#include "model/Units.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

namespace hc::solver {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMinimumSamplesPerDirection = 8;
constexpr double kMinimumSpanDeg = 180.0;
// Angles closer than this are the same angle (a trace that closes at 0° and 360°).
constexpr double kSameAngleDeg = 1e-9;

bool allFinite(std::span<const Eigen::Vector2d> points)
{
    return std::ranges::all_of(points, [](const Eigen::Vector2d& p) { return p.allFinite(); });
}

/// max − min of ‖p_k − c‖: the circular deviation of the points about c.
double radialSpread(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre)
{
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const Eigen::Vector2d& p : points) {
        const double r = (p - centre).norm();
        lo = std::min(lo, r);
        hi = std::max(hi, r);
    }
    return points.empty() ? 0.0 : hi - lo;
}

double sumSquaredResiduals(std::span<const Eigen::Vector2d> q, const Eigen::Vector3d& x)
{
    double s = 0;
    for (const Eigen::Vector2d& p : q) {
        const double e = (p - x.head<2>()).norm() - x[2];
        s += e * e;
    }
    return s;
}

// ---------------------------------------------------------------------------------------
// Minimum zone. About a centre c the radii are r_k(c + δ) = r_k − u_k·δ + O(|δ|²/r_k), with
// u_k = (p_k − c)/r_k, so the zone about c + δ is, to that order, the LP
//     min a − b  s.t.  b ≤ ρ_k − u_k·δ ≤ a   for every k                               (P)
// (ρ_k: r_k shifted and scaled, see minimumZone). It is solved through its dual, which has only
// four equality rows:
//     min Σ μ_k ρ_k − Σ λ_k ρ_k  s.t.  Σ λ_k u_k − Σ μ_k u_k = 0, Σ λ = 1, Σ μ = 1, λ, μ ≥ 0,
// by a revised simplex with a 4×4 basis (refactorised every pivot, Bland's rule); δ, a and b are
// the simplex multipliers. Only a handful of the n points matter at the optimum (two outer and
// two inner ones, generically), so (P) is solved by constraint generation: solve it exactly on a
// small working set, check every point against the solution (O(n)), add the violated ones and
// solve again. A solution of the restricted problem that satisfies every constraint solves the
// whole problem. The outer iteration re-linearises about the new centre (sequential LP); at a
// centre where (P) offers no improvement, the KKT conditions of the true minimax problem hold:
// the convex hulls of the outer and of the inner radial directions intersect.

struct LinearisedZone {
    Eigen::Vector2d step = Eigen::Vector2d::Zero(); ///< δ, in the units of ρ
    double upper = 0;                               ///< a
    double lower = 0;                               ///< b
    std::array<int, 4> basis{};                     ///< working-set indices of the basic columns (λ: k, μ: m + k)
    bool solved = false;
};

/// Solves (P) on the working set `u`, `rho` (m points) exactly.
LinearisedZone solveLinearisedZone(const std::vector<Eigen::Vector2d>& u, const std::vector<double>& rho)
{
    const int n = static_cast<int>(u.size());
    const int columns = 2 * n;
    auto column = [&](int j) {
        const int k = j < n ? j : j - n;
        const double sign = j < n ? 1.0 : -1.0;
        return Eigen::Vector4d(sign * u[k].x(), sign * u[k].y(), j < n ? 1.0 : 0.0, j < n ? 0.0 : 1.0);
    };
    auto cost = [&](int j) { return j < n ? -rho[j] : rho[j - n]; };

    // Feasible (degenerate) start λ_0 = μ_0 = 1, completed by two λ columns whose directions
    // are not collinear with u_0 so that the basis is regular.
    int j1 = -1, j2 = -1;
    double best = 0;
    for (int k = 1; k < n; ++k) {
        const double d = (u[k] - u[0]).squaredNorm();
        if (d > best) { best = d; j1 = k; }
    }
    if (j1 < 0)
        return {};
    best = 0;
    const Eigen::Vector2d e1 = u[j1] - u[0];
    for (int k = 1; k < n; ++k) {
        const Eigen::Vector2d e2 = u[k] - u[0];
        const double area = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
        if (area > best) { best = area; j2 = k; }
    }
    if (j2 < 0 || best < 1e-10)
        return {};
    std::array<int, 4> basis{0, n, j1, j2};

    const Eigen::Vector4d b(0, 0, 1, 1);
    constexpr double kReducedCostTolerance = 1e-12;
    constexpr double kPivotTolerance = 1e-9;
    const int maxPivots = 50 * columns + 100;
    for (int pivot = 0; pivot < maxPivots; ++pivot) {
        Eigen::Matrix4d B;
        Eigen::Vector4d cB;
        for (int i = 0; i < 4; ++i) {
            B.col(i) = column(basis[i]);
            cB[i] = cost(basis[i]);
        }
        const Eigen::FullPivLU<Eigen::Matrix4d> lu(B);
        if (!lu.isInvertible())
            return {};
        const Eigen::Vector4d xB = lu.solve(b);
        const Eigen::Vector4d y = lu.transpose().solve(cB);

        // Bland's rule (lowest index enters, lowest index leaves) cannot cycle, and the
        // symmetric traces this sees are highly degenerate.
        int entering = -1;
        for (int j = 0; j < columns && entering < 0; ++j) {
            if (std::ranges::find(basis, j) != basis.end())
                continue;
            if (cost(j) - column(j).dot(y) < -kReducedCostTolerance)
                entering = j;
        }
        if (entering < 0) {
            // Reduced costs ≥ 0 are the primal constraints: λ_k: ρ_k − δ·u_k ≤ −y₂ = a,
            // μ_k: ρ_k − δ·u_k ≥ y₃ = b, with δ = −(y₀, y₁).
            LinearisedZone zone;
            zone.step = Eigen::Vector2d(-y[0], -y[1]);
            zone.upper = -y[2];
            zone.lower = y[3];
            zone.basis = basis;
            zone.solved = true;
            return zone;
        }

        const Eigen::Vector4d w = lu.solve(column(entering));
        int leaving = -1;
        double ratio = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i) {
            if (w[i] <= kPivotTolerance)
                continue;
            const double t = std::max(xB[i], 0.0) / w[i];
            if (t < ratio - 1e-15 || (t <= ratio + 1e-15 && leaving >= 0 && basis[i] < basis[leaving])) {
                ratio = t;
                leaving = i;
            }
        }
        if (leaving < 0)
            return {}; // unbounded: impossible for this dual, so numerical trouble
        basis[leaving] = entering;
    }
    return {};
}

/// The linearised zone (P) over all points by constraint generation. `sector` assigns every
/// point to one of `sectors` angular sectors; `working` holds the indices to start from and
/// returns the points of the final basis (a warm start for the next linearisation).
LinearisedZone solveZoneOverAll(const std::vector<Eigen::Vector2d>& u, const std::vector<double>& rho,
                          const std::vector<int>& sector, int sectors, std::vector<std::size_t>& working)
{
    const std::size_t n = u.size();
    // Seeds: the outermost and innermost point of every sector, so that the working set spans
    // the arc the trace covers from the first solve on.
    std::vector<std::size_t> outer(static_cast<std::size_t>(sectors), n), inner(static_cast<std::size_t>(sectors), n);
    for (std::size_t k = 0; k < n; ++k) {
        const auto s = static_cast<std::size_t>(sector[k]);
        if (outer[s] == n || rho[k] > rho[outer[s]])
            outer[s] = k;
        if (inner[s] == n || rho[k] < rho[inner[s]])
            inner[s] = k;
    }
    std::vector<char> inSet(n, 0);
    std::vector<std::size_t> set;
    auto add = [&](std::size_t k) {
        if (k < n && !inSet[k]) {
            inSet[k] = 1;
            set.push_back(k);
        }
    };
    for (const std::size_t k : working)
        add(k);
    for (int s = 0; s < sectors; ++s) {
        add(outer[static_cast<std::size_t>(s)]);
        add(inner[static_cast<std::size_t>(s)]);
    }

    // As the simplex's own reduced-cost tolerance, in units of the current spread.
    constexpr double kFeasibilityTolerance = 1e-12;
    std::vector<Eigen::Vector2d> uSet;
    std::vector<double> rhoSet;
    for (std::size_t round = 0; round <= n; ++round) {
        uSet.clear();
        rhoSet.clear();
        for (const std::size_t k : set) {
            uSet.push_back(u[k]);
            rhoSet.push_back(rho[k]);
        }
        const LinearisedZone lp = solveLinearisedZone(uSet, rhoSet);
        if (!lp.solved)
            return {};

        // The most violated point of every sector, above and below the zone.
        std::ranges::fill(outer, n);
        std::ranges::fill(inner, n);
        std::vector<double> above(static_cast<std::size_t>(sectors), kFeasibilityTolerance);
        std::vector<double> below(static_cast<std::size_t>(sectors), kFeasibilityTolerance);
        bool violated = false;
        for (std::size_t k = 0; k < n; ++k) {
            if (inSet[k])
                continue;
            const double v = rho[k] - u[k].dot(lp.step);
            const auto s = static_cast<std::size_t>(sector[k]);
            if (v - lp.upper > above[s]) {
                above[s] = v - lp.upper;
                outer[s] = k;
                violated = true;
            }
            if (lp.lower - v > below[s]) {
                below[s] = lp.lower - v;
                inner[s] = k;
                violated = true;
            }
        }
        if (!violated) {
            working.clear();
            const int m = static_cast<int>(set.size());
            for (const int j : lp.basis)
                working.push_back(set[static_cast<std::size_t>(j < m ? j : j - m)]);
            return lp;
        }
        for (int s = 0; s < sectors; ++s) {
            add(outer[static_cast<std::size_t>(s)]);
            add(inner[static_cast<std::size_t>(s)]);
        }
    }
    return {};
}

// ---------------------------------------------------------------------------------------
// Angular profile of one direction: the radial deviation as a piecewise-linear function of the
// angle over the arc the samples cover (the circle minus its largest gap between samples).

struct AngularProfile {
    double startDeg = 0;
    double spanDeg = 0;
    std::vector<double> offsetsDeg; ///< from startDeg, ascending, within [0, spanDeg]
    std::vector<double> values;

    static AngularProfile build(std::vector<std::pair<double, double>> samples)
    {
        AngularProfile profile;
        for (auto& [angle, value] : samples) {
            angle = std::fmod(angle, 360.0);
            if (angle < 0)
                angle += 360.0;
        }
        std::ranges::sort(samples);
        // Merge repeated angles (0° and 360°, a second pass) into their mean.
        std::vector<double> angles, values;
        for (std::size_t i = 0; i < samples.size();) {
            std::size_t j = i;
            double sum = 0;
            while (j < samples.size() && samples[j].first - samples[i].first <= kSameAngleDeg)
                sum += samples[j++].second;
            angles.push_back(samples[i].first);
            values.push_back(sum / static_cast<double>(j - i));
            i = j;
        }
        if (angles.size() > 1 && angles.front() + 360.0 - angles.back() <= kSameAngleDeg) {
            values.front() = 0.5 * (values.front() + values.back());
            angles.pop_back();
            values.pop_back();
        }
        const std::size_t m = angles.size();
        if (m == 0)
            return profile;

        std::size_t gapAfter = m - 1; // the wrap-around gap
        double largestGap = angles.front() + 360.0 - angles.back();
        for (std::size_t i = 0; i + 1 < m; ++i) {
            if (angles[i + 1] - angles[i] > largestGap) {
                largestGap = angles[i + 1] - angles[i];
                gapAfter = i;
            }
        }
        const std::size_t first = (gapAfter + 1) % m;
        profile.startDeg = angles[first];
        profile.spanDeg = m == 1 ? 0.0 : 360.0 - largestGap;
        for (std::size_t i = 0; i < m; ++i) {
            const std::size_t k = (first + i) % m;
            double offset = angles[k] - profile.startDeg;
            if (offset < 0)
                offset += 360.0;
            profile.offsetsDeg.push_back(offset);
            profile.values.push_back(values[k]);
        }
        return profile;
    }

    /// Linear interpolation at angleDeg; nothing outside the covered arc.
    std::optional<double> valueAt(double angleDeg) const
    {
        if (offsetsDeg.empty())
            return std::nullopt;
        double t = std::fmod(angleDeg - startDeg, 360.0);
        if (t < 0)
            t += 360.0;
        if (t > spanDeg + kSameAngleDeg) {
            if (t < 360.0 - kSameAngleDeg)
                return std::nullopt;
            t = 0; // just below the start, by rounding
        }
        t = std::min(t, spanDeg);
        const auto upper = std::ranges::upper_bound(offsetsDeg, t);
        if (upper == offsetsDeg.begin())
            return values.front();
        if (upper == offsetsDeg.end())
            return values.back();
        const auto i = static_cast<std::size_t>(upper - offsetsDeg.begin());
        const double w = (t - offsetsDeg[i - 1]) / (offsetsDeg[i] - offsetsDeg[i - 1]);
        return (1 - w) * values[i - 1] + w * values[i];
    }

    std::vector<double> anglesDeg() const
    {
        std::vector<double> a;
        a.reserve(offsetsDeg.size());
        for (double o : offsetsDeg)
            a.push_back(startDeg + o);
        return a;
    }
};

AngularProfile directionProfile(const model::CircularTrace& trace, model::Direction direction)
{
    std::vector<std::pair<double, double>> samples;
    for (const auto& s : trace.samples)
        if (s.direction == direction)
            samples.emplace_back(s.angleDeg, s.deviationUm);
    return AngularProfile::build(std::move(samples));
}

/// Largest |F_cw − F_ccw| over the arc both cover. Both profiles are piecewise linear, so their
/// difference peaks at one of the sample angles: the union of both grids is the common grid.
double hysteresis(const AngularProfile& ccw, const AngularProfile& cw)
{
    double h = 0;
    for (const AngularProfile* grid : {&ccw, &cw}) {
        for (double angle : grid->anglesDeg()) {
            const auto a = ccw.valueAt(angle);
            const auto b = cw.valueAt(angle);
            if (a && b)
                h = std::max(h, std::abs(*b - *a));
        }
    }
    return h;
}

} // namespace

std::expected<CircleFit, SolverError> fitCircle(std::span<const Eigen::Vector2d> points)
{
    const auto n = static_cast<Eigen::Index>(points.size());
    if (n < 3)
        return std::unexpected(SolverError{"a circle fit needs at least 3 points, got " + std::to_string(n)});
    if (!allFinite(points))
        return std::unexpected(SolverError{"a circle fit was given a point that is not a finite number"});

    // Work about the centroid and in units of the point spread: the radius is then ≈ 1 and the
    // µm-sized deviations of a 150 mm circle keep their digits.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : points)
        mean += p;
    mean /= static_cast<double>(n);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& p : points)
        scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(scatter);
    const double largest = spread.eigenvalues()[1];
    // Collinear points (or all in one place) have no circle; a ratio this small is rounding.
    if (!(largest > 0) || spread.eigenvalues()[0] <= 1e-24 * largest)
        return std::unexpected(SolverError{"the points of a circle fit are collinear or coincide"});
    const double scale = std::sqrt(scatter.trace() / static_cast<double>(n));

    std::vector<Eigen::Vector2d> q;
    q.reserve(points.size());
    for (const Eigen::Vector2d& p : points)
        q.emplace_back((p - mean) / scale);

    // Algebraic (Kåsa) fit: x² + y² = 2 a x + 2 b y + c, linear in (a, b, c). Biased on partial
    // arcs with noise, but close enough to start the geometric iteration.
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd rhs(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const Eigen::Vector2d& p = q[static_cast<std::size_t>(k)];
        A.row(k) << 2 * p.x(), 2 * p.y(), 1.0;
        rhs[k] = p.squaredNorm();
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() < 3)
        return std::unexpected(SolverError{"the points of a circle fit are collinear or coincide"});
    const Eigen::Vector3d abc = qr.solve(rhs);
    const double r2 = abc[2] + abc.head<2>().squaredNorm();
    if (!(r2 > 0) || !std::isfinite(r2))
        return std::unexpected(SolverError{"the points of a circle fit do not determine a circle"});

    // Geometric fit by Levenberg–Marquardt: residual e_k = ‖q_k − c‖ − r. The damping only
    // matters far from the solution; near it the steps are Gauss–Newton steps.
    Eigen::Vector3d x(abc[0], abc[1], std::sqrt(r2));
    double cost = sumSquaredResiduals(q, x);
    double lambda = 1e-6;
    CircleFit fit;
    constexpr int kMaxIterations = 200;
    for (int iteration = 1; iteration <= kMaxIterations; ++iteration) {
        fit.iterations = iteration;
        Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
        Eigen::Vector3d Jte = Eigen::Vector3d::Zero();
        for (const Eigen::Vector2d& p : q) {
            const Eigen::Vector2d d = p - x.head<2>();
            const double dist = d.norm();
            // A point on the centre has no radial direction; it still pulls on the radius.
            const Eigen::Vector2d unit = dist > 0 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::Zero();
            const Eigen::Vector3d row(-unit.x(), -unit.y(), -1.0);
            JtJ += row * row.transpose();
            Jte += row * (dist - x[2]);
        }
        bool accepted = false;
        bool roundingStep = false;
        while (lambda < 1e12) {
            Eigen::Matrix3d damped = JtJ;
            damped.diagonal() *= 1 + lambda;
            const Eigen::Vector3d step = damped.ldlt().solve(-Jte);
            roundingStep = step.norm() <= 1e-13 * (1 + x.norm());
            const Eigen::Vector3d candidate = x + step;
            const double candidateCost = sumSquaredResiduals(q, candidate);
            // Near the minimum a cost decrease drowns in rounding long before the step does;
            // a step this short lies where the Gauss–Newton model is exact, so take it.
            if (candidateCost <= cost || step.norm() <= 1e-8 * (1 + x.norm())) {
                x = candidate;
                cost = candidateCost;
                lambda = std::max(lambda * 0.1, 1e-12);
                accepted = true;
                break;
            }
            if (roundingStep)
                break;
            lambda *= 10;
        }
        // Either the steps have shrunk to rounding size, or no step, however short, lowers
        // the cost: both mean the minimum has been reached.
        if (roundingStep || !accepted) {
            fit.converged = true;
            break;
        }
    }

    fit.centre = mean + scale * x.head<2>();
    fit.radius = scale * std::abs(x[2]);
    return fit;
}

MinimumZone minimumZone(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& start)
{
    MinimumZone zone{start, radialSpread(points, start)};
    if (points.size() < 3 || !allFinite(points) || !start.allFinite())
        return zone;

    const std::size_t n = points.size();
    // Sectors of the directions seen from the start (the centre moves by micrometres, so they
    // stay put). They only choose which points to try first; the checks do not depend on them.
    constexpr int kSectors = 32;
    std::vector<int> sector(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d d = points[k] - start;
        const double turn = (std::atan2(d.y(), d.x()) + std::numbers::pi) / (2 * std::numbers::pi);
        sector[k] = std::clamp(static_cast<int>(turn * kSectors), 0, kSectors - 1);
    }

    std::vector<Eigen::Vector2d> u(n);
    std::vector<double> rho(n);
    std::vector<std::size_t> working;
    // Relative gain of the linearised problem below which the centre is optimal: the zone is
    // then within this fraction (plus O(|c − c*|²/r)) of the minimum.
    constexpr double kOptimalityTolerance = 1e-10;
    constexpr int kMaxIterations = 100;
    for (int iteration = 1; iteration <= kMaxIterations; ++iteration) {
        zone.iterations = iteration;
        double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d d = points[k] - zone.centre;
            const double r = d.norm();
            if (!(r > 0))
                return zone; // a point on the centre: the linearisation does not exist
            u[k] = d / r;
            rho[k] = r;
            lo = std::min(lo, r);
            hi = std::max(hi, r);
            sum += r;
        }
        const double spread = hi - lo;
        zone.deviation = spread;
        // Nothing left but rounding: every point is on one circle.
        if (spread <= 1e-15 * hi) {
            zone.optimal = true;
            return zone;
        }
        const double meanRadius = sum / static_cast<double>(n);
        for (double& r : rho)
            r = (r - meanRadius) / spread;

        const LinearisedZone lp = solveZoneOverAll(u, rho, sector, kSectors, working);
        if (!lp.solved)
            return zone;
        // The linearised zone about the centre is 1 (in units of the spread) at δ = 0; what the
        // LP finds below that is the gain on offer.
        const double gain = 1.0 - (lp.upper - lp.lower);
        zone.gain = gain;
        // Optimal when the gain is negligible against the zone, or against the rounding of the
        // radii themselves (a zone of a few nanometres about a 150 mm circle cannot be narrowed
        // by less than that).
        const double radiusRounding = 16 * std::numeric_limits<double>::epsilon() * hi;
        if (gain <= kOptimalityTolerance || gain * spread <= radiusRounding) {
            zone.optimal = true;
            return zone;
        }
        // The model is exact to O(|δ|²/r): take the step, shortened if the curvature still
        // matters (a far step on a half arc).
        Eigen::Vector2d delta = spread * lp.step;
        bool moved = false;
        for (int halving = 0; halving < 60 && !moved; ++halving, delta *= 0.5) {
            const Eigen::Vector2d candidate = zone.centre + delta;
            if (radialSpread(points, candidate) < spread) {
                zone.centre = candidate;
                moved = true;
            }
        }
        if (!moved) {
            // No step, however short, realises the gain on offer: it is rounding of the radii,
            // which only passes as optimal while it stays below the accuracy promised.
            zone.optimal = gain <= 1e-9 || gain * spread <= 64 * radiusRounding;
            return zone;
        }
    }
    zone.deviation = radialSpread(points, zone.centre);
    return zone;
}

std::vector<Eigen::Vector2d> tracePoints(const model::CircularTrace& trace, model::Direction direction)
{
    std::vector<Eigen::Vector2d> points;
    for (const auto& s : trace.samples) {
        if (s.direction != direction)
            continue;
        const double phi = s.angleDeg * model::kRadPerDeg;
        const double r = trace.radius + s.deviationUm * model::kMmPerUm;
        points.emplace_back(r * std::cos(phi), r * std::sin(phi));
    }
    return points;
}

std::expected<CircularAnalysis, SolverError> analyseTrace(const model::CircularTrace& trace)
{
    if (trace.samples.empty())
        return std::unexpected(SolverError{"the circular-test trace has no samples"});
    if (!std::isfinite(trace.radius) || !(trace.radius > 0))
        return std::unexpected(SolverError{"the circular-test trace has no positive finite nominal radius"});
    for (std::size_t i = 0; i < trace.samples.size(); ++i) {
        const auto& s = trace.samples[i];
        if (!std::isfinite(s.angleDeg) || !std::isfinite(s.deviationUm))
            return std::unexpected(SolverError{"sample " + std::to_string(i + 1)
                                               + " of the circular-test trace is not a finite number"});
    }

    CircularAnalysis result;
    result.samples = static_cast<int>(trace.samples.size());
    result.F_max_um = -std::numeric_limits<double>::infinity();
    result.F_min_um = std::numeric_limits<double>::infinity();
    for (const auto& s : trace.samples) {
        result.F_max_um = std::max(result.F_max_um, s.deviationUm);
        result.F_min_um = std::min(result.F_min_um, s.deviationUm);
    }

    std::vector<AngularProfile> profiles;
    std::vector<Eigen::Vector2d> allPoints;
    constexpr double kUmPerMm = 1.0 / model::kMmPerUm;
    for (const model::Direction direction : {model::Direction::Ccw, model::Direction::Cw}) {
        const std::vector<Eigen::Vector2d> points = tracePoints(trace, direction);
        if (points.empty())
            continue;
        const std::string name = model::directionName(direction);
        if (points.size() < static_cast<std::size_t>(kMinimumSamplesPerDirection))
            return std::unexpected(SolverError{"the " + name + " trace has " + std::to_string(points.size())
                                               + " samples; the analysis needs at least "
                                               + std::to_string(kMinimumSamplesPerDirection)});
        AngularProfile profile = directionProfile(trace, direction);
        if (profile.spanDeg < kMinimumSpanDeg - kSameAngleDeg)
            return std::unexpected(SolverError{"the " + name + " trace spans " + std::to_string(profile.spanDeg)
                                               + "°; the analysis needs at least 180°"});
        const auto fit = fitCircle(points);
        if (!fit)
            return std::unexpected(SolverError{"the " + name + " trace: " + fit.error().message});
        if (!fit->converged)
            return std::unexpected(SolverError{"the least-squares circle of the " + name + " trace did not converge"});

        DirectionFigures figures;
        figures.direction = direction;
        figures.samples = static_cast<int>(points.size());
        figures.spanDeg = profile.spanDeg;
        const double g = radialSpread(points, fit->centre);
        figures.G_um = g * kUmPerMm;
        const MinimumZone zone = minimumZone(points, fit->centre);
        if (!zone.optimal)
            return std::unexpected(SolverError{"the minimum-zone circle of the " + name + " trace was not found"});
        figures.minimumZoneG_um = zone.deviation * kUmPerMm;
        figures.F_max_um = -std::numeric_limits<double>::infinity();
        figures.F_min_um = std::numeric_limits<double>::infinity();
        for (const auto& s : trace.samples) {
            if (s.direction != direction)
                continue;
            figures.F_max_um = std::max(figures.F_max_um, s.deviationUm);
            figures.F_min_um = std::min(figures.F_min_um, s.deviationUm);
        }
        figures.centreOffsetUm = fit->centre * kUmPerMm;
        figures.fittedRadiusMm = fit->radius;

        result.G_um = std::max(result.G_um, figures.G_um);
        result.minimumZoneG_um = std::max(result.minimumZoneG_um, figures.minimumZoneG_um);
        result.directions.push_back(figures);
        profiles.push_back(std::move(profile));
        allPoints.insert(allPoints.end(), points.begin(), points.end());
    }

    const auto common = fitCircle(allPoints);
    if (!common)
        return std::unexpected(SolverError{"the bi-directional trace: " + common.error().message});
    if (!common->converged)
        return std::unexpected(SolverError{"the least-squares circle of both directions did not converge"});
    result.G_bidirectional_um = radialSpread(allPoints, common->centre) * kUmPerMm;
    result.centreOffsetUm = common->centre * kUmPerMm;
    result.hysteresis_um = profiles.size() == 2 ? hysteresis(profiles[0], profiles[1]) : 0.0;
    return result;
}

RigidAlignment alignRigidly(std::span<const Eigen::Vector3d> actual, std::span<const Eigen::Vector3d> commanded)
{
    RigidAlignment alignment;
    // Unpaired paths have no alignment to report; NaN says so without an error channel.
    if (actual.empty() || actual.size() != commanded.size()) {
        alignment.maxError = kNaN;
        alignment.rmsError = kNaN;
        return alignment;
    }
    const double n = static_cast<double>(actual.size());
    const auto columns = static_cast<Eigen::Index>(actual.size());
    using Points = Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>>;
    static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "a span of points is a 3 × n column-major matrix");
    // Umeyama (1991) without scaling: Kabsch with the reflection case turned into the best proper
    // rotation (det R = +1), which is what mirrored or flat noisy data need.
    const Eigen::Matrix4d T = Eigen::umeyama(Points(actual.front().data(), 3, columns),
                                             Points(commanded.front().data(), 3, columns), false);
    alignment.R = T.topLeftCorner<3, 3>();
    alignment.t = T.topRightCorner<3, 1>();

    double sumSquares = 0;
    for (std::size_t k = 0; k < actual.size(); ++k) {
        const double e = (alignment.R * actual[k] + alignment.t - commanded[k]).norm();
        alignment.maxError = std::max(alignment.maxError, e);
        sumSquares += e * e;
    }
    alignment.rmsError = std::sqrt(sumSquares / n);
    return alignment;
}

} // namespace hc::solver
