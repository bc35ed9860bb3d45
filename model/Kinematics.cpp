#include "model/Kinematics.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <numbers>

namespace hc::model {

namespace {

const double* serialData(const Machine& m) { return m.errors.serial.data(); }
const double* legData(const Machine& m) { return m.errors.legs.data(); }

bool allFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

/// Leg-length agreement at which parallel forward kinematics has converged (mm).
constexpr double kParallelTolerance = 1e-10;

ModelError invalid(std::string message) { return {ModelError::Code::InvalidInput, std::move(message)}; }

/// Space-frame screw axes of joints 1..k at the current configuration: direction
/// ω_k = A1 ⋯ A_{k−1} s_k through the point A1 ⋯ A_{k−1} s0_k.
struct CurrentAxes {
    std::array<Eigen::Vector3d, 5> direction;
    std::array<Eigen::Vector3d, 5> point;
    std::array<bool, 5> prismatic{};
};

CurrentAxes currentAxes(const std::array<JointMotion<double>, 5>& m, const std::array<RigidTransform<double>, 6>& frames, int joints)
{
    CurrentAxes c;
    for (int k = 0; k < joints; ++k) {
        const auto i = static_cast<std::size_t>(k);
        c.direction[i] = frames[i].R * m[i].axis.s;
        c.point[i] = frames[i].apply(m[i].axis.s0);
        c.prismatic[i] = m[i].axis.prismatic;
    }
    return c;
}

} // namespace

ToolPose forwardKinematics(const Machine& machine, const JointReadings& readings)
{
    const RigidTransform<double> t = toolPose(machine.geometry, serialData(machine), readings.data());
    return {t.p, t.R.col(2), t.R};
}

RigidTransform<double> platformPose(const Machine& machine, const JointReadings& readings)
{
    return hc::model::platformPose(machine.geometry, serialData(machine), readings.data());
}

Eigen::Vector3d actuatorReadings(const Machine& machine, const RigidTransform<double>& platform)
{
    Eigen::Vector3d d;
    for (int i = 0; i < 3; ++i)
        d[i] = actuatorReading(machine.geometry, platform, legData(machine), i);
    return d;
}

Eigen::Vector3d actuatorReadings(const Machine& machine, const JointReadings& readings)
{
    return actuatorReadings(machine, platformPose(machine, readings));
}

double wrapAngle(double angle)
{
    double a = std::remainder(angle, 2.0 * std::numbers::pi); // [−π, π]
    if (a <= -std::numbers::pi)
        a += 2.0 * std::numbers::pi;
    return a;
}

std::expected<JointReadings, ModelError> nominalInverseKinematics(const MachineGeometry& g,
                                                                  const Eigen::Vector3d& q,
                                                                  const Eigen::Vector3d& w,
                                                                  const IkOptions& options)
{
    if (!allFinite(q))
        return std::unexpected(invalid("tool position is not a finite number (NaN or infinity)"));
    if (!allFinite(w))
        return std::unexpected(invalid("approach vector is not a finite number (NaN or infinity)"));
    const double wn = w.norm();
    if (wn < 1e-12)
        return std::unexpected(invalid("approach vector is zero"));
    // Typed with six digits a unit vector is off by ~1e-5: accept that and normalise, refuse more.
    if (std::abs(wn - 1.0) > 1e-4)
        return std::unexpected(invalid(fmt::format("approach vector is not a unit vector (norm {:.9g})", wn)));
    const Eigen::Vector3d wu = w / wn;

    // Eq. 3–4: the wrist centre M depends on θ1, θ2, t3 only.
    const Eigen::Vector3d m = q - g.L2 * wu;
    const double mn = m.norm();
    if (!std::isfinite(mn))
        return std::unexpected(invalid("tool position is too large to be a machine position"));
    if (mn < 1e-9)
        return std::unexpected(ModelError{ModelError::Code::Unreachable,
                                          "wrist centre coincides with the central U joint"});
    const Eigen::Vector3d s3 = m / mn;
    if (s3.z() <= 0.0)
        return std::unexpected(ModelError{
            ModelError::Code::Unreachable,
            fmt::format("wrist centre z = {:.6g} mm is not in front of the base (z > 0 required)", m.z())});
    JointReadings j;
    j[T3] = mn - g.wristCentreHeight();
    // Eq. 6–7. With s3z > 0, cθ2 > 0, so atan2(−s3y, s3z) equals Atan2[−s3y/cθ2, s3z/cθ2].
    j[Theta2] = std::asin(std::clamp(s3.x(), -1.0, 1.0));
    j[Theta1] = std::atan2(-s3.y(), s3.z());

    // Eq. 9–11: ³w = R2ᵀ R1ᵀ w (R3 = I for the prismatic joint).
    const double c1 = std::cos(j[Theta1]), s1 = std::sin(j[Theta1]);
    const double c2 = std::cos(j[Theta2]), s2 = std::sin(j[Theta2]);
    Eigen::Matrix3d R1, R2;
    R1 << 1, 0, 0, 0, c1, -s1, 0, s1, c1;
    R2 << c2, 0, s2, 0, 1, 0, -s2, 0, c2;
    const Eigen::Vector3d w3 = (R1 * R2).transpose() * wu;
    const double sin5 = std::hypot(w3.x(), w3.y());
    double theta5 = std::atan2(sin5, w3.z());
    double theta4 = sin5 < 1e-12 ? options.preferredTheta4 : std::atan2(w3.y(), w3.x());
    if (options.branch == Branch::Negative && sin5 >= 1e-12) {
        theta5 = -theta5;
        theta4 += std::numbers::pi;
    }
    j[Theta4] = sin5 < 1e-12 ? theta4 : wrapAngle(theta4);
    j[Theta5] = theta5;
    return j;
}

namespace {

/// ∂(q, w)/∂readings from the joint motions at the readings, their chain frames (chainFrames()) and
/// the tool pose (q, w) they give.
Eigen::Matrix<double, 6, 5> jointJacobian(const std::array<JointMotion<double>, 5>& motions,
                                          const std::array<RigidTransform<double>, 6>& frames, const Eigen::Vector3d& q,
                                          const Eigen::Vector3d& w)
{
    const CurrentAxes c = currentAxes(motions, frames, 5);
    Eigen::Matrix<double, 6, 5> J;
    for (int k = 0; k < 5; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (c.prismatic[i]) {
            J.block<3, 1>(0, k) = c.direction[i];
            J.block<3, 1>(3, k).setZero();
        } else {
            J.block<3, 1>(0, k) = c.direction[i].cross(q - c.point[i]);
            J.block<3, 1>(3, k) = c.direction[i].cross(w);
        }
    }
    return J;
}

/// Tool tip (Eq. 13's q) and approach vector w = R e_z from the chain frames (Eq. 2).
Eigen::Vector3d toolTipOf(const MachineGeometry& g, const std::array<RigidTransform<double>, 6>& frames)
{
    return frames[5].apply(Eigen::Vector3d(0, 0, g.toolLengthFromBase()));
}
Eigen::Vector3d approachOf(const std::array<RigidTransform<double>, 6>& frames) { return frames[5].R.col(2); }

/// Platform pose (Eq. 12) from chain frames of which at least the first three are set.
RigidTransform<double> platformOf(const MachineGeometry& g, const std::array<RigidTransform<double>, 6>& frames)
{
    return {frames[3].R, frames[3].apply(Eigen::Vector3d(0, 0, g.L0))};
}

} // namespace

Eigen::Matrix<double, 6, 5> jointJacobian(const Machine& machine, const JointReadings& readings)
{
    const auto motions = jointMotions(machine.geometry, serialData(machine), readings.data());
    const auto frames = chainFrames(motions);
    return jointJacobian(motions, frames, toolTipOf(machine.geometry, frames), approachOf(frames));
}

Eigen::Matrix<double, 6, kSerialCount> serialParameterJacobian(const Machine& machine,
                                                               const JointReadings& readings)
{
    using Derivatives = Eigen::Matrix<double, kSerialCount, 1>;
    using AD = Eigen::AutoDiffScalar<Derivatives>;
    std::array<AD, kSerialCount> e;
    for (int i = 0; i < kSerialCount; ++i)
        e[static_cast<std::size_t>(i)] =
            AD(machine.errors.serial[static_cast<std::size_t>(i)], kSerialCount, i);
    const RigidTransform<AD> t = toolPose(machine.geometry, e.data(), readings.data());
    Eigen::Matrix<double, 6, kSerialCount> J;
    for (int r = 0; r < 3; ++r) {
        J.row(r) = t.p[r].derivatives().transpose();
        J.row(3 + r) = t.R(r, 2).derivatives().transpose();
    }
    return J;
}

Eigen::Matrix<double, 3, kLegCount> legParameterJacobian(const Machine& machine, const JointReadings& readings)
{
    using Derivatives = Eigen::Matrix<double, kLegCount, 1>;
    using AD = Eigen::AutoDiffScalar<Derivatives>;
    std::array<AD, kLegCount> e;
    for (int i = 0; i < kLegCount; ++i)
        e[static_cast<std::size_t>(i)] = AD(machine.errors.legs[static_cast<std::size_t>(i)], kLegCount, i);
    const RigidTransform<AD> pose = platformPose(machine, readings).cast<AD>();
    Eigen::Matrix<double, 3, kLegCount> J;
    for (int leg = 0; leg < 3; ++leg)
        J.row(leg) = actuatorReading(machine.geometry, pose, e.data(), leg).derivatives().transpose();
    return J;
}

std::vector<LimitViolation> checkLimits(const MachineGeometry& g, const JointReadings& readings,
                                        const Eigen::Vector3d& actuators)
{
    std::vector<LimitViolation> v;
    for (int i = 0; i < 3; ++i) {
        const double d = actuators[i];
        if (d < g.actuatorMin() || d > g.actuatorMax())
            v.push_back({fmt::format("d{}", i + 1), d, g.actuatorMin(), g.actuatorMax(),
                         d < g.actuatorMin() ? g.actuatorMin() - d : d - g.actuatorMax()});
    }
    const double t5 = readings[Theta5] * kDegPerRad;
    if (std::abs(t5) > g.wristLimitDeg)
        v.push_back({"theta5", t5, -g.wristLimitDeg, g.wristLimitDeg, std::abs(t5) - g.wristLimitDeg});
    return v;
}

namespace {

/// Gauss–Newton on the five readings from `seed` until the model's tool pose meets the target.
std::expected<IkSolution, ModelError> refineInverse(const Machine& machine, const Eigen::Vector3d& q, const Eigen::Vector3d& wt,
                                                    JointReadings x, const IkOptions& options)
{
    // Approach residuals are weighted by the tool length so both rows are in mm.
    const double wScale = machine.geometry.L2;
    // One evaluation of the joint motions an iteration gives the pose, its Jacobian and, at the
    // end, the actuator readings (the axes do not depend on the readings).
    const auto axes = actualAxes(machine.geometry, serialData(machine));
    IkSolution s;
    for (int it = 0; it <= options.maxIterations; ++it) {
        const auto motions = jointMotions(axes, serialData(machine), x.data());
        const auto frames = chainFrames(motions);
        const Eigen::Vector3d tip = toolTipOf(machine.geometry, frames);
        const Eigen::Vector3d approach = approachOf(frames);
        const Eigen::Vector3d dq = tip - q;
        const Eigen::Vector3d dw = approach - wt;
        s.positionError = dq.norm();
        s.approachError = dw.norm();
        s.iterations = it;
        if (s.positionError <= options.positionTolerance && s.approachError <= options.approachTolerance) {
            s.joints = x;
            s.joints[Theta4] = wrapAngle(x[Theta4]);
            s.actuators = actuatorReadings(machine, platformOf(machine.geometry, frames));
            s.violations = checkLimits(machine.geometry, s.joints, s.actuators);
            return s;
        }
        if (it == options.maxIterations)
            break;
        Eigen::Matrix<double, 6, 5> J = jointJacobian(motions, frames, tip, approach);
        J.bottomRows<3>() *= wScale;
        Eigen::Matrix<double, 6, 1> r;
        r << dq, wScale * dw;
        // Levenberg-style tiny damping keeps the step defined where θ4 is free (sin θ5 ≈ 0).
        Eigen::Matrix<double, 5, 5> N = J.transpose() * J;
        N.diagonal().array() += 1e-14 * N.diagonal().maxCoeff();
        x -= N.ldlt().solve(J.transpose() * r);
        if (!x.allFinite())
            break;
    }
    return std::unexpected(ModelError{
        ModelError::Code::NoConvergence,
        fmt::format("compensated inverse kinematics did not converge in {} iterations "
                    "(position error {:.3g} mm, approach error {:.3g})",
                    options.maxIterations, s.positionError, s.approachError)});
}

bool onBranch(const JointReadings& j, Branch branch)
{
    return branch == Branch::Positive ? j[Theta5] >= 0.0 : j[Theta5] < 0.0;
}

} // namespace

std::expected<IkSolution, ModelError> compensatedInverseKinematics(const Machine& machine,
                                                                   const Eigen::Vector3d& q,
                                                                   const Eigen::Vector3d& w,
                                                                   const IkOptions& options)
{
    const auto seed = nominalInverseKinematics(machine.geometry, q, w, options);
    if (!seed)
        return std::unexpected(seed.error());
    const Eigen::Vector3d wt = w.normalized();
    std::expected<IkSolution, ModelError> solution = std::unexpected(ModelError{});
    if (options.seedCorrection) {
        JointReadings start = *seed + *options.seedCorrection;
        solution = refineInverse(machine, q, wt, start, options);
        if (!solution || !onBranch(solution->joints, options.branch))
            solution = std::unexpected(ModelError{}); // start again from the nominal solution alone
    }
    if (!solution)
        solution = refineInverse(machine, q, wt, *seed, options);
    // Near sin θ5 ≈ 0 the errors decide θ4 and Newton may land on the mirrored solution
    // (θ4 + 180°, −θ5): start again from the mirror of that answer to keep the requested branch.
    if (solution && !onBranch(solution->joints, options.branch)) {
        JointReadings mirrored = solution->joints;
        mirrored[Theta4] += std::numbers::pi;
        mirrored[Theta5] = -mirrored[Theta5];
        if (auto again = refineInverse(machine, q, wt, mirrored, options); again && onBranch(again->joints, options.branch))
            solution = again;
    }
    if (solution) {
        solution->correction = solution->joints - *seed;
        solution->correction[Theta4] = wrapAngle(solution->correction[Theta4]);
    }
    return solution;
}

std::expected<ParallelSolution, ModelError> parallelForwardKinematics(const Machine& machine,
                                                                      const Eigen::Vector3d& actuators,
                                                                      const std::optional<Eigen::Vector3d>& seed,
                                                                      bool allowOutOfStroke)
{
    const MachineGeometry& g = machine.geometry;
    if (!actuators.allFinite())
        return std::unexpected(invalid("actuator readings are not finite numbers"));
    if (!allowOutOfStroke) {
        for (int i = 0; i < 3; ++i)
            if (actuators[i] < g.actuatorMin() - 1e-9 || actuators[i] > g.actuatorMax() + 1e-9)
                return std::unexpected(ModelError{
                    ModelError::Code::OutsideWorkspace,
                    fmt::format("actuator d{} = {:.6f} mm is outside its stroke [{:g}, {:g}] mm", i + 1,
                                 actuators[i], g.actuatorMin(), g.actuatorMax())});
    }
    JointReadings x = JointReadings::Zero();
    if (seed) {
        x.head<3>() = *seed;
    } else {
        // Near the reference pose d ≈ d0 + t3·L0/d0: a seed on the central axis.
        x[T3] = (actuators.mean() - g.d0) * g.d0 / g.L0;
    }

    // One evaluation of the central leg's joint motions gives the residual and, when it is not
    // yet small enough, the Jacobian at the same point.
    const auto axes = actualAxes(g, serialData(machine));
    struct Evaluation {
        std::array<JointMotion<double>, 5> motions;
        std::array<RigidTransform<double>, 6> frames;
        RigidTransform<double> pose;
        Eigen::Vector3d f;
    };
    auto evaluate = [&](const JointReadings& r) {
        Evaluation e;
        e.motions = jointMotions(axes, serialData(machine), r.data(), 3);
        e.frames = chainFrames(e.motions, 3);
        e.pose = platformOf(g, e.frames);
        e.f = actuatorReadings(machine, e.pose) - actuators;
        return e;
    };
    Evaluation current = evaluate(x);
    ParallelSolution s;
    constexpr int kMaxIterations = 50;
    for (int it = 0; it < kMaxIterations; ++it) {
        const Eigen::Vector3d& f = current.f;
        s.iterations = it;
        s.residual = f.cwiseAbs().maxCoeff();
        if (!std::isfinite(s.residual))
            break;
        if (s.residual <= kParallelTolerance) {
            s.centralLeg = x.head<3>();
            return s;
        }
        // Jacobian of the leg lengths with respect to θ1, θ2, t3 from the current screw axes.
        const CurrentAxes c = currentAxes(current.motions, current.frames, 3);
        const RigidTransform<double>& pose = current.pose;
        Eigen::Matrix3d J;
        for (int leg = 0; leg < 3; ++leg) {
            const double* da = legData(machine) + legBaseIndex(leg);
            const double* db = legData(machine) + legPlatformIndex(leg);
            const Eigen::Vector3d a = g.baseJoint(leg) + kMmPerUm * Eigen::Vector3d(da[0], da[1], da[2]);
            const Eigen::Vector3d b = g.platformJoint(leg) + kMmPerUm * Eigen::Vector3d(db[0], db[1], db[2]);
            const Eigen::Vector3d P = pose.apply(b);
            const Eigen::Vector3d n = (P - a).normalized();
            for (int k = 0; k < 3; ++k) {
                const auto i = static_cast<std::size_t>(k);
                const Eigen::Vector3d dP = c.prismatic[i] ? c.direction[i] : c.direction[i].cross(P - c.point[i]);
                J(leg, k) = n.dot(dP);
            }
        }
        // The 3×3 system in closed form (adjugate by cross products of the rows, Cramer's rule).
        // Singular: a determinant below 1e-12, or below 1e-14 of Hadamard's bound (the product of
        // the row lengths), i.e. rows numerically dependent whatever their scale.
        const Eigen::Vector3d r0 = J.row(0).transpose(), r1 = J.row(1).transpose(), r2 = J.row(2).transpose();
        const Eigen::Vector3d c0 = r1.cross(r2), c1 = r2.cross(r0), c2 = r0.cross(r1);
        const double det = r0.dot(c0);
        if (!std::isfinite(det) || std::abs(det) < 1e-12 || std::abs(det) < 1e-14 * r0.norm() * r1.norm() * r2.norm())
            return std::unexpected(ModelError{ModelError::Code::OutsideWorkspace,
                                              "the legs are at a singular configuration for these actuator readings"});
        const Eigen::Vector3d step = (c0 * f[0] + c1 * f[1] + c2 * f[2]) / det;
        // Backtracking keeps Newton from jumping out of the workspace far from the solution.
        double lambda = 1.0;
        JointReadings trial = x;
        Evaluation next;
        for (int k = 0; k < 20; ++k) {
            trial.head<3>() = x.head<3>() - lambda * step;
            next = evaluate(trial);
            if (next.f.allFinite() && next.f.norm() < (1.0 - 1e-4 * lambda) * f.norm())
                break;
            lambda *= 0.5;
        }
        if (!next.f.allFinite() || next.f.norm() >= f.norm()) {
            break;
        }
        x = trial;
        current = next;
    }
    return std::unexpected(ModelError{
        ModelError::Code::OutsideWorkspace,
        fmt::format("no platform pose reaches actuator readings ({:.6f}, {:.6f}, {:.6f}) mm "
                    "(parallel forward kinematics stopped at residual {:.3g} mm)",
                     actuators[0], actuators[1], actuators[2], s.residual)});
}

JointReadings readingsFromDegrees(const Eigen::Matrix<double, 5, 1>& d)
{
    JointReadings r = d;
    r[Theta1] *= kRadPerDeg;
    r[Theta2] *= kRadPerDeg;
    r[Theta4] *= kRadPerDeg;
    r[Theta5] *= kRadPerDeg;
    return r;
}

Eigen::Matrix<double, 5, 1> readingsToDegrees(const JointReadings& r)
{
    Eigen::Matrix<double, 5, 1> d = r;
    d[Theta1] *= kDegPerRad;
    d[Theta2] *= kDegPerRad;
    d[Theta4] *= kDegPerRad;
    d[Theta5] *= kDegPerRad;
    return d;
}

} // namespace hc::model
