#include "solver/CircularTest.h"
#include "solver/Diagnostics.h"

#include "model/Kinematics.h"
#include "model/Units.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace hc;
using model::CircularTrace;
using model::Direction;
using model::TestPlane;
using solver::ServoMode;

Q_DECLARE_METATYPE(hc::solver::ServoMode)
Q_DECLARE_METATYPE(hc::model::TestPlane)

namespace {

// diagnostics tolerances of issue 11: backlash 0.3 µm (arcsec for angles), relative lag 0.15 ms, cyclic 0.15 µm.
constexpr double kBacklashTolerance = 0.3;
constexpr double kLagTolerance = 0.15;
constexpr double kCyclicTolerance = 0.15;

int sgn(double v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

/// The §1 signature of a Cartesian machine, built from the formulas directly.
struct PlaneTruth {
    double s0 = -3.25, sx = 4.5, sy = -2.75, q = 1.125, m = -0.625; // on S (µm)
    double bx = 2.5, by = -1.75, g = 0.875;                         // on D (µm)
    double S(double t) const { return s0 + sx * std::cos(t) + sy * std::sin(t) + q * std::sin(2 * t) + m * std::cos(2 * t); }
    double D(double t) const
    {
        return 0.5 * bx * std::cos(t) * sgn(std::sin(t)) - 0.5 * by * std::sin(t) * sgn(std::cos(t)) + g * std::sin(2 * t);
    }
};

/// Samples every `stepDeg` from `fromDeg` over `spanDeg` (both directions, cw run backwards).
CircularTrace cartesianTrace(const PlaneTruth& truth, double fromDeg, double spanDeg, double stepDeg, TestPlane plane,
                             std::optional<double> feed)
{
    CircularTrace trace;
    trace.plane = plane;
    trace.feed = feed;
    const int n = static_cast<int>(std::lround(spanDeg / stepDeg)) + (spanDeg >= 360 ? 0 : 1);
    for (const Direction d : {Direction::Ccw, Direction::Cw}) {
        for (int k = 0; k < n; ++k) {
            const int i = d == Direction::Ccw ? k : n - 1 - k;
            const double deg = std::fmod(fromDeg + i * stepDeg, 360.0);
            const double t = deg * model::kRadPerDeg;
            const double r = truth.S(t) + (d == Direction::Ccw ? 1 : -1) * truth.D(t);
            trace.samples.push_back({deg, r, d});
        }
    }
    return trace;
}

/// The samples of `trace` within [fromDeg, fromDeg + spanDeg] (a partial arc of a full test).
CircularTrace cropped(const CircularTrace& trace, double fromDeg, double spanDeg)
{
    CircularTrace out = trace;
    out.samples.clear();
    for (const auto& s : trace.samples) {
        const double off = std::fmod(s.angleDeg - fromDeg + 720.0, 360.0);
        if (off <= spanDeg)
            out.samples.push_back(s);
    }
    return out;
}

struct Scenario {
    ServoMode mode = ServoMode::Actuators;
    TestPlane plane = TestPlane::XY;
    solver::AxisErrorModel errors;
    double noiseUm = 0.5;
    bool nominalTruth = false;
    std::uint64_t seed = 1;
};

solver::CircleOptions circleOptions(const Scenario& s)
{
    solver::CircleOptions o;
    o.mode = s.mode;
    o.plane = s.plane;
    // Vertical planes away from the machine axis: a circle through it would pass the wrist
    // singularity (tool along the central leg).
    if (s.plane == TestPlane::YZ) {
        o.centre = Eigen::Vector3d(150, 0, 1700);
        o.radius = 100;
    } else if (s.plane == TestPlane::ZX) {
        o.centre = Eigen::Vector3d(0, 150, 1700);
        o.radius = 100;
    }
    o.feedMmPerMin = 1000;
    o.axisErrors = s.errors;
    o.noiseUm = s.noiseUm;
    o.seed = s.seed;
    return o;
}

CircularTrace simulate(const Scenario& s)
{
    const model::Machine truth{model::MachineGeometry{}, s.nominalTruth ? model::ErrorParameters{} : solver::paperErrors(1)};
    const auto sim = solver::simulateCircle(truth, nullptr, circleOptions(s));
    if (!sim)
        qFatal("simulation failed: %s", sim.error().message.c_str());
    return sim->trace;
}

solver::TraceDiagnostics diagnose(const CircularTrace& trace, ServoMode mode, double pitch = 10.0)
{
    solver::DiagnosticsOptions o;
    o.mode = mode;
    o.pitchMm = pitch;
    const auto d = solver::diagnoseTrace(trace, o);
    if (!d)
        qFatal("diagnosis failed: %s", d.error().message.c_str());
    return *d;
}

solver::AxisErrorModel errorSet(const QString& which, ServoMode mode)
{
    solver::AxisErrorModel e;
    if (which == u"backlash" || which == u"all")
        e.backlash << 3.0, -2.0, 4.0, 5.0, -6.0;
    if (which == u"lag" || which == u"all")
        e.lagMs << 0.5, 1.0, -0.5, 0.8, 0.2;
    if ((which == u"cyclic" || which == u"all") && mode == ServoMode::Actuators)
        e.cyclicSinUm << 0.8, 0.5, -0.6;
    return e;
}

/// |estimate − truth| within the tolerance, or within 4σ where the circle separates the figure
/// less well than that (σ says so).
bool within(const solver::DiagnosticFigure& f, double truth, double tolerance, QString& why, const QString& what)
{
    if (!f.value)
        return true;
    const double error = std::abs(*f.value - truth);
    if (error <= std::max(tolerance, 4 * *f.sigma))
        return true;
    why = QStringLiteral("%1: %2 ± %3, truth %4").arg(what).arg(*f.value).arg(*f.sigma).arg(truth);
    return false;
}

} // namespace

class TestDiagnostics final : public QObject {
    Q_OBJECT
private slots:
    void planeFiguresExact_data();
    void planeFiguresExact();
    void recovery_data();
    void recovery();
    void sigmaCoversTheTruth();
    void nullsWhereTheTestCannotSee();
    void withoutFeed();
    void sensitivitiesMatchFiniteDifferences();
    void axisEffectsRemoved();
    void refusals_data();
    void refusals();
    void simulationRefusals();
};

void TestDiagnostics::planeFiguresExact_data()
{
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("spanDeg");
    QTest::addColumn<double>("stepDeg");
    QTest::addColumn<TestPlane>("plane");
    QTest::addColumn<bool>("feed");
    QTest::newRow("full circle, 1°") << 0.0 << 360.0 << 1.0 << TestPlane::XY << true;
    QTest::newRow("full circle, 0.25°, no feed") << 0.0 << 360.0 << 0.25 << TestPlane::XY << false;
    QTest::newRow("YZ, 0.5°") << 0.0 << 360.0 << 0.5 << TestPlane::YZ << true;
    QTest::newRow("ZX, 1°") << 0.0 << 360.0 << 1.0 << TestPlane::ZX << true;
    QTest::newRow("partial 200° from 30°") << 30.0 << 200.0 << 0.5 << TestPlane::XY << true;
    QTest::newRow("partial 190° across 0°") << 300.0 << 190.0 << 1.0 << TestPlane::XY << true;
}

void TestDiagnostics::planeFiguresExact()
{
    QFETCH(double, fromDeg);
    QFETCH(double, spanDeg);
    QFETCH(double, stepDeg);
    QFETCH(TestPlane, plane);
    QFETCH(bool, feed);
    const PlaneTruth truth;
    const double feedMmPerMin = 1200;
    const CircularTrace trace = cartesianTrace(truth, fromDeg, spanDeg, stepDeg, plane, feed ? std::optional(feedMmPerMin) : std::nullopt);
    const auto d = solver::diagnoseTrace(trace);
    QVERIFY2(d, d ? "" : d.error().message.c_str());
    const solver::PlaneDiagnostics& p = d->plane;
    const double R = trace.radius * 1e-3;
    auto exact = [](const solver::DiagnosticFigure& f, double expected) {
        return f.value && std::abs(*f.value - expected) <= 1e-9 && f.sigma && *f.sigma <= 1e-9;
    };
    QVERIFY(exact(p.radiusDeviationUm, truth.s0));
    QVERIFY(exact(p.centreOffsetUm[0], truth.sx));
    QVERIFY(exact(p.centreOffsetUm[1], truth.sy));
    QVERIFY(exact(p.squarenessUmPerM, 2 * truth.q / R));
    QVERIFY(exact(p.scaleMismatchUmPerM, 2 * truth.m / R));
    QVERIFY(exact(p.backlashUm[0], truth.bx));
    QVERIFY(exact(p.backlashUm[1], truth.by));
    QVERIFY(exact(p.servoMismatchUm, truth.g));
    if (feed)
        QVERIFY(exact(p.servoMismatchMs, -2 * truth.g / (feedMmPerMin / 60.0)));
    else
        QVERIFY(!p.servoMismatchMs.value && p.servoMismatchMs.reason.find("no feed") != std::string::npos);
    QVERIFY(p.residualRmsSUm < 1e-9 && p.residualRmsDUm < 1e-9);
    QCOMPARE(d->closedCircle, spanDeg >= 360);
}

void TestDiagnostics::recovery_data()
{
    QTest::addColumn<ServoMode>("mode");
    QTest::addColumn<TestPlane>("plane");
    QTest::addColumn<QString>("errors");
    QTest::addColumn<bool>("partial");
    QTest::addColumn<bool>("nominalTruth");
    QTest::addColumn<double>("noise");
    for (const ServoMode mode : {ServoMode::Actuators, ServoMode::CentralLeg}) {
        const char* m = mode == ServoMode::Actuators ? "actuators" : "central-leg";
        for (const TestPlane plane : {TestPlane::XY, TestPlane::YZ, TestPlane::ZX}) {
            for (const QString& errors : {u"backlash"_qs, u"lag"_qs, u"cyclic"_qs, u"all"_qs}) {
                if (errors == u"cyclic" && mode == ServoMode::CentralLeg)
                    continue;
                for (const bool partial : {false, true})
                    QTest::addRow("%s %s %s%s", m, model::planeName(plane), qPrintable(errors), partial ? " partial" : "")
                        << mode << plane << errors << partial << false << 0.5;
            }
            // The model alone: the nominal machine, little noise.
            QTest::addRow("%s %s all, nominal machine", m, model::planeName(plane)) << mode << plane << u"all"_qs << false << true << 0.1;
        }
    }
}

void TestDiagnostics::recovery()
{
    QFETCH(ServoMode, mode);
    QFETCH(TestPlane, plane);
    QFETCH(QString, errors);
    QFETCH(bool, partial);
    QFETCH(bool, nominalTruth);
    QFETCH(double, noise);
    Scenario s;
    s.mode = mode;
    s.plane = plane;
    s.errors = errorSet(errors, mode);
    s.noiseUm = noise;
    s.nominalTruth = nominalTruth;
    CircularTrace trace = simulate(s);
    if (partial)
        trace = cropped(trace, 20.0, 230.0);
    const solver::TraceDiagnostics d = diagnose(trace, mode);
    QCOMPARE(d.closedCircle, !partial);

    const int ref = d.lagReference;
    int seen = 0;
    QString why;
    for (int a = 0; a < 5; ++a) {
        const solver::AxisDiagnostics& axis = d.axes[static_cast<std::size_t>(a)];
        const auto i = static_cast<Eigen::Index>(a);
        QVERIFY2(within(axis.backlash, s.errors.backlash[i], kBacklashTolerance, why, QString::fromStdString(axis.name) + u" backlash"_qs),
                 qPrintable(why));
        QVERIFY2(within(axis.lagMs, s.errors.lagMs[i] - s.errors.lagMs[ref], kLagTolerance, why, QString::fromStdString(axis.name) + u" lag"_qs),
                 qPrintable(why));
        if (axis.cyclicApplies)
            QVERIFY2(within(axis.cyclicUm, std::abs(s.errors.cyclicSinUm[i]), kCyclicTolerance, why,
                            QString::fromStdString(axis.name) + u" cyclic"_qs),
                     qPrintable(why));
        // A null always says why.
        for (const auto* f : {&axis.backlash, &axis.lagMs})
            QVERIFY(f->value.has_value() != !f->reason.empty());
        seen += axis.backlash.value ? 1 : 0;
    }
    // The axes the controller moves in the test plane are seen, and on the horizontal circle
    // well enough that the tolerance, not 4σ, is what the figures are held to.
    if (plane == TestPlane::XY) {
        for (int a = 0; a < (mode == ServoMode::Actuators ? 3 : 2); ++a) {
            const solver::AxisDiagnostics& axis = d.axes[static_cast<std::size_t>(a)];
            QVERIFY2(axis.backlash.value && *axis.backlash.sigma < kBacklashTolerance / 3, axis.name.c_str());
            QVERIFY2(axis.lagMs.value && *axis.lagMs.sigma < kLagTolerance / 3, axis.name.c_str());
            if (axis.cyclicApplies)
                QVERIFY2(axis.cyclicUm.value && *axis.cyclicUm.sigma < kCyclicTolerance / 3, axis.name.c_str());
        }
    } else if (mode == ServoMode::Actuators) {
        QCOMPARE(seen, 5); // off the axis every one of the five moves the tip radially
    } else {
        QVERIFY(seen >= 2);
    }
    if (nominalTruth) {
        // Without geometric errors the model is the simulation's own: every figure separated on
        // the circle comes back within the tolerance.
        for (const solver::AxisDiagnostics& axis : d.axes) {
            const auto i = static_cast<Eigen::Index>(&axis - d.axes.data());
            if (axis.backlash.value && *axis.backlash.sigma < kBacklashTolerance / 3)
                QVERIFY2(std::abs(*axis.backlash.value - s.errors.backlash[i]) <= kBacklashTolerance, axis.name.c_str());
            if (axis.lagMs.value && *axis.lagMs.sigma < kLagTolerance / 3)
                QVERIFY2(std::abs(*axis.lagMs.value - (s.errors.lagMs[i] - s.errors.lagMs[ref])) <= kLagTolerance, axis.name.c_str());
        }
    }
    // Residuals at the noise level: S and D average two readings of uniform ±a noise.
    const double noiseRms = noise / std::sqrt(3.0) / std::sqrt(2.0);
    QVERIFY2(d.residualRmsDUm < 1.3 * noiseRms + 0.05, qPrintable(QString::number(d.residualRmsDUm)));
    QVERIFY2(d.residualRmsSUm < 1.3 * noiseRms + 0.05, qPrintable(QString::number(d.residualRmsSUm)));
}

void TestDiagnostics::sigmaCoversTheTruth()
{
    // Over many noise seeds the truth lies within 4σ of every figure, and σ is the scatter the
    // estimates really have (neither ten times too small nor too large).
    constexpr int kSeeds = 24;
    Scenario s;
    s.errors = errorSet(u"all"_qs, ServoMode::Actuators);
    std::vector<std::vector<double>> estimates(9);
    std::vector<double> meanSigma(9, 0.0);
    for (int seed = 1; seed <= kSeeds; ++seed) {
        s.seed = static_cast<std::uint64_t>(seed);
        const auto d = diagnose(simulate(s), ServoMode::Actuators);
        for (int a = 0; a < 3; ++a) {
            const auto& axis = d.axes[static_cast<std::size_t>(a)];
            const auto i = static_cast<Eigen::Index>(a);
            const std::array<std::pair<const solver::DiagnosticFigure*, double>, 3> figures{
                {{&axis.backlash, s.errors.backlash[i]},
                 {&axis.lagMs, s.errors.lagMs[i] - s.errors.lagMs[0]},
                 {&axis.cyclicUm, std::abs(s.errors.cyclicSinUm[i])}}};
            for (std::size_t k = 0; k < 3; ++k) {
                const auto& [f, truth] = figures[k];
                QVERIFY(f->value);
                if (a == 0 && k == 1)
                    continue; // the reference: 0 ± 0 by definition
                QVERIFY2(std::abs(*f->value - truth) <= 4 * *f->sigma,
                         qPrintable(QStringLiteral("seed %1 axis %2 figure %3: %4 ± %5, truth %6")
                                        .arg(seed).arg(a).arg(k).arg(*f->value).arg(*f->sigma).arg(truth)));
                estimates[3 * static_cast<std::size_t>(a) + k].push_back(*f->value);
                meanSigma[3 * static_cast<std::size_t>(a) + k] += *f->sigma / kSeeds;
            }
        }
    }
    for (std::size_t j = 0; j < estimates.size(); ++j) {
        if (estimates[j].empty())
            continue;
        double mean = 0, var = 0;
        for (double v : estimates[j])
            mean += v / static_cast<double>(estimates[j].size());
        for (double v : estimates[j])
            var += (v - mean) * (v - mean) / static_cast<double>(estimates[j].size() - 1);
        const double ratio = std::sqrt(var) / meanSigma[j];
        // The systematic part (geometry of the true machine) is not noise; σ may exceed the
        // scatter a little, it must not fall short of it by much.
        QVERIFY2(ratio > 0.3 && ratio < 2.0, qPrintable(QStringLiteral("figure %1: scatter/σ = %2").arg(j).arg(ratio)));
    }
}

void TestDiagnostics::nullsWhereTheTestCannotSee()
{
    // The vertical tool on the horizontal circle about the machine axis: the wrist hardly moves
    // the tip radially and θ5 stays put; only d1, d2, d3 are seen.
    Scenario s;
    s.errors = errorSet(u"all"_qs, ServoMode::Actuators);
    const auto d = diagnose(simulate(s), ServoMode::Actuators);
    for (int a = 0; a < 3; ++a) {
        QVERIFY(d.axes[static_cast<std::size_t>(a)].backlash.value);
        QVERIFY(d.axes[static_cast<std::size_t>(a)].cyclicApplies);
    }
    for (int a = 3; a < 5; ++a) {
        const auto& axis = d.axes[static_cast<std::size_t>(a)];
        QVERIFY(axis.angle);
        QVERIFY(!axis.cyclicApplies);
        QVERIFY(!axis.backlash.value && !axis.backlash.sigma && !axis.backlash.reason.empty());
        QVERIFY(!axis.lagMs.value && !axis.lagMs.reason.empty());
    }
    QVERIFY2(d.axes[3].backlash.reason.starts_with("no reversal"), d.axes[3].backlash.reason.c_str());
    QVERIFY2(d.axes[3].lagMs.reason.starts_with("no sensitivity"), d.axes[3].lagMs.reason.c_str());
    QVERIFY2(d.axes[4].backlash.reason.find("commanded range") != std::string::npos, d.axes[4].backlash.reason.c_str());
    QCOMPARE(d.axes[0].name, std::string("d1"));
    QCOMPARE(d.axes[3].name, std::string("theta4"));
    QCOMPARE(*d.axes[0].lagMs.value, 0.0); // the reference

    // Central-leg mode on the same circle: t3 (the wrist centre's distance from the U joint)
    // is constant, and no axis has a cyclic term.
    s.mode = ServoMode::CentralLeg;
    s.errors = errorSet(u"all"_qs, ServoMode::CentralLeg);
    const auto c = diagnose(simulate(s), ServoMode::CentralLeg);
    QCOMPARE(c.axes[2].name, std::string("t3"));
    QVERIFY(!c.axes[2].backlash.value && c.axes[2].backlash.reason.find("commanded range") != std::string::npos);
    for (const auto& axis : c.axes)
        QVERIFY(!axis.cyclicApplies);
    QVERIFY(c.axes[0].angle && !c.axes[2].angle);
}

void TestDiagnostics::withoutFeed()
{
    // Backlash and cyclic errors act without a feed; the lags then are null with the reason,
    // the backlash still comes back.
    Scenario s;
    s.errors = errorSet(u"backlash"_qs, ServoMode::Actuators);
    s.errors.cyclicSinUm << 0.4, 0.0, 0.7;
    auto o = circleOptions(s);
    o.feedMmPerMin.reset();
    const model::Machine truth{model::MachineGeometry{}, solver::paperErrors(1)};
    const auto sim = solver::simulateCircle(truth, nullptr, o);
    QVERIFY(sim);
    QVERIFY(!sim->trace.feed);
    const auto d = diagnose(sim->trace, ServoMode::Actuators);
    for (int a = 0; a < 3; ++a) {
        const auto& axis = d.axes[static_cast<std::size_t>(a)];
        QVERIFY(!axis.lagMs.value);
        QVERIFY2(axis.lagMs.reason.find("no feed") != std::string::npos, axis.lagMs.reason.c_str());
        QVERIFY(axis.backlash.value);
        QVERIFY(std::abs(*axis.backlash.value - s.errors.backlash[a]) <= kBacklashTolerance);
        QVERIFY(std::abs(*axis.cyclicUm.value - s.errors.cyclicSinUm[a]) <= kCyclicTolerance);
    }
    QVERIFY(!d.plane.servoMismatchMs.value && d.plane.servoMismatchUm.value);
}

void TestDiagnostics::sensitivitiesMatchFiniteDifferences()
{
    // ρ_a = nᵀ ∂p/∂c_a (others held) and dc/dθ against central differences of the
    // kinematics: inverse kinematics along the circle, and forward kinematics through the
    // parallel legs for the actuators.
    const model::MachineGeometry g;
    const model::Machine nominal{g, {}};
    for (const ServoMode mode : {ServoMode::Actuators, ServoMode::CentralLeg}) {
        for (const TestPlane plane : {TestPlane::XY, TestPlane::YZ}) {
            const Eigen::Vector3d centre = plane == TestPlane::XY ? Eigen::Vector3d(0, 0, 1550) : Eigen::Vector3d(150, 0, 1700);
            const double radius = plane == TestPlane::XY ? 150 : 100;
            const double theta = 0.7;
            const auto state = solver::commandedAxes(g, plane, centre, radius, theta, mode);
            QVERIFY(state);
            auto axesAt = [&](double t) {
                const auto j = model::nominalInverseKinematics(g, solver::circlePoint(plane, centre, radius, t), Eigen::Vector3d::UnitZ());
                solver::AxisVector c = *j;
                if (mode == ServoMode::Actuators)
                    c.head<3>() = model::actuatorReadings(nominal, *j);
                return c;
            };
            const double h = 1e-6;
            const solver::AxisVector rate = (axesAt(theta + h) - axesAt(theta - h)) / (2 * h);
            QVERIFY2((rate - state->ratePerRad).cwiseAbs().maxCoeff() < 1e-5 * (1 + rate.cwiseAbs().maxCoeff()),
                     model::planeName(plane));
            const solver::AxisVector c0 = axesAt(theta);
            const auto [e1, e2] = solver::planeAxes(plane);
            const Eigen::Vector3d n = std::cos(theta) * e1 + std::sin(theta) * e2;
            auto tip = [&](const solver::AxisVector& c) {
                model::JointReadings r = c;
                if (mode == ServoMode::Actuators) {
                    // The actuators fix the central leg through the legs (parallel forward kinematics).
                    const auto j0 = model::nominalInverseKinematics(g, solver::circlePoint(plane, centre, radius, theta),
                                                                    Eigen::Vector3d::UnitZ());
                    const auto legs = model::parallelForwardKinematics(nominal, c.head<3>(), Eigen::Vector3d(j0->head<3>()), true);
                    r.head<3>() = legs->centralLeg;
                }
                return model::forwardKinematics(nominal, r).q;
            };
            for (int a = 0; a < 5; ++a) {
                const bool angle = solver::isAngleAxis(mode, a);
                const double step = angle ? 1e-6 : 1e-4; // rad, mm
                solver::AxisVector up = c0, down = c0;
                up[a] += step;
                down[a] -= step;
                const double dr = n.dot(tip(up) - tip(down)) / (2 * step); // mm per mm or per rad
                const double expected = angle ? dr * 1e3 * model::kRadPerArcsec : dr;
                QVERIFY2(std::abs(expected - state->radialSensitivity[a]) < 1e-5 * (1 + std::abs(expected)),
                         qPrintable(QStringLiteral("axis %1: %2 vs %3").arg(a).arg(state->radialSensitivity[a]).arg(expected)));
            }
        }
    }
}

void TestDiagnostics::axisEffectsRemoved()
{
    // The trace with the fitted axis effects removed (what the machine would draw once they
    // were fixed) diagnoses to no axis effect; each signature is one figure's share.
    Scenario s;
    s.errors = errorSet(u"all"_qs, ServoMode::Actuators);
    const auto d = diagnose(simulate(s), ServoMode::Actuators);
    QVERIFY(!d.signatures.empty());
    const solver::EffectSignature& all = d.signatures.back();
    QCOMPARE(all.name, std::string("all axis effects"));
    QCOMPARE(d.signatures.size(), std::size_t(3 + 2 + 3 + 1)); // backlash d1..d3, lag d2 d3, cyclic d1..d3, all
    QCOMPARE(d.signatures.front().name, std::string("backlash of d1"));
    const std::size_t n = d.gridDeg.size();
    for (std::size_t k = 0; k < n; ++k) {
        double sum = 0;
        for (std::size_t j = 0; j + 1 < d.signatures.size(); ++j)
            sum += d.signatures[j].ccw[k];
        QVERIFY(std::abs(sum - all.ccw[k]) < 1e-9);
    }
    CircularTrace fixed;
    fixed.feed = 1000.0;
    for (std::size_t k = 0; k < n; ++k) {
        fixed.samples.push_back({d.gridDeg[k], d.S[k] + d.D[k] - all.ccw[k], Direction::Ccw});
        fixed.samples.push_back({d.gridDeg[k], d.S[k] - d.D[k] - all.cw[k], Direction::Cw});
    }
    const auto again = diagnose(fixed, ServoMode::Actuators);
    for (int a = 0; a < 3; ++a) {
        const auto& axis = again.axes[static_cast<std::size_t>(a)];
        QVERIFY2(std::abs(*axis.backlash.value) < 0.1, axis.name.c_str());
        QVERIFY2(std::abs(*axis.lagMs.value) < 0.02, axis.name.c_str());
        QVERIFY2(*axis.cyclicUm.value < 0.05, axis.name.c_str());
    }
    QVERIFY(again.residualRmsDUm <= d.residualRmsDUm + 1e-9);
}

void TestDiagnostics::refusals_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("message");
    QTest::newRow("one direction") << u"ccw only"_qs << u"both directions"_qs;
    QTest::newRow("arc under 180°") << u"arc 170"_qs << u"at least 180°"_qs;
    QTest::newRow("sparse samples") << u"sparse"_qs << u"at most 5° apart"_qs;
    QTest::newRow("no radius") << u"radius"_qs << u"radius"_qs;
}

