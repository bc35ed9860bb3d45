// The headless command line (conventions §5), run as a user would: the executable, its JSON on
// stdout, its one-line reasons on stderr and its exit codes.

#include "tests/ProcessRunner.h"
#include "tests/TestData.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

class TestCommandLine final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void forwardKinematicsMatchesReference();
    void inverseKinematicsRoundTrip();
    void inverseKinematicsReportsViolations();
    void badInput_data();
    void badInput();
    void negativeValuesAndEqualsForm();
    void helpOfACommand();
    void paperExperiment();
    void calibrateReportHoldsTheSpecKeys();
    void monteCarloSmall();
    void taskPlanRegions();
    void calibrateStoredSession();
    void implausibleFitIsRefused();

private:
    using Run = hc::test::ProcessResult;
    static Run run(const QStringList& arguments) { return hc::test::runProcess(arguments); }
    QTemporaryDir m_dir;
};

void TestCommandLine::initTestCase()
{
    QVERIFY2(QFile::exists(hc::test::hybridcalExecutable()), qPrintable(hc::test::hybridcalExecutable()));
    QVERIFY(m_dir.isValid());
}

void TestCommandLine::forwardKinematicsMatchesReference()
{
    // Row 2 of fk-cases.csv.
    const Run r = run({u"fk"_s, u"--joints"_s, u"14.720810613965,-14.767852771216,51.909579759719,154.123969255481,13.966830918248"_s,
                       u"--params"_s, referencePath("truth-paper.json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray q = r.json().value(u"q_mm"_s).toArray(), w = r.json().value(u"w"_s).toArray(), d = r.json().value(u"actuators_mm"_s).toArray();
    QCOMPARE(q.size(), 3);
    QVERIFY(std::abs(q[0].toDouble() - -456.998123948442) < 1e-9);
    QVERIFY(std::abs(q[2].toDouble() - 1405.709667846694) < 1e-9);
    QVERIFY(std::abs(w[2].toDouble() - 0.880763302366) < 1e-12);
    QVERIFY(std::abs(d[1].toDouble() - 809.465375832861) < 1e-9);
}

void TestCommandLine::inverseKinematicsRoundTrip()
{
    const Run r = run({u"ik"_s, u"--pose"_s, u"30,-20,1550,0,0,1"_s, u"--params"_s, referencePath("truth-paper.json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray j = r.json().value(u"joints"_s).toArray();
    QCOMPARE(j.size(), 5);
    QVERIFY(r.json().value(u"within_limits"_s).toBool());
    QStringList joints;
    for (const auto& v : j)
        joints << QString::number(v.toDouble(), 'g', 17);
    const Run back = run({u"fk"_s, u"--joints"_s, joints.join(u','), u"--params"_s, referencePath("truth-paper.json")});
    QCOMPARE(back.exitCode, 0);
    const QJsonArray q = back.json().value(u"q_mm"_s).toArray();
    QVERIFY(std::abs(q[0].toDouble() - 30) < 1e-9 && std::abs(q[1].toDouble() + 20) < 1e-9 && std::abs(q[2].toDouble() - 1550) < 1e-9);
    const Run negative = run({u"ik"_s, u"--pose"_s, u"30,-20,1550,0.6,0,0.8"_s, u"--branch"_s, u"negative"_s});
    QCOMPARE(negative.exitCode, 0);
    QVERIFY(negative.json().value(u"joints"_s).toArray()[4].toDouble() < 0);
}

void TestCommandLine::inverseKinematicsReportsViolations()
{
    const Run r = run({u"ik"_s, u"--pose"_s, u"0,0,1200,0,0,1"_s});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(!r.json().value(u"within_limits"_s).toBool());
    const QJsonArray v = r.json().value(u"violations"_s).toArray();
    QCOMPARE(v.size(), 3);
    QCOMPARE(v[0].toObject().value(u"limit"_s).toString(), u"d1"_s);
    QVERIFY(v[0].toObject().value(u"excess"_s).toDouble() > 0);
}

void TestCommandLine::badInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown command") << QStringList{u"frobnicate"_s} << u"unknown command"_s;
    QTest::newRow("NaN joint") << QStringList{u"fk"_s, u"--joints"_s, u"0,nan,0,0,0"_s} << u"not a finite number"_s;
    QTest::newRow("too few joints") << QStringList{u"fk"_s, u"--joints"_s, u"0,0"_s} << u"needs 5"_s;
    QTest::newRow("unknown option") << QStringList{u"fk"_s, u"--joint"_s, u"0,0,0,0,0"_s} << u"unknown option --joint"_s;
    QTest::newRow("missing params file") << QStringList{u"fk"_s, u"--joints"_s, u"0,0,0,0,0"_s, u"--params"_s, u"/nonexistent/p.json"_s}
                                         << u"cannot open"_s;
    QTest::newRow("zero approach") << QStringList{u"ik"_s, u"--pose"_s, u"0,0,1471,0,0,0"_s} << u"zero"_s;
    QTest::newRow("non-unit approach") << QStringList{u"ik"_s, u"--pose"_s, u"0,0,1471,0,0.5,0.5"_s} << u"unit"_s;
    QTest::newRow("unreachable") << QStringList{u"ik"_s, u"--pose"_s, u"0,0,-900,0,0,1"_s} << u"base"_s;
    QTest::newRow("bad branch") << QStringList{u"ik"_s, u"--pose"_s, u"0,0,1471,0,0,1"_s, u"--branch"_s, u"up"_s} << u"positive|negative"_s;
    QTest::newRow("calibrate missing file") << QStringList{u"calibrate"_s, u"/nonexistent.csv"_s, u"--out"_s, u"/tmp/x.json"_s} << u"cannot open"_s;
    QTest::newRow("simulate too few points") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--points"_s, u"5"_s, u"--out"_s, u"/tmp/x.csv"_s}
                                             << u"outside [20, 2000]"_s;
    QTest::newRow("truth to an unwritable place") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                                 u"--truth-out"_s, u"/nonexistent/t.json"_s}
                                                  << u"no file was written"_s;
    QTest::newRow("db without session") << QStringList{u"calibrate"_s, referencePath("session-paper-32.csv"), u"--db"_s, u"/tmp/x.sqlite"_s}
                                        << u"--db goes with --session"_s;
    QTest::newRow("flag with a value") << QStringList{u"circle"_s, u"--truth"_s, referencePath("truth-paper.json"), u"--allow-out-of-stroke=yes"_s}
                                       << u"takes no value"_s;
    QTest::newRow("repeated option") << QStringList{u"fk"_s, u"--joints"_s, u"0,0,0,0,0"_s, u"--joints"_s, u"1,0,0,0,0"_s}
                                     << u"option --joints given twice"_s;
    QTest::newRow("repeated option, = form") << QStringList{u"fk"_s, u"--joints=0,0,0,0,0"_s, u"--joints"_s, u"1,0,0,0,0"_s}
                                             << u"option --joints given twice"_s;
    QTest::newRow("repeated flag") << QStringList{u"circle"_s, u"--truth"_s, referencePath("truth-paper.json"), u"--allow-out-of-stroke"_s,
                                                  u"--allow-out-of-stroke"_s}
                                   << u"option --allow-out-of-stroke given twice"_s;
    QTest::newRow("unknown option, = form") << QStringList{u"ik"_s, u"--pose"_s, u"0,0,1471,0,0,1"_s, u"--brnch=negative"_s}
                                            << u"unknown option --brnch (known: --pose, --params, --branch, --preferred-theta4)"_s;
    QTest::newRow("unknown short option") << QStringList{u"fk"_s, u"-j"_s, u"0,0,0,0,0"_s} << u"unknown option -j"_s;
    QTest::newRow("option of another command") << QStringList{u"fk"_s, u"--joints"_s, u"0,0,0,0,0"_s, u"--db"_s, u"x.sqlite"_s}
                                               << u"unknown option --db"_s;
    QTest::newRow("value missing at the end") << QStringList{u"fk"_s, u"--joints"_s} << u"option --joints needs a value"_s;
    QTest::newRow("required option missing") << QStringList{u"montecarlo"_s, u"--threads"_s, u"2"_s} << u"--runs is required"_s;
    QTest::newRow("extra argument") << QStringList{u"fk"_s, u"--joints"_s, u"0,0,0,0,0"_s, u"surplus"_s} << u"unexpected argument 'surplus'"_s;
    QTest::newRow("choice, = form") << QStringList{u"ik"_s, u"--pose=0,0,1471,0,0,1"_s, u"--branch=up"_s}
                                    << u"--branch must be one of positive|negative, not 'up'"_s;
    QTest::newRow("negative value out of range") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                                u"--noise-um"_s, u"-1"_s}
                                                 << u"--noise-um -1 is outside [0, 1000]"_s;
    QTest::newRow("task without a region") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                          u"--plan"_s, u"task"_s, u"--task-circle-weight"_s, u"0"_s}
                                           << u"--task-circle-weight 0 leaves no task"_s;
    QTest::newRow("task box of five numbers") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                             u"--plan"_s, u"task"_s, u"--task-box"_s, u"0,0,1500,100,100"_s}
                                              << u"needs 6"_s;
    QTest::newRow("task box without volume") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                            u"--plan"_s, u"task"_s, u"--task-box"_s, u"0,0,1500,100,0,1600"_s}
                                             << u"--task-box: the task box's corners"_s;
    QTest::newRow("task tool path missing") << QStringList{u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, u"/tmp/hc-never-written.csv"_s,
                                                           u"--plan"_s, u"task"_s, u"--task-toolpath"_s, u"/nonexistent/path.csv"_s}
                                            << u"--task-toolpath: /nonexistent/path.csv"_s;
    QTest::newRow("circle out of stroke") << QStringList{u"circle"_s, u"--truth"_s, referencePath("truth-paper.json"), u"--centre"_s, u"0,0,1500"_s}
                                          << u"leaves the machine's limits"_s;
}

