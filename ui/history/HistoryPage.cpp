#include "ui/history/HistoryPage.h"

#include "ui/records/RecordFormat.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <functional>
#include <limits>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

/// A test after compensation: it verifies a calibration.
bool isAfter(const storage::CircularTestRecord& t)
{
    return t.calibrationId.has_value() || t.label.compare(u"after"_s, Qt::CaseInsensitive) == 0;
}

const QList<QColor>& seriesColours()
{
    static const QList<QColor> colours{QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189),
                                       QColor(255, 127, 14)};
    return colours;
}

/// As many legend columns (up to 3: before, after, limit) as fit the plot's width.
void fitLegend(QCustomPlot* plot)
{
    QCPLegend* legend = plot->legend;
    int widest = 0;
    for (int i = 0; i < legend->itemCount(); ++i) // a grid's empty cells count too
        if (const QCPAbstractLegendItem* item = legend->item(i))
            widest = std::max(widest, item->minimumOuterSizeHint().width());
    const int room = plot->width() - legend->margins().left() - legend->margins().right();
    const int spacing = legend->columnSpacing();
    const int columns = widest > 0 ? std::clamp((room + spacing) / (widest + spacing), 1, 3) : 3;
    if (legend->wrap() != columns) {
        legend->setWrap(columns);
        legend->setFillOrder(QCPLegend::foColumnsFirst, true); // rearranged for the new wrap
    }
}

QCustomPlot* makePlot(const QString& objectName)
{
    auto* plot = new QCustomPlot;
    plot->setObjectName(objectName);
    auto ticker = QSharedPointer<QCPAxisTickerDateTime>::create();
    ticker->setDateTimeFormat(u"yyyy-MM-dd\nhh:mm"_s);
    ticker->setTickCount(4);
    plot->xAxis->setTicker(ticker);
    plot->legend->setVisible(true);
    QFont small = plot->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    plot->legend->setFont(small);
    // Under the plot, one quantity a row (before, after, limit), never over the points.
    plot->axisRect()->insetLayout()->take(plot->legend);
    plot->plotLayout()->addElement(1, 0, plot->legend);
    plot->plotLayout()->setRowStretchFactor(1, 0.001);
    plot->plotLayout()->setRowSpacing(0);
    plot->legend->setFillOrder(QCPLegend::foColumnsFirst);
    plot->legend->setWrap(3);
    plot->legend->setRowSpacing(0);
    plot->legend->setColumnSpacing(6);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->legend->setMargins(QMargins(4, 0, 4, 2));
    // Laid out again at every replot, so a resize rearranges the columns too.
    QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [plot]() { fitLegend(plot); });
    plot->setMinimumSize(240, 200);
    return plot;
}

/// Add a series of (time, value) points, drawn hollow before and filled after compensation.
void addSeries(QCustomPlot* plot, const QString& name, const QVector<double>& x, const QVector<double>& y, const QColor& colour, bool after,
               double markSize = 7)
{
    if (x.isEmpty())
        return;
    QCPGraph* g = plot->addGraph();
    g->setName(name);
    g->setData(x, y, true);
    QPen pen(colour);
    pen.setWidthF(1.5);
    if (!after)
        pen.setStyle(Qt::DotLine);
    g->setPen(pen);
    g->setScatterStyle(QCPScatterStyle(after ? QCPScatterStyle::ssDisc : QCPScatterStyle::ssCircle, colour, after ? colour : Qt::white, markSize));
}

/// A tolerance line across the plotted time span (a dashed two-point graph, named in the legend).
void addLimit(QCustomPlot* plot, const QString& name, double value, double x0, double x1, const QColor& colour)
{
    QCPGraph* g = plot->addGraph();
    g->setName(name);
    g->setData(QVector<double>{x0, x1}, QVector<double>{value, value}, true);
    QPen pen(colour);
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.2);
    g->setPen(pen);
}

} // namespace

