#include "ui/history/ComparisonDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

ComparisonDialog::ComparisonDialog(const QString& location, qint64 a, qint64 b, QWidget* parent) : QDialog(parent)
{
    setObjectName(u"comparisonDialog"_s);
    setWindowTitle(tr("Compare calibration %1 with %2").arg(a).arg(b));
    m_verdict = new QLabel(tr("Comparing what the two calibrations predict over the workspace…"));
    m_verdict->setObjectName(u"comparisonVerdict"_s);
    m_verdict->setWordWrap(true);
    m_table = new QTableWidget(0, 6);
    m_table->setObjectName(u"comparisonTable"_s);
    m_table->setHorizontalHeaderLabels({tr("Prediction"), tr("Max |B − A|"), tr("RMS"), tr("Max 1σ"), tr("Max |B − A| / σ"), tr("Exceeds")});
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setFocusPolicy(Qt::NoFocus); // a read-only result: no focus frame on its first cell
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_plot = new QCustomPlot;
    m_plot->setObjectName(u"comparisonPlot"_s);
    m_plot->setMinimumHeight(200);
    m_plot->xAxis->setLabel(tr("pose of the workspace grid"));
    m_plot->yAxis->setLabel(tr("|B − A| / combined σ"));
    m_plot->legend->setVisible(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_verdict);
    layout->addWidget(m_table);
    layout->addWidget(m_plot, 1);
    layout->addWidget(buttons);
    resize(760, 620);

    if (location.isEmpty())
        return;
    auto* job = core::makeComparisonJob({location, a, b, {}}, this);
    m_job = job;
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        if (job->result())
            setComparison(*job->result());
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& why) { m_verdict->setText(tr("The calibrations cannot be compared: %1").arg(why)); });
    connect(job, &core::JobBase::finished, job, &QObject::deleteLater);
    job->start();
}

void ComparisonDialog::setComparison(const core::StoredComparison& c)
{
    const solver::CalibrationComparisonResult& r = c.result;
    const QLocale locale;
    const auto um = [&locale](double v) { return locale.toString(v, 'f', 2) + u" µm"_s; };
    m_table->setRowCount(6);
    int row = 0;
    for (const auto* group : {&r.actuators, &r.tip})
        for (const solver::ComparedQuantity& q : *group) {
            const bool actuator = group == &r.actuators;
            const QString name = QString::fromStdString(q.name);
            const QStringList cells{actuator ? tr("actuator %1").arg(name) : tr("tool tip %1 (aligned)").arg(name), um(q.maxUm), um(q.rmsUm),
                                    um(q.maxSigmaUm), locale.toString(q.maxRatio, 'f', 2), q.exceeds ? tr("yes") : tr("no")};
            for (int col = 0; col < cells.size(); ++col) {
                auto* item = new QTableWidgetItem(cells[col]);
                item->setTextAlignment(col == 0 ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
                if (q.exceeds)
                    item->setForeground(QColor(180, 30, 30));
                m_table->setItem(row, col, item);
            }
            ++row;
        }
    m_table->resizeRowsToContents();
    m_table->setMaximumHeight(m_table->horizontalHeader()->height() + 6 * m_table->rowHeight(0) + 6);

    const QString bound = locale.toString(r.bound, 'f', 2);
    const QString confidence = locale.toString(100 * r.confidence, 'f', 0);
    m_verdict->setText(
        (r.exceeds ? tr("<b>The calibrations differ:</b> somewhere in the workspace their predictions are further apart than their combined "
                        "uncertainty allows (|B − A| > %1 σ, the %2 % bound over all %3 poses).")
                   : tr("<b>The calibrations agree</b> within their combined uncertainty (|B − A| ≤ %1 σ, the %2 % bound over all %3 poses)."))
            .arg(bound, confidence)
            .arg(r.poses.size()) +
        u" "_s +
        tr("Tool tips compared after the best rigid alignment (%1″, %2 µm). The uncertainty is recomputed from each calibration's session, "
           "linearised at its estimate: the store keeps only the 1σ.")
            .arg(locale.toString(r.rotationArcsec, 'f', 2), locale.toString(r.alignment.t.norm(), 'f', 1)));

    m_plot->clearGraphs();
    QVector<double> x, actuator, tip;
    for (std::size_t i = 0; i < r.poses.size(); ++i) {
        const auto& p = r.poses[i];
        double a = 0, t = 0;
        for (int k = 0; k < 3; ++k) {
            a = std::max(a, std::abs(p.actuatorDifferenceUm[k]) / std::max(p.actuatorSigmaUm[k], 1e-9));
            t = std::max(t, std::abs(p.tipDifferenceUm[k]) / std::max(p.tipSigmaUm[k], 1e-9));
        }
        x << double(i + 1);
        actuator << a;
        tip << t;
    }
    QCPGraph* ga = m_plot->addGraph();
    ga->setName(tr("actuators (largest of d1 d2 d3)"));
    ga->setData(x, actuator, true);
    ga->setPen(QPen(QColor(31, 119, 180), 1.2));
    QCPGraph* gt = m_plot->addGraph();
    gt->setName(tr("tool tip (largest of x y z)"));
    gt->setData(x, tip, true);
    gt->setPen(QPen(QColor(44, 160, 44), 1.2));
    QCPGraph* gb = m_plot->addGraph();
    gb->setName(tr("bound (%1 %)").arg(confidence));
    gb->setData(QVector<double>{0.0, double(r.poses.size() + 1)}, QVector<double>{r.bound, r.bound}, true);
    QPen dashed(QColor(214, 39, 40), 1.5);
    dashed.setStyle(Qt::DashLine);
    gb->setPen(dashed);
    m_plot->rescaleAxes();
    m_plot->yAxis->setRangeLower(0);
    m_plot->yAxis->setRangeUpper(std::max(r.bound * 1.3, m_plot->yAxis->range().upper * 1.1));
    m_plot->replot();
    emit comparisonShown();
}

} // namespace hc::ui
