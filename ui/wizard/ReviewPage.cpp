#include "ui/wizard/ReviewPage.h"

#include "ui/SolverText.h"
#include "ui/ParameterText.h"
#include "ui/RecordTableModel.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QLocale>
#include <QTableView>
#include <QStringList>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

ReviewPage::ReviewPage(CalibrationWizard& wizard, QWidget* parent)
    : QWizardPage(parent), m_wizard(wizard), m_residuals(new QCustomPlot(this)), m_residuals2(new QCustomPlot(this))
{
    setTitle(tr("Review the result"));
    setSubTitle(tr("Estimates with their 1σ uncertainty, what the data can and cannot determine, and the fit per measurement."));
    using P = ParameterRow;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    m_model = new RecordTableModel<P>(
        {
            {tr("Stage"), [](const P& p) { return QString::number(p.stage); }, [](const P& p) { return p.stage; }, right},
            {tr("Parameter"), [](const P& p) { return p.name; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {tr("Estimate ± 1σ"),
             [](const P& p) { return u"%1 ± %2 %3"_s.arg(formatNumber(p.estimate, 2), formatNumber(p.sigma, 2), p.unit); },
             [](const P& p) { return p.estimate; }, right},
            {tr("Determined"), [](const P& p) { return p.flag.isEmpty() ? tr("well") : p.flag; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {tr("Meaning"), [](const P& p) { return p.meaning; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
        },
        this);
    m_table = new QTableView(this);
    m_table->setModel(m_model);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setSortingEnabled(false);
    m_identifiability = new QTextBrowser(this);
    m_identifiability->setObjectName(u"identifiability"_s);
    m_residuals->setMinimumHeight(170);
    m_bars = new QCPBars(m_residuals->xAxis, m_residuals->yAxis);
    m_bars->setBrush(QColor(0x1f, 0x77, 0xb4));
    m_bars->setPen(Qt::NoPen);
    m_bars->setName(tr("residual"));
    m_outlierBars = new QCPBars(m_residuals->xAxis, m_residuals->yAxis);
    m_outlierBars->setBrush(QColor(0xd6, 0x27, 0x28));
    m_outlierBars->setPen(Qt::NoPen);
    m_outlierBars->setName(tr("outlier"));
    m_residuals->xAxis->setLabel(tr("Measurement"));
    m_residuals->yAxis->setLabel(tr("Stage-1 residual (µm)"));
    m_residuals->legend->setVisible(true);
    m_residuals->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    m_residuals2->setObjectName(u"stage2Residuals"_s);
    m_residuals2->setMinimumHeight(170);
    const QColor legColours[3] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c)};
    for (int i = 0; i < 3; ++i) {
        m_legBars[i] = new QCPBars(m_residuals2->xAxis, m_residuals2->yAxis);
        m_legBars[i]->setBrush(legColours[i]);
        m_legBars[i]->setPen(Qt::NoPen);
        m_legBars[i]->setWidth(0.28);
        m_legBars[i]->setName(tr("d%1").arg(i + 1));
    }
    m_residuals2->xAxis->setLabel(tr("Measurement"));
    m_residuals2->yAxis->setLabel(tr("Stage-2 residual (µm)"));
    m_residuals2->legend->setVisible(true);
    m_residuals2->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

    m_problem = new QLabel(this);
    m_problem->setObjectName(u"fitProblem"_s);
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(u"color:#b00020; font-weight:bold"_s);
    m_problem->hide();
    m_refit = new QPushButton(this);
    m_refit->setObjectName(u"refitWithoutSuspects"_s);
    m_refit->hide();
    connect(m_refit, &QPushButton::clicked, this, [this]() {
        if (m_wizard.state().summary)
            m_wizard.refitExcluding(m_wizard.state().summary->suspectRows);
    });
    auto* problem = new QHBoxLayout;
    problem->addWidget(m_problem, 1);
    problem->addWidget(m_refit);

    auto* top = new QHBoxLayout;
    top->addWidget(m_table, 3);
    top->addWidget(m_identifiability, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(problem);
    layout->addLayout(top, 3);
    auto* plots = new QHBoxLayout;
    plots->addWidget(m_residuals, 1);
    plots->addWidget(m_residuals2, 1);
    layout->addLayout(plots, 2);
}

bool ReviewPage::isComplete() const
{
    const auto& s = m_wizard.state();
    return s.summary && s.summary->ok();
}

void ReviewPage::initializePage()
{
    const auto& s = m_wizard.state();
    emit completeChanged();
    m_problem->setVisible(s.summary && !s.summary->ok());
    m_refit->setVisible(s.summary && !s.summary->ok() && !s.summary->suspectRows.empty());
    if (!s.summary)
        return;
    const auto& sum = *s.summary;
    auto rowList = [](const std::vector<int>& rows) {
        QStringList list;
        for (const int r : rows)
            list << QString::number(r);
        return list.join(u", "_s);
    };
    if (!sum.ok()) {
        m_problem->setText(tr("This fit is not a result: %1.").arg(summaryMessage(sum)));
        // Never silently: the user leaves the flagged poses out by pressing this.
        m_refit->setText(sum.suspectRows.size() == 1 ? tr("Refit without pose %1").arg(sum.suspectRows.front())
                                                     : tr("Refit without poses %1").arg(rowList(sum.suspectRows)));
    }
    QList<ParameterRow> rows;
    auto addStage = [&](const solver::StageReport& stage, int number) {
        for (std::size_t i = 0; i < stage.names.size(); ++i) {
            ParameterRow r;
            r.stage = number;
            r.name = QString::fromStdString(stage.names[i]);
            r.estimate = i < stage.estimate.size() ? stage.estimate[i] : 0;
            r.sigma = i < stage.sigma.size() ? stage.sigma[i] : 0;
            if (const auto* info = parameterInfo(stage.names[i])) {
                r.unit = fromUtf8View(model::unitSymbol(info->unit));
                r.meaning = parameterMeaning(*info);
                r.flag = determinationText(determination(r.estimate, r.sigma, info->unit), info->unit);
            }
            rows << r;
        }
    };
    addStage(sum.stage1, 1);
    addStage(sum.stage2, 2);
    m_model->setRecords(rows);
    m_table->resizeColumnsToContents();

    QString html;
    auto describe = [&](const solver::StageReport& stage, int number) {
        html += tr("<p><b>Stage %1</b>: rank %2 of %3 parameters from %4 measurements; residual %5 µm RMS; %6 after %7 iterations.</p>")
                    .arg(number)
                    .arg(stage.rank)
                    .arg(stage.parameters)
                    .arg(stage.measurements)
                    .arg(formatNumber(stage.residualRmsUm, 3))
                    .arg(stage.termination ? terminationText(*stage.termination) : QString())
                    .arg(stage.iterations);
        if (!stage.unidentifiable.empty()) {
            // English has no .qm for its plurals: the singular is its own text, the %n form
            // carries the plural (and the German numerus forms).
            const int n = int(stage.unidentifiable.size());
            html += n == 1 ? tr("<p>One combination cannot be identified from this data:</p><ol>")
                           : tr("<p>%n combinations cannot be identified from this data:</p><ol>", nullptr, n);
            for (const auto& c : stage.unidentifiable)
                html += u"<li>"_s + explainCombination(c).toHtmlEscaped() + u"</li>"_s;
            html += u"</ol>"_s;
        }
        if (!stage.outliers.empty()) {
            QStringList list;
            for (int o : stage.outliers)
                list << QString::number(o);
            html += tr("<p style='color:#b00020'>Outliers (residual above %1 σ̂): measurements %2. Check the bar seating at these poses.</p>")
                        .arg(QLocale().toString(m_wizard.state().identification.outlierSigmas, 'g', 3))
                        .arg(list.join(u", "_s));
        }
    };
    if (!sum.excludedRows.empty())
        html += tr("<p>Left out of the fit at your request: poses %1.</p>").arg(rowList(sum.excludedRows));
    QStringList poor;
    for (const ParameterRow& r : rows)
        if (!r.flag.isEmpty())
            poor << r.name;
    if (!poor.isEmpty())
        html += (poor.size() == 1 ? tr("<p style='color:#b00020'>One estimate is poorly determined (|estimate| &lt; 2σ, or 1σ above "
                                       "the limit): %1. Add poses or measure with another centre to determine it.</p>")
                                  : tr("<p style='color:#b00020'>%n estimates are poorly determined (|estimate| &lt; 2σ, or 1σ above "
                                       "the limit): %1. Add poses or measure with another centre to determine them.</p>",
                                       nullptr, int(poor.size())))
                    .arg(poor.join(u", "_s).toHtmlEscaped());
    describe(sum.stage1, 1);
    if (sum.stage2.parameters > 0)
        describe(sum.stage2, 2);
    m_identifiability->setHtml(html);

    QVector<double> keys, values, outlierKeys, outlierValues;
    const auto& r = sum.stage1.residualsUm;
    // Residuals are per fitted pose; the axis counts the session's rows.
    std::vector<int> fitted;
    for (int row = 1; fitted.size() < r.size(); ++row)
        if (std::find(sum.excludedRows.begin(), sum.excludedRows.end(), row) == sum.excludedRows.end())
            fitted.push_back(row);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const int row = fitted[i];
        const bool outlier = std::find(sum.stage1.outliers.begin(), sum.stage1.outliers.end(), row) != sum.stage1.outliers.end();
        (outlier ? outlierKeys : keys) << row;
        (outlier ? outlierValues : values) << r[i];
    }
    m_bars->setData(keys, values);
    m_outlierBars->setData(outlierKeys, outlierValues);
    m_residuals->rescaleAxes();
    m_residuals->xAxis->setRange(0, double(r.size() + sum.excludedRows.size()) + 1);
    const QCPRange y = m_residuals->yAxis->range();
    const double span = std::max({std::abs(y.lower), std::abs(y.upper), 1e-3});
    m_residuals->yAxis->setRange(-1.15 * span, 1.15 * span);
    m_residuals->replot();

    // Stage 2: d1, d2, d3 residuals of each fitted pose, side by side at the pose's row.
    const auto& r2 = sum.stage2.residualsUm;
    QVector<double> legKeys[3], legValues[3];
    for (std::size_t i = 0; i < r2.size() && i / 3 < fitted.size(); ++i) {
        legKeys[i % 3] << fitted[i / 3] + (double(i % 3) - 1.0) * 0.3;
        legValues[i % 3] << r2[i];
    }
    double span2 = 1e-3;
    for (int i = 0; i < 3; ++i) {
        m_legBars[i]->setData(legKeys[i], legValues[i]);
        for (const double v : legValues[i])
            span2 = std::max(span2, std::abs(v));
    }
    m_residuals2->setVisible(!r2.empty());
    m_residuals2->xAxis->setRange(0, double(r.size() + sum.excludedRows.size()) + 1);
    m_residuals2->yAxis->setRange(-1.15 * span2, 1.15 * span2);
    m_residuals2->replot();
}

} // namespace hc::ui
