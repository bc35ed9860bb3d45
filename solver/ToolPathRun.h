#pragma once

// Running an axis program on a (virtual) machine: the tool pose the machine reaches while the
// controller interpolates the five axis words linearly between blocks (machine-io §1), sampled
// densely along each block. Closes the loop of `compensate` on the virtual prototype.

#include "model/AxisProgram.h"
#include "model/Kinematics.h"

#include <Eigen/Core>

#include <cstdint>
#include <expected>
#include <functional>
#include <optional>
#include <string>

namespace hc::solver {

struct ProgramSample {
    int line = 0;    ///< the block's line in the program
    double s = 0;    ///< 0 … 1 along the block (1: its end)
    model::AxisValues axes;
    Eigen::Vector3d q; ///< tool tip (mm)
    Eigen::Vector3d w; ///< approach vector
};

struct ProgramRunOptions {
    /// A block is sampled so that no actuator moves more than this between samples…
    double maxActuatorStepMm = 0.05;
    /// …and no wrist axis more than this (deg). With |∂q/∂d| ≲ 2 and the tool length 340 mm the
    /// tip moves at most ~0.1 mm between samples: far below the scale on which the tip's curve
    /// bends between blocks.
    double maxWristStepDeg = 0.01;
    model::RapidRates rapidRates;
};

struct ProgramRunSummary {
    std::int64_t blocks = 0;
    std::int64_t motionBlocks = 0;
    std::int64_t samples = 0;
    double pathMm = 0;      ///< tool-tip path length along the samples
    double runSeconds = 0;
};

/// Feed blocks in program order; each motion block's samples go to `onSample` (the first motion
/// block only its end: where the machine came from is not in the program).
class AxisProgramRunner final {
public:
    using SampleSink = std::function<std::expected<void, std::string>(const ProgramSample&)>;
    AxisProgramRunner(model::Machine machine, ProgramRunOptions options, SampleSink sink);
    std::expected<void, std::string> add(const model::AxisBlock& block);
    const ProgramRunSummary& summary() const { return m_summary; }

private:
    model::Machine m_machine;
    ProgramRunOptions m_options;
    SampleSink m_sink;
    ProgramRunSummary m_summary;
    std::optional<model::AxisValues> m_axes;
    std::optional<Eigen::Vector3d> m_centralLeg;
    std::optional<Eigen::Vector3d> m_tip;
};

} // namespace hc::solver
