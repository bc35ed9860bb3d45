#include "solver/CalibrationComparison.h"

#include "model/Units.h"
#include "solver/NumericalRank.h"
#include "solver/Prediction.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace hc::solver {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct PseudoInverse {
    MatrixXd pinv;
    int rank = 0;
};

/// Minimum-norm pseudo-inverse with the identification's rank rule (analysis.md).
PseudoInverse pseudoInverse(const MatrixXd& J, double tolerance)
{
    const Eigen::JacobiSVD<MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VectorXd s = svd.singularValues();
    PseudoInverse p;
    p.rank = s.size() > 0 && s[0] > 0 ? numericalRank(s, tolerance) : 0;
    p.pinv = svd.matrixV().leftCols(p.rank) * s.head(p.rank).cwiseInverse().asDiagonal() * svd.matrixU().leftCols(p.rank).transpose();
    return p;
}

/// ∂(tool tip)/∂(47 errors) in µm per arcsec / µm at `machine`'s errors (the legs and the
/// ball-bar centre do not move the tip).
Eigen::Matrix<double, 3, model::kParameterCount> tipJacobian(const model::Machine& machine, const model::JointReadings& r)
{
    Eigen::Matrix<double, 3, model::kParameterCount> F = Eigen::Matrix<double, 3, model::kParameterCount>::Zero();
    F.leftCols<model::kSerialCount>() = model::serialParameterJacobian(machine, r).topRows<3>() / model::kMmPerUm;
    return F;
}

/// ∂(actuator readings)/∂(47 errors) in µm per arcsec / µm at `machine`'s errors.
Eigen::Matrix<double, 3, model::kParameterCount> actuatorJacobian(const model::Machine& machine, const model::JointReadings& r)
{
    const PoseLinearisation p = linearisePose(machine, r, Vector3d::Zero());
    Eigen::Matrix<double, 3, model::kParameterCount> F = Eigen::Matrix<double, 3, model::kParameterCount>::Zero();
    F.leftCols<model::kSerialCount>() = p.platform.leftCols<model::kSerialCount>();
    F.rightCols<model::kLegCount>() = p.legs;
    return F;
}

/// Diagonal of F C Fᵀ.
VectorXd varianceOf(const MatrixXd& F, const MatrixXd& C)
{
    return (F * C).cwiseProduct(F).rowwise().sum();
}

/// A σ at rounding level (a quantity neither session can move) admits no difference.
double ratio(double difference, double sigma)
{
    return std::abs(difference) / std::max(sigma, 1e-9);
}

/// L with L Lᵀ = C for a symmetric positive semi-definite C.
MatrixXd squareRoot(const MatrixXd& C)
{
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(0.5 * (C + C.transpose()));
    return eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

/// One independent source of the difference: D += M z / s, z standard normal, s² = χ²_ν / ν the
/// ratio of its estimated σ̂² to the true one.
struct Source {
    MatrixXd M;
    int degreesOfFreedom = 0;
};

/// The `confidence` quantile of max |D| / σ over the rows of D.
double simultaneousBound(const std::vector<Source>& sources, const VectorXd& sigma, const ComparisonOptions& o)
{
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> normal;
    std::vector<double> maxima;
    maxima.reserve(static_cast<std::size_t>(o.draws));
    constexpr int kBatch = 250;
    const VectorXd inverse = sigma.cwiseMax(1e-9).cwiseInverse();
    for (int done = 0; done < o.draws; done += kBatch) {
        const int b = std::min(kBatch, o.draws - done);
        MatrixXd D = MatrixXd::Zero(sigma.size(), b);
        for (const Source& source : sources) {
            MatrixXd Z(source.M.cols(), b);
            for (int c = 0; c < b; ++c) {
                double scale = 1;
                if (source.degreesOfFreedom > 0) {
                    std::chi_squared_distribution<double> chi2(source.degreesOfFreedom);
                    scale = std::sqrt(source.degreesOfFreedom / std::max(chi2(rng), 1e-12));
                }
                for (Index i = 0; i < Z.rows(); ++i)
                    Z(i, c) = scale * normal(rng);
            }
            D += source.M * Z;
        }
        D = inverse.asDiagonal() * D;
        for (int c = 0; c < b; ++c)
            maxima.push_back(D.col(c).cwiseAbs().maxCoeff());
    }
    std::ranges::sort(maxima);
    const auto at = static_cast<std::size_t>(std::ceil(o.confidence * static_cast<double>(maxima.size()))) - 1;
    return maxima[std::min(at, maxima.size() - 1)];
}

ComparedQuantity summarise(const std::string& name, const std::vector<double>& difference, const std::vector<double>& sigma)
{
    ComparedQuantity q;
    q.name = name;
    double square = 0;
    for (std::size_t i = 0; i < difference.size(); ++i) {
        const double d = std::abs(difference[i]);
        q.maxUm = std::max(q.maxUm, d);
        square += d * d;
        q.maxSigmaUm = std::max(q.maxSigmaUm, sigma[i]);
        q.maxRatio = std::max(q.maxRatio, ratio(d, sigma[i]));
    }
    q.rmsUm = difference.empty() ? 0.0 : std::sqrt(square / static_cast<double>(difference.size()));
    return q;
}

} // namespace

