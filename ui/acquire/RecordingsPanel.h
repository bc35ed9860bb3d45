#pragma once

#include "core/MachineRun.h"
#include "ui/acquire/MachineRunSetup.h"
#include "ui/acquire/RecordingPlot.h"

#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace hc::ui {

/// "Measure on the machine" with the controller's and the ball-bar's recordings: export the
/// plan's measurement program and pose sheet, load the machine log and the ball-bar logs (one
/// per bar of a program on several bars, listed in program order) in a job (progress, Cancel),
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
    /// Load the recordings (and match the program's poses when `program` is given): the machine
    /// log and the ball-bar logs in program order (the list on the page shows them).
    void load(const QString& machineLog, const QStringList& ballbarLogs, const QString& program);
    /// The ball-bar logs as listed, in program order.
    QStringList ballbarLogs() const;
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
    void setBallbarLogs(const QStringList& logs);
    void addBallbarLogs();
    void moveBallbarLog(int by);
    void updateLogButtons();

    MachineRunSetup m_setup;
    QPushButton *m_export, *m_load, *m_cancel, *m_accept;
    QPushButton *m_addLog, *m_removeLog, *m_logUp, *m_logDown;
    QLineEdit *m_machineLog, *m_program;
    QListWidget* m_ballbarLogs;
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