HistoryPage::HistoryPage(QWidget* parent) : QWidget(parent)
{
    using E = HistoryEntry;
    const Qt::Alignment left = Qt::AlignLeft | Qt::AlignVCenter;
    m_model = new HistoryTableModel(
        {
            {tr("When"), [](const E& e) { return formatWhen(e.created); }, [](const E& e) { return e.created; }, left},
            {tr("Record"),
             [](const E& e) {
                 switch (e.kind) {
                 case E::Kind::Session: return tr("Session %1").arg(e.id);
                 case E::Kind::Calibration: return tr("Calibration %1").arg(e.id);
                 case E::Kind::CircularTest: return tr("Circular test %1").arg(e.id);
                 }
                 return QString();
             },
             {}, left},
            {tr("Summary"), [](const E& e) { return e.summary; }, {}, left},
        },
        this);
    m_table = new QTableView;
    m_table->setObjectName(u"historyTable"_s);
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();

    m_profile = new QComboBox;
    m_profile->setObjectName(u"historyProfile"_s);
    m_profile->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_profile->setMinimumContentsLength(16);
    connect(m_profile, &QComboBox::currentIndexChanged, this, [this]() { reload(); });
    m_caption = new QLabel;
    m_caption->setObjectName(u"historyCaption"_s);
    m_caption->setWordWrap(true);
    m_figure = new QComboBox;
    m_figure->setObjectName(u"historyFigure"_s);
    m_figure->addItems({tr("Backlash per axis"), tr("Servo lag per axis"), tr("Cyclic error per actuator"), tr("Plane: squareness, servo mismatch")});
    connect(m_figure, &QComboBox::currentIndexChanged, this, [this]() { plotDiagnostics(); });

    m_figures = makePlot(u"historyFiguresPlot"_s);
    m_figures->yAxis->setLabel(tr("ISO 230-4 figure (µm)"));
    m_diagnostics = makePlot(u"historyDiagnosticsPlot"_s);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Machine:")));
    top->addWidget(m_profile);
    top->addWidget(m_caption, 1);
    auto* plots = new QWidget;
    auto* plotsLayout = new QHBoxLayout(plots);
    plotsLayout->setContentsMargins(0, 0, 0, 0);
    plotsLayout->addWidget(m_figures, 1);
    auto* diagnostics = new QVBoxLayout;
    diagnostics->addWidget(m_figure);
    diagnostics->addWidget(m_diagnostics, 1);
    plotsLayout->addLayout(diagnostics, 1);
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(m_table);
    splitter->addWidget(plots);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(splitter, 1);
    setHistory({});
}

void HistoryPage::setProfiles(const QList<QPair<qint64, QString>>& profiles)
{
    const qint64 current = currentProfileId();
    {
        const QSignalBlocker block(m_profile);
        m_profile->clear();
        for (const auto& [id, name] : profiles)
            m_profile->addItem(name, id);
        const int index = m_profile->findData(current);
        m_profile->setCurrentIndex(index >= 0 ? index : (profiles.isEmpty() ? -1 : 0));
    }
    reload();
}

qint64 HistoryPage::currentProfileId() const
{
    return m_profile->currentIndex() >= 0 ? m_profile->currentData().toLongLong() : 0;
}

void HistoryPage::selectProfile(qint64 id)
{
    if (const int index = m_profile->findData(id); index >= 0)
        m_profile->setCurrentIndex(index);
}

void HistoryPage::reload()
{
    if (m_job)
        m_job->cancel();
    const qint64 profile = currentProfileId();
    if (profile == 0 || m_location.isEmpty()) {
        setHistory({});
        return;
    }
    auto* job = core::makeHistoryJob({m_location, profile}, this);
    m_job = job;
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        if (job == m_job && job->result())
            setHistory(*job->result());
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& why) { emit statusMessage(tr("The machine's history cannot be read: %1").arg(why)); });
    connect(job, &core::JobBase::finished, job, &QObject::deleteLater);
    job->start();
}

void HistoryPage::setHistory(const core::MachineHistory& history)
{
    m_history = history;
    QList<HistoryEntry> entries;
    for (const auto& s : history.sessions)
        entries.append({HistoryEntry::Kind::Session, s.id, s.created,
                        tr("poses: %1, %2").arg(s.measurements).arg(s.source) +
                            (s.operatorName.isEmpty() ? QString() : tr(", operator %1").arg(s.operatorName))});
    for (const auto& c : history.calibrations)
        entries.append({HistoryEntry::Kind::Calibration, c.id, c.created,
                        tr("of session %1: rank %2 + %3, residuals %4 and %5 RMS")
                            .arg(c.sessionId)
                            .arg(c.stage1Rank)
                            .arg(c.stage2Rank)
                            .arg(formatMicrometres(c.stage1ResidualRmsUm), formatMicrometres(c.stage2ResidualRmsUm))});
    for (const auto& t : history.tests)
        entries.append({HistoryEntry::Kind::CircularTest, t.id, t.created,
                        tr("%1%2: G %3, G(b) %4, H %5")
                            .arg(isAfter(t) ? tr("after compensation") : tr("before compensation"))
                            .arg(t.calibrationId ? tr(" (calibration %1)").arg(*t.calibrationId) : QString())
                            .arg(formatMicrometres(t.figures.G_um), formatMicrometres(t.figures.G_bidirectional_um),
                                 formatMicrometres(t.figures.hysteresis_um))});
    std::ranges::stable_sort(entries, [](const HistoryEntry& a, const HistoryEntry& b) { return a.created < b.created; });
    m_model->setRecords(entries);
    m_table->resizeColumnsToContents();
    if (history.profile.id == 0)
        m_caption->setText(tr("Choose a machine profile to see its history."));
    else if (entries.isEmpty())
        m_caption->setText(tr("Nothing stored for this machine yet: import or simulate a session, calibrate it and store its circular tests."));
    else
        m_caption->setText(tr("Sessions: %1, calibrations: %2, circular tests: %3. Hollow marks: before compensation; filled: after.")
                               .arg(history.sessions.size())
                               .arg(history.calibrations.size())
                               .arg(history.tests.size()));
    plotFigures();
    plotDiagnostics();
    emit historyShown();
}

