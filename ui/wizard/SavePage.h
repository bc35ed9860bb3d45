#pragma once

#include <QString>
#include "core/StoreCalibrationJob.h"

#include <QPointer>
#include <QWizardPage>

#include <expected>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace hc::storage {
class Database;
}

namespace hc::ui {

class CalibrationWizard;
class CircularReportViewer;
struct CalibrationState;
struct CompensationSource;

/// 7. Save and export: the session, its calibration and circular tests into the database (one
/// transaction), the parameter file and the PDF report of the Verify page's viewer.
class SavePage final : public QWizardPage {
    Q_OBJECT
public:
    SavePage(CalibrationWizard& wizard, CircularReportViewer* viewer, QWidget* parent = nullptr);

    void initializePage() override;
    bool validatePage() override;
    /// The identified model for "Compensate a program…" (the state must hold a calibration).
    CompensationSource compensationSource() const;

signals:
    /// The calibration is in the database (emitted when the page is left with it stored).
    void saved(qint64 sessionId, qint64 calibrationId);

private:
    static QString summaryText(const CalibrationState& s);
    /// Store session, calibration and tests on a worker; the state learns the ids once committed,
    /// then the files are written.
    void startStore(bool finishWhenDone);
    /// The parameter file and the PDF report; true (and saved()) when everything asked is done.
    bool writeFiles(QStringList done, QStringList problems);

    CalibrationWizard& m_wizard;
    CircularReportViewer* m_viewer;
    QCheckBox *m_store, *m_writeParams, *m_writePdf;
    QLineEdit *m_paramsPath, *m_pdfPath;
    QLabel* m_status;
    QPushButton* m_compensate;
    QPointer<core::StoreCalibrationJob> m_job;
    bool m_saved = false;         ///< everything asked for is stored and written
    bool m_finishPressed = false; ///< the user pressed Finish (close once saved)
    bool m_finishHooked = false;
};

} // namespace hc::ui
