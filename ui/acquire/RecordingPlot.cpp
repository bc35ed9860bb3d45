#include "ui/acquire/RecordingPlot.h"

#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

const QColor kBarColour(31, 119, 180);
const QColor kAxisColour(214, 116, 0);

QColor shade(RecordingPlot::DwellState s)
{
    switch (s) {
    case RecordingPlot::DwellState::Measured:
        return {40, 160, 60, 50};
    case RecordingPlot::DwellState::Excluded:
        return {110, 110, 110, 60};
    case RecordingPlot::DwellState::LeftOut:
        return {200, 30, 30, 60};
    }
    return {};
}

/// The envelope's bins within [lo, hi] reduced to `columns` pixel columns: one (time, min) and
/// one (time, max) point per column that holds a bin; NaN breaks the line over empty columns.
void reduce(const core::StreamEnvelope& e, double lo, double hi, int columns, QVector<double>& t, QVector<double>& mins,
            QVector<double>& maxs)
{
    t.clear();
    mins.clear();
    maxs.clear();
    if (e.empty() || columns <= 0 || !(hi > lo))
        return;
    const double dx = (hi - lo) / columns;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> cmin(static_cast<std::size_t>(columns), inf), cmax(static_cast<std::size_t>(columns), -inf);
    const int first = std::max(0, static_cast<int>(std::floor((lo - e.start()) / e.binWidth())));
    const int last = std::min(e.usedBins() - 1, static_cast<int>(std::ceil((hi - e.start()) / e.binWidth())));
    for (int i = first; i <= last; ++i) {
        if (!e.hasBin(i))
            continue;
        const double time = e.start() + (i + 0.5) * e.binWidth();
        const int c = static_cast<int>(std::floor((time - lo) / dx));
        if (c < 0 || c >= columns)
            continue;
        cmin[static_cast<std::size_t>(c)] = std::min(cmin[static_cast<std::size_t>(c)], e.minimum(i));
        cmax[static_cast<std::size_t>(c)] = std::max(cmax[static_cast<std::size_t>(c)], e.maximum(i));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bool gap = false;
    for (int c = 0; c < columns; ++c) {
        const auto k = static_cast<std::size_t>(c);
        if (cmin[k] > cmax[k]) {
            if (!gap && !t.isEmpty()) {
                t << lo + (c + 0.5) * dx;
                mins << nan;
                maxs << nan;
            }
            gap = true;
            continue;
        }
        gap = false;
        t << lo + (c + 0.5) * dx;
        mins << cmin[k];
        maxs << cmax[k];
    }
}

} // namespace

RecordingPlot::RecordingPlot(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    m_plot->setObjectName(u"recordingPlot"_s);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumHeight(160);

    m_title = new QCPTextElement(m_plot, QString(), QFont(font().family(), font().pointSize()));
    m_plot->plotLayout()->insertRow(0);
    m_plot->plotLayout()->addElement(0, 0, m_title);
    m_plot->xAxis->setLabel(tr("Machine time (s)"));
    m_plot->yAxis->setLabel(tr("Ball-bar deviation (µm)"));
    m_plot->yAxis2->setVisible(true);
    m_plot->yAxis->setLabelColor(kBarColour);
    m_plot->yAxis2->setLabelColor(kAxisColour);

    auto band = [this](QCPAxis* y, const QColor& colour, QCPGraph*& lo, QCPGraph*& hi) {
        lo = m_plot->addGraph(m_plot->xAxis, y);
        hi = m_plot->addGraph(m_plot->xAxis, y);
        for (QCPGraph* g : {lo, hi}) {
            g->setPen(QPen(colour, 1));
            g->setAdaptiveSampling(false); // already one point per pixel column
        }
        QColor fill = colour;
        fill.setAlpha(110);
        hi->setBrush(fill);
        hi->setChannelFillGraph(lo);
    };
    band(m_plot->yAxis2, kAxisColour, m_axisMin, m_axisMax);
    band(m_plot->yAxis, kBarColour, m_barMin, m_barMax);

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->axisRect()->setRangeDrag(Qt::Horizontal);
    m_plot->axisRect()->setRangeZoom(Qt::Horizontal);
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this]() { rebin(); });
    // The axis rect's width is known once the plot has laid itself out: reduce again when it changed.
    connect(m_plot, &QCustomPlot::afterLayout, this, [this]() {
        if (m_data && plotWidthPixels() != m_columns)
            QMetaObject::invokeMethod(this, [this]() { rebin(); }, Qt::QueuedConnection);
    });
    clear();
}

