#pragma once

#include <Eigen/Core>

#include <QWizardPage>

#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace hc::ui {

class CalibrationWizard;

/// 1. Machine and set-up: the profile, the ball-bar centre, bar length and accuracy, the air
/// temperature and the operator. A new machine, centre or bar discards the plan and all after it.
class SetupPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit SetupPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

private:
    /// What this page set last (an imported session may have moved the state's centre since).
    struct Committed {
        qint64 profileId = 0;
        Eigen::Vector3d centre;
        double barLengthMm = 0;
    };

    CalibrationWizard& m_wizard;
    std::optional<Committed> m_committed;
    QComboBox* m_profile;
    QDoubleSpinBox *m_cx, *m_cy, *m_cz, *m_bar, *m_accuracy, *m_temperature;
    QCheckBox* m_temperatureKnown;
    QLineEdit* m_operator;
};

} // namespace hc::ui
