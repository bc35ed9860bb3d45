#pragma once

// The U-P-R-R serial chain by successive screw displacements (paper Eqs. 1–2, Table 2,
// conventions §2). Templated on the scalar: the same code evaluates in double and is
// differentiated by Ceres (ceres::Jet) and Eigen (AutoDiffScalar).

#include "model/ErrorParameters.h"
#include "model/Geometry.h"
#include "model/Units.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace hc::model {

template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Index of each joint reading: θ1, θ2 (rad), t3 (mm), θ4, θ5 (rad).
enum JointIndex : int { Theta1, Theta2, T3, Theta4, Theta5 };

/// A rigid transform [R p; 0 1].
template <typename T>
struct RigidTransform {
    Mat3<T> R = Mat3<T>::Identity();
    Vec3<T> p = Vec3<T>::Zero();

    RigidTransform operator*(const RigidTransform& o) const { return {R * o.R, R * o.p + p}; }
    Vec3<T> apply(const Vec3<T>& x) const { return R * x + p; }
    template <typename U> RigidTransform<U> cast() const
    {
        return {R.template cast<U>(), p.template cast<U>()};
    }
};

/// One joint axis of the actual chain: unit direction s through point s0 (mm).
template <typename T>
struct JointAxis {
    Vec3<T> s;
    Vec3<T> s0;
    bool prismatic = false;
};

/// Actual joint axes (Table 2) from the 23 serial error parameters e (arcsec, µm).
template <typename T>
std::array<JointAxis<T>, 5> actualAxes(const MachineGeometry& g, const T* e)
{
    using std::sqrt;
    const T a(kRadPerArcsec);
    const T mm(kMmPerUm);
    const T one(1.0);
    const T zero(0.0);
    std::array<JointAxis<T>, 5> ax;
    {
        const T uy = e[U1Y] * a, uz = e[U1Z] * a;
        ax[0].s << sqrt(one - uy * uy - uz * uz), uy, uz;
        ax[0].s0 << zero, e[DY1] * mm, e[DZ1] * mm;
    }
    {
        const T ux = e[U2X] * a, uz = e[U2Z] * a;
        ax[1].s << ux, sqrt(one - ux * ux - uz * uz), uz;
        ax[1].s0 << e[DX2] * mm, zero, e[DZ2] * mm;
    }
    {
        const T ux = e[U3X] * a, uy = e[U3Y] * a;
        ax[2].s << ux, uy, sqrt(one - ux * ux - uy * uy);
        ax[2].s0 << zero, zero, zero;
        ax[2].prismatic = true;
    }
    {
        const T ux = e[U4X] * a, uy = e[U4Y] * a;
        ax[3].s << ux, uy, sqrt(one - ux * ux - uy * uy);
        ax[3].s0 << e[DX4] * mm, e[DY4] * mm, zero;
    }
    {
        const T ux = e[U5X] * a, uz = e[U5Z] * a;
        ax[4].s << ux, sqrt(one - ux * ux - uz * uz), uz;
        ax[4].s0 << e[DX5] * mm, zero, T(g.wristCentreHeight()) + e[DZ5] * mm;
    }
    return ax;
}

/// Actual joint values = encoder reading + offset (conventions §2). Readings in rad / mm.
template <typename T, typename R>
std::array<T, 5> actualJointValues(const R* readings, const T* e)
{
    const T a(kRadPerArcsec);
    const T mm(kMmPerUm);
    return {T(readings[0]) + e[DTH1] * a, T(readings[1]) + e[DTH2] * a, T(readings[2]) + e[DT3] * mm,
            T(readings[3]) + e[DTH4] * a, T(readings[4]) + e[DTH5] * a};
}