std::expected<CalibrationCovariance, SolverError> linearisedCovariance(const model::MachineGeometry& g, const model::ErrorParameters& estimate,
                                                                       const model::MeasurementSession& session,
                                                                       const std::vector<int>& excludedRows, double rankTolerance)
{
    constexpr Index S1 = model::kStage1Count, L = model::kLegCount;
    std::vector<const model::Measurement*> used;
    for (std::size_t i = 0; i < session.measurements.size(); ++i)
        if (std::ranges::find(excludedRows, static_cast<int>(i) + 1) == excludedRows.end())
            used.push_back(&session.measurements[i]);
    const auto n = static_cast<Index>(used.size());
    if (n < 19)
        return std::unexpected(SolverError{fmt::format("{} poses used: too few to recompute the calibration's covariance (at least 19)", n)});

    const model::Machine machine{g, estimate};
    const Vector3d centre = session.centre + Vector3d(estimate.centre[0], estimate.centre[1], estimate.centre[2]) * model::kMmPerUm;
    MatrixXd J1(n, S1), J2(3 * n, L), Jp = MatrixXd::Zero(3 * n, S1);
    VectorXd r1(n), r2(3 * n);
    for (Index k = 0; k < n; ++k) {
        const model::Measurement& m = *used[static_cast<std::size_t>(k)];
        const model::JointReadings r = m.readings();
        const Vector3d q = model::forwardKinematics(machine, r).q;
        const Vector3d u = (q - centre).normalized();
        J1.row(k).head<model::kSerialCount>() = u.transpose() * model::serialParameterJacobian(machine, r).topRows<3>() / model::kMmPerUm;
        J1.row(k).tail<3>() = -u.transpose();
        r1[k] = ((q - centre).norm() - m.length) / model::kMmPerUm;
        const PoseLinearisation p = linearisePose(machine, r, session.centre);
        J2.middleRows(3 * k, 3) = p.legs;
        Jp.middleRows(3 * k, 3) = p.platform;
        r2.segment(3 * k, 3) = (model::actuatorReadings(machine, r) - m.actuators) / model::kMmPerUm;
    }
    if (!J1.allFinite() || !J2.allFinite() || !r1.allFinite() || !r2.allFinite())
        return std::unexpected(SolverError{"the calibration's session does not linearise at its estimate (values that are not finite)"});
    const PseudoInverse p1 = pseudoInverse(J1, rankTolerance);
    const PseudoInverse p2 = pseudoInverse(J2, rankTolerance);
    CalibrationCovariance c;
    c.poses = static_cast<int>(n);
    c.stage1Rank = p1.rank;
    c.stage2Rank = p2.rank;
    c.sigmaHat1Um = n > p1.rank ? std::sqrt(r1.squaredNorm() / static_cast<double>(n - p1.rank)) : 0.0;
    c.sigmaHat2Um = 3 * n > p2.rank ? std::sqrt(r2.squaredNorm() / static_cast<double>(3 * n - p2.rank)) : 0.0;

    // e = S u with u = [ε_b (n), ε_a (3n)]: e₁ = −J₁⁺ ε_b, e_L = −J₂⁺ (J_p e₁ + ε_a).
    MatrixXd S = MatrixXd::Zero(model::kParameterCount, 4 * n);
    S.topLeftCorner(S1, n) = -p1.pinv;
    S.bottomLeftCorner(L, n) = p2.pinv * Jp * p1.pinv;
    S.bottomRightCorner(L, 3 * n) = -p2.pinv;
    c.degreesOfFreedom1 = static_cast<int>(n) - p1.rank;
    c.degreesOfFreedom2 = 3 * static_cast<int>(n) - p2.rank;
    c.fromBallbar = c.sigmaHat1Um * c.sigmaHat1Um * S.leftCols(n) * S.leftCols(n).transpose();
    c.fromActuators = c.sigmaHat2Um * c.sigmaHat2Um * S.rightCols(3 * n) * S.rightCols(3 * n).transpose();
    c.covariance = c.fromBallbar + c.fromActuators;
    return c;
}

