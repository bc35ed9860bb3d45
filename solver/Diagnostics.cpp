#include "solver/Diagnostics.h"

#include "model/Kinematics.h"
#include "model/SerialChain.h"
#include "model/Units.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace hc::solver {

namespace {

constexpr double kUmPerMm = 1.0 / model::kMmPerUm;
constexpr double kArcsecPerRad = 1.0 / model::kRadPerArcsec;
/// Samples further apart than this are not interpolated onto the 1° grid.
constexpr double kMaximumGapDeg = 5.0;
/// The common arc needs at least this many grid angles (180° of whole degrees).
constexpr int kMinimumGridAngles = 180;
/// An axis is seen only when its commanded range is at least this (µm, or arcsec for angles).
constexpr double kMinimumRange = 10.0;
/// … its rate changes sign at most this often per revolution …
constexpr int kMaximumReversalsPerRevolution = 4;
/// … and its column's largest entry is at least this fraction of the largest of its kind.
constexpr double kMinimumRelativeSensitivity = 0.01;
/// |dc/dθ| at or below this (mm or rad per rad) is an axis at rest: rounding, not motion.
constexpr double kRestRate = 1e-9;

/// Micrometres or arc seconds per the axis's internal unit (mm or rad).
double figureUnitsPerAxisUnit(ServoMode mode, int axis) { return isAngleAxis(mode, axis) ? kArcsecPerRad : kUmPerMm; }

int restSign(double ratePerRad)
{
    if (std::abs(ratePerRad) <= kRestRate)
        return 0;
    return ratePerRad > 0 ? 1 : -1;
}

int sgn(double v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

/// ∂(d1, d2, d3)/∂(θ1, θ2, t3) at the central-leg readings: automatic differentiation of the
/// templated platform pose and leg lengths (Eq. 12), the code path every other use takes.
Eigen::Matrix3d actuatorJacobian(const model::Machine& machine, const model::JointReadings& readings)
{
    using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
    std::array<AD, model::kSerialCount> serial;
    for (std::size_t i = 0; i < serial.size(); ++i)
        serial[i] = AD(machine.errors.serial[i]);
    std::array<AD, model::kLegCount> legs;
    for (std::size_t i = 0; i < legs.size(); ++i)
        legs[i] = AD(machine.errors.legs[i]);
    std::array<AD, 5> r;
    for (int i = 0; i < 5; ++i)
        r[static_cast<std::size_t>(i)] = i < 3 ? AD(readings[i], 3, i) : AD(readings[i]);
    const model::RigidTransform<AD> pose = model::platformPose(machine.geometry, serial.data(), r.data());
    Eigen::Matrix3d J;
    for (int leg = 0; leg < 3; ++leg)
        J.row(leg) = model::actuatorReading(machine.geometry, pose, legs.data(), leg).derivatives().transpose();
    return J;
}

// ---------------------------------------------------------------------------------------
// One direction as a piecewise-linear function of the angle: over the whole circle when no
// two neighbouring samples are more than kMaximumGapDeg apart (closed), else over the circle
// minus its largest gap (an arc), which must have no other gap above kMaximumGapDeg.

struct DirectionProfile {
    bool closed = false;
    double startDeg = 0;
    double spanDeg = 0;
    std::vector<double> offsets; ///< from startDeg, ascending (closed: the first repeated at +360)
    std::vector<double> values;

    std::optional<double> at(double deg) const
    {
        double off = std::fmod(deg - startDeg, 360.0);
        if (off < 0)
            off += 360.0;
        if (!closed && off > spanDeg + 1e-9)
            return std::nullopt;
        auto it = std::upper_bound(offsets.begin(), offsets.end(), off);
        if (it == offsets.end())
            return values.back();
        if (it == offsets.begin())
            return values.front();
        const auto k = static_cast<std::size_t>(it - offsets.begin());
        const double t = (off - offsets[k - 1]) / (offsets[k] - offsets[k - 1]);
        return values[k - 1] + t * (values[k] - values[k - 1]);
    }
};

std::expected<DirectionProfile, SolverError> directionProfile(const model::CircularTrace& trace, model::Direction direction)
{
    std::vector<std::pair<double, double>> samples;
    for (const auto& s : trace.samples) {
        if (s.direction != direction)
            continue;
        double a = std::fmod(s.angleDeg, 360.0);
        if (a < 0)
            a += 360.0;
        samples.emplace_back(a, s.deviationUm);
    }
    const std::string name = model::directionName(direction);
    if (samples.size() < 2)
        return std::unexpected(SolverError{fmt::format(
            "the trace has {} {} samples; the diagnostics need both directions, each over at least 180°", samples.size(), name)});
    std::ranges::sort(samples);
    // Samples at one angle (0° and 360°) are one reading: their mean.
    std::vector<double> angles, values;
    for (std::size_t i = 0; i < samples.size();) {
        std::size_t j = i;
        double sum = 0;
        while (j < samples.size() && samples[j].first - samples[i].first <= 1e-9)
            sum += samples[j++].second;
        angles.push_back(samples[i].first);
        values.push_back(sum / static_cast<double>(j - i));
        i = j;
    }
    const std::size_t n = angles.size();
    // Gap after sample k (the last one wraps to the first).
    std::size_t widest = 0;
    double widestGap = -1;
    for (std::size_t k = 0; k < n; ++k) {
        const double gap = k + 1 < n ? angles[k + 1] - angles[k] : angles[0] + 360.0 - angles[k];
        if (gap > widestGap) {
            widestGap = gap;
            widest = k;
        }
    }
    DirectionProfile p;
    if (widestGap <= kMaximumGapDeg + 1e-9 && n >= 3) {
        p.closed = true;
        p.startDeg = angles[0];
        p.spanDeg = 360.0;
        for (std::size_t k = 0; k < n; ++k) {
            p.offsets.push_back(angles[k] - angles[0]);
            p.values.push_back(values[k]);
        }
        p.offsets.push_back(360.0);
        p.values.push_back(values[0]);
        return p;
    }
    const std::size_t first = (widest + 1) % n;
    p.startDeg = angles[first];
    p.spanDeg = 360.0 - widestGap;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = (first + i) % n;
        double off = angles[k] - p.startDeg;
        if (off < 0)
            off += 360.0;
        if (i > 0 && off - p.offsets.back() > kMaximumGapDeg + 1e-9)
            return std::unexpected(SolverError{fmt::format(
                "the {} trace has a gap of {:.3g}° between samples at {:.3f}° besides its open arc; the diagnostics interpolate "
                "onto a 1° grid and need samples at most {:g}° apart",
                name, off - p.offsets.back(), std::fmod(p.startDeg + p.offsets.back(), 360.0), kMaximumGapDeg)});
        p.offsets.push_back(off);
        p.values.push_back(values[k]);
    }
    return p;
}

// ---------------------------------------------------------------------------------------
// Linear least squares with 1σ from σ̂² (AᵀA)⁻¹, on unit-norm columns (QR with column pivoting).

struct LinearFit {
    Eigen::VectorXd coefficients;
    Eigen::MatrixXd covariance;
    Eigen::VectorXd residuals;
    double rms = 0;
    bool ok = false;
};

LinearFit fitColumns(const Eigen::MatrixXd& A, const Eigen::VectorXd& y)
{
    LinearFit fit;
    const Eigen::Index rows = A.rows(), cols = A.cols();
    if (cols == 0) {
        fit.coefficients.resize(0);
        fit.covariance.resize(0, 0);
        fit.residuals = y;
        fit.rms = rows > 0 ? std::sqrt(y.squaredNorm() / static_cast<double>(rows)) : 0.0;
        fit.ok = true;
        return fit;
    }
    if (rows <= cols)
        return fit;
    Eigen::VectorXd scale = A.colwise().norm().transpose();
    for (Eigen::Index j = 0; j < cols; ++j)
        if (!(scale[j] > 0))
            return fit;
    const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(As);
    qr.setThreshold(1e-10);
    if (qr.rank() < cols)
        return fit;
    const Eigen::VectorXd xs = qr.solve(y);
    fit.residuals = y - As * xs;
    const double rss = fit.residuals.squaredNorm();
    fit.rms = std::sqrt(rss / static_cast<double>(rows));
    const double variance = rss / static_cast<double>(rows - cols);
    const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(cols, cols).template triangularView<Eigen::Upper>();
    const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(cols, cols));
    const Eigen::MatrixXd permuted = Rinv * Rinv.transpose();
    const auto& P = qr.colsPermutation();
    const Eigen::MatrixXd unscaled = P * permuted * P.transpose();
    fit.coefficients = xs.cwiseQuotient(scale);
    fit.covariance = variance * scale.cwiseInverse().asDiagonal() * unscaled * scale.cwiseInverse().asDiagonal();
    fit.ok = true;
    return fit;
}

