#pragma once

#include <QAbstractTableModel>
#include <QList>
#include <QString>
#include <QVariant>

#include <functional>

namespace hc::ui {

/// Role carrying a column's sort key (numbers sort as numbers, dates as dates).
inline constexpr int kSortRole = Qt::UserRole + 1;

/// A table over a list of value structs (storage records): each column names its header, the
/// text shown (with units) and the key it sorts by.
template <class Record>
class RecordTableModel final : public QAbstractTableModel {
public:
    struct Column {
        QString header;
        std::function<QString(const Record&)> text;
        std::function<QVariant(const Record&)> sortKey; ///< empty: sort by the text
        Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignVCenter;
    };

    explicit RecordTableModel(QList<Column> columns, QObject* parent = nullptr)
        : QAbstractTableModel(parent), m_columns(std::move(columns))
    {
    }

    void setRecords(QList<Record> records)
    {
        beginResetModel();
        m_records = std::move(records);
        endResetModel();
    }
    const QList<Record>& records() const { return m_records; }
    const Record& record(int row) const { return m_records.at(row); }

    int rowCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : int(m_records.size()); }
    int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : int(m_columns.size()); }

    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override
    {
        if (!index.isValid() || index.row() >= m_records.size() || index.column() >= m_columns.size())
            return {};
        const Column& c = m_columns[index.column()];
        const Record& r = m_records[index.row()];
        switch (role) {
        case Qt::DisplayRole:
        case Qt::ToolTipRole:
            return c.text(r);
        case kSortRole:
            return c.sortKey ? c.sortKey(r) : QVariant(c.text(r));
        case Qt::TextAlignmentRole:
            return QVariant::fromValue(c.alignment);
        default:
            return {};
        }
    }

    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override
    {
        if (role != Qt::DisplayRole)
            return {};
        if (orientation == Qt::Horizontal)
            return section >= 0 && section < m_columns.size() ? QVariant(m_columns[section].header) : QVariant();
        return section + 1;
    }

private:
    QList<Column> m_columns;
    QList<Record> m_records;
};

} // namespace hc::ui
