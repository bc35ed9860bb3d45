// `hybridcal program` (machine-io §2) run as a user would: the program and the pose sheet it
// writes, the profile's fields, the prediction and the refusals (one line, exit 2 or 1, nothing
// written).

#include "tests/ProcessRunner.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Planning.h"
#include "storage/AxisProgramFile.h"
#include "storage/Database.h"
#include "storage/ProfileFile.h"
#include "storage/ProfileRepository.h"

#include <QFile>
#include <QRegularExpression>
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <set>

using namespace Qt::Literals::StringLiterals;
using namespace hc;

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct Captured {
    std::vector<model::AxisValues> axes; ///< axis values at each capture, in order
    std::vector<std::string> comments;
    int blocks = 0;                      ///< non-comment blocks
};

std::expected<Captured, QString> captures(const QString& file, const std::string& code, const model::AxisLetters& letters = {})
{
    Captured c;
    model::AxisValues at = model::AxisValues::Zero();
    const auto info = storage::readAxisProgram(
        file,
        [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
            if (b.kind != model::AxisBlock::Kind::Comment)
                ++c.blocks;
            if (b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid)
                at = b.axes;
            if (b.kind == model::AxisBlock::Kind::Code && b.text == code) {
                c.axes.push_back(at);
                c.comments.push_back(b.comment);
            }
            return {};
        },
        letters);
    if (!info)
        return std::unexpected(info.error().toString());
    return c;
}

} // namespace

