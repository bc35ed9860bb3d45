#include "solver/CircularAnalysis.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <QElapsedTimer>
#include <QTest>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <numbers>
#include <random>
#include <ranges>
#include <vector>

using namespace hc;
using model::CircularTrace;
using model::Direction;

Q_DECLARE_METATYPE(std::vector<Eigen::Vector2d>)

class TestCircularAnalysis final : public QObject {
    Q_OBJECT
private slots:
    void fitCircleExact_data();
    void fitCircleExact();
    void fitCircleHalfArcWithNoise();
    void fitCircleHalfArcPairedNoise();
    void fitCircleErrors_data();
    void fitCircleErrors();

    void minimumZoneOfEllipse();
    void minimumZoneMatchesGridSearch_data();
    void minimumZoneMatchesGridSearch();
    void minimumZoneNeverAboveLeastSquares();
    void minimumZoneMatchesIndependentLp_data();
    void minimumZoneMatchesIndependentLp();
    void minimumZoneOfLargeTrace();
    void minimumZoneAtRoundingLevel();

    void tracePointsFollowTheReading();
    void exactCircleHasNoDeviation();
    void offsetCentreRecovered_data();
    void offsetCentreRecovered();
    void ellipticalTraceHasKnownG_data();
    void ellipticalTraceHasKnownG();
    void bidirectionalTwoCentres_data();
    void bidirectionalTwoCentres();
    void hysteresisOfShiftedTrace_data();
    void hysteresisOfShiftedTrace();
    void directionsOrderedCcwFirst();
    void analyseErrors_data();
    void analyseErrors();

    void alignRecoversRigidMotion_data();
    void alignRecoversRigidMotion();
    void alignWithOneDisplacedPoint();
    void alignWithDisplacedPair();
    void alignMirroredDataGivesProperRotation();
    void alignUnpairedPathsGiveNaN();
};

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

using Profile = std::function<double(double angleDeg)>;

/// Appends `count` samples of one direction from startDeg over spanDeg (CW sweeps go down).
void addSweep(CircularTrace& trace, Direction direction, double startDeg, double spanDeg, int count,
              const Profile& deviationUm)
{
    for (int k = 0; k < count; ++k) {
        const double along = spanDeg * k / (count - 1);
        const double angle = direction == Direction::Ccw ? startDeg + along : startDeg + spanDeg - along;
        trace.samples.push_back({angle, deviationUm(angle), direction});
    }
}

/// A full-circle sweep at 1° steps, 0…359°.
void addFullCircle(CircularTrace& trace, Direction direction, const Profile& deviationUm, double phaseDeg = 0)
{
    for (int k = 0; k < 360; ++k) {
        const double angle = direction == Direction::Ccw ? k + phaseDeg : 359 - k + phaseDeg;
        trace.samples.push_back({angle, deviationUm(angle), direction});
    }
}

/// What a ball-bar on the nominal centre reads at angle φ when the tool runs an exact circle of
/// radius R about `centreUm`: the distance along û(φ) to that circle, minus R.
Profile offsetCircle(double radiusMm, Eigen::Vector2d centreUm)
{
    return [radiusMm, centreUm](double angleDeg) {
        const Eigen::Vector2d o = centreUm * 1e-3;
        const Eigen::Vector2d u(std::cos(angleDeg * kDeg), std::sin(angleDeg * kDeg));
        const double along = o.dot(u);
        const double across = o.x() * u.y() - o.y() * u.x();
        return (along + std::sqrt(radiusMm * radiusMm - across * across) - radiusMm) * 1e3;
    };
}

/// The reading of a point q (mm, relative to the nominal centre): its angle and radial deviation.
CircularTrace::Sample readingOf(const Eigen::Vector2d& q, double radiusMm, Direction direction)
{
    return {std::atan2(q.y(), q.x()) / kDeg, (q.norm() - radiusMm) * 1e3, direction};
}

std::vector<Eigen::Vector2d> arcPoints(Eigen::Vector2d centre, double radius, double startDeg, double spanDeg,
                                       int count)
{
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < count; ++k) {
        const double a = (startDeg + spanDeg * k / (count - 1)) * kDeg;
        points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return points;
}

double spreadAbout(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& c)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : points) {
        lo = std::min(lo, (p - c).norm());
        hi = std::max(hi, (p - c).norm());
    }
    return hi - lo;
}

/// Independent algebraic (Kåsa) fit, to show how far it is from the geometric one.
solver::CircleFit kasaFit(const std::vector<Eigen::Vector2d>& points)
{
    Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 3);
    Eigen::VectorXd b(A.rows());
    for (Eigen::Index k = 0; k < A.rows(); ++k) {
        const auto& p = points[static_cast<std::size_t>(k)];
        A.row(k) << 2 * p.x(), 2 * p.y(), 1;
        b[k] = p.squaredNorm();
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    solver::CircleFit fit;
    fit.centre = x.head<2>();
    fit.radius = std::sqrt(x[2] + x.head<2>().squaredNorm());
    return fit;
}

/// Random smooth form error: a few lobes with random amplitudes and phases, in µm.
Profile randomForm(std::mt19937& rng, double amplitudeUm)
{
    std::uniform_real_distribution<double> amplitude(-amplitudeUm, amplitudeUm), phase(0, 2 * kPi);
    std::vector<std::array<double, 3>> lobes;
    for (int order = 2; order <= 7; ++order)
        lobes.push_back({double(order), amplitude(rng) / order, phase(rng)});
    return [lobes](double angleDeg) {
        double f = 0;
        for (const auto& [order, a, ph] : lobes)
            f += a * std::cos(order * angleDeg * kDeg + ph);
        return f;
    };
}

Eigen::Matrix3d rotation(double axisX, double axisY, double axisZ, double angleDeg)
{
    return Eigen::AngleAxisd(angleDeg * kDeg, Eigen::Vector3d(axisX, axisY, axisZ).normalized()).toRotationMatrix();
}

/// The commanded path of a circular test (72 points, XY plane at z = 1550), optionally with
/// points above and below it so that the set is not flat.
std::vector<Eigen::Vector3d> commandedPath(bool flat)
{
    std::vector<Eigen::Vector3d> path;
    for (int k = 0; k < 72; ++k) {
        const double a = 5.0 * k * kDeg;
        const double z = flat ? 1550.0 : 1550.0 + 40.0 * std::sin(3 * a);
        path.emplace_back(150 * std::cos(a), 150 * std::sin(a), z);
    }
    return path;
}

// ------------------------------------------------------------- independent minimum-zone solver
// Written for the test only, sharing nothing with solver/: the minimum-zone LP in its primal
// form, min R1 − R2 over (δ, R1, R2) s.t. R2 ≤ ρ_k − u_k·δ ≤ R1, solved by a dense-tableau
// simplex and re-linearised about the new centre until the step vanishes.

