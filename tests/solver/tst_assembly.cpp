// Recordings → sessions (machine-io §3): the strict streaming readers of both logs, the dwell
// detector's median rule, and the whole chain plan → program → simulated recordings → assembled
// session → calibration, with the hard cases: an offset near the search limit, a dwell shorter
// than --min-dwell-s, a pose revisited, columns in another order, one recording much longer than
// the other, a vibrating dwell left out, missing poses, nothing written on refusal.

#include "core/RecordingAssembly.h"
#include "model/Units.h"
#include "solver/Assembly.h"
#include "solver/CircularTest.h"
#include "solver/Identification.h"
#include "solver/Prototype.h"
#include "solver/RecordingSimulation.h"
#include "solver/SteadyRunDetector.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ParameterFile.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "storage/RecordingFiles.h"
#include "storage/SessionFile.h"
#include "tests/MeasurementProgram.h"
#include "tests/ProcessRunner.h"
#include "tests/FileHelpers.h"
#include "tests/TestData.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

using hc::test::readAll;
using hc::test::writeAll;

namespace {

/// The run a test asks for: a program on the paper prototype and the two logs of it.
struct Run {
    QString program, machineLog, ballbarLog;
    test::WrittenProgram written;
    solver::RecordingSimulationSummary summary;
};

constexpr double kBarMm = 150.0;
const Eigen::Vector3d kCentre(0, 0, 1500);

test::ProgramOptions programOptions()
{
    test::ProgramOptions o;
    o.plan.points = 24;
    o.plan.radius = kBarMm;
    o.plan.centre = kCentre;
    return o;
}

solver::RecordingSimulationOptions simulationOptions()
{
    solver::RecordingSimulationOptions o;
    o.centre = kCentre;
    o.barLengthMm = kBarMm;
    return o;
}

std::expected<Run, QString> makeRun(const QString& dir, const QString& name, const test::ProgramOptions& p,
                                    const solver::RecordingSimulationOptions& s, const model::Machine& truth)
{
    Run run;
    run.program = dir + u"/"_s + name + u".nc"_s;
    run.machineLog = dir + u"/"_s + name + u"-machine.csv"_s;
    run.ballbarLog = dir + u"/"_s + name + u"-ballbar.csv"_s;
    auto written = test::writeMeasurementProgram(run.program, p);
    if (!written)
        return std::unexpected(written.error());
    run.written = *written;
    std::vector<model::AxisBlock> blocks;
    const auto read = storage::readAxisProgram(run.program, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        blocks.push_back(b);
        return {};
    });
    if (!read)
        return std::unexpected(read.error().toString());
    storage::RecordingWriter machine(run.machineLog), ballbar(run.ballbarLog);
    if (!machine.openMachineLog() || !ballbar.openBallbarLog(s.barLengthMm))
        return std::unexpected(u"cannot open the logs"_s);
    const auto summary = solver::simulateRecordings(
        truth, blocks, s, [&](const model::MachineSample& m) { return machine.write(m).has_value(); },
        [&](const model::BallbarSample& b) { return ballbar.write(b).has_value(); });
    if (!summary)
        return std::unexpected(QString::fromStdString(summary.error().message));
    if (!machine.commit() || !ballbar.commit())
        return std::unexpected(u"cannot commit the logs"_s);
    run.summary = *summary;
    return run;
}

core::RecordingAssemblyParams params(const Run& run, bool withProgram = true)
{
    core::RecordingAssemblyParams p;
    p.machineLog = run.machineLog;
    p.ballbarLog = run.ballbarLog;
    if (withProgram)
        p.program = run.program;
    p.centre = kCentre;
    return p;
}

/// The largest |measured − true| ball-bar length (µm) over the session: the truth's distance
/// from its centre to the tool at the session's averaged encoder readings.
double worstLengthErrorUm(const model::MeasurementSession& session, const model::Machine& truth)
{
    const Eigen::Vector3d centre = kCentre + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);
    double worst = 0;
    for (const model::Measurement& m : session.measurements) {
        const model::ToolPose tool = model::forwardKinematics(truth, m.readings());
        worst = std::max(worst, std::abs((tool.q - centre).norm() - m.length) * 1000.0);
    }
    return worst;
}

double gAfter(const model::Machine& truth, const model::MeasurementSession& session)
{
    const auto summary = solver::calibrate(truth.geometry, session, {});
    if (!summary.ok())
        qFatal("calibration failed: %s", summary.message.c_str());
    const model::Machine model{truth.geometry, summary.estimate};
    const auto circle = solver::simulateCircle(truth, &model);
    if (!circle)
        qFatal("circle failed: %s", circle.error().message.c_str());
    return circle->analysis.G_um;
}

} // namespace

