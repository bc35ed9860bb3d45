#include "ui/wizard/SetupPage.h"

#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

SetupPage::SetupPage(CalibrationWizard& wizard, QWidget* parent) : QWizardPage(parent), m_wizard(wizard)
{
    setTitle(tr("Machine and set-up"));
    setSubTitle(tr("Choose the machine profile and describe how the ball-bar is mounted."));
    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
    m_profile = new QComboBox(this);
    m_profile->setObjectName(u"profile"_s);
    m_profile->setMinimumWidth(360);
    form->addRow(tr("Machine &profile:"), m_profile);
    auto* centre = new QHBoxLayout;
    m_cx = doubleSpinBox(this, -5000, 5000, 0, 3, tr(" mm"), u"centreX"_s);
    m_cy = doubleSpinBox(this, -5000, 5000, 0, 3, tr(" mm"), u"centreY"_s);
    m_cz = doubleSpinBox(this, -5000, 5000, 1500, 3, tr(" mm"), u"centreZ"_s);
    centre->addWidget(new QLabel(tr("x"), this));
    centre->addWidget(m_cx);
    centre->addWidget(new QLabel(tr("y"), this));
    centre->addWidget(m_cy);
    centre->addWidget(new QLabel(tr("z"), this));
    centre->addWidget(m_cz);
    centre->addStretch(1);
    form->addRow(tr("Ball-bar centre (nominal):"), centre);
    m_bar = doubleSpinBox(this, 1, 2000, 150, 3, tr(" mm"), u"barLength"_s);
    form->addRow(tr("&Bar length:"), m_bar);
    m_accuracy = doubleSpinBox(this, 0.01, 100, 0.5, 2, tr(" µm"), u"accuracy"_s);
    form->addRow(tr("Bar &accuracy (±):"), m_accuracy);
    m_temperature = doubleSpinBox(this, -20, 60, 20, 1, tr(" °C"), u"temperature"_s);
    m_temperatureKnown = new QCheckBox(tr("recorded"), this);
    m_temperatureKnown->setChecked(true);
    auto* t = new QHBoxLayout;
    t->addWidget(m_temperature);
    t->addWidget(m_temperatureKnown);
    t->addStretch(1);
    form->addRow(tr("Air temperature:"), t);
    m_operator = new QLineEdit(this);
    m_operator->setObjectName(u"operator"_s);
    m_operator->setMinimumWidth(360);
    form->addRow(tr("&Operator:"), m_operator);
    auto* hint = new QLabel(tr("The paper's set-up: centre (0, 0, 1500) mm, a 150 mm bar (Renishaw QC10, ±0.5 µm)."), this);
    hint->setWordWrap(true);
    hint->setEnabled(false);
    form->addRow(hint);
    connect(m_profile, &QComboBox::currentIndexChanged, this, [this]() { emit completeChanged(); });
}

void SetupPage::initializePage()
{
    const QSignalBlocker block(m_profile);
    const qint64 current = m_profile->currentData().toLongLong();
    m_profile->clear();
    for (const auto& p : m_wizard.profiles())
        m_profile->addItem(p.name, p.id);
    const int index = m_profile->findData(current ? current : m_wizard.state().profile.id);
    m_profile->setCurrentIndex(index >= 0 ? index : 0);
}

bool SetupPage::isComplete() const { return m_profile->currentIndex() >= 0; }

bool SetupPage::validatePage()
{
    auto& s = m_wizard.state();
    const storage::MachineProfile profile = m_wizard.profiles().value(m_profile->currentIndex());
    const Eigen::Vector3d centre(m_cx->value(), m_cy->value(), m_cz->value());
    // Compared with what this page set last (an imported session may have moved s.centre):
    // a new machine, centre or bar invalidates the plan and everything computed from it.
    const Committed now{profile.id, centre, m_bar->value()};
    if (!m_committed || m_committed->profileId != now.profileId || m_committed->centre != now.centre
        || m_committed->barLengthMm != now.barLengthMm || s.profile.id != profile.id) {
        s.clearPlan();
        s.profile = profile;
        s.centre = centre;
        s.barLengthMm = now.barLengthMm;
    }
    m_committed = now;
    s.accuracyUm = m_accuracy->value();
    s.temperatureC = m_temperatureKnown->isChecked() ? std::optional<double>(m_temperature->value()) : std::nullopt;
    s.operatorName = m_operator->text().trimmed();
    return true;
}

} // namespace hc::ui
