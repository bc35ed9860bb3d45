#include "ui/VerdictModel.h"

#include <QLocale>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

QString axisName(QString name)
{
    name.replace(u"theta"_s, u"θ"_s);
    return name;
}

/// "backlash of d2" → {"backlash", "d2"}; "G" → {"G", ""}.
std::pair<QString, QString> split(const std::string& figure)
{
    const QString f = QString::fromStdString(figure);
    const qsizetype of = f.indexOf(u" of "_s);
    return of < 0 ? std::pair{f, QString()} : std::pair{f.left(of), f.mid(of + 4)};
}

QString amount(double v, const std::string& figure)
{
    return u"%1 %2"_s.arg(QLocale().toString(v, 'f', 2), verdictUnit(figure));
}

} // namespace

QString verdictStateText(solver::VerdictState state)
{
    switch (state) {
    case solver::VerdictState::Pass: return VerdictModel::tr("pass");
    case solver::VerdictState::Fail: return VerdictModel::tr("FAIL");
    case solver::VerdictState::Unknown: return VerdictModel::tr("unknown");
    case solver::VerdictState::None: break;
    }
    return {};
}

QColor verdictColour(solver::VerdictState state)
{
    switch (state) {
    case solver::VerdictState::Pass: return QColor(0xd4, 0xed, 0xda);
    case solver::VerdictState::Fail: return QColor(0xf8, 0xd0, 0xd0);
    case solver::VerdictState::Unknown: return QColor(0xe8, 0xe8, 0xe8);
    case solver::VerdictState::None: break;
    }
    return {};
}

QString verdictFigureName(const std::string& figure)
{
    const auto [kind, axis] = split(figure);
    if (kind == u"backlash")
        return VerdictModel::tr("Backlash of %1").arg(axisName(axis));
    if (kind == u"lag")
        return VerdictModel::tr("Servo lag of %1 (relative)").arg(axisName(axis));
    if (kind == u"cyclic error")
        return axis.isEmpty() ? VerdictModel::tr("Cyclic error") : VerdictModel::tr("Cyclic error of %1").arg(axisName(axis));
    if (kind == u"G(b)")
        return VerdictModel::tr("G(b), bidirectional");
    if (kind == u"H")
        return VerdictModel::tr("H, hysteresis");
    return kind;
}

QString verdictUnit(const std::string& figure)
{
    const auto [kind, axis] = split(figure);
    if (kind == u"lag")
        return VerdictModel::tr("ms");
    if (kind == u"backlash" && axis.startsWith(u"theta"_s))
        return VerdictModel::tr("arcsec");
    return VerdictModel::tr("µm");
}

QString figureVerdictText(const solver::FigureVerdict& v)
{
    switch (v.state) {
    case solver::VerdictState::Pass: return VerdictModel::tr("pass, margin %1").arg(amount(*v.margin, v.figure));
    case solver::VerdictState::Fail: return VerdictModel::tr("FAIL, %1 over").arg(amount(-*v.margin, v.figure));
    case solver::VerdictState::Unknown: {
        // The reason's head ("no reversal", "no sensitivity"); the tooltip has all of it.
        const QString reason = axisName(QString::fromStdString(v.reason));
        return VerdictModel::tr("unknown: %1").arg(reason.section(u':', 0, 0));
    }
    case solver::VerdictState::None: break;
    }
    return {};
}

