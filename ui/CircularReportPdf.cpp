#include "ui/CircularReportPdf.h"

#include "ui/DiagnosticsModel.h"
#include "ui/VerdictModel.h"

#include "ui/PolarDeviationPlot.h"

#include "storage/AtomicFile.h"
#include "storage/DateText.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QBuffer>

#include <qcustomplot.h>
#include <QPdfWriter>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
/// The report's own translation context (lupdate reads it from the macro).
struct CircularReportPdfText {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::CircularReportPdf)
};
} // namespace

std::expected<void, QString> writeCircularReportPdf(const QString& path, PolarDeviationPlot& plot,
                                                    const CircularReportContent& content)
{
    // Made in memory, then written as every output is (storage::writeFileAtomically): every write
    // checked, renamed over `path` only when complete, so an existing report survives a failed
    // export (a full disk) and nobody sees a half-written one. A folder, FIFO or device is
    // refused before anything is made.
    if (const auto target = storage::checkOutputTarget(path); !target)
        return std::unexpected(CircularReportPdfText::tr("cannot write the PDF report '%1': %2").arg(QDir::toNativeSeparators(path), target.error().message));
    auto bytes = makeCircularReportPdf(plot, content);
    if (!bytes)
        return std::unexpected(bytes.error());
    if (const auto written = storage::writeFileAtomically(path, *bytes); !written)
        return std::unexpected(CircularReportPdfText::tr("cannot write the PDF report '%1': %2").arg(QDir::toNativeSeparators(path), written.error().message));
    return {};
}

