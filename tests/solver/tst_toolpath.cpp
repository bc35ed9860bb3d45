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
    void theta4IsUnwrappedAcross180();
    void approachingTheSingularityIsHandled();
    void throughTheSingularityIsRefused_data();
    void throughTheSingularityIsRefused();
    void leavingTheStrokeIsRefused();
    void feedIsKeptInInverseTime();
    void workpieceFrameMovesThePath();
    void threadsGiveTheSameProgram_data();
    void threadsGiveTheSameProgram();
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
    // The compensated program as `run-program` runs it (solver::AxisProgramRunner), the
    // uncompensated one sampled at 50 points a block.
    double compDist = 0, compAngle = 0;
    {
        std::size_t segment = 0;
        solver::AxisProgramRunner runner(cal.truth, {}, [&](const solver::ProgramSample& sample) -> std::expected<void, std::string> {
            const auto [d, a] = intended.deviation(alignComp.R * sample.q + alignComp.t, alignComp.R * sample.w, segment);
            compDist = std::max(compDist, d / model::kMmPerUm);
            compAngle = std::max(compAngle, a * kArcsecPerRad);
            return {};
        });
        for (const auto& block : compensated->blocks)
            QVERIFY(runner.add(block));
        QVERIFY(runner.summary().samples >= static_cast<std::int64_t>(compensated->summary.motionBlocks));
    }
    const auto [nomDist, nomAngle] = sampledDeviation(cal.truth, uncompensated->blocks, intended, 50, &alignNom);
    qInfo("accuracy %.3f µm; compensated %.3f µm %.2f\"; uncompensated %.3f µm %.2f\" (its pointwise %.3f µm)", accuracyUm, compDist,
          compAngle, nomDist, nomAngle, alignNom.maxError / model::kMmPerUm);
    QVERIFY(compDist <= accuracyUm + 1.0 + 0.1);
    QVERIFY(nomDist > 3 * (accuracyUm + 1.0));
}

void TestToolPath::theta4IsUnwrappedAcross180()
{
    const auto c = compensate(calibrated().model, test::theta4CrossingPath(48));
    QVERIFY(c);
    const auto blocks = motionBlocks(c->blocks);
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        lo = std::min(lo, blocks[i].axes[3]);
        hi = std::max(hi, blocks[i].axes[3]);
        if (i > 0)
            QVERIFY2(std::abs(blocks[i].axes[3] - blocks[i - 1].axes[3]) <= 45.0, qPrintable(QString::number(i)));
        QVERIFY(blocks[i].axes[4] >= 0); // θ5 stays on its (positive) branch
    }
    // Two turns of the tool about z: θ4 runs over about 720°, through ±180° and beyond, unwrapped.
    QVERIFY2(hi - lo > 700 && hi - lo < 740, qPrintable(QString::number(hi - lo)));
    QVERIFY(hi > 180 || lo < -180);
}

void TestToolPath::approachingTheSingularityIsHandled()
{
    // The tilt falls from 20° to 0.2° at a fixed azimuth: θ4 keeps its value, θ5 tends to 0.
    const auto items = test::tiltSweepPath(40, 20, 0.2);
    for (const model::Machine* m : {&calibrated().model, &calibrated().truth}) {
        const auto c = compensate(*m, items);
        QVERIFY2(c, c ? "" : c.error().message.c_str());
        const auto blocks = motionBlocks(c->blocks);
        for (const auto& b : blocks)
            QVERIFY2(std::abs(b.axes[3] - blocks.front().axes[3]) < 2.0, qPrintable(QString::number(b.axes[3])));
        QVERIFY(blocks.back().axes[4] < 0.3 && blocks.back().axes[4] > 0.1);
        const auto [dist, angle] = sampledDeviation(*m, c->blocks, Intended(items), 200);
        QVERIFY(dist <= 1.0 && angle <= 10.0);
    }
}

void TestToolPath::throughTheSingularityIsRefused_data()
{
    QTest::addColumn<bool>("nominal");
    QTest::newRow("nominal model") << true;
    QTest::newRow("identified model") << false;
}

