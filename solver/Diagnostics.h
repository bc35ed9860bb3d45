#pragma once

// Diagnostics of a circular-test trace (diagnostics.md): plane diagnostics (§1, what ball-bar
// software reports for any machine) and machine-axis diagnostics (§2: backlash, relative servo
// lag and cyclic error of this machine's five axes), each a linear least-squares coefficient
// with its 1σ from σ̂² (AᵀA)⁻¹; and the axis error model the virtual prototype simulates (§3).

#include "model/CircularTrace.h"
#include "model/Geometry.h"
#include "solver/Prototype.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <array>
#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace hc::solver {

using AxisVector = Eigen::Matrix<double, 5, 1>;

/// The test plane's first and second axes (XY: x, y; YZ: y, z; ZX: z, x).
std::array<Eigen::Vector3d, 2> planeAxes(model::TestPlane plane);
/// The commanded tool tip at `angleRad` of the test circle.
Eigen::Vector3d circlePoint(model::TestPlane plane, const Eigen::Vector3d& centre, double radius, double angleRad);

/// The five axes the controller moves: d1 d2 d3 θ4 θ5 (actuators) or θ1 θ2 t3 θ4 θ5 (central leg).
/// Names as in the JSON: "d1", "theta4", "t3", …
const std::array<const char*, 5>& axisNames(ServoMode mode);
/// An angle axis (figures in arc seconds) rather than a length (µm).
bool isAngleAxis(ServoMode mode, int axis);
/// The cyclic (screw) terms apply to d1, d2, d3 only, i.e. to the first three axes in actuator mode.
bool hasCyclicTerm(ServoMode mode, int axis);

/// The commanded axes at one point of the commanded circle (nominal model, vertical tool).
struct AxisState {
    AxisVector value;                ///< c_a: mm for lengths, rad for angles
    AxisVector ratePerRad;           ///< dc_a/dθ along the ccw circle (mm or rad per rad of θ)
    AxisVector radialSensitivity;    ///< ρ_a = nᵀ ∂p/∂c_a, µm per µm or µm per arcsec
};
/// c_a, dc_a/dθ and ρ_a at `angleRad` of the circle, by the machine's kinematics (closed-form
/// inverse kinematics, the screw Jacobian of the chain and, in actuator mode, the leg Jacobian
/// by automatic differentiation of the templated Eq. 12). The other four axes are held for ρ_a.
std::expected<AxisState, SolverError> commandedAxes(const model::MachineGeometry& geometry, model::TestPlane plane,
                                                    const Eigen::Vector3d& centre, double radius, double angleRad,
                                                    ServoMode mode);

/// The axis error model (diagnostics.md §2, simulated by §3):
/// δc_a = −(b_a/2) sgn(ċ_a) − τ_a ċ_a + k_a^s sin(2π c_a/P) + k_a^c cos(2π c_a/P).
struct AxisErrorModel {
    AxisVector backlash = AxisVector::Zero(); ///< b_a: µm for lengths, arcsec for angles
    AxisVector lagMs = AxisVector::Zero();    ///< τ_a
    Eigen::Vector3d cyclicSinUm = Eigen::Vector3d::Zero(); ///< k^s of d1..d3
    Eigen::Vector3d cyclicCosUm = Eigen::Vector3d::Zero(); ///< k^c of d1..d3
    double pitchMm = 10.0;                    ///< P, the actuator screw pitch

    bool hasLag() const { return !lagMs.isZero(0); }
    bool hasCyclic() const { return !cyclicSinUm.isZero(0) || !cyclicCosUm.isZero(0); }
    bool isZero() const { return backlash.isZero(0) && !hasLag() && !hasCyclic(); }
    /// Empty when usable in `mode`: finite values, a positive pitch, no cyclic terms when
    /// servoing on the central leg (there the screws are inside the position loop).
    std::string validate(ServoMode mode) const;
};

/// δc_a (mm or rad) for the commanded state `state` (with commanded values `commanded`, which
/// may come from a compensated model), run in direction `directionSign` (+1 ccw, −1 cw) at
/// `feedMmPerS` (0: no lag can act) on a circle of `radius` mm. An axis that does not move
/// (|dc/dθ| at rounding level) does not reverse: its backlash term is 0.
AxisVector axisDeviation(const AxisErrorModel& errors, ServoMode mode, const AxisVector& commanded, const AxisState& state,
                         int directionSign, double feedMmPerS, double radius);

