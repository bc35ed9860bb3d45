#pragma once

#include <QWidget>

class QAbstractItemModel;
class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;
class QSplitter;

namespace hc::ui {

class RecordFilterProxy;

/// A filterable, sortable table with a detail pane beside it: the layout of every list page of
/// the main window. Below the table it counts the records, as the models hold them: all of
/// them, or the rows the filter lets through of all of them.
class RecordBrowser final : public QWidget {
    Q_OBJECT
public:
    RecordBrowser(QAbstractItemModel* model, QWidget* detail, QWidget* parent = nullptr);

    QTableView* table() const { return m_table; }
    QLineEdit* filterEdit() const { return m_filter; }
    QSortFilterProxyModel* proxy() const;
    RecordFilterProxy* filterProxy() const { return m_proxy; }
    /// Filter by machine (the exact text of `machineColumn`, chosen from those listed) and by a
    /// date range of `dateColumn`, beside the text filter. Call once; the machine list follows
    /// the model.
    void enableMachineAndDateFilters(int machineColumn, int dateColumn);
    QComboBox* machineFilter() const { return m_machine; }
    QCheckBox* dateFilter() const { return m_dated; }
    QDateEdit* fromDate() const { return m_from; }
    QDateEdit* toDate() const { return m_to; }
    /// Source row of the current selection, −1 when none.
    int currentSourceRow() const;
    QList<int> selectedSourceRows() const;
    void selectSourceRow(int row);
    /// Widths of the table and the detail pane.
    void setPaneSizes(int table, int detail);
    /// What is counted, e.g. "Machine profiles" (translated by the page).
    void setCountCaption(const QString& caption);
    QLabel* countLabel() const { return m_count; }
    /// What an empty list shows instead of an empty table: what to do first (rich text,
    /// translated by the page). Shown while the model holds no record at all.
    void setEmptyText(const QString& text);
    QLabel* emptyLabel() const { return m_empty; }

signals:
    void currentRowChanged(int sourceRow);

private:
    void updateCount();

    QString m_caption;
    QLineEdit* m_filter = nullptr;
    QLabel* m_count = nullptr;
    QLabel* m_empty = nullptr;
    QTableView* m_table = nullptr;
    RecordFilterProxy* m_proxy = nullptr;
    QWidget* m_filters = nullptr;
    QComboBox* m_machine = nullptr;
    QCheckBox* m_dated = nullptr;
    QDateEdit* m_from = nullptr;
    QDateEdit* m_to = nullptr;
    int m_machineColumn = -1;
    void updateMachines();
    void applyDates();
    QSplitter* m_splitter = nullptr;
};

} // namespace hc::ui
