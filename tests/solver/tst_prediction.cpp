// The accuracy predicted before measuring (machine-io §2) against the Monte Carlo of the whole
// procedure (simulate, calibrate, compensated circular test), and the pose-count search.

#include "solver/MonteCarlo.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "solver/Prediction.h"

#include <QTest>

#include <cmath>

using namespace hc;

namespace {

struct Case {
    solver::PlanOptions plan;
    solver::NoiseOptions noise;
};

} // namespace

class TestPrediction final : public QObject {
    Q_OBJECT
private slots:
    void agreesWithMonteCarlo_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("points");
        QTest::addColumn<double>("noiseUm");
        QTest::addColumn<int>("noiseModel");
        QTest::newRow("paper 32, 0.5 µm uniform") << 0 << 32 << 0.5 << 0;
        QTest::newRow("optimal 40, 1 µm gaussian") << 1 << 40 << 1.0 << 1;
    }

    void agreesWithMonteCarlo()
    {
        QFETCH(int, kind);
        QFETCH(int, points);
        QFETCH(double, noiseUm);
        QFETCH(int, noiseModel);
        solver::MonteCarloOptions mc;
        mc.runs = 240;
        mc.threads = 2;
        mc.seed = 11;
        mc.plan.kind = kind == 0 ? solver::PlanKind::Paper : solver::PlanKind::Optimal;
        mc.plan.points = points;
        mc.noise.model = noiseModel == 0 ? solver::NoiseModel::Uniform : solver::NoiseModel::Gaussian;
        mc.noise.ballbarUm = mc.noise.actuatorUm = noiseUm;
        mc.circle.points = 72;
        const model::MachineGeometry g;
        const auto summary = solver::runMonteCarlo(g, mc);
        QCOMPARE(summary.failures, 0);
        QCOMPARE(summary.runs, mc.runs);

        const auto plan = solver::planMeasurements(g, mc.plan);
        QVERIFY(plan);
        solver::PredictionOptions o;
        o.noise = mc.noise;
        o.bounds = mc.bounds;
        o.circle = mc.circle;
        const auto predicted = solver::predictAccuracy(g, plan->readings, mc.plan.centre, o);
        QVERIFY2(predicted, predicted ? "" : predicted.error().message.c_str());
        qInfo("Monte Carlo (%d runs): G after median %.4f µm, p95 %.4f µm; predicted median %.4f µm, p95 %.4f µm",
              summary.runs, summary.gAfter.median, summary.gAfter.p95, predicted->gMedianUm, predicted->gP95Um);
        QCOMPARE(predicted->stage1Rank, 18);
        QCOMPARE(predicted->stage2Rank, 20);
        QVERIFY(std::abs(predicted->gMedianUm / summary.gAfter.median - 1) < 0.2);
        QVERIFY(std::abs(predicted->gP95Um / summary.gAfter.p95 - 1) < 0.2);
    }

    void noiseDominatesAndScales()
    {
        // Twice the noise: the noise part of G doubles; no noise: what remains is the part of
        // the errors the plan cannot identify, which the circle barely sees.
        const model::MachineGeometry g;
        solver::PlanOptions planOptions;
        const auto plan = solver::planMeasurements(g, planOptions);
        QVERIFY(plan);
        solver::PredictionOptions o;
        o.circle.points = 72;
        o.bounds = {0, 0};
        const auto half = solver::predictAccuracy(g, plan->readings, planOptions.centre, o);
        o.noise.ballbarUm = o.noise.actuatorUm = 1.0;
        const auto one = solver::predictAccuracy(g, plan->readings, planOptions.centre, o);
        QVERIFY(half && one);
        QVERIFY(std::abs(one->gMedianUm / half->gMedianUm - 2) < 1e-9); // same draws, linear in the noise
        o.noise.ballbarUm = o.noise.actuatorUm = 0.0;
        o.bounds = {};
        const auto errorsOnly = solver::predictAccuracy(g, plan->readings, planOptions.centre, o);
        QVERIFY(errorsOnly);
        qInfo("noise 0.5 µm: median %.4f µm; errors only (±25): median %.4f µm", half->gMedianUm, errorsOnly->gMedianUm);
        QVERIFY(errorsOnly->gMedianUm < 0.5 * half->gMedianUm);
    }

    void morePosesPredictLess()
    {
        const model::MachineGeometry g;
        solver::PredictionOptions o;
        o.circle.points = 72;
        solver::PlanOptions a, b;
        b.points = 128;
        const auto pa = solver::planMeasurements(g, a);
        const auto pb = solver::planMeasurements(g, b);
        QVERIFY(pa && pb);
        const auto ga = solver::predictAccuracy(g, pa->readings, a.centre, o);
        const auto gb = solver::predictAccuracy(g, pb->readings, b.centre, o);
        QVERIFY(ga && gb);
        QVERIFY(gb->gP95Um < 0.75 * ga->gP95Um);
    }

    void targetFindsTheSmallestPoseCount()
    {
        const model::MachineGeometry g;
        solver::PredictionOptions o;
        o.circle.points = 72;
        o.samples = 1000;
        solver::PlanOptions plan;
        const auto at60 = [&] {
            solver::PlanOptions p = plan;
            p.points = 60;
            const auto planned = solver::planMeasurements(g, p);
            return solver::predictAccuracy(g, planned->readings, p.centre, o)->gP95Um;
        }();
        const auto found = solver::smallestPlanForTarget(g, plan, o, at60);
        QVERIFY2(found, found ? "" : found.error().message.c_str());
        const int n = static_cast<int>(found->plan.poses.size());
        QVERIFY(n <= 60);
        QVERIFY(found->prediction.gP95Um <= at60);
        QVERIFY(found->evaluations <= 12);
        // One pose fewer misses the target (the search's answer is the smallest reaching it).
        solver::PlanOptions fewer = plan;
        fewer.points = n - 1;
        if (n > 20) {
            const auto planned = solver::planMeasurements(g, fewer);
            QVERIFY(planned);
            QVERIFY(solver::predictAccuracy(g, planned->readings, fewer.centre, o)->gP95Um > at60);
        }
        const auto impossible = solver::smallestPlanForTarget(g, plan, o, 1e-3);
        QVERIFY(!impossible);
        QVERIFY(impossible.error().message.find("more than 200 poses") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestPrediction)
#include "tst_prediction.moc"
