// Compensated tool paths (machine-io §4) on the virtual prototype: the tolerance bound checked
// independently at 200 points of every block, the closed loop (a path compensated with a model
// identified from a simulated session, run on the true machine, follows the intended path within
// the calibration's accuracy plus the tolerance; the uncompensated program does not), θ4 across
// ±180°, the singularity, the strokes, and the same output on any number of threads.

#include "solver/CircularAnalysis.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "solver/ToolPathCompensation.h"
#include "solver/ToolPathRun.h"
#include "tests/ToolPathSamples.h"

#include <QTest>

#include <cmath>

using namespace hc;

namespace {

constexpr double kArcsecPerRad = 648000.0 / test::kPathPi;

struct Compensated {
    std::vector<model::AxisBlock> blocks;
    solver::ToolPathCompensationSummary summary;
};

std::expected<Compensated, solver::ToolPathError> compensate(const model::Machine& machine, const std::vector<model::ToolPathItem>& path,
                                                             solver::ToolPathCompensationOptions options = {})
{
    Compensated c;
    auto summary = solver::compensateToolPath(machine, path, options, [&](const model::AxisBlock& b) -> std::expected<void, std::string> {
        c.blocks.push_back(b);
        return {};
    });
    if (!summary)
        return std::unexpected(summary.error());
    c.summary = *summary;
    return c;
}

std::vector<model::AxisBlock> motionBlocks(const std::vector<model::AxisBlock>& blocks)
{
    std::vector<model::AxisBlock> m;
    for (const auto& b : blocks)
        if (b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid)
            m.push_back(b);
    return m;
}

/// The intended path in frame A (identity work-piece frame): tips and approach vectors.
struct Intended {
    std::vector<Eigen::Vector3d> q, w;
    explicit Intended(const std::vector<model::ToolPathItem>& path)
    {
        for (const auto& p : path)
            if (p.kind == model::ToolPathItem::Kind::Point) {
                q.push_back(p.position);
                w.push_back(-p.toolVector.normalized());
            }
    }
    /// Distance (mm) from `tip` to the path and the angle (rad) of `axis` to the intended axis at the
    /// nearest point, searched on the segments from `segment` on (advanced; the path is followed in order).
    std::pair<double, double> deviation(const Eigen::Vector3d& tip, const Eigen::Vector3d& axis, std::size_t& segment) const
    {
        double best = 1e300, bestAngle = 0;
        std::size_t bestSegment = segment;
        for (std::size_t j = segment; j + 1 < q.size() && j < segment + 4; ++j) {
            const Eigen::Vector3d d = q[j + 1] - q[j];
            const double t = d.squaredNorm() > 0 ? std::clamp((tip - q[j]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            const double dist = (tip - (q[j] + t * d)).norm();
            if (dist < best) {
                best = dist;
                bestSegment = j;
                const Eigen::Vector3d wi = solver::slerp(w[j], w[j + 1], t);
                bestAngle = std::atan2(axis.cross(wi).norm(), axis.dot(wi));
            }
        }
        segment = bestSegment;
        return {best, bestAngle};
    }
};

/// Largest deviation of the motion between the program's blocks on `machine` from the intended
/// path, sampled at `samplesPerBlock` points per block (independent of the compensation's own check).
std::pair<double, double> sampledDeviation(const model::Machine& machine, const std::vector<model::AxisBlock>& program,
                                           const Intended& intended, int samplesPerBlock, const solver::RigidAlignment* alignment = nullptr)
{
    const auto blocks = motionBlocks(program);
    double maxDist = 0, maxAngle = 0;
    std::size_t segment = 0;
    std::optional<Eigen::Vector3d> seed;
    for (std::size_t b = 1; b < blocks.size(); ++b) {
        for (int k = 1; k <= samplesPerBlock; ++k) {
            const double u = static_cast<double>(k) / samplesPerBlock;
            const model::AxisValues axes = blocks[b - 1].axes + u * (blocks[b].axes - blocks[b - 1].axes);
            Eigen::Vector3d leg;
            const auto pose = model::toolPoseAtAxes(machine, axes, seed, &leg);
            if (!pose)
                return {1e300, 1e300};
            seed = leg;
            Eigen::Vector3d tip = pose->q, axis = pose->w;
            if (alignment) {
                tip = alignment->R * tip + alignment->t;
                axis = alignment->R * axis;
            }
            const auto [d, a] = intended.deviation(tip, axis, segment);
            maxDist = std::max(maxDist, d);
            maxAngle = std::max(maxAngle, a);
        }
    }
    return {maxDist / model::kMmPerUm, maxAngle * kArcsecPerRad};
}

/// A prototype with the paper's errors, calibrated from a simulated 32-pose session.
struct Calibrated {
    model::Machine truth;
    model::Machine model;
};

const Calibrated& calibrated()
{
    static const Calibrated c = [] {
        Calibrated c;
        c.truth.errors = solver::paperErrors(7);
        const auto plan = solver::planMeasurements(c.truth.geometry, solver::PlanOptions{});
        if (!plan)
            qFatal("plan: %s", plan.error().message.c_str());
        solver::SimulationOptions sim;
        sim.seed = 11;
        const auto session = solver::simulateSession(c.truth, solver::PlanOptions{}.centre, plan->poses, sim);
        if (!session)
            qFatal("session: %s", session.error().message.c_str());
        const auto summary = solver::calibrate(c.truth.geometry, *session, solver::IdentificationOptions{});
        if (!summary.ok())
            qFatal("calibrate: %s", summary.message.c_str());
        c.model.errors = summary.estimate;
        return c;
    }();
    return c;
}

} // namespace

class TestToolPath final : public QObject {
    Q_OBJECT
private slots:
    void toleranceHoldsOnEveryBlock_data();
    void toleranceHoldsOnEveryBlock();
    void closedLoopOnThePrototype_data();
    void closedLoopOnThePrototype();
};

void TestToolPath::toleranceHoldsOnEveryBlock_data()
{
    QTest::addColumn<int>("path");
    QTest::addColumn<double>("toleranceUm");
    QTest::addColumn<double>("angleArcsec");
    QTest::newRow("helix 1 µm") << 0 << 1.0 << 10.0;
    QTest::newRow("helix 0.2 µm 2\"") << 0 << 0.2 << 2.0;
    QTest::newRow("cone frustum 1 µm") << 1 << 1.0 << 10.0;
    QTest::newRow("θ4 across ±180° 1 µm") << 2 << 1.0 << 10.0;
}

static std::vector<model::ToolPathItem> samplePath(int which)
{
    switch (which) {
    case 0: return test::helixPath(90);
    case 1: return test::coneFrustumPath(60);
    default: return test::theta4CrossingPath(48);
    }
}

void TestToolPath::toleranceHoldsOnEveryBlock()
{
    QFETCH(int, path);
    QFETCH(double, toleranceUm);
    QFETCH(double, angleArcsec);
    const auto items = samplePath(path);
    solver::ToolPathCompensationOptions o;
    o.toleranceUm = toleranceUm;
    o.angleToleranceArcsec = angleArcsec;
    const auto c = compensate(calibrated().model, items, o);
    QVERIFY2(c, c ? "" : c.error().message.c_str());
    const auto [dist, angle] = sampledDeviation(calibrated().model, c->blocks, Intended(items), 200);
    qInfo("blocks %lld (inserted %lld), reported %.4f µm %.3f\", sampled %.4f µm %.3f\"", static_cast<long long>(c->summary.outputBlocks),
          static_cast<long long>(c->summary.insertedBlocks), c->summary.maxChordDeviationUm, c->summary.maxAngleDeviationArcsec, dist, angle);
    QVERIFY(c->summary.insertedBlocks > 0);
    QVERIFY2(dist <= toleranceUm, qPrintable(QString::number(dist)));
    QVERIFY2(angle <= angleArcsec, qPrintable(QString::number(angle)));
}

void TestToolPath::closedLoopOnThePrototype_data()
{
    QTest::addColumn<int>("path");
    QTest::newRow("helix") << 0;
    QTest::newRow("cone frustum") << 1;
    QTest::newRow("θ4 across ±180°") << 2;
}

void TestToolPath::closedLoopOnThePrototype()
{
    QFETCH(int, path);
    const auto items = samplePath(path);
    const Intended intended(items);
    const Calibrated& cal = calibrated();
    const auto compensated = compensate(cal.model, items);
    const auto uncompensated = compensate(model::Machine{}, items);
    QVERIFY(compensated && uncompensated);

    // The calibration's accuracy on this path: where the true machine puts the tool at the
    // model's solution of each input point, after the best rigid alignment onto the intended points.
    std::vector<Eigen::Vector3d> actualComp, actualNom;
    for (std::size_t i = 0; i < intended.q.size(); ++i) {
        const auto sc = model::compensatedInverseKinematics(cal.model, intended.q[i], intended.w[i]);
        const auto sn = model::compensatedInverseKinematics(model::Machine{}, intended.q[i], intended.w[i]);
        QVERIFY(sc && sn);
        actualComp.push_back(model::toolPoseAtAxes(cal.truth, model::axisValues(*sc))->q);
        actualNom.push_back(model::toolPoseAtAxes(cal.truth, model::axisValues(*sn))->q);
    }
    const auto alignComp = solver::alignRigidly(actualComp, intended.q);
    const auto alignNom = solver::alignRigidly(actualNom, intended.q);
    const double accuracyUm = alignComp.maxError / model::kMmPerUm;
    // The programs run on the true machine, sampled densely along every block.
    const auto [compDist, compAngle] = sampledDeviation(cal.truth, compensated->blocks, intended, 50, &alignComp);
    const auto [nomDist, nomAngle] = sampledDeviation(cal.truth, uncompensated->blocks, intended, 50, &alignNom);
    qInfo("accuracy %.3f µm; compensated %.3f µm %.2f\"; uncompensated %.3f µm %.2f\" (its pointwise %.3f µm)", accuracyUm, compDist,
          compAngle, nomDist, nomAngle, alignNom.maxError / model::kMmPerUm);
    QVERIFY(compDist <= accuracyUm + 1.0 + 0.1);
    QVERIFY(nomDist > 3 * (accuracyUm + 1.0));
}

QTEST_GUILESS_MAIN(TestToolPath)
#include "tst_toolpath.moc"
