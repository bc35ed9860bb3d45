#pragma once

#include "ui/CircularFiguresModel.h"

#include <QByteArray>
#include <QString>

#include <expected>

namespace hc::ui {

class PolarDeviationPlot;

/// What goes into a circular-test PDF report besides the plot.
struct CircularReportContent {
    QString title;
    QString machine;               ///< profile name
    QList<CircularReportEntry> entries;
    QString calibrationSummary;    ///< plain text, may be empty
};

/// Write an A4 PDF with Qt's own writer: the polar plot (vector), the figures table, the test
/// conditions and the calibration summary. Fails with a message when the file cannot be written.
std::expected<void, QString> writeCircularReportPdf(const QString& path, PolarDeviationPlot& plot,
                                                    const CircularReportContent& content);
/// The same report as bytes (for a save that stages its files, storage::StagedFiles).
std::expected<QByteArray, QString> makeCircularReportPdf(PolarDeviationPlot& plot, const CircularReportContent& content);

} // namespace hc::ui
