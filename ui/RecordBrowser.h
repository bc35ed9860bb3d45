#pragma once

#include <QWidget>

class QAbstractItemModel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;
class QSplitter;

namespace hc::ui {

/// A filterable, sortable table with a detail pane beside it: the layout of every list page of
/// the main window.
class RecordBrowser final : public QWidget {
    Q_OBJECT
public:
    RecordBrowser(QAbstractItemModel* model, QWidget* detail, QWidget* parent = nullptr);

    QTableView* table() const { return m_table; }
    QLineEdit* filterEdit() const { return m_filter; }
    QSortFilterProxyModel* proxy() const { return m_proxy; }
    /// Source row of the current selection, −1 when none.
    int currentSourceRow() const;
    QList<int> selectedSourceRows() const;
    void selectSourceRow(int row);
    /// Widths of the table and the detail pane.
    void setPaneSizes(int table, int detail);

signals:
    void currentRowChanged(int sourceRow);

private:
    QLineEdit* m_filter = nullptr;
    QTableView* m_table = nullptr;
    QSortFilterProxyModel* m_proxy = nullptr;
    QSplitter* m_splitter = nullptr;
};

} // namespace hc::ui