std::expected<QByteArray, QString> makeCircularReportPdf(PolarDeviationPlot& plot, const CircularReportContent& content)
{
    QBuffer file;
    if (!file.open(QIODevice::WriteOnly))
        return std::unexpected(CircularReportPdfText::tr("cannot make the PDF report: %1").arg(file.errorString()));
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    // 96 dpi: QCustomPlot lays out its fonts for screen resolution (as its own savePdf does);
    // the output is vector graphics either way.
    writer.setResolution(96);
    writer.setTitle(content.title);
    writer.setCreator(u"HybridCal "_s + QStringLiteral(HYBRIDCAL_VERSION));

    QCPPainter painter;
    if (!painter.begin(&writer))
        return std::unexpected(CircularReportPdfText::tr("cannot make the PDF report: the PDF writer did not start"));

    const QRect page = painter.viewport();
    const double px = page.width() / 180.0; // device pixels per mm of the printable width
    int y = 0;
    auto font = [&](double pt, bool bold) {
        QFont f(u"DejaVu Sans"_s);
        f.setPointSizeF(pt);
        f.setBold(bold);
        painter.setFont(f);
        return QFontMetrics(f, &writer).height();
    };

    int h = font(16, true);
    painter.drawText(QRect(0, y, page.width(), h), Qt::AlignLeft, content.title);
    y += h;
    h = font(9, false);
    painter.drawText(QRect(0, y, page.width(), h), Qt::AlignLeft,
                     CircularReportPdfText::tr("Machine: %1 · generated %2 · ISO 230-4 circular test")
                         .arg(content.machine.isEmpty() ? CircularReportPdfText::tr("not named") : content.machine,
                              storage::displayTime(QDateTime::currentDateTimeUtc())));
    y += h + int(3 * px);

    const int plotHeight = int(120 * px);
    plot.render(painter, QRectF(0, y, page.width(), plotHeight));
    y += plotHeight + int(4 * px);

    // Figures and conditions table: one column per test.
    CircularFiguresModel model;
    model.setEntries(content.entries);
    const int columns = model.columnCount();
    const int nameWidth = int(62 * px);
    const int columnWidth = columns > 0 ? (page.width() - nameWidth) / columns : 0;
    h = font(10, true);
    const int rowHeight = int(h * 1.25);
    painter.drawText(QRect(0, y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, CircularReportPdfText::tr("Figure / condition"));
    for (int c = 0; c < columns; ++c)
        painter.drawText(QRect(nameWidth + c * columnWidth, y, columnWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                         model.headerData(c, Qt::Horizontal).toString());
    y += rowHeight;
    painter.drawLine(QLineF(0, y, page.width(), y));
    font(9, false);
    for (int r = 0; r < model.rowCount(); ++r) {
        if (r % 2 == 1)
            painter.fillRect(QRect(0, y, page.width(), rowHeight), QColor(242, 242, 242));
        painter.drawText(QRect(int(px), y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, CircularFiguresModel::rowName(r));
        for (int c = 0; c < columns; ++c)
            painter.drawText(QRect(nameWidth + c * columnWidth, y, columnWidth - int(px), rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                             model.cellText(r, c));
        y += rowHeight;
    }

    // Verdicts against the profile's tolerances (only when a limit is set): the same columns,
    // each cell's text saying pass / FAIL / unknown, its background the same in colour.
    VerdictModel verdicts;
    verdicts.setEntries(content.entries);
    if (verdicts.hasVerdicts()) {
        y += int(4 * px);
        h = font(10, true);
        if (y + (verdicts.rowCount() + 2) * rowHeight > page.height()) {
            writer.newPage();
            y = 0;
        }
        painter.drawText(QRect(0, y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, CircularReportPdfText::tr("Tolerances"));
        for (int c = 0; c < columns; ++c)
            painter.drawText(QRect(nameWidth + c * columnWidth, y, columnWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                             verdicts.headerData(c, Qt::Horizontal).toString());
        y += rowHeight;
        painter.drawLine(QLineF(0, y, page.width(), y));
        for (int r = 0; r < verdicts.rowCount(); ++r) {
            font(9, r == 0);
            painter.drawText(QRect(int(px), y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, verdicts.rowName(r));
            for (int c = 0; c < columns; ++c) {
                const QRect cell(nameWidth + c * columnWidth, y, columnWidth - int(px), rowHeight);
                if (const QColor colour = verdictColour(verdicts.cellState(r, c)); colour.isValid())
                    painter.fillRect(cell, colour);
                painter.drawText(cell.adjusted(int(px / 2), 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, verdicts.cellText(r, c));
            }
            y += rowHeight;
        }
        font(9, false);
    }

    // Diagnostics table (diagnostics.md): the same columns, on a new page when it does not fit.
    {
        DiagnosticsModel diagnostics;
        diagnostics.setEntries(content.entries);
        y += int(4 * px);
        h = font(10, true);
        if (y + (diagnostics.rowCount() + 2) * rowHeight > page.height()) {
            writer.newPage();
            y = 0;
        }
        painter.drawText(QRect(0, y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, CircularReportPdfText::tr("Diagnostics (1σ)"));
        for (int c = 0; c < columns; ++c)
            painter.drawText(QRect(nameWidth + c * columnWidth, y, columnWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                             diagnostics.headerData(c, Qt::Horizontal).toString());
        y += rowHeight;
        painter.drawLine(QLineF(0, y, page.width(), y));
        font(9, false);
        for (int r = 0; r < diagnostics.rowCount(); ++r) {
            if (r % 2 == 1)
                painter.fillRect(QRect(0, y, page.width(), rowHeight), QColor(242, 242, 242));
            painter.drawText(QRect(int(px), y, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, diagnostics.rowName(r));
            for (int c = 0; c < columns; ++c)
                painter.drawText(QRect(nameWidth + c * columnWidth, y, columnWidth - int(px), rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                                 diagnostics.cellText(r, c));
            y += rowHeight;
        }
    }

    if (!content.calibrationSummary.isEmpty()) {
        y += int(4 * px);
        h = font(11, true);
        if (y + 4 * h > page.height()) {
            writer.newPage();
            y = 0;
        }
        painter.drawText(QRect(0, y, page.width(), h), Qt::AlignLeft, CircularReportPdfText::tr("Calibration summary"));
        y += h;
        font(9, false);
        const QRect box(0, y, page.width(), page.height() - y);
        painter.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, content.calibrationSummary);
    }
    if (!painter.end())
        return std::unexpected(CircularReportPdfText::tr("the PDF report could not be completed"));
    if (file.data().isEmpty())
        return std::unexpected(CircularReportPdfText::tr("the PDF report could not be made (it came out empty)"));
    return file.data();
}

} // namespace hc::ui
