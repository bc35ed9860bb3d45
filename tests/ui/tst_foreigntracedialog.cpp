// The import dialog for other instruments' files: the preview follows the mapping fields, shows
// each row's parsed angle and deviation or its error with line:column, OK only when usable; the
// mapping is remembered per machine profile.

#include "ui/ForeignTraceDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

QPushButton* okButton(ui::ForeignTraceDialog& d) { return d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok); }
QString cell(const QTableWidget* t, int row, int column) { return t->item(row, column) ? t->item(row, column)->text() : QString(); }

} // namespace

class TestForeignTraceDialog final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(u"HybridCalTest"_s);
        QCoreApplication::setApplicationName(u"tst_foreigntracedialog"_s);
        QSettings().clear();
    }

    void previewFollowsTheMapping()
    {
        const QByteArray text = "Ballbar\nDeviation;Angle;Dir\n0,0015;0;1\n-0,002;90;-1\n0,5x;180;1\n";
        storage::ForeignTraceMapping m;
        m.delimiter = ';';
        m.decimalComma = true;
        m.skipLines = 2;
        m.deviationColumn = 1;
        m.angleColumn = 2;
        m.directionColumn = 3;
        m.ccwValue = u"1"_s;
        m.cwValue = u"-1"_s;
        m.unit = storage::DeviationUnit::Millimetre;
        ui::ForeignTraceDialog d(u"f.txt"_s, text, m);
        const QTableWidget* t = d.preview();
        QCOMPARE(t->rowCount(), 3);
        QCOMPARE(t->columnCount(), 1 + 3 + 3); // line, the file's 3 cells, angle / deviation / direction
        QCOMPARE(cell(t, 0, 0), u"3"_s);
        QCOMPARE(cell(t, 0, 1), u"0,0015"_s);
        QCOMPARE(cell(t, 0, 5), QLocale().toString(1.5, 'f', 4));
        QCOMPARE(cell(t, 1, 4), QLocale().toString(90.0, 'f', 4));
        QCOMPARE(cell(t, 1, 6), u"cw"_s);
        QVERIFY2(cell(t, 2, 4).contains(u"f.txt:5:1"_s), qPrintable(cell(t, 2, 4)));
        QVERIFY(d.status().contains(u"f.txt:5:1"_s));
        QVERIFY(!okButton(d)->isEnabled());

        // Fewer rows skipped: the header row is now an error on line 2.
        d.findChild<QSpinBox*>(u"skipLines"_s)->setValue(1);
        QCOMPARE(cell(d.preview(), 0, 0), u"2"_s);
        QVERIFY(d.status().contains(u"f.txt:2:"_s));
        // A decimal comma with ',' as delimiter is no mapping at all.
        d.findChild<QComboBox*>(u"delimiter"_s)->setCurrentIndex(0);
        QVERIFY(d.status().contains(u"decimal comma"_s));
        QVERIFY(!okButton(d)->isEnabled());
    }

    void okWhenEveryPreviewedRowParses()
    {
        ui::ForeignTraceDialog d(u"f.txt"_s, "0,1,ccw\n10,2,cw\n", {});
        QVERIFY2(okButton(d)->isEnabled(), qPrintable(d.status()));
        QCOMPARE(d.preview()->rowCount(), 2);
        d.findChild<QSpinBox*>(u"deviationColumn"_s)->setValue(3); // "ccw" is no number
        QVERIFY(!okButton(d)->isEnabled());
        QVERIFY2(d.status().contains(u"same column"_s), qPrintable(d.status())); // the direction column is 3 too
    }

    void secondFileForTheOtherDirection()
    {
        // Direction given by the file: a second file may hold the other direction; it must exist
        // and not be the file itself. With a direction column there is no second file.
        QTemporaryDir dir;
        const QString first = dir.filePath(u"ccw.txt"_s), other = dir.filePath(u"cw.txt"_s);
        for (const QString& path : {first, other}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("0,1\n10,2\n");
        }
        storage::ForeignTraceMapping m;
        m.angleColumn = 1;
        m.deviationColumn = 2;
        m.directionColumn = 0;
        ui::ForeignTraceDialog d(first, "0,1\n10,2\n", m);
        QVERIFY(d.secondFileEdit()->isEnabled());
        QVERIFY2(okButton(d)->isEnabled(), qPrintable(d.status()));
        QVERIFY(d.secondFile().isEmpty()); // one file is fine
        d.setSecondFile(dir.filePath(u"missing.txt"_s));
        QVERIFY(!okButton(d)->isEnabled());
        QVERIFY2(d.status().contains(u"does not exist"_s), qPrintable(d.status()));
        d.setSecondFile(first);
        QVERIFY(!okButton(d)->isEnabled());
        QVERIFY2(d.status().contains(u"the file itself"_s), qPrintable(d.status()));
        d.setSecondFile(other);
        QVERIFY2(okButton(d)->isEnabled(), qPrintable(d.status()));
        QCOMPARE(d.secondFile(), other);
        d.findChild<QSpinBox*>(u"directionColumn"_s)->setValue(3);
        QVERIFY(!d.secondFileEdit()->isEnabled());
        QVERIFY(d.secondFile().isEmpty());
    }

    void mappingIsRememberedPerProfile()
    {
        storage::ForeignTraceMapping m;
        m.delimiter = '\t';
        m.decimalComma = true;
        m.skipLines = 4;
        m.angleColumn = 0;
        m.timeColumn = 2;
        m.feed = 2000;
        m.startAngleDeg = 45;
        m.deviationColumn = 3;
        m.unit = storage::DeviationUnit::Inch;
        m.directionColumn = 0;
        m.fileDirection = model::Direction::Cw;
        m.radius = 100;
        m.plane = model::TestPlane::ZX;
        ui::saveForeignMapping(u"Mill / A"_s, m);
        const auto back = ui::loadForeignMapping(u"Mill / A"_s);
        QCOMPARE(back.delimiter, '\t');
        QVERIFY(back.decimalComma);
        QCOMPARE(back.skipLines, 4);
        QCOMPARE(back.angleColumn, 0);
        QCOMPARE(back.timeColumn, 2);
        QCOMPARE(*back.feed, 2000.0);
        QCOMPARE(back.startAngleDeg, 45.0);
        QCOMPARE(back.unit, storage::DeviationUnit::Inch);
        QCOMPARE(back.directionColumn, 0);
        QCOMPARE(back.fileDirection, model::Direction::Cw);
        QCOMPARE(back.radius, 100.0);
        QCOMPARE(back.plane, model::TestPlane::ZX);
        // Another profile has its own (here: the defaults).
        const auto other = ui::loadForeignMapping(u"Lathe"_s);
        QCOMPARE(other.delimiter, ',');
        QCOMPARE(other.deviationColumn, 2);
        // The dialog opens with what it is given and hands it back unchanged.
        ui::ForeignTraceDialog d(u"f.txt"_s, "x\n", back);
        const auto shown = d.mapping();
        QCOMPARE(shown.timeColumn, 2);
        QCOMPARE(shown.skipLines, 4);
        QCOMPARE(*shown.feed, 2000.0);
        QCOMPARE(shown.fileDirection, model::Direction::Cw);
    }
};

QTEST_MAIN(TestForeignTraceDialog)
#include "tst_foreigntracedialog.moc"