void TestDiagnostics::refusals()
{
    QFETCH(QString, kind);
    QFETCH(QString, message);
    const PlaneTruth truth;
    CircularTrace trace = cartesianTrace(truth, 0, 360, 1.0, TestPlane::XY, 600.0);
    if (kind == u"ccw only")
        std::erase_if(trace.samples, [](const auto& s) { return s.direction == Direction::Cw; });
    else if (kind == u"arc 170")
        trace = cartesianTrace(truth, 10, 170, 1.0, TestPlane::XY, 600.0);
    else if (kind == u"sparse")
        // 6° apart over an open arc of 300°: the grid would be interpolated over 6°.
        trace = cartesianTrace(truth, 0, 300, 6.0, TestPlane::XY, 600.0);
    else
        trace.radius = 0;
    const auto d = solver::diagnoseTrace(trace);
    QVERIFY(!d);
    QVERIFY2(QString::fromStdString(d.error().message).contains(message), d.error().message.c_str());
}

void TestDiagnostics::simulationRefusals()
{
    solver::CircleOptions o;
    o.axisErrors.lagMs[1] = 1.0;
    QVERIFY(o.validate().find("feed") != std::string::npos); // a lag without a feed
    o.feedMmPerMin = 1000;
    QVERIFY(o.validate().empty());
    o.mode = ServoMode::CentralLeg;
    o.axisErrors.cyclicSinUm[0] = 0.5;
    QVERIFY(o.validate().find("central leg") != std::string::npos);
    o.mode = ServoMode::Actuators;
    o.axisErrors.pitchMm = 0;
    QVERIFY(o.validate().find("pitch") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestDiagnostics)
#include "tst_diagnostics.moc"
