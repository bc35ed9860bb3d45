#pragma once

// Two-stage identification with Ceres: stage 1 the serial chain and the ball-bar centre
// (26 parameters, Eq. 13), stage 2 the legs (21 parameters, Eq. 12), each with its
// identifiability (SVD rank, unidentifiable combinations, base parameters) and uncertainty.

#include "model/ErrorParameters.h"
#include "model/Measurement.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::solver {

enum class RobustLoss { None, Huber, Cauchy };

struct IterationProgress {
    int stage = 1;        ///< 1 or 2
    int iteration = 0;
    double cost = 0;      ///< ½ Σ r², r in µm
};

struct Finding;

struct IdentificationOptions {
    int maxIterations = 100;
    double rankTolerance = 1e-6;   ///< σ_i counts when σ_i > σ_1 · rankTolerance
    RobustLoss loss = RobustLoss::None;
    double lossScaleUm = 1.0;      ///< Huber / Cauchy scale
    double outlierSigmas = 4.0;    ///< residual > k σ̂ flags a measurement
    double maxLengthDeviationMm = 5.0; ///< a length this far from the median is refused as bad input
    bool identifyLegs = true;      ///< run stage 2
    bool computeUncertainty = true; ///< covariance (1σ, correlations); off for Monte Carlo
    /// Session rows (1-based, as reported) left out of the fit, explicitly; a row the session
    /// does not have is refused.
    std::vector<int> excludedRows;
    const std::atomic_bool* cancel = nullptr;
    std::function<void(const IterationProgress&)> progress; ///< called from the solving thread
    std::string validate() const;  ///< empty when valid; the English of check() without "invalid options: "
    std::optional<Finding> check() const; ///< the first invalid option (Finding::Kind::OptionInvalid)
};

struct WeightedName {
    std::string name;
    double weight = 0;
};

struct Correlation {
    std::string a, b;
    double coefficient = 0;
};

/// How a stage's solve ended: ceres::TerminationType, plus a stop on the caller's cancel request.
enum class Termination { Convergence, NoConvergence, Failure, UserSuccess, UserFailure, Cancelled };

/// The report's spelling: "CONVERGENCE", "NO_CONVERGENCE", "FAILURE", "USER_SUCCESS",
/// "USER_FAILURE", "CANCELLED" (Ceres' TerminationTypeToString, conventions §5).
std::string_view terminationName(Termination termination);

/// One identification stage, as reported (conventions §5 `calibrate` report).
struct StageReport {
    int parameters = 0;
    int measurements = 0;           ///< poses used
    int residuals = 0;              ///< residual count (stage 2: 3 per pose)
    int rank = 0;
    double rankThreshold = 0;       ///< σ_1 · tolerance
    double gap = 0;                 ///< σ_L / σ_{L+1} (0 when full rank)
    std::vector<double> singularValues;
    std::vector<std::vector<WeightedName>> unidentifiable; ///< v_{L+1} … v_n, heaviest first
    std::vector<std::string> baseParameters;               ///< QR with column pivoting
    std::vector<std::string> names;
    std::vector<double> estimate;   ///< arcsec / µm, minimum-norm
    std::vector<double> sigma;      ///< 1σ, same units (identifiable part)
    std::vector<Correlation> strongCorrelations; ///< |ρ| > 0.9
    std::vector<double> residualsUm; ///< per residual after the fit
    double residualRmsUm = 0;
    double sigmaHat = 0;            ///< √(Σ r² / (m − L)), µm
    std::vector<int> outliers;      ///< 1-based measurement rows
    std::optional<Termination> termination; ///< empty: the stage was never solved
    std::string message;
    int iterations = 0;
    double initialCostUm2 = 0;
    double finalCostUm2 = 0;
    double solveSeconds = 0;
};