DiagnosticFigure figure(const LinearFit& fit, Eigen::Index column, double factor = 1.0)
{
    return {factor * fit.coefficients[column], std::abs(factor) * std::sqrt(std::max(0.0, fit.covariance(column, column))), {}};
}

/// A fit of labelled columns where some combinations may not be separable on this circle: a
/// singular value of the unit-norm columns below kSeparable of the largest marks the columns
/// of its singular vector (weight ≥ kPartnerWeight) as inseparable from each other. A maximal independent
/// subset of the columns is fitted (so that what the inseparable columns explain is still
/// explained), and the inseparable ones are reported by their partners, not by a value.
struct SeparableFit {
    LinearFit fit;
    std::vector<int> at;                     ///< column → index in fit, −1 when not fitted
    std::vector<std::vector<int>> partners;  ///< column → the columns it cannot be separated from
    bool separable(std::size_t column) const { return partners[column].empty() && at[column] >= 0; }
};

constexpr double kSeparable = 1e-3;
/// A column takes part in an inseparable combination when its weight in it is at least this.
constexpr double kPartnerWeight = 2e-3;

SeparableFit fitSeparable(const Eigen::MatrixXd& A, const Eigen::VectorXd& y)
{
    SeparableFit result;
    const auto cols = static_cast<std::size_t>(A.cols());
    result.at.assign(cols, -1);
    result.partners.assign(cols, {});
    if (cols == 0) {
        result.fit = fitColumns(A, y);
        return result;
    }
    Eigen::VectorXd norms = A.colwise().norm().transpose();
    std::vector<Eigen::Index> usable;
    for (Eigen::Index j = 0; j < A.cols(); ++j)
        if (norms[j] > 0)
            usable.push_back(j);
    Eigen::MatrixXd As(A.rows(), static_cast<Eigen::Index>(usable.size()));
    for (std::size_t j = 0; j < usable.size(); ++j)
        As.col(static_cast<Eigen::Index>(j)) = A.col(usable[j]) / norms[usable[j]];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    Eigen::Index rank = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i) {
        if (sv[i] >= kSeparable * sv[0]) {
            ++rank;
            continue;
        }
        std::vector<int> members;
        for (Eigen::Index j = 0; j < As.cols(); ++j)
            if (std::abs(svd.matrixV()(j, i)) >= kPartnerWeight)
                members.push_back(static_cast<int>(usable[static_cast<std::size_t>(j)]));
        for (const int m : members)
            for (const int other : members)
                if (other != m && std::ranges::find(result.partners[static_cast<std::size_t>(m)], other)
                                      == result.partners[static_cast<std::size_t>(m)].end())
                    result.partners[static_cast<std::size_t>(m)].push_back(other);
    }
    // The independent subset: the first `rank` pivots of QR with column pivoting.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(As);
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = 0; i < rank; ++i)
        kept.push_back(usable[static_cast<std::size_t>(qr.colsPermutation().indices()[i])]);
    std::ranges::sort(kept);
    Eigen::MatrixXd Ak(A.rows(), static_cast<Eigen::Index>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j) {
        Ak.col(static_cast<Eigen::Index>(j)) = A.col(kept[j]);
        result.at[static_cast<std::size_t>(kept[j])] = static_cast<int>(j);
    }
    result.fit = fitColumns(Ak, y);
    return result;
}

