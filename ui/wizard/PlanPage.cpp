#include "ui/wizard/PlanPage.h"

#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

QString mm(double v) { return QLocale().toString(v, 'g', 6); }

/// Which bars the plan kept, in words (empty for a plan that was offered one bar).
QString barChoiceText(const solver::MeasurementPlan& plan)
{
    if (!plan.bars)
        return {};
    const solver::BarChoice& c = *plan.bars;
    QStringList offered;
    for (const double b : c.offeredMm)
        offered << mm(b);
    const QString p95 = QLocale().toString(c.multiGP95Um, 'f', 3), singleP95 = QLocale().toString(c.singleGP95Um, 'f', 3);
    if (c.multiBar) {
        std::vector<double> used(plan.barLengths);
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        QStringList names;
        for (const double b : used)
            names << mm(b);
        return PlanPage::tr("Kept: %1 bars: %2 mm (predicted 95 % within %3 µm; the %4 mm bar alone: %5 µm). The program stops for "
                            "each bar change.")
            .arg(used.size())
            .arg(names.join(u", "_s), p95, mm(c.singleBarMm), singleP95);
    }
    return PlanPage::tr("Kept: the %1 mm bar alone predicts better (95 % within %2 µm; across %3 mm: %4 µm).")
        .arg(mm(c.singleBarMm), singleP95, offered.join(u", "_s), p95);
}

} // namespace

PlanPage::PlanPage(CalibrationWizard& wizard, QWidget* parent)
    : QWizardPage(parent), m_wizard(wizard), m_preview(new QCustomPlot(this))
{
    setTitle(tr("Measurement plan"));
    setSubTitle(tr("Where the tool ball goes around the centre ball. More spread gives better observability."));
    auto* controls = new QHBoxLayout;
    m_paper = new QRadioButton(tr("&Paper's hemisphere plan"), this);
    m_optimal = new QRadioButton(tr("&Optimal (D-optimal) plan"), this);
    m_task = new QRadioButton(tr("&Task plan (for the circular test)"), this);
    m_task->setToolTip(tr("Poses chosen to minimise the predicted error of the default circular test after calibration"));
    m_paper->setChecked(true);
    m_paper->setObjectName(u"paperPlan"_s);
    m_optimal->setObjectName(u"optimalPlan"_s);
    m_task->setObjectName(u"taskPlan"_s);
    controls->addWidget(m_paper);
    controls->addWidget(m_optimal);
    controls->addWidget(m_task);
    controls->addStretch(1);
    // The figures, the update and the bars on a line of their own: with the plan kinds they
    // would not fit 1024 px (in German).
    auto* figures = new QHBoxLayout;
    figures->addWidget(new QLabel(tr("Poses:"), this));
    m_points = new QSpinBox(this);
    m_points->setRange(8, 400);
    m_points->setValue(32);
    m_points->setObjectName(u"points"_s);
    figures->addWidget(m_points);
    figures->addWidget(new QLabel(tr("Tilt limit:"), this));
    m_tilt = doubleSpinBox(this, 0, 90, 30, 1, tr(" °"), u"tiltLimit"_s);
    figures->addWidget(m_tilt);
    figures->addSpacing(12);
    m_bars = new QCheckBox(tr("Use the profile's ba&rs"), this);
    m_bars->setObjectName(u"profileBars"_s);
    figures->addWidget(m_bars);
    figures->addSpacing(12);
    m_update = new QPushButton(tr("&Update plan"), this);
    m_update->setObjectName(u"updatePlan"_s);
    figures->addWidget(m_update);
    figures->addStretch(1);

    m_indices = new QLabel(this);
    m_indices->setObjectName(u"indices"_s);
    m_indices->setWordWrap(true);
    m_indices->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_prediction = new QLabel(this);
    m_prediction->setObjectName(u"prediction"_s);
    m_prediction->setWordWrap(true);
    m_prediction->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_barChoice = new QLabel(this);
    m_barChoice->setObjectName(u"barChoice"_s);
    m_barChoice->setWordWrap(true);
    m_barChoice->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_barChoice->hide(); // shown when the plan was offered several bars
    m_comparison = new QLabel(this);
    m_comparison->setObjectName(u"comparison"_s);
    m_comparison->setWordWrap(true);
    m_comparison->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_retype = new QTimer(this);
    m_retype->setSingleShot(true);
    m_retype->setInterval(400);

    m_preview->setMinimumHeight(300);
    m_preview->plotLayout()->clear();
    for (int i = 0; i < 2; ++i) {
        auto* rect = new QCPAxisRect(m_preview);
        m_preview->plotLayout()->addElement(1, i, rect);
        rect->axis(QCPAxis::atBottom)->setLabel(i == 0 ? tr("x (mm)") : tr("x (mm)"));
        rect->axis(QCPAxis::atLeft)->setLabel(i == 0 ? tr("y (mm)") : tr("z (mm)"));
        m_rects[i] = rect;
    }
    m_preview->plotLayout()->addElement(0, 0, new QCPTextElement(m_preview, tr("Top view (XY)"), QFont(font().family(), 10, QFont::Bold)));
    m_preview->plotLayout()->addElement(0, 1, new QCPTextElement(m_preview, tr("Side view (XZ)"), QFont(font().family(), 10, QFont::Bold)));
    m_preview->plotLayout()->setRowStretchFactor(0, 0.001);
    m_preview->setAutoAddPlottableToLegend(false);
    m_legend = new QCPLegend;
    m_rects[0]->insetLayout()->addElement(m_legend, Qt::AlignTop | Qt::AlignRight);
    m_legend->setLayer(u"legend"_s);
    m_legend->setBorderPen(QPen(QColor(180, 180, 180)));
    m_legend->setFont(QFont(font().family(), 8));
    m_legend->setVisible(false);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(figures);
    layout->addWidget(m_barChoice);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_indices);
    layout->addWidget(m_prediction);
    layout->addWidget(m_comparison);
    connect(m_update, &QPushButton::clicked, this, [this]() { computePlan(); });
    // Choosing the other plan shows it at once (a newer plan replaces one still being computed,
    // and the other plan's poses and figures leave the page immediately).
    for (QRadioButton* kind : {m_paper, m_optimal, m_task})
        connect(kind, &QRadioButton::toggled, this, [this](bool on) {
            if (on) {
                updateBarsOption();
                computePlan();
            }
        });
    connect(m_bars, &QCheckBox::toggled, this, [this]() { computePlan(); });
    // A new pose count or tilt limit replans after a short pause in typing.
    connect(m_points, &QSpinBox::valueChanged, m_retype, [this]() { m_retype->start(); });
    connect(m_tilt, &QDoubleSpinBox::valueChanged, m_retype, [this]() { m_retype->start(); });
    connect(m_retype, &QTimer::timeout, this, [this]() { computePlan(); });
}

