// Plans on several ball-bars (issue 9): a QC10 ships 100, 150 and 300 mm bars; the optimal and
// task plans draw candidates on each bar's sphere and keep the plan across the bars only where it
// predicts a better G than the best plan on one bar.

#include "solver/MonteCarlo.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "solver/Identification.h"
#include "solver/Prediction.h"
#include "solver/Prototype.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>
#include <set>

using namespace hc;

namespace {

/// The kept plan follows the rule and its poses lie on the bars they are given, within limits.
void checkPlan(const model::MachineGeometry& g, const solver::PlanOptions& o, const solver::MeasurementPlan& plan)
{
    QVERIFY(plan.bars);
    const solver::BarChoice& c = *plan.bars;
    QCOMPARE(c.offeredMm, solver::planBars(o));
    QCOMPARE(plan.barLengths.size(), plan.poses.size());
    QCOMPARE(static_cast<int>(plan.poses.size()), o.points);
    std::set<double> used;
    const model::Machine nominal{g, {}};
    for (std::size_t k = 0; k < plan.poses.size(); ++k) {
        used.insert(plan.barLengths[k]);
        QVERIFY(std::find(c.offeredMm.begin(), c.offeredMm.end(), plan.barLengths[k]) != c.offeredMm.end());
        QVERIFY(std::abs((plan.poses[k].q - o.centre).norm() - plan.barLengths[k]) < 1e-9);
        const model::ToolPose tip = model::forwardKinematics(nominal, plan.readings[k]);
        QVERIFY(std::abs((tip.q - o.centre).norm() - plan.barLengths[k]) < 1e-6);
        QVERIFY(model::checkLimits(g, plan.readings[k], model::actuatorReadings(nominal, plan.readings[k])).empty());
    }
    // Both figures are the prediction of the plans they name; the kept one is the better.
    solver::PredictionOptions p;
    p.noise = o.task.noise;
    p.bounds = o.task.bounds;
    const auto kept = solver::predictAccuracy(g, plan.readings, o.centre, p);
    QVERIFY(kept);
    if (c.multiBar) {
        QVERIFY(c.multiGP95Um < c.singleGP95Um);
        QCOMPARE(kept->gP95Um, c.multiGP95Um);
    } else {
        QVERIFY(c.singleGP95Um <= c.multiGP95Um);
        QCOMPARE(kept->gP95Um, c.singleGP95Um);
        QCOMPARE(used.size(), std::size_t{1});
        QCOMPARE(*used.begin(), c.singleBarMm);
    }
}

} // namespace

class TestBarPlan final : public QObject {
    Q_OBJECT
private slots:
    void singleBarIsUnchanged()
    {
        // One bar (or none) is the plan of before: the same poses on `radius`.
        const model::MachineGeometry g;
        solver::PlanOptions o;
        o.kind = solver::PlanKind::Optimal;
        o.points = 24;
        o.candidates = 400;
        const auto plain = solver::planMeasurements(g, o);
        QVERIFY(plain);
        QVERIFY(!plain->bars);
        QCOMPARE(plain->barLengths, std::vector<double>(24, 150.0));
        o.bars = {150.0};
        const auto one = solver::planMeasurements(g, o);
        QVERIFY(one);
        QVERIFY(!one->bars);
        for (std::size_t k = 0; k < one->poses.size(); ++k)
            QVERIFY(one->poses[k].q == plain->poses[k].q && one->poses[k].w == plain->poses[k].w);
        o.bars = {300.0};
        const auto other = solver::planMeasurements(g, o);
        QVERIFY(other);
        QCOMPARE(other->barLengths, std::vector<double>(24, 300.0));
    }

    void validation()
    {
        solver::PlanOptions o;
        o.bars = {100, 150};
        QVERIFY(!o.validate().empty()); // the paper plan lies on one sphere
        o.bars = {150, 150};
        QVERIFY(o.validate().empty());  // one distinct bar
        o.kind = solver::PlanKind::Optimal;
        o.bars = {100, -5};
        QVERIFY(!o.validate().empty());
        o.bars = {100, 1500};
        QVERIFY(!o.validate().empty());
    }

