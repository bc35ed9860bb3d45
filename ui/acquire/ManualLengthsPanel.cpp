#include "ui/acquire/ManualLengthsPanel.h"

#include "model/Kinematics.h"
#include "solver/Assembly.h"
#include "ui/wizard/WizardSupport.h"

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QShortcut>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

enum Column { PoseColumn, D1, D2, D3, Theta4, Theta5, LengthColumn, ColumnCount };

const QColor kBadCell(255, 205, 205);

std::optional<double> number(const QString& text, const QLocale& locale)
{
    // Group separators are refused: in the C locale "150,001" would otherwise read as 150001.
    const QString t = text.trimmed();
    QLocale c = QLocale::c(), user = locale;
    c.setNumberOptions(QLocale::RejectGroupSeparator);
    user.setNumberOptions(QLocale::RejectGroupSeparator);
    bool ok = false;
    double v = t.contains(u',') ? 0.0 : c.toDouble(t, &ok); // a comma is never the C locale's
    if (!ok)
        v = user.toDouble(t, &ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

} // namespace

std::expected<double, QString> parseLengthCell(const QString& text, const QLocale& locale, double nominalMm, double rangeMm)
{
    if (text.trimmed().isEmpty())
        return std::unexpected(ManualLengthsPanel::tr("no length"));
    const auto v = number(text, locale);
    if (!v)
        return std::unexpected(ManualLengthsPanel::tr("“%1” is not a number").arg(text.trimmed()));
    if (std::abs(*v - nominalMm) > rangeMm)
        return std::unexpected(ManualLengthsPanel::tr("%1 mm is outside the ball-bar's range (%2 ± %3 mm)")
                                   .arg(text.trimmed(), formatNumber(nominalMm, 3), formatNumber(rangeMm, 1)));
    return *v;
}

std::expected<std::vector<std::pair<int, double>>, CellProblem> parsePastedLengths(const QString& text, const QLocale& locale, int poses,
                                                                                  int firstPose, double nominalMm, double rangeMm)
{
    std::vector<std::pair<int, double>> out;
    QStringList lines = text.split(QRegularExpression(u"\r\n|\n|\r"_s));
    while (!lines.isEmpty() && lines.last().trimmed().isEmpty())
        lines.removeLast();
    if (lines.isEmpty())
        return std::unexpected(CellProblem{1, 1, ManualLengthsPanel::tr("nothing to paste")});
    static const QRegularExpression separator(u"[\t;]"_s);
    for (int r = 0; r < lines.size(); ++r) {
        QStringList cells = lines[r].split(separator);
        while (cells.size() > 1 && cells.last().trimmed().isEmpty())
            cells.removeLast();
        int pose = firstPose + r;
        QString length;
        int lengthColumn = 1;
        if (cells.size() == 1) {
            length = cells[0];
        } else if (cells.size() == 2) {
            bool ok = false;
            const int k = cells[0].trimmed().toInt(&ok);
            if (!ok || k < 1 || k > poses)
                return std::unexpected(CellProblem{r + 1, 1, ManualLengthsPanel::tr("“%1” is not a pose of the plan (1 to %2)").arg(cells[0].trimmed()).arg(poses)});
            pose = k - 1;
            length = cells[1];
            lengthColumn = 2;
        } else {
            return std::unexpected(CellProblem{r + 1, 3, ManualLengthsPanel::tr("%1 cells; give the length, or the pose and the length").arg(cells.size())});
        }
        if (pose < 0 || pose >= poses)
            return std::unexpected(CellProblem{r + 1, lengthColumn, ManualLengthsPanel::tr("the plan has only %1 poses").arg(poses)});
        const auto v = parseLengthCell(length, locale, nominalMm, rangeMm);
        if (!v)
            return std::unexpected(CellProblem{r + 1, lengthColumn, v.error()});
        out.emplace_back(pose, *v);
    }
    return out;
}

ManualLengthsPanel::ManualLengthsPanel(QWidget* parent) : QWidget(parent)
{
    auto* hint = new QLabel(tr("Without logging: measure the plan's poses one by one and type the ball-bar lengths (mm), or paste them from "
                               "a spreadsheet (one row per pose: the length, or the pose number and the length; tab or semicolon "
                               "separated)."),
                            this);
    hint->setWordWrap(true);
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(u"manualLengths"_s);
    m_table->setHorizontalHeaderLabels({tr("Pose"), tr("d1 (mm)"), tr("d2 (mm)"), tr("d3 (mm)"), tr("θ4 (°)"), tr("θ5 (°)"), tr("Length (mm)")});
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_message = new QLabel(this);
    m_message->setWordWrap(true);
    m_message->setObjectName(u"manualMessage"_s);
    m_paste = new QPushButton(tr("&Paste"), this);
    m_paste->setObjectName(u"pasteLengths"_s);
    m_accept = new QPushButton(tr("Use these &lengths"), this);
    m_accept->setObjectName(u"acceptLengths"_s);
    auto* row = new QHBoxLayout;
    row->addWidget(m_paste);
    row->addWidget(m_message, 1);
    row->addWidget(m_accept);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(hint);
    layout->addWidget(m_table, 1);
    layout->addLayout(row);

    auto* shortcut = new QShortcut(QKeySequence::Paste, m_table);
    shortcut->setContext(Qt::WidgetWithChildrenShortcut);
    connect(shortcut, &QShortcut::activated, this, [this]() { paste(QApplication::clipboard()->text()); });
    connect(m_paste, &QPushButton::clicked, this, [this]() { paste(QApplication::clipboard()->text()); });
    connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (!m_filling && item->column() == LengthColumn)
            check(item->row());
    });
    connect(m_accept, &QPushButton::clicked, this, [this]() {
        const auto s = session();
        if (!s) {
            message(s.error(), true);
            return;
        }
        message(tr("%n pose(s) taken.", nullptr, int(s->session.measurements.size())), false);
        emit accepted(*s);
    });
}

