// The diagnostics table of the circular-test viewer and its PDF (issue 11).

#include "solver/CircularTest.h"
#include "ui/CircularReportViewer.h"
#include "ui/DiagnosticsModel.h"
#include "ui/PolarDeviationPlot.h"

#include <QCheckBox>
#include <QComboBox>

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QScrollBar>
#include <QTableView>

#include <qcustomplot.h>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

storage::CircularTestRecord simulatedTest(const QString& label, solver::ServoMode mode)
{
    const model::Machine truth{model::MachineGeometry{}, solver::paperErrors(1)};
    solver::CircleOptions o;
    o.mode = mode;
    o.feedMmPerMin = 1000;
    o.axisErrors.backlash << 3, -2, 4, 0, 0;
    o.axisErrors.lagMs << 0.5, 1.0, -0.5, 0, 0;
    o.noiseUm = 0.5;
    const auto sim = solver::simulateCircle(truth, nullptr, o);
    if (!sim)
        qFatal("%s", sim.error().message.c_str());
    storage::CircularTestRecord r;
    r.label = label;
    r.mode = mode == solver::ServoMode::Actuators ? u"actuators"_s : u"central-leg"_s;
    r.trace = sim->trace;
    return r;
}

int rowOf(const ui::DiagnosticsModel& model, const QString& name)
{
    for (int r = 0; r < model.rowCount(); ++r)
        if (model.rowName(r) == name)
            return r;
    return -1;
}

} // namespace