/// The rows of a D fit that lie away from the steps of its sgn columns: a grid angle whose
/// sign differs from a neighbour's (or is 0) is left out. The samples carry the machine's
/// actual angle, which may be a fraction of a degree from the commanded one, so the
/// interpolated value next to a reversal mixes both sides of the step.
std::vector<char> awayFromSteps(const std::vector<std::vector<int>>& signs, std::size_t rows, bool closed)
{
    std::vector<char> keep(rows, 1);
    for (const std::vector<int>& sign : signs) {
        for (std::size_t k = 0; k < rows; ++k) {
            if (sign[k] == 0)
                keep[k] = 0;
            const bool hasNext = k + 1 < rows || closed;
            const std::size_t next = (k + 1) % rows;
            if (hasNext && sign[next] != sign[k])
                keep[k] = keep[next] = 0;
        }
    }
    return keep;
}

/// The rows of (A, y) where `keep` is set.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> keptRows(const Eigen::MatrixXd& A, const Eigen::VectorXd& y, const std::vector<char>& keep)
{
    const auto n = static_cast<Eigen::Index>(std::ranges::count(keep, 1));
    Eigen::MatrixXd Ak(n, A.cols());
    Eigen::VectorXd yk(n);
    Eigen::Index r = 0;
    for (Eigen::Index k = 0; k < A.rows(); ++k) {
        if (!keep[static_cast<std::size_t>(k)])
            continue;
        Ak.row(r) = A.row(k);
        yk[r++] = y[k];
    }
    return {std::move(Ak), std::move(yk)};
}

/// Residuals of the kept rows back on the whole grid (NaN where a row was left out).
std::vector<double> onGrid(const Eigen::VectorXd& residuals, const std::vector<char>& keep)
{
    std::vector<double> out(keep.size(), std::numeric_limits<double>::quiet_NaN());
    Eigen::Index r = 0;
    for (std::size_t k = 0; k < keep.size(); ++k)
        if (keep[k])
            out[k] = residuals[r++];
    return out;
}

PlaneDiagnostics planeDiagnostics(const std::vector<double>& gridDeg, const Eigen::VectorXd& S, const Eigen::VectorXd& D,
                                  double radiusMm, std::optional<double> feedMmPerMin, bool closed)
{
    const auto rows = static_cast<Eigen::Index>(gridDeg.size());
    Eigen::MatrixXd AS(rows, 5), AD(rows, 3);
    std::vector<std::vector<int>> signs(2, std::vector<int>(gridDeg.size()));
    for (Eigen::Index k = 0; k < rows; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const double deg = gridDeg[i];
        const double t = deg * model::kRadPerDeg;
        const double c = std::cos(t), s = std::sin(t);
        // sgn of sin θ and cos θ exactly at the whole degrees where they vanish.
        signs[0][i] = std::fmod(deg, 180.0) == 0 ? 0 : sgn(s);
        signs[1][i] = std::fmod(deg + 90.0, 180.0) == 0 ? 0 : sgn(c);
        AS.row(k) << 1.0, c, s, std::sin(2 * t), std::cos(2 * t);
        AD.row(k) << c * signs[0][i], -s * signs[1][i], std::sin(2 * t);
    }
    PlaneDiagnostics p;
    const double radiusM = radiusMm * 1e-3;
    const LinearFit fs = fitColumns(AS, S);
    if (fs.ok) {
        p.radiusDeviationUm = figure(fs, 0);
        p.centreOffsetUm = {figure(fs, 1), figure(fs, 2)};
        p.squarenessUmPerM = figure(fs, 3, 2.0 / radiusM);
        p.scaleMismatchUmPerM = figure(fs, 4, 2.0 / radiusM);
        p.residualRmsSUm = fs.rms;
    } else {
        const std::string why = "the plane columns on S cannot be separated over this arc";
        p.radiusDeviationUm = DiagnosticFigure::null(why);
        p.centreOffsetUm = {DiagnosticFigure::null(why), DiagnosticFigure::null(why)};
        p.squarenessUmPerM = p.scaleMismatchUmPerM = DiagnosticFigure::null(why);
    }
    const auto [ADk, Dk] = keptRows(AD, D, awayFromSteps(signs, gridDeg.size(), closed));
    const LinearFit fd = fitColumns(ADk, Dk);
    if (fd.ok) {
        p.backlashUm = {figure(fd, 0, 2.0), figure(fd, 1, 2.0)};
        p.servoMismatchUm = figure(fd, 2);
        if (feedMmPerMin)
            p.servoMismatchMs = figure(fd, 2, -2.0 / (*feedMmPerMin / 60.0));
        else
            p.servoMismatchMs = DiagnosticFigure::null("the trace has no feed (# feed_mm_per_min): servo_mismatch_um is g itself");
        p.residualRmsDUm = fd.rms;
    } else {
        const std::string why = "the plane columns on D cannot be separated over this arc";
        p.backlashUm = {DiagnosticFigure::null(why), DiagnosticFigure::null(why)};
        p.servoMismatchUm = p.servoMismatchMs = DiagnosticFigure::null(why);
    }
    return p;
}

} // namespace

