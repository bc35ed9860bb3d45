// Axis programs (machine-io §1): streamed writing, strict reading with line and column, the
// line reader under them, and the axis values <-> tool pose helpers of model/AxisProgram.h.

#include "model/AxisProgram.h"
#include "model/Units.h"
#include "storage/AxisProgramFile.h"
#include "storage/LineReader.h"
#include "tests/FileHelpers.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace Qt::Literals::StringLiterals;
using namespace hc::storage;
using hc::model::AxisBlock;
using hc::model::AxisValues;

using hc::test::readAll;
using hc::test::writeAll;

namespace {

AxisBlock feed(const AxisValues& axes, double f)
{
    AxisBlock b;
    b.kind = AxisBlock::Kind::Feed;
    b.axes = axes;
    b.inverseTimeFeed = f;
    return b;
}

} // namespace

class TestAxisProgramFile final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    /// The error of reading `program` (a valid header is prepended unless it has one).
    QString refusal(const QByteArray& body)
    {
        const QString file = path(u"bad.nc"_s);
        writeAll(file, "(hybridcal measurement program)\nG90 G21 G93\n" + body);
        const auto r = readAxisProgram(file, {});
        return r ? QString() : r.error().toString();
    }

private slots:
    void writtenProgramReadsBackExactly()
    {
        const QString file = path(u"p.nc"_s);
        AxisProgramWriter writer(file);
        QVERIFY(writer.open({"measurement", {{"profile", "paper prototype"}, {"centre_mm", "0,0,-1200"}}}));
        std::vector<AxisBlock> blocks;
        AxisBlock stop;
        stop.kind = AxisBlock::Kind::Code;
        stop.text = "M00";
        stop.comment = "attach the ball-bar (then start)";
        blocks.push_back(stop);
        AxisBlock rapid;
        rapid.kind = AxisBlock::Kind::Rapid;
        rapid.axes << 1210.123456, 1190.5, 1300.000001, -179.999999, 45.25;
        blocks.push_back(rapid);
        blocks.push_back(feed((AxisValues() << 1211.000002, 1189.25, 1301.75, -359.5, -12.000004).finished(), 123.456789));
        blocks.push_back(feed((AxisValues() << 1211.5, 1189.0, 1302.0, -400.25, -12.5).finished(), 0.0001234567891));
        AxisBlock dwell;
        dwell.kind = AxisBlock::Kind::Dwell;
        dwell.dwellSeconds = 2.5;
        blocks.push_back(dwell);
        AxisBlock capture;
        capture.kind = AxisBlock::Kind::Code;
        capture.text = "M100";
        capture.comment = "pose 1";
        blocks.push_back(capture);
        AxisBlock note;
        note.kind = AxisBlock::Kind::Comment;
        note.text = "transit to pose 2";
        blocks.push_back(note);
        for (const AxisBlock& b : blocks)
            QVERIFY(writer.write(b));
        QVERIFY(writer.commit());

        const QByteArray text = readAll(file);
        QVERIFY(text.startsWith("(hybridcal measurement program)\n(profile: paper prototype)\n(centre_mm: 0,0,-1200)\nG90 G21 G93\nM00 (attach the ball-bar [then start])\n"));
        QVERIFY(text.contains("G00 U1210.123456 V1190.500000 W1300.000001 A-179.999999 B45.250000\n"));
        QVERIFY(text.contains("G01 U1211.000002 V1189.250000 W1301.750000 A-359.500000 B-12.000004 F123.456789\n"));
        QVERIFY(text.contains("G04 P2.5\nM100 (pose 1)\n(transit to pose 2)\n"));
        QVERIFY(text.endsWith("M30\n"));

        std::vector<AxisBlock> back;
        const auto info = readAxisProgram(file, [&](const AxisBlock& b) -> std::expected<void, FileError> {
            back.push_back(b);
            return {};
        });
        QVERIFY2(info, info ? "" : qPrintable(info.error().toString()));
        QCOMPARE(info->header.kind, std::string("measurement"));
        QCOMPARE(info->header.metadata.size(), std::size_t(2));
        QCOMPARE(info->header.metadata[1].second, std::string("0,0,-1200"));
        QCOMPARE(info->motionBlocks, qint64(3));
        QCOMPARE(back.size(), blocks.size());
        for (std::size_t i = 0; i < blocks.size(); ++i) {
            QCOMPARE(back[i].kind, blocks[i].kind);
            QVERIFY2((back[i].axes - blocks[i].axes).cwiseAbs().maxCoeff() <= 5e-7, qPrintable(QString::number(i)));
            QCOMPARE(back[i].text, blocks[i].text);
        }
        QCOMPARE(back[2].inverseTimeFeed, 123.456789);
        QVERIFY(std::abs(back[3].inverseTimeFeed / 0.0001234567891 - 1) < 1e-8); // nine significant digits
        QCOMPARE(back[4].dwellSeconds, 2.5);
        QCOMPARE(back[5].comment, std::string("pose 1"));
        QCOMPARE(back[0].comment, std::string("attach the ball-bar [then start]"));
        QCOMPARE(back[1].line, 6);
    }

    void otherAxisLettersAreRespected()
    {
        hc::model::AxisLetters letters;
        letters.letters = {'X', 'Y', 'Z', 'C', 'B'};
        QVERIFY(letters.problem().empty());
        const QString file = path(u"xyz.nc"_s);
        AxisProgramWriter writer(file, letters);
        QVERIFY(writer.open({"measurement", {}}));
        QVERIFY(writer.write(feed((AxisValues() << 1, 2, 3, 4, 5).finished(), 10)));
        QVERIFY(writer.commit());
        QVERIFY(readAll(file).contains("G01 X1.000000 Y2.000000 Z3.000000 C4.000000 B5.000000 F10\n"));
        QVERIFY(readAxisProgram(file, {}, letters));
        const auto withDefaults = readAxisProgram(file, {});
        QVERIFY(!withDefaults);
        QVERIFY2(withDefaults.error().toString().endsWith(u"xyz.nc:3:5: word X is not part of the axis-program subset"_s),
                 qPrintable(withDefaults.error().toString()));
        letters.letters = {'U', 'V', 'W', 'A', 'A'};
        QVERIFY(!letters.problem().empty());
        letters.letters = {'U', 'V', 'W', 'F', 'B'};
        QVERIFY(!letters.problem().empty());
    }

    void refusalsNameLineAndColumn_data()
    {
        QTest::addColumn<QByteArray>("body");
        QTest::addColumn<QString>("expected");
        const QByteArray ok = "G01 U1 V2 W3 A4 B5 F1\n";
        QTest::newRow("incremental") << QByteArray("G91\nM30\n") << u":3:1: G91 (incremental"_s;
        QTest::newRow("inches") << QByteArray("  G20\nM30\n") << u":3:3: G20 (inches)"_s;
        QTest::newRow("arc") << QByteArray("G02 U1 V2 W3 A4 B5 F1\nM30\n") << u":3:1: G02 is not part of the axis-program subset"_s;
        QTest::newRow("unknown word") << QByteArray("G01 U1 V2 W3 A4 B5 F1 X7\nM30\n") << u":3:23: word X is not part"_s;
        QTest::newRow("missing axis") << QByteArray("G01 U1 V2 W3 A4 F1\nM30\n") << u":3:1: motion block without axis word B"_s;
        QTest::newRow("bad number") << QByteArray("G01 U1 V2,5 W3 A4 B5 F1\nM30\n") << u":3:8: word V: '2,5' is not a number"_s;
        QTest::newRow("lone point") << QByteArray("G01 U. V2 W3 A4 B5 F1\nM30\n") << u":3:5: word U: '.'"_s;
        QTest::newRow("no feed") << QByteArray("G01 U1 V2 W3 A4 B5\nM30\n") << u":3:1: G01 in inverse-time mode needs a positive F"_s;
        QTest::newRow("units per minute") << QByteArray("G94\nG01 U1 V2 W3 A4 B5 F100\nM30\n") << u":4:1: G01 needs inverse-time feed"_s;
        QTest::newRow("A jumps") << QByteArray(ok + "G01 U1 V2 W3 A184.5 B5 F1\nM30\n") << u":4:1: A jumps by 180.500° from line 3"_s;
        QTest::newRow("after M30") << QByteArray(ok + "M30\n" + ok) << u":5:1: nothing may follow M30"_s;
        QTest::newRow("no M30") << QByteArray(ok) << u":3: the program does not end with M30"_s;
        QTest::newRow("open comment") << QByteArray("G01 U1 V2 W3 A4 B5 F1 (pose 3\nM30\n") << u":3:23: comment is not closed"_s;
        QTest::newRow("text after comment") << QByteArray("M100 (pose 3) M101\nM30\n") << u":3:15: a comment ends the block"_s;
        QTest::newRow("twice") << QByteArray("G01 U1 U2 V2 W3 A4 B5 F1\nM30\n") << u":3:8: axis word U given twice"_s;
        QTest::newRow("dwell without P") << QByteArray("G04\nM30\n") << u":3:1: G04 needs a dwell time"_s;
        QTest::newRow("code with motion") << QByteArray("G01 U1 V2 W3 A4 B5 F1 M100\nM30\n") << u":3:1: M, S and T words must be a block of their own"_s;
        QTest::newRow("NUL") << QByteArray("G01 U1 V2\0 W3 A4 B5 F1\nM30\n", 27) << u":3:10: file is not text (a NUL byte)"_s;
        QTest::newRow("long line") << QByteArray("(" + QByteArray(70000, 'x') + ")\nM30\n") << u":3: line is longer than"_s;
    }

    void refusalsNameLineAndColumn()
    {
        QFETCH(QByteArray, body);
        QFETCH(QString, expected);
        const QString message = refusal(body);
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void headerIsRequired()
    {
        const QString file = path(u"foreign.nc"_s);
        QVERIFY(writeAll(file, "%\nG90\nG01 U1 V2 W3 A4 B5 F1\nM30\n"));
        const auto r = readAxisProgram(file, {});
        QVERIFY(!r);
        QVERIFY(r.error().toString().contains(u"foreign.nc:1:1: not a hybridcal axis program"_s));
        QVERIFY(!readAxisProgram(path(u"missing.nc"_s), {}));
    }

    void failedWriteLeavesTheTargetAlone()
    {
        const QString file = path(u"kept.nc"_s);
        QVERIFY(writeAll(file, "old contents\n"));
        {
            AxisProgramWriter writer(file);
            QVERIFY(writer.open({"compensated", {}}));
            for (int i = 0; i < 50000; ++i) // several buffer flushes
                QVERIFY(writer.write(feed(AxisValues::Constant(i * 1e-3), 1)));
            // destroyed without commit: a run that fails halfway
        }
        QCOMPARE(readAll(file), QByteArray("old contents\n"));
        QCOMPARE(QDir(m_dir.path()).entryList(QDir::Files).filter(u"kept"_s), QStringList{u"kept.nc"_s});
        QVERIFY(!AxisProgramWriter(m_dir.path()).open({"x", {}})); // a folder is never replaced
    }

    void lineReaderHandlesEndsAndBreaks()
    {
        const QString file = path(u"lines.txt"_s);
        QVERIFY(writeAll(file, "\xEF\xBB\xBFone\r\n\ntwo,  three ,four\nlast"));
        LineReader reader(file);
        QVERIFY(!reader.openError());
        std::vector<std::string> lines;
        std::string_view line;
        while (true) {
            auto more = reader.next(line);
            QVERIFY(more);
            if (!*more)
                break;
            lines.emplace_back(line);
        }
        QCOMPARE(lines, (std::vector<std::string>{"one", "", "two,  three ,four", "last"}));
        QCOMPARE(reader.lineNumber(), 4);
        QCOMPARE(reader.position(), reader.size());
        std::vector<std::string_view> cells;
        std::vector<int> columns;
        splitCsvLine(" a, bb ,,c", cells, columns);
        QCOMPARE(cells, (std::vector<std::string_view>{"a", "bb", "", "c"}));
        QCOMPARE(columns, (std::vector<int>{2, 5, 9, 10}));
    }

    void lineReaderStreamsLargeFiles()
    {
        // Lines straddle the 1 MiB chunks: every one comes back whole and in order.
        const QString file = path(u"big.txt"_s);
        QByteArray text;
        for (int i = 0; i < 200000; ++i)
            text += QByteArray::number(i) + ',' + QByteArray(i % 17, 'x') + '\n';
        QVERIFY(writeAll(file, text));
        LineReader reader(file);
        std::string_view line;
        int n = 0;
        while (true) {
            auto more = reader.next(line);
            QVERIFY(more);
            if (!*more)
                break;
            const QByteArray expected = QByteArray::number(n) + ',' + QByteArray(n % 17, 'x');
            if (QByteArrayView(line.data(), static_cast<qsizetype>(line.size())) != expected)
                QFAIL(qPrintable(u"line %1 came back as '%2'"_s.arg(n + 1).arg(QString::fromUtf8(line.data(), static_cast<qsizetype>(line.size())))));
            ++n;
        }
        QCOMPARE(n, 200000);
    }

    void blockTimes()
    {
        const AxisValues from = (AxisValues() << 1000, 1000, 1000, 0, 0).finished();
        AxisBlock b = feed((AxisValues() << 1010, 1000, 1000, 0, 0).finished(), 12); // 1/12 min
        QCOMPARE(hc::model::blockSeconds(b, from), 5.0);
        b.kind = AxisBlock::Kind::Rapid; // 10 mm at 10 000 mm/min = 0.06 s; 0 deg
        QCOMPARE(hc::model::blockSeconds(b, from), 0.06);
        b.axes[4] = 36; // 36° at 7200°/min = 0.3 s: the wrist is slower
        QCOMPARE(hc::model::blockSeconds(b, from), 0.3);
        b.kind = AxisBlock::Kind::Dwell;
        b.dwellSeconds = 2;
        QCOMPARE(hc::model::blockSeconds(b, from), 2.0);
        b.kind = AxisBlock::Kind::Code;
        QCOMPARE(hc::model::blockSeconds(b, from), 0.0);
    }

    void axisValuesAndToolPoseAgree()
    {
        // Commanding the axis values of an inverse-kinematics solution puts the tool where it
        // was asked to go (parallel forward kinematics then the chain), and θ4 is unwrapped
        // next to the previous block.
        hc::model::Machine machine;
        machine.errors.at(3) = 12.0; // some leg and serial errors
        machine.errors.at(30) = -25.0;
        const Eigen::Vector3d q(30, -20, 1650); // 150 mm beyond the planning's default centre
        const Eigen::Vector3d w = Eigen::Vector3d(0.2, -0.1, 1).normalized();
        const auto ik = hc::model::compensatedInverseKinematics(machine, q, w);
        QVERIFY(ik);
        QVERIFY(ik->violations.empty());
        const AxisValues a = hc::model::axisValues(*ik, 700.0);
        QVERIFY(std::abs(a[3] - 700.0) <= 180.0);
        QVERIFY(std::abs(std::remainder(a[3] - ik->joints[3] * hc::model::kDegPerRad, 360.0)) < 1e-9);
        Eigen::Vector3d leg;
        const auto pose = hc::model::toolPoseAtAxes(machine, a, std::nullopt, &leg);
        QVERIFY2(pose, pose ? "" : pose.error().message.c_str());
        QVERIFY((pose->q - q).norm() < 1e-8);
        QVERIFY((pose->w - w).norm() < 1e-9);
        QVERIFY((leg - ik->joints.head<3>()).norm() < 1e-8);
        QVERIFY(hc::model::axisLimitViolations(machine.geometry, a).empty());
        AxisValues outside = a;
        outside[0] = machine.geometry.actuatorMax() + 1;
        outside[4] = 95;
        QCOMPARE(hc::model::axisLimitViolations(machine.geometry, outside).size(), std::size_t(2));
        QVERIFY(!hc::model::toolPoseAtAxes(machine, outside));
    }
};

QTEST_GUILESS_MAIN(TestAxisProgramFile)
#include "tst_axisprogramfile.moc"
