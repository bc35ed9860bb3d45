#include "solver/RecordingSimulation.h"

#include "model/Units.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace hc::solver {

namespace {

/// One stretch of the program in machine time: a motion between two sets of axis values, or a
/// rest (dwell, operator stop, the end) with the settling oscillation of the last move.
struct Segment {
    double t0 = 0, t1 = 0;
    model::AxisValues from = model::AxisValues::Zero(), to = model::AxisValues::Zero();
    bool moving = false;
    int pose = 0;                 ///< rest: the dwell of this pose (0: none)
    double settleFrom = -1;       ///< rest: end time of the move before it (< 0: none)
    model::AxisValues settleDirection = model::AxisValues::Zero(); ///< mm / deg amplitude per axis
};

class Timeline {
public:
    Timeline(std::vector<Segment> segments, const RecordingSimulationOptions& o) : m_segments(std::move(segments)), m_options(o) {}

    /// Actual axis values at machine time t (t non-decreasing between calls on one cursor).
    model::AxisValues axesAt(double t, std::size_t& cursor, int& pose) const
    {
        while (cursor + 1 < m_segments.size() && t >= m_segments[cursor].t1)
            ++cursor;
        const Segment& s = m_segments[cursor];
        pose = 0;
        if (s.moving) {
            const double span = s.t1 - s.t0;
            const double u = span > 0 ? std::clamp((t - s.t0) / span, 0.0, 1.0) : 1.0;
            return s.from + u * (s.to - s.from);
        }
        pose = s.pose;
        model::AxisValues axes = s.to;
        if (s.settleFrom >= 0) {
            const double dt = t - s.settleFrom;
            const double decay = std::exp(-dt / m_options.transientTimeConstantS);
            if (decay > 1e-12)
                axes += decay * std::sin(2 * std::numbers::pi * m_options.transientHz * dt) * s.settleDirection;
        }
        return axes;
    }

    double end() const { return m_segments.back().t1; }

private:
    std::vector<Segment> m_segments;
    const RecordingSimulationOptions& m_options;
};

} // namespace

int captureCommentPose(const std::string& comment)
{
    constexpr std::string_view prefix = "pose ";
    if (!comment.starts_with(prefix))
        return 0;
    int k = 0;
    const char* begin = comment.data() + prefix.size();
    const char* end = comment.data() + comment.size();
    const auto [ptr, ec] = std::from_chars(begin, end, k);
    return ec == std::errc() && ptr == end && k > 0 ? k : 0;
}

std::optional<BarStop> barStopComment(const std::string& comment)
{
    BarStop stop;
    std::string_view rest(comment);
    for (const auto& [prefix, removal] : {std::pair<std::string_view, bool>{"attach the ", false}, {"change to the ", false}, {"remove the ", true}})
        if (rest.starts_with(prefix)) {
            rest.remove_prefix(prefix.size());
            stop.removal = removal;
            constexpr std::string_view suffix = " mm bar";
            if (!rest.ends_with(suffix))
                return std::nullopt;
            rest.remove_suffix(suffix.size());
            const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), stop.mm);
            if (ec != std::errc() || ptr != rest.data() + rest.size() || !(stop.mm > 0) || !std::isfinite(stop.mm))
                return std::nullopt;
            return stop;
        }
    return std::nullopt;
}

std::string RecordingSimulationOptions::validate() const
{
    if (!(machineRateHz >= 10) || !(machineRateHz <= 100000))
        return "the machine log rate must be within 10 Hz to 100 kHz";
    if (!(ballbarRateHz > 0) || !(ballbarRateHz <= 100000))
        return "the ball-bar rate must be within 0 to 100 kHz";
    if (!std::isfinite(clockOffsetSeconds) || std::abs(clockOffsetSeconds) > 1e6)
        return "the clock offset must be a finite number of seconds";
    if (!(ballbarNoiseUm >= 0) || !(encoderNoiseUm >= 0) || !(vibrationUm >= 0) || !(transientUm >= 0) || !(transientArcsec >= 0))
        return "noise and oscillation amplitudes must be zero or positive";
    if (!(barLengthMm > 0) || !(rangeMm > 0) || !(transientTimeConstantS > 0) || !(operatorStopSeconds >= 0)
        || !(machineExtraSeconds >= 0) || !(ballbarExtraSeconds >= 0))
        return "the bar length, range, time constant and extra times must be positive";
    if (!centre.allFinite())
        return "the centre must be finite";
    if (!std::isfinite(liftBarAfterSeconds) || !(liftUmPerSecond > 0) || !std::isfinite(liftUmPerSecond))
        return "the time the bar is lifted after and its lifting rate must be finite (the rate positive)";
    return {};
}

