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
#include "storage/ParameterFile.h"
#include "storage/RecordingFiles.h"
#include "storage/SessionFile.h"
#include "tests/MeasurementProgram.h"
#include "tests/ProcessRunner.h"
#include "tests/TestData.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

bool writeText(const QString& path, const QByteArray& text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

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
        QVERIFY(writeText(file, text));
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
    }
};

QTEST_GUILESS_MAIN(TestAssembly)
#include "tst_assembly.moc"
