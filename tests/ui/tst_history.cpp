// The machine history page (issue 12): the timeline in date order, trend series that hold the
// stored figures, the profile's tolerance lines (none when no limit is set), the diagnostic
// trends; the list pages' machine and date filters; the comparison dialog's table.

#include "solver/CalibrationComparison.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "ui/RecordBrowser.h"
#include "ui/RecordFilter.h"
#include "ui/history/ComparisonDialog.h"
#include "ui/history/HistoryPage.h"
#include "ui/records/SessionsPage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QLabel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableWidget>
#include <QApplication>
#include <QTest>

#include <qcustomplot.h>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

const QDateTime kStart(QDate(2026, 3, 2), QTime(9, 0), Qt::UTC);

storage::CircularTestRecord test(qint64 id, int day, double g, double gb, double h, std::optional<qint64> calibration)
{
    storage::CircularTestRecord t;
    t.id = id;
    t.profileId = 1;
    t.created = kStart.addDays(day);
    t.calibrationId = calibration;
    t.label = calibration ? u"after"_s : u"before"_s;
    t.figures.G_um = g;
    t.figures.G_bidirectional_um = gb;
    t.figures.hysteresis_um = h;
    return t;
}

core::TestTrend trend(double backlashD1)
{
    core::TestTrend t;
    const char* names[] = {"d1", "d2", "d3", "theta4", "theta5"};
    for (std::size_t a = 0; a < 5; ++a)
        t.axisNames[a] = QString::fromLatin1(names[a]);
    t.backlash[0] = backlashD1;
    t.lagMs[1] = 0.4;
    return t;
}

/// A history whose records are stored out of date order.
core::MachineHistory history()
{
    core::MachineHistory h;
    h.profile.id = 1;
    h.profile.name = u"Cell 4"_s;
    storage::SessionSummary s1, s2;
    s1.id = 1;
    s1.created = kStart.addDays(1);
    s1.measurements = 32;
    s2.id = 2;
    s2.created = kStart.addDays(10);
    s2.measurements = 40;
    h.sessions = {s2, s1};
    storage::CalibrationRecord c;
    c.id = 5;
    c.sessionId = 1;
    c.created = kStart.addDays(2);
    h.calibrations = {c};
    h.tests = {test(7, 3, 4.0, 4.5, 0.8, 5), test(3, 0, 12.0, 13.5, 1.6, std::nullopt), test(9, 11, 11.0, 12.0, 1.4, std::nullopt)};
    h.trends = {trend(0.5), trend(3.0), trend(2.8)};
    return h;
}

QList<QPointF> points(std::initializer_list<std::pair<int, double>> dayValue)
{
    QList<QPointF> list;
    for (const auto& [day, value] : dayValue)
        list.append({double(kStart.addDays(day).toSecsSinceEpoch()), value});
    return list;
}

} // namespace

class TestHistory final : public QObject {
    Q_OBJECT
private slots:
    void timelineInDateOrder();
    void trendsHoldTheStoredFigures();
    void toleranceLines();
    void diagnosticTrends();
    void machineAndDateFilters();
    void comparisonTable();
    void marksAndLegendsAreWhole();
};

void TestHistory::marksAndLegendsAreWhole()
{
    // An H of 0.00 and a backlash of 0 sit on the plots' zero: their marks (7 px) must be whole,
    // above the axis, and no legend may lie over the plotted area.
    auto h = history();
    h.tests[0].figures.hysteresis_um = 0.0;
    h.trends[0].backlash[0] = 0.0;
    ui::HistoryPage page;
    page.resize(1000, 560);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setHistory(h);
    page.setFigure(ui::HistoryPage::Figure::Backlash);
    QApplication::processEvents();
    QVERIFY(page.series(u"H after"_s).contains(points({{3, 0.0}}).first()));
    for (QCustomPlot* plot : {page.figuresPlot(), page.diagnosticsPlot()}) {
        plot->replot();
        const QRect area = plot->axisRect()->rect();
        const double zero = plot->yAxis->coordToPixel(0);
        QVERIFY2(zero <= area.bottom() - 4, qPrintable(plot->objectName()));
        QVERIFY(plot->legend->visible());
        QVERIFY2(!plot->legend->outerRect().intersects(area), qPrintable(plot->objectName()));
        QVERIFY(plot->legend->outerRect().top() >= area.bottom()); // under the plot
        if (plot == page.figuresPlot()) { // coinciding G and G(b) marks: G's is the larger, under G(b)'s
            auto graphNamed = [plot](const QString& name) -> QCPGraph* {
                for (int i = 0; i < plot->graphCount(); ++i)
                    if (plot->graph(i)->name() == name)
                        return plot->graph(i);
                return nullptr;
            };
            QCPGraph* g = graphNamed(u"G before"_s);
            QCPGraph* gb = graphNamed(u"G(b) before"_s);
            QCPGraph* hh = graphNamed(u"H before"_s);
            QVERIFY(g && gb && hh);
            QVERIFY(g->scatterStyle().size() > gb->scatterStyle().size() && gb->scatterStyle().size() > hh->scatterStyle().size());
            QVERIFY(hh->scatterStyle().size() >= 5);
            int gIndex = -1, gbIndex = -1;
            for (int i = 0; i < plot->graphCount(); ++i) {
                if (plot->graph(i) == g)
                    gIndex = i;
                if (plot->graph(i) == gb)
                    gbIndex = i;
            }
            QVERIFY(gIndex >= 0 && gIndex < gbIndex); // the larger drawn first, the smaller over it
        }
        for (int i = 0; i < plot->legend->itemCount(); ++i) { // every name whole, none cut at the edge
            QCPAbstractLegendItem* item = plot->legend->item(i);
            if (!item)
                continue; // an empty cell of the grid
            QVERIFY2(item->outerRect().right() <= plot->width() && item->outerRect().width() >= item->minimumOuterSizeHint().width(),
                     qPrintable(plot->objectName() + u": "_s + QString::number(i)));
        }
    }
}

