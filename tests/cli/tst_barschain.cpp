// A calibration run on several bars (issue 9, machine-io §3), as a user would run it on the
// virtual prototype: `program --bars 100,300` → `simulate-recordings` (one ball-bar log per bar,
// `--out-ballbar b-{bar}.csv`) → `assemble` with both logs in program order → a session whose
// poses carry their bars and whose lengths are the true ones → `calibrate`. And what cannot be
// right is refused with its file and line, nothing written: logs out of program order, logs
// overlapping in time, a log of a bar the plan does not use, a log given for the wrong bar.

#include "model/AxisProgram.h"
#include "model/Kinematics.h"
#include "model/Units.h"
#include "storage/AxisProgramFile.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"
#include "tests/FileHelpers.h"
#include "tests/ProcessRunner.h"
#include "tests/SmallDisk.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <map>

using namespace hc;
using namespace Qt::Literals::StringLiterals;
using hc::test::readAll;
using hc::test::writeAll;
using hc::test::runProcess;

class TestBarsChain final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QJsonObject m_programJson; ///< what `program --bars 100,300` printed
    QString path(const QString& name) const { return m_dir.filePath(name); }

    /// `assemble` of m.csv with these ball-bar logs against the program, into `out`.
    test::ProcessResult assemble(const QStringList& logs, const QString& out, const QStringList& plan = {})
    {
        QStringList words{u"assemble"_s, u"--machine-log"_s, path(u"m.csv"_s), u"--centre"_s, u"0,0,1500"_s, u"--out"_s, out};
        words << (plan.isEmpty() ? QStringList{u"--program"_s, path(u"p.nc"_s)} : plan);
        for (const QString& log : logs)
            words << u"--ballbar-log"_s << log;
        return runProcess(words);
    }

    /// The first line of `text` starting with `prefix`, 1-based, or 0.
    static int lineOf(const QByteArray& text, const QByteArray& prefix)
    {
        const QList<QByteArray> lines = text.split('\n');
        for (qsizetype i = 0; i < lines.size(); ++i)
            if (lines[i].startsWith(prefix))
                return static_cast<int>(i) + 1;
        return 0;
    }

    /// The largest difference of a session's lengths from the truth (µm).
    double worstLengthErrorUm(const QString& sessionPath) const
    {
        const auto session = storage::readSessionFile(sessionPath);
        const auto params = storage::readParameterFile(path(u"truth.json"_s));
        if (!session || !params)
            return std::numeric_limits<double>::infinity();
        model::Machine truth;
        truth.errors = params->values;
        const Eigen::Vector3d centre =
            Eigen::Vector3d(0, 0, 1500) + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);
        double worst = 0;
        for (const model::Measurement& m : session->measurements)
            worst = std::max(worst, std::abs((model::forwardKinematics(truth, m.readings()).q - centre).norm() - m.length) * 1000.0);
        return worst;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        auto truth = runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"3"_s, u"--out"_s, path(u"unused.csv"_s),
                                 u"--truth-out"_s, path(u"truth.json"_s)});
        QVERIFY2(truth.exitCode == 0, qPrintable(truth.err));
        // On these two bars the plan across both is kept (it predicts the smaller p95 of G).
        auto program = runProcess({u"program"_s, u"--plan"_s, u"optimal"_s, u"--points"_s, u"32"_s, u"--bars"_s, u"100,300"_s,
                                   u"--out"_s, path(u"p.nc"_s), u"--poses-out"_s, path(u"poses.csv"_s)});
        QVERIFY2(program.exitCode == 0, qPrintable(program.err));
        m_programJson = program.json();
        QCOMPARE(program.json()[u"bars"_s].toObject()[u"kept"_s].toString(), u"several bars"_s);
        const QByteArray text = readAll(path(u"p.nc"_s));
        QVERIFY(text.contains("M00 (remove the 100 mm bar)") && text.contains("M00 (change to the 300 mm bar)"));
    }

    void runTimeAndTravelCountTheBarChanges()
    {
        // Recounted from the written program, independently of the solver's sums: the run after
        // the first operator stop is every feed block's 1/F, every dwell and the rapids at the
        // axes' rates (the bar change's rapid among them); the travel is the tool tip's path under
        // linear interpolation of the axis words on the nominal model, sampled; the operator stops
        // (M00) are counted, not timed.
        const model::Machine nominal;
        int stops = 0, changes = 0;
        bool started = false;
        model::AxisValues at = model::AxisValues::Zero();
        std::optional<Eigen::Vector3d> seed;
        double seconds = 0, feedPathMm = 0, rapidPathMm = 0, rapidSeconds = 0;
        const auto read = storage::readAxisProgram(path(u"p.nc"_s), [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
            if (b.kind == model::AxisBlock::Kind::Code && b.text == "M00") {
                ++stops;
                changes += b.comment.starts_with("change to the ");
                started = true;
            }
            const bool motion = b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid;
            if (started && (motion || b.kind == model::AxisBlock::Kind::Dwell))
                seconds += model::blockSeconds(b, at);
            if (started && motion) {
                double length = 0;
                auto previous = model::toolPoseAtAxes(nominal, at, seed);
                if (!previous)
                    return std::unexpected(storage::FileError{u"p.nc"_s, b.line, 0, u"block start not placed"_s});
                for (int j = 1; j <= 64; ++j) {
                    Eigen::Vector3d leg;
                    const auto tip = model::toolPoseAtAxes(nominal, at + (b.axes - at) * (j / 64.0), seed, &leg);
                    if (!tip)
                        return std::unexpected(storage::FileError{u"p.nc"_s, b.line, 0, u"interpolated pose not placed"_s});
                    length += (tip->q - previous->q).norm();
                    previous = tip;
                    seed = leg;
                }
                (b.kind == model::AxisBlock::Kind::Rapid ? rapidPathMm : feedPathMm) += length;
                if (b.kind == model::AxisBlock::Kind::Rapid)
                    rapidSeconds += model::blockSeconds(b, at);
            }
            if (motion) {
                at = b.axes;
                if (!seed) {
                    Eigen::Vector3d leg;
                    if (model::toolPoseAtAxes(nominal, at, std::nullopt, &leg))
                        seed = leg;
                }
            }
            return {};
        });
        QVERIFY2(read, read ? "" : qPrintable(read.error().toString()));
        QCOMPARE(changes, 1);                                   // 100 mm, then 300 mm
        QCOMPARE(stops, 3);                                     // attach; remove and change to
        QCOMPARE(m_programJson[u"bar_changes"_s].toInt(), changes);
        QCOMPARE(m_programJson[u"operator_stops"_s].toInt(), stops);
        // The bar change's rapid is a real part of the run, ten times the tolerances below: a
        // figure without it fails.
        QVERIFY2(rapidSeconds > 0.1 && rapidPathMm > 50.0, qPrintable(u"%1 of %2 s, %3 mm"_s.arg(rapidSeconds).arg(seconds).arg(rapidPathMm)));
        const double runSeconds = m_programJson[u"run_seconds"_s].toDouble(), pathMm = m_programJson[u"path_mm"_s].toDouble();
        QVERIFY2(std::abs(runSeconds - seconds) < 0.1 * rapidSeconds,
                 qPrintable(u"%1 vs %2 s (rapid %3 s)"_s.arg(runSeconds, 0, 'f', 6).arg(seconds, 0, 'f', 6).arg(rapidSeconds)));
        // The transits' arcs (the solver's) and their interpolated path (ours) differ by far less
        // than the rapid: a figure without it would be off by rapidPathMm.
        const double travel = feedPathMm + rapidPathMm;
        QVERIFY2(std::abs(pathMm - travel) < 0.1 * rapidPathMm && std::abs(pathMm - travel) < 2e-3 * travel,
                 qPrintable(u"%1 vs %2 mm (rapid %3 mm)"_s.arg(pathMm).arg(travel).arg(rapidPathMm)));
    }

    void simulateWritesOneLogPerBar()
    {
        // The program names its bars: --bar-mm is refused, and a single --out-ballbar file too.
        const QStringList base{u"simulate-recordings"_s, u"--program"_s, path(u"p.nc"_s), u"--truth"_s, path(u"truth.json"_s),
                               u"--centre"_s, u"0,0,1500"_s, u"--out-machine"_s, path(u"m.csv"_s)};
        auto withBar = runProcess(base + QStringList{u"--bar-mm"_s, u"150"_s, u"--out-ballbar"_s, path(u"b-{bar}.csv"_s)});
        QCOMPARE(withBar.exitCode, 2);
        QVERIFY2(withBar.err.contains(u"names its bars (100, 300 mm)"_s), qPrintable(withBar.err));
        auto oneFile = runProcess(base + QStringList{u"--out-ballbar"_s, path(u"b.csv"_s)});
        QCOMPARE(oneFile.exitCode, 2);
        QVERIFY2(oneFile.err.contains(u"{bar}"_s), qPrintable(oneFile.err));
        QVERIFY(!QFile::exists(path(u"m.csv"_s)) && !QFile::exists(path(u"b.csv"_s)));

        auto r = runProcess(base + QStringList{u"--out-ballbar"_s, path(u"b-{bar}.csv"_s), u"--clock-offset-s"_s, u"31.234"_s,
                                               u"--noise-um"_s, u"0.2"_s, u"--encoder-noise-um"_s, u"0.1"_s, u"--seed"_s, u"7"_s});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonArray logs = r.json()[u"ballbar_logs"_s].toArray();
        QCOMPARE(logs.size(), 2);
        QCOMPARE(logs[0].toObject()[u"bar_mm"_s].toDouble(), 100.0);
        QCOMPARE(logs[1].toObject()[u"bar_mm"_s].toDouble(), 300.0);
        QCOMPARE(logs[1].toObject()[u"file"_s].toString(), path(u"b-300.csv"_s));
        QVERIFY(logs[0].toObject()[u"rows"_s].toDouble() > 100 && logs[1].toObject()[u"rows"_s].toDouble() > 100);
        QVERIFY(readAll(path(u"b-100.csv"_s)).contains("\n# ballbar_calibrated_mm: 100\n"));
        QVERIFY(readAll(path(u"b-300.csv"_s)).contains("\n# ballbar_calibrated_mm: 300\n"));
    }

    void assembleBothLogsAndCalibrate()
    {
        auto a = assemble({path(u"b-100.csv"_s), path(u"b-300.csv"_s)}, path(u"s.csv"_s));
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        const QJsonObject j = a.json();
        QCOMPARE(j[u"measurements"_s].toInt(), 32);
        QCOMPARE(j[u"missing_poses"_s].toArray(), QJsonArray{});
        QVERIFY2(std::abs(j[u"clock_offset_s"_s].toDouble() - 31.234) <= 0.010, qPrintable(QString::number(j[u"clock_offset_s"_s].toDouble())));
        QCOMPARE(j[u"ballbar_logs"_s].toArray().size(), 2);
        // --range-mm not given: the program header's range_mm (what `program` wrote), not 1 mm.
        QVERIFY(readAll(path(u"p.nc"_s)).contains("\n(range_mm: 0.5)\n"));
        QCOMPARE(j[u"range_mm"_s].toDouble(), 0.5);
        QCOMPARE(j[u"window"_s].toString(), u"programmed dwell"_s); // the last pose on the 100 mm bar

        const auto session = storage::readSessionFile(path(u"s.csv"_s));
        QVERIFY2(session, session ? "" : qPrintable(session.error().toString()));
        QCOMPARE(session->nominalLength, 100.0);
        const auto params = storage::readParameterFile(path(u"truth.json"_s));
        QVERIFY2(params, params ? "" : qPrintable(params.error().toString()));
        model::Machine truth;
        truth.errors = params->values;
        const Eigen::Vector3d centre =
            Eigen::Vector3d(0, 0, 1500) + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);
        // Each pose on its planned bar (the sheet's last column), its length the true one.
        std::map<double, int> perBar;
        double worst = 0;
        for (const model::Measurement& m : session->measurements) {
            QVERIFY(m.barNominalMm.has_value());
            ++perBar[*m.barNominalMm];
            QVERIFY2(std::abs(m.length - *m.barNominalMm) < 1.0, qPrintable(QString::number(m.length)));
            const model::ToolPose tool = model::forwardKinematics(truth, m.readings());
            worst = std::max(worst, std::abs((tool.q - centre).norm() - m.length) * 1000.0);
        }
        qInfo("worst length error %.4f µm", worst);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
        std::map<double, int> planned;
        for (const QByteArray& line : readAll(path(u"poses.csv"_s)).split('\n')) {
            const QList<QByteArray> cells = line.split(',');
            if (!line.startsWith('#') && cells.size() == 16 && cells[0] != "pose")
                ++planned[cells[15].toDouble()];
        }
        QCOMPARE(perBar, planned);
        QCOMPARE(perBar.size(), std::size_t(2));
        QVERIFY(readAll(path(u"s.csv"_s)).contains(",bar_nominal_mm\n"));

        // The pose sheet (with its bar_mm column) instead of the program: the same measurements.
        auto fromSheet = assemble({path(u"b-100.csv"_s), path(u"b-300.csv"_s)}, path(u"s2.csv"_s), {u"--poses"_s, path(u"poses.csv"_s)});
        QVERIFY2(fromSheet.exitCode == 0, qPrintable(fromSheet.err));
        auto withoutPlanLine = [](const QByteArray& text) {
            QList<QByteArray> lines = text.split('\n');
            lines.removeIf([](const QByteArray& l) { return l.startsWith("# program:") || l.startsWith("# poses:"); });
            return lines;
        };
        QCOMPARE(withoutPlanLine(readAll(path(u"s2.csv"_s))), withoutPlanLine(readAll(path(u"s.csv"_s))));

        auto calibrate = runProcess({u"calibrate"_s, path(u"s.csv"_s), u"--out"_s, path(u"model.json"_s)});
        QVERIFY2(calibrate.exitCode == 0, qPrintable(calibrate.err));
        auto before = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s)});
        auto after = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s), u"--model"_s, path(u"model.json"_s)});
        QVERIFY2(before.exitCode == 0 && after.exitCode == 0, qPrintable(before.err + after.err));
        const double gBefore = before.json()[u"G_um"_s].toDouble(), gAfter = after.json()[u"G_um"_s].toDouble();
        qInfo("G before %.3f µm, after %.3f µm", gBefore, gAfter);
        QVERIFY2(gAfter < gBefore / 10, qPrintable(QString::number(gAfter)));
    }

    void averagedOnlyOverTheProgrammedDwell()
    {
        // The last pose on the 100 mm bar dwells on into "M00 (remove the 100 mm bar)"; here its
        // log goes on through that stop and the bar is lifted 1 s into it (the readings rise and
        // leave the range). With the program each dwell is averaged over its G04 only: every
        // pose measured, at its true length.
        auto r = runProcess({u"simulate-recordings"_s, u"--program"_s, path(u"p.nc"_s), u"--truth"_s, path(u"truth.json"_s), u"--centre"_s,
                             u"0,0,1500"_s, u"--out-machine"_s, path(u"m.csv"_s), u"--out-ballbar"_s, path(u"lifted-{bar}.csv"_s),
                             u"--clock-offset-s"_s, u"31.234"_s, u"--noise-um"_s, u"0.2"_s, u"--encoder-noise-um"_s, u"0.1"_s,
                             u"--seed"_s, u"7"_s, u"--lift-bar-after-s"_s, u"1"_s});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.json()[u"ballbar_out_of_range"_s].toDouble() > 0); // the lifted bar left its range
        const QStringList logs{path(u"lifted-100.csv"_s), path(u"lifted-300.csv"_s)};
        auto a = assemble(logs, path(u"lifted.csv"_s));
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        QCOMPARE(a.json()[u"window"_s].toString(), u"programmed dwell"_s);
        QCOMPARE(a.json()[u"programmed_windows"_s].toInt(), 1); // the last pose on the 100 mm bar (the others end with a move)
        QCOMPARE(a.json()[u"measurements"_s].toInt(), 32);
        QCOMPARE(a.json()[u"missing_poses"_s].toArray(), QJsonArray{});
        const double worst = worstLengthErrorUm(path(u"lifted.csv"_s));
        qInfo("lifted bar, programmed dwell: worst length error %.4f µm", worst);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));

        // The same recordings averaged over the whole dwell (the pose sheet has no dwell: the
        // spec's rule): the lifted samples spoil the last pose on the 100 mm bar.
        auto whole = assemble(logs, path(u"lifted-whole.csv"_s), {u"--poses"_s, path(u"poses.csv"_s)});
        QVERIFY2(whole.exitCode == 0, qPrintable(whole.err));
        QCOMPARE(whole.json()[u"window"_s].toString(), u"whole dwell"_s);
        const bool spoiled = !whole.json()[u"missing_poses"_s].toArray().isEmpty() || worstLengthErrorUm(path(u"lifted-whole.csv"_s)) >= 0.1;
        QVERIFY2(spoiled, QJsonDocument(whole.json()).toJson().constData());
    }

    void aFailedSaveOfTheLogsKeepsEveryOldFile()
    {
        // The two ball-bar logs go to a small disk with room for the first only: the second fails
        // at its last write, after the machine log and the first log are complete. Every log is
        // written to a temporary before any target is replaced, so all three old files stay and
        // no temporary is left.
        const QString small = path(u"small"_s);
        QVERIFY(QDir().mkpath(small));
        const qint64 size100 = QFileInfo(path(u"b-100.csv"_s)).size(), size300 = QFileInfo(path(u"b-300.csv"_s)).size();
        QVERIFY(size100 > 0 && size300 > 64 * 1024 && size300 < 1024 * 1024); // the second log is written at the save, not before
        test::SmallDisk disk(small, static_cast<int>((size100 + 16 * 1024) / 1024) + 8); // the two old files, the first log and a little
        if (!disk.mounted())
            QSKIP(qPrintable(disk.whyNot()));
        QVERIFY(writeAll(small + u"/b-100.csv"_s, "old 100\n") && writeAll(small + u"/b-300.csv"_s, "old 300\n"));
        QVERIFY(writeAll(path(u"m-old.csv"_s), "old machine\n"));
        auto r = runProcess({u"simulate-recordings"_s, u"--program"_s, path(u"p.nc"_s), u"--truth"_s, path(u"truth.json"_s), u"--centre"_s,
                             u"0,0,1500"_s, u"--out-machine"_s, path(u"m-old.csv"_s), u"--out-ballbar"_s, small + u"/b-{bar}.csv"_s,
                             u"--clock-offset-s"_s, u"31.234"_s, u"--noise-um"_s, u"0.2"_s, u"--encoder-noise-um"_s, u"0.1"_s,
                             u"--seed"_s, u"7"_s});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(u"b-300.csv"_s), qPrintable(r.err));
        QCOMPARE(readAll(path(u"m-old.csv"_s)), QByteArray("old machine\n"));
        QCOMPARE(readAll(small + u"/b-100.csv"_s), QByteArray("old 100\n"));
        QCOMPARE(readAll(small + u"/b-300.csv"_s), QByteArray("old 300\n"));
        QCOMPARE(QDir(small).entryList(QDir::Files | QDir::Hidden), (QStringList{u"b-100.csv"_s, u"b-300.csv"_s}));
        for (const QString& name : QDir(m_dir.path()).entryList(QDir::Files | QDir::Hidden))
            QVERIFY2(!name.contains(u".hc-"_s) && !name.startsWith(u"m-old.csv."_s), qPrintable(name));
    }

    void refusals()
    {
        const QString out = path(u"refused.csv"_s);
        const QByteArray b100 = readAll(path(u"b-100.csv"_s)), b300 = readAll(path(u"b-300.csv"_s));

        // The logs out of program order: the 100 mm log starts before the 300 mm one ends.
        auto swapped = assemble({path(u"b-300.csv"_s), path(u"b-100.csv"_s)}, out);
        QCOMPARE(swapped.exitCode, 2);
        const int firstRow100 = lineOf(b100, "time_s") + 1;
        QVERIFY2(swapped.err.contains(u"b-100.csv:%1:"_s.arg(firstRow100)) && swapped.err.contains(u"not given in program order"_s)
                     && swapped.err.contains(u"b-300.csv"_s)
                     && swapped.err.contains(u"the plan runs on the 100, 300 mm bars in this order; these logs are of the 300, 100 mm bars"_s),
                 qPrintable(swapped.err));
        QVERIFY(!QFile::exists(out));

        // Overlapping in time: the 100 mm log goes on past the start of the 300 mm one.
        const QByteArray firstRow300 = b300.split('\n')[lineOf(b300, "time_s")];
        const double start300 = firstRow300.split(',')[0].toDouble();
        QVERIFY(writeAll(path(u"b-100-long.csv"_s), b100 + QByteArray::number(start300 + 5.0, 'f', 3) + ",0.5\n"));
        auto overlap = assemble({path(u"b-100-long.csv"_s), path(u"b-300.csv"_s)}, out);
        QCOMPARE(overlap.exitCode, 2);
        QVERIFY2(overlap.err.contains(u"b-300.csv:%1:"_s.arg(lineOf(b300, "time_s") + 1)) && overlap.err.contains(u"overlap in time"_s),
                 qPrintable(overlap.err));
        QVERIFY(!QFile::exists(out));

        // A log of a bar the plan does not use: named with the line of its calibrated length.
        QByteArray b150 = b300;
        b150.replace("# ballbar_calibrated_mm: 300\n", "# ballbar_calibrated_mm: 150\n");
        QVERIFY(writeAll(path(u"b-150.csv"_s), b150));
        auto unused = assemble({path(u"b-100.csv"_s), path(u"b-150.csv"_s)}, out);
        QCOMPARE(unused.exitCode, 2);
        QVERIFY2(unused.err.contains(u"b-150.csv:%1:"_s.arg(lineOf(b150, "# ballbar_calibrated_mm"))) && unused.err.contains(u"does not use"_s),
                 qPrintable(unused.err));
        QVERIFY(!QFile::exists(out));

        // A log given for the wrong bar: the second group's log claiming the 100 mm bar. Its first
        // pose's dwell measures about 100 mm where the program has the 300 mm bar: refused with
        // the pose and its capture line in the program.
        QByteArray wrong = b300;
        wrong.replace("# ballbar_calibrated_mm: 300\n", "# ballbar_calibrated_mm: 100\n");
        QVERIFY(writeAll(path(u"b-wrong.csv"_s), wrong));
        auto wrongBar = assemble({path(u"b-100.csv"_s), path(u"b-wrong.csv"_s)}, out);
        QCOMPARE(wrongBar.exitCode, 2);
        const QByteArray program = readAll(path(u"p.nc"_s));
        // The first pose on the 300 mm bar: the capture after "change to the 300 mm bar".
        const QList<QByteArray> lines = program.split('\n');
        int change = lineOf(program, "M00 (change to the 300 mm bar)"), capture = 0, pose = 0;
        for (qsizetype i = change; i < lines.size() && capture == 0; ++i)
            if (const qsizetype at = lines[i].indexOf("(pose "); at >= 0 && lines[i].startsWith("M")) {
                capture = static_cast<int>(i) + 1;
                pose = lines[i].mid(at + 6).chopped(1).toInt();
            }
        QVERIFY(capture > 0 && pose > 1);
        QVERIFY2(wrongBar.err.contains(u"p.nc:%1:"_s.arg(capture)) && wrongBar.err.contains(u"pose %1 is planned on the 300 mm bar"_s.arg(pose))
                     && wrongBar.err.contains(u"b-wrong.csv"_s) && wrongBar.err.contains(u"beyond the range 0.5 mm"_s),
                 qPrintable(wrongBar.err));
        QVERIFY(!QFile::exists(out));
        // An explicit --range-mm wins over the program's.
        auto explicitRange = assemble({path(u"b-100.csv"_s), path(u"b-wrong.csv"_s)}, out, {u"--program"_s, path(u"p.nc"_s), u"--range-mm"_s, u"1"_s});
        QCOMPARE(explicitRange.exitCode, 2);
        QVERIFY2(explicitRange.err.contains(u"beyond the range 1 mm"_s), qPrintable(explicitRange.err));
        QVERIFY(!QFile::exists(out));

        // The same log given twice.
        auto twice = assemble({path(u"b-100.csv"_s), path(u"b-100.csv"_s)}, out);
        QCOMPARE(twice.exitCode, 2);
        QVERIFY2(twice.err.contains(u"given twice"_s), qPrintable(twice.err));
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestBarsChain)
#include "tst_barschain.moc"
