#pragma once

#include "model/Kinematics.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hc::model {

/// One ball-bar measurement: the five serial encoder readings, the three actuator readings and
/// the measured absolute ball-bar length (conventions §4, session CSV).
struct Measurement {
    /// Encoder readings as recorded, in file units: θ1, θ2 (deg), t3 (mm), θ4, θ5 (deg). Kept in
    /// these units so that an imported session exports bit for bit.
    Eigen::Matrix<double, 5, 1> encodersDeg = Eigen::Matrix<double, 5, 1>::Zero();
    Eigen::Vector3d actuators = Eigen::Vector3d::Zero(); ///< mm
    double length = 0.0;                                 ///< mm, centre to tool ball
    /// Of an averaged measurement (machine-io §3, assembled from recordings): the ball-bar's
    /// standard deviation over the dwell (µm) and its sample count; absent otherwise.
    std::optional<double> lengthStdUm;
    std::optional<std::int64_t> samples;
    /// Nominal length of the ball-bar this pose was measured with (mm), when a session uses
    /// several bars; absent: the session's nominal length (MeasurementSession::nominalLength).
    std::optional<double> barNominalMm;

    /// Readings in the model's units (rad / mm).
    JointReadings readings() const { return readingsFromDegrees(encodersDeg); }
    void setReadings(const JointReadings& r) { encodersDeg = readingsToDegrees(r); }
};

/// A measurement session: the nominal ball-bar centre c̄ and the measured poses.
struct MeasurementSession {
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal centre c̄ (mm)
    double nominalLength = 0.0;                           ///< 0 when not given
    std::vector<Measurement> measurements;
    std::vector<std::pair<std::string, std::string>> notes; ///< metadata kept as notes
    std::optional<double> clockOffsetSeconds; ///< assembled from recordings: ball-bar − machine clock (s)
};

} // namespace hc::model
