// The task plan's study (issue 14): where the predicted error on the task comes from, and how far
// the plans are from the certified lower bound of the criterion (solver::taskCriterionBound).
// Run: build/bin/hybridcal-study-taskplan [--points N] [--tilt-deg d] [--candidates N] [--seed N]
//      [--near N] [--box-tilt-deg d] [--bars 100,150,300] [--refine-rounds N] [--refine-step-deg d] [--no-bound 1]   (figures in README; not a test)
// --box-tilt-deg sets the task to tst_taskplan's work box (±120 × ±120 × 1500–1650 mm, 200 poses).

#include "solver/Planning.h"
#include "solver/Prediction.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

using namespace hc;
using Eigen::MatrixXd;

/// The circle's predicted G with each source alone, and its mean variance split by path.
void decompose(const char* name, const model::MachineGeometry& g, const solver::MeasurementPlan& plan, const solver::PlanOptions& o)
{
    solver::PredictionOptions p;
    p.noise = o.task.noise;
    p.bounds = o.task.bounds;
    p.circle = o.task.circle;
    const auto full = solver::predictAccuracy(g, plan.readings, o.centre, p);
    auto q = p;
    q.noise.actuatorUm = 0;
    const auto ballbar = solver::predictAccuracy(g, plan.readings, o.centre, q);
    q = p;
    q.noise.ballbarUm = 0;
    const auto actuators = solver::predictAccuracy(g, plan.readings, o.centre, q);
    const auto map = solver::circleTaskMap(g, o.task.circle);
    if (!full || !ballbar || !actuators || !map) {
        std::printf("%s: prediction failed\n", name);
        return;
    }
    const auto v = solver::taskVariance(g, plan.readings, o.centre, *map, p.noise, p.bounds);
    constexpr int P = model::kParameterCount, S1 = model::kStage1Count;
    MatrixXd serial = *map, legs = *map; // the circle's sensitivity to each stage's parameters
    serial.rightCols(P - S1).setZero();
    legs.leftCols(S1).setZero();
    const auto viaSerial = solver::propagateErrors(g, plan.readings, o.centre, serial);
    const auto viaLegs = solver::propagateErrors(g, plan.readings, o.centre, legs);
    if (!v || !viaSerial || !viaLegs)
        return;
    const auto n = static_cast<Eigen::Index>(plan.readings.size());
    const double third = o.task.noise.model == solver::NoiseModel::Gaussian ? 1.0 : 1.0 / 3.0;
    const double vb = o.task.noise.ballbarUm * o.task.noise.ballbarUm * third, va = o.task.noise.actuatorUm * o.task.noise.actuatorUm * third;
    const auto rows = static_cast<double>(map->rows());
    std::printf("%-8s circle: predicted G after median / p95 %.3f / %.3f um; ball-bar noise alone %.3f / %.3f, actuator noise alone %.3f / %.3f\n",
                name, full->gMedianUm, full->gP95Um, ballbar->gMedianUm, ballbar->gP95Um, actuators->gMedianUm, actuators->gP95Um);
    std::printf("         criterion %.5f um2 (unidentified %.2g): ball-bar via the serial chain %.5f, ball-bar via the legs %.5f, "
                "actuators via the legs %.5f\n",
                v->noiseUm2, v->unidentifiedUm2, viaSerial->task.middleCols(P, n).squaredNorm() * vb / rows,
                viaLegs->task.middleCols(P, n).squaredNorm() * vb / rows, viaLegs->task.rightCols(3 * n).squaredNorm() * va / rows);
}

} // namespace