class TestAssembly final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    model::Machine m_truth;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { m_truth = paperTruth(); }

    void readersTakeAnyColumnOrderAndRefuseWithLineAndColumn_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<bool>("machine");
        QTest::addColumn<QString>("error"); // empty: accepted
        const QByteArray m = "# hybridcal machine log\n";
        const QByteArray b = "# hybridcal ballbar log\n# ballbar_calibrated_mm: 150.00123\n";
        QTest::newRow("machine, other order")
            << m + "d3_mm,time_s,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm\n1,0,2,3,4,5,6,7,8\n1,0.01,2,3,4,5,6,7,8\n" << true << QString();
        QTest::newRow("ballbar, other order") << b + "deviation_um,time_s\n3.5,10\n3.25,10.02\n" << false << QString();
        QTest::newRow("non-numeric")
            << m + "time_s,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm\n0,1,2,3,4,5,6,7,8\n0.01,1,2,x,4,5,6,7,8\n" << true
            << u"bad.csv:4:10: column 't3_mm': 'x' is not a finite number"_s;
        QTest::newRow("time not increasing") << b + "time_s,deviation_um\n1,0\n1,0\n" << false
                                             << u"bad.csv:5:1: time 1 s is not after the previous row's 1 s (line 4): times must increase strictly"_s;
        QTest::newRow("nan") << b + "time_s,deviation_um\n1,nan\n" << false << u"bad.csv:4:3: column 'deviation_um': 'nan' is not a finite number"_s;
        QTest::newRow("no calibrated length") << QByteArray("# hybridcal ballbar log\ntime_s,deviation_um\n1,0\n") << false
                                              << u"bad.csv: missing required metadata '# ballbar_calibrated_mm: L' (the calibrated bar length, before the header)"_s;
        QTest::newRow("calibrated length twice") << b + "# ballbar_calibrated_mm: 150\ntime_s,deviation_um\n1,0\n" << false
                                                 << u"bad.csv:3:1: metadata 'ballbar_calibrated_mm' given twice (first on line 2)"_s;
        QTest::newRow("a ball-bar log as the machine log") << b + "time_s,deviation_um\n1,0\n" << true << u"bad.csv:1:1: this is a ballbar log, not a machine log"_s;
        QTest::newRow("unknown column") << b + "time_s,deviation_um,temp\n1,0,20\n" << false
                                        << u"bad.csv:3:21: unknown column 'temp' (expected time_s,deviation_um)"_s;
        QTest::newRow("missing column") << m + "time_s,theta1_deg\n1,0\n" << true << u"bad.csv:2: missing column 'theta2_deg'"_s;
        QTest::newRow("wrong cell count") << b + "time_s,deviation_um\n1,0,3\n" << false << u"bad.csv:4: 3 cells in this row, the header has 2"_s;
        QTest::newRow("no rows") << b + "time_s,deviation_um\n" << false << u"bad.csv:3: no data rows after the header"_s;
    }
    void readersTakeAnyColumnOrderAndRefuseWithLineAndColumn()
    {
        QFETCH(QByteArray, text);
        QFETCH(bool, machine);
        QFETCH(QString, error);
        const QString file = path(u"bad.csv"_s);
        QVERIFY(writeAll(file, text));
        QString got;
        std::vector<double> firstRow;
        if (machine) {
            storage::MachineLogReader r(file);
            model::MachineSample s;
            for (;;) {
                const auto more = r.next(s);
                if (!more) {
                    got = more.error().toString();
                    break;
                }
                if (!*more)
                    break;
                if (firstRow.empty())
                    firstRow.assign(s.readings.begin(), s.readings.end());
            }
        } else {
            storage::BallbarLogReader r(file);
            model::BallbarSample s;
            for (;;) {
                const auto more = r.next(s);
                if (!more) {
                    got = more.error().toString();
                    break;
                }
                if (!*more)
                    break;
                if (firstRow.empty())
                    firstRow = {s.time, s.deviationUm, r.calibratedLengthMm()};
            }
        }
        if (!error.isEmpty()) {
            QCOMPARE(got.mid(got.indexOf(u"bad.csv"_s)), error);
            return;
        }
        QCOMPARE(got, QString());
        if (machine)
            QCOMPARE(firstRow, (std::vector<double>{2, 3, 4, 5, 6, 7, 8, 1})); // mapped by name, not by position
        else
            QCOMPARE(firstRow, (std::vector<double>{10, 3.5, 150.00123}));
    }

    void plannedPosesOnSeveralBars()
    {
        // The M00 stops name the bars ("attach/change to the L mm bar", "remove the L mm bar").
        QCOMPARE(solver::barStopComment("change to the 300 mm bar")->mm, 300.0);
        QVERIFY(solver::barStopComment("remove the 100 mm bar")->removal);
        QVERIFY(!solver::barStopComment("attach the 150.5 mm bar")->removal);
        QVERIFY(!solver::barStopComment("attach the ball-bar"));
        QVERIFY(!solver::barStopComment("change to the -3 mm bar"));
        QVERIFY(!solver::barStopComment("remove the 100 mm bars"));

        const QByteArray head = "(hybridcal measurement program)\n(capture_code: M100)\n(axis_letters: UVWAB)\nG90 G21 G93\n";
        const QByteArray program = head
                                   + "G00 U918.15 V990.22 W976.05 A-127.2 B3.8\nM00 (attach the 100 mm bar)\nG04 P2\nM100 (pose 1)\n" // lines 5-8
                                     "M00 (remove the 100 mm bar)\nG00 U1000 V1001 W1002 A10 B4\nM00 (change to the 300 mm bar)\n"
                                     "G04 P2\nM100 (pose 2)\nM30\n"; // pose 2 on line 13
        QVERIFY(writeAll(path(u"bars.nc"_s), program));
        const auto poses = core::readPlannedPosesFromProgram(path(u"bars.nc"_s));
        QVERIFY2(poses, poses ? "" : qPrintable(poses.error().toString()));
        QCOMPARE(poses->size(), std::size_t(2));
        QCOMPARE((*poses)[0].barMm, std::optional<double>(100.0));
        QCOMPARE((*poses)[1].barMm, std::optional<double>(300.0));
        QCOMPARE((*poses)[0].line, 8);
        QCOMPARE((*poses)[1].line, 13);
        QCOMPARE((*poses)[1].axes[0], 1000.0);
        // Each pose's G04 and the stops around it: pose 1 between the attach and the removal
        // stop (both), pose 2 after a change stop.
        QCOMPARE((*poses)[0].dwellSeconds, std::optional<double>(2.0));
        QVERIFY((*poses)[0].stopBefore && (*poses)[0].stopAfter);
        QVERIFY((*poses)[1].stopBefore && !(*poses)[1].stopAfter);

        // Averaged over the programmed dwell only: a standstill the G04 starts and an M00 stop
        // goes on with (the bar may be lifted in it); not one that starts with a stop.
        std::vector<solver::PlannedPose> plan(2);
        plan[0].number = 1;
        plan[0].axes << 10, 20, 30, 40, 50;
        plan[0].dwellSeconds = 2.0;
        plan[0].stopAfter = true;
        plan[1] = plan[0];
        plan[1].number = 2;
        plan[1].axes[0] = 11;
        plan[1].stopBefore = true;
        std::vector<solver::Dwell> dwells(2);
        for (std::size_t k = 0; k < 2; ++k) {
            dwells[k].start = 100.0 + 10.0 * static_cast<double>(k);
            dwells[k].end = dwells[k].start + 8.0;
            dwells[k].machineSamples = 100;
            dwells[k].mean = {0, 0, 0, 40, 50, 10.0 + static_cast<double>(k), 20, 30};
        }
        QCOMPARE(solver::limitToProgrammedDwells(dwells, plan, {}), 1);
        QCOMPARE(dwells[0].windowEnd, std::optional<double>(102.0));
        QVERIFY(!dwells[1].windowEnd);
        solver::DwellBallbarAverager averager(dwells, 0.0, 0.25);
        for (int i = 0; i <= 180; ++i) { // 100 … 118 s: 1 µm up to 2 s into each dwell, then 50 µm (the bar lifted)
            const double t = 100.0 + 0.1 * i;
            averager.add({t, std::fmod(t - 100.0, 10.0) <= 2.0 + 1e-9 ? 1.0 : 50.0});
        }
        averager.finish();
        QCOMPARE(dwells[0].ballbarSamples, std::int64_t(18)); // 100.3 … 102.0 s
        QCOMPARE(dwells[0].ballbarMeanUm, 1.0);
        QVERIFY(dwells[1].ballbarMeanUm > 30); // the whole dwell
        // A capture between a removal and the next bar: refused with its line.
        QVERIFY(writeAll(path(u"nobar.nc"_s), head + "G00 U918.15 V990.22 W976.05 A-127.2 B3.8\nM00 (attach the 100 mm bar)\n"
                                                      "M00 (remove the 100 mm bar)\nG04 P2\nM100 (pose 1)\nM30\n"));
        const auto noBar = core::readPlannedPosesFromProgram(path(u"nobar.nc"_s));
        QVERIFY(!noBar);
        QVERIFY2(noBar.error().toString().contains(u"nobar.nc:9"_s) && noBar.error().toString().contains(u"no bar attached"_s),
                 qPrintable(noBar.error().toString()));
        // A single-bar program names no bar.
        QVERIFY(writeAll(path(u"onebar.nc"_s), head + "G00 U918.15 V990.22 W976.05 A-127.2 B3.8\nM00 (attach the ball-bar)\nG04 P2\nM100 (pose 1)\nM30\n"));
        const auto one = core::readPlannedPosesFromProgram(path(u"onebar.nc"_s));
        QVERIFY(one && one->size() == 1 && !one->front().barMm);

        // The pose sheet's optional last column bar_mm.
        const QByteArray sheetHead = "# hybridcal pose sheet\npose,x_mm,y_mm,z_mm,wx,wy,wz,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm";
        const QByteArray row = "0,0,1600,0,0,1,0,0,100,10,4,1000,1001,1002";
        QVERIFY(writeAll(path(u"bars.csv"_s), sheetHead + ",bar_mm\n1," + row + ",100\n2," + row + ",300\n"));
        const auto sheet = core::readPlannedPosesFromSheet(path(u"bars.csv"_s));
        QVERIFY2(sheet, sheet ? "" : qPrintable(sheet.error().toString()));
        QCOMPARE((*sheet)[1].barMm, std::optional<double>(300.0));
        QCOMPARE((*sheet)[1].line, 4);
        QVERIFY(writeAll(path(u"nobars.csv"_s), sheetHead + "\n1," + row + "\n"));
        const auto plain = core::readPlannedPosesFromSheet(path(u"nobars.csv"_s));
        QVERIFY(plain && !plain->front().barMm);
        QVERIFY(writeAll(path(u"badbar.csv"_s), sheetHead + ",bar_mm\n1," + row + ",100\n2," + row + ",0\n"));
        const auto bad = core::readPlannedPosesFromSheet(path(u"badbar.csv"_s));
        QVERIFY(!bad);
        QVERIFY2(bad.error().toString().contains(u"badbar.csv:4:"_s) && bad.error().toString().contains(u"bar_mm"_s),
                 qPrintable(bad.error().toString()));
    }

    void dwellsFollowTheMedianRule()
    {
        // One channel, tolerance 1: −0.9, 0, 0.9 repeated has its median 0 within 1 of every
        // value (a dwell, though max − min > 1); a lone 1.5 among zeros is 1.5 from the median
        // (it breaks the dwell).
        solver::SteadyRunDetector alternating({.tolerances = {1.0}, .minDuration = 1.0, .settle = 0.2});
        for (int k = 0; k < 300; ++k) {
            const double v = k < 100 ? 0.01 * k * 100 : 0.9 * (k % 3 - 1); // a ramp of 1 per sample, then the dwell
            alternating.add(0.01 * k, &v);
        }
        alternating.finish();
        QCOMPARE(alternating.runs().size(), std::size_t(1));
        QVERIFY(std::abs(alternating.runs()[0].first - 1.0) < 0.015);
        QCOMPARE(alternating.runs()[0].last, 2.99);
        QVERIFY(std::abs(alternating.runs()[0].mean[0]) < 0.01);

        solver::SteadyRunDetector spike({.tolerances = {1.0}, .minDuration = 1.0, .settle = 0.0});
        for (int k = 0; k < 400; ++k) {
            const double v = k == 250 ? 1.5 : 0.0;
            spike.add(0.01 * k, &v);
        }
        spike.finish();
        QCOMPARE(spike.runs().size(), std::size_t(2));
        QCOMPARE(spike.runs()[0].last, 2.49);
        // The next interval would start with the spike, but the spike is 1.5 from the median of
        // it and two zeros: it starts after the spike.
        QCOMPARE(spike.runs()[1].first, 2.51);
        // Shorter than the minimum: nothing.
        solver::SteadyRunDetector shortOne({.tolerances = {1.0}, .minDuration = 1.0, .settle = 0.0});
        for (int k = 0; k < 300; ++k) {
            const double v = (k / 90) * 10.0; // 0.9 s steps
            shortOne.add(0.01 * k, &v);
        }
        shortOne.finish();
        QCOMPARE(shortOne.runs().size(), std::size_t(0));
        // A dwell much longer than the tree's pending samples (it is filled lazily, 4096 at a
        // time at most): −0.9, 0, 0.9 needs the median at every sample; a lone 1.5 after 7000
        // samples still breaks it, and the next run starts after it.
        solver::SteadyRunDetector longOne({.tolerances = {1.0}, .minDuration = 1.0, .settle = 0.0});
        for (int k = 0; k < 12000; ++k) {
            const double v = k == 7000 ? 1.5 : 0.9 * (k % 3 - 1);
            longOne.add(0.01 * k, &v);
        }
        longOne.finish();
        QCOMPARE(longOne.runs().size(), std::size_t(2));
        QCOMPARE(longOne.runs()[0].samples, std::int64_t(6999)); // from 0.01 s: −0.9, 0, 0.9, −0.9 has the median −0.45, 1.35 from 0.9
        QCOMPARE(longOne.runs()[1].first, 70.03);
        QCOMPARE(longOne.runs()[1].samples, std::int64_t(4997));
        QVERIFY(std::abs(longOne.runs()[0].mean[0]) < 1e-3);
        // After 5000 zeros and a 0.9 (within 1 of every value), a 1.8 is 1.8 from the median 0
        // (read from the tree after its lazy filling): the run ends and the next starts with it.
        solver::SteadyRunDetector shifted({.tolerances = {1.0}, .minDuration = 1.0, .settle = 0.0});
        for (int k = 0; k < 6000; ++k) {
            const double v = k < 5000 ? 0.0 : (k < 5001 ? 0.9 : 1.8);
            shifted.add(0.01 * k, &v);
        }
        shifted.finish();
        QCOMPARE(shifted.runs().size(), std::size_t(2));
        QCOMPARE(shifted.runs()[0].samples, std::int64_t(5001));
        QCOMPARE(shifted.runs()[1].first, 50.01);
    }

    void assembledLengthsAgreeWithTheTruthAndCalibrateAsWell()
    {
        auto s = simulationOptions();
        s.clockOffsetSeconds = 37.4567;
        const auto run = makeRun(m_dir.path(), u"plain"_s, programOptions(), s, m_truth);
        QVERIFY2(run, run ? "" : qPrintable(run.error()));
        const auto out = core::assembleRecordings(params(*run));
        QVERIFY2(out, out ? "" : qPrintable(out.error().message));
        const auto& r = out->result;
        QCOMPARE(static_cast<int>(r.session.measurements.size()), 24);
        QVERIFY2(std::abs(r.clockOffsetSeconds - 37.4567) <= 0.010, qPrintable(QString::number(r.clockOffsetSeconds, 'f', 6)));
        QVERIFY(r.missingPoses.empty());
        const double worst = worstLengthErrorUm(r.session, m_truth);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
        for (std::size_t i = 0; i < r.session.measurements.size(); ++i)
            QCOMPARE(r.measurementPoses[i], std::optional<int>(static_cast<int>(i) + 1));
        // The M00 stop and pose 1's dwell are one dwell; the ball-bar starts at the end of the stop.
        // 50 Hz over the 2 s dwell less the transient (~0.15 s) and --settle-s.
        QVERIFY(r.session.measurements[5].samples.value() >= 70);
        qInfo("offset %.6f s (%d edges), worst length error %.4f um", r.clockOffsetSeconds, out->estimate.edgesUsed, worst);

        // Calibrates as well as a session measured directly at the same poses.
        const auto direct = solver::simulateSession(m_truth, kCentre, run->written.poses, {.noise = {.ballbarUm = 0, .actuatorUm = 0}});
        QVERIFY(direct);
        const double gAssembled = gAfter(m_truth, r.session), gDirect = gAfter(m_truth, *direct);
        qInfo("G after: assembled %.4f um, direct %.4f um", gAssembled, gDirect);
        QVERIFY2(gAssembled <= gDirect * 1.1 + 0.1, qPrintable(u"%1 vs %2"_s.arg(gAssembled).arg(gDirect)));

        // The session file carries the new columns and reads back the same.
        const QString file = path(u"plain-session.csv"_s);
        QVERIFY(storage::writeSessionFile(file, r.session));
        const auto back = storage::readSessionFile(file);
        QVERIFY2(back, back ? "" : qPrintable(back.error().toString()));
        QCOMPARE(back->clockOffsetSeconds, r.session.clockOffsetSeconds);
        QCOMPARE(back->measurements.size(), r.session.measurements.size());
        for (std::size_t i = 0; i < back->measurements.size(); ++i) {
            QCOMPARE(back->measurements[i].length, r.session.measurements[i].length);
            QCOMPARE(back->measurements[i].lengthStdUm, r.session.measurements[i].lengthStdUm);
            QCOMPARE(back->measurements[i].samples, r.session.measurements[i].samples);
        }
        QVERIFY(readAll(file).contains("length_mm,length_std_um,samples\n"));

        // Stored and exported, the new values come back (schema 6), and so does an old session's absence of them.
        auto db = storage::Database::open(path(u"assembled.sqlite"_s));
        QVERIFY2(db, db ? "" : qPrintable(db.error().message));
        const auto profiles = storage::ProfileRepository(*db).list();
        QVERIFY(profiles && !profiles->isEmpty());
        const auto imported = storage::importSessionFile(*db, file, profiles->front().id);
        QVERIFY2(imported, imported ? "" : qPrintable(imported.error().message));
        const auto stored = storage::SessionRepository(*db).get(imported->sessionId);
        QVERIFY(stored);
        QCOMPARE(stored->clockOffsetSeconds, r.session.clockOffsetSeconds);
        const model::MeasurementSession exported = storage::toMeasurementSession(*stored);
        QCOMPARE(exported.clockOffsetSeconds, r.session.clockOffsetSeconds);
        for (std::size_t i = 0; i < exported.measurements.size(); ++i) {
            QCOMPARE(exported.measurements[i].lengthStdUm, r.session.measurements[i].lengthStdUm);
            QCOMPARE(exported.measurements[i].samples, r.session.measurements[i].samples);
        }
        QCOMPARE(storage::formatSession(exported).mid(storage::formatSession(exported).indexOf("theta1_deg")),
                 readAll(file).mid(readAll(file).indexOf("theta1_deg")));
    }
    void hardCasesAssembleWithTheirReasons()
    {
        // Offset near the ±120 s limit, noise, pose 5 vibrating, pose 9 dwelling 0.5 s (shorter
        // than --min-dwell-s), pose 3 visited again after pose 12, the ball-bar recording 600 s
        // longer than the machine.
        auto p = programOptions();
        p.dwellOverrides = {{9, 0.5}};
        for (int k = 1; k <= 24; ++k) {
            p.order.push_back(k);
            if (k == 12)
                p.order.push_back(3);
        }
        auto s = simulationOptions();
        s.clockOffsetSeconds = 115.0;
        s.ballbarNoiseUm = 0.25;
        s.encoderNoiseUm = 0.05;
        s.disturbedPoses = {5};
        s.ballbarExtraSeconds = 600;
        s.seed = 7;
        const auto run = makeRun(m_dir.path(), u"hard"_s, p, s, m_truth);
        QVERIFY2(run, run ? "" : qPrintable(run.error()));
        const auto out = core::assembleRecordings(params(*run));
        QVERIFY2(out, out ? "" : qPrintable(out.error().message));
        const auto& r = out->result;
        QVERIFY2(std::abs(r.clockOffsetSeconds - 115.0) <= 0.010, qPrintable(QString::number(r.clockOffsetSeconds, 'f', 6)));
        QCOMPARE(r.missingPoses, (std::vector<int>{5, 9}));
        QCOMPARE(r.revisitedPoses, (std::vector<int>{3}));
        QCOMPARE(static_cast<int>(r.session.measurements.size()), 24 - 2 + 1);
        QCOMPARE(r.leftOut.size(), std::size_t(1));
        QCOMPARE(r.leftOut[0].pose, std::optional<int>(5));
        QVERIFY2(QString::fromStdString(r.leftOut[0].reason).contains(u"standard deviation"_s), r.leftOut[0].reason.c_str());
        QVERIFY(r.maxStdUm > 0.1 && r.maxStdUm < 0.5); // uniform ±0.25 µm: σ ≈ 0.14 µm
        const double worst = worstLengthErrorUm(r.session, m_truth);
        qInfo("offset %.6f s, worst length error %.4f um, max std %.3f um", r.clockOffsetSeconds, worst, r.maxStdUm);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));

        // Calibrates as well as a session measured directly, pose by pose, with the same noise.
        std::vector<solver::TargetPose> poses;
        for (const std::optional<int>& k : r.measurementPoses)
            poses.push_back(run->written.poses[static_cast<std::size_t>(*k - 1)]);
        solver::SimulationOptions direct;
        direct.noise.ballbarUm = 0.25;
        direct.noise.actuatorUm = 0.05; // the encoder noise of the recordings (the revisited pose reads differently)
        direct.noise.encoderArcsec = 0.05;
        direct.noise.linearEncoderUm = 0.05;
        direct.seed = 7;
        const auto session = solver::simulateSession(m_truth, kCentre, poses, direct);
        QVERIFY(session);
        const double gAssembled = gAfter(m_truth, r.session), gDirect = gAfter(m_truth, *session);
        qInfo("G after: assembled %.4f um, direct %.4f um", gAssembled, gDirect);
        QVERIFY2(gAssembled <= std::max(1.2 * gDirect, gDirect + 0.3), qPrintable(u"%1 vs %2"_s.arg(gAssembled).arg(gDirect)));

        // The offset given instead of estimated: the same session.
        auto given = params(*run);
        given.options.clockOffsetSeconds = r.clockOffsetSeconds;
        const auto again = core::assembleRecordings(given);
        QVERIFY(again);
        QCOMPARE(storage::formatSession(again->result.session), storage::formatSession(r.session));
    }

    void columnsInAnotherOrderAndALongerMachineLog()
    {
        auto s = simulationOptions();
        s.clockOffsetSeconds = -115.0;
        s.machineExtraSeconds = 300;
        s.ballbarNoiseUm = 0.2;
        const auto run = makeRun(m_dir.path(), u"long"_s, programOptions(), s, m_truth);
        QVERIFY2(run, run ? "" : qPrintable(run.error()));
        const auto out = core::assembleRecordings(params(*run, false));
        QVERIFY2(out, out ? "" : qPrintable(out.error().message));
        QVERIFY2(std::abs(out->result.clockOffsetSeconds + 115.0) <= 0.010, qPrintable(QString::number(out->result.clockOffsetSeconds, 'f', 6)));
        // Without the program the M00 stop + pose 1 and the last pose + the 300 s at rest are
        // dwells like any other: all 24 are measurements.
        QCOMPARE(static_cast<int>(out->result.session.measurements.size()), 24);

        // The same logs with their columns permuted (and blank lines, CRLF): the same session.
        auto permute = [](const QString& from, const QString& to, const std::vector<int>& order) {
            QByteArray outText;
            for (const QByteArray& line : readAll(from).split('\n')) {
                if (line.isEmpty() || line.startsWith('#')) {
                    outText += line + "\r\n\r\n";
                    continue;
                }
                const QList<QByteArray> cells = line.split(',');
                QList<QByteArray> moved;
                for (const int k : order)
                    moved << cells[k];
                outText += moved.join(',') + "\r\n";
            }
            return writeAll(to, outText);
        };
        Run permuted = *run;
        permuted.machineLog = path(u"long-machine-permuted.csv"_s);
        permuted.ballbarLog = path(u"long-ballbar-permuted.csv"_s);
        QVERIFY(permute(run->machineLog, permuted.machineLog, {8, 3, 0, 5, 1, 7, 2, 6, 4}));
        QVERIFY(permute(run->ballbarLog, permuted.ballbarLog, {1, 0}));
        QVERIFY(readAll(permuted.machineLog).contains("d3_mm,t3_mm,time_s,"));
        const auto back = core::assembleRecordings(params(permuted, false));
        QVERIFY2(back, back ? "" : qPrintable(back.error().message));
        auto withoutNotes = [](model::MeasurementSession session) {
            session.notes.clear();
            return storage::formatSession(session);
        };
        QCOMPARE(withoutNotes(back->result.session), withoutNotes(out->result.session));
    }

    void commandLineAssemblesAndRefusesWritingNothing()
    {
        const auto program = test::writeMeasurementProgram(path(u"cli.nc"_s), programOptions());
        QVERIFY(program);
        const QString truth = referencePath("truth-paper.json");
        auto simulate = [&](const QString& name, double offset) {
            return test::runProcess({u"simulate-recordings"_s, u"--program"_s, path(u"cli.nc"_s), u"--truth"_s, truth, u"--centre"_s,
                                     u"0,0,1500"_s, u"--bar-mm"_s, u"150"_s, u"--out-machine"_s, path(name + u"-m.csv"_s),
                                     u"--out-ballbar"_s, path(name + u"-b.csv"_s), u"--clock-offset-s"_s, QString::number(offset),
                                     u"--noise-um"_s, u"0.2"_s, u"--disturb-pose"_s, u"4"_s, u"--seed"_s, u"3"_s});
        };
        const auto sim = simulate(u"cli"_s, 12.5);
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        QCOMPARE(sim.json().value(u"poses"_s).toInt(), 24);
        auto assemble = [&](const QString& name, const QStringList& more) {
            return test::runProcess(QStringList{u"assemble"_s, u"--machine-log"_s, path(name + u"-m.csv"_s), u"--ballbar-log"_s,
                                                path(name + u"-b.csv"_s), u"--centre"_s, u"0,0,1500"_s, u"--program"_s, path(u"cli.nc"_s),
                                                u"--out"_s, path(name + u"-s.csv"_s)}
                                    + more);
        };
        const auto ok = assemble(u"cli"_s, {});
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        const QJsonObject json = ok.json();
        for (const QString& key : {u"measurements"_s, u"dwells"_s, u"left_out"_s, u"missing_poses"_s, u"clock_offset_s"_s, u"max_std_um"_s})
            QVERIFY2(json.contains(key), qPrintable(key));
        QCOMPARE(json.value(u"measurements"_s).toInt(), 23);
        QCOMPARE(json.value(u"missing_poses"_s).toArray(), QJsonArray{4});
        // One bar, no stop after a capture: every dwell averaged whole; the program has no
        // range_mm in its header: --range-mm's default 1 mm.
        QCOMPARE(json.value(u"window"_s).toString(), u"whole dwell"_s);
        QCOMPARE(json.value(u"programmed_windows"_s).toInt(), 0);
        QCOMPARE(json.value(u"range_mm"_s).toDouble(), 1.0);
        const QJsonObject left = json.value(u"left_out"_s).toArray().at(0).toObject();
        QCOMPARE(left.value(u"pose"_s).toInt(), 4);
        QVERIFY(left.value(u"reason"_s).toString().contains(u"standard deviation"_s));
        QVERIFY(left.value(u"end_s"_s).toDouble() > left.value(u"start_s"_s).toDouble());
        QVERIFY(std::abs(json.value(u"clock_offset_s"_s).toDouble() - 12.5) <= 0.01);
        const auto session = storage::readSessionFile(path(u"cli-s.csv"_s));
        QVERIFY2(session, session ? "" : qPrintable(session.error().toString()));
        QCOMPARE(session->measurements.size(), std::size_t(23));
        QVERIFY(session->clockOffsetSeconds.has_value());

        // Refusals write nothing: an offset beyond the search range (exit 1), every dwell too
        // noisy for --max-std-um (exit 1, fewer than 19 measurements), a malformed log (exit 2).
        const auto far = simulate(u"far"_s, 200.0);
        QVERIFY2(far.exitCode == 0, qPrintable(far.err));
        const auto refused = assemble(u"far"_s, {});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains(u"clock offset was not found"_s), qPrintable(refused.err));
        QVERIFY(!QFile::exists(path(u"far-s.csv"_s)));
        const auto strict = assemble(u"cli"_s, {u"--max-std-um"_s, u"0.001"_s, u"--out"_s, path(u"strict-s.csv"_s)});
        QCOMPARE(strict.exitCode, 2); // --out given twice
        QList<QByteArray> lines = readAll(path(u"cli-b.csv"_s)).split('\n');
        lines[1000] = lines[1000].split(',').front() + ",1x.5"; // line 1001
        QVERIFY(writeAll(path(u"bad-b.csv"_s), lines.join('\n')));
        QVERIFY(QFile::copy(path(u"cli-m.csv"_s), path(u"bad-m.csv"_s)));
        const auto bad = assemble(u"bad"_s, {});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(u"bad-b.csv:1001:"_s) && bad.err.contains(u"is not a finite number"_s), qPrintable(bad.err));
        QVERIFY(!QFile::exists(path(u"bad-s.csv"_s)));
        QVERIFY(QFile::copy(path(u"cli-m.csv"_s), path(u"noisy-m.csv"_s)));
        QVERIFY(QFile::copy(path(u"cli-b.csv"_s), path(u"noisy-b.csv"_s)));
        const auto noisy = assemble(u"noisy"_s, {u"--max-std-um"_s, u"0.001"_s});
        QCOMPARE(noisy.exitCode, 1);
        QVERIFY2(noisy.err.contains(u"the identification needs at least 19"_s), qPrintable(noisy.err));
        QVERIFY(!QFile::exists(path(u"noisy-s.csv"_s)));
    }

    void sessionsWithAndWithoutTheNewColumnsRead()
    {
        const QByteArray head = "# centre_mm: 0,0,1500\n";
        const QByteArray row = "1,2,1000,4,5,1000,1001,1002,150.001";
        auto parse = [&](const QByteArray& text) { return storage::parseSession(text, u"s.csv"_s); };
        const auto old = parse(head + "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n" + row + "\n");
        QVERIFY(old);
        QVERIFY(!old->measurements[0].samples && !old->clockOffsetSeconds);
        QVERIFY(!storage::formatSession(*old).contains("samples"));
        const auto assembled = parse(head + "# clock_offset_s: -3.25\nsamples,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm,length_std_um\n77,"
                                     + row + ",0.125\n");
        QVERIFY2(assembled, assembled ? "" : qPrintable(assembled.error().toString()));
        QCOMPARE(assembled->measurements[0].samples, std::optional<std::int64_t>(77));
        QCOMPARE(assembled->measurements[0].lengthStdUm, std::optional<double>(0.125));
        QCOMPARE(assembled->clockOffsetSeconds, std::optional<double>(-3.25));
        const auto half = parse(head + "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm,samples\n" + row + ",5\n");
        QVERIFY(!half);
        QCOMPARE(half.error().toString(), u"s.csv:2: column 'samples' is given without 'length_std_um': the two go together"_s);
        const auto fraction = parse(head + "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm,length_std_um,samples\n" + row + ",0.1,2.5\n");
        QVERIFY(!fraction);
        QCOMPARE(fraction.error().toString(), u"s.csv:3:41: column 'samples': '2.5' is not a positive whole number of samples"_s);
        const auto offset = parse(head + "# clock_offset_s: soon\ntheta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n" + row + "\n");
        QVERIFY(!offset);
        QCOMPARE(offset.error().toString(), u"s.csv:2: clock_offset_s: 'soon' is not a finite number of seconds"_s);
    }
};

QTEST_GUILESS_MAIN(TestAssembly)
#include "tst_assembly.moc"