/// Screw displacement of one joint: revolute [R(s,θ), (I − R) s0; 0 1] (Rodrigues) or
/// prismatic [I, t s; 0 1].
template <typename T>
RigidTransform<T> screwDisplacement(const JointAxis<T>& axis, const T& value)
{
    using std::cos;
    using std::sin;
    RigidTransform<T> t;
    if (axis.prismatic) {
        t.p = axis.s * value;
        return t;
    }
    const T c = cos(value);
    const T s = sin(value);
    const T v = T(1.0) - c;
    const Vec3<T>& k = axis.s;
    t.R << c + v * k.x() * k.x(), v * k.x() * k.y() - s * k.z(), v * k.x() * k.z() + s * k.y(),
        v * k.x() * k.y() + s * k.z(), c + v * k.y() * k.y(), v * k.y() * k.z() - s * k.x(),
        v * k.x() * k.z() - s * k.y(), v * k.y() * k.z() + s * k.x(), c + v * k.z() * k.z();
    t.p = axis.s0 - t.R * axis.s0;
    return t;
}

/// Cumulative products F_k = A1 ⋯ A_k for k = 0..5 (F_0 = I).
template <typename T>
std::array<RigidTransform<T>, 6> chainFrames(const std::array<JointAxis<T>, 5>& axes,
                                             const std::array<T, 5>& values, int joints = 5)
{
    std::array<RigidTransform<T>, 6> f;
    for (int k = 0; k < joints; ++k)
        f[static_cast<std::size_t>(k + 1)] =
            f[static_cast<std::size_t>(k)] * screwDisplacement(axes[static_cast<std::size_t>(k)],
                                                               values[static_cast<std::size_t>(k)]);
    return f;
}

/// Tool pose: A1 A2 A3 A4 A5 [I q0; 0 1] (Eq. 2); q = p, approach w = R e_z.
template <typename T, typename R>
RigidTransform<T> toolPose(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    const auto axes = actualAxes(g, serialErrors);
    const auto values = actualJointValues<T>(readings, serialErrors);
    const auto f = chainFrames(axes, values);
    RigidTransform<T> tool;
    tool.R = f[5].R;
    tool.p = f[5].apply(Vec3<T>(T(0.0), T(0.0), T(g.toolLengthFromBase())));
    return tool;
}

/// Tool tip q only (Eq. 13's q(θ^m + δθ, β)).
template <typename T, typename R>
Vec3<T> toolTip(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    return toolPose(g, serialErrors, readings).p;
}

/// Platform pose [R_p p; 0 1] = A1 A2 A3 [I p0; 0 1], p0 = (0, 0, L0) (Eq. 12), from the
/// central-leg readings θ1, θ2, t3 (the first three of `readings`).
template <typename T, typename R>
RigidTransform<T> platformPose(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    const auto axes = actualAxes(g, serialErrors);
    const auto values = actualJointValues<T>(readings, serialErrors);
    const auto f = chainFrames(axes, values, 3);
    RigidTransform<T> pose;
    pose.R = f[3].R;
    pose.p = f[3].apply(Vec3<T>(T(0.0), T(0.0), T(g.L0)));
    return pose;
}

/// Actual length of leg i (mm) for a platform pose, with leg errors (µm): ‖R_p b_i' + p − a_i'‖
/// where a_i' = a_i + δa_i, b_i' = b_i + δb_i (Eq. 12, conventions §3).
template <typename T>
T legLength(const MachineGeometry& g, const RigidTransform<T>& pose, const T* legErrors, int leg)
{
    using std::sqrt;
    const T mm(kMmPerUm);
    const Eigen::Vector3d a0 = g.baseJoint(leg);
    const Eigen::Vector3d b0 = g.platformJoint(leg);
    const T* da = legErrors + legBaseIndex(leg);
    const T* db = legErrors + legPlatformIndex(leg);
    const Vec3<T> a(T(a0.x()) + da[0] * mm, T(a0.y()) + da[1] * mm, T(a0.z()) + da[2] * mm);
    const Vec3<T> b(T(b0.x()) + db[0] * mm, T(b0.y()) + db[1] * mm, T(b0.z()) + db[2] * mm);
    const Vec3<T> leg3 = pose.R * b + pose.p - a;
    return sqrt(leg3.squaredNorm());
}

/// Actuator encoder reading of leg i: actual length − δd_i (conventions §3).
template <typename T>
T actuatorReading(const MachineGeometry& g, const RigidTransform<T>& pose, const T* legErrors, int leg)
{
    return legLength(g, pose, legErrors, leg) - legErrors[legOffsetIndex(leg)] * T(kMmPerUm);
}

} // namespace hc::model
