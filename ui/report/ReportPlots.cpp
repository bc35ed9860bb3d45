#include "ui/report/ReportPlots.h"

#include "ui/PolarDeviationPlot.h"

#include <QCoreApplication>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
struct ReportPlotText {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::ReportPlots)
};

QFont plotFont(double points)
{
    QFont f(u"DejaVu Sans"_s);
    f.setPointSizeF(points);
    return f;
}
} // namespace

void drawResidualPlot(QCPPainter& painter, const QRectF& rect, const StageResiduals& r)
{
    QCustomPlot plot;
    plot.setFont(plotFont(9));
    plot.xAxis->setLabelFont(plotFont(9));
    plot.yAxis->setLabelFont(plotFont(9));
    plot.xAxis->setTickLabelFont(plotFont(8));
    plot.yAxis->setTickLabelFont(plotFont(8));
    plot.legend->setFont(plotFont(8));
    plot.xAxis->setLabel(ReportPlotText::tr("Measurement (session row)"));
    double span = 1e-3;
    if (r.stage == 1) {
        plot.yAxis->setLabel(ReportPlotText::tr("Stage-1 residual (µm)"));
        auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
        bars->setBrush(QColor(0x1f, 0x77, 0xb4));
        bars->setPen(Qt::NoPen);
        bars->setName(ReportPlotText::tr("bar length"));
        auto* outliers = new QCPBars(plot.xAxis, plot.yAxis);
        outliers->setBrush(QColor(0xd6, 0x27, 0x28));
        outliers->setPen(Qt::NoPen);
        outliers->setName(ReportPlotText::tr("outlier"));
        QVector<double> keys, values, outlierKeys, outlierValues;
        for (std::size_t i = 0; i < r.residualsUm.size() && i < r.fittedRows.size(); ++i) {
            const int row = r.fittedRows[i];
            const bool outlier = std::ranges::find(r.outliers, row) != r.outliers.end();
            (outlier ? outlierKeys : keys) << row;
            (outlier ? outlierValues : values) << r.residualsUm[i];
            span = std::max(span, std::abs(r.residualsUm[i]));
        }
        bars->setData(keys, values);
        outliers->setData(outlierKeys, outlierValues);
        if (outlierKeys.isEmpty())
            plot.legend->removeItem(plot.legend->itemCount() - 1);
    } else {
        plot.yAxis->setLabel(ReportPlotText::tr("Stage-2 residual (µm)"));
        const QColor colours[3] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c)};
        for (int leg = 0; leg < 3; ++leg) {
            auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
            bars->setBrush(colours[leg]);
            bars->setPen(Qt::NoPen);
            bars->setWidth(0.28);
            bars->setName(ReportPlotText::tr("d%1").arg(leg + 1));
            QVector<double> keys, values;
            for (std::size_t i = std::size_t(leg); i < r.residualsUm.size() && i / 3 < r.fittedRows.size(); i += 3) {
                keys << r.fittedRows[i / 3] + (leg - 1) * 0.3;
                values << r.residualsUm[i];
                span = std::max(span, std::abs(r.residualsUm[i]));
            }
            bars->setData(keys, values);
        }
    }
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    plot.xAxis->setRange(0, double(std::max<std::size_t>(std::size_t(r.sessionRows), r.fittedRows.size())) + 1);
    plot.yAxis->setRange(-1.25 * span, 1.25 * span);

    const int w = 900;
    const int h = int(w * rect.height() / std::max(1.0, rect.width()));
    painter.save();
    painter.translate(rect.topLeft());
    painter.scale(rect.width() / w, rect.height() / h);
    painter.setClipRect(QRect(0, 0, w, h));
    plot.toPainter(&painter, w, h);
    painter.restore();
}

void drawPolarPlot(QCPPainter& painter, const QRectF& rect, const QList<CircularReportEntry>& entries, const QString& title)
{
    QList<PolarSeries> series;
    for (int i = 0; i < entries.size(); ++i) {
        const CircularReportEntry& e = entries[i];
        PolarSeries s;
        s.label = e.record.label;
        s.trace = e.record.trace;
        s.colour = PolarDeviationPlot::paletteColour(i);
        for (const auto& d : e.analysis.directions) {
            const bool ccw = d.direction == model::Direction::Ccw;
            (ccw ? s.ccwCentreOffsetUm : s.cwCentreOffsetUm) = d.centreOffsetUm;
            (ccw ? s.ccwRadiusOffsetUm : s.cwRadiusOffsetUm) = (d.fittedRadiusMm - e.record.trace.radius) * 1000.0;
        }
        series.append(s);
    }
    PolarDeviationPlot plot;
    plot.resize(900, int(900 * rect.height() / std::max(1.0, rect.width())));
    plot.setSeries(series);
    plot.setTitle(title);
    plot.render(painter, rect);
}

} // namespace hc::ui
