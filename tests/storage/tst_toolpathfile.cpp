// Tool-path readers (machine-io §4): what each of the three forms yields, item by item and in
// place, and every construct outside the subset refused with its line and column.

#include "storage/ToolPathFile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;
using Kind = model::ToolPathItem::Kind;

Q_DECLARE_METATYPE(storage::ToolPathFormat)

namespace {

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

std::expected<std::vector<model::ToolPathItem>, storage::FileError> readAll(const QString& path)
{
    std::vector<model::ToolPathItem> items;
    const auto info = storage::readToolPath(path, [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
        items.push_back(item);
        return {};
    });
    if (!info)
        return std::unexpected(info.error());
    if (info->items != static_cast<qint64>(items.size()))
        qFatal("item count");
    return items;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-12; }

} // namespace

class TestToolPathFile final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void gcodeSubsetIsRead();
    void aptIsRead();
    void csvIsRead();
    void formatIsDetected();
    void refusalsNameLineAndColumn_data();
    void refusalsNameLineAndColumn();

private:
    QTemporaryDir m_dir;
};

void TestToolPathFile::gcodeSubsetIsRead()
{
    const QByteArray text = "%\n"
                            "(five-axis finishing) ; from the CAM\n"
                            "N10 G90 G21 G94 G17 G40 G49\n"
                            "N20 G43.4 H1\n"
                            "N30 T3 M06\n"
                            "N40 S12000 M03\n"
                            "N50 G00 X10 Y-5.5 Z1550 I0 J0 K-1\n"
                            "N60 G01 X12.5 F1200 (feed)\n"
                            "N70 Y-4 I0.1 J0 K-0.9\n"
                            "N80 G04 P1.5\n"
                            "n90 g1 z1551\n"
                            "N100 G0 X0\n"
                            "N110 M05\n"
                            "M30\n"
                            "%\n";
    const auto items = readAll(writeFile(m_dir, u"path.nc"_s, text));
    QVERIFY2(items, items ? "" : qPrintable(items.error().toString()));
    const std::vector<Kind> kinds{Kind::Comment, Kind::Comment, Kind::Code, Kind::Code, Kind::Point, Kind::Comment, Kind::Point,
                                  Kind::Point,   Kind::Dwell,   Kind::Point, Kind::Point, Kind::Code};
    QCOMPARE(items->size(), kinds.size());
    for (std::size_t i = 0; i < kinds.size(); ++i)
        QCOMPARE((*items)[i].kind, kinds[i]);
    const auto& it = *items;
    QCOMPARE(it[0].text, std::string("five-axis finishing"));
    QCOMPARE(it[1].text, std::string("from the CAM"));
    QCOMPARE(it[2].text, std::string("T3 M06"));
    QCOMPARE(it[2].line, 5);
    QCOMPARE(it[3].text, std::string("S12000 M03"));
    // Rapid with the full position and vector; then modal words keep their values.
    QVERIFY(it[4].rapid && near(it[4].position, {10, -5.5, 1550}) && near(it[4].toolVector, {0, 0, -1}));
    QCOMPARE(it[4].line, 7);
    QVERIFY(!it[6].rapid && near(it[6].position, {12.5, -5.5, 1550}));
    QCOMPARE(it[6].feedMmPerMin, 1200.0);
    QVERIFY(near(it[7].position, {12.5, -4, 1550}) && near(it[7].toolVector, {0.1, 0, -0.9}));
    QCOMPARE(it[7].feedMmPerMin, 1200.0);
    QCOMPARE(it[8].dwellSeconds, 1.5);
    QVERIFY(!it[9].rapid && near(it[9].position, {12.5, -4, 1551})); // lower case words
    QVERIFY(it[10].rapid && near(it[10].position, {0, -4, 1551}));
    QCOMPARE(it[11].text, std::string("M05"));
}

void TestToolPathFile::aptIsRead()
{
    const QByteArray text = "PARTNO/CONE\n"
                            "$$ finishing pass\n"
                            "MULTAX\n"
                            "RAPID\n"
                            "GOTO/10.0,0.0,1550.0,0.0,0.0,-1.0\n"
                            "FEDRAT/MMPM,800\n"
                            "GOTO/ 12.5 , 1.0 , 1550.5 , 0.1 , 0.0 , -0.99 \n"
                            "GOTO/13.0,1.0,1550.5\n"
                            "FINI\n";
    const auto items = readAll(writeFile(m_dir, u"path.apt"_s, text));
    QVERIFY2(items, items ? "" : qPrintable(items.error().toString()));
    const auto& it = *items;
    QCOMPARE(it.size(), std::size_t(7));
    QCOMPARE(it[0].kind, Kind::Comment);
    QCOMPARE(it[0].text, std::string("PARTNO/CONE"));
    QCOMPARE(it[1].text, std::string("finishing pass"));
    QCOMPARE(it[2].text, std::string("MULTAX"));
    QVERIFY(it[3].kind == Kind::Point && it[3].rapid && near(it[3].position, {10, 0, 1550}));
    QVERIFY(it[4].kind == Kind::Point && !it[4].rapid && near(it[4].toolVector, {0.1, 0, -0.99}));
    QCOMPARE(it[4].feedMmPerMin, 800.0);
    QVERIFY(near(it[5].toolVector, {0.1, 0, -0.99}) && near(it[5].position, {13, 1, 1550.5})); // keeps the vector
    QCOMPARE(it[6].text, std::string("FINI"));
}

