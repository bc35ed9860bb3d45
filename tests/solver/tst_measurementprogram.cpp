// Measurement programs (machine-io §2), checked independently of how they were built: each
// written program is read back with the strict reader and its interpolated motion is followed
// point by point on the nominal model -- ball-bar range, strokes, wrist limit, θ4 steps, feeds --
// and its captured poses are compared with the plan.

#include "solver/MeasurementProgram.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "storage/AxisProgramFile.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <set>

using namespace hc;
using model::AxisBlock;

namespace {

struct Check {
    int poses = 0;
    int feedBlocks = 0;
    double worstRangeMm = 0;
    double worstTheta4StepDeg = 0;
    double worstFeedRatio = 0;      ///< tip chord / block time over the programmed feed
    std::vector<Eigen::Vector3d> capturedTips, capturedAxes;
    std::vector<double> capturedBars; ///< the bar attached at each capture
    int barChanges = 0;
    QString problem;
};

/// Follow a written program: every G01 after the operator stop is interpolated at `points`
/// interior points.
Check followProgram(const QString& file, const Eigen::Vector3d& centre, double bar, double dwell, const std::string& capture,
                    double feed, int points)
{
    Check c;
    const model::MachineGeometry g;
    const model::Machine nominal{g, {}};
    std::optional<model::AxisValues> at;
    bool attached = false, dwelt = false;
    // A program on several bars names them in its operator stops: "attach the L mm bar",
    // "remove the L mm bar", "change to the L mm bar"; the range is checked against the bar on.
    const auto barIn = [](const std::string& comment) {
        const auto mm = comment.find(" mm bar");
        const auto from = comment.rfind(' ', mm == std::string::npos ? 0 : mm - 1);
        return mm == std::string::npos || from == std::string::npos ? std::nullopt
                                                                     : std::optional(std::stod(comment.substr(from + 1, mm - from - 1)));
    };
    const auto fail = [&](const QString& why) {
        if (c.problem.isEmpty())
            c.problem = why;
    };
    const auto inLimits = [&](const model::AxisValues& a) {
        for (int i = 0; i < 3; ++i)
            if (a[i] < 910.0 - 1e-9 || a[i] > 1710.0 + 1e-9)
                return false;
        return std::abs(a[4]) <= 90.0 + 1e-9;
    };
    const auto info = storage::readAxisProgram(file, [&](const AxisBlock& b) -> std::expected<void, storage::FileError> {
        switch (b.kind) {
        case AxisBlock::Kind::Rapid:
            if (attached)
                fail(QStringLiteral("line %1: a rapid with the ball-bar attached").arg(b.line));
            if (!inLimits(b.axes))
                fail(QStringLiteral("line %1: rapid target outside the limits").arg(b.line));
            at = b.axes;
            break;
        case AxisBlock::Kind::Feed: {
            if (!attached || !at) {
                fail(QStringLiteral("line %1: a feed before the ball-bar is attached").arg(b.line));
                break;
            }
            ++c.feedBlocks;
            if (!inLimits(b.axes))
                fail(QStringLiteral("line %1: outside the limits").arg(b.line));
            c.worstTheta4StepDeg = std::max(c.worstTheta4StepDeg, std::abs(b.axes[3] - (*at)[3]));
            std::optional<Eigen::Vector3d> seed;
            Eigen::Vector3d previousTip = Eigen::Vector3d::Zero();
            for (int j = 0; j <= points + 1; ++j) {
                const double t = static_cast<double>(j) / (points + 1);
                const model::AxisValues x = *at + t * (b.axes - *at);
                if (!inLimits(x))
                    fail(QStringLiteral("line %1: interpolated motion outside the limits").arg(b.line));
                Eigen::Vector3d leg;
                const auto tool = model::toolPoseAtAxes(nominal, x, seed, &leg);
                if (!tool) {
                    fail(QStringLiteral("line %1: no pose at t = %2").arg(b.line).arg(t));
                    break;
                }
                seed = leg;
                c.worstRangeMm = std::max(c.worstRangeMm, std::abs((tool->q - centre).norm() - bar));
                if (j == 0)
                    previousTip = tool->q;
                if (j == points + 1) {
                    const double seconds = 60.0 / b.inverseTimeFeed;
                    c.worstFeedRatio = std::max(c.worstFeedRatio, (tool->q - previousTip).norm() / (seconds / 60.0) / feed);
                }
            }
            at = b.axes;
            break;
        }
        case AxisBlock::Kind::Dwell:
            if (std::abs(b.dwellSeconds - dwell) > 1e-9)
                fail(QStringLiteral("line %1: dwell %2 s").arg(b.line).arg(b.dwellSeconds));
            dwelt = true;
            break;
        case AxisBlock::Kind::Code:
            if (b.text == "M00") {
                const auto named = barIn(b.comment);
                if (b.comment.rfind("remove the ", 0) == 0 && named && attached) {
                    if (std::abs(*named - bar) > 1e-9)
                        fail(QStringLiteral("line %1: removes a bar that is not on").arg(b.line));
                    attached = false;
                    break;
                }
                if (b.comment.rfind("change to the ", 0) == 0 && named && !attached && c.poses > 0) {
                    bar = *named;
                    attached = true;
                    ++c.barChanges;
                    break;
                }
                if (attached || c.poses > 0)
                    fail(QStringLiteral("line %1: a second operator stop").arg(b.line));
                if (named)
                    bar = *named;
                attached = true;
            } else if (b.text == capture) {
                if (!dwelt || !attached || !at)
                    fail(QStringLiteral("line %1: capture without dwell or ball-bar").arg(b.line));
                ++c.poses;
                if (b.comment != "pose " + std::to_string(c.poses))
                    fail(QStringLiteral("line %1: capture comment '%2'").arg(b.line).arg(QString::fromStdString(b.comment)));
                const auto tool = model::toolPoseAtAxes(nominal, *at);
                if (tool)
                    c.capturedTips.push_back(tool->q);
                c.capturedAxes.push_back(tool ? tool->w : Eigen::Vector3d::Zero());
                c.capturedBars.push_back(bar);
                dwelt = false;
            } else {
                fail(QStringLiteral("line %1: unexpected code %2").arg(b.line).arg(QString::fromStdString(b.text)));
            }
            break;
        case AxisBlock::Kind::Comment:
            break;
        }
        return {};
    });
    if (!info)
        fail(info.error().toString());
    return c;
}

} // namespace

