#pragma once

#include <QString>
#include "ui/RecordTableModel.h"

#include <QWizardPage>

class QCPBars;
class QCustomPlot;
class QLabel;
class QPushButton;
class QTableView;
class QTextBrowser;

namespace hc::ui {

class CalibrationWizard;

/// 5. Review: the estimates with their 1σ uncertainty, what the data can and cannot determine,
/// and the stage-1 residual per measurement (outliers marked).
class ReviewPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit ReviewPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    /// Only a plausible fit goes on to verification and saving.
    bool isComplete() const override;

private:
    /// One line of the parameter table.
    struct ParameterRow {
        int stage = 1;
        QString name, unit, meaning;
        double estimate = 0, sigma = 0;
    };

    CalibrationWizard& m_wizard;
    QCustomPlot* m_residuals;
    RecordTableModel<ParameterRow>* m_model;
    QTableView* m_table;
    QTextBrowser* m_identifiability;
    QLabel* m_problem;      ///< why the fit is not a result (the solver's message)
    QPushButton* m_refit;   ///< "Refit without pose 27": the explicit refit
    QCPBars *m_bars, *m_outlierBars;
};

} // namespace hc::ui