std::expected<RecordingSimulationSummary, SolverError> simulateRecordings(const model::Machine& truth,
                                                                          const std::vector<model::AxisBlock>& program,
                                                                          const RecordingSimulationOptions& options,
                                                                          const MachineSampleSink& machine,
                                                                          const BallbarSampleSink& ballbar,
                                                                          const BallbarLogSink& newLog)
{
    using Kind = model::AxisBlock::Kind;
    if (const std::string problem = options.validate(); !problem.empty())
        return std::unexpected(SolverError{problem});
    const auto firstMotion = std::find_if(program.begin(), program.end(),
                                          [](const model::AxisBlock& b) { return b.kind == Kind::Rapid || b.kind == Kind::Feed; });
    if (firstMotion == program.end())
        return std::unexpected(SolverError{"the program has no motion block"});

    RecordingSimulationSummary summary;
    std::vector<Segment> segments;
    model::AxisValues current = firstMotion->axes;
    double t = 0;
    double lastMoveEnd = -1;
    model::AxisValues lastMove = model::AxisValues::Zero();
    // The ball-bar logs: each from its bar's attachment to its removal (machine time).
    struct BarPhase {
        double from = 0, to = std::numeric_limits<double>::infinity();
        double mm = 0;
        double liftFrom = std::numeric_limits<double>::infinity(); ///< the bar lifted off from here (machine time)
    };
    std::vector<BarPhase> phases;
    bool stopped = false;
    auto rest = [&](double seconds, int pose) {
        Segment s;
        s.t0 = t;
        s.t1 = t + seconds;
        s.from = s.to = current;
        s.pose = pose;
        s.settleFrom = lastMoveEnd;
        const Eigen::Vector3d dd = lastMove.head<3>();
        const Eigen::Vector2d dw = lastMove.tail<2>();
        if (dd.norm() > 0)
            s.settleDirection.head<3>() = dd.normalized() * (options.transientUm * model::kMmPerUm);
        if (dw.norm() > 0)
            s.settleDirection.tail<2>() = dw.normalized() * (options.transientArcsec / 3600.0);
        segments.push_back(s);
        t = s.t1;
    };
    for (const model::AxisBlock& b : program) {
        switch (b.kind) {
        case Kind::Rapid:
        case Kind::Feed: {
            const double seconds = model::blockSeconds(b, current, options.rapid);
            Segment s;
            s.t0 = t;
            s.t1 = t + seconds;
            s.from = current;
            s.to = b.axes;
            s.moving = true;
            if (seconds > 0) {
                segments.push_back(s);
                lastMove = b.axes - current;
                lastMoveEnd = s.t1;
            }
            current = b.axes;
            t = s.t1;
            break;
        }
        case Kind::Dwell:
            rest(b.dwellSeconds, 0);
            break;
        case Kind::Code:
            if (const int pose = captureCommentPose(b.comment); pose > 0) {
                ++summary.poses;
                if (!segments.empty() && !segments.back().moving)
                    segments.back().pose = pose;
            } else if (b.text.starts_with("M00") || b.text.starts_with("M0 ")) {
                const auto named = barStopComment(b.comment);
                if (named && named->removal) {
                    if (!phases.empty()) {
                        if (options.liftBarAfterSeconds >= 0) { // recorded on through the stop, the bar lifted in it
                            phases.back().to = std::min(phases.back().to, t + options.operatorStopSeconds);
                            phases.back().liftFrom = t + std::min(options.liftBarAfterSeconds, options.operatorStopSeconds);
                        } else
                            phases.back().to = std::min(phases.back().to, t);
                    }
                    rest(options.operatorStopSeconds, 0);
                } else if (named || !stopped) {
                    // The first stop attaches the bar; a stop naming a bar changes to it.
                    if (!phases.empty())
                        phases.back().to = std::min(phases.back().to, t);
                    rest(options.operatorStopSeconds, 0);
                    phases.push_back({t, std::numeric_limits<double>::infinity(), named ? named->mm : options.barLengthMm});
                }
                stopped = true;
            }
            break;
        case Kind::Comment:
            break;
        }
    }
    summary.programSeconds = t;
    if (phases.empty())
        phases.push_back({0, std::numeric_limits<double>::infinity(), options.barLengthMm});
    if (phases.size() > 1 && !newLog) // one sink for several bars would mix their calibrated lengths
        return std::unexpected(SolverError{fmt::format("the program runs on {} bars: each needs its own ball-bar log", phases.size())});
    for (const BarPhase& p : phases)
        summary.bars.push_back(p.mm);
    summary.ballbarRowsPerLog.assign(phases.size(), 0);
    rest(std::max(options.machineExtraSeconds, options.ballbarExtraSeconds) + 1.0, 0);
    const Timeline timeline(std::move(segments), options);

    const Eigen::Vector3d centre =
        options.centre + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    // A settling oscillation at a pose on the end of a stroke stops at the end stop.
    const auto withinStrokes = [&](model::AxisValues a) {
        for (int i = 0; i < 3; ++i)
            a[i] = std::clamp(a[i], truth.geometry.d0, truth.geometry.d0 + truth.geometry.stroke);
        return a;
    };

    // The machine log.
    {
        std::mt19937_64 rng(options.seed);
        std::size_t cursor = 0;
        std::optional<Eigen::Vector3d> seed;
        Eigen::Vector3d centralLeg;
        const double end = summary.programSeconds + options.machineExtraSeconds;
        const double mmNoise = options.encoderNoiseUm * model::kMmPerUm, degNoise = options.encoderNoiseUm / 3600.0;
        for (std::int64_t k = 0;; ++k) {
            const double time = static_cast<double>(k) / options.machineRateHz;
            if (time > end)
                break;
            int pose = 0;
            const model::AxisValues axes = withinStrokes(timeline.axesAt(time, cursor, pose));
            const auto tool = model::toolPoseAtAxes(truth, axes, seed, &centralLeg);
            if (!tool)
                return std::unexpected(SolverError{fmt::format("at {:.3f} s: {}", time, tool.error().message)});
            seed = centralLeg;
            model::MachineSample s;
            s.time = time;
            s.readings = {centralLeg[0] * model::kDegPerRad, centralLeg[1] * model::kDegPerRad, centralLeg[2], axes[3], axes[4],
                          axes[0], axes[1], axes[2]};
            if (mmNoise > 0)
                for (int i = 0; i < model::kMachineReadingCount; ++i)
                    s.readings[static_cast<std::size_t>(i)] +=
                        uniform(rng) * (model::kMachineReadingIsLength[static_cast<std::size_t>(i)] ? mmNoise : degNoise);
            if (!machine(s))
                return std::unexpected(SolverError{"the machine log could not be written"});
            ++summary.machineRows;
        }
    }
    // The ball-bar log, on its own clock and sampling grid.
    {
        std::mt19937_64 rng(options.seed ^ 0xB5AD4ECEDA1CE2A9ULL);
        std::size_t cursor = 0;
        std::optional<Eigen::Vector3d> seed;
        Eigen::Vector3d centralLeg;
        const double end = summary.programSeconds + options.ballbarExtraSeconds;
        const double phase = 0.37 / options.ballbarRateHz; // the two clocks do not tick together
        for (std::size_t log = 0; log < phases.size(); ++log) {
            const BarPhase& bar = phases[log];
            if (newLog && !newLog(static_cast<int>(log), bar.mm))
                return std::unexpected(SolverError{"the ball-bar log could not be written"});
            const double logEnd = std::min(end, bar.to);
            for (std::int64_t k = 0;; ++k) {
                const double machineTime = bar.from + phase + static_cast<double>(k) / options.ballbarRateHz;
                if (machineTime > logEnd)
                    break;
                int pose = 0;
                const model::AxisValues axes = withinStrokes(timeline.axesAt(machineTime, cursor, pose));
                const auto tool = model::toolPoseAtAxes(truth, axes, seed, &centralLeg);
                if (!tool)
                    return std::unexpected(SolverError{fmt::format("at {:.3f} s: {}", machineTime, tool.error().message)});
                seed = centralLeg;
                double deviation = ((tool->q - centre).norm() - bar.mm) * 1000.0;
                if (options.ballbarNoiseUm > 0)
                    deviation += options.ballbarNoiseUm * uniform(rng);
                if (pose > 0 && std::find(options.disturbedPoses.begin(), options.disturbedPoses.end(), pose) != options.disturbedPoses.end())
                    deviation += options.vibrationUm * std::sin(2 * std::numbers::pi * 23.0 * machineTime);
                if (machineTime > bar.liftFrom)
                    deviation += options.liftUmPerSecond * (machineTime - bar.liftFrom);
                if (std::abs(deviation) > options.rangeMm * 1000.0) {
                    ++summary.ballbarOutOfRange;
                    continue;
                }
                if (!ballbar({machineTime + options.clockOffsetSeconds, deviation}))
                    return std::unexpected(SolverError{"the ball-bar log could not be written"});
                ++summary.ballbarRows;
                ++summary.ballbarRowsPerLog[log];
            }
        }
    }
    return summary;
}

} // namespace hc::solver