void TestCommandLine::badInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const Run r = run(arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.json().isEmpty());
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QCOMPARE(r.err.trimmed().count(u'\n'), 0); // one line
    QVERIFY(!QFile::exists(u"/tmp/hc-never-written.csv"_s));
}

void TestCommandLine::negativeValuesAndEqualsForm()
{
    // A value may start with '-': `--opt -5,…` and `--opt=-5,…` are the same value.
    const Run spaced = run({u"ik"_s, u"--pose"_s, u"-30,-20,1550,0,0,1"_s, u"--preferred-theta4"_s, u"-5"_s});
    const Run joined = run({u"ik"_s, u"--pose=-30,-20,1550,0,0,1"_s, u"--preferred-theta4=-5"_s});
    QVERIFY2(spaced.exitCode == 0, qPrintable(spaced.err));
    QVERIFY2(joined.exitCode == 0, qPrintable(joined.err));
    QCOMPARE(joined.out, spaced.out);
    // And it is the pose asked for: forward kinematics of the joints gives x = -30 back.
    QStringList joints;
    for (const auto& v : spaced.json().value(u"joints"_s).toArray())
        joints << QString::number(v.toDouble(), 'g', 17);
    const Run back = run({u"fk"_s, u"--joints"_s, joints.join(u',')});
    QCOMPARE(back.exitCode, 0);
    QVERIFY(std::abs(back.json().value(u"q_mm"_s).toArray()[0].toDouble() + 30) < 1e-9);

    // A negative centre reaches the session file, in both forms.
    const QString a = m_dir.filePath(u"centre-a.csv"_s), b = m_dir.filePath(u"centre-b.csv"_s);
    const Run simA = run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--centre"_s, u"-5,0,1500"_s, u"--out"_s, a});
    const Run simB = run({u"simulate"_s, u"--errors=paper"_s, u"--centre=-5,0,1500"_s, u"--out="_s + b});
    QVERIFY2(simA.exitCode == 0, qPrintable(simA.err));
    QVERIFY2(simB.exitCode == 0, qPrintable(simB.err));
    const auto sessionA = hc::storage::readSessionFile(a), sessionB = hc::storage::readSessionFile(b);
    QVERIFY(sessionA && sessionB);
    QCOMPARE(sessionA->centre, Eigen::Vector3d(-5, 0, 1500));
    QCOMPARE(sessionB->centre, sessionA->centre);
    QCOMPARE(sessionB->measurements.size(), sessionA->measurements.size());
    QCOMPARE(sessionB->measurements[3].length, sessionA->measurements[3].length);
}

