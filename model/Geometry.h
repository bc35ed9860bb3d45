#pragma once

#include <Eigen/Core>

#include <numbers>

namespace hc::model {

/// Nominal geometry of the hybrid machine (paper Table 3, mm) and its travel limits.
struct MachineGeometry {
    double ra = 600.0;      ///< radius of the fixed plate (base joints a_i)
    double rb = 250.0;      ///< radius of the moving plate (platform joints b_i)
    double L0 = 840.0;      ///< reference height: central U joint to platform centre P
    double L1 = 291.0;      ///< platform centre P to wrist centre (joint 5 axis)
    double L2 = 340.0;      ///< wrist centre to tool tip Q
    double d0 = 910.0;      ///< actuator length at the reference position (fully retracted)
    double stroke = 800.0;  ///< actuator stroke
    double wristLimitDeg = 90.0; ///< |θ5| limit; θ4 is unlimited

    double actuatorMin() const { return d0; }
    double actuatorMax() const { return d0 + stroke; }
    double wristCentreHeight() const { return L0 + L1; }
    double toolLengthFromBase() const { return L0 + L1 + L2; }

    /// Nominal base joint a_i in the fixed frame (mm); legs at φ1 = +60°, φ2 = 180°, φ3 = −60° (Eq. 12).
    Eigen::Vector3d baseJoint(int i) const;
    /// Nominal platform joint b_i in the platform frame (mm).
    Eigen::Vector3d platformJoint(int i) const;

    bool operator==(const MachineGeometry&) const = default;
};

inline Eigen::Vector3d MachineGeometry::baseJoint(int i) const
{
    // φ1 = 60° and φ3 = −60° give exactly (1/2, ±√3/2) as in the paper; avoid cos(π/3) rounding.
    static constexpr double c[3] = {0.5, -1.0, 0.5};
    static constexpr double s[3] = {std::numbers::sqrt3 / 2.0, 0.0, -std::numbers::sqrt3 / 2.0};
    return {ra * c[i], ra * s[i], 0.0};
}

inline Eigen::Vector3d MachineGeometry::platformJoint(int i) const
{
    static constexpr double c[3] = {0.5, -1.0, 0.5};
    static constexpr double s[3] = {std::numbers::sqrt3 / 2.0, 0.0, -std::numbers::sqrt3 / 2.0};
    return {rb * c[i], rb * s[i], 0.0};
}

} // namespace hc::model
