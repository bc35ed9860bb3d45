#include "ui/PolarDeviationPlot.h"

#include "storage/AtomicFile.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFontMetrics>
#include <QResizeEvent>
#include <QLocale>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
constexpr int kDivisions = 4; // each side of the nominal circle
} // namespace

double deviationAbout(double angleDeg, double deviationUm, double radiusMm, const std::optional<Eigen::Vector2d>& centreOffsetUm,
                      double* angleOutDeg)
{
    if (!centreOffsetUm) {
        if (angleOutDeg)
            *angleOutDeg = angleDeg;
        return deviationUm;
    }
    // Work in µm relative to the removed centre; the radius stays the nominal one so that the
    // curve is still read against the nominal circle.
    const double a = angleDeg * std::numbers::pi / 180.0;
    const double r = radiusMm * 1000.0 + deviationUm;
    const Eigen::Vector2d p(r * std::cos(a) - centreOffsetUm->x(), r * std::sin(a) - centreOffsetUm->y());
    if (angleOutDeg) {
        double deg = std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi;
        // Keep the angle on the same turn as the input so that curves stay sorted.
        while (deg - angleDeg > 180.0)
            deg -= 360.0;
        while (deg - angleDeg < -180.0)
            deg += 360.0;
        *angleOutDeg = deg;
    }
    return p.norm() - radiusMm * 1000.0;
}

double niceMicronsPerDivision(double maxAbsUm)
{
    const double needed = std::max(maxAbsUm, 1e-3) / (kDivisions - 0.5);
    const double decade = std::pow(10.0, std::floor(std::log10(needed)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= needed * (1 - 1e-12))
            return m * decade;
    return 10.0 * decade;
}

QColor PolarDeviationPlot::paletteColour(int index)
{
    // Before in warm red, after in blue, further tests green and purple (colour-blind safe order).
    static const QColor colours[] = {QColor(0xd6, 0x27, 0x28), QColor(0x1f, 0x77, 0xb4), QColor(0x2c, 0xa0, 0x2c),
                                     QColor(0x94, 0x67, 0xbd)};
    return colours[index % 4];
}

PolarDeviationPlot::PolarDeviationPlot(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(305, 320); // beside the viewer's tables in a 1024 px window

    m_plot->plotLayout()->clear();
    m_plot->setAutoAddPlottableToLegend(false); // curves go into our own legend below the plot
    m_plot->setAntialiasedElements(QCP::aeAll);
    m_title = new QCPTextElement(m_plot, tr("Radial deviation"), QFont(font().family(), 12, QFont::Bold));
    m_plot->plotLayout()->addElement(0, 0, m_title);

    m_angular = new QCPPolarAxisAngular(m_plot);
    m_plot->plotLayout()->addElement(1, 0, m_angular);
    // Machine-tool convention: 0° along the plane's first axis (right), angles counter-clockwise.
    m_angular->setRange(0, 360);
    m_angular->setAngle(0);
    m_angular->setRangeReversed(true);
    m_angular->setRangeDrag(false);
    m_angular->setRangeZoom(false);
    m_angular->setTickLabelMode(QCPPolarAxisAngular::lmUpright);
    auto angularTicker = QSharedPointer<QCPAxisTickerFixed>::create();
    angularTicker->setTickStep(30.0);
    angularTicker->setScaleStrategy(QCPAxisTickerFixed::ssNone);
    m_angular->setTicker(angularTicker);
    m_angular->setSubTicks(false);
    m_angular->setNumberFormat(u"f"_s);
    m_angular->setNumberPrecision(0);
    m_angular->grid()->setAngularPen(QPen(QColor(210, 210, 210), 0, Qt::SolidLine));
    m_angular->grid()->setRadialPen(QPen(QColor(200, 200, 200), 0, Qt::DotLine));
    m_angular->grid()->setRadialZeroLinePen(QPen(QColor(90, 90, 90), 1.5, Qt::SolidLine));
    m_angular->grid()->setSubGridType(QCPPolarGrid::gtNone);

    QCPPolarAxisRadial* radial = m_angular->radialAxis();
    radial->setTickLabelMode(QCPPolarAxisRadial::lmUpright);
    radial->setTickLabelRotation(0);
    radial->setAngle(15);
    radial->setRangeDrag(false);
    radial->setRangeZoom(false);
    radial->setSubTicks(false);
    radial->setNumberFormat(u"g"_s);

    // Legend and scale caption under the polar axis.
    m_scale = new QCPTextElement(m_plot, QString(), QFont(font().family(), 9)); // fits the plot at its minimum width
    m_plot->plotLayout()->addElement(2, 0, m_scale);
    m_legend = new QCPLegend;
    m_plot->plotLayout()->addElement(3, 0, m_legend);
    // One row per test: CCW, CW.
    m_legend->setFillOrder(QCPLegend::foRowsFirst);
    m_legend->setWrap(2);
    m_legend->setBorderPen(QPen(QColor(180, 180, 180)));
    m_legend->setLayer(u"legend"_s);
    m_plot->plotLayout()->setRowStretchFactor(0, 0.001);
    m_plot->plotLayout()->setRowStretchFactor(2, 0.001);
    m_plot->plotLayout()->setRowStretchFactor(3, 0.001);
    rebuild();
}

void PolarDeviationPlot::setSeries(const QList<PolarSeries>& series)
{
    m_series = series;
    rebuild();
}

void PolarDeviationPlot::setTitle(const QString& title)
{
    m_title->setText(title);
    m_plot->replot();
}

void PolarDeviationPlot::setMicronsPerDivision(double umPerDivision)
{
    m_requestedUmPerDiv = std::max(0.0, umPerDivision);
    rebuild();
}

void PolarDeviationPlot::setCentreRemoved(bool removed)
{
    if (removed == m_centreRemoved)
        return;
    m_centreRemoved = removed;
    rebuild();
}

int PolarDeviationPlot::curveCount() const { return int(m_curveValues.size()); }
int PolarDeviationPlot::legendItemCount() const { return m_legend->itemCount(); }
QStringList PolarDeviationPlot::curveNames() const { return m_curveNames; }
QList<double> PolarDeviationPlot::curveValues(int index) const { return m_curveValues.value(index); }

QString PolarDeviationPlot::scaleText() const { return m_caption; }

void PolarDeviationPlot::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    layCaption(m_plot->width());
    m_plot->replot();
}

