#include "solver/Planning.h"

#include "solver/NumericalRank.h"
#include "solver/Prediction.h"

#include <fmt/format.h>
#include "model/Units.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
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

/// Reachable candidate poses drawn uniformly over the hemisphere and the tilt cone of each bar's
/// sphere (planBars: `candidates` per bar), with their stage-1 rows and bar lengths.
struct CandidatePool {
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings;
    std::vector<double> bars; // mm, each pose's sphere
    Eigen::MatrixXd rows; // n × 26
};

const SolverError kCancelled{"cancelled"};

/// The bar of `bars` nearest to |q − c̄| (a pose projected onto one of the spheres).
double nearestBar(const std::vector<double>& bars, const Eigen::Vector3d& q, const Eigen::Vector3d& centre)
{
    const double r = (q - centre).norm();
    return *std::min_element(bars.begin(), bars.end(), [r](double a, double b) { return std::abs(a - r) < std::abs(b - r); });
}

std::expected<CandidatePool, SolverError> candidatePool(const model::MachineGeometry& g, const PlanOptions& o,
                                                       const std::vector<TargetPose>& extra = {})
{
    const model::Machine nominal{g, {}};
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    CandidatePool pool;
    const std::vector<double> bars = planBars(o);
    const int perBar = o.candidates;
    pool.rows.resize(perBar * static_cast<Eigen::Index>(bars.size()) + static_cast<Eigen::Index>(extra.size()), model::kStage1Count);
    const double tiltMax = o.tiltLimitDeg * model::kRadPerDeg;
    const auto cancelled = [&o]() { return o.cancel && o.cancel->load(); };
    const auto keep = [&](const TargetPose& pose, const model::JointReadings& r, double bar) {
        pool.rows.row(static_cast<Eigen::Index>(pool.poses.size())) = jacobianRow(nominal, r, o.centre);
        pool.poses.push_back(pose);
        pool.readings.push_back(r);
        pool.bars.push_back(bar);
    };
    for (const double bar : bars) {
        PlanOptions sphere = o;
        sphere.radius = bar;
        int drawn = 0;
        for (int attempts = 0; drawn < perBar && attempts < 20 * perBar; ++attempts) {
            if (attempts % 64 == 0 && cancelled())
                return std::unexpected(kCancelled);
            const TargetPose pose = hemispherePose(sphere, std::acos(u01(rng)), 2 * std::numbers::pi * u01(rng),
                                                   tiltMax * std::sqrt(u01(rng)), 2 * std::numbers::pi * u01(rng));
            if (const auto r = reachable(g, pose)) {
                keep(pose, *r, bar);
                ++drawn;
            }
        }
    }
    // Poses near the task (the same spheres, tilt and limits), after the random ones.
    for (const TargetPose& pose : extra)
        if (const auto r = reachable(g, pose))
            keep(pose, *r, nearestBar(bars, pose.q, o.centre));
    const auto n = static_cast<Eigen::Index>(pool.poses.size());
    if (n < o.points)
        return std::unexpected(SolverError{fmt::format("only {} reachable candidate poses found for {} points",
                                                       static_cast<int>(n), o.points)});
    pool.rows.conservativeResize(n, Eigen::NoChange);
    return pool;
}

/// Orthonormal basis (columns) of the identifiable subspace of a pool's rows.
Eigen::MatrixXd identifiableBasis(const Eigen::MatrixXd& rows, double tolerance = 1e-6)
{
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeThinV);
    return svd.matrixV().leftCols(numericalRank(svd.singularValues(), tolerance));
}

/// D-optimal choice of o.points pool rows: greedy start and Fedorov-style exchange.
std::expected<std::vector<int>, SolverError> dOptimalChoice(const Eigen::MatrixXd& rows, const PlanOptions& o)
{
    const auto n = rows.rows();
    const auto cancelled = [&o]() { return o.cancel && o.cancel->load(); };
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
            return std::unexpected(kCancelled);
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
                return std::unexpected(kCancelled);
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
    return chosen;
}

MeasurementPlan planOf(const CandidatePool& pool, const std::vector<int>& chosen)
{
    MeasurementPlan plan;
    for (const int c : chosen) {
        plan.poses.push_back(pool.poses[static_cast<std::size_t>(c)]);
        plan.readings.push_back(pool.readings[static_cast<std::size_t>(c)]);
        plan.barLengths.push_back(pool.bars[static_cast<std::size_t>(c)]);
    }
    return plan;
}

std::expected<MeasurementPlan, SolverError> optimalPlan(const model::MachineGeometry& g, const PlanOptions& o)
{
    const auto pool = candidatePool(g, o);
    if (!pool)
        return std::unexpected(pool.error());
    const auto chosen = dOptimalChoice(pool->rows, o);
    if (!chosen)
        return std::unexpected(chosen.error());
    return planOf(*pool, *chosen);
}