void TestCommandLine::helpOfACommand()
{
    // The help goes to stdout with exit 0, whatever else is on the line, and nothing runs.
    const QString out = m_dir.filePath(u"never.csv"_s);
    for (const QString& help : {u"--help"_s, u"-h"_s}) {
        const Run r = run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, out, u"--bogus"_s, help});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.outText().startsWith(u"usage: hybridcal simulate --errors paper|random|P.json --out S.csv ["_s), qPrintable(r.outText()));
        QVERIFY(r.outText().contains(u"  --points N "_s) && r.outText().contains(u"(default 32)"_s));
        QVERIFY(r.err.isEmpty());
        QVERIFY(!QFile::exists(out));
    }
    // The defaults the help prints are the ones used: the default session equals one with them given.
    const QString a = m_dir.filePath(u"defaults-a.csv"_s), b = m_dir.filePath(u"defaults-b.csv"_s);
    QCOMPARE(run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, a}).exitCode, 0);
    QCOMPARE(run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, b, u"--seed"_s, u"1"_s, u"--points"_s, u"32"_s, u"--radius"_s, u"150"_s,
                  u"--centre"_s, u"0,0,1500"_s, u"--tilt-deg"_s, u"30"_s, u"--noise-um"_s, u"0.5"_s, u"--plan"_s, u"paper"_s})
                 .exitCode,
             0);
    QFile fa(a), fb(b);
    QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
    QCOMPARE(fb.readAll(), fa.readAll());
}

