#include "solver/Prediction.h"

#include "model/AxisProgram.h"
#include "model/SerialChain.h"
#include "model/Units.h"
#include "solver/NumericalRank.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

namespace hc::solver {

namespace {

/// Minimum-norm pseudo-inverse with the identification's rank rule, and the projector onto the
/// identifiable subspace.
struct PseudoInverse {
    Eigen::MatrixXd pinv, projector;
    int rank = 0;
};

PseudoInverse pseudoInverse(const Eigen::MatrixXd& J, double tolerance)
{
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    PseudoInverse p;
    p.rank = s.size() > 0 && s[0] > 0 ? numericalRank(s, tolerance) : 0;
    const Eigen::MatrixXd V = svd.matrixV().leftCols(p.rank);
    const Eigen::MatrixXd U = svd.matrixU().leftCols(p.rank);
    p.pinv = V * s.head(p.rank).cwiseInverse().asDiagonal() * U.transpose();
    p.projector = V * V.transpose();
    return p;
}

/// The Monte Carlo draws of u = [δ (47), ε_b (n), ε_a (3n)] from the sources' own distributions:
/// o.samples vectors from o.seed, the errors uniform within their bounds, the noise by its
/// model. `batch` receives the propagated deviations R·U of up to 256 draws, a column each.
template <class Batch>
void drawErrors(const PredictionOptions& o, const Eigen::MatrixXd& R, Eigen::Index poses, Batch&& batch)
{
    using Eigen::Index;
    constexpr Index P = model::kParameterCount;
    const Index m = R.cols(), n = poses;
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    Eigen::VectorXd scale(m);
    const auto catalogue = model::parameterCatalogue();
    for (Index i = 0; i < P; ++i)
        scale[i] = catalogue[static_cast<std::size_t>(i)].unit == model::ParameterUnit::Arcsec ? o.bounds.angleArcsec : o.bounds.lengthUm;
    scale.segment(P, n).setConstant(o.noise.ballbarUm);
    scale.tail(3 * n).setConstant(o.noise.actuatorUm);
    const bool gaussianNoise = o.noise.model == NoiseModel::Gaussian;
    constexpr int kBatch = 256;
    Eigen::MatrixXd U(m, kBatch);
    for (int done = 0; done < o.samples; done += kBatch) {
        const int b = std::min(kBatch, o.samples - done);
        for (int c = 0; c < b; ++c)
            for (Index i = 0; i < m; ++i)
                U(i, c) = scale[i] * (i >= P && gaussianNoise ? gaussian(rng) : uniform(rng));
        const Eigen::MatrixXd D = R * U.leftCols(b);
        batch(D, b);
    }
}

} // namespace

std::string PredictionOptions::validate() const
{
    if (!(noise.ballbarUm >= 0 && noise.actuatorUm >= 0 && std::isfinite(noise.ballbarUm) && std::isfinite(noise.actuatorUm)))
        return "the noise amplitudes must be finite and not negative";
    if (!(bounds.angleArcsec >= 0 && bounds.lengthUm >= 0))
        return "the error bounds must not be negative";
    if (samples < 100 || samples > 1000000)
        return fmt::format("prediction samples must be in [100, 1000000] (got {})", samples);
    return circle.validate();
}

PoseLinearisation linearisePose(const model::Machine& nominal, const model::JointReadings& r, const Eigen::Vector3d& centre)
{
    PoseLinearisation p;
    p.stage1 = stage1Jacobian(nominal.geometry, {r}, centre);
    p.legs = model::legParameterJacobian(nominal, r) / model::kMmPerUm;
    p.platform.setZero();
    for (int i = 0; i < model::kSerialCount; ++i) {
        constexpr double h = 1.0; // arcsec or µm
        model::Machine plus = nominal, minus = nominal;
        plus.errors.serial[static_cast<std::size_t>(i)] = h;
        minus.errors.serial[static_cast<std::size_t>(i)] = -h;
        p.platform.col(i) = (model::actuatorReadings(plus, r) - model::actuatorReadings(minus, r)) / (2 * h * model::kMmPerUm);
    }
    return p;
}

std::expected<Eigen::MatrixXd, SolverError> circleTaskMap(const model::MachineGeometry& g, const CircleOptions& circle)
{
    using Eigen::MatrixXd;
    constexpr int P = model::kParameterCount, S1 = model::kStage1Count;
    const model::Machine nominal{g, {}};
    const int N = circle.points;
    MatrixXd M = MatrixXd::Zero(N, P), basis(N, 3);
    std::optional<Eigen::Vector3d> seed;
    const Eigen::Vector3d w(0, 0, 1);
    for (int k = 0; k < N; ++k) {
        const double phi = 2 * std::numbers::pi * k / N;
        const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0);
        const Eigen::Vector3d q = circle.centre + circle.radius * radial;
        const auto r = model::nominalInverseKinematics(g, q, w);
        if (!r)
            return std::unexpected(SolverError{fmt::format("circular test at {:.1f}°: {}", phi * model::kDegPerRad, r.error().message)});
        model::IkSolution sol;
        sol.joints = *r;
        sol.actuators = model::actuatorReadings(nominal, *r);
        if (const auto v = model::checkLimits(g, *r, sol.actuators); !v.empty())
            return std::unexpected(SolverError{fmt::format("the circular test leaves the machine's limits at {:.1f}° ({} = {:.3f})",
                                                           phi * model::kDegPerRad, v.front().limit, v.front().value)});
        const model::AxisValues axes = model::axisValues(sol);
        seed = r->head<3>();
        for (int i = 0; i < P; ++i) {
            if (i >= model::kSerialCount && i < S1)
                continue; // the calibration's ball-bar centre is no part of the machine
            constexpr double h = 1.0;
            model::Machine plus = nominal, minus = nominal;
            plus.errors.at(i) = h;
            minus.errors.at(i) = -h;
            const auto qp = model::toolPoseAtAxes(plus, axes, seed);
            const auto qm = model::toolPoseAtAxes(minus, axes, seed);
            if (!qp || !qm)
                return std::unexpected(SolverError{"the circular test's axis values have no forward kinematics"});
            M(k, i) = radial.dot(qp->q - qm->q) / (2 * h * model::kMmPerUm);
        }
        basis.row(k) << 1.0, std::cos(phi), std::sin(phi);
    }
    const Eigen::HouseholderQR<MatrixXd> qr(basis);
    const MatrixXd Q = qr.householderQ() * MatrixXd::Identity(N, 3);
    return MatrixXd(M - Q * (Q.transpose() * M));
}

