#include "ui/wizard/IdentifyPage.h"

#include "ui/SolverText.h"
#include "core/CalibrationJob.h"
#include "ui/PolarDeviationPlot.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

IdentifyPage::IdentifyPage(CalibrationWizard& wizard, QWidget* parent) : QWizardPage(parent), m_wizard(wizard)
{
    setTitle(tr("Identify"));
    setSubTitle(tr("Stage 1 identifies the serial chain and the ball-bar centre, stage 2 the legs. "
                   "The solver runs in the background; you can cancel at any time."));
    m_status = new QLabel(tr("Waiting to start."), this);
    m_status->setObjectName(u"solveStatus"_s);
    m_status->setWordWrap(true);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 0);
    m_progress->hide();
    m_cost = new QLabel(this);
    m_cost->setObjectName(u"solveCost"_s);
    m_cancel = new QPushButton(tr("&Cancel solve"), this);
    m_cancel->setObjectName(u"cancelSolve"_s);
    m_cancel->setEnabled(false);
    m_restart = new QPushButton(tr("&Solve again"), this);
    m_restart->setObjectName(u"restartSolve"_s);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_restart);
    buttons->addStretch(1);
    m_costPlot = new QCustomPlot(this);
    m_costPlot->setMinimumHeight(260);
    m_costPlot->xAxis->setLabel(tr("Iteration (stage 1, then stage 2)"));
    m_costPlot->xAxis->setTicker(QSharedPointer<QCPAxisTickerFixed>::create());
    qSharedPointerCast<QCPAxisTickerFixed>(m_costPlot->xAxis->ticker())->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    m_costPlot->yAxis->setLabel(tr("Cost ½Σr² (µm²)"));
    m_costPlot->yAxis->setScaleType(QCPAxis::stLogarithmic);
    m_costPlot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    m_costPlot->yAxis->setNumberFormat(u"eb"_s);
    m_costPlot->yAxis->setNumberPrecision(0);
    for (int stage = 0; stage < 2; ++stage) {
        QCPGraph* g = m_costPlot->addGraph();
        g->setName(stage == 0 ? tr("Stage 1: serial chain and centre") : tr("Stage 2: legs"));
        g->setPen(QPen(PolarDeviationPlot::paletteColour(stage == 0 ? 1 : 2), 2));
        g->setScatterStyle(QCPScatterStyle(stage == 0 ? QCPScatterStyle::ssCircle : QCPScatterStyle::ssSquare, 8));
    }
    m_costPlot->legend->setVisible(true);
    m_costPlot->xAxis->setRange(0, 10);
    m_costPlot->yAxis->setRange(1e-3, 1e6);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_status);
    layout->addWidget(m_progress);
    layout->addWidget(m_cost);
    layout->addLayout(buttons);
    layout->addWidget(m_costPlot, 1);
    connect(m_cancel, &QPushButton::clicked, this, [this]() {
        if (m_job) {
            m_job->cancel();
            m_status->setText(tr("Cancelling…"));
        }
    });
    connect(m_restart, &QPushButton::clicked, this, [this]() { start(); });
}

void IdentifyPage::initializePage()
{
    if (!m_wizard.state().summary)
        start();
}

void IdentifyPage::cleanupPage()
{
    if (m_job)
        m_job->cancel();
}

bool IdentifyPage::isComplete() const
{
    const auto& s = m_wizard.state();
    return s.summary.has_value() && !m_job;
}

void IdentifyPage::retireRunningJob()
{
    if (m_job) {
        // Deleting a job cancels it and never waits for its worker, which ends on its own.
        m_job->disconnect(this);
        m_job->deleteLater();
        m_job = nullptr;
    }
}

void IdentifyPage::showProgress(const core::CalibrationProgress& progress)
{
    const solver::IterationProgress* latest = progress.latest();
    if (!latest)
        return;
    m_cost->setText(tr("Stage %1 · iteration %2 · cost %3 µm²").arg(latest->stage).arg(latest->iteration).arg(QLocale().toString(latest->cost, 'g', 6)));
    // Every iteration so far, however few progress signals got through.
    for (int g = 0; g < m_costPlot->graphCount(); ++g)
        m_costPlot->graph(g)->data()->clear();
    // Both stages in sequence on one axis (stage 2 starts after stage 1's last iteration), so
    // that the few iterations of each are apart instead of on top of each other.
    int stage1Last = -1;
    for (const solver::IterationProgress& it : progress.iterations)
        if (it.stage == 1)
            stage1Last = std::max(stage1Last, it.iteration);
    double last = 0;
    for (const solver::IterationProgress& it : progress.iterations)
        if (it.stage >= 1 && it.stage <= 2 && it.cost > 0) {
            const double x = it.stage == 1 ? it.iteration : stage1Last + 1 + it.iteration;
            m_costPlot->graph(it.stage - 1)->addData(x, it.cost);
            last = std::max(last, x);
        }
    m_costPlot->rescaleAxes();
    m_costPlot->xAxis->setRange(-0.5, std::max(4.0, last) + 0.5);
    const QCPRange y = m_costPlot->yAxis->range();
    m_costPlot->yAxis->setRange(y.lower / 3, y.upper * 3);
    m_costPlot->replot(QCustomPlot::rpQueuedReplot);
}

void IdentifyPage::start()
{
    auto& s = m_wizard.state();
    if (!s.session)
        return;
    // Still cancelling (the user went Back and came again): let it finish on its own.
    retireRunningJob();
    s.clearResults();
    core::CalibrationJobParams params{s.profile.geometry, *s.session, s.identification};
    m_job = core::makeCalibrationJob(std::move(params), this);
    core::CalibrationJob* job = m_job;
    connect(job, &core::JobBase::progressChanged, this, [this, job]() { showProgress(job->progress()); });
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        showProgress(job->progress());
        const solver::CalibrationSummary& summary = *job->result();
        m_wizard.state().summary = summary;
        const QString message = summaryMessage(summary);
        if (summary.ok())
            done(tr("Done: %1").arg(message));
        else if (summary.status == solver::CalibrationStatus::Implausible)
            done(tr("Not a result: %1. The review page shows the fit and offers the refit.").arg(message));
        else
            done(tr("Failed: %1").arg(message));
    });
    connect(job, &core::JobBase::canceled, this, [this]() { done(tr("Cancelled. Press “Solve again” to restart.")); });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) { done(tr("The solve failed: %1").arg(message)); });
    const auto& excluded = s.identification.excludedRows;
    if (excluded.empty()) {
        m_status->setText(tr("Solving %1 measurements…").arg(s.session->measurements.size()));
    } else {
        QStringList rows;
        for (const int row : excluded)
            rows << QString::number(row);
        m_status->setText(tr("Solving %1 of %2 measurements (left out: %3)…")
                              .arg(qsizetype(s.session->measurements.size()) - qsizetype(excluded.size()))
                              .arg(s.session->measurements.size())
                              .arg(rows.join(u", "_s)));
    }
    for (int g = 0; g < m_costPlot->graphCount(); ++g)
        m_costPlot->graph(g)->data()->clear();
    m_costPlot->replot();
    m_cost->clear();
    m_progress->show();
    m_cancel->setEnabled(true);
    m_restart->setEnabled(false);
    m_job->start();
    emit completeChanged();
}

void IdentifyPage::done(const QString& text)
{
    m_status->setText(text);
    m_progress->hide();
    m_cancel->setEnabled(false);
    m_restart->setEnabled(true);
    if (m_job) {
        m_job->deleteLater();
        m_job = nullptr;
    }
    emit completeChanged();
}

} // namespace hc::ui