/// max cᵀx s.t. A x ≤ b, x ≥ 0, for b ≥ 0 (the origin is a vertex): dense tableau, Bland's rule.
std::optional<Eigen::VectorXd> tableauSimplex(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c)
{
    const Eigen::Index m = A.rows(), nv = A.cols(), width = nv + m + 1;
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m + 1, width);
    T.topLeftCorner(m, nv) = A;
    T.block(0, nv, m, m).setIdentity();
    T.col(width - 1).head(m) = b;
    T.row(m).head(nv) = -c.transpose();
    std::vector<Eigen::Index> basis(static_cast<std::size_t>(m));
    for (Eigen::Index i = 0; i < m; ++i)
        basis[static_cast<std::size_t>(i)] = nv + i;
    for (int pivot = 0; pivot < 100000; ++pivot) {
        Eigen::Index entering = -1;
        for (Eigen::Index j = 0; j + 1 < width && entering < 0; ++j)
            if (T(m, j) < -1e-12)
                entering = j;
        if (entering < 0) {
            Eigen::VectorXd x = Eigen::VectorXd::Zero(nv);
            for (Eigen::Index i = 0; i < m; ++i)
                if (basis[static_cast<std::size_t>(i)] < nv)
                    x[basis[static_cast<std::size_t>(i)]] = T(i, width - 1);
            return x;
        }
        Eigen::Index leaving = -1;
        double ratio = std::numeric_limits<double>::infinity();
        for (Eigen::Index i = 0; i < m; ++i) {
            if (T(i, entering) <= 1e-12)
                continue;
            const double t = T(i, width - 1) / T(i, entering);
            if (t < ratio - 1e-15
                || (t <= ratio + 1e-15 && basis[static_cast<std::size_t>(i)] < basis[static_cast<std::size_t>(leaving)])) {
                ratio = t;
                leaving = i;
            }
        }
        if (leaving < 0)
            return std::nullopt; // unbounded
        T.row(leaving) /= T(leaving, entering);
        for (Eigen::Index i = 0; i <= m; ++i)
            if (i != leaving && T(i, entering) != 0)
                T.row(i) -= T(i, entering) * T.row(leaving);
        basis[static_cast<std::size_t>(leaving)] = entering;
    }
    return std::nullopt;
}

struct ReferenceZone {
    Eigen::Vector2d centre;
    double deviation = 0;
    bool converged = false;   ///< the step vanished; otherwise centre and deviation are the best seen
};

ReferenceZone referenceMinimumZone(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d centre)
{
    const auto n = static_cast<Eigen::Index>(points.size());
    ReferenceZone best{centre, std::numeric_limits<double>::infinity(), false};
    for (int iteration = 0; iteration < 60; ++iteration) {
        std::vector<double> r;
        std::vector<Eigen::Vector2d> u;
        for (const auto& p : points) {
            r.push_back((p - centre).norm());
            u.push_back((p - centre) / r.back());
        }
        const auto [lo, hi] = std::ranges::minmax(r);
        const double spread = hi - lo;
        if (spread < best.deviation)
            best = {centre, spread, false};
        // Scaled: ρ = (r − min)/spread ∈ [0, 1]. Variables (δx⁺, δx⁻, δy⁺, δy⁻, s⁺, s⁻, t⁺, t⁻)
        // with R1 = 1 + s⁺ − s⁻ and R2 = t⁺ − t⁻, so that the origin is feasible.
        Eigen::MatrixXd A(2 * n, 8);
        Eigen::VectorXd b(2 * n);
        for (Eigen::Index k = 0; k < n; ++k) {
            const auto& uk = u[static_cast<std::size_t>(k)];
            const double rho = (r[static_cast<std::size_t>(k)] - lo) / spread;
            A.row(k) << -uk.x(), uk.x(), -uk.y(), uk.y(), -1, 1, 0, 0; // ρ − u·δ ≤ R1
            b[k] = 1 - rho;
            A.row(n + k) << uk.x(), -uk.x(), uk.y(), -uk.y(), 0, 0, 1, -1; // ρ − u·δ ≥ R2
            b[n + k] = rho;
        }
        Eigen::VectorXd c(8);
        c << 0, 0, 0, 0, -1, 1, 1, -1; // max −(R1 − R2)
        const auto x = tableauSimplex(A, b, c);
        if (!x)
            return best;
        const Eigen::Vector2d delta = spread * Eigen::Vector2d((*x)[0] - (*x)[1], (*x)[2] - (*x)[3]);
        centre += delta;
        if (delta.norm() <= 1e-9 * spread) {
            double lo2 = std::numeric_limits<double>::infinity(), hi2 = -lo2;
            for (const auto& p : points) {
                lo2 = std::min(lo2, (p - centre).norm());
                hi2 = std::max(hi2, (p - centre).norm());
            }
            return {centre, hi2 - lo2, true};
        }
    }
    return best;
}

/// Checks the optimality condition of a minimum zone about `centre` directly: the directions
/// of the points on the outer circle and those on the inner circle (within `tolerance` of the
/// extremes) must not be separable by a line through the origin (their convex hulls meet), or
/// moving the centre across that line would narrow the zone. By the separating-axis theorem
/// for two convex polygons a separating line, if any, is parallel to an edge of one hull, or
/// (one hull a point) perpendicular to the line between the sets.
bool zoneIsCertified(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre, double tolerance)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : points) {
        lo = std::min(lo, (p - centre).norm());
        hi = std::max(hi, (p - centre).norm());
    }
    std::vector<Eigen::Vector2d> outer, inner;
    for (const auto& p : points) {
        const double r = (p - centre).norm();
        if (r >= hi - tolerance)
            outer.push_back((p - centre) / r);
        if (r <= lo + tolerance)
            inner.push_back((p - centre) / r);
    }
    if (outer.size() > 50 || inner.size() > 50)
        return false; // the tolerance is too wide to identify the contacts
    std::vector<Eigen::Vector2d> axes;
    for (const auto* set : {&outer, &inner})
        for (std::size_t i = 0; i < set->size(); ++i)
            for (std::size_t j = i + 1; j < set->size(); ++j) {
                const Eigen::Vector2d e = (*set)[j] - (*set)[i];
                axes.emplace_back(-e.y(), e.x());
            }
    for (const auto& o : outer)
        for (const auto& i : inner)
            axes.push_back(o - i);
    for (Eigen::Vector2d w : axes) {
        if (w.norm() < 1e-15)
            continue;
        w.normalize();
        for (const double sign : {1.0, -1.0}) {
            double outerMin = std::numeric_limits<double>::infinity(), innerMax = -outerMin;
            for (const auto& o : outer)
                outerMin = std::min(outerMin, sign * w.dot(o));
            for (const auto& i : inner)
                innerMax = std::max(innerMax, sign * w.dot(i));
            if (outerMin > innerMax + 1e-9)
                return false;
        }
    }
    return !outer.empty() && !inner.empty();
}

} // namespace

// ------------------------------------------------------------------------------------ fitCircle

void TestCircularAnalysis::fitCircleExact_data()
{
    QTest::addColumn<double>("cx");
    QTest::addColumn<double>("cy");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("startDeg");
    QTest::addColumn<double>("spanDeg");
    QTest::addColumn<int>("count");
    QTest::newRow("unit circle") << 0.0 << 0.0 << 1.0 << 0.0 << 359.0 << 360;
    QTest::newRow("ball-bar, offset centre") << 0.012 << -0.007 << 150.0 << 0.0 << 359.0 << 360;
    QTest::newRow("half arc") << 0.003 << 0.004 << 150.0 << 30.0 << 180.0 << 181;
    QTest::newRow("270 degree arc") << -0.02 << 0.01 << 100.0 << -45.0 << 270.0 << 91;
    QTest::newRow("far from the origin") << 1200.0 << -800.0 << 150.0 << 10.0 << 300.0 << 61;
    QTest::newRow("three points") << 1.0 << 2.0 << 5.0 << 0.0 << 200.0 << 3;
}

void TestCircularAnalysis::fitCircleExact()
{
    QFETCH(double, cx);
    QFETCH(double, cy);
    QFETCH(double, radius);
    QFETCH(double, startDeg);
    QFETCH(double, spanDeg);
    QFETCH(int, count);
    const auto points = arcPoints({cx, cy}, radius, startDeg, spanDeg, count);
    const auto fit = solver::fitCircle(points);
    QVERIFY2(fit.has_value(), fit ? "" : fit.error().message.c_str());
    QVERIFY(fit->converged);
    const double tolerance = 1e-11 * (radius + std::hypot(cx, cy));
    QVERIFY2((fit->centre - Eigen::Vector2d(cx, cy)).norm() < tolerance,
             qPrintable(QStringLiteral("centre error %1").arg((fit->centre - Eigen::Vector2d(cx, cy)).norm())));
    QVERIFY(std::abs(fit->radius - radius) < tolerance);
}