/// The task plan's I-optimal exchange (trace(W C)) with low-rank updates.
///
/// Coordinates. Stage 1 (26 parameters) and stage 2 (21 legs) are both rank-deficient on every
/// plan (ranks 18 and 20 on the paper prototype): the minimum-norm solution leaves the
/// unidentifiable combinations at their true values, whatever the plan. Both stages are worked
/// on the identifiable subspace of the whole candidate pool (orthonormal bases V₁, V₂ from the
/// pool's SVDs); a plan with the pool's rank has the same row space, so the inverse of its
/// information matrix there, V (Vᵀ JᵀJ V)⁻¹ Vᵀ, is exactly the pseudo-inverse (JᵀJ)⁺ that the
/// identification and Prediction use. The unidentifiable directions contribute the same task
/// error to every plan (T (I − P) δ, with P the projector of the common row space), so they
/// drop out of the comparison; their size is reported by taskVariance (unidentifiedUm2), and
/// after compensation the circle barely sees them (tst_taskplan checks it against the noise
/// term). The D-optimal start has the pool's rank; an exchange that would lose rank (a removal
/// with leverage 1) is not tried.
///
/// Criterion. With a_k (1 × L₁), B_k (3 × L₂), P_k (3 × L₁) the reduced stage-1 row, leg and
/// platform blocks of pose k, A₁ = Σ a_kᵀa_k, A₂ = Σ B_kᵀB_k, H = Σ B_kᵀP_k:
///   e₁ = −A₁⁻¹ Σ a_kᵀ ε_bk,  e_L = −A₂⁻¹ (H e₁ + Σ B_kᵀ ε_ak),
/// and the task error r = T₁ e₁ + T_L e_L = K e₁ − T_L A₂⁻¹ Σ B_kᵀ ε_ak with K = T₁ − T_L G,
/// G = A₂⁻¹ H. Its mean variance over the task rows is
///   φ = (v_b tr(A₁⁻¹ KᵀK) + v_a tr(W₂₂ A₂⁻¹)) / N,  W = Tᵀ T,
/// i.e. trace(W C) with C the covariance of both stages' estimates (stage-1 error carried into
/// stage 2). Adding a pose changes A₁ by rank one (Sherman–Morrison), A₂ and H by rank three
/// (Woodbury with a 3 × 3 capacitance); G then moves by U Z (U = A₂⁻¹ B_jᵀ) and φ has a closed
/// form in a few 3 × L products per candidate, evaluated for all candidates at once.
class TaskExchange {
public:
    using MatrixXd = Eigen::MatrixXd;
    using VectorXd = Eigen::VectorXd;

    TaskExchange(MatrixXd a, MatrixXd b, MatrixXd p, const MatrixXd& t1, const MatrixXd& tl, double vb, double va, int rows)
        : a_(std::move(a)), b_(std::move(b)), p_(std::move(p)), vb_(vb), va_(va), rows_(rows)
    {
        w11_ = t1.transpose() * t1;
        w21_ = tl.transpose() * t1;
        w22_ = tl.transpose() * tl;
    }

    /// The state of `chosen` from scratch; false when its information matrices are singular.
    bool reset(const std::vector<int>& chosen)
    {
        const auto L1 = a_.cols(), L2 = b_.cols();
        MatrixXd A1 = MatrixXd::Zero(L1, L1), A2 = MatrixXd::Zero(L2, L2);
        h_ = MatrixXd::Zero(L2, L1);
        for (const int c : chosen) {
            A1 += a_.row(c).transpose() * a_.row(c);
            A2 += block(b_, c).transpose() * block(b_, c);
            h_ += block(b_, c).transpose() * block(p_, c);
        }
        const Eigen::LDLT<MatrixXd> l1(A1), l2(A2);
        if (l1.info() != Eigen::Success || l2.info() != Eigen::Success || !l1.isPositive() || !l2.isPositive())
            return false;
        if (l1.vectorD().minCoeff() <= 1e-12 * l1.vectorD().maxCoeff() || l2.vectorD().minCoeff() <= 1e-12 * l2.vectorD().maxCoeff())
            return false;
        inv1_ = l1.solve(MatrixXd::Identity(L1, L1));
        inv2_ = l2.solve(MatrixXd::Identity(L2, L2));
        return true;
    }

    /// φ (µm²) of the current state.
    double criterion() const
    {
        const MatrixXd G = inv2_ * h_;
        const MatrixXd Q = quadratic(G);
        return (vb_ * (inv1_ * Q).trace() + va_ * (w22_ * inv2_).trace()) / rows_;
    }

