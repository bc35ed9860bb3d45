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
/// the poorly determined estimates flagged, and the residuals of both stages per measurement
/// (outliers marked).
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
        QString flag; ///< "poorly determined: …", empty when well determined
    };

    CalibrationWizard& m_wizard;
    QCustomPlot* m_residuals;  ///< stage 1: one bar length residual per pose
    QCustomPlot* m_residuals2; ///< stage 2: three actuator residuals per pose
    RecordTableModel<ParameterRow>* m_model;
    QTableView* m_table;
    QTextBrowser* m_identifiability;
    QLabel* m_problem;      ///< why the fit is not a result (the solver's message)
    QPushButton* m_refit;   ///< "Refit without pose 27": the explicit refit
    QCPBars *m_bars, *m_outlierBars;
    QCPBars* m_legBars[3];
};

} // namespace hc::ui