std::array<Eigen::Vector3d, 2> planeAxes(model::TestPlane plane)
{
    switch (plane) {
    case model::TestPlane::YZ:
        return {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    case model::TestPlane::ZX:
        return {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
    case model::TestPlane::XY:
        break;
    }
    return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
}

Eigen::Vector3d circlePoint(model::TestPlane plane, const Eigen::Vector3d& centre, double radius, double angleRad)
{
    const auto [e1, e2] = planeAxes(plane);
    return centre + radius * (std::cos(angleRad) * e1 + std::sin(angleRad) * e2);
}

const std::array<const char*, 5>& axisNames(ServoMode mode)
{
    static constexpr std::array<const char*, 5> kActuators{"d1", "d2", "d3", "theta4", "theta5"};
    static constexpr std::array<const char*, 5> kCentralLeg{"theta1", "theta2", "t3", "theta4", "theta5"};
    return mode == ServoMode::Actuators ? kActuators : kCentralLeg;
}

bool isAngleAxis(ServoMode mode, int axis) { return mode == ServoMode::Actuators ? axis >= 3 : axis != model::T3; }

bool hasCyclicTerm(ServoMode mode, int axis) { return mode == ServoMode::Actuators && axis < 3; }

std::expected<AxisState, SolverError> commandedAxes(const model::MachineGeometry& geometry, model::TestPlane plane,
                                                    const Eigen::Vector3d& centre, double radius, double angleRad,
                                                    ServoMode mode)
{
    const auto [e1, e2] = planeAxes(plane);
    const Eigen::Vector3d n = std::cos(angleRad) * e1 + std::sin(angleRad) * e2;
    const Eigen::Vector3d tangent = -std::sin(angleRad) * e1 + std::cos(angleRad) * e2;
    const Eigen::Vector3d q = centre + radius * n;
    const Eigen::Vector3d w = Eigen::Vector3d::UnitZ(); // the circular test runs with a vertical tool
    const auto joints = model::nominalInverseKinematics(geometry, q, w);
    if (!joints)
        return std::unexpected(SolverError{joints.error().message});
    const model::Machine nominal{geometry, {}};
    Eigen::Matrix<double, 6, 5> J = model::jointJacobian(nominal, *joints);
    AxisState state;
    state.value = *joints;
    if (mode == ServoMode::Actuators) {
        const Eigen::Matrix3d Ja = actuatorJacobian(nominal, *joints);
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(Ja);
        if (!lu.isInvertible())
            return std::unexpected(SolverError{"the legs are at a singular configuration on the commanded circle"});
        J.leftCols<3>() = (J.leftCols<3>() * lu.inverse()).eval();
        state.value.head<3>() = model::actuatorReadings(nominal, *joints);
    }
    // The tip moves along the tangent at R per radian of θ, the approach vector stays put.
    Eigen::Matrix<double, 6, 1> motion;
    motion << radius * tangent, Eigen::Vector3d::Zero();
    const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 5>> qr(J);
    if (qr.rank() < 5)
        return std::unexpected(SolverError{"the commanded circle passes a singular configuration of the axes"});
    state.ratePerRad = qr.solve(motion);
    if ((J * state.ratePerRad - motion).norm() > 1e-6 * radius || !state.ratePerRad.allFinite())
        return std::unexpected(SolverError{"the axes cannot follow the commanded circle with the tool held vertical"});
    for (int a = 0; a < 5; ++a) {
        // mm per mm is µm per µm; mm per rad → µm per arcsec.
        const double perUnit = isAngleAxis(mode, a) ? kUmPerMm * model::kRadPerArcsec : 1.0;
        state.radialSensitivity[a] = n.dot(J.block<3, 1>(0, a)) * perUnit;
    }
    return state;
}

std::string AxisErrorModel::validate(ServoMode mode) const
{
    if (!backlash.allFinite() || !lagMs.allFinite() || !cyclicSinUm.allFinite() || !cyclicCosUm.allFinite())
        return "the axis errors must be finite numbers";
    if (!(pitchMm > 0) || !std::isfinite(pitchMm))
        return fmt::format("the screw pitch must be a positive number of mm (got {:g})", pitchMm);
    if (mode == ServoMode::CentralLeg && hasCyclic())
        return "cyclic screw errors act on the actuators d1..d3; servoing on the central leg closes the loop around them "
               "(use --mode actuators)";
    return {};
}

AxisVector axisDeviation(const AxisErrorModel& errors, ServoMode mode, const AxisVector& commanded, const AxisState& state,
                         int directionSign, double feedMmPerS, double radius)
{
    AxisVector delta;
    for (int a = 0; a < 5; ++a) {
        const double perFigureUnit = 1.0 / figureUnitsPerAxisUnit(mode, a); // mm per µm, rad per arcsec
        const double rate = state.ratePerRad[a] * directionSign * feedMmPerS / radius; // mm/s or rad/s
        double d = -0.5 * errors.backlash[a] * perFigureUnit * directionSign * restSign(state.ratePerRad[a]);
        d -= errors.lagMs[a] * 1e-3 * rate;
        if (hasCyclicTerm(mode, a)) {
            const double phase = 2 * std::numbers::pi * commanded[a] / errors.pitchMm;
            const auto i = static_cast<Eigen::Index>(a);
            d += (errors.cyclicSinUm[i] * std::sin(phase) + errors.cyclicCosUm[i] * std::cos(phase)) * model::kMmPerUm;
        }
        delta[a] = d;
    }
    return delta;
}

std::string DiagnosticsOptions::validate() const
{
    if (!(pitchMm > 0) || !std::isfinite(pitchMm))
        return fmt::format("the screw pitch must be a positive number of mm (got {:g})", pitchMm);
    return {};
}

std::expected<TraceDiagnostics, SolverError> diagnoseTrace(const model::CircularTrace& trace, const DiagnosticsOptions& options)
{
    if (const std::string why = options.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    if (!std::isfinite(trace.radius) || !(trace.radius > 0))
        return std::unexpected(SolverError{"the trace has no positive finite nominal radius"});
    if (!trace.centre.allFinite())
        return std::unexpected(SolverError{"the trace's centre is not finite"});
    for (std::size_t i = 0; i < trace.samples.size(); ++i)
        if (!std::isfinite(trace.samples[i].angleDeg) || !std::isfinite(trace.samples[i].deviationUm))
            return std::unexpected(SolverError{fmt::format("sample {} of the trace is not a finite number", i + 1)});
    if (trace.feed && !(*trace.feed > 0 && std::isfinite(*trace.feed)))
        return std::unexpected(SolverError{"the trace's feed is not a positive number"});

    const auto ccw = directionProfile(trace, model::Direction::Ccw);
    if (!ccw)
        return std::unexpected(ccw.error());
    const auto cw = directionProfile(trace, model::Direction::Cw);
    if (!cw)
        return std::unexpected(cw.error());

    TraceDiagnostics result;
    result.mode = options.mode;
    result.pitchMm = options.pitchMm;
    result.feedMmPerMin = trace.feed;
    result.closedCircle = ccw->closed && cw->closed;
    // The grid in arc order: from the first whole degree of an open arc on.
    const int first = static_cast<int>(std::ceil((ccw->closed ? cw->startDeg : ccw->startDeg) - 1e-9));
    std::vector<double> S, D;
    for (int i = 0; i < 360; ++i) {
        double deg = std::fmod(static_cast<double>(first + i), 360.0);
        if (deg < 0)
            deg += 360.0;
        const auto a = ccw->at(deg);
        const auto b = cw->at(deg);
        if (!a || !b)
            continue;
        result.gridDeg.push_back(deg);
        S.push_back(0.5 * (*a + *b));
        D.push_back(0.5 * (*a - *b));
    }
    const int rows = static_cast<int>(result.gridDeg.size());
    // An arc that is not in one piece (the two directions' arcs overlap at both ends) would
    // need the reversal count split; diagnose it only when the common angles are contiguous.
    bool contiguous = true;
    for (int k = 1; k < rows; ++k) {
        double step = result.gridDeg[static_cast<std::size_t>(k)] - result.gridDeg[static_cast<std::size_t>(k - 1)];
        if (step < 0)
            step += 360.0;
        contiguous = contiguous && std::abs(step - 1.0) < 1e-9;
    }
    if (rows < kMinimumGridAngles || !contiguous)
        return std::unexpected(SolverError{fmt::format(
            "the ccw and cw traces share {} whole-degree angles{}; the diagnostics need both directions over one common arc of at "
            "least 180°",
            rows, contiguous ? "" : " in more than one arc")});
    result.spanDeg = result.closedCircle ? 360.0 : static_cast<double>(rows - 1);
    result.S = S;
    result.D = D;
    const Eigen::Map<const Eigen::VectorXd> Sv(S.data(), rows), Dv(D.data(), rows);
    result.plane = planeDiagnostics(result.gridDeg, Sv, Dv, trace.radius, trace.feed, result.closedCircle);

    // Machine axes along the commanded circle.
    const ServoMode mode = options.mode;
    const auto& names = axisNames(mode);
    for (int a = 0; a < 5; ++a) {
        AxisDiagnostics& axis = result.axes[static_cast<std::size_t>(a)];
        axis.name = names[static_cast<std::size_t>(a)];
        axis.angle = isAngleAxis(mode, a);
        axis.cyclicApplies = hasCyclicTerm(mode, a);
    }
    auto nullAll = [&](const std::string& why) {
        for (AxisDiagnostics& axis : result.axes) {
            axis.backlash = axis.lagMs = DiagnosticFigure::null(why);
            if (axis.cyclicApplies)
                axis.cyclicUm = DiagnosticFigure::null(why);
        }
        result.residualRmsSUm = result.plane.residualRmsSUm;
        result.residualRmsDUm = result.plane.residualRmsDUm;
    };
    std::vector<AxisState> states;
    states.reserve(static_cast<std::size_t>(rows));
    for (const double deg : result.gridDeg) {
        auto state = commandedAxes(options.geometry, trace.plane, trace.centre, trace.radius, deg * model::kRadPerDeg, mode);
        if (!state) {
            nullAll(fmt::format("the commanded circle cannot be followed on this machine at {:g}°: {}", deg, state.error().message));
            return result;
        }
        states.push_back(*state);
    }

    // What the test can see of each axis: range, reversals.
    const int reversalLimit = result.closedCircle
                                  ? kMaximumReversalsPerRevolution
                                  : static_cast<int>(std::ceil(kMaximumReversalsPerRevolution * result.spanDeg / 360.0 - 1e-9));
    std::array<bool, 5> moves{};
    std::array<std::string, 5> unseen;
    for (int a = 0; a < 5; ++a) {
        AxisDiagnostics& axis = result.axes[static_cast<std::size_t>(a)];
        const double unit = figureUnitsPerAxisUnit(mode, a);
        // Unwrapped along the arc (θ4 may turn through ±180°).
        double value = states.front().value[a], lo = value, hi = value;
        for (int k = 1; k < rows; ++k) {
            double v = states[static_cast<std::size_t>(k)].value[a];
            if (axis.angle)
                v = value + model::wrapAngle(v - value);
            value = v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        axis.rangeOverTest = (hi - lo) * unit;
        int previous = 0, firstSign = 0, reversals = 0;
        for (const AxisState& s : states) {
            const int sign = restSign(s.ratePerRad[a]);
            if (sign == 0)
                continue;
            if (firstSign == 0)
                firstSign = sign;
            if (previous != 0 && sign != previous)
                ++reversals;
            previous = sign;
        }
        if (result.closedCircle && previous != 0 && firstSign != 0 && previous != firstSign)
            ++reversals;
        axis.reversals = reversals;
        const char* units = axis.angle ? "arcsec" : "µm";
        if (axis.rangeOverTest < kMinimumRange)
            unseen[static_cast<std::size_t>(a)] = fmt::format("not seen: its commanded range over the test is {:.3g} {}, below {:g} {}",
                                                              axis.rangeOverTest, units, kMinimumRange, units);
        else if (reversals > reversalLimit)
            unseen[static_cast<std::size_t>(a)] = fmt::format(
                "not seen: its rate changes sign {} times over the test, more than {} per revolution", reversals,
                kMaximumReversalsPerRevolution);
        moves[static_cast<std::size_t>(a)] = unseen[static_cast<std::size_t>(a)].empty();
    }

    // The columns (µm of radius per µm / arcsec of axis error, per ms of lag).
    const bool feed = trace.feed.has_value();
    const double angularRate = feed ? *trace.feed / 60.0 / trace.radius : 1.0; // rad of θ per s (ccw)
    std::array<Eigen::VectorXd, 5> backlashColumn, lagColumn, cyclicSin, cyclicCos;
    std::array<double, 5> backlashMax{}, lagMax{}, cyclicMax{};
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        const double unit = figureUnitsPerAxisUnit(mode, a);
        backlashColumn[i].resize(rows);
        lagColumn[i].resize(rows);
        cyclicSin[i].resize(rows);
        cyclicCos[i].resize(rows);
        for (int k = 0; k < rows; ++k) {
            const AxisState& s = states[static_cast<std::size_t>(k)];
            const double rho = s.radialSensitivity[a];
            backlashColumn[i][k] = -0.5 * rho * restSign(s.ratePerRad[a]);
            // ċ in figure units per ms (per s of θ without a feed: the shape only).
            const double rate = s.ratePerRad[a] * angularRate * unit * (feed ? 1e-3 : 1.0);
            lagColumn[i][k] = -rho * rate;
            const double phase = 2 * std::numbers::pi * s.value[a] / options.pitchMm;
            cyclicSin[i][k] = rho * std::sin(phase);
            cyclicCos[i][k] = rho * std::cos(phase);
        }
        backlashMax[i] = backlashColumn[i].cwiseAbs().maxCoeff();
        lagMax[i] = lagColumn[i].cwiseAbs().maxCoeff();
        cyclicMax[i] = hasCyclicTerm(mode, a) ? std::max(cyclicSin[i].cwiseAbs().maxCoeff(), cyclicCos[i].cwiseAbs().maxCoeff()) : 0.0;
    }
    const double backlashLargest = *std::ranges::max_element(backlashMax);
    const double lagLargest = *std::ranges::max_element(lagMax);
    const double cyclicLargest = *std::ranges::max_element(cyclicMax);
    auto sensitive = [](double v, double largest) { return largest > 0 && v >= kMinimumRelativeSensitivity * largest; };
    const std::string noSensitivity = "no sensitivity: the axis hardly moves the tool tip radially on this circle "
                                      "(its column is below 1 % of the largest)";

    // D: backlash of the axes that reverse, lags relative to the reference axis.
    std::array<int, 5> backlashAt{-1, -1, -1, -1, -1}, lagAt{-1, -1, -1, -1, -1}, cyclicAt{-1, -1, -1, -1, -1};
    std::vector<const Eigen::VectorXd*> dColumns;
    std::vector<std::string> dLabels;
    std::array<bool, 5> lagSeen{};
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        AxisDiagnostics& axis = result.axes[i];
        if (!moves[i]) {
            axis.backlash = axis.lagMs = DiagnosticFigure::null(unseen[i]);
            if (axis.cyclicApplies)
                axis.cyclicUm = DiagnosticFigure::null(unseen[i]);
            continue;
        }
        if (axis.reversals == 0)
            axis.backlash = DiagnosticFigure::null("no reversal: the axis does not change direction over the test");
        else if (!sensitive(backlashMax[i], backlashLargest))
            axis.backlash = DiagnosticFigure::null(noSensitivity);
        else {
            backlashAt[i] = static_cast<int>(dColumns.size());
            dColumns.push_back(&backlashColumn[i]);
            dLabels.push_back("the backlash of " + axis.name);
        }
        if (!sensitive(lagMax[i], lagLargest))
            axis.lagMs = DiagnosticFigure::null(noSensitivity);
        else
            lagSeen[i] = true;
    }
    result.lagReference = 0;
    for (int a = 0; a < 5; ++a)
        if (lagSeen[static_cast<std::size_t>(a)]) {
            result.lagReference = a;
            break;
        }
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        if (!lagSeen[i] || a == result.lagReference)
            continue;
        lagAt[i] = static_cast<int>(dColumns.size());
        dColumns.push_back(&lagColumn[i]);
        dLabels.push_back("the lag of " + result.axes[i].name);
    }
    Eigen::MatrixXd AD(rows, static_cast<Eigen::Index>(dColumns.size()));
    for (std::size_t j = 0; j < dColumns.size(); ++j)
        AD.col(static_cast<Eigen::Index>(j)) = *dColumns[j];
    std::vector<std::vector<int>> steps;
    for (int a = 0; a < 5; ++a) {
        if (backlashAt[static_cast<std::size_t>(a)] < 0)
            continue;
        std::vector<int>& sign = steps.emplace_back(static_cast<std::size_t>(rows));
        for (int k = 0; k < rows; ++k)
            sign[static_cast<std::size_t>(k)] = restSign(states[static_cast<std::size_t>(k)].ratePerRad[a]);
    }
    const std::vector<char> keepD = awayFromSteps(steps, static_cast<std::size_t>(rows), result.closedCircle);
    const auto [ADk, Dk] = keptRows(AD, Dv, keepD);
    const SeparableFit fd = fitSeparable(ADk, Dk);
    // The figure of column j of a separable fit, or null naming what it cannot be told from.
    auto separated = [](const SeparableFit& f, int j, const std::vector<std::string>& labels, const char* what) -> DiagnosticFigure {
        const auto c = static_cast<std::size_t>(j);
        if (!f.fit.ok)
            return DiagnosticFigure::null(fmt::format("the {} fit is singular on this circle", what));
        if (!f.partners[c].empty()) {
            std::string names;
            for (std::size_t k = 0; k < f.partners[c].size(); ++k)
                names += (k == 0 ? "" : k + 1 == f.partners[c].size() ? " and " : ", ") + labels[static_cast<std::size_t>(f.partners[c][k])];
            return DiagnosticFigure::null(fmt::format("cannot be separated from {} on this circle", names));
        }
        if (f.at[c] < 0)
            return DiagnosticFigure::null("cannot be separated from the other columns on this circle");
        return figure(f.fit, f.at[c]);
    };
    const std::string noFeed = "the trace has no feed (# feed_mm_per_min): a lag needs the axis rates";
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        AxisDiagnostics& axis = result.axes[i];
        if (!moves[i])
            continue;
        if (backlashAt[i] >= 0)
            axis.backlash = separated(fd, backlashAt[i], dLabels, "D");
        if (lagSeen[i]) {
            if (!feed)
                axis.lagMs = DiagnosticFigure::null(noFeed);
            else if (a == result.lagReference)
                axis.lagMs = {0.0, 0.0, {}};
            else
                axis.lagMs = separated(fd, lagAt[i], dLabels, "D");
        }
    }
    result.residualRmsDUm = fd.fit.ok ? fd.fit.rms : result.plane.residualRmsDUm;
    if (fd.fit.ok)
        result.residualD = onGrid(fd.fit.residuals, keepD);

    // S: geometry and set-up (harmonics 0…6) and the cyclic error of the screws.
    constexpr int kHarmonics = 6;
    constexpr int kNuisance = 1 + 2 * kHarmonics;
    std::vector<const Eigen::VectorXd*> cyclicColumns;
    std::vector<std::string> sLabels(kNuisance, "the geometry harmonics");
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        AxisDiagnostics& axis = result.axes[i];
        if (!axis.cyclicApplies || !moves[i])
            continue;
        if (!sensitive(cyclicMax[i], cyclicLargest)) {
            axis.cyclicUm = DiagnosticFigure::null(noSensitivity);
            continue;
        }
        cyclicAt[i] = kNuisance + static_cast<int>(cyclicColumns.size());
        cyclicColumns.push_back(&cyclicSin[i]);
        cyclicColumns.push_back(&cyclicCos[i]);
        sLabels.push_back("the cyclic error of " + axis.name);
        sLabels.push_back("the cyclic error of " + axis.name);
    }
    Eigen::MatrixXd AS(rows, kNuisance + static_cast<Eigen::Index>(cyclicColumns.size()));
    for (int k = 0; k < rows; ++k) {
        const double t = result.gridDeg[static_cast<std::size_t>(k)] * model::kRadPerDeg;
        AS(k, 0) = 1.0;
        for (int h = 1; h <= kHarmonics; ++h) {
            AS(k, 2 * h - 1) = std::cos(h * t);
            AS(k, 2 * h) = std::sin(h * t);
        }
    }
    for (std::size_t j = 0; j < cyclicColumns.size(); ++j)
        AS.col(kNuisance + static_cast<Eigen::Index>(j)) = *cyclicColumns[j];
    const SeparableFit fs = fitSeparable(AS, Sv);
    for (int a = 0; a < 5; ++a) {
        const auto i = static_cast<std::size_t>(a);
        if (cyclicAt[i] < 0)
            continue;
        AxisDiagnostics& axis = result.axes[i];
        const int js = cyclicAt[i], jc = js + 1;
        // Partners other than its own pair.
        auto inseparable = [&](int j) {
            const auto& p = fs.partners[static_cast<std::size_t>(j)];
            return std::ranges::any_of(p, [&](int other) { return other != js && other != jc; }) || fs.at[static_cast<std::size_t>(j)] < 0;
        };
        if (!fs.fit.ok || inseparable(js) || inseparable(jc)) {
            DiagnosticFigure why = separated(fs, inseparable(js) ? js : jc, sLabels, "S");
            if (why.value)
                why = DiagnosticFigure::null("cannot be separated from the geometry harmonics on this circle");
            axis.cyclicUm = why;
            continue;
        }
        const Eigen::Index ks_ = fs.at[static_cast<std::size_t>(js)], kc_ = fs.at[static_cast<std::size_t>(jc)];
        const double ks = fs.fit.coefficients[ks_], kc = fs.fit.coefficients[kc_];
        const double amplitude = std::hypot(ks, kc);
        const double vss = fs.fit.covariance(ks_, ks_), vcc = fs.fit.covariance(kc_, kc_), vsc = fs.fit.covariance(ks_, kc_);
        // Delta method; at zero amplitude the direction is arbitrary: the mean of both variances.
        const double variance = amplitude > 0 ? (ks * ks * vss + 2 * ks * kc * vsc + kc * kc * vcc) / (amplitude * amplitude)
                                              : 0.5 * (vss + vcc);
        axis.cyclicUm = {amplitude, std::sqrt(std::max(0.0, variance)), {}};
    }
    // Signatures of the fitted axis effects on the whole grid.
    const auto n = static_cast<std::size_t>(rows);
    EffectSignature all{"all axis effects", std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    bool anyEffect = false;
    auto addSignature = [&](std::string name, const std::vector<std::pair<const Eigen::VectorXd*, double>>& terms, bool onD) {
        EffectSignature sig{std::move(name), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
        for (const auto& [column, coefficient] : terms)
            for (std::size_t k = 0; k < n; ++k) {
                const double v = coefficient * (*column)[static_cast<Eigen::Index>(k)];
                sig.ccw[k] += v;
                sig.cw[k] += onD ? -v : v;
            }
        for (std::size_t k = 0; k < n; ++k) {
            all.ccw[k] += sig.ccw[k];
            all.cw[k] += sig.cw[k];
        }
        anyEffect = true;
        result.signatures.push_back(std::move(sig));
    };
    if (fd.fit.ok)
        for (std::size_t j = 0; j < dColumns.size(); ++j)
            if (fd.at[j] >= 0)
                addSignature(dLabels[j].substr(4), {{dColumns[j], fd.fit.coefficients[fd.at[j]]}}, true); // without "the "
    if (fs.fit.ok)
        for (std::size_t j = 0; j + 1 < cyclicColumns.size(); j += 2) {
            const int js = fs.at[kNuisance + j], jc = fs.at[kNuisance + j + 1];
            std::vector<std::pair<const Eigen::VectorXd*, double>> terms;
            if (js >= 0)
                terms.emplace_back(cyclicColumns[j], fs.fit.coefficients[js]);
            if (jc >= 0)
                terms.emplace_back(cyclicColumns[j + 1], fs.fit.coefficients[jc]);
            if (!terms.empty())
                addSignature(sLabels[kNuisance + j].substr(4), terms, false);
        }
    if (anyEffect)
        result.signatures.push_back(std::move(all));

    result.residualRmsSUm = fs.fit.ok ? fs.fit.rms : result.plane.residualRmsSUm;
    if (fs.fit.ok)
        result.residualS.assign(fs.fit.residuals.begin(), fs.fit.residuals.end());
    return result;
}

} // namespace hc::solver