void TestToolPathFile::csvIsRead()
{
    const auto withFeed = readAll(writeFile(m_dir, u"feed.csv"_s,
                                            "# hybridcal tool path\n# note: from CAM\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n"
                                            "1,2,1550,0,0,-1,1000\n 1.5 ,2,1550,0.1,0,-1,1500\n"));
    QVERIFY(withFeed);
    QCOMPARE(withFeed->size(), std::size_t(2));
    QCOMPARE((*withFeed)[1].feedMmPerMin, 1500.0);
    QCOMPARE((*withFeed)[1].line, 5);
    QVERIFY(near((*withFeed)[1].position, {1.5, 2, 1550}));
    const auto without = readAll(writeFile(m_dir, u"nofeed.csv"_s, "# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k\n1,2,1550,0,0,-1\n"));
    QVERIFY(without);
    QCOMPARE((*without)[0].feedMmPerMin, 0.0); // none given: the compensation's default applies
}

void TestToolPathFile::formatIsDetected()
{
    QCOMPARE(*storage::detectToolPathFormat(writeFile(m_dir, u"a.txt"_s, "# hybridcal tool path\n")), storage::ToolPathFormat::Csv);
    QCOMPARE(*storage::detectToolPathFormat(writeFile(m_dir, u"a.cls"_s, "GOTO/1,2,3\n")), storage::ToolPathFormat::Apt);
    QCOMPARE(*storage::detectToolPathFormat(writeFile(m_dir, u"b.csv"_s, "x_mm\n")), storage::ToolPathFormat::Csv);
    QCOMPARE(*storage::detectToolPathFormat(writeFile(m_dir, u"a.nc"_s, "G01 X1\n")), storage::ToolPathFormat::GCode);
}

