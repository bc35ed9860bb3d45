#include "solver/Assembly.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace hc::solver {

namespace {

/// Ball-bar samples this close to a dwell's end are not averaged: the clock offset is known to
/// about 10 ms, and the bar starts to move with the machine.
constexpr double kEndGuardSeconds = 0.02;

std::vector<double> machineTolerances(const AssemblyOptions& o)
{
    std::vector<double> t(model::kMachineReadingCount);
    for (int i = 0; i < model::kMachineReadingCount; ++i)
        t[static_cast<std::size_t>(i)] = model::kMachineReadingIsLength[static_cast<std::size_t>(i)] ? o.lengthToleranceMm : o.angleToleranceDeg;
    return t;
}

double ballbarToleranceUm(const AssemblyOptions& o) { return std::max(1.0, 3.0 * o.maxStdUm); }

struct Interval {
    double a = 0, b = 0;
};

/// Agreement of machine dwells D with ball-bar steady intervals S shifted by −τ, within the span
/// both recordings cover: 2|D ∩ S| − ½(|D| + |S|) (overlap rewarded, disagreement penalised).
/// `matched` counts the dwells at least half covered, `inSpan` those inside the span.
double agreement(const std::vector<Interval>& D, const std::vector<Interval>& S, double tau, double mFirst, double mLast,
                 double bFirst, double bLast, int* matched = nullptr, int* inSpan = nullptr)
{
    const double lo = std::max(mFirst, bFirst - tau), hi = std::min(mLast, bLast - tau);
    if (matched)
        *matched = 0;
    if (inSpan)
        *inSpan = 0;
    if (!(hi > lo))
        return -std::numeric_limits<double>::infinity();
    double lengthD = 0, lengthS = 0, overlap = 0;
    std::size_t j = 0;
    for (const Interval& d : D) {
        const double a = std::max(d.a, lo), b = std::min(d.b, hi);
        if (b <= a)
            continue;
        lengthD += b - a;
        while (j < S.size() && S[j].b - tau <= a)
            ++j;
        double covered = 0;
        for (std::size_t k = j; k < S.size() && S[k].a - tau < b; ++k)
            covered += std::max(0.0, std::min(b, S[k].b - tau) - std::max(a, S[k].a - tau));
        overlap += covered;
        if (inSpan && b - a >= 0.5 * (d.b - d.a))
            ++*inSpan;
        if (matched && covered >= 0.5 * (d.b - d.a))
            ++*matched;
    }
    for (const Interval& s : S) {
        const double a = std::max(s.a - tau, lo), b = std::min(s.b - tau, hi);
        if (b > a)
            lengthS += b - a;
    }
    return 2 * overlap - 0.5 * (lengthD + lengthS);
}

/// The middle of the best stretch of a grid search.
double bestOf(const std::vector<double>& taus, const std::vector<double>& scores)
{
    const double best = *std::max_element(scores.begin(), scores.end());
    std::size_t first = scores.size(), last = 0;
    for (std::size_t i = 0; i < scores.size(); ++i)
        if (scores[i] >= best - 1e-9) {
            if (first == scores.size())
                first = i;
            last = i;
        }
    // Ties far apart are not one stretch: take the first stretch.
    std::size_t end = first;
    while (end + 1 <= last && scores[end + 1] >= best - 1e-9)
        ++end;
    return 0.5 * (taus[first] + taus[end]);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

std::string AssemblyOptions::validate() const
{
    if (!(minDwellSeconds > 0) || !std::isfinite(minDwellSeconds))
        return "the minimum dwell must be a positive time";
    if (!(settleSeconds >= 0) || !std::isfinite(settleSeconds))
        return "the settling time must be zero or positive";
    if (settleSeconds >= minDwellSeconds)
        return fmt::format("the settling time ({} s) must be shorter than the minimum dwell ({} s): nothing would be averaged",
                           settleSeconds, minDwellSeconds);
    if (!(maxStdUm > 0) || !std::isfinite(maxStdUm))
        return "the largest ball-bar standard deviation must be positive";
    if (clockOffsetSeconds && !std::isfinite(*clockOffsetSeconds))
        return "the clock offset must be a finite number of seconds";
    if (!(offsetSearchSeconds > 0) || !(lengthToleranceMm > 0) || !(angleToleranceDeg > 0) || !(matchToleranceMm > 0)
        || !(matchToleranceDeg > 0) || !(rangeMm > 0))
        return "the search range and the tolerances must be positive";
    return {};
}

DwellFinder::DwellFinder(const AssemblyOptions& options)
    : m_detector({.tolerances = machineTolerances(options), .minDuration = options.minDwellSeconds, .settle = options.settleSeconds})
{
}

void DwellFinder::add(const model::MachineSample& sample)
{
    if (!m_any)
        m_firstTime = sample.time;
    m_any = true;
    m_lastTime = sample.time;
    m_detector.add(sample.time, sample.readings.data());
}

std::vector<Dwell> DwellFinder::finish()
{
    m_detector.finish();
    std::vector<Dwell> dwells;
    for (const SteadyRun& run : m_detector.runs()) {
        Dwell d;
        d.start = run.first;
        d.end = run.last;
        d.startEdge = run.startEdge;
        d.endEdge = run.endEdge;
        d.machineSamples = run.averaged;
        std::copy(run.mean.begin(), run.mean.end(), d.mean.begin());
        dwells.push_back(d);
    }
    return dwells;
}

BallbarSteadiness::BallbarSteadiness(const AssemblyOptions& options)
    : m_detector({.tolerances = {ballbarToleranceUm(options)}, .minDuration = 0.5 * options.minDwellSeconds, .settle = 0})
{
}

void BallbarSteadiness::add(const model::BallbarSample& sample)
{
    if (!m_any)
        m_firstTime = sample.time;
    m_any = true;
    m_lastTime = sample.time;
    m_detector.add(sample.time, &sample.deviationUm);
}

std::vector<SteadyRun> BallbarSteadiness::finish()
{
    m_detector.finish();
    return m_detector.takeRuns();
}

ClockOffsetEstimate estimateClockOffset(const std::vector<Dwell>& dwells, double machineFirst, double machineLast,
                                        const std::vector<SteadyRun>& ballbarRuns, double ballbarFirst, double ballbarLast,
                                        const AssemblyOptions& options)
{
    ClockOffsetEstimate e;
    if (dwells.empty() || ballbarRuns.empty()) {
        e.message = dwells.empty() ? "the machine log has no dwell" : "the ball-bar is never steady for half the minimum dwell";
        return e;
    }
    std::vector<Interval> D, S;
    for (const Dwell& d : dwells)
        D.push_back({d.startEdge, d.endEdge});
    for (const SteadyRun& r : ballbarRuns)
        S.push_back({r.startEdge, r.endEdge});
    const auto score = [&](double tau) { return agreement(D, S, tau, machineFirst, machineLast, ballbarFirst, ballbarLast); };

    // Coarse: 50 ms steps over the whole search range (a dwell lasts ≥ the minimum dwell, so
    // none is stepped over).
    const double step = std::min(0.05, 0.25 * options.minDwellSeconds);
    const int n = static_cast<int>(std::ceil(options.offsetSearchSeconds / step));
    std::vector<double> taus, scores;
    for (int i = -n; i <= n; ++i) {
        const double tau = std::clamp(i * step, -options.offsetSearchSeconds, options.offsetSearchSeconds);
        taus.push_back(tau);
        scores.push_back(score(tau));
    }
    const double coarse = bestOf(taus, scores);
    // Fine: 1 ms steps around it.
    taus.clear();
    scores.clear();
    for (int i = -100; i <= 100; ++i) {
        const double tau = std::clamp(coarse + i * 1e-3, -options.offsetSearchSeconds, options.offsetSearchSeconds);
        taus.push_back(tau);
        scores.push_back(score(tau));
    }
    double tau = bestOf(taus, scores);
    int matched = 0, inSpan = 0;
    const double best = agreement(D, S, tau, machineFirst, machineLast, ballbarFirst, ballbarLast, &matched, &inSpan);
    if (!(best > 0) || matched < std::min(3, inSpan) || 2 * matched < inSpan || matched == 0) {
        e.message = fmt::format("no offset within ±{} s makes the ball-bar steady while the machine dwells (best: {} of {} dwells "
                                "covered at {:.3f} s)",
                                options.offsetSearchSeconds, matched, inSpan, tau);
        return e;
    }
    // Finest: the onsets of motion (ends of the intervals) are sharp in both recordings.
    std::vector<double> differences;
    for (const Dwell& d : dwells) {
        if (d.end >= machineLast)
            continue; // ends with the log, not with motion
        double nearest = std::numeric_limits<double>::infinity();
        for (const SteadyRun& r : ballbarRuns) {
            if (r.last >= ballbarLast)
                continue;
            const double diff = r.endEdge - d.endEdge;
            if (std::abs(diff - tau) < std::abs(nearest - tau))
                nearest = diff;
        }
        if (std::abs(nearest - tau) <= 0.1)
            differences.push_back(nearest);
    }
    e.edgesUsed = static_cast<int>(differences.size());
    if (differences.size() >= 3)
        tau = median(differences);
    e.found = true;
    e.offsetSeconds = tau;
    e.matchedDwells = matched;
    return e;
}

DwellBallbarAverager::DwellBallbarAverager(std::vector<Dwell>& dwells, double clockOffsetSeconds, double settleSeconds)
    : m_dwells(dwells), m_acc(dwells.size()), m_offset(clockOffsetSeconds), m_settle(settleSeconds)
{
}

void DwellBallbarAverager::beginLog(int index, double calibratedMm)
{
    m_log = index;
    m_calibrated = calibratedMm;
}

void DwellBallbarAverager::add(const model::BallbarSample& sample)
{
    const double t = sample.time - m_offset; // machine time
    while (m_next < m_dwells.size() && m_dwells[m_next].end - kEndGuardSeconds < t)
        ++m_next;
    if (m_next >= m_dwells.size())
        return;
    const Dwell& d = m_dwells[m_next];
    if (t < d.start + m_settle || (d.windowEnd && t > *d.windowEnd))
        return;
    Accumulator& a = m_acc[m_next];
    if (a.n == 0) {
        m_dwells[m_next].calibratedMm = m_calibrated;
        m_dwells[m_next].ballbarLog = m_log;
    }
    ++a.n;
    const double delta = sample.deviationUm - a.mean;
    a.mean += delta / static_cast<double>(a.n);
    a.m2 += delta * (sample.deviationUm - a.mean);
}

void DwellBallbarAverager::finish()
{
    for (std::size_t i = 0; i < m_dwells.size(); ++i) {
        m_dwells[i].ballbarSamples = m_acc[i].n;
        m_dwells[i].ballbarMeanUm = m_acc[i].mean;
        m_dwells[i].ballbarStdUm = m_acc[i].n > 1 ? std::sqrt(m_acc[i].m2 / static_cast<double>(m_acc[i].n - 1)) : 0.0;
    }
}

std::optional<std::size_t> matchPlannedPose(const Dwell& d, const std::vector<PlannedPose>& planned, const AssemblyOptions& options)
{
    std::optional<std::size_t> match;
    double bestDistance = 1.0;
    for (std::size_t i = 0; i < planned.size(); ++i) {
        const PlannedPose& p = planned[i];
        double distance = 0;
        for (int k = 0; k < 3; ++k)
            distance = std::max(distance, std::abs(d.mean[static_cast<std::size_t>(5 + k)] - p.axes[k]) / options.matchToleranceMm);
        distance = std::max(distance, std::abs(std::remainder(d.mean[3] - p.axes[3], 360.0)) / options.matchToleranceDeg);
        distance = std::max(distance, std::abs(d.mean[4] - p.axes[4]) / options.matchToleranceDeg);
        if (distance <= bestDistance) {
            bestDistance = distance;
            match = i;
        }
    }
    return match;
}

int limitToProgrammedDwells(std::vector<Dwell>& dwells, const std::vector<PlannedPose>& planned, const AssemblyOptions& options)
{
    int limited = 0;
    for (Dwell& d : dwells) {
        d.windowEnd.reset();
        if (d.machineSamples == 0)
            continue;
        if (const auto match = matchPlannedPose(d, planned, options);
            match && planned[*match].dwellSeconds && planned[*match].stopAfter && !planned[*match].stopBefore) {
            d.windowEnd = d.start + *planned[*match].dwellSeconds;
            ++limited;
        }
    }
    return limited;
}

std::expected<AssemblyResult, SolverError> assembleSession(const std::vector<Dwell>& dwells, double calibratedLengthMm,
                                                           const Eigen::Vector3d& centre,
                                                           const std::optional<std::vector<PlannedPose>>& planned,
                                                           const AssemblyOptions& options, int minimumMeasurements)
{
    if (dwells.empty())
        return std::unexpected(SolverError{fmt::format("the machine log has no dwell: no interval of at least {} s in which every "
                                                       "reading stays within ±1 µm / ±1 arcsec of its median",
                                                       options.minDwellSeconds)});
    AssemblyResult result;
    result.dwells = static_cast<int>(dwells.size());
    result.session.centre = centre;
    result.session.nominalLength = calibratedLengthMm;
    std::map<int, int> measuredPerPose;
    for (std::size_t dwellIndex = 0; dwellIndex < dwells.size(); ++dwellIndex) {
        const Dwell& d = dwells[dwellIndex];
        // The planned pose whose commanded axes the readings match (θ4 modulo 360°).
        std::optional<int> pose;
        std::optional<double> poseBar;
        if (planned)
            if (const auto match = matchPlannedPose(d, *planned, options)) {
                pose = (*planned)[*match].number;
                poseBar = (*planned)[*match].barMm;
            }
        std::string reason;
        if (d.machineSamples == 0)
            reason = fmt::format("no machine readings after the first {} s (settling)", options.settleSeconds);
        else if (d.ballbarSamples == 0 && d.windowEnd && *d.windowEnd <= d.start + options.settleSeconds)
            reason = fmt::format("the programmed dwell ({:.3g} s) is not longer than the settling time {} s: nothing to average",
                                 *d.windowEnd - d.start, options.settleSeconds);
        else if (d.ballbarSamples == 0)
            reason = "no ball-bar samples (the bar not attached, out of its range, or not recording)";
        else if (d.ballbarStdUm > options.maxStdUm)
            reason = fmt::format("ball-bar standard deviation {:.3f} µm above --max-std-um {} (vibration or a loose bar)", d.ballbarStdUm,
                                 options.maxStdUm);
        else if (planned && !pose)
            reason = "matches no planned pose";
        if (!reason.empty()) {
            result.leftOut.push_back({d.start, d.end, reason, pose});
            continue;
        }
        model::Measurement m;
        for (int k = 0; k < 5; ++k)
            m.encodersDeg[k] = d.mean[static_cast<std::size_t>(k)];
        // The controller's A axis is unwrapped over the program; the session holds the angle.
        m.encodersDeg[3] = std::remainder(m.encodersDeg[3], 360.0);
        m.actuators = Eigen::Vector3d(d.mean[5], d.mean[6], d.mean[7]);
        m.length = d.calibratedMm.value_or(calibratedLengthMm) + 1e-3 * d.ballbarMeanUm;
        m.barNominalMm = poseBar;
        m.lengthStdUm = d.ballbarStdUm;
        m.samples = d.ballbarSamples;
        result.maxStdUm = std::max(result.maxStdUm, d.ballbarStdUm);
        result.session.measurements.push_back(m);
        result.measurementPoses.push_back(pose);
        result.measurementDwells.push_back(dwellIndex);
        if (pose)
            ++measuredPerPose[*pose];
    }
    if (planned) {
        std::set<int> listed;
        for (const PlannedPose& p : *planned)
            if (listed.insert(p.number).second && !measuredPerPose.contains(p.number))
                result.missingPoses.push_back(p.number);
        for (const auto& [pose, count] : measuredPerPose)
            if (count > 1)
                result.revisitedPoses.push_back(pose);
    }
    const int n = static_cast<int>(result.session.measurements.size());
    if (n < minimumMeasurements)
        return std::unexpected(SolverError{fmt::format("{} measurement{} assembled from {} dwell{} ({} left out): the identification "
                                                       "needs at least {}",
                                                       n, n == 1 ? "" : "s", dwells.size(), dwells.size() == 1 ? "" : "s",
                                                       result.leftOut.size(), minimumMeasurements)});
    return result;
}

} // namespace hc::solver