void PolarDeviationPlot::layCaption(int width)
{
    const QFontMetrics fm(m_scale->font());
    const int room = std::max(80, width - 12); // the element's margins and a pixel or two
    QStringList lines;
    for (const QString& line : m_caption.split(u'\n')) {
        if (fm.horizontalAdvance(line) <= room) {
            lines << line;
            continue;
        }
        QString current;
        for (const QString& word : line.split(u' ')) {
            const QString longer = current.isEmpty() ? word : current + u' ' + word;
            if (!current.isEmpty() && fm.horizontalAdvance(longer) > room) {
                lines << current;
                current = word;
            } else {
                current = longer;
            }
        }
        lines << current;
    }
    m_scale->setText(lines.join(u'\n'));
}

void PolarDeviationPlot::rebuild()
{
    // Remove old curves (the nominal circle is the grid's zero line).
    // QCPPolarGraph (QCustomPlot 2.1) does not unregister from its axis when deleted, so the
    // curves are pooled: reused when the data changes, hidden when not needed.
    m_legend->clearItems();
    for (QCPPolarGraph* g : std::as_const(m_graphs))
        g->setVisible(false);
    m_curveValues.clear();
    m_curveNames.clear();

    struct Curve {
        QString name;
        QVector<double> keys, values;
        QColor colour;
        bool cw = false;
    };
    QList<Curve> curves;
    double maxAbs = 0;
    double radiusMm = 150;
    for (int s = 0; s < m_series.size(); ++s) {
        const PolarSeries& series = m_series[s];
        radiusMm = series.trace.radius;
        const QColor colour = series.colour.isValid() ? series.colour : paletteColour(s);
        for (model::Direction dir : {model::Direction::Ccw, model::Direction::Cw}) {
            const auto& offset = dir == model::Direction::Ccw ? series.ccwCentreOffsetUm : series.cwCentreOffsetUm;
            const auto& radiusOffset = dir == model::Direction::Ccw ? series.ccwRadiusOffsetUm : series.cwRadiusOffsetUm;
            Curve c;
            c.colour = colour;
            c.cw = dir == model::Direction::Cw;
            c.name = series.label + u" · "_s + (c.cw ? tr("CW") : tr("CCW"));
            QList<std::pair<double, double>> points;
            for (const auto& sample : series.trace.samples) {
                if (sample.direction != dir)
                    continue;
                double angle = sample.angleDeg;
                double value = deviationAbout(sample.angleDeg, sample.deviationUm, series.trace.radius,
                                              m_centreRemoved ? offset : std::nullopt, &angle);
                if (m_centreRemoved && offset && radiusOffset)
                    value -= *radiusOffset;
                angle = std::fmod(angle, 360.0);
                if (angle < 0)
                    angle += 360.0;
                points.append({angle, value});
                maxAbs = std::max(maxAbs, std::abs(value));
            }
            if (points.isEmpty())
                continue;
            std::sort(points.begin(), points.end());
            for (const auto& [a, v] : points) {
                c.keys.append(a);
                c.values.append(v);
            }
            // Close the loop when the trace covers the full turn.
            if (points.size() > 2 && points.back().first - points.front().first > 300.0) {
                c.keys.append(points.front().first + 360.0);
                c.values.append(points.front().second);
            }
            curves.append(c);
        }
    }

    // Without data (or a perfect trace) keep a readable 1 µm/div grid instead of a vanishing scale.
    const double automatic = maxAbs > 0.01 ? niceMicronsPerDivision(maxAbs) : 1.0;
    m_effectiveUmPerDiv = m_requestedUmPerDiv > 0 ? m_requestedUmPerDiv : automatic;
    QCPPolarAxisRadial* radial = m_angular->radialAxis();
    // One grid circle per division; the innermost labels are left out, they would overlap
    // near the pole.
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (int k = -kDivisions; k <= kDivisions; ++k)
        ticker->addTick(k * m_effectiveUmPerDiv, k <= -kDivisions + 1 ? QString() : QLocale().toString(k * m_effectiveUmPerDiv, 'g', 4));
    radial->setTicker(ticker);
    radial->setRange(-kDivisions * m_effectiveUmPerDiv, kDivisions * m_effectiveUmPerDiv);

    // The nominal circle (deviation 0), drawn explicitly: the polar grid has no zero line.
    if (!m_nominal) {
        m_nominal = new QCPPolarGraph(m_angular, radial);
        m_nominal->setPen(QPen(QColor(60, 60, 60), 1.6));
        m_nominal->setName(tr("Nominal circle"));
        QVector<double> keys, zeros;
        for (int k = 0; k <= 360; k += 2) {
            keys << k;
            zeros << 0.0;
        }
        m_nominal->setData(keys, zeros, true);
    }
    const double rim = kDivisions * m_effectiveUmPerDiv;
    QVector<double> clipKeys, clipValues;
    double clippedMax = 0;
    for (int index = 0; index < curves.size(); ++index) {
        const Curve& c = curves[index];
        if (index >= m_graphs.size())
            m_graphs.append(new QCPPolarGraph(m_angular, radial));
        QCPPolarGraph* graph = m_graphs[index];
        graph->setVisible(true);
        QPen pen(c.colour, 2.0, c.cw ? Qt::DashLine : Qt::SolidLine);
        graph->setPen(pen);
        graph->setName(c.name);
        graph->setLineStyle(QCPPolarGraph::lsLine);
        // Values outside the scale are clamped to the rim so the curve stays readable, and each
        // gets a clip marker there (the closing point repeats the first sample: not counted).
        QVector<double> clamped = c.values;
        for (qsizetype i = 0; i < clamped.size(); ++i) {
            double& v = clamped[i];
            if (std::abs(v) > rim && c.keys[i] < 360.0) {
                clipKeys << c.keys[i];
                clipValues << std::clamp(v, -rim, rim);
                clippedMax = std::max(clippedMax, std::abs(v));
            }
            v = std::clamp(v, -rim, rim);
        }
        graph->setData(c.keys, clamped, true);
        graph->addToLegend(m_legend);
        m_curveNames.append(c.name);
        m_curveValues.append(QList<double>(c.values.begin(), c.values.end()));
    }
    m_legend->setVisible(!curves.isEmpty());
    if (!m_clipMarks) {
        m_clipMarks = new QCPPolarGraph(m_angular, radial);
        m_clipMarks->setLineStyle(QCPPolarGraph::lsNone);
        m_clipMarks->setPen(QPen(QColor(0xb0, 0x00, 0x20), 2.0));
        m_clipMarks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, 9));
        m_clipMarks->setName(tr("beyond the scale (drawn at the rim)"));
    }
    m_clipped = int(clipKeys.size());
    m_clipMarks->setData(clipKeys, clipValues, true);
    m_clipMarks->setVisible(m_clipped > 0);
    m_clipMarks->removeFromLegend(m_legend);
    if (m_clipped > 0)
        m_clipMarks->addToLegend(m_legend);

    const QString umDiv = QString::number(m_effectiveUmPerDiv, 'g', 3);
    m_caption = (curves.isEmpty()
                         ? tr("No trace loaded")
                         : m_centreRemoved
                               ? tr("Scale %1 µm/div (radial ticks in µm)\nbold circle: each direction's least-squares circle\n(centre and radius removed), R %2 mm nominal")
                                     .arg(umDiv, QString::number(radiusMm, 'f', 1))
                               : tr("Scale %1 µm/div (radial ticks in µm)\nbold circle: nominal R %2 mm about the instrument centre")
                                     .arg(umDiv, QString::number(radiusMm, 'f', 1)));
    if (m_clipped > 0)
        m_caption += (u'\n'
                         + (m_clipped == 1 ? tr("One sample beyond the ±%1 µm scale (%2 µm), drawn at the rim as ×: choose a larger scale")
                                           : tr("%n samples beyond the ±%1 µm scale (up to %2 µm), drawn at the rim as ×: choose a larger scale",
                                                nullptr, m_clipped))
                               .arg(QLocale().toString(rim, 'g', 4), QLocale().toString(clippedMax, 'g', 4)));
    layCaption(m_plot->width());
    m_plot->replot();
    emit replotted();
}

