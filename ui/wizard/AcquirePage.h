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

namespace hc::ui {

class CalibrationWizard;

/// 3. Acquire: import the session recorded on the machine, or simulate one on a virtual
/// prototype with preset true errors; the poses are listed as read.
class AcquirePage final : public QWizardPage {
    Q_OBJECT
public:
    explicit AcquirePage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;

private:
    /// One line of the pose table.
    struct MeasurementView {
        int index = 0;
        model::Measurement m;
    };

    void fail(const QString& text);
    void acquire();
    void show(const core::AcquiredSession& acquired);

    CalibrationWizard& m_wizard;
    RecordTableModel<MeasurementView>* m_model;
    QRadioButton *m_import, *m_simulate;
    QLineEdit* m_path;
    QComboBox* m_preset;
    QSpinBox* m_seed;
    QDoubleSpinBox* m_noise;
    QPushButton* m_acquire;
    QLabel* m_message;
    QPointer<core::AcquireJob> m_job;
};

} // namespace hc::ui
