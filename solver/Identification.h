#pragma once

// Two-stage identification with Ceres: stage 1 the serial chain and the ball-bar centre
// (26 parameters, Eq. 13), stage 2 the legs (21 parameters, Eq. 12), each with its
// identifiability (SVD rank, unidentifiable combinations, base parameters) and uncertainty.

#include "model/Measurement.h"
#include "solver/SolverError.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace hc::solver {

enum class RobustLoss { None, Huber, Cauchy };

struct IterationProgress {
    int stage = 1;        ///< 1 or 2
    int iteration = 0;
    double cost = 0;      ///< ½ Σ r², r in µm
};

struct IdentificationOptions {
    int maxIterations = 100;
    double rankTolerance = 1e-6;   ///< σ_i counts when σ_i > σ_1 · rankTolerance
    RobustLoss loss = RobustLoss::None;
    double lossScaleUm = 1.0;      ///< Huber / Cauchy scale
    double outlierSigmas = 4.0;    ///< residual > k σ̂ flags a measurement
    double maxLengthDeviationMm = 5.0; ///< a length this far from the median is refused as bad input
    bool identifyLegs = true;      ///< run stage 2
    bool computeUncertainty = true; ///< covariance (1σ, correlations); off for Monte Carlo
    const std::atomic_bool* cancel = nullptr;
    std::function<void(const IterationProgress&)> progress; ///< called from the solving thread
    std::string validate() const;  ///< empty when valid
};

struct WeightedName {
    std::string name;
    double weight = 0;
};

struct Correlation {
    std::string a, b;
    double coefficient = 0;
};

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
    std::string termination;        ///< CONVERGENCE, NO_CONVERGENCE, CANCELLED, FAILURE
    std::string message;
    int iterations = 0;
    double initialCostUm2 = 0;
    double finalCostUm2 = 0;
    double solveSeconds = 0;
};

/// The whole calibration: a summary value, never an exception.
struct CalibrationSummary {
    bool ok = false;                ///< both requested stages converged
    bool cancelled = false;
    bool inputRejected = false;     ///< the options or the session were refused before solving
    std::string message;            ///< why not ok, or a one-line summary
    StageReport stage1, stage2;
    model::ErrorParameters estimate; ///< identified model (serial, centre, legs)
    model::ErrorParameters sigma;    ///< 1σ
};

/// Check a session before solving: enough poses for the rank, finite values, lengths near
/// the nominal bar length, no duplicate poses. Empty string when usable.
std::string validateSession(const model::MeasurementSession& session, const IdentificationOptions& options);

/// Identify the machine from a ball-bar session on nominal geometry `geometry`.
CalibrationSummary calibrate(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                             const IdentificationOptions& options = {});

} // namespace hc::solver
