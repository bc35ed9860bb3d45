// Other instruments' trace files: each mapping option, refusals with line and column (never a
// silent zero), and a round trip against a native trace written in a foreign layout.

#include "storage/ForeignTrace.h"
#include "storage/NumberFormat.h"
#include "storage/TraceFile.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

FileError refusal(const QByteArray& bytes, const ForeignTraceMapping& m)
{
    const auto t = parseForeignTrace(bytes, u"f.txt"_s, m);
    if (t)
        return FileError{u"(accepted)"_s, -1, -1, QString()};
    return t.error();
}

} // namespace

class TestForeignTrace : public QObject {
    Q_OBJECT
private slots:
    void defaultMappingWithHeaderSkipped()
    {
        ForeignTraceMapping m;
        m.skipLines = 1;
        const auto t = parseForeignTrace("Angle,Dev,Dir\n0,1.5,ccw\n10,-2,ccw\n\n20,0.25,cw\n", u"f.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->samples.size(), std::size_t(3));
        QCOMPARE(t->samples[1].angleDeg, 10.0);
        QCOMPARE(t->samples[1].deviationUm, -2.0);
        QCOMPARE(t->samples[2].direction, model::Direction::Cw);
        QCOMPARE(t->samples[0].direction, model::Direction::Ccw);
        QCOMPARE(t->radius, 150.0);
    }

    void semicolonDecimalCommaMillimetresMappedDirections()
    {
        ForeignTraceMapping m;
        m.delimiter = ';';
        m.decimalComma = true;
        m.skipLines = 3;
        m.angleColumn = 2;
        m.deviationColumn = 4;
        m.directionColumn = 1;
        m.unit = DeviationUnit::Millimetre;
        m.ccwValue = u"1"_s;
        m.cwValue = u"-1"_s;
        m.radius = 100;
        m.plane = model::TestPlane::YZ;
        const QByteArray text = "Renishaw export\nRadius;100\nDir;Angle;x;Dev\n1;0,5;x;0,0015\n-1;359,5;x;-0,002\n";
        const auto t = parseForeignTrace(text, u"f.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->samples.size(), std::size_t(2));
        QCOMPARE(t->samples[0].angleDeg, 0.5);
        QVERIFY(std::abs(t->samples[0].deviationUm - 1.5) < 1e-12);
        QVERIFY(std::abs(t->samples[1].deviationUm + 2.0) < 1e-12);
        QCOMPARE(t->samples[1].direction, model::Direction::Cw);
        QCOMPARE(t->plane, model::TestPlane::YZ);
        QCOMPARE(t->radius, 100.0);
    }

    void blanksTabsAndInches()
    {
        ForeignTraceMapping m;
        m.delimiter = ' ';
        m.unit = DeviationUnit::Inch;
        auto t = parseForeignTrace("   0    0.001  ccw\n 90\t-0.0005 ccw\n", u"f.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QVERIFY(std::abs(t->samples[0].deviationUm - 25.4) < 1e-12);
        QVERIFY(std::abs(t->samples[1].deviationUm + 12.7) < 1e-12);
        QCOMPARE(t->samples[1].angleDeg, 90.0);
        m.delimiter = '\t';
        m.unit = DeviationUnit::Micrometre;
        t = parseForeignTrace("0\t3\tccw\n45\t 4 \tcw\n", u"f.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->samples[1].deviationUm, 4.0);
    }

    void timeFeedAndRadiusGiveTheAngle()
    {
        ForeignTraceMapping m;
        m.angleColumn = 0;
        m.timeColumn = 1;
        m.feed = 1000; // mm/min
        m.radius = 150;
        m.startAngleDeg = 10;
        const auto t = parseForeignTrace("2.0,1,ccw\n2.5,2,ccw\n7.0,3,cw\n7.9,4,cw\n", u"f.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        const double degPerSecond = 1000.0 / 60.0 / 150.0 * 180.0 / std::numbers::pi;
        QCOMPARE(t->samples[0].angleDeg, 10.0);
        QVERIFY(std::abs(t->samples[1].angleDeg - (10.0 + 0.5 * degPerSecond)) < 1e-12);
        QCOMPARE(t->samples[2].angleDeg, 10.0); // each direction starts at the start angle
        QVERIFY(std::abs(t->samples[3].angleDeg - (10.0 - 0.9 * degPerSecond)) < 1e-12); // cw runs backwards
        QCOMPARE(*t->feed, 1000.0);
    }

    void directionByFileAndTwoFiles()
    {
        ForeignTraceMapping m;
        m.directionColumn = 0;
        m.fileDirection = model::Direction::Ccw;
        auto a = parseForeignTrace("0,1\n10,2\n", u"a.txt"_s, m);
        QVERIFY(a);
        m.fileDirection = model::Direction::Cw;
        const auto b = parseForeignTrace("0,3\n10,4\n", u"b.txt"_s, m);
        QVERIFY(b);
        QCOMPARE(b->samples[0].direction, model::Direction::Cw);
        QVERIFY(appendDirection(*a, *b, u"b.txt"_s));
        QCOMPARE(a->samples.size(), std::size_t(4));
        QCOMPARE(a->samples[2].direction, model::Direction::Cw);
        QCOMPARE(a->samples[3].deviationUm, 4.0);
        // The same direction twice is a duplicate, naming the second file.
        m.fileDirection = model::Direction::Ccw;
        const auto again = parseForeignTrace("10,5\n", u"c.txt"_s, m);
        QVERIFY(again);
        const auto refused = appendDirection(*a, *again, u"c.txt"_s);
        QVERIFY(!refused);
        QCOMPARE(refused.error().file, u"c.txt"_s);
        QVERIFY(refused.error().message.contains(u"10°"_s));
    }

    void refusalsNameLineAndColumn_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<bool>("decimalComma");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("words");
        QTest::newRow("letters") << QByteArray("h\n0,1,ccw\n10,abc,ccw\n") << false << 3 << 4 << u"'abc' is not a number"_s;
        QTest::newRow("empty cell") << QByteArray("h\n0,1,ccw\n10, ,ccw\n") << false << 3 << 4 << u"an empty cell"_s;
        QTest::newRow("nan") << QByteArray("h\n0,nan,ccw\n") << false << 2 << 3 << u"'nan'"_s;
        QTest::newRow("trailing text") << QByteArray("h\n0,1um,ccw\n") << false << 2 << 3 << u"'1um'"_s;
        QTest::newRow("unknown direction") << QByteArray("h\n0,1,ccw\n10,1,  CW\n") << false << 3 << 8 << u"'CW' is neither 'ccw'"_s;
        QTest::newRow("too few columns") << QByteArray("h\n0,1\n") << false << 2 << 0 << u"reads column 3"_s;
        QTest::newRow("duplicate") << QByteArray("h\n0,1,ccw\n0,2,ccw\n") << false << 3 << 1 << u"line 3 repeats line 2"_s;
        QTest::newRow("beyond the radius") << QByteArray("h\n0,150000,ccw\n") << false << 2 << 3 << u"not smaller than the radius"_s;
        QTest::newRow("point in decimal comma") << QByteArray("h\n0;1.5;ccw\n") << true << 2 << 3 << u"with a decimal comma"_s;
        QTest::newRow("no rows") << QByteArray("h\n\n") << false << 0 << 0 << u"no rows after the 1 skipped"_s;
    }
    void refusalsNameLineAndColumn()
    {
        QFETCH(QByteArray, text);
        QFETCH(bool, decimalComma);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, words);
        ForeignTraceMapping m;
        m.skipLines = 1;
        if (decimalComma) {
            m.decimalComma = true;
            m.delimiter = ';';
        }
        const FileError e = refusal(text, m);
        QVERIFY2(e.line != -1, "accepted a malformed file");
        QCOMPARE(e.file, u"f.txt"_s);
        QCOMPARE(e.line, line);
        QCOMPARE(e.column, column);
        QVERIFY2(e.message.contains(words), qPrintable(e.toString()));
    }

    void timeGoingBackIsRefused()
    {
        ForeignTraceMapping m;
        m.angleColumn = 0;
        m.timeColumn = 1;
        m.feed = 500;
        const FileError e = refusal("0,1,ccw\n1,1,ccw\n0.5,1,ccw\n", m);
        QCOMPARE(e.line, 3);
        QCOMPARE(e.column, 1);
        QVERIFY(e.message.contains(u"before the previous row"_s));
    }

    void mappingProblems()
    {
        ForeignTraceMapping m;
        m.decimalComma = true; // with ',' as delimiter
        QVERIFY(mappingProblem(m));
        QVERIFY(refusal("0,1,ccw\n", m).message.contains(u"decimal comma"_s));
        m = {};
        m.angleColumn = 0;
        m.timeColumn = 1;
        QVERIFY(mappingProblem(m)->contains(u"feed"_s));
        m = {};
        m.directionColumn = 2;
        QVERIFY(mappingProblem(m)->contains(u"same column"_s));
        m = {};
        m.timeColumn = 4;
        QVERIFY(mappingProblem(m)->contains(u"not both"_s));
        m = {};
        m.cwValue = u"ccw"_s;
        QVERIFY(mappingProblem(m));
        m = {};
        m.delimiter = '|';
        QVERIFY(mappingProblem(m));
        QVERIFY(!mappingProblem(ForeignTraceMapping{}));
    }

    void previewGoesOnAfterAnError()
    {
        ForeignTraceMapping m;
        const auto rows = previewForeignTrace("0,1,ccw\n10,x,ccw\n20,3,cw\n30,4,cw\n", u"f.txt"_s, m, 3);
        QCOMPARE(rows.size(), std::size_t(3));
        QVERIFY(rows[0].sample && !rows[0].error);
        QVERIFY(!rows[1].sample && rows[1].error);
        QCOMPARE(rows[1].error->line, 2);
        QCOMPARE(rows[1].error->column, 4);
        QCOMPARE(rows[1].cells, (QStringList{u"10"_s, u"x"_s, u"ccw"_s}));
        QCOMPARE(rows[2].sample->deviationUm, 3.0);
    }

    void roundTripAgainstANativeTrace()
    {
        model::CircularTrace native;
        native.radius = 120;
        native.plane = model::TestPlane::ZX;
        native.centre = Eigen::Vector3d(1, 2, 1500);
        for (int k = 0; k < 360; ++k) {
            const double a = k * 1.0 + 0.125;
            native.samples.push_back({a, 3.0 * std::sin(a * 0.0174532925199) + 0.001 * k, model::Direction::Ccw});
            native.samples.push_back({a, -2.0 * std::cos(a * 0.0174532925199) - 0.0007 * k, model::Direction::Cw});
        }
        const auto reread = parseTrace(formatTrace(native), u"native.csv"_s);
        QVERIFY(reread);
        // The same samples in a foreign layout: semicolons, decimal comma, mm, "+"/"-" for the
        // direction in the first column, two header lines.
        QByteArray foreign = "Ballbar export\nDir;Dev [mm];Angle [deg]\n";
        for (const auto& s : reread->samples) {
            QByteArray dev = formatNumber(s.deviationUm / 1000.0), angle = formatNumber(s.angleDeg);
            dev.replace('.', ',');
            angle.replace('.', ',');
            foreign += QByteArray(s.direction == model::Direction::Ccw ? "+" : "-") + ';' + dev + ';' + angle + '\n';
        }
        ForeignTraceMapping m;
        m.delimiter = ';';
        m.decimalComma = true;
        m.skipLines = 2;
        m.directionColumn = 1;
        m.ccwValue = u"+"_s;
        m.cwValue = u"-"_s;
        m.deviationColumn = 2;
        m.angleColumn = 3;
        m.unit = DeviationUnit::Millimetre;
        m.radius = native.radius;
        m.plane = native.plane;
        m.centre = native.centre;
        const auto t = parseForeignTrace(foreign, u"foreign.txt"_s, m);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->samples.size(), reread->samples.size());
        for (std::size_t i = 0; i < t->samples.size(); ++i) {
            QCOMPARE(t->samples[i].angleDeg, reread->samples[i].angleDeg);
            QCOMPARE(t->samples[i].direction, reread->samples[i].direction);
            QVERIFY(std::abs(t->samples[i].deviationUm - reread->samples[i].deviationUm) < 1e-9);
        }
        QCOMPARE(t->centre, reread->centre);
        QCOMPARE(t->plane, reread->plane);
        QCOMPARE(t->radius, reread->radius);
    }
};

QTEST_GUILESS_MAIN(TestForeignTrace)
#include "tst_foreigntrace.moc"