    /// Remove pose c (downdate); false (state unchanged) when the removal would lose rank.
    bool remove(int c)
    {
        const VectorXd v = inv1_ * a_.row(c).transpose();
        const double leverage = a_.row(c).dot(v);
        const Eigen::Matrix<double, 3, Eigen::Dynamic> Ut = block(b_, c) * inv2_; // Uᵀ
        const Eigen::Matrix3d S = Eigen::Matrix3d::Identity() - Ut * block(b_, c).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S, Eigen::EigenvaluesOnly);
        if (!(leverage < 1.0 - 1e-8) || !(es.eigenvalues().minCoeff() > 1e-8))
            return false;
        inv1_ += v * v.transpose() / (1.0 - leverage);
        inv2_ += Ut.transpose() * S.inverse() * Ut;
        h_ -= block(b_, c).transpose() * block(p_, c);
        return true;
    }

    /// Add pose j (update).
    void add(int j)
    {
        const VectorXd v = inv1_ * a_.row(j).transpose();
        inv1_ -= v * v.transpose() / (1.0 + a_.row(j).dot(v));
        const Eigen::Matrix<double, 3, Eigen::Dynamic> Ut = block(b_, j) * inv2_;
        const Eigen::Matrix3d S = Eigen::Matrix3d::Identity() + Ut * block(b_, j).transpose();
        inv2_ -= Ut.transpose() * S.inverse() * Ut;
        h_ += block(b_, j).transpose() * block(p_, j);
    }

    /// φ after adding each candidate to the current state (NaN where `skip` is set).
    VectorXd criterionWithEach(const std::vector<bool>& skip) const { return criterionWithRange(0, a_.rows(), &skip); }

    /// φ after adding each of the candidates first … first + count − 1 (NaN where `skip` is set).
    VectorXd criterionWithRange(Eigen::Index first, Eigen::Index count, const std::vector<bool>* skip = nullptr) const
    {
        const auto n = count;
        const auto a = a_.middleRows(first, count);
        const auto b = b_.middleRows(3 * first, 3 * count);
        const auto p = p_.middleRows(3 * first, 3 * count);
        const MatrixXd G = inv2_ * h_;
        const MatrixXd Q = quadratic(G);
        const MatrixXd Omega = w22_ * G - w21_;
        const double trAQ = (inv1_ * Q).trace(), trW2 = (w22_ * inv2_).trace();
        // Every candidate at once (one matrix product each, into buffers kept between calls: a
        // fresh 3n × L result per call costs more in page faults than in arithmetic).
        V_.noalias() = a * inv1_;        // n × L1: rows v_jᵀ = (A₁⁻¹ a_j)ᵀ
        VQ_.noalias() = V_ * Q;
        Ut_.noalias() = b * inv2_;       // 3n × L2: blocks U_jᵀ
        UW_.noalias() = Ut_ * w22_;
        BG_.noalias() = b * G;           // 3n × L1
        PA_.noalias() = p * inv1_;
        BGA_.noalias() = BG_ * inv1_;
        UOmega_.noalias() = Ut_ * Omega; // blocks E_j = U_jᵀ Ω
        const MatrixXd &V = V_, &VQ = VQ_, &Ut = Ut_, &UW = UW_, &BG = BG_, &PA = PA_, &BGA = BGA_, &UOmega = UOmega_;
        Eigen::Matrix<double, 3, Eigen::Dynamic> Z(3, a_.cols()), ZA(3, a_.cols());
        VectorXd phi(n);
        for (Eigen::Index j = 0; j < n; ++j) {
            if (skip && (*skip)[static_cast<std::size_t>(first + j)]) {
                phi[j] = std::numeric_limits<double>::quiet_NaN();
                continue;
            }
            const auto v = V.row(j);
            const double gamma = 1.0 + a.row(j).dot(v);
            const double q = VQ.row(j).dot(v);
            const auto Utj = Ut.middleRows(3 * j, 3);
            const Eigen::Matrix3d BU = Utj * b.middleRows(3 * j, 3).transpose();
            const Eigen::Matrix3d Sinv = (Eigen::Matrix3d::Identity() + BU).inverse();
            const auto Pj = p.middleRows(3 * j, 3);
            Z.noalias() = Pj - Sinv * (BG.middleRows(3 * j, 3) + BU * Pj);
            ZA.noalias() = PA.middleRows(3 * j, 3) - Sinv * (BGA.middleRows(3 * j, 3) + BU * PA.middleRows(3 * j, 3));
            const auto E = UOmega.middleRows(3 * j, 3);
            const Eigen::Vector3d Zv = Z * v.transpose();
            const Eigen::Vector3d Ev = E * v.transpose();
            const double term1 = 2.0 * (ZA.cwiseProduct(E).sum() - Zv.dot(Ev) / gamma);
            const Eigen::Matrix3d F = UW.middleRows(3 * j, 3) * Utj.transpose();
            const Eigen::Matrix3d ZAZ = ZA * Z.transpose() - Zv * Zv.transpose() / gamma;
            const double stage1 = trAQ - q / gamma + term1 + (F * ZAZ).trace();
            const double stage2 = trW2 - (Sinv * F).trace();
            phi[j] = (vb_ * stage1 + va_ * stage2) / rows_;
        }
        return phi;
    }

private:
    static Eigen::Block<const MatrixXd> block(const MatrixXd& m, Eigen::Index k) { return m.middleRows(3 * k, 3); }

    MatrixXd quadratic(const MatrixXd& G) const // KᵀK
    {
        const MatrixXd WG = w21_.transpose() * G;
        return w11_ - WG - WG.transpose() + G.transpose() * w22_ * G;
    }

    MatrixXd a_, b_, p_;          // n × L1, 3n × L2, 3n × L1
    MatrixXd w11_, w21_, w22_;
    MatrixXd inv1_, inv2_, h_;
    mutable MatrixXd V_, VQ_, Ut_, UW_, BG_, PA_, BGA_, UOmega_; // criterionWithEach's buffers
    double vb_, va_;
    int rows_;
};

/// Candidates near the task: each task pose's tip projected onto the ball-bar sphere (along the
/// ray from its centre), with the task's tool direction and that direction tilted by half and all
/// of the tilt limit towards four azimuths. candidatePool keeps the reachable ones.
std::vector<TargetPose> nearTaskPoses(const PlanOptions& o, const std::vector<TargetPose>& task)
{
    std::vector<TargetPose> near;
    const double tiltMax = o.tiltLimitDeg * model::kRadPerDeg;
    const Eigen::Vector3d up(0, 0, 1);
    for (const TargetPose& t : task) {
        const Eigen::Vector3d d = t.q - o.centre;
        if (d.norm() < 1e-9 || d.z() < 0)
            continue; // the other half of the sphere is out of stroke
        const Eigen::Vector3d q = o.centre + o.radius * d.normalized();
        // A frame about the task's tool direction, the first tilt towards the radial direction.
        const Eigen::Vector3d w0 = t.w.normalized();
        Eigen::Vector3d e1 = (d - d.dot(w0) * w0);
        if (e1.norm() < 1e-9)
            e1 = w0.unitOrthogonal();
        e1.normalize();
        const Eigen::Vector3d e2 = w0.cross(e1);
        const auto add = [&](const Eigen::Vector3d& w) {
            if (std::acos(std::clamp(w.dot(up), -1.0, 1.0)) <= tiltMax + 1e-12)
                near.push_back(TargetPose{q, w});
        };
        add(w0);
        for (const double tau : {0.5 * tiltMax, tiltMax})
            for (int j = 0; j < 4; ++j) {
                const double psi = j * std::numbers::pi / 2;
                add((std::cos(tau) * w0 + std::sin(tau) * (std::cos(psi) * e1 + std::sin(psi) * e2)).normalized());
            }
    }
    return near;
}

