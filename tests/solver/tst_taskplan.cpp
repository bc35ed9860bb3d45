// The task plan (issue 14): poses chosen to minimise the predicted error on the circular test
// after calibration (I-optimal on the task, both stages), against the D-optimal plan.

#include "solver/MonteCarlo.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "solver/Prediction.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>

using namespace hc;

class TestTaskPlan final : public QObject {
    Q_OBJECT
private slots:
    void lowRankUpdatesAgreeWithScratch()
    {
        // The criterion kept by Sherman–Morrison / Woodbury updates through every exchange
        // equals the task variance recomputed from scratch with Prediction's pseudo-inverses.
        const model::MachineGeometry g;
        solver::PlanOptions o;
        o.kind = solver::PlanKind::Task;
        o.points = 32;
        QElapsedTimer timer;
        timer.start();
        const auto plan = solver::planMeasurements(g, o);
        QVERIFY2(plan, plan ? "" : plan.error().message.c_str());
        qInfo("task plan from %d candidates: %lld ms", o.candidates, static_cast<long long>(timer.elapsed()));
        QVERIFY(plan->task);
        QCOMPARE(static_cast<int>(plan->poses.size()), 32);
        const solver::TaskFigures& t = *plan->task;
        qInfo("criterion %.6g µm² (D-optimal start %.6g), %d exchanges in %d passes", t.criterionUm2, t.startCriterionUm2,
              t.exchanges, t.passes);
        QVERIFY(t.exchanges >= 20);
        QVERIFY(t.criterionUm2 < t.startCriterionUm2);
        const auto map = solver::circleTaskMap(g, o.task.circle);
        QVERIFY(map);
        const auto scratch = solver::taskVariance(g, plan->readings, o.centre, *map, o.task.noise, o.task.bounds);
        QVERIFY(scratch);
        qInfo("from scratch %.12g µm², low-rank %.12g µm² (relative %.2e); unidentified part %.3g µm²", scratch->noiseUm2,
              t.criterionUm2, std::abs(t.criterionUm2 / scratch->noiseUm2 - 1), scratch->unidentifiedUm2);
        QVERIFY(std::abs(t.criterionUm2 / scratch->noiseUm2 - 1) < 1e-9);
        QCOMPARE(scratch->stage1Rank, 18);
        QCOMPARE(scratch->stage2Rank, 20);
        // The unidentifiable directions: after compensation the task sees them hardly at all
        // (±25 arcsec/µm errors against ±0.5 µm noise), so dropping them from the criterion
        // changes no comparison.
        QVERIFY(scratch->unidentifiedUm2 < 0.05 * scratch->noiseUm2);
    }

    void predictedBelowDOptimal()
    {
        const model::MachineGeometry g;
        solver::PlanOptions o;
        o.points = 32;
        o.kind = solver::PlanKind::Optimal;
        const auto optimal = solver::planMeasurements(g, o);
        o.kind = solver::PlanKind::Task;
        const auto task = solver::planMeasurements(g, o);
        QVERIFY(optimal && task && task->task);
        solver::PredictionOptions p;
        p.circle = o.task.circle;
        const auto po = solver::predictAccuracy(g, optimal->readings, o.centre, p);
        const auto pt = solver::predictAccuracy(g, task->readings, o.centre, p);
        QVERIFY(po && pt);
        qInfo("predicted G after p95: D-optimal %.4f µm, task %.4f µm (median %.4f / %.4f)", po->gP95Um, pt->gP95Um, po->gMedianUm,
              pt->gMedianUm);
        QCOMPARE(task->task->gP95Um, pt->gP95Um);
        QVERIFY(pt->gP95Um < 0.8 * po->gP95Um);
        // The observability of the task plan is still reported.
        QCOMPARE(task->indices.rank, 18);
    }

    void monteCarloConfirms()
    {
        const model::MachineGeometry g;
        solver::MonteCarloOptions mc;
        mc.runs = 200;
        mc.threads = 2;
        mc.seed = 5;
        mc.plan.points = 32;
        mc.circle.points = 72;
        mc.plan.kind = solver::PlanKind::Optimal;
        const auto optimal = solver::runMonteCarlo(g, mc);
        mc.plan.kind = solver::PlanKind::Task;
        const auto task = solver::runMonteCarlo(g, mc);
        QCOMPARE(optimal.failures, 0);
        QCOMPARE(task.failures, 0);
        QCOMPARE(task.runs, mc.runs);
        qInfo("Monte Carlo (%d runs) G after: D-optimal median %.4f p95 %.4f µm; task median %.4f p95 %.4f µm", mc.runs,
              optimal.gAfter.median, optimal.gAfter.p95, task.gAfter.median, task.gAfter.p95);
        QVERIFY(task.gAfter.p95 < 0.85 * optimal.gAfter.p95);
        QVERIFY(task.gAfter.median < optimal.gAfter.median);
    }
};

QTEST_GUILESS_MAIN(TestTaskPlan)
#include "tst_taskplan.moc"