std::expected<Eigen::MatrixXd, SolverError> rigidTaskMap(const model::MachineGeometry& g, const std::vector<TargetPose>& poses)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    constexpr int P = model::kParameterCount, S1 = model::kStage1Count;
    const model::Machine nominal{g, {}};
    const auto N = static_cast<Index>(poses.size());
    if (N < 3)
        return std::unexpected(SolverError{fmt::format("a rigid-aligned task needs at least 3 poses (got {})", N)});
    MatrixXd M = MatrixXd::Zero(3 * N, P), rigid(3 * N, 6);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const TargetPose& pose : poses)
        centroid += pose.q;
    centroid /= static_cast<double>(N);
    for (Index k = 0; k < N; ++k) {
        const TargetPose& pose = poses[static_cast<std::size_t>(k)];
        const auto r = model::nominalInverseKinematics(g, pose.q, pose.w);
        if (!r)
            return std::unexpected(SolverError{fmt::format("task pose {}: {}", k + 1, r.error().message)});
        model::IkSolution sol;
        sol.joints = *r;
        sol.actuators = model::actuatorReadings(nominal, *r);
        if (const auto v = model::checkLimits(g, *r, sol.actuators); !v.empty())
            return std::unexpected(SolverError{fmt::format("task pose {} leaves the machine's limits ({} = {:.3f})", k + 1,
                                                           v.front().limit, v.front().value)});
        const model::AxisValues axes = model::axisValues(sol);
        const std::optional<Eigen::Vector3d> seed = r->head<3>();
        for (int i = 0; i < P; ++i) {
            if (i >= model::kSerialCount && i < S1)
                continue; // the calibration's ball-bar centre is no part of the machine
            constexpr double h = 1.0;
            model::Machine plus = nominal, minus = nominal;
            plus.errors.at(i) = h;
            minus.errors.at(i) = -h;
            const auto qp = model::toolPoseAtAxes(plus, axes, seed);
            const auto qm = model::toolPoseAtAxes(minus, axes, seed);
            if (!qp || !qm)
                return std::unexpected(SolverError{fmt::format("task pose {}: its axis values have no forward kinematics", k + 1)});
            M.block(3 * k, i, 3, 1) = (qp->q - qm->q) / (2 * h * model::kMmPerUm);
        }
        // Rigid motion d = t + ω × (q − q̄), in µm per µm of t and per µrad·mm of ω (scale irrelevant).
        const Eigen::Vector3d a = pose.q - centroid;
        rigid.block(3 * k, 0, 3, 3).setIdentity();
        Eigen::Matrix3d cross;
        cross << 0, a.z(), -a.y(), -a.z(), 0, a.x(), a.y(), -a.x(), 0; // ω × a = −[a]× ω
        rigid.block(3 * k, 3, 3, 3) = cross;
    }
    const Eigen::JacobiSVD<MatrixXd> svd(rigid, Eigen::ComputeThinU);
    const Index rank = numericalRank(svd.singularValues(), 1e-9);
    const MatrixXd Q = svd.matrixU().leftCols(rank);
    return MatrixXd(M - Q * (Q.transpose() * M));
}