int main(int argc, char** argv)
{
    const model::MachineGeometry g;
    solver::PlanOptions o;
    o.points = 32;
    bool noBound = false;
    o.kind = solver::PlanKind::Task; // the bound's pool (the paper plan takes no several bars)
    for (int i = 1; i + 1 < argc; i += 2) {
        const char* key = argv[i];
        const char* value = argv[i + 1];
        if (!std::strcmp(key, "--points"))
            o.points = std::atoi(value);
        else if (!std::strcmp(key, "--tilt-deg"))
            o.tiltLimitDeg = std::atof(value);
        else if (!std::strcmp(key, "--candidates"))
            o.candidates = std::atoi(value);
        else if (!std::strcmp(key, "--seed"))
            o.seed = std::strtoull(value, nullptr, 10);
        else if (!std::strcmp(key, "--bars")) { // e.g. 100,150,300: the pool on each bar's sphere
            o.bars.clear();
            for (const char* c = value; *c;) {
                char* end = nullptr;
                o.bars.push_back(std::strtod(c, &end));
                c = *end == ',' ? end + 1 : end;
                if (end == c && *c) // not a number
                    return 2;
            }
        } else if (!std::strcmp(key, "--refine-rounds"))
            o.task.refineRounds = std::atoi(value);
        else if (!std::strcmp(key, "--refine-step-deg"))
            o.task.refineStepDeg = std::atof(value);
        else if (!std::strcmp(key, "--no-bound"))
            noBound = std::atoi(value) != 0;
        else if (!std::strcmp(key, "--near"))
            o.task.nearCandidates = std::atoi(value);
        else if (!std::strcmp(key, "--box-tilt-deg")) {
            solver::TaskRegion box;
            box.kind = solver::TaskRegion::Kind::Box;
            box.boxMin = Eigen::Vector3d(-120, -120, 1500);
            box.boxMax = Eigen::Vector3d(120, 120, 1650);
            box.boxTiltDeg = std::atof(value);
            box.samples = 200;
            o.task.regions = {box};
        } else {
            std::fprintf(stderr, "unknown option %s\n", key);
            return 2;
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto bound = noBound ? std::expected<solver::TaskCriterionBound, solver::SolverError>(solver::TaskCriterionBound{1, 1, 0, 0})
                               : solver::taskCriterionBound(g, o);
    if (!bound) {
        std::fprintf(stderr, "%s\n", bound.error().message.c_str());
        return 1;
    }
    std::printf("bound: no %d-pose plan from the pool below %.5f um2 (relaxed %.5f, %d iterations, %d candidates carry it; %.1f s)\n",
                o.points, bound->lowerUm2, bound->relaxedUm2, bound->iterations, bound->support,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const auto kind : {solver::PlanKind::Optimal, solver::PlanKind::Task}) {
        o.kind = kind;
        const char* name = kind == solver::PlanKind::Optimal ? "optimal" : "task";
        const auto plan = solver::planMeasurements(g, o);
        if (!plan) {
            std::fprintf(stderr, "%s\n", plan.error().message.c_str());
            return 1;
        }
        if (o.task.regions.empty()) {
            decompose(name, g, *plan, o);
        } else {
            const auto poses = solver::taskRegionPoses(g, o.task.regions.front());
            if (!poses)
                return 1;
            const auto map = solver::rigidTaskMap(g, *poses);
            if (!map)
                return 1;
            const auto v = solver::taskVariance(g, plan->readings, o.centre, *map, o.task.noise);
            const auto r = solver::predictRigidError(g, plan->readings, o.centre, *map);
            if (!v || !r)
                return 1;
            std::printf("%-8s box: criterion %.5f um2 (3-D, per pose), largest rigid-aligned error median / p95 %.3f / %.3f um\n", name,
                        3 * v->noiseUm2, r->medianUm, r->p95Um);
        }
        if (plan->task)
            std::printf("         pool's plan %.5f um2 (%.3f of the bound), refined by %d moves in %d rounds; %s\n", plan->task->poolCriterionUm2,
                        plan->task->poolCriterionUm2 / bound->lowerUm2, plan->task->refinedMoves, plan->task->refineRounds,
                        plan->bars ? (plan->bars->multiBar ? "several bars kept" : "single bar kept") : "one bar");
        std::printf("         criterion / bound %.3f\n",
                    (plan->task ? plan->task->criterionUm2 : [&] {
                        // The D-optimal plan's criterion on the same task.
                        solver::PlanOptions t = o;
                        t.kind = solver::PlanKind::Task;
                        t.task.maxPasses = 0;
                        t.task.refineRounds = 0;
                        const auto start = solver::planMeasurements(g, t);
                        return start && start->task ? start->task->startCriterionUm2 : 0.0;
                    }()) / bound->lowerUm2);
    }
}