void TestCircularAnalysis::fitCircleHalfArcWithNoise()
{
    // Noise large against the radius, where the algebraic fit's bias on a half arc shows: the
    // geometric fit must be the true minimiser of Σ(‖p − c‖ − r)² and close to the truth.
    const Eigen::Vector2d centre(3.0, -2.0);
    const double radius = 10.0, sigma = 0.5;
    std::mt19937 rng(20240611);
    std::normal_distribution<double> noise(0, sigma);
    std::vector<Eigen::Vector2d> points;
    const int count = 20000;
    for (int k = 0; k <= count; ++k) {
        const double a = (-90.0 + 180.0 * k / count) * kDeg;
        const Eigen::Vector2d u(std::cos(a), std::sin(a));
        points.push_back(centre + (radius + noise(rng)) * u);
    }
    const auto fit = solver::fitCircle(points);
    QVERIFY(fit.has_value());
    QVERIFY(fit->converged);

    // First-order optimality: Σ e_k = 0 and Σ e_k u_k = 0 (the gradient in r and c).
    double sumE = 0;
    Eigen::Vector2d sumEu = Eigen::Vector2d::Zero();
    for (const auto& p : points) {
        const Eigen::Vector2d d = p - fit->centre;
        const double e = d.norm() - fit->radius;
        sumE += e;
        sumEu += e * d.normalized();
    }
    QVERIFY2(std::abs(sumE) < 1e-9 && sumEu.norm() < 1e-9,
             qPrintable(QStringLiteral("gradient %1 %2").arg(sumE).arg(sumEu.norm())));

    // The geometric fit: statistical scatter about σ·√(10/n) ≈ 0.011 in the centre, and in
    // the radius the known bias σ²/(2r) = 0.0125 on top of it.
    const double centreError = (fit->centre - centre).norm();
    const double radiusError = std::abs(fit->radius - radius - sigma * sigma / (2 * radius));
    QVERIFY2(centreError < 0.03 && radiusError < 0.03,
             qPrintable(QStringLiteral("geometric centre error %1, radius error %2").arg(centreError).arg(radiusError)));
    // The algebraic fit is pulled off along the arc's axis by several times that.
    const auto kasa = kasaFit(points);
    const double kasaError = (kasa.centre - centre).norm();
    QVERIFY2(kasaError > 0.1 && kasaError > 4 * centreError,
             qPrintable(QStringLiteral("kasa %1 geometric %2").arg(kasaError).arg(centreError)));
}

void TestCircularAnalysis::fitCircleHalfArcPairedNoise()
{
    // Each angle measured twice, at r + ε and r − ε: the truth is then exactly the geometric
    // optimum (Σ e_k = 0 and Σ e_k u_k = 0 there), while the algebraic fit is biased.
    const Eigen::Vector2d centre(0.004, -0.003);
    const double radius = 150.0, eps = 5.0;
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k <= 180; ++k) {
        const Eigen::Vector2d u(std::cos(k * kDeg), std::sin(k * kDeg));
        points.push_back(centre + (radius + eps) * u);
        points.push_back(centre + (radius - eps) * u);
    }
    const auto fit = solver::fitCircle(points);
    QVERIFY(fit.has_value());
    QVERIFY((fit->centre - centre).norm() < 1e-9);
    QVERIFY(std::abs(fit->radius - radius) < 1e-9);
    const auto kasa = kasaFit(points);
    QVERIFY(std::abs(kasa.radius - radius) > 0.5); // biased (0.6 mm here), for comparison
}

void TestCircularAnalysis::fitCircleErrors_data()
{
    QTest::addColumn<std::vector<Eigen::Vector2d>>("points");
    QTest::addColumn<QString>("expected");
    QTest::newRow("none") << std::vector<Eigen::Vector2d>{} << QStringLiteral("at least 3");
    QTest::newRow("two points") << std::vector<Eigen::Vector2d>{{0, 0}, {1, 1}} << QStringLiteral("at least 3");
    QTest::newRow("collinear") << std::vector<Eigen::Vector2d>{{0, 0}, {1, 2}, {2, 4}, {-3, -6}, {5, 10}}
                               << QStringLiteral("collinear");
    QTest::newRow("coincident") << std::vector<Eigen::Vector2d>{{1, 1}, {1, 1}, {1, 1}, {1, 1}}
                                << QStringLiteral("collinear");
    QTest::newRow("NaN") << std::vector<Eigen::Vector2d>{{1, 0}, {0, 1}, {-1, 0}, {0, std::nan("")}}
                         << QStringLiteral("finite");
}

void TestCircularAnalysis::fitCircleErrors()
{
    QFETCH(std::vector<Eigen::Vector2d>, points);
    QFETCH(QString, expected);
    const auto fit = solver::fitCircle(points);
    QVERIFY(!fit.has_value());
    QVERIFY2(QString::fromStdString(fit.error().message).contains(expected), fit.error().message.c_str());
}

// --------------------------------------------------------------------------------- minimumZone

void TestCircularAnalysis::minimumZoneOfEllipse()
{
    // About its centre an ellipse's radii run from b to a; the two axes' ends certify that no
    // other centre does better, so the minimum zone is exactly a − b, at the centre.
    const double a = 150.004, b = 149.997;
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < 360; ++k)
        points.emplace_back(a * std::cos(k * kDeg), b * std::sin(k * kDeg));
    const auto zone = solver::minimumZone(points, Eigen::Vector2d(0.010, -0.020));
    QVERIFY2(std::abs(zone.deviation - (a - b)) < 1e-11,
             qPrintable(QStringLiteral("deviation %1, expected %2").arg(zone.deviation).arg(a - b)));
    QVERIFY(zone.centre.norm() < 1e-9);
}

void TestCircularAnalysis::minimumZoneMatchesGridSearch_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<double>("spanDeg");
    QTest::newRow("full circle, seed 1") << 1u << 359.0;
    QTest::newRow("full circle, seed 2") << 2u << 359.0;
    QTest::newRow("270 degrees") << 3u << 270.0;
    QTest::newRow("180 degrees") << 4u << 180.0;
}

void TestCircularAnalysis::minimumZoneMatchesGridSearch()
{
    QFETCH(unsigned, seed);
    QFETCH(double, spanDeg);
    std::mt19937 rng(seed);
    const Profile form = randomForm(rng, 4.0);
    std::uniform_real_distribution<double> noise(-0.3, 0.3);
    std::vector<Eigen::Vector2d> points;
    const int count = static_cast<int>(spanDeg) + 1;
    for (int k = 0; k < count; ++k) {
        const double a = spanDeg * k / (count - 1);
        points.push_back((150.0 + (form(a) + noise(rng)) * 1e-3) * Eigen::Vector2d(std::cos(a * kDeg), std::sin(a * kDeg)));
    }
    const auto fit = solver::fitCircle(points);
    QVERIFY(fit.has_value());
    const double leastSquaresG = spreadAbout(points, fit->centre);
    const auto zone = solver::minimumZone(points, fit->centre);
    QCOMPARE_LE(zone.deviation, leastSquaresG);
    QCOMPARE_LT(zone.deviation, leastSquaresG - 1e-6); // these forms do differ from the LSQ G
    QVERIFY(std::abs(spreadAbout(points, zone.centre) - zone.deviation) < 1e-12);

    // Brute force: successively finer grids about the best point found so far, starting from
    // the least-squares centre with a window of ±5 µm.
    Eigen::Vector2d best = fit->centre;
    double bestValue = leastSquaresG;
    double half = 5e-3;
    for (int level = 0; level < 6; ++level) {
        const Eigen::Vector2d around = best;
        const int steps = 40;
        for (int i = -steps; i <= steps; ++i) {
            for (int j = -steps; j <= steps; ++j) {
                const Eigen::Vector2d c = around + half / steps * Eigen::Vector2d(i, j);
                const double value = spreadAbout(points, c);
                if (value < bestValue) {
                    bestValue = value;
                    best = c;
                }
            }
        }
        half /= 8;
    }
    // Nothing on the grid beats the minimum zone, and the grid's best comes within its pitch.
    QVERIFY2(zone.deviation <= bestValue + 1e-12,
             qPrintable(QStringLiteral("zone %1 µm, grid %2 µm").arg(zone.deviation * 1e3).arg(bestValue * 1e3)));
    QVERIFY2(bestValue - zone.deviation < 1e-7,
             qPrintable(QStringLiteral("zone %1 µm, grid %2 µm").arg(zone.deviation * 1e3).arg(bestValue * 1e3)));
}