/// What a calibration found, as data: the summary's English message is describe() of these, and
/// a user interface words them in its own language.
struct Finding {
    enum class Kind {
        Summary,             ///< a result: the stages' rank and residual RMS (from the stage reports)
        Cancelled,           ///< `stage` 1 or 2, or 0: while looking for the inconsistent poses
        StageFailed,         ///< `stage`, `termination`; `detail`: Ceres' own words
        Degenerate,          ///< `stage`: `rank` of `expectedRank` combinations (`parameters`)
        ResidualsHigh,       ///< `stage`: RMS `magnitude` µm; `rows`: the suspect session rows
        EstimateImplausible, ///< `parameter` = `magnitude` `unit`, beyond ±`limit`
        SigmaImplausible,    ///< 1σ of `parameter` = `magnitude` `unit`, beyond ±`limit`
        CentreOff,           ///< by `magnitude` mm, along `axis` (0..2, or -1: `offset`); `found`, `nominal`
        InconsistentPose,    ///< session row `pose`, off by `magnitude` µm in `channel` (`actuator` 0..2)
        // The input refused before solving (status InputRejected):
        OptionInvalid,       ///< `option` is out of range; `magnitude`: the value given
        RowNotInSession,     ///< row `pose` cannot be excluded: the session has rows 1 to `count`
        NoCentre,            ///< the session has no valid nominal ball-bar centre
        TooFewPoses,         ///< `count` poses used (`excluded` left out), at least `minimum` needed
        NotFinite,           ///< session row `pose` holds a value that is not a finite number
        LengthNotPositive,   ///< row `pose`: bar length `magnitude` mm ≤ 0
        EncoderBeyondTurn,   ///< row `pose`: encoder θ(`axis`+1) reads `magnitude`°, beyond a full turn
        TravelUnreal,        ///< row `pose`: central-leg reading t3 = `magnitude` mm
        ActuatorUnreal,      ///< row `pose`: actuator d(`actuator`+1) reads `magnitude` mm
        LengthOff,           ///< row `pose`: length `magnitude` mm is `magnitude − reference` from the
                             ///< `reference` mm (nominal, or the median when `medianReference`), beyond `limit` mm
        DuplicatePose,       ///< rows `rows[0]` and `rows[1]` hold identical encoder readings
    };
    /// The option an OptionInvalid finding names.
    enum class Option { MaxIterations, RankTolerance, LossScale, OutlierThreshold, LengthTolerance };
    /// Where a pose is off: the bar length (check θ4, θ5, the bar), the actuator readings (check
    /// that actuator), or both (check θ1, θ2, t3).
    enum class Channel { Length, Actuators, Both };

    Kind kind = Kind::Summary;
    int stage = 0;
    int pose = 0;
    double magnitude = 0;
    double limit = 0;
    int rank = 0, expectedRank = 0, parameters = 0;
    Termination termination = Termination::Failure;
    std::string parameter{};
    model::ParameterUnit unit = model::ParameterUnit::Micrometre;
    int axis = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(), found = Eigen::Vector3d::Zero(), nominal = Eigen::Vector3d::Zero();
    Channel channel = Channel::Length;
    int actuator = 0;
    std::vector<int> rows{};
    std::string detail{};
    Option option = Option::MaxIterations;
    int count = 0, excluded = 0, minimum = 0;
    double reference = 0;
    bool medianReference = false;

    /// One of the kinds that refuse the input before solving.
    bool refusesInput() const { return kind >= Kind::OptionInvalid; }
};

struct CalibrationSummary;
/// The English words of one finding, and of several joined by "; " (the CLI's messages).
std::string describe(const Finding& finding, const CalibrationSummary& summary);
std::string describe(const std::vector<Finding>& findings, const CalibrationSummary& summary);
/// The English words of a finding that needs no summary (the input refusals).
std::string describe(const Finding& finding);

/// How a calibration ended.
enum class CalibrationStatus {
    Ok,            ///< every requested stage converged to a plausible model
    Cancelled,     ///< stopped on the caller's cancel request
    InputRejected, ///< the options or the session were refused before solving
    Failed,        ///< a stage did not converge, or the plan is degenerate
    Implausible,   ///< the fit converged (or not) on data that cannot be right: estimates beyond
                   ///< any kinematic error, outliers that dominate, a wrong nominal centre
};

/// The whole calibration: a summary value, never an exception.
struct CalibrationSummary {
    CalibrationStatus status = CalibrationStatus::Failed;
    std::string message;            ///< why not ok, or a one-line summary
    StageReport stage1, stage2;
    model::ErrorParameters estimate; ///< identified model (serial, centre, legs)
    model::ErrorParameters sigma;    ///< 1σ
    std::vector<int> excludedRows;   ///< session rows left out (sorted), as asked
    /// Session rows found inconsistent with the others (leave-one-out refits): the poses to
    /// remove or re-measure. Empty when the fault is not in single poses.
    std::vector<int> suspectRows;
    /// What `message` says, as data (one entry; several for several inconsistent poses).
    std::vector<Finding> findings;

    bool ok() const { return status == CalibrationStatus::Ok; }
};

/// Check a session before solving: excluded rows exist, enough poses for the rank, finite
/// values, lengths near the nominal bar length, no duplicate poses (excluded rows are not
/// checked; rows are named by their session number). Empty string when usable; the English of
/// checkSession().
std::string validateSession(const model::MeasurementSession& session, const IdentificationOptions& options);
/// The same check as data: the first refusal found (a Finding whose refusesInput()), or nothing.
std::optional<Finding> checkSession(const model::MeasurementSession& session, const IdentificationOptions& options);

/// Identify the machine from a ball-bar session on nominal geometry `geometry`. A result is Ok
/// only when both stages converged to a plausible model (every estimate and 1σ within
/// model::plausibleLimit, residuals at noise level, no outliers that dominate the fit);
/// otherwise the summary says what is wrong in the user's terms: the poses inconsistent with the
/// others (found by leave-one-out refits, in `suspectRows`) or a nominal centre that is off.
CalibrationSummary calibrate(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                             const IdentificationOptions& options = {});

} // namespace hc::solver
