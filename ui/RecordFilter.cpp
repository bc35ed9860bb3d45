#include "ui/RecordFilter.h"

#include "ui/RecordTableModel.h"

#include <QDateTime>

namespace hc::ui {

void RecordFilterProxy::setMachine(const QString& machine)
{
    if (machine == m_machine)
        return;
    m_machine = machine;
    invalidateFilter();
}

void RecordFilterProxy::setDateRange(std::optional<QDate> from, std::optional<QDate> to)
{
    m_from = from;
    m_to = to;
    invalidateFilter();
}

bool RecordFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const QAbstractItemModel* model = sourceModel();
    if (!m_machine.isEmpty() && m_machineColumn >= 0
        && model->index(sourceRow, m_machineColumn, sourceParent).data(Qt::DisplayRole).toString() != m_machine)
        return false;
    if ((m_from || m_to) && m_dateColumn >= 0) {
        const QDate day = model->index(sourceRow, m_dateColumn, sourceParent).data(kSortRole).toDateTime().toLocalTime().date();
        if ((m_from && day < *m_from) || (m_to && day > *m_to))
            return false;
    }
    return QSortFilterProxyModel::filterAcceptsRow(sourceRow, sourceParent);
}

} // namespace hc::ui
