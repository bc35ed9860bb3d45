// The whole chain of a real calibration, run as a user would on the virtual prototype:
// plan → `program` → the machine runs it (`simulate-recordings`: transients, noise, a clock
// offset, a vibrating dwell) → `assemble` (from the program and from the pose sheet) →
// `calibrate` → `circle` with the model. The data the assembly sees were made by a program the
// project wrote, run in time on a machine with errors the identification does not know.

#include "tests/ProcessRunner.h"
#include "tests/FileHelpers.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using hc::test::readAll;
using hc::test::runProcess;

class TestCampaignChain final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void planToVerifiedModel()
    {
        // A truth machine with the paper's errors (its session is not used: only the truth).
        auto truth = runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"3"_s, u"--out"_s,
                                 path(u"unused.csv"_s), u"--truth-out"_s, path(u"truth.json"_s)});
        QVERIFY2(truth.exitCode == 0, qPrintable(truth.err));

        auto program = runProcess({u"program"_s, u"--plan"_s, u"paper"_s, u"--points"_s, u"32"_s, u"--out"_s,
                                   path(u"p.nc"_s), u"--poses-out"_s, path(u"poses.csv"_s)});
        QVERIFY2(program.exitCode == 0, qPrintable(program.err));
        QCOMPARE(program.json().value(u"poses"_s).toInt(), 32);

        const double offset = 47.321;
        auto recordings = runProcess({u"simulate-recordings"_s, u"--program"_s, path(u"p.nc"_s), u"--truth"_s,
                                      path(u"truth.json"_s), u"--centre"_s, u"0,0,1500"_s, u"--bar-mm"_s, u"150"_s,
                                      u"--out-machine"_s, path(u"m.csv"_s), u"--out-ballbar"_s, path(u"b.csv"_s),
                                      u"--clock-offset-s"_s, QString::number(offset), u"--noise-um"_s, u"0.3"_s,
                                      u"--encoder-noise-um"_s, u"0.1"_s, u"--disturb-pose"_s, u"11"_s,
                                      u"--ballbar-extra-s"_s, u"90"_s, u"--seed"_s, u"5"_s});
        QVERIFY2(recordings.exitCode == 0, qPrintable(recordings.err));

        auto fromProgram = runProcess({u"assemble"_s, u"--machine-log"_s, path(u"m.csv"_s), u"--ballbar-log"_s,
                                       path(u"b.csv"_s), u"--centre"_s, u"0,0,1500"_s, u"--program"_s, path(u"p.nc"_s),
                                       u"--out"_s, path(u"s1.csv"_s)});
        QVERIFY2(fromProgram.exitCode == 0, qPrintable(fromProgram.err));
        const QJsonObject a = fromProgram.json();
        QVERIFY2(std::abs(a.value(u"clock_offset_s"_s).toDouble() - offset) <= 0.010,
                 qPrintable(QString::number(a.value(u"clock_offset_s"_s).toDouble(), 'f', 4)));
        QCOMPARE(a.value(u"measurements"_s).toInt(), 31);
        QCOMPARE(a.value(u"missing_poses"_s).toArray(), QJsonArray{11});
        const QJsonArray leftOut = a.value(u"left_out"_s).toArray();
        QCOMPARE(leftOut.size(), 1);
        QVERIFY2(leftOut[0].toObject().value(u"reason"_s).toString().contains(u"standard deviation"_s),
                 qPrintable(leftOut[0].toObject().value(u"reason"_s).toString()));

        // The operator's pose sheet instead of the program: the same session.
        auto fromSheet = runProcess({u"assemble"_s, u"--machine-log"_s, path(u"m.csv"_s), u"--ballbar-log"_s,
                                     path(u"b.csv"_s), u"--centre"_s, u"0,0,1500"_s, u"--poses"_s, path(u"poses.csv"_s),
                                     u"--out"_s, path(u"s2.csv"_s)});
        QVERIFY2(fromSheet.exitCode == 0, qPrintable(fromSheet.err));
        QCOMPARE(fromSheet.json().value(u"measurements"_s).toInt(), 31);
        QCOMPARE(fromSheet.json().value(u"missing_poses"_s).toArray(), QJsonArray{11});
        // Identical but for the line that names the plan's file.
        auto withoutPlanLine = [](QByteArray text) {
            QList<QByteArray> lines = text.split('\n');
            lines.removeIf([](const QByteArray& l) { return l.startsWith("# program:") || l.startsWith("# poses:"); });
            return lines;
        };
        QCOMPARE(withoutPlanLine(readAll(path(u"s2.csv"_s))), withoutPlanLine(readAll(path(u"s1.csv"_s))));

        auto calibrate = runProcess({u"calibrate"_s, path(u"s1.csv"_s), u"--out"_s, path(u"model.json"_s)});
        QVERIFY2(calibrate.exitCode == 0, qPrintable(calibrate.err));

        auto before = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s)});
        auto after = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s), u"--model"_s, path(u"model.json"_s)});
        QVERIFY2(before.exitCode == 0 && after.exitCode == 0, qPrintable(before.err + after.err));
        const double gBefore = before.json().value(u"G_um"_s).toDouble();
        const double gAfter = after.json().value(u"G_um"_s).toDouble();
        qInfo("G before %.3f µm, after %.3f µm", gBefore, gAfter);
        QVERIFY2(gBefore > 3, qPrintable(QString::number(gBefore))); // the paper's errors: about 6 µm
        // Averaged dwells: the calibrated machine is round to a fraction of a micrometre, a tenth of before.
        QVERIFY2(gAfter < 0.5 && gAfter < gBefore / 10, qPrintable(QString::number(gAfter)));
    }
};

QTEST_GUILESS_MAIN(TestCampaignChain)
#include "tst_campaignchain.moc"