void TestCircularAnalysis::minimumZoneNeverAboveLeastSquares()
{
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> span(180.0, 360.0), start(-180.0, 180.0), offset(-20.0, 20.0);
    std::uniform_real_distribution<double> noise(-0.5, 0.5);
    int strictlyBetter = 0;
    const int cases = 40;
    for (int c = 0; c < cases; ++c) {
        const Profile form = randomForm(rng, 5.0);
        const Eigen::Vector2d centreUm(offset(rng), offset(rng));
        const Profile circle = offsetCircle(150.0, centreUm);
        CircularTrace trace;
        const double s = span(rng), a0 = start(rng);
        std::vector<double> jitter(400);
        for (double& j : jitter)
            j = noise(rng);
        int index = 0;
        addSweep(trace, Direction::Ccw, a0, s, 120, [&](double a) { return circle(a) + form(a) + jitter[index++]; });
        addSweep(trace, Direction::Cw, a0, s, 120, [&](double a) { return circle(a) + form(a) + 0.5 + jitter[index++]; });
        const auto result = solver::analyseTrace(trace);
        QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
        for (const auto& d : result->directions) {
            QVERIFY(d.minimumZoneG_um >= 0);
            QCOMPARE_LE(d.minimumZoneG_um, d.G_um);
            if (d.minimumZoneG_um < d.G_um - 1e-3)
                ++strictlyBetter;
        }
        QCOMPARE_LE(result->minimumZoneG_um, result->G_um);
    }
    // A minimum zone that merely echoed the least-squares G would pass the checks above.
    QCOMPARE_GE(strictlyBetter, 2 * cases * 9 / 10);
}

void TestCircularAnalysis::minimumZoneMatchesIndependentLp_data()
{
    QTest::addColumn<std::vector<Eigen::Vector2d>>("points");
    QTest::addColumn<double>("centreMovesMm"); ///< least distance of the zone's centre from the LSQ one

    // Radial form f(φ) (µm) about a centre, sampled at `count` angles from startDeg over spanDeg.
    auto trace = [](Eigen::Vector2d centreMm, double startDeg, double spanDeg, int count, const auto& formUm) {
        std::vector<Eigen::Vector2d> points;
        for (int k = 0; k < count; ++k) {
            const double a = startDeg + spanDeg * k / count;
            points.push_back(centreMm + (150.0 + formUm(a) * 1e-3) * Eigen::Vector2d(std::cos(a * kDeg), std::sin(a * kDeg)));
        }
        return points;
    };
    {
        std::mt19937 rng(11);
        const Profile form = randomForm(rng, 4.0);
        QTest::newRow("random lobes, full circle") << trace({0.012, -0.007}, 0, 360, 360, form) << 0.0;
    }
    {
        std::mt19937 rng(12);
        const Profile form = randomForm(rng, 6.0);
        std::uniform_real_distribution<double> noise(-0.3, 0.3);
        QTest::newRow("random lobes and noise, 270 degrees")
            << trace({-0.02, 0.01}, -45, 270, 300, [&](double a) { return form(a) + noise(rng); }) << 0.0;
    }
    {
        std::mt19937 rng(13);
        const Profile form = randomForm(rng, 3.0);
        QTest::newRow("random lobes, 180 degrees") << trace({0.004, 0.003}, 30, 180, 181, form) << 0.0;
    }
    {
        // An ellipse, turned and off the origin: its zone is the difference of the semi-axes.
        std::vector<Eigen::Vector2d> points;
        const Eigen::Rotation2Dd turn(0.4);
        for (int k = 0; k < 240; ++k)
            points.push_back(Eigen::Vector2d(5.0, -3.0)
                             + turn * Eigen::Vector2d(150.004 * std::cos(1.5 * k * kDeg), 149.997 * std::sin(1.5 * k * kDeg)));
        QTest::newRow("ellipse") << points << 0.0;
    }
    {
        std::mt19937 rng(14);
        std::uniform_real_distribution<double> noise(-0.5, 0.5);
        QTest::newRow("noise only, 400 points")
            << trace({0.0, 0.0}, 0, 360, 400, [&](double) { return noise(rng); }) << 0.0;
    }
    {
        std::mt19937 rng(15);
        const Profile form = randomForm(rng, 5.0);
        std::normal_distribution<double> noise(0, 0.2);
        QTest::newRow("lobes and noise, 400 points, far from the origin")
            << trace({1200.0, -800.0}, 10, 360, 400, [&](double a) { return form(a) + noise(rng); }) << 0.0;
    }
    {
        // Two lobes and one bump: the least-squares centre follows the bump part of the way,
        // the minimum zone is decided by the bump's top against the two lobes' troughs.
        auto twoLobes = [](double a) {
            const double bump = std::abs(a - 60.0) < 15.0 ? 4.0 * std::cos((a - 60.0) * 6.0 * kDeg) : 0.0;
            return 3.0 * std::cos(2 * a * kDeg) + bump;
        };
        QTest::newRow("two lobes and a bump, the centre moves") << trace({0.003, -0.001}, 0, 360, 360, twoLobes) << 2e-4;
    }
}

void TestCircularAnalysis::minimumZoneMatchesIndependentLp()
{
    QFETCH(std::vector<Eigen::Vector2d>, points);
    QFETCH(double, centreMovesMm);
    const auto fit = solver::fitCircle(points);
    QVERIFY(fit.has_value());
    const double leastSquaresG = spreadAbout(points, fit->centre);

    const ReferenceZone reference = referenceMinimumZone(points, fit->centre);
    QVERIFY(reference.converged);
    QVERIFY(std::abs(spreadAbout(points, reference.centre) - reference.deviation) < 1e-15);

    // From the least-squares centre, and from a start 30 µm away whose spread is several times
    // G: agreeing there shows the result is the optimum, not the start improved a little.
    const Eigen::Vector2d farStart = fit->centre + Eigen::Vector2d(0.030, -0.020);
    QVERIFY(spreadAbout(points, farStart) > 2 * leastSquaresG);
    for (const Eigen::Vector2d& start : {fit->centre, farStart}) {
        const auto zone = solver::minimumZone(points, start);
        QVERIFY(zone.optimal);
        QVERIFY2(std::abs(zone.deviation - reference.deviation) <= 1e-9 * reference.deviation,
                 qPrintable(QStringLiteral("zone %1 µm, independent LP %2 µm, relative difference %3")
                                .arg(zone.deviation * 1e3, 0, 'g', 15)
                                .arg(reference.deviation * 1e3, 0, 'g', 15)
                                .arg(std::abs(zone.deviation - reference.deviation) / reference.deviation)));
        QVERIFY2((zone.centre - reference.centre).norm() < 1e-9,
                 qPrintable(QStringLiteral("centres %1 nm apart").arg((zone.centre - reference.centre).norm() * 1e6)));
        QCOMPARE(zone.deviation, spreadAbout(points, zone.centre));
        QVERIFY(zoneIsCertified(points, zone.centre, 1e-9 * zone.deviation));
        // Optimal, hence no wider than the zone about any other centre, the LSQ one included.
        QCOMPARE_LE(zone.deviation, leastSquaresG);
        QCOMPARE_GE((zone.centre - fit->centre).norm(), centreMovesMm);
    }
    if (centreMovesMm > 0)
        QCOMPARE_LT(reference.deviation, leastSquaresG - 1e-4); // the case does differ from LSQ
    QVERIFY(!zoneIsCertified(points, fit->centre, 1e-9 * leastSquaresG) || leastSquaresG - reference.deviation < 1e-12);
}

