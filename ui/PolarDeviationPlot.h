#pragma once

#include "model/CircularTrace.h"

#include <Eigen/Core>

#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

#include <expected>
#include <optional>

class QCustomPlot;
class QCPPolarAxisAngular;
class QCPTextElement;
class QCPLegend;
class QCPPolarGraph;
class QCPPainter;

namespace hc::ui {

/// One test drawn on the polar plot: its trace, the least-squares centre of each direction
/// (removed when the plot's toggle is on) and the colour of its curves.
struct PolarSeries {
    QString label;                                   ///< "Before", "After", a file name
    model::CircularTrace trace;
    std::optional<Eigen::Vector2d> ccwCentreOffsetUm; ///< LSQ centre − nominal centre
    std::optional<Eigen::Vector2d> cwCentreOffsetUm;
    /// LSQ radius − nominal radius (µm), removed with the centre so that the curve shows the
    /// circular deviation G itself rather than a circle shrunk by the radius error.
    std::optional<double> ccwRadiusOffsetUm;
    std::optional<double> cwRadiusOffsetUm;
    QColor colour;                                   ///< invalid: chosen from the palette
};

/// Radial deviation in µm at angle θ of one sample, measured from the nominal centre or, when
/// `centreOffsetUm` is given, from that centre (exact, not linearised).
double deviationAbout(double angleDeg, double deviationUm, double radiusMm, const std::optional<Eigen::Vector2d>& centreOffsetUm,
                      double* angleOutDeg = nullptr);

/// A "nice" scale (1, 2, 5 × 10ⁿ µm per division) that keeps `maxAbsUm` within 4 divisions.
double niceMicronsPerDivision(double maxAbsUm);

/// Ball-bar style polar plot: radial deviation around the nominal circle at a magnified scale
/// (the nominal circle in the middle, ±4 divisions), CCW solid and CW dashed, one colour per test.
class PolarDeviationPlot final : public QWidget {
    Q_OBJECT
public:
    explicit PolarDeviationPlot(QWidget* parent = nullptr);

    void setSeries(const QList<PolarSeries>& series);
    const QList<PolarSeries>& series() const { return m_series; }
    void setTitle(const QString& title);
    /// 0 = automatic from the data.
    void setMicronsPerDivision(double umPerDivision);
    double micronsPerDivision() const { return m_effectiveUmPerDiv; }
    void setCentreRemoved(bool removed);
    bool centreRemoved() const { return m_centreRemoved; }

    /// Curves currently drawn (one per test and direction) and their legend names.
    int curveCount() const;
    int legendItemCount() const;
    QStringList curveNames() const;
    /// Radial values (µm) of curve `index` as drawn.
    QList<double> curveValues(int index) const;
    QString scaleText() const;
    /// Samples beyond a fixed scale: drawn at the rim with a clip marker (×) and counted in the
    /// caption, never silently. 0 on an automatic scale (it always holds the data).
    int clippedCount() const { return m_clipped; }

    QPixmap toPixmap(int width, int height);
    /// Write the plot as a PNG file (atomically, checked), or why not.
    std::expected<void, QString> savePng(const QString& path, int width = 1000, int height = 800);
    /// Draw the plot into `rect` of `painter` (PDF reports), vector graphics. The plot is laid
    /// out at 900 px width and scaled; the device should be 96 dpi for the fonts to match.
    void render(QCPPainter& painter, const QRectF& rect);

    static QColor paletteColour(int index);

signals:
    void replotted();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild();
    /// Show the caption with its lines broken at spaces where wider than `width` pixels (the
    /// text element clips what does not fit, on both sides).
    void layCaption(int width);

    QCustomPlot* m_plot = nullptr;
    QCPPolarAxisAngular* m_angular = nullptr;
    QCPTextElement* m_title = nullptr;
    QCPTextElement* m_scale = nullptr;
    QString m_caption; ///< the scale caption as written (scaleText()); m_scale shows it wrapped
    QCPLegend* m_legend = nullptr;
    QList<QCPPolarGraph*> m_graphs;
    QCPPolarGraph* m_clipMarks = nullptr; ///< one × at the rim per clipped sample
    QCPPolarGraph* m_nominal = nullptr;
    QList<PolarSeries> m_series;
    double m_requestedUmPerDiv = 0;
    double m_effectiveUmPerDiv = 1;
    bool m_centreRemoved = true;
    int m_clipped = 0;
    QList<QList<double>> m_curveValues;
    QStringList m_curveNames;
};

} // namespace hc::ui