void ManualLengthsPanel::setSetup(const MachineRunSetup& setup)
{
    const bool samePlan = m_setup.plan && setup.plan && m_setup.plan->readings.size() == setup.plan->readings.size()
                          && std::equal(m_setup.plan->readings.begin(), m_setup.plan->readings.end(), setup.plan->readings.begin());
    m_setup = setup;
    if (!samePlan)
        fill();
}

void ManualLengthsPanel::fill()
{
    m_filling = true;
    const int n = m_setup.plan ? static_cast<int>(m_setup.plan->readings.size()) : 0;
    m_table->setRowCount(n);
    const model::Machine nominal{m_setup.profile.geometry, {}};
    for (int i = 0; i < n; ++i) {
        const model::JointReadings& r = m_setup.plan->readings[static_cast<std::size_t>(i)];
        const Eigen::Vector3d d = model::actuatorReadings(nominal, r);
        const Eigen::Matrix<double, 5, 1> deg = model::readingsToDegrees(r);
        const QStringList texts{QString::number(i + 1), formatNumber(d[0], 3), formatNumber(d[1], 3), formatNumber(d[2], 3),
                                formatNumber(deg[3], 3), formatNumber(deg[4], 3)};
        for (int c = 0; c < texts.size(); ++c) {
            auto* item = new QTableWidgetItem(texts[c]);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(i, c, item);
        }
        auto* length = new QTableWidgetItem;
        length->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_table->setItem(i, LengthColumn, length);
    }
    m_filling = false;
    message(n == 0 ? tr("Go back and compute a plan first.") : QString(), n == 0);
}

void ManualLengthsPanel::message(const QString& text, bool error)
{
    m_message->setText(error ? u"<span style='color:#b00020'>%1</span>"_s.arg(text.toHtmlEscaped()) : text.toHtmlEscaped());
}

QString ManualLengthsPanel::messageText() const { return m_message->text(); }

void ManualLengthsPanel::check(int row)
{
    QTableWidgetItem* item = m_table->item(row, LengthColumn);
    if (!item)
        return;
    m_filling = true;
    if (item->text().trimmed().isEmpty()) {
        item->setBackground(QBrush());
        item->setToolTip(QString());
    } else if (const auto v = parseLengthCell(item->text(), locale(), m_setup.planOptions.radius, kRangeMm); !v) {
        item->setBackground(kBadCell);
        item->setToolTip(v.error());
        message(tr("Pose %1, length: %2").arg(row + 1).arg(v.error()), true);
    } else {
        item->setBackground(QBrush());
        item->setToolTip(QString());
        message(QString(), false);
    }
    m_filling = false;
}

bool ManualLengthsPanel::paste(const QString& text)
{
    const int first = std::max(0, m_table->currentRow());
    const auto parsed = parsePastedLengths(text, locale(), m_table->rowCount(), first, m_setup.planOptions.radius, kRangeMm);
    if (!parsed) {
        const CellProblem& p = parsed.error();
        message(tr("Nothing was pasted: row %1, column %2 of the pasted cells: %3").arg(p.row).arg(p.column).arg(p.message), true);
        // Highlight the table cell the bad one would have gone to.
        const int target = first + p.row - 1;
        if (QTableWidgetItem* item = m_table->item(target, LengthColumn); item && target < m_table->rowCount()) {
            m_filling = true;
            item->setBackground(kBadCell);
            item->setToolTip(p.message);
            m_filling = false;
            // Shown, not selected: the selection's colour would hide the highlight.
            m_table->scrollToItem(item);
            m_table->clearSelection();
        }
        return false;
    }
    m_filling = true;
    for (const auto& [pose, length] : *parsed) {
        QTableWidgetItem* item = m_table->item(pose, LengthColumn);
        item->setText(QString::number(length, 'f', 6));
        item->setBackground(QBrush());
        item->setToolTip(QString());
    }
    m_filling = false;
    message(tr("%n length(s) pasted.", nullptr, static_cast<int>(parsed->size())), false);
    return true;
}

std::expected<MeasuredSession, QString> ManualLengthsPanel::session() const
{
    if (!m_setup.plan || m_table->rowCount() == 0)
        return std::unexpected(tr("Go back and compute a plan first."));
    MeasuredSession measured;
    measured.session.centre = m_setup.centre;
    measured.session.nominalLength = m_setup.planOptions.radius;
    measured.session.notes.emplace_back("source", "lengths entered by hand for the plan's poses");
    measured.source.kind = storage::SessionSource::Kind::Imported;
    measured.source.fileName = tr("manual entry");
    const model::Machine nominal{m_setup.profile.geometry, {}};
    for (int i = 0; i < m_table->rowCount(); ++i) {
        const auto v = parseLengthCell(m_table->item(i, LengthColumn)->text(), locale(), m_setup.planOptions.radius, kRangeMm);
        if (!v)
            return std::unexpected(tr("Pose %1, length: %2").arg(i + 1).arg(v.error()));
        model::Measurement m;
        m.setReadings(m_setup.plan->readings[static_cast<std::size_t>(i)]);
        m.actuators = model::actuatorReadings(nominal, m_setup.plan->readings[static_cast<std::size_t>(i)]);
        m.length = *v;
        measured.session.measurements.push_back(m);
    }
    return measured;
}

} // namespace hc::ui