class TestMeasurementProgram final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void programPassesTheIndependentCheck_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("points");
        QTest::addColumn<Eigen::Vector3d>("centre");
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("tilt");
        QTest::addColumn<double>("range");
        QTest::newRow("paper 32 default") << 0 << 32 << Eigen::Vector3d(0, 0, 1500) << 150.0 << 30.0 << 0.5;
        QTest::newRow("optimal 32 default") << 1 << 32 << Eigen::Vector3d(0, 0, 1500) << 150.0 << 30.0 << 0.5;
        QTest::newRow("paper 60 off-axis 100 mm") << 0 << 60 << Eigen::Vector3d(80, -60, 1520) << 100.0 << 20.0 << 0.5;
        QTest::newRow("optimal 24 300 mm tight range") << 1 << 24 << Eigen::Vector3d(0, 0, 1450) << 300.0 << 15.0 << 0.1;
        QTest::newRow("paper 200 off-axis") << 0 << 200 << Eigen::Vector3d(0, 20, 1500) << 150.0 << 30.0 << 0.5;
        QTest::newRow("optimal 120 off-axis") << 1 << 120 << Eigen::Vector3d(-40, 25, 1480) << 150.0 << 25.0 << 0.5;
        QTest::newRow("paper 20 steep tilt") << 0 << 20 << Eigen::Vector3d(0, 0, 1500) << 150.0 << 40.0 << 0.3;
    }

    void programPassesTheIndependentCheck()
    {
        QFETCH(int, kind);
        QFETCH(int, points);
        QFETCH(Eigen::Vector3d, centre);
        QFETCH(double, radius);
        QFETCH(double, tilt);
        QFETCH(double, range);
        const model::MachineGeometry g;
        solver::PlanOptions p;
        p.kind = kind == 0 ? solver::PlanKind::Paper : solver::PlanKind::Optimal;
        p.points = points;
        p.centre = centre;
        p.radius = radius;
        p.tiltLimitDeg = tilt;
        const auto plan = solver::planMeasurements(g, p);
        QVERIFY2(plan, plan ? "" : plan.error().message.c_str());
        solver::ProgramOptions o;
        o.rangeMm = range;
        o.dwellSeconds = 1.5;
        o.captureCode = "M101";
        o.feedMmPerMin = 1500;
        const auto program = solver::buildMeasurementProgram(g, *plan, centre, radius, o);
        QVERIFY2(program, program ? "" : program.error().message.c_str());
        QCOMPARE(static_cast<int>(program->poses.size()), points);
        QVERIFY(program->maxRangeDeviationMm <= range);
        QVERIFY(program->travelMetric <= program->nearestNeighbourMetric + 1e-9);

        const QString file = m_dir.filePath(QStringLiteral("p%1.nc").arg(QString::fromLatin1(QTest::currentDataTag())).replace(u' ', u'_'));
        storage::AxisProgramWriter writer(file);
        QVERIFY(writer.open({"measurement", {{"centre_mm", "x"}}}));
        for (const AxisBlock& b : program->blocks)
            QVERIFY(writer.write(b));
        QVERIFY(writer.commit());

        const Check c = followProgram(file, centre, radius, o.dwellSeconds, o.captureCode, o.feedMmPerMin, 100);
        QVERIFY2(c.problem.isEmpty(), qPrintable(c.problem));
        qInfo("%d poses, %d feed blocks (%d inserted), path %.0f mm, run %.0f s; worst range %.4f mm of %.2f, θ4 step %.1f°, %d detours",
              c.poses, c.feedBlocks, program->insertedBlocks, program->pathMm, program->runSeconds, c.worstRangeMm, range,
              c.worstTheta4StepDeg, program->detours);
        QCOMPARE(c.poses, points);
        QVERIFY2(c.worstRangeMm <= range, qPrintable(QString::number(c.worstRangeMm)));
        QVERIFY(c.worstTheta4StepDeg <= 180.0);
        QVERIFY(c.worstFeedRatio <= 1.0 + 1e-6);
        // Adaptive, not a fixed count: a tighter range needs more blocks.
        QVERIFY(c.feedBlocks >= points - 1);
        // Every plan pose is measured exactly once, at the planned tip and tool axis.
        std::set<int> seen;
        for (int k = 0; k < points; ++k) {
            int match = -1;
            for (int j = 0; j < points; ++j)
                if ((plan->poses[static_cast<std::size_t>(j)].q - c.capturedTips[static_cast<std::size_t>(k)]).norm() < 1e-5
                    && (plan->poses[static_cast<std::size_t>(j)].w - c.capturedAxes[static_cast<std::size_t>(k)]).norm() < 1e-7)
                    match = j;
            QVERIFY2(match >= 0, qPrintable(QStringLiteral("pose %1 is no plan pose").arg(k + 1)));
            QCOMPARE(program->poses[static_cast<std::size_t>(k)].planIndex, match);
            seen.insert(match);
        }
        QCOMPARE(static_cast<int>(seen.size()), points);
    }

    void severalBarsRunBarByBar()
    {
        // Two plans on the 100 and 300 mm bars, interleaved into one: the program runs the 100 mm
        // poses, then the operator changes the bar, then the 300 mm poses; the independent check
        // follows each transit against the bar on, and every capture is its plan pose on its bar.
        const model::MachineGeometry g;
        const Eigen::Vector3d centre(0, 0, 1500);
        solver::MeasurementPlan plan;
        std::vector<solver::MeasurementPlan> parts;
        for (const double bar : {300.0, 100.0}) {
            solver::PlanOptions p;
            p.kind = solver::PlanKind::Optimal;
            p.points = 20;
            p.candidates = 200;
            p.radius = bar;
            p.centre = centre;
            auto part = solver::planMeasurements(g, p);
            QVERIFY2(part, part ? "" : part.error().message.c_str());
            parts.push_back(std::move(*part));
        }
        for (std::size_t k = 0; k < 20; ++k)
            for (const solver::MeasurementPlan& part : parts) {
                plan.poses.push_back(part.poses[k]);
                plan.readings.push_back(part.readings[k]);
                plan.barLengths.push_back(part.barLengths[k]);
            }
        solver::ProgramOptions o;
        o.rangeMm = 0.3;
        const auto program = solver::buildMeasurementProgram(g, plan, centre, 150.0, o);
        QVERIFY2(program, program ? "" : program.error().message.c_str());
        QCOMPARE(program->poses.size(), std::size_t{40});
        QVERIFY(program->maxRangeDeviationMm <= o.rangeMm);
        const QString file = m_dir.filePath(QStringLiteral("bars.nc"));
        storage::AxisProgramWriter writer(file);
        QVERIFY(writer.open({"measurement", {{"centre_mm", "x"}}}));
        for (const AxisBlock& b : program->blocks)
            QVERIFY(writer.write(b));
        QVERIFY(writer.commit());
        const Check c = followProgram(file, centre, 0.0, o.dwellSeconds, o.captureCode, o.feedMmPerMin, 60);
        QVERIFY2(c.problem.isEmpty(), qPrintable(c.problem));
        QCOMPARE(c.poses, 40);
        QCOMPARE(c.barChanges, 1);
        QVERIFY2(c.worstRangeMm <= o.rangeMm, qPrintable(QString::number(c.worstRangeMm)));
        for (int k = 0; k < 40; ++k) {
            QCOMPARE(c.capturedBars[static_cast<std::size_t>(k)], k < 20 ? 100.0 : 300.0);
            const solver::ProgramPose& pose = program->poses[static_cast<std::size_t>(k)];
            QCOMPARE(pose.barMm, c.capturedBars[static_cast<std::size_t>(k)]);
            QCOMPARE(plan.barLengths[static_cast<std::size_t>(pose.planIndex)], pose.barMm);
            QVERIFY((plan.poses[static_cast<std::size_t>(pose.planIndex)].q - c.capturedTips[static_cast<std::size_t>(k)]).norm() < 1e-5);
            QVERIFY(std::abs((c.capturedTips[static_cast<std::size_t>(k)] - centre).norm() - pose.barMm) < 1e-5);
        }
        // A pose off its own bar's sphere is refused.
        solver::MeasurementPlan wrong = plan;
        wrong.barLengths[3] = 150.0;
        const auto refused = solver::buildMeasurementProgram(g, wrong, centre, 150.0, o);
        QVERIFY(!refused);
        QVERIFY2(refused.error().message.find("plan pose 4") != std::string::npos, refused.error().message.c_str());
    }

    void tighterRangeInsertsMoreBlocks()
    {
        const model::MachineGeometry g;
        const solver::PlanOptions p;
        const auto plan = solver::planMeasurements(g, p);
        QVERIFY(plan);
        int previous = -1;
        for (const double range : {1.0, 0.3, 0.05}) {
            solver::ProgramOptions o;
            o.rangeMm = range;
            const auto program = solver::buildMeasurementProgram(g, *plan, p.centre, p.radius, o);
            QVERIFY(program);
            QVERIFY(program->maxRangeDeviationMm <= range);
            QVERIFY(program->motionBlocks > previous);
            previous = program->motionBlocks;
        }
    }

    void orderIsShorterThanThePlanOrder()
    {
        const model::MachineGeometry g;
        solver::PlanOptions p;
        p.points = 80;
        const auto plan = solver::planMeasurements(g, p);
        QVERIFY(plan);
        const auto program = solver::buildMeasurementProgram(g, *plan, p.centre, p.radius);
        QVERIFY(program);
        double planOrder = 0;
        for (std::size_t k = 1; k < program->poses.size(); ++k) {
            const model::Machine nominal{g, {}};
            const auto axes = [&](std::size_t i) {
                model::IkSolution s;
                s.joints = plan->readings[i];
                s.actuators = model::actuatorReadings(nominal, plan->readings[i]);
                return model::axisValues(s);
            };
            planOrder += solver::axisTravel(g, axes(k - 1), axes(k));
        }
        qInfo("axis travel: plan order %.0f, nearest neighbour %.0f, chosen %.0f", planOrder, program->nearestNeighbourMetric,
              program->travelMetric);
        QVERIFY(program->travelMetric < 0.5 * planOrder);
    }

    void refusals()
    {
        const model::MachineGeometry g;
        const solver::PlanOptions p;
        const auto plan = solver::planMeasurements(g, p);
        QVERIFY(plan);
        // A centre the plan was not made for: the poses are not on the bar's sphere.
        const auto off = solver::buildMeasurementProgram(g, *plan, p.centre + Eigen::Vector3d(0, 0, 5), p.radius);
        QVERIFY(!off);
        QVERIFY(off.error().message.find("not on the 150 mm sphere") != std::string::npos);
        solver::ProgramOptions o;
        o.captureCode = "M30";
        QVERIFY(!solver::buildMeasurementProgram(g, *plan, p.centre, p.radius, o));
        o.captureCode = "X1";
        QVERIFY(!solver::buildMeasurementProgram(g, *plan, p.centre, p.radius, o));
        o = {};
        o.rangeMm = 0;
        QVERIFY(!solver::buildMeasurementProgram(g, *plan, p.centre, p.radius, o));
        o = {};
        o.feedMmPerMin = -1;
        QVERIFY(!solver::buildMeasurementProgram(g, *plan, p.centre, p.radius, o));
        // A pose outside the strokes.
        solver::MeasurementPlan bad = *plan;
        bad.poses[3].q = p.centre + Eigen::Vector3d(0, 0, -p.radius);
        bad.poses[3].w = Eigen::Vector3d(0, 0, 1);
        const auto outside = solver::buildMeasurementProgram(g, bad, p.centre, p.radius);
        QVERIFY(!outside);
        QVERIFY2(outside.error().message.find("plan pose 4") != std::string::npos, outside.error().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestMeasurementProgram)
#include "tst_measurementprogram.moc"