/// One figure: its value and 1σ, or null with the reason the test cannot see it.
struct DiagnosticFigure {
    std::optional<double> value;
    std::optional<double> sigma;
    std::string reason; ///< why the value is null (empty when it is not)

    static DiagnosticFigure null(std::string why) { return {std::nullopt, std::nullopt, std::move(why)}; }
};

/// Plane diagnostics (§1).
struct PlaneDiagnostics {
    DiagnosticFigure radiusDeviationUm;                 ///< s0
    std::array<DiagnosticFigure, 2> centreOffsetUm;     ///< (sx, sy)
    DiagnosticFigure squarenessUmPerM;                  ///< 2q / R(m)
    DiagnosticFigure scaleMismatchUmPerM;               ///< 2m / R(m)
    std::array<DiagnosticFigure, 2> backlashUm;         ///< (bx, by)
    DiagnosticFigure servoMismatchUm;                   ///< g
    DiagnosticFigure servoMismatchMs;                   ///< −2g / v; null without a feed
    double residualRmsSUm = 0;
    double residualRmsDUm = 0;
};

/// Machine-axis diagnostics of one axis (§2).
struct AxisDiagnostics {
    std::string name;
    bool angle = false;          ///< backlash in arc seconds (else µm)
    bool cyclicApplies = false;  ///< d1..d3 in actuator mode
    double rangeOverTest = 0;    ///< commanded range, µm or arcsec
    int reversals = 0;           ///< sign changes of the rate over the test
    DiagnosticFigure backlash;   ///< b_a
    DiagnosticFigure lagMs;      ///< τ_a − τ_reference (the reference reports 0 ± 0)
    DiagnosticFigure cyclicUm;   ///< √(k^s² + k^c²) (only where cyclicApplies)
};

struct DiagnosticsOptions {
    model::MachineGeometry geometry;   ///< the machine the commanded circle is computed on
    ServoMode mode = ServoMode::Actuators;
    double pitchMm = 10.0;
    std::string validate() const;
};

/// What one fitted effect adds to each direction's reading on the grid (µm): the fitted column
/// times its coefficient, with the sign of the direction for the effects on D.
struct EffectSignature {
    std::string name;          ///< "backlash of d2", "cyclic error of d1", "all axis effects"
    std::vector<double> ccw, cw;
};

struct TraceDiagnostics {
    PlaneDiagnostics plane;
    std::array<AxisDiagnostics, 5> axes;
    ServoMode mode = ServoMode::Actuators;
    int lagReference = 0;         ///< the axis the lags are relative to (d1, or θ1)
    std::optional<double> feedMmPerMin;
    double pitchMm = 10.0;
    bool closedCircle = false;    ///< both directions cover the whole circle
    double spanDeg = 0;           ///< the arc both directions cover (360 when closed)
    std::vector<double> gridDeg;  ///< the 1° grid both directions cover, in arc order
    std::vector<double> S, D;     ///< ½(r_ccw + r_cw), ½(r_ccw − r_cw) on the grid (µm)
    double residualRmsSUm = 0;    ///< of the machine-axis fits
    double residualRmsDUm = 0;
    std::vector<double> residualS, residualD; ///< of the machine-axis fits on the grid (NaN: row left out)
    /// The fitted axis effects, one per axis figure that was fitted, then all of them together
    /// (last; absent when no axis effect was fitted). The trace with the axis effects removed
    /// is S ± D minus the last.
    std::vector<EffectSignature> signatures;
};

/// Diagnose a trace: both directions on the common 1° grid, the plane fits (§1) and the
/// machine-axis fits (§2) along the commanded circle on `options.geometry`. Refused, with the
/// reason, when the fit cannot be trusted: one direction only, samples more than 5° apart, a
/// common arc under 180°. A commanded circle the machine cannot run nulls every axis figure
/// with the reason; the plane figures remain.
std::expected<TraceDiagnostics, SolverError> diagnoseTrace(const model::CircularTrace& trace,
                                                           const DiagnosticsOptions& options = {});

} // namespace hc::solver
