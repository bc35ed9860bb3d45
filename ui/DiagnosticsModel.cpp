#include "ui/DiagnosticsModel.h"

#include <cmath>

#include <QLocale>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

QString displayAxisName(const std::string& name)
{
    QString n = QString::fromStdString(name);
    n.replace(u"theta"_s, u"θ"_s);
    return n;
}

} // namespace

DiagnosticsModel::DiagnosticsModel(QObject* parent) : QAbstractTableModel(parent) {}

void DiagnosticsModel::setEntries(const QList<CircularReportEntry>& entries)
{
    beginResetModel();
    m_entries = entries;
    m_axisNames = {};
    for (const CircularReportEntry& e : m_entries) {
        if (!e.diagnostics)
            continue;
        for (std::size_t a = 0; a < 5; ++a) {
            const QString name = displayAxisName(e.diagnostics->axes[a].name);
            if (m_axisNames[a].isEmpty())
                m_axisNames[a] = name;
            else if (!m_axisNames[a].split(u" / "_s).contains(name))
                m_axisNames[a] += u" / "_s + name;
        }
    }
    for (std::size_t a = 0; a < 5; ++a)
        if (m_axisNames[a].isEmpty())
            m_axisNames[a] = tr("axis %1").arg(a + 1);
    endResetModel();
}

int DiagnosticsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : PlaneRowCount + 5 * AxisFigureCount; }
int DiagnosticsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(m_entries.size()); }

QString DiagnosticsModel::rowName(int row) const { return name(row, false); }
QString DiagnosticsModel::shortRowName(int row) const { return name(row, true); }

QString DiagnosticsModel::name(int row, bool compact) const
{
    // Each row's full name and the short one of the compact table, side by side.
    switch (row) {
    case RadiusDeviation: return compact ? tr("Radius dev.") : tr("Radius deviation");
    case CentreOffsetX: return compact ? tr("Centre offset 1") : tr("Centre offset, first axis");
    case CentreOffsetY: return compact ? tr("Centre offset 2") : tr("Centre offset, second axis");
    case Squareness: return tr("Squareness");
    case ScaleMismatch: return compact ? tr("Scale") : tr("Scale mismatch");
    case BacklashX: return compact ? tr("Backlash 1") : tr("Backlash, first axis");
    case BacklashY: return compact ? tr("Backlash 2") : tr("Backlash, second axis");
    case ServoMismatch: return compact ? tr("Servo") : tr("Servo mismatch");
    case ResidualS: return compact ? tr("Fit rms S") : tr("Residual of the axis fit on S (rms)");
    case ResidualD: return compact ? tr("Fit rms D") : tr("Residual of the axis fit on D (rms)");
    default: break;
    }
    const int r = row - PlaneRowCount;
    if (r < 0 || r >= 5 * AxisFigureCount)
        return {};
    const QString& axis = m_axisNames[static_cast<std::size_t>(r / AxisFigureCount)];
    switch (r % AxisFigureCount) {
    case Backlash: return (compact ? tr("Backlash %1") : tr("Backlash of %1")).arg(axis);
    case Lag: return (compact ? tr("Lag %1") : tr("Servo lag of %1 (relative)")).arg(axis);
    default: return (compact ? tr("Cyclic %1") : tr("Cyclic error of %1")).arg(axis);
    }
}

const solver::DiagnosticFigure* DiagnosticsModel::figureAt(int row, int column, QString* unit) const
{
    if (column < 0 || column >= m_entries.size() || !m_entries[column].diagnostics)
        return nullptr;
    const solver::TraceDiagnostics& d = *m_entries[column].diagnostics;
    const solver::PlaneDiagnostics& p = d.plane;
    *unit = tr("µm");
    switch (row) {
    case RadiusDeviation: return &p.radiusDeviationUm;
    case CentreOffsetX: return &p.centreOffsetUm[0];
    case CentreOffsetY: return &p.centreOffsetUm[1];
    case Squareness: *unit = tr("µm/m"); return &p.squarenessUmPerM;
    case ScaleMismatch: *unit = tr("µm/m"); return &p.scaleMismatchUmPerM;
    case BacklashX: return &p.backlashUm[0];
    case BacklashY: return &p.backlashUm[1];
    case ServoMismatch:
        if (p.servoMismatchMs.value || !p.servoMismatchUm.value) {
            *unit = tr("ms");
            return &p.servoMismatchMs;
        }
        return &p.servoMismatchUm; // without a feed: g itself
    default: break;
    }
    const int r = row - PlaneRowCount;
    if (r < 0 || r >= 5 * AxisFigureCount)
        return nullptr;
    const solver::AxisDiagnostics& axis = d.axes[static_cast<std::size_t>(r / AxisFigureCount)];
    switch (r % AxisFigureCount) {
    case Backlash: *unit = axis.angle ? tr("″") : tr("µm"); return &axis.backlash;
    case Lag: *unit = tr("ms"); return &axis.lagMs;
    default: return axis.cyclicApplies ? &axis.cyclicUm : nullptr;
    }
}

bool DiagnosticsModel::isCyclicRow(int row)
{
    const int r = row - PlaneRowCount;
    return r >= 0 && r < 5 * AxisFigureCount && r % AxisFigureCount == Cyclic;
}

