#pragma once

#include <QString>
#include <QWizardPage>

#include <expected>

class QCheckBox;
class QLabel;
class QLineEdit;

namespace hc::storage {
class Database;
}

namespace hc::ui {

class CalibrationWizard;
class CircularReportViewer;
struct CalibrationState;

/// 7. Save and export: the session, its calibration and circular tests into the database (one
/// transaction), the parameter file and the PDF report of the Verify page's viewer.
class SavePage final : public QWizardPage {
    Q_OBJECT
public:
    SavePage(CalibrationWizard& wizard, CircularReportViewer* viewer, QWidget* parent = nullptr);

    void initializePage() override;
    bool validatePage() override;

signals:
    /// The calibration is in the database (emitted when the page is left with it stored).
    void saved(qint64 sessionId, qint64 calibrationId);

private:
    static QString summaryText(const CalibrationState& s);
    /// Store session, calibration and tests; the state learns the ids once committed.
    std::expected<void, QString> store(storage::Database& db);

    CalibrationWizard& m_wizard;
    CircularReportViewer* m_viewer;
    QCheckBox *m_store, *m_writeParams, *m_writePdf;
    QLineEdit *m_paramsPath, *m_pdfPath;
    QLabel* m_status;
};

} // namespace hc::ui
