#pragma once

#include "core/MachineRun.h"
#include "ui/acquire/MachineRunSetup.h"
#include "ui/acquire/RecordingPlot.h"

#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace hc::ui {

/// "Measure on the machine" with the controller's and the ball-bar's recordings: export the
/// plan's measurement program and pose sheet, load the two logs in a job (progress, Cancel),
/// look at both streams with the dwells found, exclude dwells, and accept the session.
class RecordingsPanel final : public QWidget {
    Q_OBJECT
public:
    explicit RecordingsPanel(QWidget* parent = nullptr);

    void setSetup(const MachineRunSetup& setup);
    /// The folder the program is exported to by default (created when missing).
    static QString defaultProgramFolder();

    /// Export without the file dialog (the dialog's choice; tests): the pose sheet goes next to
    /// the program as <name>-poses.csv.
    void exportProgramTo(const QString& programPath);
    /// Load the two recordings (and match the program's poses when `program` is given).
    void load(const QString& machineLog, const QString& ballbarLog, const QString& program);
    void cancelLoad();

    core::ProgramExportJob* exportJob() const { return m_exportJob; }
    core::RecordingLoadJob* loadJob() const { return m_loadJob; }
    /// The recordings loaded last (none after a failed or cancelled load).
    const std::optional<core::RecordingLoadResult>& loaded() const { return m_loaded; }
    RecordingPlot* plot() const { return m_plot; }
    /// Set a dwell (0-based, as listed) to be used or excluded; left-out dwells stay out.
    void setDwellUsed(int dwell, bool used);
    /// The session as accepted now, or why it cannot be.
    std::expected<MeasuredSession, QString> session() const;

signals:
    void accepted(const hc::ui::MeasuredSession& measured);
    /// The loaded recordings changed (a new load began, or one ended): a session shown before is gone.
    void discarded();

private:
    void chooseExport();
    void showLoaded();
    void updateDwells();
    void message(const QString& text, bool error = false);

    MachineRunSetup m_setup;
    QPushButton *m_export, *m_load, *m_cancel, *m_accept;
    QLineEdit *m_machineLog, *m_ballbarLog, *m_program;
    QComboBox* m_reading;
    QProgressBar* m_progress;
    RecordingPlot* m_plot;
    QTableWidget* m_dwells;
    QLabel *m_exportMessage, *m_summary;
    QPointer<core::ProgramExportJob> m_exportJob;
    QPointer<core::RecordingLoadJob> m_loadJob;
    std::optional<core::RecordingLoadResult> m_loaded;
    bool m_filling = false;
};

} // namespace hc::ui