QString testVerdictText(const solver::TestVerdict& v)
{
    const auto count = [&](solver::VerdictState s) {
        return int(std::count_if(v.figures.begin(), v.figures.end(), [s](const solver::FigureVerdict& f) { return f.state == s; }));
    };
    const int judged = int(v.figures.size());
    switch (v.overall) {
    case solver::VerdictState::Pass: {
        // The closest call (the smallest margin relative to its limit), in its own unit.
        if (!v.smallestMargin)
            return VerdictModel::tr("pass");
        return VerdictModel::tr("pass (closest: %1, margin %2)").arg(verdictFigureName(v.closestFigure), amount(*v.smallestMargin, v.closestFigure));
    }
    case solver::VerdictState::Fail:
        return VerdictModel::tr("FAIL (%1 of %2 figures over the limit)").arg(count(solver::VerdictState::Fail)).arg(judged);
    case solver::VerdictState::Unknown:
        return VerdictModel::tr("unknown (%1 of %2 figures not seen by the test)").arg(count(solver::VerdictState::Unknown)).arg(judged);
    case solver::VerdictState::None: break;
    }
    return {};
}

VerdictModel::VerdictModel(QObject* parent) : QAbstractTableModel(parent) {}

void VerdictModel::setEntries(const QList<CircularReportEntry>& entries)
{
    beginResetModel();
    m_entries = entries;
    m_figures.clear();
    for (const CircularReportEntry& e : m_entries)
        for (const solver::FigureVerdict& f : e.verdict.figures)
            if (!m_figures.contains(f.figure))
                m_figures.append(f.figure);
    endResetModel();
}

int VerdictModel::rowCount(const QModelIndex& parent) const { return parent.isValid() || m_figures.isEmpty() ? 0 : int(m_figures.size()) + 1; }
int VerdictModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(m_entries.size()); }

QString VerdictModel::rowName(int row) const
{
    if (row == 0)
        return tr("Verdict");
    return row > 0 && row <= m_figures.size() ? verdictFigureName(m_figures[row - 1]) : QString();
}

const solver::FigureVerdict* VerdictModel::figureAt(int row, int column) const
{
    if (row < 1 || row > m_figures.size() || column < 0 || column >= m_entries.size())
        return nullptr;
    for (const solver::FigureVerdict& f : m_entries[column].verdict.figures)
        if (f.figure == m_figures[row - 1])
            return &f;
    return nullptr;
}

solver::VerdictState VerdictModel::cellState(int row, int column) const
{
    if (row == 0)
        return column >= 0 && column < m_entries.size() ? m_entries[column].verdict.overall : solver::VerdictState::None;
    const solver::FigureVerdict* f = figureAt(row, column);
    return f ? f->state : solver::VerdictState::None;
}

QString VerdictModel::cellText(int row, int column) const
{
    if (row == 0) {
        if (column < 0 || column >= m_entries.size())
            return {};
        const solver::TestVerdict& v = m_entries[column].verdict;
        return v.overall == solver::VerdictState::None ? tr("no limit") : testVerdictText(v);
    }
    const solver::FigureVerdict* f = figureAt(row, column);
    return f ? figureVerdictText(*f) : tr("no limit");
}

QVariant VerdictModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const int row = index.row(), column = index.column();
    switch (role) {
    case Qt::DisplayRole: return cellText(row, column);
    case Qt::BackgroundRole: {
        const QColor c = verdictColour(cellState(row, column));
        return c.isValid() ? QVariant(c) : QVariant();
    }
    case Qt::ForegroundRole:
        return cellState(row, column) == solver::VerdictState::None ? QVariant() : QVariant(QColor(Qt::black));
    case Qt::ToolTipRole: {
        const solver::FigureVerdict* f = figureAt(row, column);
        if (!f)
            return cellText(row, column);
        const QString limit = tr("limit %1").arg(amount(f->limit, f->figure));
        return f->value ? tr("%1: %2, %3").arg(verdictFigureName(f->figure), amount(*f->value, f->figure), limit)
                        : tr("%1: %2; the test cannot tell (%3)").arg(verdictFigureName(f->figure), limit, axisName(QString::fromStdString(f->reason)));
    }
    default: return {};
    }
}

QVariant VerdictModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return rowName(section);
    return section >= 0 && section < m_entries.size() ? QVariant(m_entries[section].record.label) : QVariant();
}

} // namespace hc::ui
