#pragma once

#include "core/AcquireJob.h"
#include "model/Measurement.h"

#include <QPointer>
#include "ui/RecordTableModel.h"

#include <QWizardPage>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTableView;
class QTabWidget;

namespace hc::ui {

class CalibrationWizard;
class ManualLengthsPanel;
class RecordingsPanel;
struct MeasuredSession;

/// 3. Acquire: import a session file, simulate one on a virtual prototype with preset true
/// errors, or measure on the machine (export the program, load the two recordings, or type the
/// lengths); the poses are listed as read.
class AcquirePage final : public QWizardPage {
    Q_OBJECT
public:
    explicit AcquirePage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;

    RecordingsPanel* recordingsPanel() const { return m_recordings; }
    ManualLengthsPanel* manualPanel() const { return m_manual; }

private:
    /// One line of the pose table.
    struct MeasurementView {
        int index = 0;
        model::Measurement m;
    };

    void fail(const QString& text);
    void acquire();
    void show(const core::AcquiredSession& acquired, bool fromFile);
    void take(const MeasuredSession& measured, bool fromRecordings);
    void showPoses();
    void updateMode();

    CalibrationWizard& m_wizard;
    RecordTableModel<MeasurementView>* m_model;
    QRadioButton *m_import, *m_simulate, *m_measure;
    QTabWidget* m_measurePanel;
    RecordingsPanel* m_recordings;
    ManualLengthsPanel* m_manual;
    QTableView* m_table;
    QLineEdit* m_path;
    QComboBox* m_preset;
    QSpinBox* m_seed;
    QDoubleSpinBox* m_noise;
    QPushButton* m_acquire;
    QLabel* m_message;
    QPointer<core::AcquireJob> m_job;
    bool m_fromRecordings = false; ///< the session shown was taken from the loaded recordings
};

} // namespace hc::ui