void TestCircularAnalysis::minimumZoneOfLargeTrace()
{
    // The documented worst case's size: 100 000 samples per direction, here with lobes and
    // noise. A quadratic method took minutes; the zone must come out certified in moments.
    std::mt19937 rng(2026);
    const Profile form = randomForm(rng, 4.0);
    std::normal_distribution<double> noise(0, 0.05);
    const Profile circle = offsetCircle(150.0, {7.0, -4.0});
    CircularTrace trace;
    trace.radius = 150.0;
    addSweep(trace, Direction::Ccw, 0, 360, 100'000, [&](double a) { return circle(a) + form(a) + noise(rng); });
    addSweep(trace, Direction::Cw, 0, 360, 100'000, [&](double a) { return circle(a) + form(a) + 0.3 + noise(rng); });
    QElapsedTimer timer;
    timer.start();
    const auto result = solver::analyseTrace(trace);
    const qint64 ms = timer.elapsed();
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    qInfo("analysis of %zu samples: %lld ms", trace.samples.size(), ms);
    QCOMPARE_LT(ms, 5000); // generous: about 100 ms in a release build; minutes before

    for (const auto& d : result->directions) {
        const auto points = solver::tracePoints(trace, d.direction);
        const auto fit = solver::fitCircle(points);
        const auto zone = solver::minimumZone(points, fit->centre);
        QVERIFY(zone.optimal);
        QCOMPARE(d.minimumZoneG_um, zone.deviation * 1e3);
        QVERIFY(zoneIsCertified(points, zone.centre, 1e-9 * zone.deviation));
        QCOMPARE_LT(d.minimumZoneG_um, d.G_um);
        // The independent LP on a subset, every 500th sample plus the points on the zone's
        // circles: the full trace's spread is the subset's about the zone's centre and never
        // below it elsewhere, so the subset's minimum equalling it proves the full optimum.
        std::vector<Eigen::Vector2d> subset;
        const auto [lo, hi] = std::ranges::minmax(points | std::views::transform([&](const Eigen::Vector2d& p) {
                                                      return (p - zone.centre).norm();
                                                  }));
        for (std::size_t k = 0; k < points.size(); ++k) {
            const double r = (points[k] - zone.centre).norm();
            if (k % 500 == 0 || r >= hi - 1e-9 * zone.deviation || r <= lo + 1e-9 * zone.deviation)
                subset.push_back(points[k]);
        }
        QCOMPARE_LT(subset.size(), std::size_t(260));
        const auto reference = referenceMinimumZone(subset, fit->centre);
        QVERIFY(reference.converged);
        QVERIFY2(std::abs(reference.deviation - zone.deviation) <= 1e-9 * zone.deviation,
                 qPrintable(QStringLiteral("zone %1 µm, independent LP on the subset %2 µm")
                                .arg(zone.deviation * 1e3, 0, 'g', 15)
                                .arg(reference.deviation * 1e3, 0, 'g', 15)));
    }
}

void TestCircularAnalysis::minimumZoneAtRoundingLevel()
{
    // A nearly perfect circle: radii scattered by 1 pm on 150 mm, a zone of a few hundred ulps
    // of the radius, where no step can realise what the linearisation still offers. That is
    // the optimum to the rounding of the radii, and the analysis must not refuse the trace.
    std::mt19937 rng(8);
    std::normal_distribution<double> noise(0, 1e-6);
    CircularTrace trace;
    trace.radius = 150.0;
    addFullCircle(trace, Direction::Ccw, [&](double) { return noise(rng); });
    addFullCircle(trace, Direction::Cw, [&](double) { return noise(rng); });
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    for (const auto& d : result->directions) {
        QVERIFY(d.minimumZoneG_um > 0);
        QCOMPARE_LE(d.minimumZoneG_um, d.G_um + 1e-8);
        const auto points = solver::tracePoints(trace, d.direction);
        const auto zone = solver::minimumZone(points, solver::fitCircle(points)->centre);
        QVERIFY(zone.optimal);
        // The independent SLP does not settle here (its steps chase the rounding); the best
        // centre it visits is no better than the zone beyond the rounding of 150 mm radii
        // (3e-14 mm each).
        const ReferenceZone reference = referenceMinimumZone(points, solver::fitCircle(points)->centre);
        QCOMPARE_LE(zone.deviation, reference.deviation + 1e-13);
    }
}

// -------------------------------------------------------------------------------- analyseTrace

void TestCircularAnalysis::tracePointsFollowTheReading()
{
    CircularTrace trace;
    trace.radius = 100.0;
    trace.samples = {{0.0, 5.0, Direction::Ccw}, {90.0, -2.0, Direction::Cw}, {225.0, 1.5, Direction::Ccw}};
    const auto ccw = solver::tracePoints(trace, Direction::Ccw);
    const auto cw = solver::tracePoints(trace, Direction::Cw);
    QCOMPARE(ccw.size(), std::size_t(2));
    QCOMPARE(cw.size(), std::size_t(1));
    QVERIFY((ccw[0] - Eigen::Vector2d(100.005, 0)).norm() < 1e-12);
    QVERIFY((cw[0] - Eigen::Vector2d(0, 99.998)).norm() < 1e-12);
    QVERIFY((ccw[1] - 100.0015 * Eigen::Vector2d(-std::sqrt(0.5), -std::sqrt(0.5))).norm() < 1e-12);
}

void TestCircularAnalysis::exactCircleHasNoDeviation()
{
    CircularTrace trace;
    const Profile zero = [](double) { return 0.0; };
    addFullCircle(trace, Direction::Ccw, zero);
    addFullCircle(trace, Direction::Cw, zero);
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    QCOMPARE(result->directions.size(), std::size_t(2));
    QCOMPARE(result->samples, 720);
    QVERIFY(result->G_um < 1e-6);
    QVERIFY(result->G_bidirectional_um < 1e-6);
    QVERIFY(result->minimumZoneG_um < 1e-6);
    QVERIFY(result->hysteresis_um < 1e-12);
    QVERIFY(result->centreOffsetUm.norm() < 1e-6);
    QCOMPARE(result->F_max_um, 0.0);
    QCOMPARE(result->F_min_um, 0.0);
    for (const auto& d : result->directions) {
        QCOMPARE(d.samples, 360);
        QVERIFY(std::abs(d.spanDeg - 359.0) < 1e-9);
        QVERIFY(std::abs(d.fittedRadiusMm - 150.0) < 1e-12);
        QVERIFY(d.centreOffsetUm.norm() < 1e-6);
    }
}

void TestCircularAnalysis::offsetCentreRecovered_data()
{
    QTest::addColumn<double>("ox");
    QTest::addColumn<double>("oy");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("startDeg");
    QTest::addColumn<double>("spanDeg");
    QTest::newRow("small set-up error") << 5.0 << -3.0 << 150.0 << 0.0 << 359.0;
    QTest::newRow("1 mm off") << 1000.0 << 400.0 << 150.0 << 0.0 << 359.0;
    QTest::newRow("100 mm radius") << -12.0 << 7.5 << 100.0 << 0.0 << 359.0;
    QTest::newRow("half arc") << 8.0 << 6.0 << 150.0 << 0.0 << 180.0;
    QTest::newRow("270 degrees across 180") << -4.0 << 9.0 << 150.0 << 135.0 << 270.0;
}

void TestCircularAnalysis::offsetCentreRecovered()
{
    QFETCH(double, ox);
    QFETCH(double, oy);
    QFETCH(double, radius);
    QFETCH(double, startDeg);
    QFETCH(double, spanDeg);
    CircularTrace trace;
    trace.radius = radius;
    const Profile reading = offsetCircle(radius, {ox, oy});
    addSweep(trace, Direction::Ccw, startDeg, spanDeg, static_cast<int>(spanDeg) + 1, reading);
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    QCOMPARE(result->directions.size(), std::size_t(1));
    const auto& d = result->directions.front();
    QVERIFY2((d.centreOffsetUm - Eigen::Vector2d(ox, oy)).norm() < 1e-6,
             qPrintable(QStringLiteral("centre %1 %2").arg(d.centreOffsetUm.x()).arg(d.centreOffsetUm.y())));
    QVERIFY((result->centreOffsetUm - Eigen::Vector2d(ox, oy)).norm() < 1e-6);
    QVERIFY(std::abs(d.fittedRadiusMm - radius) < 1e-9);
    QVERIFY(d.G_um < 1e-6);
    QVERIFY(result->G_bidirectional_um < 1e-6);
    QVERIFY(std::abs(d.spanDeg - spanDeg) < 1e-9);
    QCOMPARE(result->hysteresis_um, 0.0);

    // F is about the nominal centre: the set-up error itself, as a ball-bar would show it.
    double fMax = -1e300, fMin = 1e300;
    for (const auto& s : trace.samples) {
        fMax = std::max(fMax, s.deviationUm);
        fMin = std::min(fMin, s.deviationUm);
    }
    QCOMPARE(d.F_max_um, fMax);
    QCOMPARE(d.F_min_um, fMin);
    if (spanDeg > 359)
        QVERIFY(std::abs(fMax - std::hypot(ox, oy)) < 0.01 * std::hypot(ox, oy));
}

void TestCircularAnalysis::ellipticalTraceHasKnownG_data()
{
    QTest::addColumn<double>("amplitude");
    QTest::addColumn<double>("ox");
    QTest::addColumn<double>("oy");
    QTest::newRow("1 um, centred") << 1.0 << 0.0 << 0.0;
    QTest::newRow("5 um, centred") << 5.0 << 0.0 << 0.0;
    QTest::newRow("20 um, off centre") << 20.0 << 15.0 << -25.0;
}

void TestCircularAnalysis::ellipticalTraceHasKnownG()
{
    // Two-lobed (elliptical) form A cos 2φ about a centre o: symmetric under a half turn about
    // o, so o is the least-squares centre and G = 2A; the axes' ends certify the minimum zone 2A.
    QFETCH(double, amplitude);
    QFETCH(double, ox);
    QFETCH(double, oy);
    const double R = 150.0;
    const Eigen::Vector2d o = Eigen::Vector2d(ox, oy) * 1e-3;
    CircularTrace trace;
    for (const Direction direction : {Direction::Ccw, Direction::Cw}) {
        for (int k = 0; k < 360; ++k) {
            const double a = k * kDeg;
            const Eigen::Vector2d q = o + (R + amplitude * 1e-3 * std::cos(2 * a)) * Eigen::Vector2d(std::cos(a), std::sin(a));
            trace.samples.push_back(readingOf(q, R, direction));
        }
    }
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    for (const auto& d : result->directions) {
        QVERIFY2(std::abs(d.G_um - 2 * amplitude) < 1e-6, qPrintable(QString::number(d.G_um, 'g', 12)));
        QVERIFY2(std::abs(d.minimumZoneG_um - 2 * amplitude) < 1e-6, qPrintable(QString::number(d.minimumZoneG_um, 'g', 12)));
        QVERIFY((d.centreOffsetUm - Eigen::Vector2d(ox, oy)).norm() < 1e-6);
    }
    QVERIFY(std::abs(result->G_um - 2 * amplitude) < 1e-6);
    QVERIFY(std::abs(result->G_bidirectional_um - 2 * amplitude) < 1e-6);
    QVERIFY(std::abs(result->minimumZoneG_um - 2 * amplitude) < 1e-6);
    QVERIFY(result->hysteresis_um < 1e-9);
    if (ox == 0 && oy == 0) {
        QVERIFY(std::abs(result->F_max_um - amplitude) < 1e-9);
        QVERIFY(std::abs(result->F_min_um + amplitude) < 1e-9);
    }
}

void TestCircularAnalysis::bidirectionalTwoCentres_data()
{
    QTest::addColumn<double>("ccwX");
    QTest::addColumn<double>("ccwY");
    QTest::addColumn<double>("cwX");
    QTest::addColumn<double>("cwY");
    QTest::addColumn<double>("cwRadiusUm"); ///< CW radius − CCW radius
    QTest::newRow("opposite centres") << 4.0 << 0.0 << -4.0 << 0.0 << 0.0;
    QTest::newRow("skew centres") << 1.0 << 2.0 << -3.0 << 5.0 << 0.0;
    QTest::newRow("same centre, larger CW radius") << 3.0 << -1.0 << 3.0 << -1.0 << 2.0;
}

void TestCircularAnalysis::bidirectionalTwoCentres()
{
    QFETCH(double, ccwX);
    QFETCH(double, ccwY);
    QFETCH(double, cwX);
    QFETCH(double, cwY);
    QFETCH(double, cwRadiusUm);
    const double R = 150.0;
    const Eigen::Vector2d o1(ccwX, ccwY), o2(cwX, cwY);
    CircularTrace trace;
    addFullCircle(trace, Direction::Cw, offsetCircle(R + cwRadiusUm * 1e-3, o2));
    for (auto& s : trace.samples)
        s.deviationUm += cwRadiusUm; // readings against the one nominal radius R
    addFullCircle(trace, Direction::Ccw, offsetCircle(R, o1));
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    QCOMPARE(result->directions.size(), std::size_t(2));
    const auto& ccw = result->directions[0];
    const auto& cw = result->directions[1];
    QCOMPARE(ccw.direction, Direction::Ccw);
    QCOMPARE(cw.direction, Direction::Cw);
    QVERIFY((ccw.centreOffsetUm - o1).norm() < 1e-6);
    QVERIFY((cw.centreOffsetUm - o2).norm() < 1e-6);
    QVERIFY(std::abs(cw.fittedRadiusMm - ccw.fittedRadiusMm - cwRadiusUm * 1e-3) < 1e-9);
    QVERIFY(result->G_um < 1e-6);

    // About the common centre (o1 + o2)/2 each circle is off by ±(o1 − o2)/2 and the radii
    // differ by ΔR: to first order in µm/R, G(b) = |o1 − o2| + ΔR, and H the same.
    const double expected = (o1 - o2).norm() + cwRadiusUm;
    QVERIFY((result->centreOffsetUm - 0.5 * (o1 + o2)).norm() < 1e-3);
    QVERIFY2(std::abs(result->G_bidirectional_um - expected) < 1e-3,
             qPrintable(QStringLiteral("G(b) %1, expected %2").arg(result->G_bidirectional_um).arg(expected)));
    QVERIFY2(std::abs(result->hysteresis_um - expected) < 1e-3,
             qPrintable(QStringLiteral("H %1, expected %2").arg(result->hysteresis_um).arg(expected)));
}

void TestCircularAnalysis::hysteresisOfShiftedTrace_data()
{
    QTest::addColumn<double>("shiftUm");
    QTest::addColumn<double>("cwPhaseDeg");
    QTest::addColumn<double>("cwSpanDeg");
    QTest::addColumn<double>("tolerance");
    QTest::newRow("same grid") << 1.5 << 0.0 << 359.0 << 1e-12;
    QTest::newRow("no shift") << 0.0 << 0.0 << 359.0 << 1e-12;
    // A half-degree stagger needs interpolation: its error here is below h²/8·|F''| ≈ 1e-3 µm.
    QTest::newRow("staggered grid") << -0.8 << 0.5 << 359.0 << 2e-3;
    QTest::newRow("CW over 200 degrees") << 1.0 << 0.0 << 200.0 << 1e-12;
}

void TestCircularAnalysis::hysteresisOfShiftedTrace()
{
    QFETCH(double, shiftUm);
    QFETCH(double, cwPhaseDeg);
    QFETCH(double, cwSpanDeg);
    QFETCH(double, tolerance);
    const Profile form = [](double a) {
        return 2.0 * std::cos(2 * a * kDeg) + 0.7 * std::sin(3 * a * kDeg) + 0.3 * std::cos(5 * a * kDeg + 1.0);
    };
    CircularTrace trace;
    addFullCircle(trace, Direction::Ccw, form);
    const Profile shifted = [&](double a) { return form(a) + shiftUm; };
    if (cwSpanDeg > 359)
        addFullCircle(trace, Direction::Cw, shifted, cwPhaseDeg);
    else
        addSweep(trace, Direction::Cw, 40.0, cwSpanDeg, static_cast<int>(cwSpanDeg) + 1, shifted);
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    QVERIFY2(std::abs(result->hysteresis_um - std::abs(shiftUm)) < tolerance,
             qPrintable(QStringLiteral("H %1, expected %2").arg(result->hysteresis_um, 0, 'g', 12).arg(std::abs(shiftUm))));

    // One direction alone has no hysteresis.
    CircularTrace single;
    addFullCircle(single, Direction::Ccw, form);
    const auto alone = solver::analyseTrace(single);
    QVERIFY(alone.has_value());
    QCOMPARE(alone->hysteresis_um, 0.0);
}

void TestCircularAnalysis::directionsOrderedCcwFirst()
{
    CircularTrace trace;
    addFullCircle(trace, Direction::Cw, [](double a) { return 3.0 + std::cos(2 * a * kDeg); });
    addSweep(trace, Direction::Ccw, 0.0, 180.0, 181, [](double a) { return -1.0 + 0.5 * std::sin(a * kDeg); });
    const auto result = solver::analyseTrace(trace);
    QVERIFY2(result.has_value(), result ? "" : result.error().message.c_str());
    QCOMPARE(result->directions.size(), std::size_t(2));
    const auto& ccw = result->directions[0];
    const auto& cw = result->directions[1];
    QCOMPARE(ccw.direction, Direction::Ccw);
    QCOMPARE(ccw.samples, 181);
    QVERIFY(std::abs(ccw.spanDeg - 180.0) < 1e-9);
    QVERIFY(std::abs(ccw.F_max_um + 0.5) < 1e-12);
    QVERIFY(std::abs(ccw.F_min_um + 1.0) < 1e-12);
    QCOMPARE(cw.direction, Direction::Cw);
    QCOMPARE(cw.samples, 360);
    QVERIFY(std::abs(cw.F_max_um - 4.0) < 1e-12);
    QVERIFY(std::abs(cw.F_min_um - 2.0) < 1e-12);
    QCOMPARE(result->F_max_um, cw.F_max_um);
    QCOMPARE(result->F_min_um, ccw.F_min_um);
    QCOMPARE(result->samples, 541);
    QCOMPARE(result->G_um, std::max(ccw.G_um, cw.G_um));
    QCOMPARE(result->minimumZoneG_um, std::max(ccw.minimumZoneG_um, cw.minimumZoneG_um));

    CircularTrace cwOnly;
    addFullCircle(cwOnly, Direction::Cw, [](double) { return 0.0; });
    const auto onlyCw = solver::analyseTrace(cwOnly);
    QVERIFY(onlyCw.has_value());
    QCOMPARE(onlyCw->directions.size(), std::size_t(1));
    QCOMPARE(onlyCw->directions[0].direction, Direction::Cw);
}

void TestCircularAnalysis::analyseErrors_data()
{
    QTest::addColumn<int>("ccwCount");
    QTest::addColumn<double>("ccwSpan");
    QTest::addColumn<int>("cwCount");
    QTest::addColumn<double>("cwSpan");
    QTest::addColumn<double>("badDeviation");
    QTest::addColumn<double>("badAngle");
    QTest::addColumn<double>("radius");
    QTest::addColumn<QString>("expected");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("no samples") << 0 << 0.0 << 0 << 0.0 << 0.0 << 0.0 << 150.0 << QStringLiteral("no samples");
    QTest::newRow("5 ccw samples") << 5 << 300.0 << 0 << 0.0 << 0.0 << 0.0 << 150.0 << QStringLiteral("ccw trace has 5 samples");
    QTest::newRow("ccw over 120 degrees") << 60 << 120.0 << 0 << 0.0 << 0.0 << 0.0 << 150.0
                                          << QStringLiteral("at least 180");
    QTest::newRow("cw over 179 degrees") << 360 << 359.0 << 100 << 179.0 << 0.0 << 0.0 << 150.0
                                         << QStringLiteral("the cw trace spans");
    QTest::newRow("7 cw samples") << 360 << 359.0 << 7 << 300.0 << 0.0 << 0.0 << 150.0
                                  << QStringLiteral("the cw trace has 7 samples");
    QTest::newRow("NaN deviation") << 360 << 359.0 << 0 << 0.0 << nan << 0.0 << 150.0 << QStringLiteral("not a finite");
    QTest::newRow("infinite angle") << 360 << 359.0 << 0 << 0.0 << 0.0 << inf << 150.0 << QStringLiteral("not a finite");
    QTest::newRow("zero radius") << 360 << 359.0 << 0 << 0.0 << 0.0 << 0.0 << 0.0 << QStringLiteral("radius");
    QTest::newRow("NaN radius") << 360 << 359.0 << 0 << 0.0 << 0.0 << 0.0 << nan << QStringLiteral("radius");
}

void TestCircularAnalysis::analyseErrors()
{
    QFETCH(int, ccwCount);
    QFETCH(double, ccwSpan);
    QFETCH(int, cwCount);
    QFETCH(double, cwSpan);
    QFETCH(double, badDeviation);
    QFETCH(double, badAngle);
    QFETCH(double, radius);
    QFETCH(QString, expected);
    CircularTrace trace;
    trace.radius = radius;
    const Profile form = [](double a) { return std::cos(2 * a * kDeg); };
    if (ccwCount > 0)
        addSweep(trace, Direction::Ccw, 0.0, ccwSpan, ccwCount, form);
    if (cwCount > 0)
        addSweep(trace, Direction::Cw, 10.0, cwSpan, cwCount, form);
    if (!trace.samples.empty()) {
        trace.samples[3].deviationUm += badDeviation;
        trace.samples[4].angleDeg += badAngle;
    }
    const auto result = solver::analyseTrace(trace);
    QVERIFY(!result.has_value());
    QVERIFY2(QString::fromStdString(result.error().message).contains(expected), result.error().message.c_str());
}

// -------------------------------------------------------------------------------- alignRigidly

void TestCircularAnalysis::alignRecoversRigidMotion_data()
{
    QTest::addColumn<bool>("flat");
    QTest::addColumn<double>("angleDeg");
    QTest::addColumn<double>("ax");
    QTest::addColumn<double>("ay");
    QTest::addColumn<double>("az");
    QTest::addColumn<double>("tx");
    QTest::addColumn<double>("ty");
    QTest::addColumn<double>("tz");
    QTest::newRow("identity") << false << 0.0 << 0.0 << 0.0 << 1.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("small tilt, 3-D path") << false << 0.01 << 1.0 << -2.0 << 0.5 << 0.02 << -0.03 << 0.01;
    QTest::newRow("small tilt, flat circle") << true << 0.01 << 1.0 << -2.0 << 0.5 << 0.02 << -0.03 << 0.01;
    QTest::newRow("large turn, 3-D path") << false << 120.0 << 0.3 << 0.4 << -1.0 << 10.0 << 20.0 << -30.0;
    QTest::newRow("half turn, flat circle") << true << 180.0 << 1.0 << 0.0 << 0.0 << 0.0 << 5.0 << 3100.0;
}

void TestCircularAnalysis::alignRecoversRigidMotion()
{
    QFETCH(bool, flat);
    QFETCH(double, angleDeg);
    QFETCH(double, ax);
    QFETCH(double, ay);
    QFETCH(double, az);
    QFETCH(double, tx);
    QFETCH(double, ty);
    QFETCH(double, tz);
    const Eigen::Matrix3d R0 = rotation(ax, ay, az, angleDeg);
    const Eigen::Vector3d t0(tx, ty, tz);
    const auto commanded = commandedPath(flat);
    std::vector<Eigen::Vector3d> actual;
    for (const auto& c : commanded)
        actual.push_back(R0.transpose() * (c - t0)); // so that R0·actual + t0 = commanded
    const auto alignment = solver::alignRigidly(actual, commanded);
    QVERIFY2((alignment.R - R0).norm() < 1e-12, qPrintable(QString::number((alignment.R - R0).norm())));
    QVERIFY((alignment.t - t0).norm() < 1e-9);
    QVERIFY(std::abs(alignment.R.determinant() - 1) < 1e-12);
    QVERIFY(alignment.maxError < 1e-9);
    QVERIFY(alignment.rmsError < 1e-9);
}

void TestCircularAnalysis::alignWithOneDisplacedPoint()
{
    // One point displaced by e along its radius from the centroid: the rotation stays (H gains
    // the symmetric term e·(c_j − c̄)ᵀ), the translation takes e/n, leaving that point e(1 − 1/n)
    // off and the others e/n: max e(1 − 1/n), RMS e·√(n − 1)/n.
    const Eigen::Matrix3d R0 = rotation(0.2, 1.0, -0.4, 0.05);
    const Eigen::Vector3d t0(0.03, -0.02, 0.05);
    const auto commanded = commandedPath(false);
    const std::size_t j = 17;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& c : commanded)
        centroid += c;
    centroid /= double(commanded.size());
    const double e = 0.010;
    const Eigen::Vector3d displacement = e * (commanded[j] - centroid).normalized();
    std::vector<Eigen::Vector3d> actual;
    for (std::size_t k = 0; k < commanded.size(); ++k)
        actual.push_back(R0.transpose() * (commanded[k] + (k == j ? displacement : Eigen::Vector3d::Zero()) - t0));
    const auto alignment = solver::alignRigidly(actual, commanded);
    const double n = double(commanded.size());
    QVERIFY2(std::abs(alignment.maxError - e * (1 - 1 / n)) < 1e-10,
             qPrintable(QStringLiteral("max %1, expected %2").arg(alignment.maxError).arg(e * (1 - 1 / n))));
    QVERIFY(std::abs(alignment.rmsError - e * std::sqrt(n - 1) / n) < 1e-10);
    QVERIFY((alignment.R - R0).norm() < 1e-10);
}

void TestCircularAnalysis::alignWithDisplacedPair()
{
    // Two opposite points of the flat circle pushed outwards by e: centroid and rotation stay,
    // so exactly those two are e off.
    const Eigen::Matrix3d R0 = rotation(1.0, 1.0, 1.0, 2.0);
    const Eigen::Vector3d t0(1.0, 2.0, -3.0);
    const auto commanded = commandedPath(true);
    const Eigen::Vector3d centre(0, 0, 1550);
    const double e = 0.004;
    std::vector<Eigen::Vector3d> actual;
    for (std::size_t k = 0; k < commanded.size(); ++k) {
        Eigen::Vector3d c = commanded[k];
        if (k == 5 || k == 41)
            c += e * (c - centre).normalized();
        actual.push_back(R0.transpose() * (c - t0));
    }
    const auto alignment = solver::alignRigidly(actual, commanded);
    const double n = double(commanded.size());
    QVERIFY(std::abs(alignment.maxError - e) < 1e-10);
    QVERIFY(std::abs(alignment.rmsError - e * std::sqrt(2 / n)) < 1e-10);
    QVERIFY((alignment.R - R0).norm() < 1e-10);
}

void TestCircularAnalysis::alignMirroredDataGivesProperRotation()
{
    // The best orthogonal map of a mirrored cloud is the mirror (det −1); a rigid motion must
    // not be one. Check det = +1 and that no nearby proper rotation does better.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> box(-100.0, 100.0);
    std::vector<Eigen::Vector3d> commanded, actual;
    for (int k = 0; k < 50; ++k) {
        commanded.emplace_back(box(rng), box(rng), 1550.0 + box(rng));
        actual.emplace_back(commanded.back().x(), commanded.back().y(), 3100.0 - commanded.back().z() + 0.01 * box(rng));
    }
    Eigen::Vector3d meanA = Eigen::Vector3d::Zero(), meanC = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < actual.size(); ++k) {
        meanA += actual[k];
        meanC += commanded[k];
    }
    meanA /= double(actual.size());
    meanC /= double(actual.size());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < actual.size(); ++k)
        H += (actual[k] - meanA) * (commanded[k] - meanC).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    QVERIFY((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0); // the case is exercised

    const auto alignment = solver::alignRigidly(actual, commanded);
    QVERIFY(std::abs(alignment.R.determinant() - 1) < 1e-12);
    QVERIFY((alignment.R.transpose() * alignment.R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    QVERIFY(alignment.maxError > 1.0);

    auto rmsOf = [&](const Eigen::Matrix3d& R) {
        Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mc = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < actual.size(); ++k) {
            ma += actual[k];
            mc += commanded[k];
        }
        const Eigen::Vector3d t = (mc - R * ma) / double(actual.size());
        double s = 0;
        for (std::size_t k = 0; k < actual.size(); ++k)
            s += (R * actual[k] + t - commanded[k]).squaredNorm();
        return std::sqrt(s / double(actual.size()));
    };
    QVERIFY(std::abs(rmsOf(alignment.R) - alignment.rmsError) < 1e-9);
    std::normal_distribution<double> axis(0, 1);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Matrix3d nearby = rotation(axis(rng), axis(rng), axis(rng), 0.5) * alignment.R;
        QCOMPARE_GE(rmsOf(nearby), alignment.rmsError - 1e-12);
    }
}

void TestCircularAnalysis::alignUnpairedPathsGiveNaN()
{
    const auto commanded = commandedPath(true);
    const std::vector<Eigen::Vector3d> shorter(commanded.begin(), commanded.end() - 1);
    const auto unequal = solver::alignRigidly(shorter, commanded);
    QVERIFY(std::isnan(unequal.maxError));
    QVERIFY(std::isnan(unequal.rmsError));
    const auto empty = solver::alignRigidly({}, {});
    QVERIFY(std::isnan(empty.maxError));
}

QTEST_GUILESS_MAIN(TestCircularAnalysis)
#include "tst_circularanalysis.moc"