void PlanPage::initializePage()
{
    {
        const QSignalBlocker quiet(m_bars); // the plan below is computed once
        m_bars->setChecked(m_wizard.state().useProfileBars);
        updateBarsOption();
    }
    if (!m_wizard.state().plan)
        computePlan();
}

std::vector<double> PlanPage::profileBars() const
{
    const QList<double>& lengths = m_wizard.state().profile.ballbar.nominalLengthsMm;
    std::vector<double> bars(lengths.begin(), lengths.end());
    std::sort(bars.begin(), bars.end());
    bars.erase(std::unique(bars.begin(), bars.end()), bars.end());
    return bars;
}

void PlanPage::updateBarsOption()
{
    const std::vector<double> bars = profileBars();
    QStringList names;
    for (const double b : bars)
        names << QLocale().toString(b, 'g', 6);
    const bool several = bars.size() > 1, planned = !m_paper->isChecked();
    m_bars->setEnabled(several && planned);
    m_bars->setToolTip(!several ? tr("The profile lists one bar; add its other bars in the profile editor to plan across them")
                       : planned ? tr("Let the plan use the profile's bars (%1 mm) where that predicts a better result than one bar alone")
                                       .arg(names.join(u", "_s))
                                 : tr("The paper's plan lies on one sphere; choose the optimal or the task plan to use the bars (%1 mm)")
                                       .arg(names.join(u", "_s)));
}

bool PlanPage::isComplete() const { return m_wizard.state().plan.has_value() && !(m_job && m_job->isRunning()); }

void PlanPage::clearPreview()
{
    m_legend->clearItems();
    m_legend->setVisible(false);
    for (QCPAxisRect* rect : m_rects)
        for (QCPGraph* g : rect->graphs())
            m_preview->removeGraph(g);
    m_preview->replot();
}