QString RecordingPlot::shortReason(const QString& reason)
{
    if (reason.contains(u"standard deviation"_s))
        return tr("noisy bar");
    if (reason.contains(u"no ball-bar samples"_s))
        return tr("no bar readings");
    if (reason.contains(u"matches no planned pose"_s))
        return tr("no planned pose");
    if (reason.contains(u"settling"_s))
        return tr("too short");
    return reason.size() > 24 ? reason.left(23) + u"…"_s : reason;
}

QString RecordingPlot::readingName(int index)
{
    static const char* const names[] = {"θ1 (°)", "θ2 (°)", "t3 (mm)", "θ4 (°)", "θ5 (°)", "d1 (mm)", "d2 (mm)", "d3 (mm)"};
    return index >= 0 && index < 8 ? QString::fromUtf8(names[index]) : QString();
}

void RecordingPlot::clear()
{
    m_data = nullptr;
    m_own = {};
    m_states.clear();
    for (QCPGraph* g : {m_barMin, m_barMax, m_axisMin, m_axisMax})
        g->data()->clear();
    m_plot->clearItems();
    m_title->setText(tr("Load the machine log and the ball-bar log to see them here."));
    m_plot->yAxis2->setLabel(readingName(m_reading));
    m_plot->replot();
}

void RecordingPlot::setRecordings(const core::RecordingLoadResult& loaded)
{
    m_own = loaded;
    m_data = &m_own;
    m_states.assign(m_own.dwells.size(), DwellState::Measured);
    for (std::size_t i = 0; i < m_own.dwells.size(); ++i)
        if (m_own.dwells[i].measurement < 0)
            m_states[i] = DwellState::LeftOut;
    const auto& r = m_own.outcome.result;
    m_title->setText(r.clockOffsetEstimated ? tr("Clock offset %1 s (ball-bar − machine, estimated from the recordings)").arg(formatNumber(r.clockOffsetSeconds, 3))
                                            : tr("Clock offset %1 s (ball-bar − machine, as given)").arg(formatNumber(r.clockOffsetSeconds, 3)));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const core::StreamEnvelope* e : {&m_own.ballbar, &m_own.machine[0]})
        if (!e->empty()) {
            lo = std::min(lo, e->start());
            hi = std::max(hi, e->start() + e->usedBins() * e->binWidth());
        }
    if (!(hi > lo))
        hi = lo + 1;
    m_plot->xAxis->setRange(lo, hi); // rebins
    drawDwells();
    rebin();
}

void RecordingPlot::setMachineReading(int index)
{
    m_reading = std::clamp(index, 0, model::kMachineReadingCount - 1);
    m_plot->yAxis2->setLabel(readingName(m_reading));
    rebin();
}

void RecordingPlot::setDwellStates(const std::vector<DwellState>& states)
{
    if (!m_data || states.size() != m_data->dwells.size())
        return;
    m_states = states;
    drawDwells();
    m_plot->replot();
}