void TestCommandLine::paperExperiment()
{
    // The README's command sequence: simulate the paper's prototype, calibrate, circle before/after.
    const QString session = m_dir.filePath(u"paper.csv"_s), truth = m_dir.filePath(u"truth.json"_s), model = m_dir.filePath(u"model.json"_s);
    const Run sim = run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"1"_s, u"--out"_s, session, u"--truth-out"_s, truth});
    QCOMPARE(sim.exitCode, 0);
    QCOMPARE(sim.json().value(u"measurements"_s).toInt(), 32);
    const Run cal = run({u"calibrate"_s, session, u"--out"_s, model});
    QCOMPARE(cal.exitCode, 0);
    QCOMPARE(cal.json().value(u"stage1"_s).toObject().value(u"rank"_s).toInt(), 18);
    QCOMPARE(cal.json().value(u"stage2"_s).toObject().value(u"rank"_s).toInt(), 20);
    const Run before = run({u"circle"_s, u"--truth"_s, truth});
    const Run after = run({u"circle"_s, u"--truth"_s, truth, u"--model"_s, model, u"--out"_s, m_dir.filePath(u"after.csv"_s)});
    QCOMPARE(before.exitCode, 0);
    QCOMPARE(after.exitCode, 0);
    for (const char* key : {"G_um", "G_bidirectional_um", "F_max_um", "F_min_um", "raw_max_um", "rigid_max_um"}) {
        QVERIFY2(before.json().contains(QLatin1StringView(key)), key);
        QVERIFY2(after.json().contains(QLatin1StringView(key)), key);
    }
    QCOMPARE(before.json().value(u"centre_offset_um"_s).toArray().size(), 2);
    const double rawBefore = before.json().value(u"raw_max_um"_s).toDouble(), rawAfter = after.json().value(u"raw_max_um"_s).toDouble();
    QVERIFY2(rawAfter < 0.2 * rawBefore, qPrintable(u"raw %1 → %2 µm"_s.arg(rawBefore).arg(rawAfter)));
    QVERIFY(after.json().value(u"rigid_max_um"_s).toDouble() < 0.1 * before.json().value(u"rigid_max_um"_s).toDouble());
    QVERIFY(after.json().value(u"G_um"_s).toDouble() < before.json().value(u"G_um"_s).toDouble());
    QVERIFY(QFile::exists(m_dir.filePath(u"after.csv"_s)));
}

