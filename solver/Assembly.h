#pragma once

// Recordings → session (machine-io §3): dwells of the machine log, the clock offset between the
// two recordings, one averaged measurement per settled dwell, and the match of dwells to the
// planned poses. Everything here consumes the recordings as streams in time order and keeps
// only one entry per dwell (plus the samples of one interval shorter than --min-dwell-s).

#include "model/AxisProgram.h"
#include "model/Measurement.h"
#include "model/Recording.h"
#include "solver/SolverError.h"
#include "solver/SteadyRunDetector.h"

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace hc::solver {

struct AssemblyOptions {
    double minDwellSeconds = 1.0;  ///< a dwell lasts at least this long
    double settleSeconds = 0.3;    ///< left out at the start of each dwell
    double maxStdUm = 0.5;         ///< a dwell with a noisier ball-bar is left out
    std::optional<double> clockOffsetSeconds; ///< ball-bar time − machine time; estimated when absent
    double offsetSearchSeconds = 120.0;       ///< the estimate searches ±this
    double lengthToleranceMm = 1e-3;          ///< dwell: mm readings within ±1 µm of their median
    double angleToleranceDeg = 1.0 / 3600.0;  ///< dwell: degree readings within ±1 arcsec
    /// A dwell matches a planned pose when every commanded axis agrees within these.
    double matchToleranceMm = 0.05;
    double matchToleranceDeg = 0.05;
    /// Several bars: a measurement further than this from its planned bar's length is refused
    /// (the instrument's range about its calibrated length).
    double rangeMm = 1.0;
    std::string validate() const; ///< empty when valid
};

/// One dwell of the machine and, after the ball-bar pass, the ball-bar over its settled part.
struct Dwell {
    double start = 0, end = 0;           ///< machine time of its first and last reading
    double startEdge = 0, endEdge = 0;   ///< halfway to the readings just outside it
    std::array<double, model::kMachineReadingCount> mean{}; ///< readings averaged after the settling time
    std::int64_t machineSamples = 0;     ///< readings in that mean
    std::int64_t ballbarSamples = 0;     ///< ball-bar samples in [start + settle, end] (machine time), or up to windowEnd
    /// Machine time the averaging of the ball-bar ends at when the dwell's programmed G04 is
    /// known (limitToProgrammedDwells: start + P): the machine may stand on after the capture
    /// (the last pose on a bar dwells on into the M00 stop that removes it).
    std::optional<double> windowEnd;
    double ballbarMeanUm = 0;            ///< their mean deviation
    double ballbarStdUm = 0;             ///< their standard deviation (n − 1; 0 for one sample)
    /// The calibrated length of the ball-bar log those samples came from (several logs: each
    /// its own); absent: assembleSession's calibrated length.
    std::optional<double> calibratedMm;
    int ballbarLog = 0;                  ///< index of that log (several logs)
};

/// Finds the dwells of a machine log fed in time order.
class DwellFinder final {
public:
    explicit DwellFinder(const AssemblyOptions& options);
    void add(const model::MachineSample& sample);
    /// The dwells, once the log has ended.
    std::vector<Dwell> finish();
    double firstTime() const { return m_firstTime; }
    double lastTime() const { return m_lastTime; }
    std::size_t peakBufferedSamples() const { return m_detector.peakBufferedSamples(); }

private:
    SteadyRunDetector m_detector;
    bool m_any = false;
    double m_firstTime = 0, m_lastTime = 0;
};

/// The steady stretches of a ball-bar log fed in time order (the offset's evidence): the
/// deviation within ±max(1 µm, 4 max-std) of its median for at least half the minimum dwell.
class BallbarSteadiness final {
public:
    explicit BallbarSteadiness(const AssemblyOptions& options);
    void add(const model::BallbarSample& sample);
    std::vector<SteadyRun> finish();
    double firstTime() const { return m_firstTime; }
    double lastTime() const { return m_lastTime; }

private:
    SteadyRunDetector m_detector;
    bool m_any = false;
    double m_firstTime = 0, m_lastTime = 0;
};

struct ClockOffsetEstimate {
    bool found = false;
    double offsetSeconds = 0;   ///< ball-bar time − machine time
    int matchedDwells = 0;      ///< dwells covered at least half by a steady ball-bar at that offset
    int edgesUsed = 0;          ///< motion onsets that fixed the offset to the millisecond
    std::string message;        ///< why not found
};

/// The offset at which the ball-bar is steady exactly while the machine dwells: coarse (50 ms
/// steps over ±search) on the agreement of the two sets of intervals, then fine (1 ms) on it,
/// then the median difference of the ends of the matched intervals (the onsets of motion, sharp
/// in both recordings).
ClockOffsetEstimate estimateClockOffset(const std::vector<Dwell>& dwells, double machineFirst, double machineLast,
                                        const std::vector<SteadyRun>& ballbarRuns, double ballbarFirst, double ballbarLast,
                                        const AssemblyOptions& options);

/// Accumulates the ball-bar samples (in time order) over each dwell's settled part.
class DwellBallbarAverager final {
public:
    DwellBallbarAverager(std::vector<Dwell>& dwells, double clockOffsetSeconds, double settleSeconds);
    /// Several logs, fed one after the other in time order: the samples that follow are from
    /// log `index`, of calibrated length `mm` (recorded on each dwell they reach).
    void beginLog(int index, double calibratedMm);
    void add(const model::BallbarSample& sample);
    void finish();

private:
    std::vector<Dwell>& m_dwells;
    struct Accumulator {
        std::int64_t n = 0;
        double mean = 0, m2 = 0;
    };
    std::vector<Accumulator> m_acc;
    double m_offset, m_settle;
    std::size_t m_next = 0;
    std::optional<double> m_calibrated;
    int m_log = 0;
};

/// A planned pose: its number in the program or the pose sheet and its commanded axes.
struct PlannedPose {
    int number = 0;
    model::AxisValues axes = model::AxisValues::Zero(); ///< d1, d2, d3 (mm), θ4, θ5 (deg)
    std::optional<double> barMm; ///< the bar it is measured with (a program or sheet on several bars)
    int line = 0;                ///< its capture block's or row's line in the plan file
    std::optional<double> dwellSeconds; ///< its programmed dwell (the G04 P before its capture), when known
    bool stopBefore = false; ///< an M00 stop between its motion and its G04 (the standstill starts before the G04)
    bool stopAfter = false;  ///< an M00 stop after its capture, before the next motion (the standstill goes on)
};

/// The planned pose a dwell's readings match (every commanded axis within the match tolerances,
/// θ4 modulo 360°; the nearest in tolerance units), as an index into `planned`.
std::optional<std::size_t> matchPlannedPose(const Dwell& dwell, const std::vector<PlannedPose>& planned, const AssemblyOptions& options);

/// Each dwell that matches a planned pose whose standstill goes on after its capture into an M00
/// stop (stopAfter, not stopBefore) and that has a programmed dwell gets windowEnd = start + that
/// dwell: the G04 starts the standstill and the capture follows it; the bar may be lifted in the
/// stop. The other dwells end with the motion after the capture and are averaged whole. Returns
/// how many were limited.
int limitToProgrammedDwells(std::vector<Dwell>& dwells, const std::vector<PlannedPose>& planned, const AssemblyOptions& options);

struct LeftOutDwell {
    double start = 0, end = 0; ///< machine time
    std::string reason;
    std::optional<int> pose;   ///< the planned pose it matched, if any
};

struct AssemblyResult {
    model::MeasurementSession session; ///< centre, nominal length and the measurements (with std and samples)
    std::vector<std::optional<int>> measurementPoses; ///< per measurement, the planned pose it matched
    std::vector<std::size_t> measurementDwells;       ///< per measurement, the index of its dwell
    int dwells = 0;
    std::vector<LeftOutDwell> leftOut;
    std::vector<int> missingPoses;     ///< planned poses without a measurement
    std::vector<int> revisitedPoses;   ///< planned poses measured more than once (each kept)
    double clockOffsetSeconds = 0;
    bool clockOffsetEstimated = false;
    double maxStdUm = 0;               ///< largest ball-bar standard deviation among the measurements
};

/// The measurements of dwells whose ball-bar pass is done. With `planned`, dwells are matched to
/// the poses by their axis readings; a matched pose's bar (barMm) becomes the measurement's
/// barNominalMm. A dwell with its own calibrated length (several logs) is measured on it. Refused (nothing to write) when no dwell was found, or
/// fewer measurements remain than `minimumMeasurements`.
std::expected<AssemblyResult, SolverError> assembleSession(const std::vector<Dwell>& dwells, double calibratedLengthMm,
                                                           const Eigen::Vector3d& centre,
                                                           const std::optional<std::vector<PlannedPose>>& planned,
                                                           const AssemblyOptions& options, int minimumMeasurements);

/// The smallest number of measurements the identification takes (one centre: 18 parameters + 1).
inline constexpr int kMinimumAssembledMeasurements = 19;

} // namespace hc::solver