void PlanPage::computePlan()
{
    m_retype->stop();
    auto& s = m_wizard.state();
    s.clearPlan();
    delete m_predictionJob; // a prediction of the previous plan is of no use any more
    delete m_otherJob;
    delete m_otherPrediction;
    m_prediction->clear();
    m_comparison->clear();
    m_barChoice->clear();
    m_barChoice->hide();
    clearPreview();
    s.planOptions.kind = m_task->isChecked() ? solver::PlanKind::Task : m_optimal->isChecked() ? solver::PlanKind::Optimal : solver::PlanKind::Paper;
    s.planOptions.task.noise.ballbarUm = s.planOptions.task.noise.actuatorUm = s.profile.ballbar.accuracyUm;
    s.planOptions.points = m_points->value();
    s.planOptions.tiltLimitDeg = m_tilt->value();
    s.planOptions.radius = s.barLengthMm;
    s.planOptions.centre = s.centre;
    s.useProfileBars = m_bars->isChecked();
    s.planOptions.bars.clear();
    if (m_bars->isEnabled() && m_bars->isChecked() && s.planOptions.kind != solver::PlanKind::Paper)
        s.planOptions.bars = profileBars();
    if (const std::string invalid = s.planOptions.validate(); !invalid.empty()) {
        m_indices->setText(tr("<span style='color:#b00020'>%1</span>").arg(QString::fromStdString(invalid).toHtmlEscaped()));
        emit completeChanged();
        return;
    }
    m_indices->setText(s.planOptions.kind == solver::PlanKind::Optimal ? tr("Computing the optimal plan…")
                       : s.planOptions.kind == solver::PlanKind::Task  ? tr("Computing the task plan…")
                                                                       : tr("Computing the plan…"));
    m_update->setEnabled(false);
    delete m_job; // cancels a search still running; never waits for it
    m_job = core::makePlanJob({s.profile.geometry, s.planOptions}, this);
    core::PlanJob* job = m_job;
    connect(job, &core::JobBase::succeeded, this, [this, job]() { showPlan(*job->result()); });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) { showPlan(std::unexpected(message)); });
    job->start();
    compareWithOther();
    emit completeChanged();
}

void PlanPage::compareWithOther()
{
    // Beside the D-optimal plan its task plan, beside the task plan the D-optimal one: both
    // predictions are visible whichever is chosen (each job off the UI thread).
    const auto& s = m_wizard.state();
    if (s.planOptions.kind == solver::PlanKind::Paper)
        return;
    const bool otherIsTask = s.planOptions.kind == solver::PlanKind::Optimal;
    solver::PlanOptions other = s.planOptions;
    other.kind = otherIsTask ? solver::PlanKind::Task : solver::PlanKind::Optimal;
    m_comparison->setText(otherIsTask ? tr("Computing the task plan for comparison…") : tr("Computing the D-optimal plan for comparison…"));
    m_otherJob = core::makePlanJob({s.profile.geometry, other}, this);
    core::PlanJob* job = m_otherJob;
    connect(job, &core::JobBase::succeeded, this, [this, job, otherIsTask]() {
        const auto& s = m_wizard.state();
        core::PredictionJobParams params;
        params.geometry = s.profile.geometry;
        params.readings = job->result()->readings;
        params.centre = s.planOptions.centre;
        params.options.noise.ballbarUm = params.options.noise.actuatorUm = s.profile.ballbar.accuracyUm;
        delete m_otherPrediction;
        m_otherPrediction = core::makePredictionJob(std::move(params), this);
        core::PredictionJob* prediction = m_otherPrediction;
        connect(prediction, &core::JobBase::succeeded, this, [this, prediction, otherIsTask]() {
            const solver::AccuracyPrediction& p = *prediction->result();
            const QString median = QLocale().toString(p.gMedianUm, 'f', 2), p95 = QLocale().toString(p.gP95Um, 'f', 2);
            m_comparison->setText(otherIsTask ? tr("For comparison, the task plan of as many poses: G median %1 µm, 95 % of machines within %2 µm.").arg(median, p95)
                                              : tr("For comparison, the D-optimal plan of as many poses: G median %1 µm, 95 % of machines within %2 µm.").arg(median, p95));
        });
        connect(prediction, &core::JobBase::failed, this, [this](const QString& message) {
            m_comparison->setText(tr("<span style='color:#b00020'>No comparison: %1</span>").arg(message.toHtmlEscaped()));
        });
        prediction->start();
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) {
        m_comparison->setText(tr("<span style='color:#b00020'>No comparison: %1</span>").arg(message.toHtmlEscaped()));
    });
    job->start();
}

