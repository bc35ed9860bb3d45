#pragma once

#include <QString>
#include "core/StoreCalibrationJob.h"

#include <QPointer>
#include <QWizardPage>

#include <expected>
#include <memory>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace hc::storage {
class Database;
class StagedFiles;
}

namespace hc::ui {

class CalibrationWizard;
class CircularReportViewer;
struct CalibrationState;
struct CompensationSource;

/// 7. Save and export: the session, its calibration and circular tests into the database (one
/// transaction), the parameter file and the PDF report of the Verify page's viewer -- all or
/// nothing: the files are staged first (storage::StagedFiles), put in place as the database
/// transaction's last step, and taken back when the commit fails; a failure anywhere leaves no
/// file, no folder and no record.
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
    /// The parameter file and the PDF report, written to temporaries beside their targets;
    /// `done` learns what will be reported once they are in place.
    std::expected<std::shared_ptr<storage::StagedFiles>, QString> stageFiles(QStringList& done);
    /// Store session, calibration and tests on a worker; the staged files are put in place inside
    /// the transaction; the state learns the ids once committed.
    void startStore(std::shared_ptr<storage::StagedFiles> files, QStringList done, bool finishWhenDone);
    void showProblem(const QString& problem);
    /// Everything is saved: say so, and saved() when stored.
    void reportSaved(const QStringList& done);
    /// A Browse button for `edit`: a save-file dialog starting at its path.
    QPushButton* browseButton(QLineEdit* edit, const QString& caption, const QString& filter);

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