/// The circular test's poses (tool vertical), `count` of them evenly around the circle.
std::vector<TargetPose> circleTaskPoses(const CircleOptions& c, int count)
{
    std::vector<TargetPose> poses;
    for (int k = 0; k < count; ++k) {
        const double phi = 2 * std::numbers::pi * k / count;
        poses.push_back(TargetPose{c.centre + c.radius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0), Eigen::Vector3d(0, 0, 1)});
    }
    return poses;
}

/// `count` of `poses` evenly spread over the list (all when there are fewer).
std::vector<TargetPose> spread(const std::vector<TargetPose>& poses, int count)
{
    if (static_cast<int>(poses.size()) <= count)
        return poses;
    std::vector<TargetPose> some;
    for (int k = 0; k < count; ++k)
        some.push_back(poses[static_cast<std::size_t>(k) * poses.size() / static_cast<std::size_t>(count)]);
    return some;
}

/// One region of the task: its poses and map (circle: N radial samples; else 3 rows per pose).
struct RegionMap {
    const TaskRegion* region = nullptr;
    std::vector<TargetPose> poses;
    Eigen::MatrixXd map;
    double rowsPerSample = 1; ///< circle 1, 3-D 3: the criterion is per radial sample / per pose
};

std::expected<RegionMap, SolverError> regionMap(const model::MachineGeometry& g, const TaskRegion& region)
{
    RegionMap r;
    r.region = &region;
    auto poses = taskRegionPoses(g, region);
    if (!poses)
        return std::unexpected(poses.error());
    r.poses = std::move(*poses);
    auto map = region.kind == TaskRegion::Kind::Circle ? circleTaskMap(g, region.circle) : rigidTaskMap(g, r.poses);
    if (!map)
        return std::unexpected(map.error());
    r.map = std::move(*map);
    r.rowsPerSample = region.kind == TaskRegion::Kind::Circle ? 1 : 3;
    return r;
}

/// What the task plan and its bound work on: the task's regions and stacked map, the candidate
/// pool with both stages' blocks on the pool's identifiable subspaces, and the noise variances.
struct TaskSetup {
    std::vector<TaskRegion> regions;
    std::vector<RegionMap> maps; // pointing into `regions`
    Eigen::MatrixXd taskMap;     // rows × 47, scaled so that φ is the weighted mean of the regions'
    CandidatePool pool;
    Eigen::MatrixXd legs, platform, V1, V2;
    double vb = 0, va = 0;       // variances of the ball-bar and actuator noise (µm²)
};

std::expected<std::unique_ptr<TaskSetup>, SolverError> taskSetup(const model::MachineGeometry& g, const PlanOptions& o)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    const auto cancelled = [&o]() { return o.cancel && o.cancel->load(); };
    auto setup = std::make_unique<TaskSetup>();
    // The task: its regions' maps stacked, each scaled by √(wᵢ / (Σw · samplesᵢ)), so that the
    // criterion is the weighted mean of the regions' mean variances.
    std::vector<TaskRegion>& regions = setup->regions;
    regions = o.task.regions;
    if (regions.empty()) {
        regions.emplace_back();
        regions.back().circle = o.task.circle;
    }
    std::vector<RegionMap>& maps = setup->maps;
    double weights = 0;
    Index rows = 0;
    std::vector<TargetPose> near;
    for (const TaskRegion& region : regions) {
        if (const std::string why = region.validate(); !why.empty())
            return std::unexpected(SolverError{"task: " + why});
        auto m = regionMap(g, region);
        if (!m)
            return std::unexpected(SolverError{"task: " + m.error().message});
        weights += region.weight;
        rows += m->map.rows();
        if (o.task.nearCandidates > 0)
            for (const double bar : planBars(o)) { // projected onto each bar's sphere
                PlanOptions sphere = o;
                sphere.radius = bar;
                for (const TargetPose& p : nearTaskPoses(sphere, spread(m->poses, o.task.nearCandidates)))
                    near.push_back(p);
            }
        maps.push_back(std::move(*m));
    }
    MatrixXd& taskMap = setup->taskMap;
    taskMap.resize(rows, model::kParameterCount);
    Index row = 0;
    for (const RegionMap& m : maps) {
        const double samples = static_cast<double>(m.map.rows()) / m.rowsPerSample;
        taskMap.middleRows(row, m.map.rows()) = std::sqrt(m.region->weight / (weights * samples)) * m.map;
        row += m.map.rows();
    }
    auto pool = candidatePool(g, o, near);
    if (!pool)
        return std::unexpected(pool.error());
    setup->pool = std::move(*pool);

    // Both stages' blocks of every candidate (Prediction's linearisation), on the identifiable
    // subspaces of the pool.
    const model::Machine nominal{g, {}};
    const Index n = setup->pool.rows.rows();
    setup->legs.resize(3 * n, model::kLegCount);
    setup->platform.resize(3 * n, model::kStage1Count);
    for (Index k = 0; k < n; ++k) {
        if (k % 64 == 0 && cancelled())
            return std::unexpected(kCancelled);
        const PoseLinearisation p = linearisePose(nominal, setup->pool.readings[static_cast<std::size_t>(k)], o.centre);
        setup->legs.middleRows(3 * k, 3) = p.legs;
        setup->platform.middleRows(3 * k, 3) = p.platform;
    }
    setup->V1 = identifiableBasis(setup->pool.rows);
    setup->V2 = identifiableBasis(setup->legs);
    const double third = o.task.noise.model == NoiseModel::Gaussian ? 1.0 : 1.0 / 3.0;
    setup->vb = o.task.noise.ballbarUm * o.task.noise.ballbarUm * third;
    setup->va = o.task.noise.actuatorUm * o.task.noise.actuatorUm * third;
    return setup;
}