std::expected<RigidErrorPrediction, SolverError> predictRigidError(const model::MachineGeometry& g,
                                                                  const std::vector<model::JointReadings>& readings,
                                                                  const Eigen::Vector3d& centre, const Eigen::MatrixXd& rigidMap,
                                                                  const PredictionOptions& o)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    if (rigidMap.rows() % 3 != 0 || rigidMap.cols() != model::kParameterCount)
        return std::unexpected(SolverError{"a rigid task map has three rows per pose and a column per error"});
    const auto propagated = propagateErrors(g, readings, centre, rigidMap, o.rankTolerance);
    if (!propagated)
        return std::unexpected(propagated.error());
    const MatrixXd& R = propagated->task;
    const auto n = static_cast<Index>(readings.size());
    const Index poses = R.rows() / 3;
    std::vector<double> largest;
    largest.reserve(static_cast<std::size_t>(o.samples));
    drawErrors(o, R, n, [&](const MatrixXd& D, int b) {
        for (int c = 0; c < b; ++c) {
            double worst = 0;
            for (Index k = 0; k < poses; ++k)
                worst = std::max(worst, D.block(3 * k, c, 3, 1).norm());
            largest.push_back(worst);
        }
    });
    const Distribution d = distributionOf(largest);
    return RigidErrorPrediction{d.median, d.p95};
}

std::expected<ErrorPropagation, SolverError> propagateErrors(const model::MachineGeometry& g,
                                                             const std::vector<model::JointReadings>& readings,
                                                             const Eigen::Vector3d& centre, const Eigen::MatrixXd& taskMap,
                                                             double rankTolerance)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    const auto n = static_cast<Index>(readings.size());
    if (n < 19)
        return std::unexpected(SolverError{fmt::format("{} poses cannot be calibrated (at least 19)", n)});
    constexpr Index P = model::kParameterCount, S1 = model::kStage1Count, L = model::kLegCount;
    const model::Machine nominal{g, {}};

    // Stage 1: ball-bar lengths (µm) per stage-1 error. Stage 2: actuator readings (µm) per leg
    // error, and per stage-1 error through the platform pose the stage-1 model gives.
    MatrixXd J1(n, S1), J2(3 * n, L), Jp(3 * n, S1);
    for (Index k = 0; k < n; ++k) {
        const PoseLinearisation p = linearisePose(nominal, readings[static_cast<std::size_t>(k)], centre);
        J1.row(k) = p.stage1;
        J2.middleRows(3 * k, 3) = p.legs;
        Jp.middleRows(3 * k, 3) = p.platform;
    }
    const PseudoInverse s1 = pseudoInverse(J1, rankTolerance);
    const PseudoInverse s2 = pseudoInverse(J2, rankTolerance);

    // The estimation error e = δ − δ̂ (47, catalogue order) as S u, u = [δ (47), ε_b (n), ε_a (3n)].
    const Index m = P + n + 3 * n;
    MatrixXd E1 = MatrixXd::Zero(S1, m);
    E1.leftCols(S1) = MatrixXd::Identity(S1, S1) - s1.projector;
    E1.middleCols(P, n) = -s1.pinv;
    MatrixXd EL = MatrixXd::Zero(L, m);
    EL.middleCols(S1, L) = MatrixXd::Identity(L, L) - s2.projector;
    EL.rightCols(3 * n) = -s2.pinv;
    EL -= s2.pinv * Jp * E1;
    MatrixXd S(P, m);
    S.topRows(S1) = E1;
    S.bottomRows(L) = EL;
    ErrorPropagation e;
    e.task = taskMap * S;
    e.stage1Rank = s1.rank;
    e.stage2Rank = s2.rank;
    return e;
}

