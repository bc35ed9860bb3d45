#include "ui/CircularFiguresModel.h"
#include "storage/DateText.h"

#include <QCoreApplication>
#include <QLocale>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

QString micrometres(double um)
{
    return QCoreApplication::translate("hc::ui::CircularFiguresModel", "%1 µm").arg(QLocale().toString(um, 'f', 2));
}

CircularFiguresModel::CircularFiguresModel(QObject* parent) : QAbstractTableModel(parent) {}

void CircularFiguresModel::setEntries(const QList<CircularReportEntry>& entries)
{
    beginResetModel();
    m_entries = entries;
    endResetModel();
}

int CircularFiguresModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : RowCount; }
int CircularFiguresModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(m_entries.size()); }

QString CircularFiguresModel::rowName(int row)
{
    switch (row) {
    case FMax: return tr("Radial deviation F max");
    case FMin: return tr("Radial deviation F min");
    case GCcw: return tr("Circular deviation G, CCW");
    case GCw: return tr("Circular deviation G, CW");
    case GBidirectional: return tr("Bi-directional G(b)");
    case MinimumZoneG: return tr("Minimum-zone G");
    case Hysteresis: return tr("Circular hysteresis H");
    case CentreOffsetX: return tr("Centre offset, first axis");
    case CentreOffsetY: return tr("Centre offset, second axis");
    case Radius: return tr("Radius");
    case Plane: return tr("Plane");
    case Centre: return tr("Centre");
    case Feed: return tr("Feed");
    case Samples: return tr("Samples");
    case Mode: return tr("Mode");
    case Date: return tr("Date");
    case Instrument: return tr("Instrument");
    case Temperature: return tr("Temperature");
    default: return {};
    }
}

namespace {
const solver::DirectionFigures* directionFigures(const solver::CircularAnalysis& a, model::Direction d)
{
    for (const auto& f : a.directions)
        if (f.direction == d)
            return &f;
    return nullptr;
}
} // namespace

QString CircularFiguresModel::cellText(int row, int column) const
{
    if (column < 0 || column >= m_entries.size())
        return {};
    const CircularReportEntry& e = m_entries[column];
    const solver::CircularAnalysis& a = e.analysis;
    const model::CircularTrace& t = e.record.trace;
    const QLocale locale;
    switch (row) {
    case FMax: return micrometres(a.F_max_um);
    case FMin: return micrometres(a.F_min_um);
    case GCcw:
    case GCw: {
        const auto* f = directionFigures(a, row == GCcw ? model::Direction::Ccw : model::Direction::Cw);
        return f ? micrometres(f->G_um) : tr("not measured");
    }
    case GBidirectional: return a.directions.size() > 1 ? micrometres(a.G_bidirectional_um) : tr("one direction only");
    case MinimumZoneG: return micrometres(a.minimumZoneG_um);
    case Hysteresis: return a.directions.size() > 1 ? micrometres(a.hysteresis_um) : tr("one direction only");
    case CentreOffsetX: return micrometres(a.centreOffsetUm.x());
    case CentreOffsetY: return micrometres(a.centreOffsetUm.y());
    case Radius: return tr("%1 mm").arg(locale.toString(t.radius, 'f', 3));
    case Plane: return QString::fromLatin1(model::planeName(t.plane));
    case Centre:
        return tr("(%1, %2, %3) mm")
            .arg(locale.toString(t.centre.x(), 'f', 1), locale.toString(t.centre.y(), 'f', 1), locale.toString(t.centre.z(), 'f', 1));
    case Feed: return t.feed ? tr("%1 mm/min").arg(locale.toString(*t.feed, 'f', 0)) : tr("not recorded");
    case Samples: {
        QStringList parts;
        for (const auto& f : a.directions)
            parts << tr("%1 %2 (%3°)")
                         .arg(f.direction == model::Direction::Ccw ? tr("CCW") : tr("CW"))
                         .arg(f.samples)
                         .arg(locale.toString(f.spanDeg, 'f', 0));
        return parts.join(u" · "_s);
    }
    case Mode: {
        const QString& m = e.record.mode;
        if (m == u"actuators")
            return tr("simulated, actuators commanded");
        if (m == u"central-leg")
            return tr("simulated, central-leg servo");
        if (m == u"measured")
            return tr("measured");
        return m.isEmpty() ? tr("not recorded") : m;
    }
    case Date: return e.record.created.isValid() ? storage::displayTime(e.record.created, locale) : tr("not recorded");
    case Instrument: return e.record.instrument.isEmpty() ? tr("not recorded") : e.record.instrument;
    case Temperature: return e.record.temperatureC ? tr("%1 °C").arg(locale.toString(*e.record.temperatureC, 'f', 1)) : tr("not recorded");
    default: return {};
    }
}

QVariant CircularFiguresModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= RowCount || index.column() >= m_entries.size())
        return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
        return cellText(index.row(), index.column());
    if (role == Qt::TextAlignmentRole)
        return index.row() <= CentreOffsetY ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    return {};
}

QVariant CircularFiguresModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return rowName(section);
    if (section >= 0 && section < m_entries.size())
        return m_entries[section].record.label;
    return {};
}

} // namespace hc::ui