void HistoryPage::setFigure(Figure figure) { m_figure->setCurrentIndex(int(figure)); }

void HistoryPage::plotFigures()
{
    m_figures->clearGraphs();
    m_lines.erase(std::remove_if(m_lines.begin(), m_lines.end(), [](const auto& l) { return l.first.startsWith(u"ISO "_s); }), m_lines.end());
    struct Quantity {
        QString name;
        std::function<double(const storage::CircularFigures&)> value;
        std::optional<double> limit;
    };
    const model::Tolerances& tol = m_history.profile.tolerances;
    const QList<Quantity> quantities{{u"G"_s, [](const auto& f) { return f.G_um; }, tol.G_um},
                                     {u"G(b)"_s, [](const auto& f) { return f.G_bidirectional_um; }, tol.G_bidirectional_um},
                                     {u"H"_s, [](const auto& f) { return f.hysteresis_um; }, tol.H_um}};
    double x0 = std::numeric_limits<double>::max(), x1 = std::numeric_limits<double>::lowest();
    for (const auto& t : m_history.tests) {
        x0 = std::min(x0, double(t.created.toSecsSinceEpoch()));
        x1 = std::max(x1, double(t.created.toSecsSinceEpoch()));
    }
    if (m_history.tests.isEmpty()) {
        const double now = double(QDateTime::currentSecsSinceEpoch());
        x0 = now - 86400;
        x1 = now;
    }
    const double pad = std::max(3600.0, 0.05 * (x1 - x0));
    for (int q = 0; q < quantities.size(); ++q) {
        for (const bool after : {false, true}) {
            QVector<double> x, y;
            for (const auto& t : m_history.tests)
                if (isAfter(t) == after) {
                    x << double(t.created.toSecsSinceEpoch());
                    y << quantities[q].value(t.figures);
                }
            // G and G(b) are often equal: each later quantity's mark is smaller and drawn over
            // the earlier one, so that coinciding marks show as rings instead of hiding.
            addSeries(m_figures, quantities[q].name + (after ? tr(" after") : tr(" before")), x, y, seriesColours()[q], after, 11.0 - 3.0 * q);
        }
        if (quantities[q].limit) {
            const QString name = tr("%1 limit").arg(quantities[q].name);
            addLimit(m_figures, name, *quantities[q].limit, x0 - pad, x1 + pad, seriesColours()[q]);
            m_lines.append({u"ISO "_s + name, *quantities[q].limit});
        }
    }
    m_figures->rescaleAxes();
    m_figures->xAxis->setRange(x0 - pad, x1 + pad);
    // The figures are magnitudes from 0; a little room below it keeps a mark at 0 (an H of
    // 0.00) whole instead of half under the axis.
    const double upper = std::max(1.0, m_figures->yAxis->range().upper * 1.15);
    m_figures->yAxis->setRange(-0.04 * upper, upper);
    m_figures->replot();
}