QPixmap PolarDeviationPlot::toPixmap(int width, int height)
{
    layCaption(width);
    QPixmap pixmap = m_plot->toPixmap(width, height);
    layCaption(m_plot->width());
    return pixmap;
}

std::expected<void, QString> PolarDeviationPlot::savePng(const QString& path, int width, int height)
{
    // Encoded in memory, then written as every output is (storage::writeFileAtomically): a full
    // disk fails and keeps the old image; a folder, FIFO or device is refused.
    if (const auto target = storage::checkOutputTarget(path); !target)
        return std::unexpected(target.error().message);
    QByteArray png;
    QBuffer buffer(&png);
    if (!buffer.open(QIODevice::WriteOnly) || !toPixmap(width, height).save(&buffer, "PNG"))
        return std::unexpected(tr("the image could not be encoded"));
    if (const auto written = storage::writeFileAtomically(path, png); !written)
        return std::unexpected(written.error().message);
    return {};
}

void PolarDeviationPlot::render(QCPPainter& painter, const QRectF& rect)
{
    const int w = 900;
    const int h = int(w * rect.height() / std::max(1.0, rect.width()));
    painter.save();
    painter.translate(rect.topLeft());
    painter.scale(rect.width() / w, rect.height() / h);
    painter.setClipRect(QRect(0, 0, w, h));
    layCaption(w);
    m_plot->toPainter(&painter, w, h);
    painter.restore();
    layCaption(m_plot->width());
    m_plot->replot();
}

} // namespace hc::ui
