#include "solver/Identification.h"

#include "model/Kinematics.h"
#include "model/SerialChain.h"
#include <fmt/format.h>
#include "model/Units.h"
#include "solver/CeresLogging.h"
#include "solver/FitPlausibility.h"
#include "solver/NumericalRank.h"

#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <expected>
#include <map>
#include <memory>

namespace hc::solver {

namespace {

using model::kMmPerUm;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A residual smaller than this is never an outlier (a tenth of the QC10's ±0.5 µm).
constexpr double kOutlierFloorUm = 0.05;
/// Identifiable combinations one ball-bar centre determines (26 − 6 rigid-motion − 2 internal),
/// and leg combinations the actuator readings determine.
constexpr int kExpectedStage1Rank = 18;
constexpr int kExpectedStage2Rank = 20;

/// Stage-1 residual (Eq. 13): ‖q(θ^m + δθ, β) − (c̄ + δc)‖ − l^m, in µm. Parameters: the 23 serial
/// errors then δc (arcsec, µm).
struct BallbarResidual {
    const model::MachineGeometry* geometry = nullptr;
    std::array<double, 5> readings{};
    Eigen::Vector3d centre;
    double length = 0;

    template <typename T>
    bool operator()(const T* p, T* residual) const
    {
        using std::sqrt;
        const model::Vec3<T> q = model::toolTip(*geometry, p, readings.data());
        const T mm(kMmPerUm);
        const model::Vec3<T> c(T(centre.x()) + p[model::kSerialCount + 0] * mm, T(centre.y()) + p[model::kSerialCount + 1] * mm,
                               T(centre.z()) + p[model::kSerialCount + 2] * mm);
        residual[0] = (sqrt((q - c).squaredNorm()) - T(length)) / mm;
        return true;
    }
};

/// Stage-2 residuals (Eq. 12): the legs' actuator readings for the platform pose that the
/// stage-1 model gives, minus the measured readings, in µm. Parameters: the 21 leg errors.
struct LegResidual {
    const model::MachineGeometry* geometry = nullptr;
    model::RigidTransform<double> platform;
    Eigen::Vector3d actuators;

    template <typename T>
    bool operator()(const T* legs, T* residual) const
    {
        const model::RigidTransform<T> pose = platform.cast<T>();
        for (int i = 0; i < 3; ++i)
            residual[i] = (model::actuatorReading(*geometry, pose, legs, i) - T(actuators[i])) / T(kMmPerUm);
        return true;
    }
};

/// Steps restricted to span(B): the minimum-norm solution in arcsec/µm never moves along the
/// unidentifiable combinations (analysis.md).
class SubspaceManifold final : public ceres::Manifold {
public:
    explicit SubspaceManifold(Eigen::MatrixXd basis) : m_basis(std::move(basis)) {}
    int AmbientSize() const override { return static_cast<int>(m_basis.rows()); }
    int TangentSize() const override { return static_cast<int>(m_basis.cols()); }
    bool Plus(const double* x, const double* delta, double* out) const override
    {
        Eigen::Map<Eigen::VectorXd>(out, m_basis.rows()) =
            Eigen::Map<const Eigen::VectorXd>(x, m_basis.rows()) + m_basis * Eigen::Map<const Eigen::VectorXd>(delta, m_basis.cols());
        return true;
    }
    bool PlusJacobian(const double*, double* jacobian) const override
    {
        Eigen::Map<RowMajorMatrix>(jacobian, m_basis.rows(), m_basis.cols()) = m_basis;
        return true;
    }
    bool Minus(const double* y, const double* x, double* out) const override
    {
        Eigen::Map<Eigen::VectorXd>(out, m_basis.cols()) =
            m_basis.transpose() * (Eigen::Map<const Eigen::VectorXd>(y, m_basis.rows()) - Eigen::Map<const Eigen::VectorXd>(x, m_basis.rows()));
        return true;
    }
    bool MinusJacobian(const double*, double* jacobian) const override
    {
        Eigen::Map<RowMajorMatrix>(jacobian, m_basis.cols(), m_basis.rows()) = m_basis.transpose();
        return true;
    }

private:
    Eigen::MatrixXd m_basis; // n × L, orthonormal columns
};

class ProgressCallback final : public ceres::IterationCallback {
public:
    ProgressCallback(int stage, const IdentificationOptions& options) : m_stage(stage), m_options(options) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override
    {
        if (m_options.progress)
            m_options.progress({m_stage, s.iteration, s.cost});
        if (m_options.cancel && m_options.cancel->load())
            return ceres::SOLVER_ABORT;
        return ceres::SOLVER_CONTINUE;
    }

private:
    int m_stage;
    const IdentificationOptions& m_options;
};

using CostFunctions = std::vector<std::unique_ptr<ceres::CostFunction>>;

/// An automatically differentiated cost function owning `functor`, without a leak if the
/// allocation of the cost function itself throws.
template <typename Functor, int Residuals, int Parameters>
std::unique_ptr<ceres::CostFunction> autoDiffCost(Functor functor)
{
    auto owned = std::make_unique<Functor>(std::move(functor));
    auto cost = std::make_unique<ceres::AutoDiffCostFunction<Functor, Residuals, Parameters>>(owned.get());
    owned.release(); // the cost function owns it now
    return cost;
}

/// Residuals and dense Jacobian (unweighted) of all blocks at x; false when any value is not finite.
bool evaluate(const CostFunctions& costs, const std::vector<double>& x, Eigen::VectorXd& r, Eigen::MatrixXd& J)
{
    const int n = static_cast<int>(x.size());
    int m = 0;
    for (const auto& c : costs)
        m += c->num_residuals();
    r.resize(m);
    J.resize(m, n);
    RowMajorMatrix block;
    int row = 0;
    const double* params[] = {x.data()};
    for (const auto& c : costs) {
        const int k = c->num_residuals();
        block.resize(k, n);
        double* jacobians[] = {block.data()};
        if (!c->Evaluate(params, r.data() + row, jacobians))
            return false;
        J.middleRows(row, k) = block;
        row += k;
    }
    return r.allFinite() && J.allFinite();
}

std::vector<WeightedName> heaviest(const Eigen::VectorXd& v, const std::vector<std::string>& names)
{
    std::vector<int> order(static_cast<std::size_t>(v.size()));
    for (int i = 0; i < v.size(); ++i)
        order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
    // Sign convention: the heaviest component is positive.
    const double sign = v[order.front()] < 0 ? -1.0 : 1.0;
    std::vector<WeightedName> out;
    for (const int i : order) {
        if (out.size() >= 6 || (std::abs(v[i]) < 0.1 && !out.empty()))
            break;
        out.push_back({names[static_cast<std::size_t>(i)], sign * v[i]});
    }
    return out;
}

Termination terminationOf(ceres::TerminationType t, bool cancelled)
{
    if (cancelled)
        return Termination::Cancelled;
    switch (t) {
    case ceres::CONVERGENCE:
        return Termination::Convergence;
    case ceres::NO_CONVERGENCE:
        return Termination::NoConvergence;
    case ceres::FAILURE:
        return Termination::Failure;
    case ceres::USER_SUCCESS:
        return Termination::UserSuccess;
    case ceres::USER_FAILURE:
        return Termination::UserFailure;
    }
    return Termination::Failure;
}

/// Solve one stage from zero on the identifiable subspace and report identifiability and
/// uncertainty. `costs` outlive the problem, which only borrows them (the identifiability at
/// the solution evaluates them again).
StageReport solveStage(int stage, const CostFunctions& costs, int poses, std::vector<std::string> names,
                       const IdentificationOptions& options, std::vector<double>& x, bool& cancelled)
{
    const int n = static_cast<int>(names.size());
    StageReport report;
    report.parameters = n;
    report.measurements = poses;
    report.names = names;
    x.assign(static_cast<std::size_t>(n), 0.0);

    // Declared before the problem, so they outlive it: the problem only borrows them.
    std::unique_ptr<ceres::LossFunction> loss;
    if (options.loss == RobustLoss::Huber)
        loss = std::make_unique<ceres::HuberLoss>(options.lossScaleUm);
    else if (options.loss == RobustLoss::Cauchy)
        loss = std::make_unique<ceres::CauchyLoss>(options.lossScaleUm);
    std::unique_ptr<ceres::Manifold> subspace;
    ceres::Problem::Options problemOptions;
    problemOptions.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problemOptions.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problemOptions.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problemOptions);

    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    const bool finite = evaluate(costs, x, r, J);
    report.residuals = static_cast<int>(r.size());
    if (!finite) {
        report.termination = Termination::Failure;
        report.message = "the model gives non-finite residuals for these measurements (readings outside any real pose)";
        return report;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd0(J, Eigen::ComputeFullV);
    const int L0 = numericalRank(svd0.singularValues(), options.rankTolerance);
    report.initialCostUm2 = 0.5 * r.squaredNorm();
    if (L0 == 0) {
        report.termination = Termination::Failure;
        report.message = "the Jacobian is zero: the measurements carry no information";
        return report;
    }
    subspace = std::make_unique<SubspaceManifold>(svd0.matrixV().leftCols(L0));
    problem.AddParameterBlock(x.data(), n, subspace.get());
    for (const auto& c : costs)
        problem.AddResidualBlock(c.get(), loss.get(), x.data());

    ceres::Solver::Options solverOptions;
    solverOptions.minimizer_type = ceres::TRUST_REGION;
    solverOptions.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solverOptions.linear_solver_type = ceres::DENSE_QR;
    solverOptions.max_num_iterations = options.maxIterations;
    // The problem is small, smooth and well scaled on its subspace: start as Gauss–Newton
    // (large trust region) and stop once a step no longer changes the cost or the estimate.
    solverOptions.initial_trust_region_radius = 1e12;
    // Lengths of ~1.5 m in double carry ~2e-10 µm of rounding, so the cost is only known to
    // ~1e-9 relative: tighter tolerances would only wander in that noise.
    solverOptions.function_tolerance = 1e-9;
    solverOptions.gradient_tolerance = 1e-16;
    solverOptions.parameter_tolerance = 1e-10;
    solverOptions.num_threads = 1;
    solverOptions.logging_type = ceres::SILENT;
    ProgressCallback callback(stage, options);
    solverOptions.callbacks.push_back(&callback);
    solverOptions.update_state_every_iteration = false;

    ceres::Solver::Summary summary;
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Solve(solverOptions, &problem, &summary);
    report.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cancelled = options.cancel && options.cancel->load();
    report.termination = terminationOf(summary.termination_type, cancelled);
    report.message = summary.message;
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.finalCostUm2 = summary.final_cost;
    report.estimate = x;
    if (cancelled || summary.termination_type != ceres::CONVERGENCE)
        return report;

    // Identifiability at the solution.
    if (!evaluate(costs, x, r, J)) {
        report.termination = Termination::Failure;
        report.message = "the solution gives non-finite residuals";
        return report;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    report.singularValues.assign(s.data(), s.data() + s.size());
    const int L = numericalRank(s, options.rankTolerance);
    report.rank = L;
    report.rankThreshold = s[0] * options.rankTolerance;
    report.gap = L < s.size() && s[L] > 0 ? s[L - 1] / s[L] : 0.0;
    for (int k = L; k < n; ++k)
        report.unidentifiable.push_back(heaviest(svd.matrixV().col(k), names));
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    for (int k = 0; k < L; ++k)
        report.baseParameters.push_back(names[static_cast<std::size_t>(qr.colsPermutation().indices()[k])]);

    report.residualsUm.assign(r.data(), r.data() + r.size());
    const int m = static_cast<int>(r.size());
    report.residualRmsUm = std::sqrt(r.squaredNorm() / m);
    const double dof = m - L;
    // σ̂² = Σ r² / (m − L) (analysis.md) from the plain residuals: with a robust loss Ceres' cost
    // is ½ Σ ρ(r²), not ½ Σ r².
    report.sigmaHat = dof > 0 ? std::sqrt(r.squaredNorm() / dof) : std::numeric_limits<double>::quiet_NaN();

    // Outliers: a residual beyond k σ̂ (analysis.md), or beyond k as an externally studentised
    // residual r_i / (σ̂_(i) √(1 − h_ii)). The second matters: with m − L degrees of freedom no
    // residual can exceed √(m − L) σ̂, so for 32 poses and rank 18 the plain rule alone never fires.
    const Eigen::MatrixXd UL = svd.matrixU().leftCols(L);
    const double sumSq = r.squaredNorm();
    const int perPose = poses > 0 ? m / poses : 1;
    for (int p = 0; p < poses; ++p) {
        bool flagged = false;
        for (int k = 0; k < perPose; ++k) {
            const int i = p * perPose + k;
            const double v = std::abs(r[i]);
            if (dof > 0 && v > options.outlierSigmas * report.sigmaHat)
                flagged = true;
            const double h = UL.row(i).squaredNorm();
            // Below kOutlierFloorUm a residual is rounding or instrument noise whatever its ratio.
            if (dof > 1 && h < 1.0 - 1e-9 && v > kOutlierFloorUm) {
                const double s2 = (sumSq - r[i] * r[i] / (1.0 - h)) / (dof - 1);
                if (s2 > 0 && v / std::sqrt(s2 * (1.0 - h)) > options.outlierSigmas)
                    flagged = true;
            }
            if (loss) {
                double rho[3];
                loss->Evaluate(v * v, rho);
                if (rho[1] < 0.5)
                    flagged = true;
            }
        }
        if (flagged)
            report.outliers.push_back(p + 1);
    }

    // Covariance σ̂² · V_L Σ_L⁻² V_Lᵀ, computed by Ceres on the subspace and lifted to the
    // ambient parameters.
    report.sigma.assign(static_cast<std::size_t>(n), 0.0);
    if (dof > 0 && options.computeUncertainty) {
        ceres::Covariance::Options covOptions;
        covOptions.algorithm_type = ceres::DENSE_SVD;
        covOptions.null_space_rank = -1;
        covOptions.min_reciprocal_condition_number = options.rankTolerance * options.rankTolerance;
        covOptions.num_threads = 1;
        ceres::Covariance covariance(covOptions);
        std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
        if (covariance.Compute(blocks, &problem)) {
            RowMajorMatrix C(n, n);
            covariance.GetCovarianceBlock(x.data(), x.data(), C.data());
            C *= report.sigmaHat * report.sigmaHat;
            for (int i = 0; i < n; ++i)
                report.sigma[static_cast<std::size_t>(i)] = std::sqrt(std::max(0.0, C(i, i)));
            for (int i = 0; i < n; ++i)
                for (int j = i + 1; j < n; ++j) {
                    const double d = std::sqrt(C(i, i) * C(j, j));
                    if (d > 0 && std::abs(C(i, j) / d) > 0.9)
                        report.strongCorrelations.push_back({names[static_cast<std::size_t>(i)], names[static_cast<std::size_t>(j)], C(i, j) / d});
                }
            std::sort(report.strongCorrelations.begin(), report.strongCorrelations.end(),
                      [](const Correlation& a, const Correlation& b) { return std::abs(a.coefficient) > std::abs(b.coefficient); });
            if (report.strongCorrelations.size() > 20)
                report.strongCorrelations.resize(20);
        } else {
            report.message += "; covariance could not be computed";
        }
    }
    return report;
}

std::vector<std::string> namesOf(std::span<const model::ParameterInfo> infos)
{
    std::vector<std::string> names;
    for (const auto& p : infos)
        names.emplace_back(p.name);
    return names;
}

bool converged(const StageReport& s)
{
    // NO_CONVERGENCE (iteration limit) is not a result to compensate a machine with.
    return s.termination == Termination::Convergence || s.termination == Termination::UserSuccess;
}

/// Why a converged stage is still no model to compensate with: the poses determine fewer
/// combinations than they should (a degenerate plan).
std::optional<Finding> degenerate(const StageReport& s, int expectedRank, int stage)
{
    if (s.rank < expectedRank)
        return Finding{.kind = Finding::Kind::Degenerate, .stage = stage, .rank = s.rank, .expectedRank = expectedRank, .parameters = s.parameters};
    return std::nullopt;
}

/// The summary says `findings`, as data and in its English message.
void setFindings(CalibrationSummary& summary, std::vector<Finding> findings)
{
    summary.findings = std::move(findings);
    summary.message = describe(summary.findings, summary);
}

/// Both stages on `session` (poses numbered 1..n in their order), judged only for convergence
/// and rank: the caller judges plausibility.
CalibrationSummary solveBoth(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                             const IdentificationOptions& options)
{
    CalibrationSummary result;
    const int poses = static_cast<int>(session.measurements.size());
    std::vector<model::JointReadings> readings;
    readings.reserve(session.measurements.size());
    for (const auto& m : session.measurements)
        readings.push_back(m.readings());

    // Stage 1: serial chain + ball-bar centre, 26 parameters.
    CostFunctions costs;
    for (int k = 0; k < poses; ++k) {
        BallbarResidual f;
        f.geometry = &geometry;
        for (int j = 0; j < 5; ++j)
            f.readings[static_cast<std::size_t>(j)] = readings[static_cast<std::size_t>(k)][j];
        f.centre = session.centre;
        f.length = session.measurements[static_cast<std::size_t>(k)].length;
        costs.push_back(autoDiffCost<BallbarResidual, 1, model::kStage1Count>(f));
    }
    std::vector<std::string> names1 = namesOf(model::serialParameters());
    for (const auto& p : model::centreParameters())
        names1.emplace_back(p.name);
    std::vector<double> x1;
    bool cancelled = false;
    result.stage1 = solveStage(1, costs, poses, names1, options, x1, cancelled);
    for (int i = 0; i < model::kStage1Count && i < static_cast<int>(x1.size()); ++i) {
        result.estimate.at(i) = x1[static_cast<std::size_t>(i)];
        if (i < static_cast<int>(result.stage1.sigma.size()))
            result.sigma.at(i) = result.stage1.sigma[static_cast<std::size_t>(i)];
    }
    if (cancelled) {
        result.status = CalibrationStatus::Cancelled;
        setFindings(result, {Finding{.kind = Finding::Kind::Cancelled, .stage = 1}});
        return result;
    }
    if (!converged(result.stage1)) {
        setFindings(result, {Finding{.kind = Finding::Kind::StageFailed, .stage = 1, .termination = result.stage1.termination.value_or(Termination::Failure), .detail = result.stage1.message}});
        return result;
    }
    if (auto why = degenerate(result.stage1, kExpectedStage1Rank, 1)) {
        setFindings(result, {*why});
        return result;
    }

    if (options.identifyLegs) {
        // Stage 2: the legs, from the actuator readings and the platform pose the stage-1 model
        // gives for the central-leg readings (Eq. 12).
        const model::Machine stage1Model{geometry, result.estimate};
        costs.clear();
        for (int k = 0; k < poses; ++k) {
            LegResidual f;
            f.geometry = &geometry;
            f.platform = model::platformPose(stage1Model, readings[static_cast<std::size_t>(k)]);
            f.actuators = session.measurements[static_cast<std::size_t>(k)].actuators;
            costs.push_back(autoDiffCost<LegResidual, 3, model::kLegCount>(f));
        }
        std::vector<double> x2;
        result.stage2 = solveStage(2, costs, poses, namesOf(model::legParameters()), options, x2, cancelled);
        for (int i = 0; i < model::kLegCount && i < static_cast<int>(x2.size()); ++i) {
            result.estimate.legs[static_cast<std::size_t>(i)] = x2[static_cast<std::size_t>(i)];
            if (i < static_cast<int>(result.stage2.sigma.size()))
                result.sigma.legs[static_cast<std::size_t>(i)] = result.stage2.sigma[static_cast<std::size_t>(i)];
        }
        if (cancelled) {
            result.status = CalibrationStatus::Cancelled;
            setFindings(result, {Finding{.kind = Finding::Kind::Cancelled, .stage = 2}});
            return result;
        }
        if (!converged(result.stage2)) {
            setFindings(result, {Finding{.kind = Finding::Kind::StageFailed, .stage = 2, .termination = result.stage2.termination.value_or(Termination::Failure), .detail = result.stage2.message}});
            return result;
        }
        if (auto why = degenerate(result.stage2, kExpectedStage2Rank, 2)) {
            setFindings(result, {*why});
            return result;
        }
    }
    result.status = CalibrationStatus::Ok;
    setFindings(result, {Finding{.kind = Finding::Kind::Summary}});
    return result;
}


} // namespace

std::string_view terminationName(Termination termination)
{
    switch (termination) {
    case Termination::Convergence:
        return "CONVERGENCE";
    case Termination::NoConvergence:
        return "NO_CONVERGENCE";
    case Termination::Failure:
        return "FAILURE";
    case Termination::UserSuccess:
        return "USER_SUCCESS";
    case Termination::UserFailure:
        return "USER_FAILURE";
    case Termination::Cancelled:
        return "CANCELLED";
    }
    return "FAILURE";
}

std::optional<Finding> IdentificationOptions::check() const
{
    using Option = Finding::Option;
    const auto invalid = [](Option option, double value) {
        return Finding{.kind = Finding::Kind::OptionInvalid, .magnitude = value, .option = option};
    };
    if (maxIterations < 1 || maxIterations > 10000)
        return invalid(Option::MaxIterations, maxIterations);
    if (!(rankTolerance > 0 && rankTolerance < 1))
        return invalid(Option::RankTolerance, rankTolerance);
    if (loss != RobustLoss::None && !(lossScaleUm > 0))
        return invalid(Option::LossScale, lossScaleUm);
    if (!(outlierSigmas > 0))
        return invalid(Option::OutlierThreshold, outlierSigmas);
    if (!(maxLengthDeviationMm > 0))
        return invalid(Option::LengthTolerance, maxLengthDeviationMm);
    return std::nullopt;
}

std::string IdentificationOptions::validate() const
{
    // describe() words the refusal as the calibration reports it, "invalid options: …".
    constexpr std::string_view prefix = "invalid options: ";
    const auto invalid = check();
    return invalid ? describe(*invalid).substr(prefix.size()) : std::string();
}

namespace {

/// The session rows (1-based) a fit uses: all but the excluded ones; an error for a row the
/// session does not have.
std::expected<std::vector<int>, Finding> usedRows(const model::MeasurementSession& session, const IdentificationOptions& options)
{
    const int n = static_cast<int>(session.measurements.size());
    std::vector<bool> excluded(static_cast<std::size_t>(n), false);
    for (const int row : options.excludedRows) {
        if (row < 1 || row > n)
            return std::unexpected(Finding{.kind = Finding::Kind::RowNotInSession, .pose = row, .count = n});
        excluded[static_cast<std::size_t>(row - 1)] = true;
    }
    std::vector<int> rows;
    for (int row = 1; row <= n; ++row)
        if (!excluded[static_cast<std::size_t>(row - 1)])
            rows.push_back(row);
    return rows;
}

std::optional<Finding> validateRows(const model::MeasurementSession& session, const std::vector<int>& used, const IdentificationOptions& options)
{
    constexpr int kMinimum = 19; // one centre identifies 18 stage-1 parameters; σ̂ needs one more
    if (!session.centre.allFinite())
        return Finding{.kind = Finding::Kind::NoCentre};
    const std::size_t left = session.measurements.size() - used.size();
    if (static_cast<int>(used.size()) < kMinimum)
        return Finding{.kind = Finding::Kind::TooFewPoses, .count = static_cast<int>(used.size()), .excluded = static_cast<int>(left),
                       .minimum = kMinimum};
    std::vector<double> lengths;
    for (const int k : used) {
        const auto& m = session.measurements[static_cast<std::size_t>(k - 1)];
        if (!m.encodersDeg.allFinite() || !m.actuators.allFinite() || !std::isfinite(m.length))
            return Finding{.kind = Finding::Kind::NotFinite, .pose = k};
        if (m.length <= 0)
            return Finding{.kind = Finding::Kind::LengthNotPositive, .pose = k, .magnitude = m.length};
        // Readings no real pose gives: an angle beyond a full turn, a length beyond any machine.
        for (const int j : {0, 1, 3, 4})
            if (std::abs(m.encodersDeg[j]) > 360.0)
                return Finding{.kind = Finding::Kind::EncoderBeyondTurn, .pose = k, .magnitude = m.encodersDeg[j], .axis = j};
        if (std::abs(m.encodersDeg[2]) > 5000.0)
            return Finding{.kind = Finding::Kind::TravelUnreal, .pose = k, .magnitude = m.encodersDeg[2]};
        for (int i = 0; i < 3; ++i)
            if (!(m.actuators[i] > 0.0 && m.actuators[i] < 10000.0))
                return Finding{.kind = Finding::Kind::ActuatorUnreal, .pose = k, .magnitude = m.actuators[i], .actuator = i};
        lengths.push_back(m.length);
    }
    double reference = session.nominalLength;
    bool median = false;
    if (!(reference > 0)) {
        std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
        reference = lengths[lengths.size() / 2];
        median = true;
    }
    for (const int k : used) {
        // A pose on a bar of its own (a session on several bars) is checked against that bar.
        const model::Measurement& m = session.measurements[static_cast<std::size_t>(k - 1)];
        const double bar = m.barNominalMm.value_or(reference);
        if (std::abs(m.length - bar) > options.maxLengthDeviationMm)
            return Finding{.kind = Finding::Kind::LengthOff, .pose = k, .magnitude = m.length, .limit = options.maxLengthDeviationMm,
                           .reference = bar, .medianReference = median && !m.barNominalMm};
    }
    std::map<std::array<double, 5>, int> seen;
    for (const int k : used) {
        const auto& e = session.measurements[static_cast<std::size_t>(k - 1)].encodersDeg;
        const auto [it, inserted] = seen.emplace(std::array<double, 5>{e[0], e[1], e[2], e[3], e[4]}, k);
        if (!inserted)
            return Finding{.kind = Finding::Kind::DuplicatePose, .rows = {it->second, k}};
    }
    return std::nullopt;
}

model::MeasurementSession subset(const model::MeasurementSession& session, const std::vector<int>& rows)
{
    model::MeasurementSession out;
    out.centre = session.centre;
    out.nominalLength = session.nominalLength;
    out.notes = session.notes;
    for (const int row : rows)
        out.measurements.push_back(session.measurements[static_cast<std::size_t>(row - 1)]);
    return out;
}


} // namespace

std::optional<Finding> checkSession(const model::MeasurementSession& session, const IdentificationOptions& options)
{
    const auto rows = usedRows(session, options);
    if (!rows)
        return rows.error();
    return validateRows(session, *rows, options);
}

std::string validateSession(const model::MeasurementSession& session, const IdentificationOptions& options)
{
    const auto refused = checkSession(session, options);
    return refused ? describe(*refused) : std::string();
}

CalibrationSummary calibrate(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                             const IdentificationOptions& options)
{
    silenceCeresLogging();
    CalibrationSummary result;
    if (auto invalid = options.check()) {
        setFindings(result, {*invalid});
        result.status = CalibrationStatus::InputRejected;
        return result;
    }
    const auto rows = usedRows(session, options);
    if (!rows) {
        setFindings(result, {rows.error()});
        result.status = CalibrationStatus::InputRejected;
        return result;
    }
    if (auto refused = validateRows(session, *rows, options)) {
        setFindings(result, {*refused});
        result.status = CalibrationStatus::InputRejected;
        return result;
    }
    for (int row = 1; row <= static_cast<int>(session.measurements.size()); ++row)
        if (!std::binary_search(rows->begin(), rows->end(), row))
            result.excludedRows.push_back(row);
    const model::MeasurementSession used = subset(session, *rows);
    // A centre that is off is absorbed into a minimum-norm model of millimetre "errors" with a
    // perfect fit: check it before solving.
    if (auto why = detail::centreProblem(geometry, used)) {
        result.status = CalibrationStatus::Implausible;
        setFindings(result, {*why});
        return result;
    }

    CalibrationSummary fit = solveBoth(geometry, used, options);
    fit.excludedRows = result.excludedRows;
    const bool rankProblem = fit.status == CalibrationStatus::Failed
        && ((fit.stage1.termination && converged(fit.stage1) && fit.stage1.rank < kExpectedStage1Rank)
            || (fit.stage2.termination && converged(fit.stage2) && fit.stage2.rank < kExpectedStage2Rank));
    // What is wrong: implausible values of a converged fit, or why the fit failed.
    std::vector<Finding> problem;
    if (fit.status != CalibrationStatus::Ok)
        problem = fit.findings;
    else if (auto implausible = detail::plausibilityProblem(fit, *rows))
        problem = {*implausible};
    // Flagged outliers of a plain least-squares fit pull the whole model: whether they dominate
    // it is decided by refitting without them (below). A robust loss already bounds them.
    const bool outliers = options.loss == RobustLoss::None && (!fit.stage1.outliers.empty() || !fit.stage2.outliers.empty());
    // Row numbers are the session's own.
    for (StageReport* stage : {&fit.stage1, &fit.stage2})
        for (int& pose : stage->outliers)
            pose = (*rows)[static_cast<std::size_t>(pose - 1)];
    if (fit.status == CalibrationStatus::Cancelled || rankProblem || (problem.empty() && !outliers))
        return fit; // cancelled, a degenerate plan (no pose is to blame), or a result

    // Not a result: find the poses to blame, if they are a few.
    bool cancelled = false;
    const detail::RowsFit fitRows = [&](const std::vector<int>& fitted, const IdentificationOptions& o) {
        return solveBoth(geometry, subset(session, fitted), o);
    };
    const detail::Suspects suspects = detail::findSuspects(geometry, session, *rows, options, fitRows, cancelled);
    if (cancelled) {
        fit.status = CalibrationStatus::Cancelled;
        setFindings(fit, {Finding{.kind = Finding::Kind::Cancelled, .stage = 0}});
        return fit;
    }
    if (!suspects.rows.empty()) {
        fit.status = CalibrationStatus::Implausible;
        fit.suspectRows = suspects.rows;
        setFindings(fit, detail::suspectFindings(suspects));
        return fit;
    }
    if (problem.empty())
        return fit; // outliers, but none the others cannot explain: a result, with them listed
    if (fit.status == CalibrationStatus::Ok)
        fit.status = CalibrationStatus::Implausible;
    setFindings(fit, std::move(problem));
    return fit;
}

} // namespace hc::solver