void HistoryPage::plotDiagnostics()
{
    m_diagnostics->clearGraphs();
    m_lines.erase(std::remove_if(m_lines.begin(), m_lines.end(), [](const auto& l) { return !l.first.startsWith(u"ISO "_s); }), m_lines.end());
    const auto figure = Figure(std::max(0, m_figure->currentIndex()));
    const model::Tolerances& tol = m_history.profile.tolerances;
    struct Series {
        QString name;
        std::function<std::optional<double>(const core::TestTrend&)> value;
        std::optional<double> limit;
    };
    QList<Series> series;
    QString names[5] = {u"d1"_s, u"d2"_s, u"d3"_s, u"theta4"_s, u"theta5"_s};
    for (const auto& t : m_history.trends)
        if (t.reason.isEmpty()) {
            for (int a = 0; a < 5; ++a)
                names[a] = t.axisNames[std::size_t(a)];
            break;
        }
    switch (figure) {
    case Figure::Backlash:
        m_diagnostics->yAxis->setLabel(tr("backlash (µm; arcsec for angles)"));
        for (int a = 0; a < 5; ++a)
            series.append({tr("backlash %1").arg(names[a]), [a](const core::TestTrend& t) { return t.backlash[std::size_t(a)]; },
                           tol.backlash[std::size_t(a)]});
        break;
    case Figure::Lag:
        m_diagnostics->yAxis->setLabel(tr("relative servo lag (ms)"));
        for (int a = 0; a < 5; ++a)
            series.append({tr("lag %1").arg(names[a]), [a](const core::TestTrend& t) { return t.lagMs[std::size_t(a)]; }, tol.lagMs[std::size_t(a)]});
        break;
    case Figure::Cyclic:
        m_diagnostics->yAxis->setLabel(tr("cyclic error (µm)"));
        for (int a = 0; a < 3; ++a)
            series.append({tr("cyclic %1").arg(names[a]), [a](const core::TestTrend& t) { return t.cyclicUm[std::size_t(a)]; },
                           a == 0 ? tol.cyclicUm : std::nullopt});
        break;
    case Figure::Plane:
        m_diagnostics->yAxis->setLabel(tr("squareness (µm/m), servo mismatch (µm)"));
        series.append({tr("squareness"), [](const core::TestTrend& t) { return t.squarenessUmPerM; }, std::nullopt});
        series.append({tr("servo mismatch"), [](const core::TestTrend& t) { return t.servoMismatchUm; }, std::nullopt});
        break;
    }
    double x0 = m_figures->xAxis->range().lower, x1 = m_figures->xAxis->range().upper;
    for (int s = 0; s < series.size(); ++s) {
        const QColor colour = seriesColours()[s % seriesColours().size()];
        for (const bool after : {false, true}) {
            QVector<double> x, y;
            for (qsizetype i = 0; i < m_history.tests.size() && i < m_history.trends.size(); ++i)
                if (isAfter(m_history.tests[i]) == after)
                    if (const auto v = series[s].value(m_history.trends[i])) {
                        x << double(m_history.tests[i].created.toSecsSinceEpoch());
                        y << *v;
                    }
            addSeries(m_diagnostics, series[s].name + (after ? tr(" after") : tr(" before")), x, y, colour, after);
        }
        if (series[s].limit) {
            // A limit bounds a magnitude: drawn at ±limit for the signed figures.
            const QString name = figure == Figure::Cyclic ? tr("cyclic limit") : tr("%1 limit").arg(series[s].name);
            addLimit(m_diagnostics, name, *series[s].limit, x0, x1, colour);
            if (figure != Figure::Cyclic) {
                addLimit(m_diagnostics, name, -*series[s].limit, x0, x1, colour);
                m_diagnostics->graph(m_diagnostics->graphCount() - 1)->removeFromLegend();
            }
            m_lines.append({name, *series[s].limit});
        }
    }
    m_diagnostics->rescaleAxes();
    m_diagnostics->xAxis->setRange(x0, x1);
    const QCPRange y = m_diagnostics->yAxis->range();
    const double margin = std::max(0.5, 0.15 * y.size());
    m_diagnostics->yAxis->setRange(std::min(0.0, y.lower - margin), std::max(1.0, y.upper + margin));
    m_diagnostics->replot();
}

QList<QPointF> HistoryPage::series(const QString& name) const
{
    QList<QPointF> points;
    for (const QCustomPlot* plot : {m_figures, m_diagnostics})
        for (int i = 0; i < plot->graphCount(); ++i)
            if (plot->graph(i)->name() == name)
                for (auto it = plot->graph(i)->data()->constBegin(); it != plot->graph(i)->data()->constEnd(); ++it)
                    points.append({it->key, it->value});
    return points;
}

QStringList HistoryPage::seriesNames() const
{
    QStringList names;
    for (const QCustomPlot* plot : {m_figures, m_diagnostics})
        for (int i = 0; i < plot->graphCount(); ++i)
            names << plot->graph(i)->name();
    return names;
}

QList<QPair<QString, double>> HistoryPage::toleranceLines() const { return m_lines; }

} // namespace hc::ui
