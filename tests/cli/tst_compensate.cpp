// `hybridcal compensate` and `hybridcal run-program` as a user runs them: the three input forms
// give the same program, --threads 2 writes the same bytes as one thread, refusals name the
// input line and leave no program, and run-program's tips follow the intended path when the
// program was compensated and do not when it was not.

#include "model/AxisProgram.h"
#include "solver/ToolPathCompensation.h"
#include "storage/AxisProgramFile.h"
#include "tests/ProcessRunner.h"
#include "tests/ToolPathSamples.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

QByteArray number(double v) { return QByteArray::number(v, 'f', 9); }

QByteArray csvPath(const std::vector<model::ToolPathItem>& items)
{
    QByteArray t = "# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n";
    for (const auto& p : items)
        t += number(p.position.x()) + ',' + number(p.position.y()) + ',' + number(p.position.z()) + ',' + number(p.toolVector.x()) + ','
             + number(p.toolVector.y()) + ',' + number(p.toolVector.z()) + ',' + number(p.feedMmPerMin) + '\n';
    return t;
}

/// The same points as G-code, with a spindle start and a dwell after the first point.
QByteArray gcodePath(const std::vector<model::ToolPathItem>& items)
{
    QByteArray t = "%\n(helix)\nG90 G21 G94 G17\n";
    for (std::size_t k = 0; k < items.size(); ++k) {
        const auto& p = items[k];
        t += "N" + QByteArray::number((k + 1) * 10) + " G01 X" + number(p.position.x()) + " Y" + number(p.position.y()) + " Z"
             + number(p.position.z()) + " I" + number(p.toolVector.x()) + " J" + number(p.toolVector.y()) + " K" + number(p.toolVector.z())
             + " F" + number(p.feedMmPerMin) + '\n';
        if (k == 0)
            t += "S12000 M03\nG04 P2\n";
    }
    return t + "M30\n%\n";
}

QByteArray aptPath(const std::vector<model::ToolPathItem>& items)
{
    QByteArray t = "PARTNO/HELIX\nMULTAX\n";
    for (std::size_t k = 0; k < items.size(); ++k) {
        const auto& p = items[k];
        if (k == 0)
            t += "FEDRAT/MMPM," + number(p.feedMmPerMin) + '\n';
        t += "GOTO/" + number(p.position.x()) + ',' + number(p.position.y()) + ',' + number(p.position.z()) + ',' + number(p.toolVector.x())
             + ',' + number(p.toolVector.y()) + ',' + number(p.toolVector.z()) + '\n';
    }
    return t + "FINI\n";
}

std::vector<model::AxisBlock> readProgram(const QString& path, storage::AxisProgramInfo* info = nullptr)
{
    std::vector<model::AxisBlock> blocks;
    const auto read = storage::readAxisProgram(path, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        blocks.push_back(b);
        return {};
    });
    if (!read)
        qWarning("%s", qPrintable(read.error().toString()));
    else if (info)
        *info = *read;
    return blocks;
}

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestCompensate final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void threeFormsGiveOneProgram();
    void threadsWriteTheSameBytes();
    void refusalsNameTheLineAndWriteNothing_data();
    void refusalsNameTheLineAndWriteNothing();
    void runProgramFollowsThePath();
    void profileGivesTheGeometry();
    void storedCalibrationThroughItsStates();

private:
    QString file(const QString& name) const { return m_dir.filePath(name); }
    QString write(const QString& name, const QByteArray& bytes) const
    {
        QFile f(file(name));
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("write");
        return file(name);
    }
    QTemporaryDir m_dir;
};

void TestCompensate::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY(test::runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, file(u"s.csv"_s), u"--truth-out"_s, file(u"t.json"_s)})
                .exitCode == 0);
    QVERIFY(test::runProcess({u"calibrate"_s, file(u"s.csv"_s), u"--out"_s, file(u"m.json"_s)}).exitCode == 0);
}