class TestDiagnosticsModel final : public QObject {
    Q_OBJECT
private slots:
    void tableOfTheViewer()
    {
        ui::CircularReportViewer viewer;
        QAbstractItemModelTester tester(viewer.diagnosticsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QVERIFY(viewer.setTests({simulatedTest(u"before"_s, solver::ServoMode::Actuators),
                                 simulatedTest(u"central"_s, solver::ServoMode::CentralLeg)}));
        const ui::DiagnosticsModel& m = *viewer.diagnosticsModel();
        QCOMPARE(m.columnCount(), 2);
        QCOMPARE(m.headerData(1, Qt::Horizontal).toString(), u"central"_s);
        // The rows are named by the axes of both modes.
        const int backlash1 = rowOf(m, u"Backlash of d1 / θ1"_s);
        QVERIFY(backlash1 >= 0);
        const QString cell = m.cellText(backlash1, 0);
        QVERIFY2(cell.contains(u"±"_s) && cell.endsWith(u"µm"_s), qPrintable(cell));
        QVERIFY2(std::abs(QLocale().toDouble(cell.section(u' ', 0, 0)) - 3.0) < 0.3, qPrintable(cell));
        QVERIFY2(m.cellText(backlash1, 1).endsWith(u"″"_s), qPrintable(m.cellText(backlash1, 1)));
        // The wrist cannot be seen on this circle: a dash, and the tooltip says why.
        const int wrist = rowOf(m, u"Backlash of θ4"_s);
        QVERIFY(wrist >= 0);
        QCOMPARE(m.cellText(wrist, 0), u"—"_s);
        const QString why = m.data(m.index(wrist, 0), Qt::ToolTipRole).toString();
        QVERIFY2(why.startsWith(u"no reversal"_s), qPrintable(why));
        // Cyclic errors only for d1..d3 of the actuator-mode test.
        const int cyclic = rowOf(m, u"Cyclic error of d1 / θ1"_s);
        QVERIFY(cyclic >= 0);
        QVERIFY(m.cellText(cyclic, 0).contains(u"±"_s));
        QCOMPARE(m.cellText(cyclic, 1), u"—"_s); // θ1 of the central-leg test has none, and the tooltip says so
        const QString noCyclic = m.data(m.index(cyclic, 1), Qt::ToolTipRole).toString();
        QVERIFY2(noCyclic.startsWith(u"no cyclic error term"_s), qPrintable(noCyclic));
        QVERIFY2(m.missingNotes().join(u'\n').contains(u"Cyclic error of d1 / θ1 (central); "_s) && m.missingNotes().join(u'\n').contains(u"Cyclic error of θ5: no cyclic error term"_s), qPrintable(m.missingNotes().join(u'\n')));
        // The viewer's table is compact: the unit in the row name where the tests share it.
        const int square = ui::DiagnosticsModel::Squareness;
        QCOMPARE(m.headerData(square, Qt::Vertical).toString(), u"Squareness (µm/m)"_s);
        QCOMPARE(m.headerData(square, Qt::Vertical, Qt::ToolTipRole).toString(), u"Squareness"_s);
        QVERIFY2(!m.data(m.index(square, 0)).toString().contains(u"µm"_s) && m.data(m.index(square, 0)).toString().contains(u"±"_s),
                 qPrintable(m.data(m.index(square, 0)).toString()));
        QCOMPARE(m.headerData(backlash1, Qt::Vertical).toString(), u"Backlash d1 / θ1"_s); // µm and ″: the unit stays in the cells
        QCOMPARE(m.headerData(ui::DiagnosticsModel::CentreOffsetX, Qt::Vertical).toString(), u"Centre offset 1"_s); // µm: said by the caption
        QVERIFY(!m.data(m.index(ui::DiagnosticsModel::CentreOffsetX, 0)).toString().contains(u"µm"_s));
        QVERIFY(m.data(m.index(backlash1, 1)).toString().endsWith(u"″"_s));
        const int lag2 = rowOf(m, u"Servo lag of d2 / θ2 (relative)"_s);
        QVERIFY(lag2 >= 0);
        QVERIFY2(std::abs(QLocale().toDouble(m.cellText(lag2, 0).section(u' ', 0, 0)) - 0.5) < 0.15, qPrintable(m.cellText(lag2, 0)));
        QVERIFY(m.cellText(ui::DiagnosticsModel::ServoMismatch, 0).endsWith(u"ms"_s));

        QTemporaryDir dir;
        const QString pdf = dir.filePath(u"report.pdf"_s);
        const auto written = viewer.exportPdf(pdf);
        QVERIFY2(written, qPrintable(written ? QString() : written.error()));
        QVERIFY(QFile(pdf).size() > 1000);
    }

    /// At 1024×700 the viewer gets about 666 px beside the records list: a before and an after
    /// diagnostic fit beside the plot without scrolling sideways, and the plot's caption is not
    /// clipped (broken into lines that fit).
    void fitsBesideThePlotAt1024()
    {
        ui::CircularReportViewer viewer;
        viewer.resize(666, 560);
        viewer.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewer));
        QVERIFY(viewer.setTests({simulatedTest(u"before"_s, solver::ServoMode::Actuators), simulatedTest(u"after"_s, solver::ServoMode::Actuators)}));
        QApplication::processEvents();
        QTableView* table = viewer.diagnosticsTable();
        QVERIFY(table->isVisible());
        QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
        // No value is cut: each column is at least as wide as its widest cell.
        for (int c = 0; c < 2; ++c)
            for (int r = 0; r < table->model()->rowCount(); ++r) {
                const QString text = table->model()->data(table->model()->index(r, c)).toString();
                QVERIFY2(table->fontMetrics().horizontalAdvance(text) <= table->columnWidth(c), qPrintable(text));
            }
        auto* plot = viewer.findChild<ui::PolarDeviationPlot*>();
        QVERIFY(plot);
        auto* custom = plot->findChild<QCustomPlot*>();
        QVERIFY(custom);
        QCPTextElement* caption = nullptr;
        for (int i = 0; i < custom->plotLayout()->elementCount(); ++i)
            if (auto* t = qobject_cast<QCPTextElement*>(custom->plotLayout()->elementAt(i)); t && t->text().contains(u"µm/div"_s))
                caption = t;
        QVERIFY(caption);
        const QFontMetrics fm(caption->font());
        for (const QString& line : caption->text().split(u'\n'))
            QVERIFY2(fm.horizontalAdvance(line) <= custom->width() - 4, qPrintable(line));
        QVERIFY(plot->scaleText().contains(u"(centre and radius removed), R 150.0 mm nominal"_s)); // as written, unbroken
        QCOMPARE(table->model()->headerData(ui::DiagnosticsModel::Squareness, Qt::Vertical).toString(), u"Squareness (µm/m)"_s); // compact

