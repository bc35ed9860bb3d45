#include "ui/report/ReportLayout.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPdfWriter>

#include <qcustomplot.h>

#include <algorithm>
#include <climits>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
struct ReportLayoutText {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::ReportLayout)
};
const QColor kWarning(176, 0, 32);
} // namespace

ReportLayout::ReportLayout(QPdfWriter& writer, QCPPainter& painter, QString footer, int totalPages)
    : m_writer(writer), m_painter(painter), m_footer(std::move(footer)), m_total(totalPages)
{
    const QRect page = m_painter.viewport();
    m_width = page.width();
    m_height = page.height() - pixels(10);
}

int ReportLayout::pixels(double mm) const { return int(mm * m_width / 180.0); }

void ReportLayout::setFont(double points, bool bold)
{
    QFont f(u"DejaVu Sans"_s);
    f.setPointSizeF(points);
    f.setBold(bold);
    m_painter.setFont(f);
}

int ReportLayout::textHeight(const QString& text, int width) const
{
    return QFontMetrics(m_painter.font(), &m_writer).boundingRect(QRect(0, 0, width, INT_MAX), Qt::TextWordWrap, text).height();
}

void ReportLayout::ensure(int height)
{
    if (m_y > 0 && m_y + height > m_height)
        newPage();
}

void ReportLayout::drawFooter()
{
    m_painter.save();
    setFont(8, false);
    m_painter.setPen(QColor(90, 90, 90));
    const int top = m_height + pixels(4);
    const int h = pixels(6);
    m_painter.drawLine(QLineF(0, top, m_width, top));
    m_painter.drawText(QRect(0, top + pixels(1), m_width, h), Qt::AlignLeft | Qt::AlignVCenter, m_footer);
    const QString number = m_total > 0 ? ReportLayoutText::tr("page %1 of %2").arg(m_page).arg(m_total)
                                       : ReportLayoutText::tr("page %1").arg(m_page);
    m_painter.drawText(QRect(0, top + pixels(1), m_width, h), Qt::AlignRight | Qt::AlignVCenter, number);
    m_painter.restore();
}

void ReportLayout::newPage()
{
    drawFooter();
    m_writer.newPage();
    ++m_page;
    m_y = 0;
}

int ReportLayout::finish()
{
    drawFooter();
    return m_page;
}

void ReportLayout::space(double mm) { m_y += pixels(mm); }

void ReportLayout::keep(double mm) { ensure(pixels(mm)); }

void ReportLayout::title(const QString& text, const QString& subtitle)
{
    setFont(17, true);
    m_painter.setPen(Qt::black);
    int h = textHeight(text, m_width);
    m_painter.drawText(QRect(0, m_y, m_width, h), Qt::AlignLeft | Qt::TextWordWrap, text);
    m_y += h;
    setFont(9, false);
    h = textHeight(subtitle, m_width);
    m_painter.drawText(QRect(0, m_y, m_width, h), Qt::AlignLeft | Qt::TextWordWrap, subtitle);
    m_y += h + pixels(4);
}

void ReportLayout::heading(const QString& text, double keepMm)
{
    setFont(12, true);
    const int h = textHeight(text, m_width);
    ensure(h + pixels(keepMm));
    if (m_y > 0)
        m_y += pixels(3);
    m_painter.setPen(QColor(20, 60, 120));
    m_painter.drawText(QRect(0, m_y, m_width, h), Qt::AlignLeft | Qt::TextWordWrap, text);
    m_y += h + pixels(1.5);
    m_painter.setPen(Qt::black);
}

void ReportLayout::paragraph(const QString& text, const QColor& colour, bool bold)
{
    setFont(9, bold);
    const int h = textHeight(text, m_width);
    ensure(h);
    m_painter.setPen(colour);
    m_painter.drawText(QRect(0, m_y, m_width, h), Qt::AlignLeft | Qt::TextWordWrap, text);
    m_painter.setPen(Qt::black);
    m_y += h + pixels(1.5);
}

void ReportLayout::facts(const QList<QPair<QString, QString>>& facts)
{
    ReportTable t;
    t.widths = {0.34, 0.66};
    for (const auto& [name, value] : facts)
        t.rows.append({name, value});
    table(t);
}

void ReportLayout::table(const ReportTable& t)
{
    const int columns = int(t.widths.size());
    QList<int> x{0}, w;
    for (int c = 0; c < columns; ++c) {
        w << int(t.widths[c] * m_width);
        x << x.back() + w.back();
    }
    const int pad = pixels(1);
    auto rowHeight = [&](const QStringList& cells) {
        int h = 0;
        for (int c = 0; c < columns && c < cells.size(); ++c)
            h = std::max(h, textHeight(cells[c], w[c] - 2 * pad));
        return h + 2 * pad;
    };
    auto drawRow = [&](const QStringList& cells, int h) {
        for (int c = 0; c < columns && c < cells.size(); ++c) {
            const bool right = c < t.rightAligned.size() && t.rightAligned[c];
            m_painter.drawText(QRect(x[c] + pad, m_y + pad, w[c] - 2 * pad, h - 2 * pad),
                               (right ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop | Qt::TextWordWrap, cells[c]);
        }
        m_y += h;
    };
    auto header = [&]() {
        if (t.headers.isEmpty())
            return;
        setFont(8.5, true);
        const int h = rowHeight(t.headers);
        drawRow(t.headers, h);
        m_painter.drawLine(QLineF(0, m_y, m_width, m_y));
    };
    setFont(8.5, true);
    const int headerHeight = t.headers.isEmpty() ? 0 : rowHeight(t.headers);
    setFont(8.5, false);
    ensure(headerHeight + (t.rows.isEmpty() ? 0 : rowHeight(t.rows.front())));
    header();
    for (int r = 0; r < t.rows.size(); ++r) {
        setFont(8.5, false);
        const int h = rowHeight(t.rows[r]);
        if (m_y + h > m_height) {
            newPage();
            header();
            setFont(8.5, false);
        }
        if (r % 2 == 1)
            m_painter.fillRect(QRect(0, m_y, m_width, h), QColor(242, 242, 242));
        const bool marked = r < t.marked.size() && t.marked[r];
        m_painter.setPen(marked ? kWarning : QColor(Qt::black));
        drawRow(t.rows[r], h);
    }
    m_painter.setPen(Qt::black);
    m_y += pixels(2);
}

void ReportLayout::drawing(double heightMm, const std::function<void(QCPPainter&, const QRectF&)>& draw)
{
    const int h = pixels(heightMm);
    ensure(h);
    draw(m_painter, QRectF(0, m_y, m_width, h));
    m_y += h + pixels(2);
}

} // namespace hc::ui