/// The continuous relaxation of the task criterion (taskCriterionBound): its weights after at
/// most `maxIterations` steps of the multiplicative algorithm, and the bound reached.
std::expected<Eigen::VectorXd, SolverError> relaxedWeights(const TaskSetup& s, const PlanOptions& o, int maxIterations,
                                                           TaskCriterionBound& bound)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    const Index n = s.pool.rows.rows(), L1 = s.V1.cols(), L2 = s.V2.cols(), D = L1 + L2;
    // Every candidate's observations of the reduced parameters (θ₁ = V₁ᵀδ₁, θ_L = V₂ᵀδ_L),
    // whitened: the bar length a_k θ₁ + ε_b and the actuator readings P_k θ₁ + B_k θ_L + ε_a.
    MatrixXd X = MatrixXd::Zero(4 * n, D);
    const MatrixXd a = s.pool.rows * s.V1, P = s.platform * s.V1, B = s.legs * s.V2;
    for (Index k = 0; k < n; ++k) {
        X.block(4 * k, 0, 1, L1) = a.row(k) / std::sqrt(s.vb);
        X.block(4 * k + 1, 0, 3, L1) = P.middleRows(3 * k, 3) / std::sqrt(s.va);
        X.block(4 * k + 1, L1, 3, L2) = B.middleRows(3 * k, 3) / std::sqrt(s.va);
    }
    MatrixXd T(s.taskMap.rows(), D);
    T << s.taskMap.leftCols(model::kStage1Count) * s.V1, s.taskMap.rightCols(model::kLegCount) * s.V2;
    const MatrixXd W = T.transpose() * T;
    // min tr(W M(w)⁻¹), M(w) = Σ w_k X_kᵀX_k, w ≥ 0, Σ w = points, by the multiplicative
    // algorithm w_k ← w_k √(d_k / φ) (normalised), d_k = tr(X_k M⁻¹ W M⁻¹ X_kᵀ) = −∂φ/∂w_k:
    // φ is convex, so φ(w*) ≥ φ(w) + ∇φ·(w* − w) = 2 φ(w) − Σ w*_k d_k ≥ 2 φ(w) − points · max d_k.
    const double points = o.points;
    Eigen::VectorXd w = Eigen::VectorXd::Constant(n, points / static_cast<double>(n)), d(n);
    MatrixXd WX(4 * n, D), Y(4 * n, D);
    for (int it = 0; it < maxIterations; ++it) {
        if (o.cancel && o.cancel->load())
            return std::unexpected(kCancelled);
        for (Index k = 0; k < n; ++k)
            WX.middleRows(4 * k, 4) = std::sqrt(w[k]) * X.middleRows(4 * k, 4);
        const MatrixXd M = WX.transpose() * WX;
        const Eigen::LDLT<MatrixXd> ldlt(M);
        if (ldlt.info() != Eigen::Success || !ldlt.isPositive())
            return std::unexpected(SolverError{"the candidate pool does not identify the task's parameters"});
        const MatrixXd Minv = ldlt.solve(MatrixXd::Identity(D, D));
        const double phi = (W * Minv).trace();
        const MatrixXd Z = Minv * W * Minv;
        Y.noalias() = X * Z;
        for (Index k = 0; k < n; ++k)
            d[k] = Y.middleRows(4 * k, 4).cwiseProduct(X.middleRows(4 * k, 4)).sum();
        bound.iterations = it + 1;
        bound.relaxedUm2 = phi;
        bound.lowerUm2 = std::max(bound.lowerUm2, 2 * phi - points * d.maxCoeff());
        if (bound.relaxedUm2 - bound.lowerUm2 <= 1e-3 * bound.relaxedUm2)
            break;
        const Eigen::VectorXd r = w.cwiseProduct(d.cwiseSqrt());
        w = points * r / r.sum();
    }
    bound.support = static_cast<int>((w.array() > 0.01).count());
    return w;
}

/// Small moves of a plan pose on its own ball-bar sphere (the refinement's candidates): the tip
/// turned about the centre by `step` towards six directions (tool kept), and the tool turned by
/// `step` towards six directions (tip kept); only moves on the upper hemisphere and within the
/// tilt limit (the pool's constraints; reachability is checked by the caller).
std::vector<TargetPose> poseMoves(const PlanOptions& o, const TargetPose& pose, double bar, double step)
{
    std::vector<TargetPose> moves;
    const double tiltMax = o.tiltLimitDeg * model::kRadPerDeg;
    const Eigen::Vector3d d = (pose.q - o.centre).normalized();
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitZ().cross(d);
    e1 = e1.norm() < 1e-9 ? Eigen::Vector3d::UnitX() : e1.normalized();
    const Eigen::Vector3d e2 = d.cross(e1);
    const Eigen::Vector3d w = pose.w.normalized(), f1 = w.unitOrthogonal(), f2 = w.cross(f1);
    for (int k = 0; k < 6; ++k) {
        const double psi = k * std::numbers::pi / 3;
        const Eigen::Vector3d dk = (std::cos(step) * d + std::sin(step) * (std::cos(psi) * e1 + std::sin(psi) * e2)).normalized();
        if (dk.z() >= 0)
            moves.push_back(TargetPose{o.centre + bar * dk, pose.w});
        const Eigen::Vector3d wk = (std::cos(step) * w + std::sin(step) * (std::cos(psi) * f1 + std::sin(psi) * f2)).normalized();
        if (std::acos(std::clamp(wk.z(), -1.0, 1.0)) <= tiltMax + 1e-12)
            moves.push_back(TargetPose{pose.q, wk});
    }
    return moves;
}

