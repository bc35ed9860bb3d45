#pragma once

#include <QWidget>

class QAbstractItemModel;
class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;
class QSplitter;

namespace hc::ui {

/// A filterable, sortable table with a detail pane beside it: the layout of every list page of
/// the main window. Below the table it counts the records, as the models hold them: all of
/// them, or the rows the filter lets through of all of them.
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
    QSortFilterProxyModel* m_proxy = nullptr;
    QSplitter* m_splitter = nullptr;
};

} // namespace hc::ui
