#include "solver/Planning.h"

#include "solver/NumericalRank.h"

#include <fmt/format.h>
#include "model/Units.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <numbers>
#include <random>

namespace hc::solver {

namespace {


/// Tool pose on the hemisphere: polar angle α from +z and azimuth φ of the tip about the centre,
/// tool tilt τ from vertical towards azimuth ψ.
TargetPose hemispherePose(const PlanOptions& o, double alpha, double phi, double tau, double psi)
{
    TargetPose p;
    p.q = o.centre + o.radius * Eigen::Vector3d(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
    p.w = Eigen::Vector3d(std::sin(tau) * std::cos(psi), std::sin(tau) * std::sin(psi), std::cos(tau));
    return p;
}

/// Nominal readings of a pose when it is within every limit.
std::optional<model::JointReadings> reachable(const model::MachineGeometry& g, const TargetPose& pose)
{
    const auto r = model::nominalInverseKinematics(g, pose.q, pose.w);
    if (!r)
        return std::nullopt;
    const model::Machine nominal{g, {}};
    if (!model::checkLimits(g, *r, model::actuatorReadings(nominal, *r)).empty())
        return std::nullopt;
    return *r;
}

/// Row of the scaled stage-1 Jacobian (µm per arcsec / µm) at zero errors for one pose.
Eigen::Matrix<double, 1, model::kStage1Count> jacobianRow(const model::Machine& nominal, const model::JointReadings& r,
                                                          const Eigen::Vector3d& centre)
{
    const model::ToolPose pose = model::forwardKinematics(nominal, r);
    const Eigen::Vector3d n = (pose.q - centre).normalized();
    const auto Jp = model::serialParameterJacobian(nominal, r);
    Eigen::Matrix<double, 1, model::kStage1Count> row;
    row.head<model::kSerialCount>() = (n.transpose() * Jp.topRows<3>()) / model::kMmPerUm;
    row.tail<3>() = -n.transpose();
    return row;
}

ObservabilityIndices indicesOf(const Eigen::MatrixXd& J, double tolerance)
{
    ObservabilityIndices o;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const Eigen::VectorXd s = svd.singularValues();
    o.singularValues.assign(s.data(), s.data() + s.size());
    if (s.size() == 0 || s[0] <= 0)
        return o;
    const int L = numericalRank(s, tolerance);
    o.rank = L;
    if (L == 0)
        return o;
    double logSum = 0, inverseSum = 0;
    for (int i = 0; i < L; ++i) {
        logSum += std::log(s[i]);
        inverseSum += 1.0 / s[i];
    }
    const double sL = s[L - 1];
    o.O1 = std::exp(logSum / L) / std::sqrt(static_cast<double>(J.rows()));
    o.O2 = sL / s[0];
    o.O3 = sL;
    o.O4 = sL * sL / s[0];
    o.O5 = 1.0 / inverseSum;
    return o;
}

std::expected<MeasurementPlan, SolverError> paperPlan(const model::MachineGeometry& g, const PlanOptions& o)
{
    // Spherical Fibonacci points on the hemisphere z ≥ c̄_z (the other side is out of stroke).
    // The tool tilts by ⅓, ⅔ or all of the limit, mostly outwards (so that the wrist centre stays
    // near the machine axis) but turned by up to ±90° from pose to pose for observability.
    MeasurementPlan plan;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double tiltMax = o.tiltLimitDeg * model::kRadPerDeg;
    for (int k = 0; k < o.points; ++k) {
        const double alpha = std::acos(1.0 - (k + 0.5) / o.points);
        const double phi = k * golden;
        const double tau = tiltMax * (1 + k % 3) / 3.0;
        const double psi = phi + 0.5 * std::numbers::pi * std::sin(2.4 * k);
        const TargetPose designed = hemispherePose(o, alpha, phi, tau, psi);
        // Variants of the tool direction, nearest to the designed one first; the first within
        // every limit is taken, and any change is reported in the plan's notes.
        std::vector<std::pair<double, TargetPose>> variants;
        for (const double t : {tau, tiltMax, tiltMax * 2.0 / 3.0, tiltMax / 3.0, 0.0})
            for (int j = 0; j < 8; ++j) {
                const TargetPose v = hemispherePose(o, alpha, phi, t, psi + j * std::numbers::pi / 4.0);
                variants.emplace_back(std::atan2(v.w.cross(designed.w).norm(), v.w.dot(designed.w)), v);
            }
        std::stable_sort(variants.begin(), variants.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::optional<model::JointReadings> r;
        for (const auto& [angle, pose] : variants) {
            if ((r = reachable(g, pose))) {
                plan.poses.push_back(pose);
                if (angle > 1e-9)
                    plan.notes.push_back(fmt::format("pose {}: tool direction turned by {:.1f}° to stay within the limits", k + 1,
                                                     angle * model::kDegPerRad));
                break;
            }
        }
        if (!r)
            return std::unexpected(SolverError{fmt::format(
                "plan pose {} (polar {:.1f}°, azimuth {:.1f}° on the {:.0f} mm hemisphere) is outside the strokes "
                "or wrist limits for every tool direction within {:.0f}° of vertical",
                k + 1, alpha * model::kDegPerRad, std::remainder(phi, 2 * std::numbers::pi) * model::kDegPerRad, o.radius, o.tiltLimitDeg)});
        plan.readings.push_back(*r);
    }
    return plan;
}

std::expected<MeasurementPlan, SolverError> optimalPlan(const model::MachineGeometry& g, const PlanOptions& o)
{
    const model::Machine nominal{g, {}};
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<TargetPose> pool;
    std::vector<model::JointReadings> poolReadings;
    Eigen::MatrixXd rows(o.candidates, model::kStage1Count);
    const double tiltMax = o.tiltLimitDeg * model::kRadPerDeg;
    const auto cancelled = [&o]() { return o.cancel && o.cancel->load(); };
    const SolverError cancelError{"cancelled"};
    for (int attempts = 0; static_cast<int>(pool.size()) < o.candidates && attempts < 20 * o.candidates; ++attempts) {
        if (attempts % 64 == 0 && cancelled())
            return std::unexpected(cancelError);
        const TargetPose pose = hemispherePose(o, std::acos(u01(rng)), 2 * std::numbers::pi * u01(rng),
                                               tiltMax * std::sqrt(u01(rng)), 2 * std::numbers::pi * u01(rng));
        if (const auto r = reachable(g, pose)) {
            rows.row(static_cast<Eigen::Index>(pool.size())) = jacobianRow(nominal, *r, o.centre);
            pool.push_back(pose);
            poolReadings.push_back(*r);
        }
    }
    const auto n = static_cast<Eigen::Index>(pool.size());
    if (n < o.points)
        return std::unexpected(SolverError{fmt::format("only {} reachable candidate poses found for {} points",
                                                       static_cast<int>(n), o.points)});
    rows.conservativeResize(n, Eigen::NoChange);

    // D-optimal design on the identifiable subspace of the whole pool (the rank-deficient
    // gauge directions carry no information in any plan).
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    const int L = numericalRank(s, 1e-6);
    const Eigen::MatrixXd A = rows * svd.matrixV().leftCols(L); // n × L
    const double ridge = 1e-9 * s[0] * s[0] / static_cast<double>(n);
    Eigen::MatrixXd M = ridge * Eigen::MatrixXd::Identity(L, L);
    std::vector<int> chosen;
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    // Greedy: each pick maximises the determinant gain 1 + aᵀ M⁻¹ a.
    for (int k = 0; k < o.points; ++k) {
        if (cancelled())
            return std::unexpected(cancelError);
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
        const Eigen::MatrixXd X = ldlt.solve(A.transpose()); // L × n
        int best = -1;
        double bestGain = -1;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (used[static_cast<std::size_t>(j)])
                continue;
            const double gain = A.row(j).dot(X.col(j));
            if (gain > bestGain) {
                bestGain = gain;
                best = static_cast<int>(j);
            }
        }
        chosen.push_back(best);
        used[static_cast<std::size_t>(best)] = true;
        M += A.row(best).transpose() * A.row(best);
    }
    // Fedorov-style exchange: swap a chosen pose for a candidate while the determinant grows.
    for (int pass = 0; pass < 20; ++pass) {
        bool improved = false;
        for (int& c : chosen) {
            if (cancelled())
                return std::unexpected(cancelError);
            const Eigen::MatrixXd Mi = M - A.row(c).transpose() * A.row(c);
            const Eigen::LDLT<Eigen::MatrixXd> ldlt(Mi);
            const Eigen::MatrixXd X = ldlt.solve(A.transpose());
            const double current = A.row(c).dot(X.col(c));
            int best = c;
            double bestGain = current;
            for (Eigen::Index j = 0; j < n; ++j) {
                if (used[static_cast<std::size_t>(j)])
                    continue;
                const double gain = A.row(j).dot(X.col(j));
                if (gain > bestGain * (1.0 + 1e-9)) {
                    bestGain = gain;
                    best = static_cast<int>(j);
                }
            }
            if (best != c) {
                used[static_cast<std::size_t>(c)] = false;
                used[static_cast<std::size_t>(best)] = true;
                M = Mi + A.row(best).transpose() * A.row(best);
                c = best;
                improved = true;
            }
        }
        if (!improved)
            break;
    }
    MeasurementPlan plan;
    for (const int c : chosen) {
        plan.poses.push_back(pool[static_cast<std::size_t>(c)]);
        plan.readings.push_back(poolReadings[static_cast<std::size_t>(c)]);
    }
    return plan;
}

} // namespace

std::string PlanOptions::validate() const
{
    if (points < 20 || points > 2000)
        return fmt::format("points must be between 20 and 2000 (got {}): one centre identifies 18 parameters "
                           "and the noise estimate needs more measurements than that",
                           points);
    if (!(radius > 0 && radius <= 1000))
        return fmt::format("radius must be in (0, 1000] mm (got {:g})", radius);
    if (!centre.allFinite())
        return "the ball-bar centre is not finite";
    if (!(tiltLimitDeg >= 0 && tiltLimitDeg <= 80))
        return fmt::format("tilt limit must be in [0, 80]° (got {:g})", tiltLimitDeg);
    if (kind == PlanKind::Optimal && candidates < 2 * points)
        return fmt::format("the candidate pool ({}) must hold at least twice the points ({})", candidates, points);
    return {};
}

Eigen::MatrixXd stage1Jacobian(const model::MachineGeometry& g, const std::vector<model::JointReadings>& readings,
                               const Eigen::Vector3d& centre)
{
    const model::Machine nominal{g, {}};
    Eigen::MatrixXd J(static_cast<Eigen::Index>(readings.size()), model::kStage1Count);
    for (std::size_t k = 0; k < readings.size(); ++k)
        J.row(static_cast<Eigen::Index>(k)) = jacobianRow(nominal, readings[k], centre);
    return J;
}

ObservabilityIndices observability(const model::MachineGeometry& g, const std::vector<model::JointReadings>& readings,
                                   const Eigen::Vector3d& centre, double rankTolerance)
{
    return indicesOf(stage1Jacobian(g, readings, centre), rankTolerance);
}

std::expected<MeasurementPlan, SolverError> planMeasurements(const model::MachineGeometry& g, const PlanOptions& o)
{
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    auto plan = o.kind == PlanKind::Paper ? paperPlan(g, o) : optimalPlan(g, o);
    if (!plan)
        return plan;
    plan->indices = observability(g, plan->readings, o.centre);
    return plan;
}

} // namespace hc::solver