void TestToolPath::throughTheSingularityIsRefused()
{
    QFETCH(bool, nominal);
    // The tool swings from 5° towards +y through vertical to 5° towards −y: at the vertical pose
    // θ4 would have to turn by 180° at once.
    const auto items = test::tiltSweepPath(41, 5, -5);
    const auto c = compensate(nominal ? model::Machine{} : calibrated().model, items);
    QVERIFY(!c);
    qInfo("%s", c.error().message.c_str());
    QCOMPARE(c.error().kind, solver::ToolPathError::Kind::Input);
    QVERIFY2(QString::fromStdString(c.error().message).contains(QStringLiteral("singularity")), c.error().message.c_str());
    // Named by the input line of the segment through the vertical pose (point 21 of 41 is on line 22).
    QVERIFY2(c.error().line >= 21 && c.error().line <= 24, qPrintable(QString::number(c.error().line)));
    QVERIFY2(QString::fromStdString(c.error().message).contains(QStringLiteral("line")), c.error().message.c_str());
}

void TestToolPath::leavingTheStrokeIsRefused()
{
    const auto items = test::strokeLeavingPath();
    // The first input point beyond the strokes, found independently on the model.
    int firstOut = 0;
    for (const auto& p : items) {
        const auto s = model::compensatedInverseKinematics(calibrated().model, p.position, -p.toolVector.normalized());
        if (!s || !s->violations.empty()) {
            firstOut = p.line;
            break;
        }
    }
    QVERIFY(firstOut > 10);
    std::size_t delivered = 0;
    auto summary = solver::compensateToolPath(calibrated().model, items, {}, [&](const model::AxisBlock&) -> std::expected<void, std::string> {
        ++delivered;
        return {};
    });
    QVERIFY(!summary);
    QCOMPARE(summary.error().kind, solver::ToolPathError::Kind::Input);
    QCOMPARE(summary.error().line, firstOut);
    const QString message = QString::fromStdString(summary.error().message);
    QVERIFY2(message.contains(QStringLiteral("stroke")) && message.contains(QString::number(firstOut)), qPrintable(message));
}

void TestToolPath::feedIsKeptInInverseTime()
{
    // 10 mm along x at 600 mm/min, then 5 mm at 300 mm/min: 1 s + 1 s, however many blocks.
    std::vector<model::ToolPathItem> items{test::pathPoint({-5, 0, 1550}, test::camToolVector(20, 30), 600, 2),
                                           test::pathPoint({5, 0, 1550}, test::camToolVector(25, 40), 600, 3),
                                           test::pathPoint({5, 5, 1550}, test::camToolVector(25, 40), 300, 4)};
    const auto c = compensate(calibrated().model, items);
    QVERIFY(c);
    QVERIFY(c->summary.insertedBlocks > 0);
    double seconds = 0;
    for (const auto& b : c->blocks)
        if (b.kind == model::AxisBlock::Kind::Feed)
            seconds += 60.0 / b.inverseTimeFeed;
    QCOMPARE(motionBlocks(c->blocks).front().kind, model::AxisBlock::Kind::Rapid); // the approach to the first point
    QVERIFY2(std::abs(seconds - 2.0) < 1e-9, qPrintable(QString::number(seconds, 'g', 15)));
    QVERIFY(std::abs(c->summary.runSeconds - 2.0) < 1e-9);
}

void TestToolPath::workpieceFrameMovesThePath()
{
    // The helix given in a work-piece frame moved by (5, −3, 20) mm and turned (2°, −3°, 30°) is
    // the helix transformed into frame A by hand.
    solver::ToolPathCompensationOptions framed;
    framed.frame.origin = {5, -3, 20};
    framed.frame.rotationDeg = {2, -3, 30};
    const auto work = test::helixPath(30, 40, 1, 1530);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * test::kPathPi / 180, Eigen::Vector3d::UnitZ())
                               * Eigen::AngleAxisd(-3 * test::kPathPi / 180, Eigen::Vector3d::UnitY())
                               * Eigen::AngleAxisd(2 * test::kPathPi / 180, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    auto inA = work;
    for (auto& p : inA) {
        p.position = framed.frame.origin + R * p.position;
        p.toolVector = R * p.toolVector;
    }
    const auto a = compensate(calibrated().model, work, framed);
    const auto b = compensate(calibrated().model, inA);
    QVERIFY(a && b);
    QCOMPARE(a->blocks.size(), b->blocks.size());
    for (std::size_t i = 0; i < a->blocks.size(); ++i)
        QVERIFY((a->blocks[i].axes - b->blocks[i].axes).cwiseAbs().maxCoeff() < 1e-7);
}

