#include "ui/RecordBrowser.h"

#include "ui/RecordFilter.h"
#include "ui/RecordTableModel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QGridLayout>
#include <QHBoxLayout>

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

namespace hc::ui {

RecordBrowser::RecordBrowser(QAbstractItemModel* model, QWidget* detail, QWidget* parent)
    : QWidget(parent), m_caption(tr("Records")), m_filter(new QLineEdit(this)), m_count(new QLabel(this)), m_table(new QTableView(this)),
      m_proxy(new RecordFilterProxy(this))
{
    m_proxy->setSourceModel(model);
    m_proxy->setSortRole(kSortRole);
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setFilterKeyColumn(-1);
    m_filter->setPlaceholderText(tr("Filter (any column)…"));
    m_filter->setClearButtonEnabled(true);
    connect(m_filter, &QLineEdit::textChanged, m_proxy, &QSortFilterProxyModel::setFilterFixedString);

    m_table->setModel(m_proxy);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(0, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setAlternatingRowColors(true);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->verticalHeader()->hide();
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex&, const QModelIndex&) { emit currentRowChanged(currentSourceRow()); });
    connect(m_proxy, &QAbstractItemModel::modelReset, this, [this]() { emit currentRowChanged(currentSourceRow()); });
    // The count follows the models: a reload resets them, the filter removes and inserts rows.
    m_count->setObjectName(QStringLiteral("recordCount"));
    m_count->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    connect(m_proxy, &QAbstractItemModel::modelReset, this, &RecordBrowser::updateCount);
    connect(m_proxy, &QAbstractItemModel::rowsInserted, this, &RecordBrowser::updateCount);
    connect(m_proxy, &QAbstractItemModel::rowsRemoved, this, &RecordBrowser::updateCount);
    connect(m_proxy, &QAbstractItemModel::layoutChanged, this, &RecordBrowser::updateCount);
    updateCount();

    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    m_empty = new QLabel(left);
    m_empty->setObjectName(QStringLiteral("emptyState"));
    m_empty->setWordWrap(true);
    m_empty->setAlignment(Qt::AlignCenter);
    m_empty->setMargin(24);
    m_empty->setTextFormat(Qt::RichText);
    m_empty->hide();
    m_filters = new QWidget(left);
    auto* filterRows = new QVBoxLayout(m_filters);
    filterRows->setContentsMargins(0, 0, 0, 0);
    filterRows->addWidget(m_filter);
    leftLayout->addWidget(m_filters);
    leftLayout->addWidget(m_table, 1);
    leftLayout->addWidget(m_empty, 1);
    leftLayout->addWidget(m_count); // below the table: the filter keeps its width on narrow screens

    m_splitter = new QSplitter(Qt::Horizontal, this);
    m_splitter->addWidget(left);
    if (detail)
        m_splitter->addWidget(detail);
    m_splitter->setStretchFactor(0, 2);
    m_splitter->setStretchFactor(1, 3);
    m_splitter->setSizes({520, 700});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_splitter);
}

QSortFilterProxyModel* RecordBrowser::proxy() const { return m_proxy; }