void TestCommandLine::calibrateReportHoldsTheSpecKeys()
{
    const QString report = m_dir.filePath(u"report.json"_s);
    const Run r = run({u"calibrate"_s, referencePath("session-paper-32.csv"), u"--out"_s, m_dir.filePath(u"m.json"_s), u"--report"_s, report,
                       u"--repeat"_s, u"3"_s});
    QCOMPARE(r.exitCode, 0);
    for (const char* stage : {"stage1", "stage2"}) {
        const QJsonObject s = r.json().value(QLatin1StringView(stage)).toObject();
        for (const char* key : {"parameters", "measurements", "rank", "singular_values", "unidentifiable", "residual_rms_um", "termination",
                                "iterations", "solve_seconds"})
            QVERIFY2(s.contains(QLatin1StringView(key)), key);
        QCOMPARE(s.value(u"termination"_s).toString(), u"CONVERGENCE"_s);
        QCOMPARE(s.value(u"measurements"_s).toInt(), 32);
    }
    const QJsonArray combos = r.json().value(u"stage1"_s).toObject().value(u"unidentifiable"_s).toArray();
    QCOMPARE(combos.size(), 8);
    QVERIFY(combos[0].toArray()[0].toObject().contains(u"weight"_s));
    QFile f(report);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(f.readAll()).object().value(u"stage1"_s).toObject().value(u"rank"_s).toInt(), 18);
    // The model file carries estimates and 1σ.
    QFile m(m_dir.filePath(u"m.json"_s));
    QVERIFY(m.open(QIODevice::ReadOnly));
    const QJsonObject model = QJsonDocument::fromJson(m.readAll()).object();
    QCOMPARE(model.value(u"format"_s).toString(), u"hybridcal-params/1"_s);
    QVERIFY(model.value(u"uncertainty"_s).toObject().value(u"serial"_s).toObject().contains(u"u1y"_s));
}

void TestCommandLine::monteCarloSmall()
{
    const Run r = run({u"montecarlo"_s, u"--runs"_s, u"8"_s, u"--threads"_s, u"2"_s, u"--seed"_s, u"3"_s});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json().value(u"runs"_s).toInt(), 8);
    const double before = r.json().value(u"G_before_um"_s).toObject().value(u"median"_s).toDouble();
    const double after = r.json().value(u"G_after_um"_s).toObject().value(u"median"_s).toDouble();
    QVERIFY2(after < before, qPrintable(u"G %1 → %2"_s.arg(before).arg(after)));
    // The same seed gives the same distribution whatever the thread count.
    const Run single = run({u"montecarlo"_s, u"--runs"_s, u"8"_s, u"--threads"_s, u"1"_s, u"--seed"_s, u"3"_s});
    QCOMPARE(single.json().value(u"G_after_um"_s).toObject().value(u"p95"_s).toDouble(),
             r.json().value(u"G_after_um"_s).toObject().value(u"p95"_s).toDouble());
}