void RecordingPlot::drawDwells()
{
    m_plot->clearItems();
    if (!m_data)
        return;
    int labels = 0;
    for (std::size_t i = 0; i < m_data->dwells.size(); ++i) {
        const core::DwellView& v = m_data->dwells[i];
        auto* rect = new QCPItemRect(m_plot);
        rect->setClipToAxisRect(true);
        for (QCPItemPosition* p : {rect->topLeft, rect->bottomRight}) {
            p->setTypeX(QCPItemPosition::ptPlotCoords);
            p->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        rect->topLeft->setCoords(v.dwell.start, 0);
        rect->bottomRight->setCoords(v.dwell.end, 1);
        rect->setPen(Qt::NoPen);
        rect->setBrush(shade(m_states[i]));
        rect->setObjectName(m_states[i] == DwellState::LeftOut ? u"leftOut"_s : m_states[i] == DwellState::Excluded ? u"excluded"_s : u"measured"_s);
        if (m_states[i] == DwellState::LeftOut || m_states[i] == DwellState::Excluded) {
            // Short and horizontal, so that it fits a low plot; the table names the whole reason.
            auto* label = new QCPItemText(m_plot);
            label->setClipToAxisRect(true);
            label->position->setTypeX(QCPItemPosition::ptPlotCoords);
            label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
            label->position->setCoords(v.dwell.start, labels % 2 == 0 ? 0.02 : 0.14);
            label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
            label->setPadding(QMargins(2, 1, 2, 1));
            label->setBrush(QColor(255, 255, 255, 210));
            const QString reason = m_states[i] == DwellState::LeftOut ? shortReason(v.leftOutReason) : tr("excluded");
            label->setText(tr("%1: %2").arg(i + 1).arg(reason));
            label->setColor(m_states[i] == DwellState::LeftOut ? QColor(160, 0, 0) : QColor(70, 70, 70));
            label->setObjectName(u"dwellLabel"_s);
            ++labels;
        }
    }
}

void RecordingPlot::rebin()
{
    if (m_rebinning)
        return;
    m_rebinning = true;
    const QCPRange range = m_plot->xAxis->range();
    const int columns = plotWidthPixels();
    m_columns = columns;
    QVector<double> t, mins, maxs;
    auto fill = [&](const core::StreamEnvelope* e, QCPGraph* lo, QCPGraph* hi, QCPAxis* y) {
        if (!m_data || !e) {
            lo->data()->clear();
            hi->data()->clear();
            return;
        }
        reduce(*e, range.lower, range.upper, columns, t, mins, maxs);
        lo->setData(t, mins, true);
        hi->setData(t, maxs, true);
        bool found = false;
        QCPRange a = lo->getValueRange(found), b = hi->getValueRange(found);
        a.expand(b);
        if (found) {
            const double pad = std::max(1e-6, 0.05 * a.size());
            y->setRange(a.lower - pad, a.upper + pad);
        }
    };
    fill(m_data ? &m_data->ballbar : nullptr, m_barMin, m_barMax, m_plot->yAxis);
    fill(m_data ? &m_data->machine[static_cast<std::size_t>(m_reading)] : nullptr, m_axisMin, m_axisMax, m_plot->yAxis2);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    m_rebinning = false;
}

void RecordingPlot::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    rebin();
}

int RecordingPlot::plotWidthPixels() const { return std::max(1, m_plot->axisRect()->width()); }

int RecordingPlot::plottedPoints() const
{
    int n = 0;
    for (QCPGraph* g : {m_barMin, m_barMax, m_axisMin, m_axisMax})
        n = std::max(n, g->dataCount());
    return n;
}

int RecordingPlot::shadedDwells(DwellState state) const
{
    return static_cast<int>(std::count(m_states.begin(), m_states.end(), state));
}

QStringList RecordingPlot::leftOutLabels() const
{
    QStringList labels;
    for (int i = 0; i < m_plot->itemCount(); ++i)
        if (auto* text = qobject_cast<QCPItemText*>(m_plot->item(i)))
            labels << text->text();
    return labels;
}

QString RecordingPlot::offsetText() const { return m_title->text(); }

} // namespace hc::ui