        // Wide (1920 px): the full row names, the units in the cells.
        viewer.resize(1500, 900);
        QApplication::processEvents();
        QCOMPARE(table->model()->headerData(ui::DiagnosticsModel::Squareness, Qt::Vertical).toString(), u"Squareness"_s);
        QVERIFY(table->model()->data(table->model()->index(ui::DiagnosticsModel::Squareness, 0)).toString().endsWith(u"µm/m"_s));
        QCOMPARE(table->horizontalScrollBar()->maximum(), 0);
    }

    void overlaysOnThePolarPlot()
    {
        ui::CircularReportViewer viewer;
        QVERIFY(viewer.setTests({simulatedTest(u"before"_s, solver::ServoMode::Actuators)}));
        QCOMPARE(viewer.plot()->curveCount(), 2);
        QComboBox* overlay = viewer.overlayChoice();
        QVERIFY(overlay->findData(u"backlash of d2"_s) >= 0);
        QVERIFY(overlay->findData(u"all axis effects"_s) >= 0);
        QVERIFY(overlay->findData(u"backlash of theta4"_s) < 0); // not fitted on this circle
        viewer.centreToggle()->setChecked(false);
        const QList<double> original = viewer.plot()->curveValues(0);

        overlay->setCurrentIndex(overlay->findData(u"backlash of d2"_s));
        QCOMPARE(viewer.plot()->curveCount(), 4);
        QVERIFY2(viewer.plot()->curveNames().join(u'|').contains(u"before, backlash of d2"_s), qPrintable(viewer.plot()->curveNames().join(u'|')));
        // The signature of a 2 µm backlash: a step of about ±1 µm times d2's sensitivity.
        double peak = 0;
        for (double v : viewer.plot()->curveValues(2))
            peak = std::max(peak, std::abs(v));
        QVERIFY2(peak > 0.3 && peak < 3.0, qPrintable(QString::number(peak)));

        // The test with the axis effects removed: the hysteresis between the directions is gone.
        overlay->setCurrentIndex(overlay->findData(u"removed"_s));
        QCOMPARE(viewer.plot()->curveCount(), 4);
        const QList<double> fixedCcw = viewer.plot()->curveValues(2), fixedCw = viewer.plot()->curveValues(3);
        QVERIFY(!fixedCcw.isEmpty() && fixedCcw.size() == fixedCw.size());
        // Both directions on the same grid angles: what is left between them is noise.
        double gap = 0;
        for (qsizetype k = 0; k < fixedCcw.size(); ++k)
            gap = std::max(gap, std::abs(fixedCcw[k] - fixedCw[k]));
        const double hysteresis = viewer.figuresModel()->entries().front().analysis.hysteresis_um;
        QVERIFY2(hysteresis > 4.0 && gap < 0.4 * hysteresis, qPrintable(u"H %1, gap %2"_s.arg(hysteresis).arg(gap)));
        QVERIFY(!original.isEmpty());
        overlay->setCurrentIndex(0);
        QCOMPARE(viewer.plot()->curveCount(), 2);
    }

    void traceThatCannotBeDiagnosed()
    {
        // One direction: the ISO figures remain, the diagnostics say why they are missing.
        storage::CircularTestRecord r = simulatedTest(u"ccw"_s, solver::ServoMode::Actuators);
        std::erase_if(r.trace.samples, [](const auto& s) { return s.direction == model::Direction::Cw; });
        const auto entry = ui::makeReportEntry(r);
        QVERIFY(entry);
        QVERIFY(!entry->diagnostics);
        QVERIFY(entry->diagnosticsError.contains(u"both directions"_s));
        ui::DiagnosticsModel m;
        m.setEntries({*entry});
        QCOMPARE(m.cellText(0, 0), u"not diagnosed"_s);
        QVERIFY(m.data(m.index(0, 0), Qt::ToolTipRole).toString().contains(u"both directions"_s));
    }
};

QTEST_MAIN(TestDiagnosticsModel)
#include "tst_diagnosticsmodel.moc"
