#pragma once

// The page flow of the multi-page PDF reports: headings, wrapped paragraphs, tables that continue
// on the next page with their header, drawings, and a footer "page k of n" on every page.

#include <QColor>
#include <QList>
#include <QString>
#include <QStringList>

#include <functional>

class QCPPainter;
class QPdfWriter;
class QRectF;

namespace hc::ui {

struct ReportTable {
    QStringList headers;
    QList<double> widths;             ///< fractions of the page width, one per column
    QList<QStringList> rows;
    QList<bool> marked;               ///< rows printed in the warning colour (may be shorter)
    QList<bool> rightAligned;         ///< per column (may be shorter)
};

class ReportLayout final {
public:
    /// `totalPages` 0: not known yet (a counting pass).
    ReportLayout(QPdfWriter& writer, QCPPainter& painter, QString footer, int totalPages);

    void title(const QString& text, const QString& subtitle);
    /// A section heading; it starts a new page unless `keepMm` more fit below it.
    void heading(const QString& text, double keepMm = 30);
    void paragraph(const QString& text, const QColor& colour = Qt::black, bool bold = false);
    /// Two columns, name: value.
    void facts(const QList<QPair<QString, QString>>& facts);
    void table(const ReportTable& table);
    /// `draw` paints into a rectangle of the full width and `heightMm`.
    void drawing(double heightMm, const std::function<void(QCPPainter&, const QRectF&)>& draw);
    void space(double mm);
    /// Start a new page unless `mm` more fit on this one (keeps a caption with its drawing).
    void keep(double mm);
    void newPage();
    /// Ends the last page (its footer); returns the number of pages.
    int finish();

    int width() const { return m_width; }
    int pixels(double mm) const;

private:
    void ensure(int height);
    void drawFooter();
    void setFont(double points, bool bold);
    int textHeight(const QString& text, int width) const;

    QPdfWriter& m_writer;
    QCPPainter& m_painter;
    QString m_footer;
    int m_total = 0;
    int m_page = 1;
    int m_y = 0;
    int m_width = 0;
    int m_height = 0; ///< usable height above the footer
};

} // namespace hc::ui
