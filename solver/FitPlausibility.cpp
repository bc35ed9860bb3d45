#include "solver/FitPlausibility.h"

#include "model/Kinematics.h"
#include "model/Units.h"
#include "model/ErrorParameters.h"


#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <optional>

namespace hc::solver::detail {

namespace {

using model::kMmPerUm;

/// A fit this far above any ball-bar noise means wrong data, not a machine to compensate.
constexpr double kImplausibleRmsUm = 50.0;
/// A left-out pose is inconsistent with the others when the refit without it predicts it worse
/// than 2 k σ̂ (k = outlierSigmas) and than ten times the ball-bar's ±0.5 µm accuracy: a pose of
/// high leverage is predicted to a few µm only, even on clean data (seen: 2.3 µm in 200 random
/// prototypes), so a smaller floor would blame good poses.
constexpr double kInconsistentFloorUm = 5.0;
/// At most this many poses are looked for one by one (leave-one-out refits, greedily).
constexpr int kMaxSuspectPoses = 3;


} // namespace

std::optional<Finding> plausibilityProblem(const CalibrationSummary& fit, const std::vector<int>& rowOf)
{
    for (const int stage : {1, 2}) {
        const StageReport& s = stage == 1 ? fit.stage1 : fit.stage2;
        if (s.residualsUm.empty())
            continue;
        if (s.residualRmsUm > kImplausibleRmsUm) {
            Finding f{.kind = Finding::Kind::ResidualsHigh, .stage = stage, .magnitude = s.residualRmsUm};
            for (const int p : s.outliers)
                f.rows.push_back(rowOf[static_cast<std::size_t>(p - 1)]);
            return f;
        }
    }
    for (const bool sigma : {false, true}) {
        const model::ErrorParameters& values = sigma ? fit.sigma : fit.estimate;
        if (const auto i = model::mostImplausible(values)) {
            const auto& info = model::parameterCatalogue()[static_cast<std::size_t>(*i)];
            Finding f{.kind = sigma ? Finding::Kind::SigmaImplausible : Finding::Kind::EstimateImplausible, .magnitude = values.at(*i),
                      .limit = model::plausibleLimit(info.unit)};
            f.parameter = std::string(info.name);
            f.unit = info.unit;
            return f;
        }
    }
    return std::nullopt;
}

namespace {

PoseMisfit misfitOf(const model::MachineGeometry& geometry, const model::ErrorParameters& estimate, const Eigen::Vector3d& centre,
                    const model::Measurement& m, bool legs)
{
    const model::Machine machine{geometry, estimate};
    const model::JointReadings r = m.readings();
    const Eigen::Vector3d c = centre + kMmPerUm * Eigen::Vector3d(estimate.centre[0], estimate.centre[1], estimate.centre[2]);
    PoseMisfit out;
    out.lengthUm = ((model::forwardKinematics(machine, r).q - c).norm() - m.length) / kMmPerUm;
    if (legs) {
        const Eigen::Vector3d d = model::actuatorReadings(machine, r) - m.actuators;
        out.actuatorsUm = d.norm() / kMmPerUm;
        Eigen::Index worst = 0;
        d.cwiseAbs().maxCoeff(&worst);
        out.worstActuator = static_cast<int>(worst);
    }
    return out;
}

} // namespace

/// The nominal centre, checked against the centre the poses themselves give: the nominal tool
/// tips lie on spheres of the measured lengths about the real centre, to within the machine's
/// small errors. A fit of that centre (trimmed, so that a few misread poses do not move it)
/// more than a plausible centre error away means the session's centre is wrong. Empty when fine.
std::optional<Finding> centreProblem(const model::MachineGeometry& geometry, const model::MeasurementSession& session)
{
    const model::Machine nominal{geometry, {}};
    std::vector<Eigen::Vector3d> tips;
    std::vector<double> lengths;
    for (const auto& m : session.measurements) {
        tips.push_back(model::forwardKinematics(nominal, m.readings()).q);
        lengths.push_back(m.length);
    }
    const int n = static_cast<int>(tips.size());
    std::vector<bool> use(static_cast<std::size_t>(n), true);
    Eigen::Vector3d c = session.centre;
    auto fit = [&]() {
        for (int iteration = 0; iteration < 50; ++iteration) {
            Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
            Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
            for (int k = 0; k < n; ++k) {
                if (!use[static_cast<std::size_t>(k)])
                    continue;
                const Eigen::Vector3d d = tips[static_cast<std::size_t>(k)] - c;
                const double norm = d.norm();
                if (!(norm > 0))
                    continue;
                const Eigen::Vector3d g = -d / norm;
                const double r = norm - lengths[static_cast<std::size_t>(k)];
                JtJ += g * g.transpose();
                Jtr += g * r;
            }
            const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
            if (!step.allFinite())
                return;
            c += step;
            if (step.norm() < 1e-9)
                return;
        }
    };
    fit();
    std::vector<double> absResiduals;
    for (int k = 0; k < n; ++k)
        absResiduals.push_back(std::abs((tips[static_cast<std::size_t>(k)] - c).norm() - lengths[static_cast<std::size_t>(k)]));
    std::vector<double> sorted = absResiduals;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double median = sorted[static_cast<std::size_t>(n / 2)];
    for (int k = 0; k < n; ++k)
        use[static_cast<std::size_t>(k)] = absResiduals[static_cast<std::size_t>(k)] <= std::max(10.0 * median, 0.1);
    fit();
    const Eigen::Vector3d offset = c - session.centre;
    if (!offset.allFinite() || offset.norm() <= model::kMaxErrorUm * kMmPerUm)
        return std::nullopt;
    Finding f{.kind = Finding::Kind::CentreOff, .magnitude = offset.norm()};
    Eigen::Index axis = 0;
    offset.cwiseAbs().maxCoeff(&axis);
    f.axis = std::abs(offset[axis]) > 0.95 * offset.norm() ? static_cast<int>(axis) : -1;
    f.offset = offset;
    f.found = c;
    f.nominal = session.centre;
    return f;
}

namespace {

bool stagesConverged(const CalibrationSummary& fit) { return fit.status == CalibrationStatus::Ok; }

/// A refit without some poses that is a result: converged, plausible.
struct Refit {
    std::vector<int> rows; ///< session rows fitted
    CalibrationSummary fit;
    double sumSquares = 0; ///< Σ r² of both stages
};

std::optional<Refit> refit(std::vector<int> rows, const IdentificationOptions& options, const RowsFit& fit)
{
    Refit r;
    r.rows = std::move(rows);
    r.fit = fit(r.rows, options);
    if (!stagesConverged(r.fit))
        return std::nullopt;
    for (const StageReport* s : {&r.fit.stage1, &r.fit.stage2})
        for (const double v : s->residualsUm)
            r.sumSquares += v * v;
    return r;
}

} // namespace

/// Look for the few poses (at most kMaxSuspectPoses) that make an implausible fit plausible when
/// left out: greedily, each round refits without each remaining pose in turn and keeps the
/// removal that fits the others best. A pose counts as a culprit only when the plausible refit
/// without it predicts it badly. Returns the suspect session rows (empty: not single poses).
Suspects findSuspects(const model::MachineGeometry& geometry, const model::MeasurementSession& session, std::vector<int> rows,
                      const IdentificationOptions& options, const RowsFit& fit, bool& cancelled)
{
    IdentificationOptions quiet = options;
    quiet.progress = nullptr;
    quiet.computeUncertainty = false;
    std::vector<int> removed;
    for (int round = 0; round < kMaxSuspectPoses && static_cast<int>(rows.size()) > 19; ++round) {
        std::optional<Refit> best;
        int bestRow = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (options.cancel && options.cancel->load()) {
                cancelled = true;
                return {};
            }
            std::vector<int> others = rows;
            others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
            auto r = refit(std::move(others), quiet, fit);
            if (r && (!best || r->sumSquares < best->sumSquares)) {
                best = std::move(r);
                bestRow = rows[i];
            }
        }
        if (!best)
            return {};
        removed.push_back(bestRow);
        rows = best->rows;
        if (plausibilityProblem(best->fit, rows))
            continue;
        // The others are consistent: is each removed pose really inconsistent with them?
        Suspects out;
        const double s1 = best->fit.stage1.sigmaHat;
        const double s2 = options.identifyLegs ? best->fit.stage2.sigmaHat : 0.0;
        out.lengthThresholdUm = std::max(2 * options.outlierSigmas * (std::isfinite(s1) ? s1 : 0.0), kInconsistentFloorUm);
        out.actuatorThresholdUm = std::max(2 * options.outlierSigmas * (std::isfinite(s2) ? s2 : 0.0), kInconsistentFloorUm);
        std::sort(removed.begin(), removed.end());
        for (const int row : removed) {
            const PoseMisfit m = misfitOf(geometry, best->fit.estimate, session.centre,
                                          session.measurements[static_cast<std::size_t>(row - 1)], options.identifyLegs);
            if (!(std::abs(m.lengthUm) > out.lengthThresholdUm || m.actuatorsUm > out.actuatorThresholdUm))
                return {};
            out.misfits.push_back(m);
        }
        out.rows = removed;
        return out;
    }
    return {};
}

std::vector<Finding> suspectFindings(const Suspects& suspects)
{
    std::vector<Finding> out;
    for (std::size_t i = 0; i < suspects.rows.size(); ++i) {
        const PoseMisfit& m = suspects.misfits[i];
        const bool length = std::abs(m.lengthUm) > suspects.lengthThresholdUm;
        const bool actuators = m.actuatorsUm > suspects.actuatorThresholdUm;
        Finding f{.kind = Finding::Kind::InconsistentPose, .pose = suspects.rows[i], .magnitude = length ? std::abs(m.lengthUm) : m.actuatorsUm};
        f.channel = length && actuators ? Finding::Channel::Both : length ? Finding::Channel::Length : Finding::Channel::Actuators;
        f.actuator = m.worstActuator;
        out.push_back(f);
    }
    return out;
}

} // namespace hc::solver::detail