std::string WorkspaceGrid::validate() const
{
    if (!centre.allFinite() || !halfSizeMm.allFinite() || (halfSizeMm.array() < 0).any())
        return "the workspace grid needs a finite centre and half sizes that are not negative";
    if (nx < 1 || ny < 1 || nz < 1 || nx > 50 || ny > 50 || nz > 50)
        return fmt::format("the workspace grid takes 1 to 50 points per axis (got {} × {} × {})", nx, ny, nz);
    if (!(tiltDeg >= 0 && tiltDeg <= 60))
        return fmt::format("the workspace grid's tilt must be in [0, 60]° (got {:g})", tiltDeg);
    return {};
}

std::vector<model::JointReadings> workspacePoses(const model::MachineGeometry& g, const WorkspaceGrid& grid)
{
    std::vector<model::JointReadings> poses;
    const model::Machine nominal{g, {}};
    const double t = grid.tiltDeg / model::kDegPerRad;
    std::vector<Vector3d> approaches{Vector3d(0, 0, 1)};
    if (grid.tiltDeg > 0)
        for (const auto& [cx, cy] : {std::pair{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}})
            approaches.emplace_back(std::sin(t) * cx, std::sin(t) * cy, std::cos(t));
    const auto step = [](int count, double half, int i) { return count == 1 ? 0.0 : -half + 2 * half * i / (count - 1); };
    for (int iz = 0; iz < grid.nz; ++iz)
        for (int iy = 0; iy < grid.ny; ++iy)
            for (int ix = 0; ix < grid.nx; ++ix) {
                const Vector3d q = grid.centre + Vector3d(step(grid.nx, grid.halfSizeMm.x(), ix), step(grid.ny, grid.halfSizeMm.y(), iy),
                                                          step(grid.nz, grid.halfSizeMm.z(), iz));
                for (const Vector3d& w : approaches) {
                    const auto r = model::nominalInverseKinematics(g, q, w);
                    if (r && model::checkLimits(g, *r, model::actuatorReadings(nominal, *r)).empty())
                        poses.push_back(*r);
                }
            }
    return poses;
}

std::string ComparisonOptions::validate() const
{
    if (const std::string why = grid.validate(); !why.empty())
        return why;
    if (!(confidence >= 0.5 && confidence <= 0.9999))
        return fmt::format("the confidence must be in [0.5, 0.9999] (got {:g})", confidence);
    if (draws < 100 || draws > 100000)
        return fmt::format("the uncertainty draws must be in [100, 100000] (got {})", draws);
    if (!(rankTolerance > 0 && rankTolerance < 1))
        return fmt::format("the rank tolerance must be in (0, 1) (got {:g})", rankTolerance);
    return {};
}