QString DiagnosticsModel::valueText(int row, int column, bool withUnit) const
{
    if (column < 0 || column >= m_entries.size())
        return {};
    const CircularReportEntry& e = m_entries[column];
    if (!e.diagnostics)
        return row == 0 ? tr("not diagnosed") : QString();
    const QLocale locale;
    if (row == ResidualS || row == ResidualD) {
        const double v = row == ResidualS ? e.diagnostics->residualRmsSUm : e.diagnostics->residualRmsDUm;
        return withUnit ? tr("%1 µm").arg(locale.toString(v, 'f', 3)) : locale.toString(v, 'f', 3);
    }
    QString unit;
    const solver::DiagnosticFigure* f = figureAt(row, column, &unit);
    if (!f) // an axis without a cyclic term (θ, or central-leg mode): none to show, and why
        return isCyclicRow(row) ? tr("—") : QString();
    if (!f->value)
        return tr("—");
    const bool fine = unit == tr("ms");
    const int decimals = fine ? 3 : 2;
    // A value that rounds to zero is shown as 0, never as "-0.00".
    const double scale = std::pow(10.0, decimals);
    const double shown = std::round(*f->value * scale) / scale;
    const QString value = locale.toString(shown == 0 ? 0.0 : shown, 'f', decimals);
    const QString sigma = locale.toString(f->sigma.value_or(0), 'f', decimals);
    return withUnit ? tr("%1 ± %2 %3").arg(value, sigma, unit) : tr("%1 ± %2").arg(value, sigma);
}

QString DiagnosticsModel::cellText(int row, int column) const { return valueText(row, column, true); }

QString DiagnosticsModel::cellReason(int row, int column) const
{
    if (column < 0 || column >= m_entries.size())
        return {};
    if (!m_entries[column].diagnostics)
        return m_entries[column].diagnosticsError;
    QString unit;
    const solver::DiagnosticFigure* f = figureAt(row, column, &unit);
    if (!f && isCyclicRow(row)) // the same words for every such axis: the notes group them
        return tr("no cyclic error term: only the screw-driven actuators d1, d2, d3 (in actuator mode) have one");
    return f && !f->value ? QString::fromStdString(f->reason) : QString();
}

QStringList DiagnosticsModel::missingNotes() const
{
    // reason -> the rows it empties, each with the tests it holds for
    QList<QString> reasons;
    QList<QList<QPair<int, QStringList>>> rows;
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < m_entries.size(); ++c) {
            if (cellText(r, c) != tr("—"))
                continue;
            const QString why = cellReason(r, c);
            if (why.isEmpty())
                continue;
            qsizetype i = reasons.indexOf(why);
            if (i < 0) {
                reasons.append(why);
                rows.append(QList<QPair<int, QStringList>>());
                i = reasons.size() - 1;
            }
            auto& list = rows[i];
            if (list.isEmpty() || list.last().first != r)
                list.append(qMakePair(r, QStringList()));
            list.last().second << m_entries[c].record.label;
        }
    QStringList notes;
    for (qsizetype i = 0; i < reasons.size(); ++i) {
        QStringList names;
        for (const auto& [row, tests] : rows[i])
            names << (tests.size() == m_entries.size() ? rowName(row) : tr("%1 (%2)").arg(rowName(row), tests.join(u", "_s)));
        notes << tr("%1: %2").arg(names.join(u"; "_s), reasons[i]);
    }
    return notes;
}

void DiagnosticsModel::setCompact(bool compact)
{
    if (compact == m_compact)
        return;
    beginResetModel();
    m_compact = compact;
    endResetModel();
}

QString DiagnosticsModel::commonUnit(int row) const
{
    if (row == ResidualS || row == ResidualD)
        return tr("µm");
    QString common;
    for (int c = 0; c < m_entries.size(); ++c) {
        QString unit;
        const solver::DiagnosticFigure* f = figureAt(row, c, &unit);
        if (!f || !f->value)
            continue;
        if (!common.isEmpty() && common != unit)
            return {};
        common = unit;
    }
    return common;
}

QVariant DiagnosticsModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= m_entries.size())
        return {};
    if (role == Qt::DisplayRole)
        return m_compact ? valueText(index.row(), index.column(), commonUnit(index.row()).isEmpty()) : cellText(index.row(), index.column());
    if (role == Qt::ToolTipRole) {
        const QString why = cellReason(index.row(), index.column());
        return why.isEmpty() ? cellText(index.row(), index.column()) : why;
    }
    if (role == Qt::TextAlignmentRole)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant DiagnosticsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Vertical && role == Qt::ToolTipRole)
        return rowName(section);
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical) {
        if (!m_compact)
            return rowName(section);
        // µm goes without saying (the table's caption says so); another unit is named.
        const QString unit = commonUnit(section);
        return unit.isEmpty() || unit == tr("µm") ? shortRowName(section) : tr("%1 (%2)").arg(shortRowName(section), unit);
    }
    if (section >= 0 && section < m_entries.size())
        return m_entries[section].record.label;
    return {};
}

} // namespace hc::ui