void PlanPage::showPlan(const core::Result<solver::MeasurementPlan>& plan)
{
    m_update->setEnabled(true);
    auto& s = m_wizard.state();
    clearPreview();
    if (!plan) {
        m_indices->setText(tr("<span style='color:#b00020'>No plan: %1</span>").arg(plan.error().toHtmlEscaped()));
        m_preview->replot();
        emit completeChanged();
        return;
    }
    s.plan = *plan;
    QVector<double> x, y, z;
    for (const auto& p : plan->poses) {
        x << p.q.x();
        y << p.q.y();
        z << p.q.z();
    }
    // The poses by their bar: one colour per bar used (a plan on one bar: one graph).
    std::vector<double> used(plan->barLengths);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    const bool severalBars = used.size() > 1;
    static const QColor kBarColours[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
                                         QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};
    const int groups = severalBars ? static_cast<int>(used.size()) : 1;
    for (int i = 0; i < 2; ++i) {
        QCPAxisRect* rect = m_rects[i];
        for (int group = 0; group < groups; ++group) {
            QVector<double> gx, gv;
            for (qsizetype k = 0; k < x.size(); ++k)
                if (!severalBars || plan->barLengths[static_cast<std::size_t>(k)] == used[static_cast<std::size_t>(group)]) {
                    gx << x[k];
                    gv << (i == 0 ? y[k] : z[k]);
                }
            auto* poses = m_preview->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            poses->setData(gx, gv, true);
            poses->setLineStyle(QCPGraph::lsNone);
            poses->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kBarColours[group % std::size(kBarColours)], 7));
            poses->setName(severalBars ? tr("%1 mm bar").arg(QLocale().toString(used[static_cast<std::size_t>(group)], 'g', 6))
                                       : tr("poses"));
            if (i == 0 && severalBars)
                poses->addToLegend(m_legend);
        }
        auto* centre = m_preview->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        centre->setData({s.centre.x()}, {i == 0 ? s.centre.y() : s.centre.z()});
        centre->setLineStyle(QCPGraph::lsNone);
        centre->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QColor(0xd6, 0x27, 0x28), 12));
        // Equal spans on both axes (around the centre ball) so the hemisphere is not distorted.
        const Eigen::Vector2d c(s.centre.x(), i == 0 ? s.centre.y() : s.centre.z());
        double half = 0;
        for (int k = 0; k < x.size(); ++k)
            half = std::max({half, std::abs(x[k] - c.x()), std::abs((i == 0 ? y[k] : z[k]) - c.y())});
        half = half * 1.12 + 1.0;
        rect->axis(QCPAxis::atBottom)->setRange(c.x() - half, c.x() + half);
        rect->axis(QCPAxis::atLeft)->setRange(i == 0 ? c.y() - half : c.y() - 0.15 * half, i == 0 ? c.y() + half : c.y() + 1.85 * half);
    }
    m_legend->setVisible(severalBars);
    m_preview->replot();
    m_barChoice->setText(barChoiceText(*plan));
    m_barChoice->setVisible(!m_barChoice->text().isEmpty());
    const auto& o = plan->indices;
    m_indices->setText(tr("%1 poses, all within the strokes and the wrist limit (reachable). Stage-1 rank %2 of %7. "
                          "Observability: O1 = %3, O2 = %4, O3 = %5, O4 = %6 (larger is better).")
                           .arg(plan->poses.size())
                           .arg(o.rank)
                           .arg(QLocale().toString(o.O1, 'g', 4), QLocale().toString(o.O2, 'g', 4), QLocale().toString(o.O3, 'g', 4),
                                QLocale().toString(o.O4, 'g', 4))
                           .arg(model::kStage1Count));
    predict(*plan);
    emit completeChanged();
}

void PlanPage::predict(const solver::MeasurementPlan& plan)
{
    const auto& s = m_wizard.state();
    core::PredictionJobParams params;
    params.geometry = s.profile.geometry;
    params.readings = plan.readings;
    params.centre = s.planOptions.centre;
    params.options.noise.ballbarUm = params.options.noise.actuatorUm = s.profile.ballbar.accuracyUm;
    const double noise = s.profile.ballbar.accuracyUm;
    m_prediction->setText(tr("Predicting the accuracy after calibration…"));
    delete m_predictionJob;
    m_predictionJob = core::makePredictionJob(std::move(params), this);
    core::PredictionJob* job = m_predictionJob;
    connect(job, &core::JobBase::succeeded, this, [this, job, noise]() {
        const solver::AccuracyPrediction& p = *job->result();
        m_wizard.state().predictedP95Um = p.gP95Um;
        m_prediction->setText(tr("Predicted after calibrating with this plan (default circular test, ±%1 µm ball-bar): "
                                 "G median %2 µm, 95 % of machines within %3 µm.")
                                  .arg(QLocale().toString(noise, 'g', 3), QLocale().toString(p.gMedianUm, 'f', 2),
                                       QLocale().toString(p.gP95Um, 'f', 2)));
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) {
        m_prediction->setText(tr("<span style='color:#b00020'>No prediction: %1</span>").arg(message.toHtmlEscaped()));
    });
    job->start();
}

} // namespace hc::ui