/// The continuous refinement of a task plan chosen from the pool: each pose in turn is replaced
/// by the best of its small moves (poseMoves; reachable, and observing nothing outside the pool's
/// identifiable subspaces, so that the criterion stays the one the plan's identification has)
/// when that lowers the criterion; rounds repeat with the step halved after a round that gained
/// less than 0.01 %, down to 1/32 of TaskOptions::refineStepDeg. The criterion of each move is
/// the exchange's low-rank one on a set of the plan's poses and their moves.
struct Refined {
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings;
    std::vector<double> bars;
    double criterionUm2 = 0;
    int moves = 0, rounds = 0;
};

std::expected<Refined, SolverError> refineTaskPlan(const model::MachineGeometry& g, const PlanOptions& o, const TaskSetup& s,
                                                   Refined plan)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    const model::Machine nominal{g, {}};
    const MatrixXd t1 = s.taskMap.leftCols(model::kStage1Count) * s.V1, tl = s.taskMap.rightCols(model::kLegCount) * s.V2;
    const Index L1 = s.V1.cols(), L2 = s.V2.cols();
    const auto n = static_cast<Index>(plan.poses.size());
    double step = o.task.refineStepDeg * model::kRadPerDeg;
    const double minStep = step / 32 * (1 - 1e-9);
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings;
    std::vector<double> bars;
    std::vector<Index> first(static_cast<std::size_t>(n)), count(static_cast<std::size_t>(n));
    MatrixXd a, b, p;
    while (step >= minStep && plan.rounds < o.task.refineRounds) {
        if (o.cancel && o.cancel->load())
            return std::unexpected(kCancelled);
        ++plan.rounds;
        poses = plan.poses;
        readings = plan.readings;
        bars = plan.bars;
        for (Index i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            first[k] = static_cast<Index>(poses.size());
            for (const TargetPose& m : poseMoves(o, plan.poses[k], plan.bars[k], step))
                if (const auto r = reachable(g, m)) {
                    poses.push_back(m);
                    readings.push_back(*r);
                    bars.push_back(plan.bars[k]);
                }
            count[k] = static_cast<Index>(poses.size()) - first[k];
        }
        const auto m = static_cast<Index>(poses.size());
        a.resize(m, L1);
        b.resize(3 * m, L2);
        p.resize(3 * m, L1);
        std::vector<bool> outside(static_cast<std::size_t>(m), false);
        for (Index j = 0; j < m; ++j) {
            const PoseLinearisation l = linearisePose(nominal, readings[static_cast<std::size_t>(j)], o.centre);
            a.row(j) = l.stage1 * s.V1;
            b.middleRows(3 * j, 3) = l.legs * s.V2;
            p.middleRows(3 * j, 3) = l.platform * s.V1;
            // A move that observes a direction no pool pose does would change the plan's rank.
            const double r1 = (l.stage1 - a.row(j) * s.V1.transpose()).norm(), r2 = (l.legs - b.middleRows(3 * j, 3) * s.V2.transpose()).norm();
            outside[static_cast<std::size_t>(j)] = r1 > 1e-6 * l.stage1.norm() || r2 > 1e-6 * l.legs.norm();
        }
        TaskExchange x(a, b, p, t1, tl, s.vb, s.va, 1);
        std::vector<int> chosen(static_cast<std::size_t>(n));
        for (Index i = 0; i < n; ++i)
            chosen[static_cast<std::size_t>(i)] = static_cast<int>(i);
        if (!x.reset(chosen))
            return std::unexpected(SolverError{"the task plan's refinement lost the pool's parameters"});
        const double before = x.criterion();
        double current = before;
        for (Index i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if (count[k] == 0 || !x.remove(chosen[k]))
                continue;
            const Eigen::VectorXd phi = x.criterionWithRange(first[k], count[k], &outside);
            Index best = -1;
            double bestPhi = current * (1.0 - 1e-9);
            for (Index j = 0; j < count[k]; ++j)
                if (!outside[static_cast<std::size_t>(first[k] + j)] && phi[j] < bestPhi) {
                    bestPhi = phi[j];
                    best = j;
                }
            if (best < 0) {
                x.add(chosen[k]);
                continue;
            }
            chosen[k] = static_cast<int>(first[k] + best);
            x.add(chosen[k]);
            current = bestPhi;
            ++plan.moves;
        }
        for (Index i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const auto c = static_cast<std::size_t>(chosen[k]);
            plan.poses[k] = poses[c];
            plan.readings[k] = readings[c];
            plan.bars[k] = bars[c];
        }
        plan.criterionUm2 = x.criterion();
        if (!(plan.criterionUm2 < before * (1 - 1e-4)))
            step /= 2;
    }
    return plan;
}

