#include "ui/Icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

const QColor kInk(0x2b, 0x4a, 0x6f);
const QColor kAccent(0xd6, 0x27, 0x28);

QPixmap draw(IconKind kind, int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 32.0, size / 32.0);
    QPen ink(kInk, 2.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    p.setPen(ink);
    switch (kind) {
    case IconKind::OpenDatabase:
        p.setBrush(QColor(0xdd, 0xe6, 0xf0));
        p.drawEllipse(QRectF(6, 4, 20, 7));
        p.drawLine(QPointF(6, 7.5), QPointF(6, 24.5));
        p.drawLine(QPointF(26, 7.5), QPointF(26, 24.5));
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(6, 13, 20, 7), 180 * 16, 180 * 16);
        p.drawArc(QRectF(6, 21, 20, 7), 180 * 16, 180 * 16);
        break;
    case IconKind::ImportSession:
    case IconKind::ImportTrace: {
        p.drawLine(QPointF(16, 3), QPointF(16, 19));
        p.drawPolyline(QPolygonF({QPointF(10, 13), QPointF(16, 19), QPointF(22, 13)}));
        p.drawPolyline(QPolygonF({QPointF(5, 20), QPointF(5, 28), QPointF(27, 28), QPointF(27, 20)}));
        if (kind == IconKind::ImportTrace) {
            p.setPen(QPen(kAccent, 2.0));
            p.drawEllipse(QRectF(20, 2, 10, 10));
        }
        break;
    }
    case IconKind::Calibrate:
        // A ball-bar: centre ball, bar, tool ball, and the measured circle.
        p.setPen(QPen(kInk, 1.6, Qt::DashLine));
        p.drawEllipse(QRectF(4, 4, 24, 24));
        p.setPen(ink);
        p.drawLine(QPointF(16, 16), QPointF(24.5, 7.5));
        p.setBrush(kInk);
        p.drawEllipse(QPointF(16, 16), 3.2, 3.2);
        p.setBrush(kAccent);
        p.setPen(QPen(kAccent, 1));
        p.drawEllipse(QPointF(24.5, 7.5), 3.2, 3.2);
        break;
    case IconKind::Reload: {
        p.drawArc(QRectF(6, 6, 20, 20), 60 * 16, 280 * 16);
        p.setBrush(kInk);
        p.drawPolygon(QPolygonF({QPointF(18, 2.5), QPointF(24, 7), QPointF(17.5, 10.5)}));
        break;
    }
    case IconKind::ExportPng:
    case IconKind::ExportPdf: {
        p.setBrush(Qt::white);
        p.drawPolygon(QPolygonF({QPointF(7, 3), QPointF(20, 3), QPointF(26, 9), QPointF(26, 29), QPointF(7, 29)}));
        p.setPen(QPen(kAccent, 2.0));
        p.setBrush(Qt::NoBrush);
        if (kind == IconKind::ExportPng) {
            p.drawEllipse(QRectF(10, 12, 12, 12));
        } else {
            QFont f = p.font();
            f.setPixelSize(9);
            f.setBold(true);
            p.setFont(f);
            p.drawText(QRectF(7, 13, 19, 12), Qt::AlignCenter, u"PDF"_s);
        }
        break;
    }
    case IconKind::Application: {
        p.setPen(Qt::NoPen);
        p.setBrush(kInk);
        p.drawRoundedRect(QRectF(1, 1, 30, 30), 6, 6);
        p.setPen(QPen(Qt::white, 1.2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QRectF(6, 6, 20, 20));
        QPainterPath trace;
        for (int k = 0; k <= 72; ++k) {
            const double a = k * 5.0 * 3.14159265358979 / 180.0;
            const double r = 8.5 + 1.6 * std::cos(2 * a);
            const QPointF pt(16 + r * std::cos(a), 16 - r * std::sin(a));
            k == 0 ? trace.moveTo(pt) : trace.lineTo(pt);
        }
        p.setPen(QPen(QColor(0xff, 0x8a, 0x80), 2.0));
        p.drawPath(trace);
        break;
    }
    }
    return pixmap;
}

const char* themeName(IconKind kind)
{
    switch (kind) {
    case IconKind::OpenDatabase: return "document-open";
    case IconKind::ImportSession: return "document-import";
    case IconKind::ImportTrace: return "document-import";
    case IconKind::Calibrate: return "system-run";
    case IconKind::Reload: return "view-refresh";
    case IconKind::ExportPng: return "image-x-generic";
    case IconKind::ExportPdf: return "document-export";
    case IconKind::Application: return "";
    }
    return "";
}

} // namespace

QIcon workstationIcon(IconKind kind)
{
    const QString name = QString::fromLatin1(themeName(kind));
    if (!name.isEmpty() && QIcon::hasThemeIcon(name))
        return QIcon::fromTheme(name);
    QIcon icon;
    for (int size : {16, 22, 24, 32, 48, 64})
        icon.addPixmap(draw(kind, size));
    return icon;
}

} // namespace hc::ui
