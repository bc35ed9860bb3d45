// The task plan (issue 14): poses chosen to minimise the predicted error on the circular test
// after calibration (I-optimal on the task, both stages), against the D-optimal plan.

#include "solver/MonteCarlo.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "solver/Prediction.h"
#include "solver/ToolPathCompensation.h"
#include "storage/ToolPathFile.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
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
        // The continuous refinement after the exchange over the pool: it moved poses and lowered
        // the criterion (measured: 0.01192 → 0.01057 µm²), and every pose is still on its bar's
        // sphere, on the upper hemisphere, within the tilt limit and the machine's limits.
        qInfo("pool's plan %.6g µm², refined %.6g µm² by %d moves in %d rounds", t.poolCriterionUm2, t.criterionUm2, t.refinedMoves,
              t.refineRounds);
        QVERIFY(t.refinedMoves > 0);
        QVERIFY(t.criterionUm2 < 0.95 * t.poolCriterionUm2);
        QVERIFY(t.poolCriterionUm2 < t.startCriterionUm2);
        const model::Machine nominal{g, {}};
        for (std::size_t k = 0; k < plan->poses.size(); ++k) {
            const solver::TargetPose& p = plan->poses[k];
            QVERIFY(std::abs((p.q - o.centre).norm() - plan->barLengths[k]) < 1e-9);
            QCOMPARE(plan->barLengths[k], o.radius);
            QVERIFY(p.q.z() >= o.centre.z() - 1e-9);
            QVERIFY(std::acos(std::clamp(p.w.normalized().z(), -1.0, 1.0)) <= o.tiltLimitDeg * model::kRadPerDeg + 1e-9);
            QVERIFY(model::checkLimits(g, plan->readings[k], model::actuatorReadings(nominal, plan->readings[k])).empty());
            const model::ToolPose tip = model::forwardKinematics(nominal, plan->readings[k]);
            QVERIFY((tip.q - p.q).norm() < 1e-6);
        }
        // Without the refinement the plan is the pool's, with the same criterion.
        o.task.refineRounds = 0;
        const auto pooled = solver::planMeasurements(g, o);
        QVERIFY(pooled && pooled->task);
        QCOMPARE(pooled->task->refinedMoves, 0);
        QVERIFY(std::abs(pooled->task->criterionUm2 / t.poolCriterionUm2 - 1) < 1e-12);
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

    void criterionBound()
    {
        // The certified lower bound of the criterion over every 32-pose plan from the pool (the
        // joint estimate of both stages, weights relaxed): the task plan is above it and close
        // to it, the D-optimal plan far above; the relaxation converged.
        const model::MachineGeometry g;
        solver::PlanOptions o;
        o.points = 32;
        const auto bound = solver::taskCriterionBound(g, o);
        QVERIFY2(bound, bound ? "" : bound.error().message.c_str());
        o.kind = solver::PlanKind::Task;
        const auto task = solver::planMeasurements(g, o);
        o.kind = solver::PlanKind::Optimal;
        const auto optimal = solver::planMeasurements(g, o);
        QVERIFY(task && task->task && optimal);
        const auto map = solver::circleTaskMap(g, o.task.circle);
        QVERIFY(map);
        const auto vo = solver::taskVariance(g, optimal->readings, o.centre, *map, o.task.noise);
        QVERIFY(vo);
        qInfo("bound %.6f (relaxed %.6f, %d iterations, %d candidates carry it) µm²; task plan %.6f, D-optimal %.6f µm²",
              bound->lowerUm2, bound->relaxedUm2, bound->iterations, bound->support, task->task->criterionUm2, vo->noiseUm2);
        QVERIFY(bound->lowerUm2 > 0);
        QVERIFY(bound->lowerUm2 <= bound->relaxedUm2);
        QVERIFY(bound->relaxedUm2 <= 1.001 * bound->lowerUm2);
        QVERIFY(bound->iterations < 2000);
        QVERIFY(bound->support >= 32); // more candidates than poses share the relaxed optimum
        // The bound holds for plans from the pool: the exchange's plan is above it and close; the
        // refinement leaves the pool (poses moved on the sphere) and may go below it (measured:
        // 0.944 of it).
        qInfo("pool's plan %.3f x the bound, refined %.3f x", task->task->poolCriterionUm2 / bound->lowerUm2,
              task->task->criterionUm2 / bound->lowerUm2);
        QVERIFY(task->task->poolCriterionUm2 >= bound->lowerUm2);
        QVERIFY(task->task->poolCriterionUm2 < 1.10 * bound->lowerUm2);
        QVERIFY(task->task->criterionUm2 < bound->lowerUm2);
        QVERIFY(vo->noiseUm2 > 1.5 * bound->lowerUm2);
        // Fewer poses: the relaxation scales as 1 / points exactly (M(w) is linear in w).
        o.points = 64;
        const auto twice = solver::taskCriterionBound(g, o);
        QVERIFY(twice);
        QVERIFY(std::abs(twice->relaxedUm2 * 2 / bound->relaxedUm2 - 1) < 0.002);
        o.task.noise.actuatorUm = 0;
        QVERIFY(!solver::taskCriterionBound(g, o));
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
        // The linearised prediction agrees with the Monte Carlo (the same ±0.5 µm uniform noise,
        // a noise-free verification circle) to 20 % for both plans.
        QVERIFY(task.plan.task);
        solver::PredictionOptions p;
        p.noise = mc.noise;
        p.bounds = mc.bounds;
        const auto po = solver::predictAccuracy(g, optimal.plan.readings, mc.plan.centre, p);
        QVERIFY(po);
        qInfo("predicted G after median / p95: D-optimal %.4f / %.4f µm, task %.4f / %.4f µm", po->gMedianUm, po->gP95Um,
              task.plan.task->gMedianUm, task.plan.task->gP95Um);
        QVERIFY(std::abs(task.gAfter.p95 / task.plan.task->gP95Um - 1) < 0.2);
        QVERIFY(std::abs(task.gAfter.median / task.plan.task->gMedianUm - 1) < 0.2);
        QVERIFY(std::abs(optimal.gAfter.p95 / po->gP95Um - 1) < 0.2);
        QVERIFY(std::abs(optimal.gAfter.median / po->gMedianUm - 1) < 0.2);
    }

    void boxTaskImprovesTheBox()
    {
        // A work box with a tilt range: the box task plan lowers the rigid-aligned 3-D tool-tip
        // error over the box (criterion and predicted p95 of the largest error) against the
        // D-optimal plan, and its reported figures are those of the box.
        const model::MachineGeometry g;
        solver::TaskRegion box;
        box.kind = solver::TaskRegion::Kind::Box;
        box.boxMin = Eigen::Vector3d(-120, -120, 1500);
        box.boxMax = Eigen::Vector3d(120, 120, 1650);
        box.boxTiltDeg = 20;
        box.samples = 200;
        const auto poses = solver::taskRegionPoses(g, box);
        QVERIFY2(poses, poses ? "" : poses.error().message.c_str());
        QVERIFY(poses->size() >= 150);
        for (const auto& p : *poses) {
            QVERIFY((p.q.array() >= box.boxMin.array()).all() && (p.q.array() <= box.boxMax.array()).all());
            QVERIFY(std::acos(p.w.z()) <= 20 * model::kRadPerDeg + 1e-12);
        }
        const auto map = solver::rigidTaskMap(g, *poses);
        QVERIFY(map);
        QCOMPARE(map->rows(), static_cast<Eigen::Index>(3 * poses->size()));
        // The best rigid set-up is removed: every column is orthogonal to a rigid motion of the
        // poses (translation and rotation about any point), and not all columns vanish.
        Eigen::VectorXd rigid(map->rows());
        const Eigen::Vector3d t(1, -2, 0.5), omega(0.3, 0.1, -0.7), pivot(10, 20, 1500);
        for (std::size_t k = 0; k < poses->size(); ++k)
            rigid.segment<3>(3 * static_cast<Eigen::Index>(k)) = t + omega.cross((*poses)[k].q - pivot);
        QVERIFY((rigid.transpose() * *map).cwiseAbs().maxCoeff() < 1e-8 * rigid.norm() * map->norm());
        QVERIFY(map->norm() > 1);
        solver::PlanOptions o;
        o.points = 32;
        o.kind = solver::PlanKind::Optimal;
        const auto optimal = solver::planMeasurements(g, o);
        o.kind = solver::PlanKind::Task;
        o.task.regions = {box};
        const auto task = solver::planMeasurements(g, o);
        QVERIFY2(optimal && task && task->task, task ? "" : task.error().message.c_str());
        QCOMPARE(static_cast<int>(task->task->regions.size()), 1);
        const solver::TaskRegionFigures& f = task->task->regions.front();
        QCOMPARE(f.poses, static_cast<int>(poses->size()));
        const auto vo = solver::taskVariance(g, optimal->readings, o.centre, *map, o.task.noise);
        const auto vt = solver::taskVariance(g, task->readings, o.centre, *map, o.task.noise);
        QVERIFY(vo && vt);
        const solver::PredictionOptions p;
        const auto po = solver::predictRigidError(g, optimal->readings, o.centre, *map, p);
        const auto pt = solver::predictRigidError(g, task->readings, o.centre, *map, p);
        QVERIFY(po && pt);
        qInfo("box (%d poses, tilt <= 20 deg): mean 3-D variance D-optimal %.4f, task %.4f um^2; largest rigid-aligned error "
              "median / p95 D-optimal %.3f / %.3f, task %.3f / %.3f um",
              f.poses, 3 * vo->noiseUm2, 3 * vt->noiseUm2, po->medianUm, po->p95Um, pt->medianUm, pt->p95Um);
        QVERIFY(std::abs(f.criterionUm2 / (3 * vt->noiseUm2) - 1) < 1e-9);
        QVERIFY(std::abs(task->task->criterionUm2 / f.criterionUm2 - 1) < 1e-9); // one region: the criterion is its own
        QCOMPARE(f.p95Um, pt->p95Um);
        // A large box is close to a generic criterion: the gain is smaller than on the circle
        // (measured: −8 % in the mean variance, −3 % in the p95), but it is there.
        QVERIFY(vt->noiseUm2 < 0.95 * vo->noiseUm2);
        QVERIFY(pt->p95Um < po->p95Um);
        // Why not more: no 32-pose plan from the pool does much better than D-optimal on this box
        // (the certified bound is within 20 % of its criterion); the task plan is close to it.
        const auto bound = solver::taskCriterionBound(g, o);
        QVERIFY2(bound, bound ? "" : bound.error().message.c_str());
        qInfo("box bound %.4f um^2 (3-D, per pose): D-optimal %.3f x, task %.3f x", bound->lowerUm2, 3 * vo->noiseUm2 / bound->lowerUm2,
              3 * vt->noiseUm2 / bound->lowerUm2);
        qInfo("box: pool's plan %.3f x the bound, refined %.3f x", task->task->poolCriterionUm2 / bound->lowerUm2,
              3 * vt->noiseUm2 / bound->lowerUm2);
        QVERIFY(task->task->poolCriterionUm2 >= bound->lowerUm2);
        QVERIFY(task->task->poolCriterionUm2 < 1.10 * bound->lowerUm2);
        QVERIFY(3 * vt->noiseUm2 <= task->task->poolCriterionUm2 * (1 + 1e-9));
        QVERIFY(3 * vo->noiseUm2 < 1.20 * bound->lowerUm2);
        // Without the tilt the box is closer to the circle's case: more to gain, and gained.
        o.task.regions.front().boxTiltDeg = 0;
        const auto flat = solver::planMeasurements(g, o);
        const auto flatBound = solver::taskCriterionBound(g, o);
        const auto flatPoses = solver::taskRegionPoses(g, o.task.regions.front());
        QVERIFY(flat && flat->task && flatBound && flatPoses);
        const auto flatMap = solver::rigidTaskMap(g, *flatPoses);
        QVERIFY(flatMap);
        const auto fo = solver::taskVariance(g, optimal->readings, o.centre, *flatMap, o.task.noise);
        QVERIFY(fo);
        qInfo("flat box: bound %.4f, D-optimal %.4f, task %.4f um^2", flatBound->lowerUm2, 3 * fo->noiseUm2, flat->task->criterionUm2);
        QVERIFY(flat->task->poolCriterionUm2 >= flatBound->lowerUm2);
        QVERIFY(flat->task->criterionUm2 <= flat->task->poolCriterionUm2 * (1 + 1e-9));
        QVERIFY(flat->task->criterionUm2 < 0.80 * 3 * fo->noiseUm2);
    }

    void weightsChangeTheChoice()
    {
        // The circular test and a box far from it: weighting one or the other chooses other
        // poses, and each region's figure is better in the plan that weights it.
        const model::MachineGeometry g;
        solver::TaskRegion circle, box;
        box.kind = solver::TaskRegion::Kind::Box;
        box.boxMin = Eigen::Vector3d(-150, -150, 1600);
        box.boxMax = Eigen::Vector3d(150, 150, 1650);
        box.boxTiltDeg = 25;
        box.samples = 120;
        solver::PlanOptions o;
        o.points = 32;
        o.kind = solver::PlanKind::Task;
        circle.weight = 1;
        box.weight = 0.02;
        o.task.regions = {circle, box};
        const auto circleHeavy = solver::planMeasurements(g, o);
        o.task.regions[0].weight = 0.02;
        o.task.regions[1].weight = 1;
        const auto boxHeavy = solver::planMeasurements(g, o);
        QVERIFY(circleHeavy && boxHeavy && circleHeavy->task && boxHeavy->task);
        QCOMPARE(static_cast<int>(circleHeavy->task->regions.size()), 2);
        int same = 0;
        for (const auto& a : circleHeavy->poses)
            for (const auto& b : boxHeavy->poses)
                same += (a.q - b.q).norm() < 1e-9 && (a.w - b.w).norm() < 1e-12;
        const auto& ch = circleHeavy->task->regions;
        const auto& bh = boxHeavy->task->regions;
        qInfo("circle-heavy: circle %.4f box %.4f um^2; box-heavy: circle %.4f box %.4f um^2; %d poses in common", ch[0].criterionUm2,
              ch[1].criterionUm2, bh[0].criterionUm2, bh[1].criterionUm2, same);
        QVERIFY(same < 28);
        QVERIFY(ch[0].criterionUm2 < bh[0].criterionUm2);
        QVERIFY(bh[1].criterionUm2 < ch[1].criterionUm2);
        // The weighted criterion is the weighted mean of the regions' criteria.
        QVERIFY(std::abs(circleHeavy->task->criterionUm2 - (ch[0].criterionUm2 + 0.02 * ch[1].criterionUm2) / 1.02)
                < 1e-9 * circleHeavy->task->criterionUm2);
    }

    void toolPathRegion()
    {
        // A tool path file (a contour in the work-piece frame, read by storage) as the task:
        // sampled to at most `samples` poses, its rigid-aligned error falls against D-optimal.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("contour.csv"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n");
            for (int k = 0; k < 1000; ++k) {
                const double t = 2 * std::numbers::pi * k / 1000.0;
                const double tilt = 0.2 * std::sin(3 * t);
                f.write(QStringLiteral("%1,%2,%3,%4,0,%5,800\n")
                            .arg(100 * std::cos(t), 0, 'f', 4)
                            .arg(60 * std::sin(2 * t), 0, 'f', 4)
                            .arg(20 * std::sin(t), 0, 'f', 4)
                            .arg(std::sin(tilt), 0, 'f', 6)
                            .arg(-std::cos(tilt), 0, 'f', 6)
                            .toUtf8());
            }
        }
        solver::WorkpieceFrame frame;
        frame.origin = Eigen::Vector3d(0, 0, 1560);
        solver::TaskRegion region;
        region.kind = solver::TaskRegion::Kind::Poses;
        region.samples = 250;
        const auto info = storage::readToolPath(path, [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
            if (item.kind == model::ToolPathItem::Kind::Point)
                region.poses.push_back(solver::TargetPose{frame.toFrameA(item.position), frame.approach(item.toolVector)});
            return {};
        });
        QVERIFY(info);
        QCOMPARE(static_cast<int>(region.poses.size()), 1000);
        const auto poses = solver::taskRegionPoses(g(), region);
        QVERIFY(poses);
        QCOMPARE(static_cast<int>(poses->size()), 250);
        solver::PlanOptions o;
        o.points = 32;
        o.kind = solver::PlanKind::Optimal;
        const auto optimal = solver::planMeasurements(g(), o);
        o.kind = solver::PlanKind::Task;
        o.task.regions = {region};
        const auto task = solver::planMeasurements(g(), o);
        QVERIFY2(optimal && task && task->task, task ? "" : task.error().message.c_str());
        const auto map = solver::rigidTaskMap(g(), *poses);
        QVERIFY(map);
        const auto vo = solver::taskVariance(g(), optimal->readings, o.centre, *map, o.task.noise);
        QVERIFY(vo);
        const auto& f = task->task->regions.front();
        qInfo("tool path (%d of 1000 points): mean 3-D variance D-optimal %.4f, task %.4f um^2; task p95 %.3f um", f.poses,
              3 * vo->noiseUm2, f.criterionUm2, f.p95Um);
        QCOMPARE(f.poses, 250);
        QVERIFY(f.criterionUm2 < 0.8 * 3 * vo->noiseUm2);
    }

private:
    static const model::MachineGeometry& g()
    {
        static const model::MachineGeometry geometry;
        return geometry;
    }
};

QTEST_GUILESS_MAIN(TestTaskPlan)
#include "tst_taskplan.moc"