std::expected<MeasurementPlan, SolverError> taskPlan(const model::MachineGeometry& g, const PlanOptions& o)
{
    using Eigen::Index;
    using Eigen::MatrixXd;
    const auto cancelled = [&o]() { return o.cancel && o.cancel->load(); };
    auto setup = taskSetup(g, o);
    if (!setup)
        return std::unexpected(setup.error());
    const CandidatePool* pool = &(*setup)->pool;
    const std::vector<RegionMap>& maps = (*setup)->maps;
    const MatrixXd &taskMap = (*setup)->taskMap, &legs = (*setup)->legs, &platform = (*setup)->platform;
    const MatrixXd &V1 = (*setup)->V1, &V2 = (*setup)->V2;
    auto start = dOptimalChoice(pool->rows, o);
    if (!start)
        return std::unexpected(start.error());
    std::vector<int> chosen = std::move(*start);
    const Index n = pool->rows.rows();
    TaskExchange x(pool->rows * V1, legs * V2, platform * V1, taskMap.leftCols(model::kStage1Count) * V1,
                   taskMap.rightCols(model::kLegCount) * V2, (*setup)->vb, (*setup)->va, 1);
    if (!x.reset(chosen))
        return std::unexpected(SolverError{"the D-optimal start of the task plan does not identify the pool's parameters"});
    TaskFigures figures;
    figures.startCriterionUm2 = x.criterion();
    double current = figures.startCriterionUm2;
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    for (const int c : chosen)
        used[static_cast<std::size_t>(c)] = true;
    for (int pass = 0; pass < o.task.maxPasses; ++pass) {
        bool improved = false;
        ++figures.passes;
        for (int& c : chosen) {
            if (cancelled())
                return std::unexpected(kCancelled);
            if (!x.remove(c))
                continue;
            const Eigen::VectorXd phi = x.criterionWithEach(used); // c itself is still marked used
            Index best = -1;
            double bestPhi = current * (1.0 - 1e-9);
            for (Index j = 0; j < n; ++j)
                if (!used[static_cast<std::size_t>(j)] && phi[j] < bestPhi) {
                    bestPhi = phi[j];
                    best = j;
                }
            if (best < 0) {
                x.add(c);
                continue;
            }
            x.add(static_cast<int>(best));
            used[static_cast<std::size_t>(c)] = false;
            used[static_cast<std::size_t>(best)] = true;
            c = static_cast<int>(best);
            current = bestPhi;
            ++figures.exchanges;
            improved = true;
        }
        if (!improved)
            break;
    }
    figures.criterionUm2 = figures.poolCriterionUm2 = x.criterion();
    MeasurementPlan plan = planOf(*pool, chosen);
    if (o.task.refineRounds > 0) {
        auto refined = refineTaskPlan(g, o, **setup, Refined{plan.poses, plan.readings, plan.barLengths, figures.criterionUm2, 0, 0});
        if (!refined)
            return std::unexpected(refined.error());
        plan.poses = std::move(refined->poses);
        plan.readings = std::move(refined->readings);
        plan.barLengths = std::move(refined->bars);
        figures.criterionUm2 = refined->criterionUm2;
        figures.refinedMoves = refined->moves;
        figures.refineRounds = refined->rounds;
    }
    PredictionOptions prediction;
    prediction.noise = o.task.noise;
    prediction.bounds = o.task.bounds;
    prediction.circle = o.task.circle;
    const auto predicted = predictAccuracy(g, plan.readings, o.centre, prediction);
    if (!predicted)
        return std::unexpected(SolverError{"task prediction: " + predicted.error().message});
    figures.gMedianUm = predicted->gMedianUm;
    figures.gP95Um = predicted->gP95Um;
    for (const RegionMap& m : maps) {
        TaskRegionFigures f;
        f.kind = m.region->kind;
        f.weight = m.region->weight;
        f.poses = static_cast<int>(m.poses.size());
        const auto v = taskVariance(g, plan.readings, o.centre, m.map, o.task.noise, {});
        if (!v)
            return std::unexpected(SolverError{"task prediction: " + v.error().message});
        f.criterionUm2 = v->noiseUm2 * m.rowsPerSample;
        if (m.region->kind == TaskRegion::Kind::Circle) {
            prediction.circle = m.region->circle;
            const auto p = predictAccuracy(g, plan.readings, o.centre, prediction);
            if (!p)
                return std::unexpected(SolverError{"task prediction: " + p.error().message});
            f.medianUm = p->gMedianUm;
            f.p95Um = p->gP95Um;
        } else {
            const auto p = predictRigidError(g, plan.readings, o.centre, m.map, prediction);
            if (!p)
                return std::unexpected(SolverError{"task prediction: " + p.error().message});
            f.medianUm = p->medianUm;
            f.p95Um = p->p95Um;
        }
        figures.regions.push_back(f);
    }
    plan.task = figures;
    return plan;
}

} // namespace

std::expected<TaskCriterionBound, SolverError> taskCriterionBound(const model::MachineGeometry& g, const PlanOptions& o,
                                                                  int maxIterations)
{
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    if (!(o.task.noise.ballbarUm > 0 && o.task.noise.actuatorUm > 0))
        return std::unexpected(SolverError{"the task criterion's bound needs ball-bar and actuator noise above zero"});
    if (maxIterations < 1)
        return std::unexpected(SolverError{"the bound needs at least one iteration"});
    auto setup = taskSetup(g, o);
    if (!setup)
        return std::unexpected(setup.error());
    TaskCriterionBound bound;
    if (auto w = relaxedWeights(**setup, o, maxIterations, bound); !w)
        return std::unexpected(w.error());
    return bound;
}

std::string TaskRegion::validate() const
{
    if (!(weight > 0 && std::isfinite(weight)))
        return fmt::format("a task region's weight must be positive (got {:g})", weight);
    switch (kind) {
    case Kind::Circle:
        return circle.validate();
    case Kind::Box:
        if (!boxMin.allFinite() || !boxMax.allFinite() || !(boxMin.array() < boxMax.array()).all())
            return "the task box's corners must be finite with min < max on every axis";
        if (!(boxTiltDeg >= 0 && boxTiltDeg <= 80))
            return fmt::format("the task box's tilt must be in [0, 80]° (got {:g})", boxTiltDeg);
        break;
    case Kind::Poses:
        if (poses.empty())
            return "the task's tool path has no points";
        break;
    }
    if (samples < 3 || samples > 2000)
        return fmt::format("a task region is sampled to 3–2000 poses (got {})", samples);
    return {};
}