void TestCommandLine::taskPlanRegions()
{
    // --plan task with the circle, a box and a tool path weighted: task_prediction holds each
    // region's figures, sampled as asked, and the weighted criterion lies between the regions'.
    QTemporaryDir dir;
    const QString path = dir.filePath(u"path.csv"_s);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k\n");
    for (int k = 0; k < 400; ++k)
        f.write(u"%1,%2,0,0,0,-1\n"_s.arg(-80 + 0.4 * k).arg(k % 2 ? 40 : -40).toUtf8());
    f.close();
    const Run r = run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, dir.filePath(u"s.csv"_s), u"--plan"_s, u"task"_s,
                       u"--task-circle-weight"_s, u"0.5"_s, u"--task-box=-100,-100,1500,100,100,1650"_s, u"--task-box-tilt-deg"_s, u"10"_s,
                       u"--task-box-weight"_s, u"2"_s, u"--task-toolpath"_s, path, u"--task-toolpath-origin"_s, u"0,0,1560"_s,
                       u"--task-samples"_s, u"100"_s});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject task = r.json().value(u"task_prediction"_s).toObject();
    QCOMPARE(task.value(u"task"_s).toString(), u"regions"_s);
    const QJsonArray regions = task.value(u"regions"_s).toArray();
    QCOMPARE(regions.size(), 3);
    const QJsonObject circle = regions[0].toObject(), box = regions[1].toObject(), toolpath = regions[2].toObject();
    QCOMPARE(circle.value(u"region"_s).toString(), u"circle"_s);
    QCOMPARE(circle.value(u"weight"_s).toDouble(), 0.5);
    QCOMPARE(circle.value(u"poses"_s).toInt(), 90);
    QVERIFY(circle.value(u"G_after_p95_um"_s).toDouble() > 0);
    QCOMPARE(box.value(u"region"_s).toString(), u"box"_s);
    QCOMPARE(box.value(u"weight"_s).toDouble(), 2.0);
    QCOMPARE(box.value(u"poses"_s).toInt(), 100);
    QVERIFY(box.value(u"rigid_after_p95_um"_s).toDouble() >= box.value(u"rigid_after_median_um"_s).toDouble());
    QCOMPARE(toolpath.value(u"region"_s).toString(), u"toolpath"_s);
    QCOMPARE(toolpath.value(u"poses"_s).toInt(), 100); // 400 points spread down to --task-samples
    QVERIFY(toolpath.value(u"rigid_after_median_um"_s).toDouble() > 0);
    double low = 1e9, high = 0;
    for (const auto& region : regions) {
        low = std::min(low, region.toObject().value(u"criterion_rms_um"_s).toDouble());
        high = std::max(high, region.toObject().value(u"criterion_rms_um"_s).toDouble());
    }
    const double criterion = task.value(u"criterion_rms_um"_s).toDouble();
    QVERIFY2(criterion > low && criterion < high, qPrintable(u"%1 not in (%2, %3)"_s.arg(criterion).arg(low).arg(high)));
    // The refinement after the pool's exchange: its moves and the pool plan's criterion (never lower).
    QVERIFY(task.value(u"refined_moves"_s).isDouble());
    QVERIFY(task.value(u"refined_moves"_s).toInt() >= 0);
    QVERIFY(task.value(u"pool_criterion_rms_um"_s).toDouble() >= criterion * (1 - 1e-12));
}

void TestCommandLine::calibrateStoredSession()
{
    const QString db = m_dir.filePath(u"stored.sqlite"_s);
    const Run imported = run({u"import"_s, referencePath("session-paper-32.csv"), u"--profile"_s, u"Paper prototype (Table 3)"_s,
                              u"--db"_s, db});
    QCOMPARE(imported.exitCode, 0);
    const QString id = QString::number(imported.json().value(u"session_id"_s).toInteger());
    const Run cal = run({u"calibrate"_s, u"--session"_s, id, u"--db"_s, db, u"--out"_s, m_dir.filePath(u"stored-model.json"_s)});
    QCOMPARE(cal.exitCode, 0);
    QCOMPARE(cal.json().value(u"stage1"_s).toObject().value(u"rank"_s).toInt(), 18);
    const qint64 calibration = cal.json().value(u"calibration_id"_s).toInteger();
    QVERIFY(calibration > 0);
    const Run sessions = run({u"sessions"_s, u"--db"_s, db});
    QCOMPARE(sessions.list().size(), 1);
    QCOMPARE(sessions.list()[0].toObject().value(u"latest_calibration"_s).toObject().value(u"id"_s).toInteger(), calibration);
    // A session that does not exist is a clear error, and nothing is stored.
    const Run missing = run({u"calibrate"_s, u"--session"_s, u"99"_s, u"--db"_s, db});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains(u"99"_s), qPrintable(missing.err));
}