void TestHistory::timelineInDateOrder()
{
    ui::HistoryPage page;
    page.setHistory(history());
    const auto& entries = page.model()->records();
    QCOMPARE(entries.size(), 6);
    for (qsizetype i = 1; i < entries.size(); ++i)
        QVERIFY(entries[i - 1].created <= entries[i].created);
    using K = ui::HistoryEntry::Kind;
    QCOMPARE(entries[0].kind, K::CircularTest); // day 0: the test before
    QCOMPARE(entries[0].id, 3);
    QCOMPARE(entries[1].kind, K::Session);
    QCOMPARE(entries[2].kind, K::Calibration);
    QCOMPARE(entries[3].id, 7);                 // day 3: the test after calibration 5
    QVERIFY(entries[3].summary.contains(u"after compensation"_s));
    QVERIFY(entries[3].summary.contains(u"calibration 5"_s));
    QCOMPARE(entries[5].id, 9);
    QVERIFY(page.findChild<QLabel*>(u"historyCaption"_s)->text().contains(u"circular tests: 3"_s));
    page.setHistory({});
    QCOMPARE(page.model()->rowCount(), 0);
}

void TestHistory::trendsHoldTheStoredFigures()
{
    ui::HistoryPage page;
    page.setHistory(history());
    // Before and after are separate series, each in date order, holding the stored figures.
    QCOMPARE(page.series(u"G before"_s), points({{0, 12.0}, {11, 11.0}}));
    QCOMPARE(page.series(u"G after"_s), points({{3, 4.0}}));
    QCOMPARE(page.series(u"G(b) before"_s), points({{0, 13.5}, {11, 12.0}}));
    QCOMPARE(page.series(u"H before"_s), points({{0, 1.6}, {11, 1.4}}));
    QCOMPARE(page.series(u"H after"_s), points({{3, 0.8}}));
}

void TestHistory::toleranceLines()
{
    ui::HistoryPage page;
    page.setHistory(history());
    QVERIFY(page.toleranceLines().isEmpty()); // no limit set: no line
    for (const QString& name : page.seriesNames())
        QVERIFY2(!name.contains(u"limit"_s), qPrintable(name));

    auto h = history();
    h.profile.tolerances.G_um = 8.0;
    h.profile.tolerances.H_um = 1.0;
    h.profile.tolerances.backlash[0] = 2.0;
    page.setHistory(h);
    const auto lines = page.toleranceLines();
    QVERIFY(lines.contains(qMakePair(u"ISO G limit"_s, 8.0)));
    QVERIFY(lines.contains(qMakePair(u"ISO H limit"_s, 1.0)));
    QVERIFY(lines.contains(qMakePair(u"backlash d1 limit"_s, 2.0)));
    QCOMPARE(lines.size(), 3); // G(b) and the other axes have no limit
    const auto g = page.series(u"G limit"_s);
    QCOMPARE(g.size(), 2);
    QCOMPARE(g[0].y(), 8.0);
    QVERIFY(g[0].x() < points({{0, 0}})[0].x() && g[1].x() > points({{11, 0}})[0].x()); // across every test
}