std::expected<std::vector<TargetPose>, SolverError> taskRegionPoses(const model::MachineGeometry& g, const TaskRegion& region)
{
    std::vector<TargetPose> poses;
    switch (region.kind) {
    case TaskRegion::Kind::Circle:
        return circleTaskPoses(region.circle, region.circle.points);
    case TaskRegion::Kind::Box: {
        std::mt19937_64 rng(region.seed);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const double tiltMax = region.boxTiltDeg * model::kRadPerDeg;
        for (int attempts = 0; static_cast<int>(poses.size()) < region.samples && attempts < 20 * region.samples; ++attempts) {
            Eigen::Vector3d q;
            for (int i = 0; i < 3; ++i)
                q[i] = region.boxMin[i] + (region.boxMax[i] - region.boxMin[i]) * u01(rng);
            const double tau = tiltMax * std::sqrt(u01(rng)), psi = 2 * std::numbers::pi * u01(rng);
            const TargetPose pose{q, Eigen::Vector3d(std::sin(tau) * std::cos(psi), std::sin(tau) * std::sin(psi), std::cos(tau))};
            if (reachable(g, pose))
                poses.push_back(pose);
        }
        break;
    }
    case TaskRegion::Kind::Poses:
        for (const TargetPose& pose : region.poses)
            if (reachable(g, pose))
                poses.push_back(pose);
        poses = spread(poses, region.samples);
        break;
    }
    if (poses.size() < 3)
        return std::unexpected(SolverError{fmt::format("the task region has {} poses within the machine's limits (at least 3)", poses.size())});
    return poses;
}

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
    for (const double bar : bars)
        if (!(bar > 0 && bar <= 1000))
            return fmt::format("a bar length must be in (0, 1000] mm (got {:g})", bar);
    if (kind == PlanKind::Paper && planBars(*this).size() > 1)
        return "several bars need the optimal or the task plan: the paper plan lies on one sphere";
    if (kind != PlanKind::Paper && candidates < 2 * points)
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

std::vector<double> planBars(const PlanOptions& o)
{
    std::vector<double> bars = o.bars.empty() ? std::vector<double>{o.radius} : o.bars;
    std::sort(bars.begin(), bars.end());
    bars.erase(std::unique(bars.begin(), bars.end()), bars.end());
    return bars;
}

void attachPlanBars(const MeasurementPlan& plan, model::MeasurementSession& session)
{
    if (!plan.bars || plan.barLengths.size() != session.measurements.size())
        return;
    session.nominalLength = plan.barLengths.front();
    for (std::size_t k = 0; k < session.measurements.size(); ++k)
        session.measurements[k].barNominalMm = plan.barLengths[k];
}

namespace {

std::expected<MeasurementPlan, SolverError> planOnBars(const model::MachineGeometry& g, const PlanOptions& o)
{
    auto plan = o.kind == PlanKind::Paper ? paperPlan(g, o) : o.kind == PlanKind::Optimal ? optimalPlan(g, o) : taskPlan(g, o);
    if (plan && plan->barLengths.empty())
        plan->barLengths.assign(plan->poses.size(), o.radius);
    return plan;
}

/// Several bars: the best plan on one of them against the plan across all of them, by the
/// predicted p95 of G (the task options' noise and bounds, the default circular test).
std::expected<MeasurementPlan, SolverError> choosePlanOverBars(const model::MachineGeometry& g, const PlanOptions& o)
{
    PredictionOptions prediction;
    prediction.noise = o.task.noise;
    prediction.bounds = o.task.bounds;
    BarChoice choice;
    choice.offeredMm = planBars(o);
    std::optional<MeasurementPlan> single;
    std::optional<SolverError> firstError;
    for (const double bar : choice.offeredMm) {
        PlanOptions one = o;
        one.bars.clear();
        one.radius = bar;
        auto plan = planOnBars(g, one);
        if (!plan) {
            if (plan.error().message == kCancelled.message)
                return plan;
            if (!firstError)
                firstError = SolverError{fmt::format("on the {:g} mm bar: {}", bar, plan.error().message)};
            continue; // this bar's sphere does not hold the plan
        }
        const auto p = predictAccuracy(g, plan->readings, o.centre, prediction);
        if (!p)
            return std::unexpected(SolverError{"bar choice prediction: " + p.error().message});
        if (!single || p->gP95Um < choice.singleGP95Um) {
            single = std::move(*plan);
            choice.singleBarMm = bar;
            choice.singleGMedianUm = p->gMedianUm;
            choice.singleGP95Um = p->gP95Um;
        }
    }
    auto multi = planOnBars(g, o);
    if (!multi && multi.error().message == kCancelled.message)
        return multi;
    if (multi) {
        const auto p = predictAccuracy(g, multi->readings, o.centre, prediction);
        if (!p)
            return std::unexpected(SolverError{"bar choice prediction: " + p.error().message});
        choice.multiGMedianUm = p->gMedianUm;
        choice.multiGP95Um = p->gP95Um;
        choice.multiBar = !single || p->gP95Um < choice.singleGP95Um;
    } else if (!single) {
        return std::unexpected(firstError ? *firstError : multi.error());
    }
    MeasurementPlan kept = choice.multiBar ? std::move(*multi) : std::move(*single);
    kept.bars = choice;
    return kept;
}

} // namespace

std::expected<MeasurementPlan, SolverError> planMeasurements(const model::MachineGeometry& g, const PlanOptions& o)
{
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    PlanOptions one = o;
    if (const auto bars = planBars(o); bars.size() == 1) {
        one.radius = bars.front();
        one.bars.clear();
    }
    auto plan = planBars(one).size() > 1 ? choosePlanOverBars(g, one) : planOnBars(g, one);
    if (!plan)
        return plan;
    plan->indices = observability(g, plan->readings, o.centre);
    return plan;
}

} // namespace hc::solver