void RecordBrowser::enableMachineAndDateFilters(int machineColumn, int dateColumn)
{
    if (m_machine)
        return;
    m_machineColumn = machineColumn;
    m_proxy->setMachineColumn(machineColumn);
    m_proxy->setDateColumn(dateColumn);
    // Under the text filter, stacked (machine; from; to) so that the table pane keeps a narrow
    // minimum width: the circular-test page holds the viewer beside it on a 1024 px screen.
    auto* grid = new QGridLayout;
    static_cast<QVBoxLayout*>(m_filters->layout())->addLayout(grid);
    m_machine = new QComboBox(m_filters);
    m_machine->setObjectName(QStringLiteral("machineFilter"));
    m_machine->setToolTip(tr("Only the records of this machine"));
    m_machine->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_machine->setMinimumContentsLength(10);
    m_dated = new QCheckBox(tr("From"), m_filters);
    m_dated->setObjectName(QStringLiteral("dateFilter"));
    m_dated->setToolTip(tr("Only the records of these days"));
    m_from = new QDateEdit(QDate::currentDate().addMonths(-1), m_filters);
    m_to = new QDateEdit(QDate::currentDate(), m_filters);
    for (QDateEdit* edit : {m_from, m_to}) {
        edit->setCalendarPopup(true);
        edit->setEnabled(false);
    }
    grid->addWidget(m_machine, 0, 0, 1, 3);
    grid->addWidget(m_dated, 1, 0);
    grid->addWidget(m_from, 1, 1);
    grid->addWidget(new QLabel(tr("to"), m_filters), 2, 0, Qt::AlignRight);
    grid->addWidget(m_to, 2, 1);
    grid->setColumnStretch(2, 1);
    connect(m_machine, &QComboBox::currentIndexChanged, this,
            [this](int index) { m_proxy->setMachine(index > 0 ? m_machine->itemText(index) : QString()); });
    connect(m_dated, &QCheckBox::toggled, this, [this](bool on) {
        m_from->setEnabled(on);
        m_to->setEnabled(on);
        applyDates();
    });
    connect(m_from, &QDateEdit::dateChanged, this, &RecordBrowser::applyDates);
    connect(m_to, &QDateEdit::dateChanged, this, &RecordBrowser::applyDates);
    connect(m_proxy->sourceModel(), &QAbstractItemModel::modelReset, this, &RecordBrowser::updateMachines);
    updateMachines();
}

void RecordBrowser::updateMachines()
{
    const QString current = m_proxy->machine();
    QStringList machines;
    const QAbstractItemModel* model = m_proxy->sourceModel();
    for (int r = 0; r < model->rowCount(); ++r) {
        const QString name = model->index(r, m_machineColumn).data(Qt::DisplayRole).toString();
        if (!name.isEmpty() && !machines.contains(name))
            machines << name;
    }
    machines.sort(Qt::CaseInsensitive);
    const QSignalBlocker block(m_machine);
    m_machine->clear();
    m_machine->addItem(tr("All machines"));
    m_machine->addItems(machines);
    const int index = m_machine->findText(current);
    m_machine->setCurrentIndex(index > 0 ? index : 0);
    m_proxy->setMachine(index > 0 ? current : QString());
}

void RecordBrowser::applyDates()
{
    if (m_dated->isChecked())
        m_proxy->setDateRange(m_from->date(), m_to->date());
    else
        m_proxy->setDateRange(std::nullopt, std::nullopt);
}

void RecordBrowser::setPaneSizes(int table, int detail) { m_splitter->setSizes({table, detail}); }

void RecordBrowser::setCountCaption(const QString& caption)
{
    m_caption = caption;
    updateCount();
}

void RecordBrowser::setEmptyText(const QString& text)
{
    m_empty->setText(text);
    updateCount();
}

void RecordBrowser::updateCount()
{
    const int total = m_proxy->sourceModel() ? m_proxy->sourceModel()->rowCount() : 0;
    // An empty list says what to do first instead of showing an empty table.
    const bool empty = total == 0 && m_empty && !m_empty->text().isEmpty();
    if (m_empty) {
        m_empty->setVisible(empty);
        m_table->setVisible(!empty);
        m_filters->setVisible(!empty);
    }
    const int shown = m_proxy->rowCount();
    m_count->setText(shown == total ? tr("%1: %2").arg(m_caption).arg(total) : tr("%1: %2 of %3").arg(m_caption).arg(shown).arg(total));
}

int RecordBrowser::currentSourceRow() const
{
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    if (!current.isValid())
        return -1;
    return m_proxy->mapToSource(current).row();
}

QList<int> RecordBrowser::selectedSourceRows() const
{
    QList<int> rows;
    for (const QModelIndex& index : m_table->selectionModel()->selectedRows())
        rows << m_proxy->mapToSource(index).row();
    std::sort(rows.begin(), rows.end());
    return rows;
}

void RecordBrowser::selectSourceRow(int row)
{
    const QModelIndex source = m_proxy->sourceModel()->index(row, 0);
    const QModelIndex index = m_proxy->mapFromSource(source);
    if (!index.isValid())
        return;
    m_table->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

} // namespace hc::ui
