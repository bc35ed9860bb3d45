#pragma once

// The drawings of the calibration report: the residuals of both identification stages (as the
// review page plots them) and the polar plot of the circular tests.

#include "ui/CircularFiguresModel.h"

#include <QList>
#include <QString>

#include <vector>

class QCPPainter;
class QRectF;

namespace hc::ui {

/// The residuals of one stage, per fitted pose. Stage 1: one per pose (the bar length);
/// stage 2: three per pose (d1, d2, d3, interleaved).
struct StageResiduals {
    int stage = 1;
    std::vector<double> residualsUm;
    std::vector<int> fittedRows;   ///< the session row of each fitted pose (1-based)
    std::vector<int> outliers;     ///< session rows flagged as outliers
    int sessionRows = 0;
};

void drawResidualPlot(QCPPainter& painter, const QRectF& rect, const StageResiduals& residuals);
/// Before/after polar plot of `entries` (one colour each, CCW solid, CW dashed), about each
/// direction's least-squares centre as the viewer shows it.
void drawPolarPlot(QCPPainter& painter, const QRectF& rect, const QList<CircularReportEntry>& entries, const QString& title);

} // namespace hc::ui