std::expected<CalibrationComparisonResult, SolverError> compareCalibrations(const model::MachineGeometry& g, const ComparedCalibration& a,
                                                                            const ComparedCalibration& b, const ComparisonOptions& o)
{
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    if (model::mostImplausible(a.estimate) || model::mostImplausible(b.estimate))
        return std::unexpected(SolverError{"a calibration's estimate is beyond any kinematic error: it cannot be compared"});
    const std::vector<model::JointReadings> readings = workspacePoses(g, o.grid);
    const auto N = static_cast<Index>(readings.size());
    if (N < 3)
        return std::unexpected(SolverError{fmt::format("only {} poses of the workspace grid are reachable (at least 3)", N)});

    CalibrationComparisonResult result;
    result.confidence = o.confidence;
    auto ca = linearisedCovariance(g, a.estimate, a.session, a.excludedRows, o.rankTolerance);
    if (!ca)
        return std::unexpected(SolverError{"the first calibration: " + ca.error().message});
    auto cb = linearisedCovariance(g, b.estimate, b.session, b.excludedRows, o.rankTolerance);
    if (!cb)
        return std::unexpected(SolverError{"the second calibration: " + cb.error().message});
    result.covarianceA = std::move(*ca);
    result.covarianceB = std::move(*cb);

    const model::Machine ma{g, a.estimate}, mb{g, b.estimate}, nominal{g, {}};
    std::vector<Vector3d> tipsA, tipsB, nominalTips;
    MatrixXd FaA(3 * N, model::kParameterCount), FaB(3 * N, model::kParameterCount);
    MatrixXd FqA(3 * N, model::kParameterCount), FqB(3 * N, model::kParameterCount);
    result.poses.resize(static_cast<std::size_t>(N));
    for (Index k = 0; k < N; ++k) {
        const model::JointReadings& r = readings[static_cast<std::size_t>(k)];
        ComparisonPose& p = result.poses[static_cast<std::size_t>(k)];
        p.readings = r;
        p.tipMm = model::forwardKinematics(nominal, r).q;
        nominalTips.push_back(p.tipMm);
        tipsA.push_back(model::forwardKinematics(ma, r).q);
        tipsB.push_back(model::forwardKinematics(mb, r).q);
        p.actuatorDifferenceUm = (model::actuatorReadings(mb, r) - model::actuatorReadings(ma, r)) / model::kMmPerUm;
        FaA.middleRows(3 * k, 3) = actuatorJacobian(ma, r);
        FaB.middleRows(3 * k, 3) = actuatorJacobian(mb, r);
        FqA.middleRows(3 * k, 3) = tipJacobian(ma, r);
        FqB.middleRows(3 * k, 3) = tipJacobian(mb, r);
    }
    result.alignment = alignRigidly(tipsB, tipsA);
    result.rotationArcsec = Eigen::AngleAxisd(result.alignment.R).angle() / model::kRadPerArcsec;
    for (Index k = 0; k < N; ++k) {
        const auto i = static_cast<std::size_t>(k);
        result.poses[i].tipDifferenceUm = (result.alignment.R * tipsB[i] + result.alignment.t - tipsA[i]) / model::kMmPerUm;
    }
    result.alignment.rmsError /= model::kMmPerUm;
    result.alignment.maxError /= model::kMmPerUm;
    result.alignment.t /= model::kMmPerUm;

    // The alignment removes the rigid motions of the tip set: to first order the aligned
    // difference is the difference projected off G (3N × 6: translations, rotations about the
    // centroid), and so is its uncertainty.
    Vector3d centroid = Vector3d::Zero();
    for (const Vector3d& q : nominalTips)
        centroid += q;
    centroid /= static_cast<double>(N);
    MatrixXd G(3 * N, 6);
    for (Index k = 0; k < N; ++k) {
        const Vector3d d = nominalTips[static_cast<std::size_t>(k)] - centroid;
        Eigen::Matrix3d cross;
        cross << 0, d.z(), -d.y(), -d.z(), 0, d.x(), d.y(), -d.x(), 0; // ω × d = cross · ω
        G.block(3 * k, 0, 3, 3).setIdentity();
        G.block(3 * k, 3, 3, 3) = cross;
    }
    const MatrixXd Gpinv = (G.transpose() * G).inverse() * G.transpose();
    FqA -= G * (Gpinv * FqA);
    FqB -= G * (Gpinv * FqB);
    const VectorXd actuatorVariance = varianceOf(FaA, result.covarianceA.covariance) + varianceOf(FaB, result.covarianceB.covariance);
    const VectorXd tipVariance = varianceOf(FqA, result.covarianceA.covariance) + varianceOf(FqB, result.covarianceB.covariance);

    static constexpr std::array<const char*, 3> kActuators{"d1", "d2", "d3"}, kTip{"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
        std::vector<double> da, sa, dq, sq;
        for (Index k = 0; k < N; ++k) {
            ComparisonPose& p = result.poses[static_cast<std::size_t>(k)];
            p.actuatorSigmaUm[c] = std::sqrt(std::max(0.0, actuatorVariance[3 * k + c]));
            p.tipSigmaUm[c] = std::sqrt(std::max(0.0, tipVariance[3 * k + c]));
            da.push_back(p.actuatorDifferenceUm[c]);
            sa.push_back(p.actuatorSigmaUm[c]);
            dq.push_back(p.tipDifferenceUm[c]);
            sq.push_back(p.tipSigmaUm[c]);
        }
        const auto ci = static_cast<std::size_t>(c);
        result.actuators[ci] = summarise(kActuators[ci], da, sa);
        result.tip[ci] = summarise(kTip[ci], dq, sq);
    }
    // The bound under "the same machine": the actuator rows, then the aligned tip rows.
    MatrixXd MA(6 * N, model::kParameterCount), MB(6 * N, model::kParameterCount);
    MA << FaA, FqA;
    MB << FaB, FqB;
    VectorXd sigma(6 * N);
    sigma << actuatorVariance.cwiseMax(0.0).cwiseSqrt(), tipVariance.cwiseMax(0.0).cwiseSqrt();
    const CalibrationCovariance &qa = result.covarianceA, &qb = result.covarianceB;
    result.bound = simultaneousBound({{MA * squareRoot(qa.fromBallbar), qa.degreesOfFreedom1},
                                      {MA * squareRoot(qa.fromActuators), qa.degreesOfFreedom2},
                                      {MB * squareRoot(qb.fromBallbar), qb.degreesOfFreedom1},
                                      {MB * squareRoot(qb.fromActuators), qb.degreesOfFreedom2}},
                                     sigma, o);
    for (auto* group : {&result.actuators, &result.tip})
        for (ComparedQuantity& q : *group) {
            q.exceeds = q.maxRatio > result.bound;
            result.exceeds = result.exceeds || q.exceeds;
        }
    return result;
}

} // namespace hc::solver
