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
#include <limits>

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

/// Sine and cosine of one angle. For double one call of sincos (the same values as std::sin and
/// std::cos, at about the cost of one); for other scalars (ceres::Jet, AutoDiffScalar) their own.
template <typename T>
void sinCos(const T& x, T& s, T& c)
{
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
}
inline void sinCos(double x, double& s, double& c) { ::sincos(x, &s, &c); }

/// One joint's screw displacement, ready to apply: axis, joint value and its cosine/sine.
template <typename T>
struct JointMotion {
    JointAxis<T> axis;
    T value;
    T c, s;
};

/// The actual joint motions for the given readings (rad / mm) on the actual axes `axes`
/// (actualAxes()): all five, or only the first `joints` (the central leg needs θ1, θ2, t3; the
/// others then carry NaN for their cosine and sine, so that a use of them cannot go unnoticed).
template <typename T, typename R>
std::array<JointMotion<T>, 5> jointMotions(const std::array<JointAxis<T>, 5>& axes, const T* serialErrors, const R* readings,
                                           int joints = 5)
{
    const auto values = actualJointValues<T>(readings, serialErrors);
    std::array<JointMotion<T>, 5> m;
    for (std::size_t k = 0; k < 5; ++k) {
        m[k].axis = axes[k];
        m[k].value = values[k];
        if (static_cast<int>(k) >= joints) {
            m[k].c = m[k].s = T(std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        if (axes[k].prismatic) {
            m[k].c = T(1.0);
            m[k].s = T(0.0);
        } else {
            sinCos(values[k], m[k].s, m[k].c);
        }
    }
    return m;
}

/// The five actual joint motions for the given readings (rad / mm) and serial errors.
template <typename T, typename R>
std::array<JointMotion<T>, 5> jointMotions(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    return jointMotions(actualAxes(g, serialErrors), serialErrors, readings);
}

/// A free vector under one joint's displacement: R(s, θ) v by Rodrigues (identity for a
/// prismatic joint).
template <typename T>
Vec3<T> displaceVector(const JointMotion<T>& m, const Vec3<T>& v)
{
    if (m.axis.prismatic)
        return v;
    const Vec3<T>& k = m.axis.s;
    return v * m.c + k.cross(v) * m.s + k * (k.dot(v) * (T(1.0) - m.c));
}

/// A point under one joint's screw displacement: revolute [R(s,θ), (I − R) s0; 0 1] (Rodrigues)
/// or prismatic [I, t s; 0 1] (conventions §2).
template <typename T>
Vec3<T> displacePoint(const JointMotion<T>& m, const Vec3<T>& x)
{
    if (m.axis.prismatic)
        return x + m.axis.s * m.value;
    return m.axis.s0 + displaceVector(m, Vec3<T>(x - m.axis.s0));
}

/// A_first ⋯ A_last applied to a point or a vector (innermost joint first), 0-based joints.
template <typename T>
Vec3<T> carryPoint(const std::array<JointMotion<T>, 5>& m, int first, int last, Vec3<T> x)
{
    for (int k = last; k >= first; --k)
        x = displacePoint(m[static_cast<std::size_t>(k)], x);
    return x;
}
template <typename T>
Vec3<T> carryVector(const std::array<JointMotion<T>, 5>& m, int first, int last, Vec3<T> v)
{
    for (int k = last; k >= first; --k)
        v = displaceVector(m[static_cast<std::size_t>(k)], v);
    return v;
}

/// One joint's screw displacement as a transform, the same Rodrigues formula as displaceVector()
/// in matrix form: revolute [R(s,θ), s0 − R s0; 0 1] with R = c I + s [s]× + (1 − c) s sᵀ, or
/// prismatic [I, t s; 0 1]. Frames through several joints are then products of these.
template <typename T>
RigidTransform<T> jointTransform(const JointMotion<T>& m)
{
    RigidTransform<T> t;
    const Vec3<T>& k = m.axis.s;
    if (m.axis.prismatic) {
        t.p = k * m.value;
        return t;
    }
    const T c = m.c, s = m.s, v = T(1.0) - m.c;
    const T xy = k.x() * k.y() * v, xz = k.x() * k.z() * v, yz = k.y() * k.z() * v;
    const T sx = k.x() * s, sy = k.y() * s, sz = k.z() * s;
    t.R << c + k.x() * k.x() * v, xy - sz, xz + sy,
           xy + sz, c + k.y() * k.y() * v, yz - sx,
           xz - sy, yz + sx, c + k.z() * k.z() * v;
    t.p = m.axis.s0 - t.R * m.axis.s0;
    return t;
}

/// The chain's frames composed once: frame[k] = A1 ⋯ Ak for k = 0 (identity) .. `joints`. The
/// space-frame axis of joint k+1 is frame[k] applied to its own axis, the tool frame
/// frame[5] [I q0; 0 1], the platform frame[3] [I p0; 0 1].
template <typename T>
std::array<RigidTransform<T>, 6> chainFrames(const std::array<JointMotion<T>, 5>& m, int joints = 5)
{
    std::array<RigidTransform<T>, 6> f;
    for (int k = 0; k < joints; ++k) {
        const auto i = static_cast<std::size_t>(k);
        f[i + 1] = k == 0 ? jointTransform(m[0]) : f[i] * jointTransform(m[i]);
    }
    return f;
}

/// The frame [I x0; 0 1] carried through joints first..last: rotation and origin.
template <typename T>
RigidTransform<T> carryFrame(const std::array<JointMotion<T>, 5>& m, int first, int last, const Vec3<T>& x0)
{
    RigidTransform<T> t;
    for (int k = first; k <= last; ++k)
        t = k == first ? jointTransform(m[static_cast<std::size_t>(k)]) : t * jointTransform(m[static_cast<std::size_t>(k)]);
    t.p = t.apply(x0);
    return t;
}

/// Tool pose: A1 A2 A3 A4 A5 [I q0; 0 1] (Eq. 2); q = p, approach w = R e_z.
template <typename T, typename R>
RigidTransform<T> toolPose(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    return carryFrame(jointMotions(g, serialErrors, readings), 0, 4, Vec3<T>(T(0.0), T(0.0), T(g.toolLengthFromBase())));
}

/// Tool tip q only (Eq. 13's q(θ^m + δθ, β)): the point q0 carried through the chain.
template <typename T, typename R>
Vec3<T> toolTip(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    return carryPoint(jointMotions(g, serialErrors, readings), 0, 4, Vec3<T>(T(0.0), T(0.0), T(g.toolLengthFromBase())));
}

/// Platform pose [R_p p; 0 1] = A1 A2 A3 [I p0; 0 1], p0 = (0, 0, L0) (Eq. 12), from the
/// central-leg readings θ1, θ2, t3 (the first three of `readings`).
template <typename T, typename R>
RigidTransform<T> platformPose(const MachineGeometry& g, const T* serialErrors, const R* readings)
{
    return carryFrame(jointMotions(g, serialErrors, readings), 0, 2, Vec3<T>(T(0.0), T(0.0), T(g.L0)));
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