void TestToolPath::threadsGiveTheSameProgram_data()
{
    QTest::addColumn<int>("chunk");
    QTest::addColumn<bool>("nominal");
    // On the nominal machine the vertical pose is exactly singular (θ4 from the previous block);
    // on the identified one the errors move the singularity off the path's poses.
    // Item 17 is the vertical pose: with chunks of 6 or 9 it ends a chunk, and the next chunk's own
    // solution of its start (θ4 = 0 there) differs from the previous chunk's (θ4 ≈ 90°): the merge
    // solves that chunk again from the previous end, else its first block would jump by 90°.
    QTest::newRow("nominal, chunks of 6") << 6 << true;
    QTest::newRow("nominal, chunks of 9") << 9 << true;
    QTest::newRow("nominal, chunks of 5") << 5 << true;
    QTest::newRow("model, chunks of 8") << 8 << false;
    QTest::newRow("model, default chunks") << solver::ToolPathCompensationOptions{}.chunkItems << false;
}

void TestToolPath::threadsGiveTheSameProgram()
{
    QFETCH(int, chunk);
    QFETCH(bool, nominal);
    // The tilt goes 10° → 0° → 10° on one side, so that the vertical pose (where the previous θ4
    // decides θ4) falls on a chunk boundary; M, S, T words, a dwell and comments in between.
    auto items = test::tiltSweepPath(16, 10, nominal ? 0 : 2, -40, 40);
    const auto back = test::tiltSweepPath(16, nominal ? 0 : 2, 10, 40, 120);
    for (std::size_t k = 1; k < back.size(); ++k) {
        auto p = back[k];
        p.line = static_cast<int>(items.size()) + 2;
        items.push_back(p);
    }
    model::ToolPathItem code;
    code.kind = model::ToolPathItem::Kind::Code;
    code.text = "M08";
    items.insert(items.begin() + 3, code);
    model::ToolPathItem dwell;
    dwell.kind = model::ToolPathItem::Kind::Dwell;
    dwell.dwellSeconds = 1.5;
    items.insert(items.begin() + 11, dwell);
    auto helix = test::helixPath(200);
    items.insert(items.end(), helix.begin(), helix.end());
    std::vector<std::vector<model::AxisBlock>> programs;
    for (int threads : {1, 2, 3}) {
        solver::ToolPathCompensationOptions o;
        o.threads = threads;
        o.chunkItems = chunk;
        const auto c = compensate(nominal ? model::Machine{} : calibrated().model, items, o);
        QVERIFY2(c, c ? "" : c.error().message.c_str());
        programs.push_back(c->blocks);
    }
    for (std::size_t t = 1; t < programs.size(); ++t) {
        QCOMPARE(programs[t].size(), programs[0].size());
        for (std::size_t i = 0; i < programs[0].size(); ++i) {
            const auto& a = programs[0][i];
            const auto& b = programs[t][i];
            QVERIFY(a.kind == b.kind && a.axes == b.axes && a.inverseTimeFeed == b.inverseTimeFeed && a.text == b.text
                    && a.dwellSeconds == b.dwellSeconds);
        }
    }
    // The pass-through blocks are in place: M08 after the blocks that reach the third point.
    const std::vector<model::ToolPathItem> firstThree(items.begin(), items.begin() + 3);
    const auto head = compensate(nominal ? model::Machine{} : calibrated().model, firstThree);
    QVERIFY(head);
    QCOMPARE(programs[0][head->blocks.size()].kind, model::AxisBlock::Kind::Code);
    QCOMPARE(programs[0][head->blocks.size()].text, std::string("M08"));
    QCOMPARE(std::count_if(programs[0].begin(), programs[0].end(), [](const auto& b) { return b.kind == model::AxisBlock::Kind::Dwell; }), 1);
}

QTEST_GUILESS_MAIN(TestToolPath)
#include "tst_toolpath.moc"