void TestCompensate::threeFormsGiveOneProgram()
{
    const auto items = test::helixPath(40);
    const QStringList inputs{write(u"helix.csv"_s, csvPath(items)), write(u"helix.nc"_s, gcodePath(items)),
                             write(u"helix.apt"_s, aptPath(items))};
    std::vector<std::vector<model::AxisBlock>> motions;
    for (const QString& input : inputs) {
        const QString out = input + u".out.nc"_s;
        const auto r = test::runProcess({u"compensate"_s, input, u"--model"_s, file(u"m.json"_s), u"--out"_s, out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject j = r.json();
        for (const char* key : {"input_blocks", "output_blocks", "max_chord_deviation_um", "max_angle_deviation_arcsec", "seconds",
                                "blocks_per_second"})
            QVERIFY2(j.contains(QLatin1String(key)), key);
        QVERIFY(j[u"max_chord_deviation_um"_s].toDouble() <= 1.0 && j[u"max_chord_deviation_um"_s].toDouble() > 0);
        QVERIFY(j[u"max_angle_deviation_arcsec"_s].toDouble() <= 10.0);
        QVERIFY(j[u"output_blocks"_s].toInt() > j[u"input_blocks"_s].toInt());
        storage::AxisProgramInfo info;
        const auto blocks = readProgram(out, &info);
        QCOMPARE(info.header.kind, std::string("compensated"));
        QCOMPARE(static_cast<qint64>(blocks.size()), static_cast<qint64>(j[u"output_blocks"_s].toInt()));
        std::vector<model::AxisBlock> m;
        for (const auto& b : blocks)
            if (b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid)
                m.push_back(b);
        motions.push_back(m);
        if (input.endsWith(u".nc"_s)) {
            // M/S words and the dwell in place: after the first point's rapid, before the first feed.
            QCOMPARE(blocks[0].kind, model::AxisBlock::Kind::Comment); // (helix)
            QCOMPARE(blocks[1].kind, model::AxisBlock::Kind::Rapid);
            QCOMPARE(blocks[2].kind, model::AxisBlock::Kind::Code);
            QCOMPARE(blocks[2].text, std::string("S12000 M03"));
            QCOMPARE(blocks[3].kind, model::AxisBlock::Kind::Dwell);
            QCOMPARE(blocks[3].dwellSeconds, 2.0);
        }
    }
    // The same points in three forms (numbers written to nine decimals in all three): one program.
    for (std::size_t f = 1; f < motions.size(); ++f) {
        QCOMPARE(motions[f].size(), motions[0].size());
        for (std::size_t i = 0; i < motions[0].size(); ++i)
            QVERIFY(motions[f][i].axes == motions[0][i].axes && motions[f][i].inverseTimeFeed == motions[0][i].inverseTimeFeed);
    }
}

void TestCompensate::threadsWriteTheSameBytes()
{
    const QString input = write(u"long.csv"_s, csvPath(test::helixPath(3000, 60, 4)));
    QByteArray first;
    for (const QString& threads : {u"1"_s, u"2"_s}) {
        const QString out = file(u"long-%1.nc"_s.arg(threads));
        const auto r = test::runProcess({u"compensate"_s, input, u"--model"_s, file(u"m.json"_s), u"--threads"_s, threads, u"--out"_s, out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QByteArray bytes = contents(out);
        QVERIFY(bytes.size() > 100000);
        if (first.isEmpty())
            first = bytes;
        else
            QVERIFY(bytes == first);
    }
}

void TestCompensate::refusalsNameTheLineAndWriteNothing_data()
{
    QTest::addColumn<QByteArray>("path");
    QTest::addColumn<QString>("name");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("reason");
    QTest::newRow("leaves the stroke") << csvPath(test::strokeLeavingPath()) << u"stroke.csv"_s << QStringList{} << 2 << u"outside the stroke"_s;
    QTest::newRow("through the singularity") << csvPath(test::tiltSweepPath(41, 5, -5)) << u"sing.csv"_s << QStringList{} << 2
                                             << u"singularity"_s;
    QTest::newRow("G91") << QByteArray("G90\nG01 X0 Y0 Z1550 I0 J0 K-1 F100\nG91 X1\n") << u"g91.nc"_s << QStringList{} << 2 << u"G91"_s;
    QTest::newRow("bad frame") << csvPath(test::helixPath(5)) << u"frame.csv"_s << QStringList{u"--frame"_s, u"1,2,3"_s} << 2
                               << u"--frame"_s;
}

void TestCompensate::refusalsNameTheLineAndWriteNothing()
{
    QFETCH(QByteArray, path);
    QFETCH(QString, name);
    QFETCH(QStringList, extra);
    QFETCH(int, exitCode);
    QFETCH(QString, reason);
    const QString input = write(name, path);
    const QString out = file(name + u".nc"_s);
    const QString kept = file(name + u".kept.nc"_s);
    const QByteArray old = "(an older program stays as it was)\n";
    write(name + u".kept.nc"_s, old);
    for (const QString& target : {out, kept}) {
        const auto r = test::runProcess(QStringList{u"compensate"_s, input, u"--model"_s, file(u"m.json"_s), u"--out"_s, target} + extra);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(r.err.contains(reason), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
        if (!extra.contains(u"--frame"_s))
            QVERIFY2(r.err.contains(u"hybridcal compensate: "_s + input + u':'), qPrintable(r.err)); // names the file and its line
    }
    QVERIFY(!QFile::exists(out));
    QCOMPARE(contents(kept), old);
    // No temporary file left beside the target either.
    QCOMPARE(QDir(m_dir.path()).entryList({name + u".nc*"_s}).size(), 0);
}

void TestCompensate::runProgramFollowsThePath()
{
    const auto items = test::coneFrustumPath(60);
    const QString input = write(u"cone.csv"_s, csvPath(items));
    double worst[2] = {0, 0};
    for (int compensated = 0; compensated < 2; ++compensated) {
        const QString program = file(u"cone-%1.nc"_s.arg(compensated));
        QStringList args{u"compensate"_s, input, u"--out"_s, program};
        if (compensated)
            args << u"--model"_s << file(u"m.json"_s);
        QVERIFY(test::runProcess(args).exitCode == 0);
        const QString tips = file(u"tips-%1.csv"_s.arg(compensated));
        const auto r = test::runProcess({u"run-program"_s, program, u"--truth"_s, file(u"t.json"_s), u"--out"_s, tips});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject j = r.json();
        const QList<QByteArray> lines = contents(tips).split('\n');
        QCOMPARE(lines[3], QByteArray("line,s,x_mm,y_mm,z_mm,wx,wy,wz,d1_mm,d2_mm,d3_mm,theta4_deg,theta5_deg"));
        QCOMPARE(lines.size() - 5, j[u"samples"_s].toInt()); // 4 header lines, a final empty one
        QCOMPARE(j[u"motion_blocks"_s].toInt(), static_cast<int>(readProgram(program).size()));
        // The tips, raw (no alignment), against the intended path.
        std::size_t segment = 0;
        for (qsizetype i = 4; i < lines.size() - 1; ++i) {
            const QList<QByteArray> c = lines[i].split(',');
            const Eigen::Vector3d tip(c[2].toDouble(), c[3].toDouble(), c[4].toDouble());
            double best = 1e300;
            std::size_t bestSegment = segment;
            for (std::size_t s = segment; s + 1 < items.size() && s < segment + 4; ++s) {
                const Eigen::Vector3d a = items[s].position, d = items[s + 1].position - a;
                const double t = std::clamp((tip - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
                if ((tip - (a + t * d)).norm() < best) {
                    best = (tip - (a + t * d)).norm();
                    bestSegment = s;
                }
            }
            segment = bestSegment;
            worst[compensated] = std::max(worst[compensated], best * 1000);
        }
    }
    qInfo("raw tip deviation from the intended cone path: uncompensated %.2f µm, compensated %.2f µm", worst[0], worst[1]);
    QVERIFY(worst[1] < worst[0] / 3);
}

void TestCompensate::profileGivesTheGeometry()
{
    // The paper's prototype profile of a new database has the nominal geometry: the same program as
    // without --profile, with the profile named in the metadata. An unknown profile is refused.
    const QString db = file(u"profiles.sqlite"_s);
    const QString profile = u"Paper prototype (Table 3)"_s;
    QVERIFY(test::runProcess({u"import"_s, file(u"s.csv"_s), u"--profile"_s, profile, u"--db"_s, db}).exitCode == 0);
    const QString input = write(u"short.csv"_s, csvPath(test::helixPath(12)));
    const auto plain = test::runProcess({u"compensate"_s, input, u"--model"_s, file(u"m.json"_s), u"--out"_s, file(u"plain.nc"_s)});
    const auto withProfile = test::runProcess(
        {u"compensate"_s, input, u"--model"_s, file(u"m.json"_s), u"--profile"_s, profile, u"--db"_s, db, u"--out"_s, file(u"profile.nc"_s)});
    QVERIFY2(plain.exitCode == 0 && withProfile.exitCode == 0, qPrintable(withProfile.err));
    storage::AxisProgramInfo info;
    const auto a = readProgram(file(u"plain.nc"_s));
    const auto b = readProgram(file(u"profile.nc"_s), &info);
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        QVERIFY(a[i].axes == b[i].axes);
    QVERIFY(std::find(info.header.metadata.begin(), info.header.metadata.end(),
                      std::pair<std::string, std::string>{"profile", "Paper prototype [Table 3]"}) // a comment's parentheses become brackets
            != info.header.metadata.end());
    const auto unknown = test::runProcess({u"compensate"_s, input, u"--profile"_s, u"no such"_s, u"--db"_s, db, u"--out"_s, file(u"x.nc"_s)});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(!QFile::exists(file(u"x.nc"_s)));
    const auto dbAlone = test::runProcess({u"compensate"_s, input, u"--db"_s, db, u"--out"_s, file(u"x.nc"_s)});
    QCOMPARE(dbAlone.exitCode, 2);
    QVERIFY2(dbAlone.err.contains(u"--profile"_s), qPrintable(dbAlone.err));
}

void TestCompensate::storedCalibrationThroughItsStates()
{
    // A calibration stored by `calibrate --session` compensates a program on its own model (the
    // same program as its parameter file gives) and is then compensation-exported; a trace
    // imported later and linked to it verifies it; a rejected one compensates nothing more.
    const QString db = file(u"states.sqlite"_s);
    const QString profile = u"Paper prototype (Table 3)"_s;
    const auto imported = test::runProcess({u"import"_s, file(u"s.csv"_s), u"--profile"_s, profile, u"--db"_s, db});
    QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
    const QString sessionId = QString::number(imported.json()[u"session_id"_s].toInteger());
    const auto calibrated = test::runProcess({u"calibrate"_s, u"--session"_s, sessionId, u"--db"_s, db, u"--out"_s, file(u"stored.json"_s)});
    QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.err));
    const QString id = QString::number(calibrated.json()[u"calibration_id"_s].toInteger());
    auto state = [&](const QStringList& extra = {}) { return test::runProcess(QStringList{u"calibration-state"_s, u"--calibration"_s, id, u"--db"_s, db} + extra); };
    const auto fresh = state();
    QVERIFY2(fresh.exitCode == 0, qPrintable(fresh.err));
    QCOMPARE(fresh.json()[u"state"_s].toString(), u"identified"_s);
    QVERIFY(fresh.json()[u"after_test_id"_s].isNull());

    const QString input = write(u"stored.csv"_s, csvPath(test::helixPath(12)));
    const auto both = test::runProcess({u"compensate"_s, input, u"--calibration"_s, id, u"--model"_s, file(u"m.json"_s), u"--db"_s, db,
                                        u"--out"_s, file(u"x.nc"_s)});
    QCOMPARE(both.exitCode, 2);
    QVERIFY(!QFile::exists(file(u"x.nc"_s)));
    const auto missing = test::runProcess({u"compensate"_s, input, u"--calibration"_s, u"4242"_s, u"--db"_s, db, u"--out"_s, file(u"x.nc"_s)});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(!QFile::exists(file(u"x.nc"_s)));
    const auto stored = test::runProcess({u"compensate"_s, input, u"--calibration"_s, id, u"--db"_s, db, u"--out"_s, file(u"stored.nc"_s)});
    QVERIFY2(stored.exitCode == 0, qPrintable(stored.err));
    QCOMPARE(stored.json()[u"calibration_state"_s].toString(), u"compensation-exported"_s);
    QVERIFY(stored.json()[u"compensated"_s].toBool());
    const auto fromFile = test::runProcess({u"compensate"_s, input, u"--model"_s, file(u"stored.json"_s), u"--out"_s, file(u"file.nc"_s)});
    QVERIFY2(fromFile.exitCode == 0, qPrintable(fromFile.err));
    const auto a = readProgram(file(u"stored.nc"_s));
    const auto b = readProgram(file(u"file.nc"_s));
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        QVERIFY(a[i].axes == b[i].axes);
    QCOMPARE(state().json()[u"state"_s].toString(), u"compensation-exported"_s);

    // The after-trace, imported on its own (days later), then linked.
    QVERIFY(test::runProcess({u"circle"_s, u"--truth"_s, file(u"t.json"_s), u"--model"_s, file(u"stored.json"_s), u"--out"_s,
                              file(u"after.csv"_s)})
                .exitCode == 0);
    const auto trace = test::runProcess({u"import-trace"_s, file(u"after.csv"_s), u"--profile"_s, profile, u"--db"_s, db});
    QVERIFY2(trace.exitCode == 0, qPrintable(trace.err));
    QCOMPARE(state().json()[u"state"_s].toString(), u"compensation-exported"_s);
    const QString testId = QString::number(trace.json()[u"test_id"_s].toInteger());
    const auto notATest = state({u"--verified-by"_s, u"4242"_s});
    QCOMPARE(notATest.exitCode, 2);
    const auto verified = state({u"--verified-by"_s, testId});
    QVERIFY2(verified.exitCode == 0, qPrintable(verified.err));
    QCOMPARE(verified.json()[u"state"_s].toString(), u"verified"_s);
    QCOMPARE(verified.json()[u"after_test_id"_s].toInteger(), testId.toLongLong());

    // Rejected: a reason is required; afterwards nothing moves it and no program is written.
    const auto noReason = state({u"--reject"_s, u" "_s});
    QCOMPARE(noReason.exitCode, 2);
    QVERIFY2(noReason.err.contains(u"reason"_s), qPrintable(noReason.err));
    const auto twoActions = state({u"--reject"_s, u"x"_s, u"--exported"_s});
    QCOMPARE(twoActions.exitCode, 2);
    const auto rejected = state({u"--reject"_s, u"bar slipped at pose 7"_s});
    QVERIFY2(rejected.exitCode == 0, qPrintable(rejected.err));
    QCOMPARE(rejected.json()[u"state"_s].toString(), u"rejected"_s);
    QCOMPARE(rejected.json()[u"reason"_s].toString(), u"bar slipped at pose 7"_s);
    QVERIFY(!rejected.json()[u"state_changed"_s].toString().isEmpty());
    const auto exportedAgain = state({u"--exported"_s});
    QCOMPARE(exportedAgain.exitCode, 2);
    QVERIFY2(exportedAgain.err.contains(u"was rejected"_s), qPrintable(exportedAgain.err));
    const auto refused = test::runProcess({u"compensate"_s, input, u"--calibration"_s, id, u"--db"_s, db, u"--out"_s, file(u"rejected.nc"_s)});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(u"was rejected"_s), qPrintable(refused.err));
    QVERIFY(!QFile::exists(file(u"rejected.nc"_s)));
    QCOMPARE(state().json()[u"state"_s].toString(), u"rejected"_s);
}

QTEST_GUILESS_MAIN(TestCompensate)
#include "tst_compensate.moc"