class TestProgram final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void headerNumbersInAnyLocale()
    {
        // Qt sets LC_NUMERIC from the environment: under a comma-decimal locale printf writes
        // "0,5", which the readers (assemble's range_mm) refuse. A German locale is compiled here
        // with localedef (Debian's `locales`, installed by scripts/setup.sh), and checked to be a
        // comma-decimal one before the program is written under it.
        const QString locales = path(u"locales"_s);
        QVERIFY(QDir().mkpath(locales));
        test::ProcessOptions tool;
        tool.program = u"localedef"_s;
        const auto made = test::runProcess({u"-i"_s, u"de_DE"_s, u"-f"_s, u"UTF-8"_s, locales + u"/de_DE.UTF-8"_s}, tool);
        QVERIFY2(made.exitCode == 0 || QFile::exists(locales + u"/de_DE.UTF-8/LC_NUMERIC"_s), qPrintable(u"localedef: "_s + made.err));
        test::ProcessOptions german;
        german.environment.insert(u"LOCPATH"_s, locales);
        german.environment.insert(u"LC_ALL"_s, u"de_DE.UTF-8"_s);
        test::ProcessOptions printf = german;
        printf.program = u"/usr/bin/printf"_s;
        const auto probe = test::runProcess({u"%.1f"_s, u"0.5"_s}, printf);
        QCOMPARE(probe.out, QByteArray("0,5")); // the locale is in effect: the check below can fail
        const QString program = path(u"de.nc"_s);
        const auto r = test::runProcess({u"program"_s, u"--out"_s, program, u"--points"_s, u"20"_s, u"--dwell-s"_s, u"1.5"_s,
                                         u"--range-mm"_s, u"0.5"_s}, german);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QByteArray text = readAll(program);
        for (const char* line : {"(range_mm: 0.5)", "(dwell_s: 1.5)"})
            QVERIFY2(text.contains(line), line);
        QRegularExpression prediction(u"\\(predicted_G_after_p95_um: [0-9]+\\.[0-9]+\\)"_s);
        QVERIFY2(prediction.match(QString::fromLatin1(text)).hasMatch(), text.left(600).constData());
        const auto header = storage::readAxisProgram(program, [](const model::AxisBlock&) -> std::expected<void, storage::FileError> { return {}; });
        QVERIFY2(header, header ? "" : qPrintable(header.error().toString()));
    }

    void programAndPoseSheet()
    {
        const QString program = path(u"p.nc"_s), poses = path(u"poses.csv"_s);
        const auto r = test::runProcess({u"program"_s, u"--out"_s, program, u"--poses-out"_s, poses, u"--points"_s, u"24"_s,
                                         u"--centre"_s, u"10,-20,1500"_s});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject j = r.json();
        for (const char* key : {"poses", "blocks", "path_mm", "run_seconds", "observability", "predicted"})
            QVERIFY2(j.contains(QLatin1String(key)), key);
        for (const char* key : {"O1", "O2", "O3", "O4", "O5"})
            QVERIFY(j[u"observability"_s].toObject()[QLatin1String(key)].toDouble() > 0);
        const QJsonObject predicted = j[u"predicted"_s].toObject();
        QVERIFY(predicted[u"G_after_median_um"_s].toDouble() > 0);
        QVERIFY(predicted[u"G_after_p95_um"_s].toDouble() > predicted[u"G_after_median_um"_s].toDouble());
        QCOMPARE(j[u"poses"_s].toInt(), 24);
        QVERIFY(j[u"path_mm"_s].toDouble() > 0);
        // Run time: at least the dwells, and no faster than the feed along the path.
        QVERIFY(j[u"run_seconds"_s].toDouble() >= 24 * 2.0 + 60.0 * j[u"path_mm"_s].toDouble() / 1000.0 - 1e-6);

        const auto c = captures(program, "M100");
        QVERIFY2(c, c ? "" : qPrintable(c.error()));
        QCOMPARE(c->blocks, j[u"blocks"_s].toInt());
        QCOMPARE(static_cast<int>(c->axes.size()), 24);

        // The sheet: the spec's header, one row per pose in run order, each the program's axis
        // values at its capture, together exactly the plan's poses.
        const QList<QByteArray> lines = readAll(poses).split('\n');
        int header = 0;
        while (header < lines.size() && lines[header].startsWith('#'))
            ++header;
        QCOMPARE(lines[header], QByteArray("pose,x_mm,y_mm,z_mm,wx,wy,wz,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm"));
        QVERIFY(lines.contains("# centre_mm: 10,-20,1500"));
        solver::PlanOptions planOptions;
        planOptions.points = 24;
        planOptions.centre = Eigen::Vector3d(10, -20, 1500);
        const auto plan = solver::planMeasurements(model::MachineGeometry{}, planOptions);
        QVERIFY(plan);
        std::vector<bool> used(24, false);
        for (int k = 0; k < 24; ++k) {
            const QList<QByteArray> cells = lines[header + 1 + k].split(',');
            QCOMPARE(cells.size(), 15);
            QCOMPARE(cells[0].toInt(), k + 1);
            QCOMPARE(c->comments[static_cast<std::size_t>(k)], "pose " + std::to_string(k + 1));
            const Eigen::Vector3d q(cells[1].toDouble(), cells[2].toDouble(), cells[3].toDouble());
            const Eigen::Vector3d w(cells[4].toDouble(), cells[5].toDouble(), cells[6].toDouble());
            QVERIFY(std::abs((q - planOptions.centre).norm() - 150.0) < 1e-8);
            const model::AxisValues& a = c->axes[static_cast<std::size_t>(k)];
            for (int i = 0; i < 3; ++i)
                QVERIFY(std::abs(cells[12 + i].toDouble() - a[i]) < 1e-6);
            QVERIFY(std::abs(cells[10].toDouble() - a[3]) < 1e-6);
            QVERIFY(std::abs(cells[11].toDouble() - a[4]) < 1e-6);
            int match = -1;
            for (int p = 0; p < 24; ++p)
                if ((plan->poses[static_cast<std::size_t>(p)].q - q).norm() < 1e-8 && (plan->poses[static_cast<std::size_t>(p)].w - w).norm() < 1e-10)
                    match = p;
            QVERIFY2(match >= 0 && !used[static_cast<std::size_t>(match)], qPrintable(QString::number(k + 1)));
            used[static_cast<std::size_t>(match)] = true;
            // The sheet's readings are the nominal IK of its pose (θ4 up to the unwrapping).
            const model::JointReadings r = plan->readings[static_cast<std::size_t>(match)];
            QVERIFY(std::abs(cells[7].toDouble() - r[0] * model::kDegPerRad) < 1e-8);
            QVERIFY(std::abs(cells[9].toDouble() - r[2]) < 1e-8);
            QVERIFY(std::abs(std::remainder(cells[10].toDouble() - r[3] * model::kDegPerRad, 360.0)) < 1e-8);
        }
    }

    void profileFieldsAndOverrides()
    {
        const QString db = path(u"h.sqlite"_s);
        {
            auto opened = storage::Database::open(db);
            QVERIFY2(opened, opened ? "" : qPrintable(opened.error().message));
            auto profile = storage::defaultMachineProfile();
            QVERIFY(profile);
            profile->name = u"Cell 3"_s;
            profile->program.axisLetters = u"XYZCB"_s;
            profile->program.captureCode = u"M123"_s;
            profile->program.dwellSeconds = 3.5;
            profile->program.feedMmPerMin = 800;
            profile->ballbar.accuracyUm = 1.0;
            QVERIFY(storage::ProfileRepository(*opened).add(*profile));
        }
        const QString program = path(u"cell3.nc"_s);
        const auto r = test::runProcess({u"program"_s, u"--profile"_s, u"Cell 3"_s, u"--db"_s, db, u"--out"_s, program});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QByteArray text = readAll(program);
        QVERIFY(text.contains("\nG04 P3.5\nM123 (pose 1)\n"));
        QVERIFY(text.contains("(profile: Cell 3)"));
        QVERIFY(text.contains("\nG01 X"));
        model::AxisLetters letters;
        letters.letters = {'X', 'Y', 'Z', 'C', 'B'};
        const auto c = captures(program, "M123", letters);
        QVERIFY2(c, c ? "" : qPrintable(c.error()));
        QCOMPARE(static_cast<int>(c->axes.size()), 32);
        // The profile's ball-bar accuracy is the prediction's noise; twice the noise of the default.
        QCOMPARE(r.json()[u"predicted"_s].toObject()[u"noise_um"_s].toDouble(), 1.0);
        // Options on the command line win over the profile.
        const auto o = test::runProcess({u"program"_s, u"--profile"_s, u"Cell 3"_s, u"--db"_s, db, u"--out"_s, program,
                                         u"--dwell-s"_s, u"1"_s, u"--capture-code"_s, u"M7"_s, u"--feed-mm-per-min"_s, u"2000"_s});
        QVERIFY2(o.exitCode == 0, qPrintable(o.err));
        QVERIFY(readAll(program).contains("\nG04 P1\nM7 (pose 1)\n"));
        QVERIFY(o.json()[u"run_seconds"_s].toDouble() < r.json()[u"run_seconds"_s].toDouble());
    }

    void targetChoosesThePoseCount()
    {
        const QString program = path(u"t.nc"_s);
        const auto r = test::runProcess({u"program"_s, u"--target-g-um"_s, u"1.6"_s, u"--out"_s, program});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const int n = r.json()[u"poses"_s].toInt();
        QVERIFY(n >= 20 && n <= 200);
        QVERIFY(r.json()[u"predicted"_s].toObject()[u"G_after_p95_um"_s].toDouble() <= 1.6);
        QVERIFY(n > 32); // the default 32 poses predict ≈ 2.1 µm
        const auto c = captures(program, "M100");
        QVERIFY(c);
        QCOMPARE(static_cast<int>(c->axes.size()), n);
    }

    void severalBars()
    {
        // --bars: the JSON gives the bars offered and both predictions; the plan kept is the one
        // predicting the smaller p95 (and its prediction is the program's); a program on several
        // bars changes the bar between the groups and its sheet names each pose's bar.
        const QString program = path(u"bars.nc"_s), poses = path(u"bars.csv"_s);
        const auto r = test::runProcess({u"program"_s, u"--plan"_s, u"optimal"_s, u"--points"_s, u"32"_s, u"--bars"_s, u"300,100,150"_s,
                                         u"--out"_s, program, u"--poses-out"_s, poses});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject j = r.json();
        const QJsonObject bars = j[u"bars"_s].toObject();
        QCOMPARE(bars[u"offered_mm"_s].toArray(), (QJsonArray{100.0, 150.0, 300.0}));
        const double single = bars[u"single_bar"_s].toObject()[u"G_after_p95_um"_s].toDouble();
        const double several = bars[u"several_bars"_s].toObject()[u"G_after_p95_um"_s].toDouble();
        QVERIFY(single > 0 && several > 0);
        const bool kept = bars[u"kept"_s].toString() == u"several bars"_s;
        QCOMPARE(kept, several < single);
        QCOMPARE(j[u"predicted"_s].toObject()[u"G_after_p95_um"_s].toDouble(), kept ? several : single);
        const QJsonArray perPose = bars[u"pose_bars_mm"_s].toArray();
        QCOMPARE(perPose.size(), 32);
        std::set<double> used;
        for (const QJsonValue& b : perPose)
            used.insert(b.toDouble());
        QCOMPARE(used.size() > 1, kept);
        const QByteArray text = readAll(program);
        const QByteArray sheet = readAll(poses);
        qInfo("single bar %g mm: %.4g µm, several: %.4g µm, kept %s", bars[u"single_bar"_s].toObject()[u"bar_mm"_s].toDouble(), single,
              several, kept ? "several" : "one");
        QCOMPARE(text.count("M00 (change to the "), static_cast<qsizetype>(used.size() - 1));
        QCOMPARE(sheet.contains(",d3_mm,bar_mm\n"), kept);
        if (kept) {
            // Sheet rows bar by bar, the shortest first, each row's tip on its bar's sphere.
            const QList<QByteArray> lines = sheet.split('\n');
            double previous = 0;
            int rows = 0;
            for (const QByteArray& line : lines) {
                const QList<QByteArray> cells = line.split(',');
                if (line.startsWith('#') || cells.size() != 16 || cells[0] == "pose")
                    continue;
                ++rows;
                const double bar = cells[15].toDouble();
                QVERIFY(bar >= previous);
                previous = bar;
                const Eigen::Vector3d q(cells[1].toDouble(), cells[2].toDouble(), cells[3].toDouble());
                QVERIFY(std::abs((q - Eigen::Vector3d(0, 0, 1500)).norm() - bar) < 1e-8);
            }
            QCOMPARE(rows, 32);
        }
    }

    void refusals_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        QTest::newRow("unreachable set-up") << QStringList{u"--centre"_s, u"0,0,900"_s} << 2 << u"outside the strokes or wrist limits"_s;
        QTest::newRow("points and target") << QStringList{u"--points"_s, u"40"_s, u"--target-g-um"_s, u"1"_s} << 2 << u"not both"_s;
        QTest::newRow("capture code ends the program") << QStringList{u"--capture-code"_s, u"M30"_s} << 2 << u"stops or ends the program"_s;
        QTest::newRow("capture code not an M word") << QStringList{u"--capture-code"_s, u"G4"_s} << 2 << u"one M word"_s;
        QTest::newRow("range") << QStringList{u"--range-mm"_s, u"0"_s} << 2 << u"--range-mm 0 is outside"_s;
        QTest::newRow("db without profile") << QStringList{u"--db"_s, u"x.sqlite"_s} << 2 << u"--db goes with --profile"_s;
        QTest::newRow("several bars on the paper plan") << QStringList{u"--bars"_s, u"100,150"_s} << 2 << u"several bars need --plan optimal or task"_s;
        QTest::newRow("bars of no profile") << QStringList{u"--plan"_s, u"optimal"_s, u"--bars"_s, u"profile"_s} << 2 << u"--bars profile takes the bars of --profile"_s;
        QTest::newRow("bar not a number") << QStringList{u"--plan"_s, u"optimal"_s, u"--bars"_s, u"100,long"_s} << 2 << u"--bars value 2 ('long') is not a finite number"_s;
        QTest::newRow("bar too long") << QStringList{u"--plan"_s, u"optimal"_s, u"--bars"_s, u"100,1500"_s} << 2 << u"--bars: a bar length must be in (0, 1000] mm"_s;
        QTest::newRow("unreachable target") << QStringList{u"--target-g-um"_s, u"0.01"_s} << 1 << u"needs more than 200 poses"_s;
    }

    void refusals()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        const QString program = path(u"refused.nc"_s), poses = path(u"refused.csv"_s);
        QFile::remove(program);
        {
            QFile old(poses);
            QVERIFY(old.open(QIODevice::WriteOnly | QIODevice::Truncate));
            old.write("old sheet\n");
        }
        const auto r = test::runProcess(QStringList{u"program"_s, u"--out"_s, program, u"--poses-out"_s, poses} + arguments);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.startsWith(u"hybridcal program: "_s) && r.err.count(u'\n') == 1 && r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(program));
        QCOMPARE(readAll(poses), QByteArray("old sheet\n"));
    }

    void unknownProfileIsRefused()
    {
        const QString db = path(u"h2.sqlite"_s);
        QVERIFY(storage::Database::open(db));
        const auto r = test::runProcess({u"program"_s, u"--profile"_s, u"No such machine"_s, u"--db"_s, db, u"--out"_s, path(u"u.nc"_s)});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(!QFile::exists(path(u"u.nc"_s)));
    }
};

QTEST_GUILESS_MAIN(TestProgram)
#include "tst_program.moc"