void TestCommandLine::implausibleFitIsRefused()
{
    // The reference session with θ5 of pose 27 misread by 2°: no model, exit 1, the pose named.
    auto session = hc::storage::readSessionFile(referencePath("session-paper-32.csv"));
    QVERIFY(session.has_value());
    session->measurements[26].encodersDeg[4] += 2.0;
    const QString bad = m_dir.filePath(u"misread.csv"_s);
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(hc::storage::formatSession(*session));
    }
    const QString model = m_dir.filePath(u"misread-model.json"_s);
    const Run refused = run({u"calibrate"_s, bad, u"--out"_s, model});
    QCOMPARE(refused.exitCode, 1);
    QVERIFY2(refused.err.contains(u"pose 27 is inconsistent with the others by "_s), qPrintable(refused.err));
    QCOMPARE(refused.err.trimmed().count(u'\n'), 0);
    QVERIFY(refused.out.isEmpty());
    QVERIFY2(!QFile::exists(model), "an implausible fit writes no model");

    // The explicit refit without it: a model the application reads back, the row listed.
    const Run refit = run({u"calibrate"_s, bad, u"--out"_s, model, u"--exclude"_s, u"27"_s});
    QCOMPARE(refit.exitCode, 0);
    QCOMPARE(refit.json().value(u"excluded_rows"_s).toArray(), QJsonArray{27});
    QCOMPARE(refit.json().value(u"stage1"_s).toObject().value(u"measurements"_s).toInt(), 31);
    const auto read = hc::storage::readParameterFile(model);
    QVERIFY2(read.has_value(), read ? "" : qPrintable(read.error().toString()));
    // Rows the session does not have, or no row numbers at all, are refused.
    for (const QString& rows : {u"33"_s, u"0"_s, u"27,x"_s}) {
        const Run wrong = run({u"calibrate"_s, bad, u"--out"_s, m_dir.filePath(u"never.json"_s), u"--exclude"_s, rows});
        QCOMPARE(wrong.exitCode, 2);
        QVERIFY2(!QFile::exists(m_dir.filePath(u"never.json"_s)), qPrintable(rows));
    }

    // A nominal centre 50 mm off.
    auto shifted = hc::storage::readSessionFile(referencePath("session-paper-32.csv"));
    QVERIFY(shifted.has_value());
    shifted->centre.z() += 50.0;
    const QString centre = m_dir.filePath(u"centre.csv"_s);
    {
        QFile f(centre);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(hc::storage::formatSession(*shifted));
    }
    const Run wrongCentre = run({u"calibrate"_s, centre, u"--out"_s, m_dir.filePath(u"centre-model.json"_s)});
    QCOMPARE(wrongCentre.exitCode, 1);
    QVERIFY2(wrongCentre.err.contains(u"the nominal centre looks wrong by about 50 mm along z"_s), qPrintable(wrongCentre.err));
    QVERIFY(!QFile::exists(m_dir.filePath(u"centre-model.json"_s)));

    // A stored session: the same message and row numbers, nothing stored until the refit.
    const QString db = m_dir.filePath(u"misread.sqlite"_s);
    const Run imported = run({u"import"_s, bad, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--db"_s, db});
    QCOMPARE(imported.exitCode, 0);
    const QString id = QString::number(imported.json().value(u"session_id"_s).toInteger());
    const Run storedRefused = run({u"calibrate"_s, u"--session"_s, id, u"--db"_s, db});
    QCOMPARE(storedRefused.exitCode, 1);
    QVERIFY2(storedRefused.err.contains(u"pose 27 is inconsistent"_s), qPrintable(storedRefused.err));
    const Run storedRefit = run({u"calibrate"_s, u"--session"_s, id, u"--db"_s, db, u"--exclude"_s, u"27"_s});
    QCOMPARE(storedRefit.exitCode, 0);
    QCOMPARE(storedRefit.json().value(u"excluded_rows"_s).toArray(), QJsonArray{27});
    QVERIFY(storedRefit.json().value(u"calibration_id"_s).toInteger() > 0);
}

QTEST_GUILESS_MAIN(TestCommandLine)
#include "tst_commandline.moc"