void TestToolPathFile::refusalsNameLineAndColumn_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("reason");
    const QByteArray start = "G90 G21\nG01 X0 Y0 Z1550 I0 J0 K-1 F500\n";
    // G-code subset
    QTest::newRow("G91 incremental") << u"a.nc"_s << start + "G91 G01 X1\n" << 3 << 1 << u"G91"_s;
    QTest::newRow("G20 inches") << u"a.nc"_s << QByteArray("N1 G20\n") << 1 << 4 << u"G20"_s;
    QTest::newRow("G02 arc") << u"a.nc"_s << start + "G02 X1 Y1 R5\n" << 3 << 1 << u"G02 is not part"_s;
    QTest::newRow("G03 arc") << u"a.nc"_s << start + "N5 G3 X1\n" << 3 << 4 << u"G3 is not part"_s;
    QTest::newRow("G81 cycle") << u"a.nc"_s << start + "G81 X0 Y0 Z1540 R2\n" << 3 << 1 << u"G81"_s;
    QTest::newRow("G93 inverse time") << u"a.nc"_s << QByteArray("G90 G93\n") << 1 << 5 << u"G93"_s;
    QTest::newRow("G95 feed per rev") << u"a.nc"_s << QByteArray("G95\n") << 1 << 1 << u"G95"_s;
    QTest::newRow("G41 cutter comp") << u"a.nc"_s << start + "G41 D1\n" << 3 << 1 << u"G41"_s;
    QTest::newRow("zero tool vector") << u"a.nc"_s << QByteArray("G01 X0 Y0 Z1550 I0 J0 K0 F500\n") << 1 << 17 << u"zero"_s;
    QTest::newRow("zero tool vector later") << u"a.nc"_s << start + "X1 K0\n" << 3 << 4 << u"zero"_s;
    QTest::newRow("missing first position") << u"a.nc"_s << QByteArray("G01 X0 Y0 I0 J0 K-1 F500\n") << 1 << 1 << u"Z is missing"_s;
    QTest::newRow("missing first vector") << u"a.nc"_s << QByteArray("G00 X0 Y0 Z1550\n") << 1 << 1 << u"I is missing"_s;
    QTest::newRow("malformed number") << u"a.nc"_s << start + "G01 X1..5\n" << 3 << 5 << u"not a number"_s;
    QTest::newRow("exponent") << u"a.nc"_s << start + "G01 X1e3\n" << 3 << 7 << u"word E"_s;
    QTest::newRow("unknown address") << u"a.nc"_s << start + "G01 X1 A30\n" << 3 << 8 << u"word A"_s;
    QTest::newRow("G01 before any feed") << u"a.nc"_s << QByteArray("G01 X0 Y0 Z1550 I0 J0 K-1\n") << 1 << 1 << u"feed"_s;
    QTest::newRow("zero feed") << u"a.nc"_s << start + "G01 X1 F0\n" << 3 << 8 << u"positive"_s;
    QTest::newRow("axis words before a motion") << u"a.nc"_s << QByteArray("X0 Y0 Z1550 I0 J0 K-1\n") << 1 << 1 << u"G00 or G01"_s;
    QTest::newRow("after M30") << u"a.nc"_s << start + "M30\nG01 X1\n" << 4 << 1 << u"nothing may follow"_s;
    QTest::newRow("open comment") << u"a.nc"_s << start + "G01 X1 (unclosed\n" << 3 << 8 << u"not closed"_s;
    QTest::newRow("G04 with motion") << u"a.nc"_s << start + "G04 P1 X3\n" << 3 << 1 << u"own"_s;
    QTest::newRow("two motion words") << u"a.nc"_s << start + "G00 G01 X3\n" << 3 << 5 << u"two motion"_s;
    // CSV
    const QByteArray csv = "# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k\n";
    QTest::newRow("csv first line") << u"a.csv"_s << QByteArray("# tool path\nx_mm,y_mm,z_mm,i,j,k\n") << 1 << 1 << u"first line"_s;
    QTest::newRow("csv unknown column") << u"a.csv"_s << QByteArray("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,kk\n") << 2 << 20 << u"'k'"_s;
    QTest::newRow("csv missing column") << u"a.csv"_s << QByteArray("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j\n") << 2 << 1 << u"header"_s;
    QTest::newRow("csv non-number") << u"a.csv"_s << csv + "1,2,abc,0,0,-1\n" << 3 << 5 << u"z_mm"_s;
    QTest::newRow("csv NaN") << u"a.csv"_s << csv + "1,2,3,nan,0,-1\n" << 3 << 7 << u"finite"_s;
    QTest::newRow("csv infinity") << u"a.csv"_s << csv + "1,2,3,0,inf,-1\n" << 3 << 9 << u"finite"_s;
    QTest::newRow("csv zero vector") << u"a.csv"_s << csv + "1,2,3,0,0,0\n" << 3 << 7 << u"zero"_s;
    QTest::newRow("csv cell count") << u"a.csv"_s << csv + "1,2,3,0,0,-1,5\n" << 3 << 1 << u"7 cells"_s;
    QTest::newRow("csv negative feed") << u"a.csv"_s << QByteArray("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n1,2,3,0,0,-1,-5\n")
                                       << 3 << 14 << u"positive"_s;
    // APT
    QTest::newRow("apt bad number") << u"a.apt"_s << QByteArray("FEDRAT/500\nGOTO/1,2,x3,0,0,-1\n") << 2 << 10 << u"x3"_s;
    QTest::newRow("apt zero vector") << u"a.apt"_s << QByteArray("FEDRAT/500\nGOTO/1,2,3,0,0,0\n") << 2 << 12 << u"zero"_s;
    QTest::newRow("apt first GOTO without vector") << u"a.apt"_s << QByteArray("FEDRAT/500\nGOTO/1,2,3\n") << 2 << 6 << u"tool vector"_s;
    QTest::newRow("apt GOTO before FEDRAT") << u"a.apt"_s << QByteArray("GOTO/1,2,3,0,0,-1\n") << 1 << 1 << u"FEDRAT"_s;
    QTest::newRow("apt inches per minute") << u"a.apt"_s << QByteArray("FEDRAT/IPM,20\n") << 1 << 8 << u"IPM"_s;
    QTest::newRow("apt four values") << u"a.apt"_s << QByteArray("FEDRAT/500\nGOTO/1,2,3,4\n") << 2 << 6 << u"4 values"_s;
}

void TestToolPathFile::refusalsNameLineAndColumn()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, text);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, reason);
    const QString path = writeFile(m_dir, name, text);
    const auto items = readAll(path);
    QVERIFY(!items);
    QVERIFY2(items.error().line == line && items.error().column == column, qPrintable(items.error().toString()));
    QVERIFY2(items.error().message.contains(reason), qPrintable(items.error().toString()));
    QVERIFY(items.error().toString().startsWith(path + u':' + QString::number(line) + u':' + QString::number(column)));
}

QTEST_GUILESS_MAIN(TestToolPathFile)
#include "tst_toolpathfile.moc"