    void optimalAcrossBars_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("points");
        QTest::addColumn<int>("refineRounds");
        const int rounds = solver::TaskOptions{}.refineRounds;
        QTest::newRow("optimal 32") << static_cast<int>(solver::PlanKind::Optimal) << 32 << rounds;
        QTest::newRow("optimal 60") << static_cast<int>(solver::PlanKind::Optimal) << 60 << rounds;
        QTest::newRow("task 32") << static_cast<int>(solver::PlanKind::Task) << 32 << rounds;
        QTest::newRow("task 32, the pool's plan") << static_cast<int>(solver::PlanKind::Task) << 32 << 0;
    }

    void optimalAcrossBars()
    {
        QFETCH(int, kind);
        QFETCH(int, points);
        QFETCH(int, refineRounds);
        const model::MachineGeometry g;
        solver::PlanOptions o;
        o.kind = static_cast<solver::PlanKind>(kind);
        o.points = points;
        o.task.refineRounds = refineRounds;
        o.candidates = 600;
        o.bars = {300, 100, 150};
        QElapsedTimer timer;
        timer.start();
        const auto plan = solver::planMeasurements(g, o);
        QVERIFY2(plan, plan ? "" : plan.error().message.c_str());
        const solver::BarChoice& c = *plan->bars;
        std::map<double, int> perBar;
        for (const double b : plan->barLengths)
            ++perBar[b];
        QString split;
        for (const auto& [b, n] : perBar)
            split += QStringLiteral(" %1 mm: %2").arg(b).arg(n);
        qInfo("%lld ms; best single bar %g mm: G p95 %.4g µm; across the bars: %.4g µm; kept %s;%s",
              static_cast<long long>(timer.elapsed()), c.singleBarMm, c.singleGP95Um, c.multiGP95Um,
              c.multiBar ? "several" : "one", qPrintable(split));
        checkPlan(g, o, *plan);
        m_outcomes.insert(c.multiBar);
    }

    void mixedSessionIsCheckedPerBarAndCalibrates()
    {
        // A session on the 100 and 300 mm bars: the length check takes each pose's own bar (the
        // session's nominal alone refuses the 300 mm poses), and it calibrates on the absolute
        // lengths as any session.
        const model::MachineGeometry g;
        const model::Machine truth{g, solver::paperErrors(1)};
        const Eigen::Vector3d centre(0, 0, 1500);
        std::vector<solver::TargetPose> poses;
        std::vector<double> bars;
        for (const double bar : {100.0, 300.0}) {
            solver::PlanOptions p;
            p.kind = solver::PlanKind::Optimal;
            p.points = 24;
            p.candidates = 300;
            p.radius = bar;
            const auto plan = solver::planMeasurements(g, p);
            QVERIFY(plan);
            poses.insert(poses.end(), plan->poses.begin(), plan->poses.end());
            bars.insert(bars.end(), plan->barLengths.begin(), plan->barLengths.end());
        }
        auto session = solver::simulateSession(truth, centre, poses, {});
        QVERIFY(session);
        session->nominalLength = 100;
        const auto refused = solver::checkSession(*session, {});
        QVERIFY(refused);
        QCOMPARE(refused->kind, solver::Finding::Kind::LengthOff);
        QCOMPARE(refused->pose, 25); // the first 300 mm pose
        for (std::size_t k = 0; k < bars.size(); ++k)
            session->measurements[k].barNominalMm = bars[k];
        QVERIFY(!solver::checkSession(*session, {}));
        session->measurements[30].length += 6.0; // 6 mm off its own bar
        const auto off = solver::checkSession(*session, {});
        QVERIFY(off && off->kind == solver::Finding::Kind::LengthOff && off->pose == 31);
        QCOMPARE(off->reference, 300.0);
        session->measurements[30].length -= 6.0;
        const solver::CalibrationSummary summary = solver::calibrate(g, *session);
        QVERIFY2(summary.ok(), summary.message.c_str());
    }

    void monteCarloOnSeveralBars()
    {
        // A Monte Carlo run measures the plan it chose: with poses on several bars each simulated
        // length is judged against its own bar (it was judged against the session's median length
        // and every run failed), and the runs calibrate as well as the prediction says.
        const model::MachineGeometry g;
        solver::MonteCarloOptions mc;
        mc.runs = 40;
        mc.seed = 3;
        mc.plan.kind = solver::PlanKind::Optimal;
        mc.plan.points = 32;
        mc.plan.candidates = 300;
        mc.plan.bars = {100, 300};
        mc.plan.task.noise = mc.noise;
        mc.circle.points = 72;
        const solver::MonteCarloSummary s = solver::runMonteCarlo(g, mc);
        QVERIFY2(s.failures == 0, s.message.c_str());
        QCOMPARE(s.runs, mc.runs);
        QVERIFY(s.plan.bars);
        const std::set<double> used(s.plan.barLengths.begin(), s.plan.barLengths.end());
        qInfo("bars used %zu, kept %s; G after median %.3g p95 %.3g µm (predicted %.3g / %.3g)", used.size(),
              s.plan.bars->multiBar ? "several" : "one", s.gAfter.median, s.gAfter.p95,
              s.plan.bars->multiBar ? s.plan.bars->multiGMedianUm : s.plan.bars->singleGMedianUm,
              s.plan.bars->multiBar ? s.plan.bars->multiGP95Um : s.plan.bars->singleGP95Um);
        // 40 runs: the median within 30 % of the linearised prediction, far below G before.
        const double predicted = s.plan.bars->multiBar ? s.plan.bars->multiGMedianUm : s.plan.bars->singleGMedianUm;
        QVERIFY(std::abs(s.gAfter.median - predicted) < 0.3 * predicted);
        QVERIFY(s.gAfter.p95 < 0.2 * s.gBefore.median);
    }

    void bothOutcomesOccur()
    {
        // The rows above cover both choices (the D-optimal plans and the refined task plan stay on
        // the 300 mm bar, measured; the task plan from the pool alone gains by the short bars):
        // the choice is made, not fixed.
        QCOMPARE(m_outcomes.size(), std::size_t{2});
    }

private:
    std::set<bool> m_outcomes;
};

QTEST_GUILESS_MAIN(TestBarPlan)
#include "tst_barplan.moc"
