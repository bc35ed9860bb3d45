#include "solver/ToolPathRun.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace hc::solver {

AxisProgramRunner::AxisProgramRunner(model::Machine machine, ProgramRunOptions options, SampleSink sink)
    : m_machine(std::move(machine)), m_options(options), m_sink(std::move(sink))
{
}

std::expected<void, std::string> AxisProgramRunner::add(const model::AxisBlock& block)
{
    ++m_summary.blocks;
    const bool motion = block.kind == model::AxisBlock::Kind::Rapid || block.kind == model::AxisBlock::Kind::Feed;
    if (!motion) {
        m_summary.runSeconds += model::blockSeconds(block, block.axes, m_options.rapidRates);
        return {};
    }
    ++m_summary.motionBlocks;
    if (const auto violations = model::axisLimitViolations(m_machine.geometry, block.axes); !violations.empty())
        return std::unexpected(fmt::format("line {}: the block leaves the machine's limits ({} = {:.4f})", block.line,
                                           violations.front().limit, violations.front().value));
    int steps = 1;
    model::AxisValues from = block.axes;
    if (m_axes) {
        from = *m_axes;
        m_summary.runSeconds += model::blockSeconds(block, from, m_options.rapidRates);
        const model::AxisValues delta = (block.axes - from).cwiseAbs();
        const double need = std::max(delta.head<3>().maxCoeff() / m_options.maxActuatorStepMm,
                                     delta.tail<2>().maxCoeff() / m_options.maxWristStepDeg);
        steps = std::max(1, static_cast<int>(std::ceil(need)));
    }
    for (int k = 1; k <= steps; ++k) {
        ProgramSample sample;
        sample.line = block.line;
        sample.s = static_cast<double>(k) / steps;
        sample.axes = from + sample.s * (block.axes - from);
        Eigen::Vector3d centralLeg;
        const auto pose = model::toolPoseAtAxes(m_machine, sample.axes, m_centralLeg, &centralLeg);
        if (!pose)
            return std::unexpected(fmt::format("line {}: the machine cannot reach these axis values: {}", block.line, pose.error().message));
        m_centralLeg = centralLeg;
        sample.q = pose->q;
        sample.w = pose->w;
        if (m_tip)
            m_summary.pathMm += (sample.q - *m_tip).norm();
        m_tip = sample.q;
        ++m_summary.samples;
        if (m_sink)
            if (auto r = m_sink(sample); !r)
                return r;
    }
    m_axes = block.axes;
    return {};
}

} // namespace hc::solver