void TestHistory::diagnosticTrends()
{
    ui::HistoryPage page;
    page.setHistory(history());
    page.setFigure(ui::HistoryPage::Figure::Backlash);
    QCOMPARE(page.series(u"backlash d1 before"_s), points({{0, 3.0}, {11, 2.8}}));
    QCOMPARE(page.series(u"backlash d1 after"_s), points({{3, 0.5}}));
    QVERIFY(page.series(u"backlash d2 before"_s).isEmpty()); // null figures are not plotted
    page.setFigure(ui::HistoryPage::Figure::Lag);
    QCOMPARE(page.series(u"lag d2 before"_s), points({{0, 0.4}, {11, 0.4}}));
    QVERIFY(page.series(u"backlash d1 before"_s).isEmpty());

    // The figures of a real trace, as the history job computes them: a test's own diagnosis.
    const model::MachineGeometry g;
    solver::CircleOptions circle;
    circle.feedMmPerMin = 1000;
    solver::AxisErrorModel axis;
    axis.backlash[1] = 4.0;
    circle.axisErrors = axis;
    const auto simulated = solver::simulateCircle(model::Machine{g, {}}, nullptr, circle);
    QVERIFY2(simulated, simulated ? "" : simulated.error().message.c_str());
    storage::CircularTestRecord record;
    record.mode = u"actuators"_s;
    record.trace = simulated->trace;
    const core::TestTrend t = core::trendOf(record, g);
    QVERIFY2(t.reason.isEmpty(), qPrintable(t.reason));
    QCOMPARE(t.axisNames[1], u"d2"_s);
    QVERIFY(t.backlash[1]);
    QVERIFY2(std::abs(*t.backlash[1] - 4.0) < 0.5, qPrintable(QString::number(*t.backlash[1])));
}

void TestHistory::machineAndDateFilters()
{
    ui::SessionsPage page;
    QList<storage::SessionSummary> sessions;
    for (int i = 0; i < 4; ++i) {
        storage::SessionSummary s;
        s.id = i + 1;
        s.profileName = i % 2 ? u"Cell 4"_s : u"Cell 7"_s;
        s.created = kStart.addDays(10 * i);
        s.operatorName = i == 3 ? u"Jo"_s : u"Kim"_s;
        sessions << s;
    }
    page.model()->setRecords(sessions);
    ui::RecordBrowser* b = page.browser();
    QCOMPARE(b->machineFilter()->count(), 3); // all machines, Cell 4, Cell 7
    QCOMPARE(b->machineFilter()->itemText(1), u"Cell 4"_s);
    b->machineFilter()->setCurrentIndex(1);
    QCOMPARE(b->proxy()->rowCount(), 2);
    b->dateFilter()->setChecked(true);
    b->fromDate()->setDate(kStart.addDays(15).toLocalTime().date());
    b->toDate()->setDate(kStart.addDays(40).toLocalTime().date());
    QCOMPARE(b->proxy()->rowCount(), 1); // Cell 4 on day 30 (day 10 is before the range)
    QCOMPARE(b->proxy()->index(0, 0).data().toString(), u"4"_s);
    b->filterEdit()->setText(u"kim"_s);
    QCOMPARE(b->proxy()->rowCount(), 0); // session 4 is Jo's
    b->filterEdit()->clear();
    b->dateFilter()->setChecked(false);
    b->machineFilter()->setCurrentIndex(0);
    QCOMPARE(b->proxy()->rowCount(), 4);
    QVERIFY(b->countLabel()->text().endsWith(u"4"_s));
}

void TestHistory::comparisonTable()
{
    const model::MachineGeometry g;
    const auto plan = solver::planMeasurements(g, {});
    QVERIFY(plan);
    solver::ComparedCalibration a, b;
    for (auto [c, seed] : {std::pair{&a, 3}, {&b, 4}}) {
        solver::SimulationOptions sim;
        sim.seed = std::uint64_t(seed);
        auto session = solver::simulateSession(model::Machine{g, solver::paperErrors(7)}, Eigen::Vector3d(0, 0, 1500), plan->poses, sim);
        QVERIFY(session);
        c->session = *session;
        c->estimate = solver::calibrate(g, *session).estimate;
    }
    const auto r = solver::compareCalibrations(g, a, b);
    QVERIFY(r);
    ui::ComparisonDialog dialog(QString(), 1, 2);
    core::StoredComparison stored{1, 2, u"Cell 4"_s, u"Cell 4"_s, *r};
    dialog.setComparison(stored);
    QCOMPARE(dialog.table()->rowCount(), 6);
    QCOMPARE(dialog.table()->item(0, 0)->text(), u"actuator d1"_s);
    QCOMPARE(dialog.table()->item(5, 0)->text(), u"tool tip z (aligned)"_s);
    QCOMPARE(dialog.table()->item(5, 5)->text(), r->tip[2].exceeds ? u"yes"_s : u"no"_s);
    QVERIFY(dialog.table()->item(0, 1)->text().endsWith(u"µm"_s));
    QVERIFY(dialog.verdict()->text().contains(r->exceeds ? u"differ"_s : u"agree"_s));
    QVERIFY(dialog.verdict()->text().contains(u"recomputed"_s));
}

QTEST_MAIN(TestHistory)
#include "tst_history.moc"
