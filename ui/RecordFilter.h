#pragma once

#include <QDate>
#include <QSortFilterProxyModel>

#include <optional>

namespace hc::ui {

/// The list pages' filter (issue 12): the text filter of QSortFilterProxyModel (any column), and
/// optionally a machine (the exact text of the machine column) and a date range (the date
/// column's kSortRole, a QDateTime, in local days, both ends included).
class RecordFilterProxy final : public QSortFilterProxyModel {
    Q_OBJECT
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setMachineColumn(int column) { m_machineColumn = column; }
    void setDateColumn(int column) { m_dateColumn = column; }
    /// Empty: every machine.
    void setMachine(const QString& machine);
    void setDateRange(std::optional<QDate> from, std::optional<QDate> to);
    const QString& machine() const { return m_machine; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    int m_machineColumn = -1, m_dateColumn = -1;
    QString m_machine;
    std::optional<QDate> m_from, m_to;
};

} // namespace hc::ui