std::expected<TaskVariance, SolverError> taskVariance(const model::MachineGeometry& g, const std::vector<model::JointReadings>& readings,
                                                      const Eigen::Vector3d& centre, const Eigen::MatrixXd& taskMap,
                                                      const NoiseOptions& noise, const ErrorBounds& bounds, double rankTolerance)
{
    const auto e = propagateErrors(g, readings, centre, taskMap, rankTolerance);
    if (!e)
        return std::unexpected(e.error());
    const Eigen::Index P = model::kParameterCount, n = static_cast<Eigen::Index>(readings.size());
    const double third = noise.model == NoiseModel::Gaussian ? 1.0 : 1.0 / 3.0; // variance of ±a: a²/3
    const auto catalogue = model::parameterCatalogue();
    TaskVariance v;
    for (Eigen::Index i = 0; i < P; ++i) {
        const double b = catalogue[static_cast<std::size_t>(i)].unit == model::ParameterUnit::Arcsec ? bounds.angleArcsec : bounds.lengthUm;
        v.unidentifiedUm2 += e->task.col(i).squaredNorm() * b * b / 3.0;
    }
    v.noiseUm2 = (e->task.middleCols(P, n).squaredNorm() * noise.ballbarUm * noise.ballbarUm
                  + e->task.rightCols(3 * n).squaredNorm() * noise.actuatorUm * noise.actuatorUm)
                 * third;
    const auto rows = static_cast<double>(taskMap.rows());
    v.noiseUm2 /= rows;
    v.unidentifiedUm2 /= rows;
    v.stage1Rank = e->stage1Rank;
    v.stage2Rank = e->stage2Rank;
    return v;
}

std::expected<AccuracyPrediction, SolverError> predictAccuracy(const model::MachineGeometry& g,
                                                               const std::vector<model::JointReadings>& readings,
                                                               const Eigen::Vector3d& centre, const PredictionOptions& o)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    const auto n = static_cast<Index>(readings.size());
    const auto taskMap = circleTaskMap(g, o.circle);
    if (!taskMap)
        return std::unexpected(taskMap.error());
    const auto propagated = propagateErrors(g, readings, centre, *taskMap, o.rankTolerance);
    if (!propagated)
        return std::unexpected(propagated.error());
    const MatrixXd& R = propagated->task; // N × m: centred radial deviation per source
    std::vector<double> G;
    G.reserve(static_cast<std::size_t>(o.samples));
    drawErrors(o, R, n, [&](const MatrixXd& D, int b) {
        for (int c = 0; c < b; ++c)
            G.push_back(D.col(c).maxCoeff() - D.col(c).minCoeff());
    });
    AccuracyPrediction p;
    const Distribution d = distributionOf(G);
    p.gMedianUm = d.median;
    p.gP95Um = d.p95;
    double mean = 0, square = 0;
    for (const double x : G) {
        mean += x;
        square += x * x;
    }
    mean /= static_cast<double>(G.size());
    p.sigmaG = std::sqrt(std::max(0.0, square / static_cast<double>(G.size()) - mean * mean));
    p.stage1Rank = propagated->stage1Rank;
    p.stage2Rank = propagated->stage2Rank;
    return p;
}

std::expected<TargetSearch, SolverError> smallestPlanForTarget(const model::MachineGeometry& g, PlanOptions plan,
                                                               const PredictionOptions& o, double target, int maxPoints)
{
    if (!(target > 0) || !std::isfinite(target))
        return std::unexpected(SolverError{fmt::format("the target G must be a positive number of µm (got {:g})", target)});
    constexpr int kMinPoints = 20;
    if (maxPoints < kMinPoints)
        return std::unexpected(SolverError{fmt::format("at most {} poses: fewer than the {} a plan needs", maxPoints, kMinPoints)});
    TargetSearch search;
    const auto evaluate = [&](int points) -> std::expected<TargetSearch, SolverError> {
        plan.points = points;
        auto planned = planMeasurements(g, plan);
        if (!planned)
            return std::unexpected(planned.error());
        auto predicted = predictAccuracy(g, planned->readings, plan.centre, o);
        if (!predicted)
            return std::unexpected(predicted.error());
        ++search.evaluations;
        return TargetSearch{std::move(*planned), *predicted, search.evaluations};
    };
    auto high = evaluate(maxPoints);
    if (!high)
        return high;
    if (high->prediction.gP95Um > target)
        return std::unexpected(SolverError{fmt::format("a predicted p95 of G ≤ {:g} µm needs more than {} poses ({} poses: {:.3g} µm)",
                                                       target, maxPoints, maxPoints, high->prediction.gP95Um)});
    auto low = evaluate(kMinPoints);
    if (!low)
        return low;
    if (low->prediction.gP95Um <= target)
        return low;
    // Invariant: lo misses the target, hi reaches it.
    int lo = kMinPoints, hi = maxPoints;
    TargetSearch best = std::move(*high);
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        auto at = evaluate(mid);
        if (!at)
            return at;
        if (at->prediction.gP95Um <= target) {
            hi = mid;
            best = std::move(*at);
        } else {
            lo = mid;
        }
    }
    best.evaluations = search.evaluations;
    return best;
}

} // namespace hc::solver
