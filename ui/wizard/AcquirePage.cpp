#include "ui/wizard/AcquirePage.h"

#include "core/TruthPresets.h"
#include "solver/Prototype.h"
#include "storage/Importers.h"
#include "ui/RecordTableModel.h"
#include "ui/SolverText.h"
#include "ui/acquire/ManualLengthsPanel.h"
#include "ui/acquire/RecordingsPanel.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

AcquirePage::AcquirePage(CalibrationWizard& wizard, QWidget* parent) : QWizardPage(parent), m_wizard(wizard)
{
    setTitle(tr("Acquire measurements"));
    setSubTitle(tr("Import a session file, simulate one on a virtual prototype, or measure on the machine."));
    using MV = MeasurementView;
    auto deg = [](int j) { return [j](const MV& v) { return formatNumber(v.m.encodersDeg[j], 4); }; };
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    m_model = new RecordTableModel<MV>(
        {
            {tr("#"), [](const MV& v) { return QString::number(v.index); }, [](const MV& v) { return v.index; }, right},
            {tr("θ1 (°)"), deg(0), {}, right},
            {tr("θ2 (°)"), deg(1), {}, right},
            {tr("t3 (mm)"), deg(2), {}, right},
            {tr("θ4 (°)"), deg(3), {}, right},
            {tr("θ5 (°)"), deg(4), {}, right},
            {tr("d1 (mm)"), [](const MV& v) { return formatNumber(v.m.actuators[0], 4); }, {}, right},
            {tr("d2 (mm)"), [](const MV& v) { return formatNumber(v.m.actuators[1], 4); }, {}, right},
            {tr("d3 (mm)"), [](const MV& v) { return formatNumber(v.m.actuators[2], 4); }, {}, right},
            {tr("Length (mm)"), [](const MV& v) { return formatNumber(v.m.length, 5); }, {}, right},
        },
        this);

    m_import = new QRadioButton(tr("&Import a session file"), this);
    m_simulate = new QRadioButton(tr("&Simulate on a virtual prototype"), this);
    m_simulate->setChecked(true);
    m_simulate->setObjectName(u"simulateSession"_s);
    m_measure = new QRadioButton(tr("&Measure on the machine"), this);
    m_measure->setObjectName(u"measureOnMachine"_s);
    m_path = new QLineEdit(this);
    m_path->setObjectName(u"sessionPath"_s);
    m_path->setPlaceholderText(tr("session.csv"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    m_preset = new QComboBox(this);
    m_preset->setObjectName(u"errorPreset"_s);
    m_preset->addItem(tr("Paper's assumed errors (Table 4)"), int(core::TruthPreset::Paper));
    m_preset->addItem(tr("Random errors (±25″, ±25 µm)"), int(core::TruthPreset::Random));
    m_preset->addItem(tr("No errors (nominal machine)"), int(core::TruthPreset::Nominal));
    m_seed = new QSpinBox(this);
    m_seed->setRange(1, 1'000'000);
    m_seed->setValue(1);
    m_seed->setObjectName(u"seed"_s);
    m_noise = doubleSpinBox(this, 0, 50, 0.5, 2, tr(" µm"), u"noise"_s);
    m_acquire = new QPushButton(tr("&Acquire"), this);
    m_acquire->setObjectName(u"acquire"_s);
    m_message = new QLabel(this);
    m_message->setWordWrap(true);
    m_message->setObjectName(u"acquireMessage"_s);

    auto* grid = new QGridLayout;
    grid->addWidget(m_import, 0, 0);
    grid->addWidget(m_path, 0, 1, 1, 4);
    grid->addWidget(browse, 0, 5);
    grid->addWidget(m_simulate, 1, 0);
    grid->addWidget(m_preset, 1, 1);
    grid->addWidget(new QLabel(tr("Seed:"), this), 1, 2);
    grid->addWidget(m_seed, 1, 3);
    grid->addWidget(new QLabel(tr("Noise ±:"), this), 1, 4);
    grid->addWidget(m_noise, 1, 5);
    grid->addWidget(m_measure, 2, 0, 1, 6);
    grid->setColumnStretch(1, 1);
    auto* table = new QTableView(this);
    m_table = table;
    table->setModel(m_model);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_measurePanel = new QTabWidget(this);
    m_measurePanel->setObjectName(u"measurePanel"_s);
    m_recordings = new RecordingsPanel(m_measurePanel);
    m_manual = new ManualLengthsPanel(m_measurePanel);
    m_measurePanel->addTab(m_recordings, tr("Recordings"));
    m_measurePanel->addTab(m_manual, tr("Manual entry"));
    m_measurePanel->hide();
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    auto* row = new QHBoxLayout;
    row->addWidget(m_acquire);
    row->addWidget(m_message, 1);
    layout->addLayout(row);
    layout->addWidget(table, 1);
    layout->addWidget(m_measurePanel, 1);

    connect(browse, &QPushButton::clicked, this, [this]() {
        const QString p = QFileDialog::getOpenFileName(this, tr("Import measurement session"), QString(), tr("Session files (*.csv)"));
        if (!p.isEmpty()) {
            m_path->setText(p);
            m_import->setChecked(true);
        }
    });
    connect(m_acquire, &QPushButton::clicked, this, [this]() { acquire(); });
    for (QRadioButton* mode : {m_import, m_simulate, m_measure})
        connect(mode, &QRadioButton::toggled, this, [this]() { updateMode(); });
    connect(m_recordings, &RecordingsPanel::accepted, this, [this](const MeasuredSession& m) { take(m, true); });
    connect(m_manual, &ManualLengthsPanel::accepted, this, [this](const MeasuredSession& m) { take(m, false); });
    connect(m_recordings, &RecordingsPanel::discarded, this, [this]() {
        // New recordings are being read: a session taken from the previous ones is not kept.
        auto& s = m_wizard.state();
        if (s.session && m_fromRecordings) {
            s.clearSession();
            m_model->setRecords({});
            m_message->clear();
            emit completeChanged();
        }
    });
}

void AcquirePage::updateMode()
{
    const bool measure = m_measure->isChecked();
    m_measurePanel->setVisible(measure);
    m_table->setVisible(!measure);
    m_acquire->setVisible(!measure);
}

void AcquirePage::take(const MeasuredSession& measured, bool fromRecordings)
{
    auto& s = m_wizard.state();
    s.clearSession();
    m_fromRecordings = fromRecordings;
    s.session = measured.session;
    s.source = measured.source;
    s.excludedReasons = measured.excludedReasons;
    for (const auto& [row, reason] : measured.excludedReasons)
        s.identification.excludedRows.push_back(row);
    showPoses();
    if (const auto problem = solver::checkSession(*s.session, s.identification)) {
        fail(tr("%1 poses taken, but the session cannot be identified: %2").arg(QString::number(s.session->measurements.size()), findingText(*problem, {})));
        s.session.reset();
    } else {
        m_message->setText(tr("%1 poses ready (measured on the machine: %2; %3 excluded).")
                               .arg(s.session->measurements.size())
                               .arg(s.source.fileName)
                               .arg(measured.excludedReasons.size()));
    }
    emit completeChanged();
}

void AcquirePage::showPoses()
{
    const auto& s = m_wizard.state();
    QList<MeasurementView> rows;
    if (s.session)
        for (std::size_t i = 0; i < s.session->measurements.size(); ++i)
            rows.append({int(i) + 1, s.session->measurements[i]});
    m_model->setRecords(rows);
}

void AcquirePage::initializePage()
{
    const auto& s = m_wizard.state();
    m_noise->setValue(s.accuracyUm);
    const MachineRunSetup setup{s.profile, s.centre, s.barLengthMm, s.planOptions, s.plan, s.predictedP95Um};
    m_recordings->setSetup(setup);
    m_manual->setSetup(setup);
    if (!s.session) {
        // Discarded by a change on an earlier page: show nothing stale.
        m_model->setRecords({});
        m_message->clear();
    }
}

bool AcquirePage::isComplete() const { return m_wizard.state().session.has_value(); }

void AcquirePage::fail(const QString& text)
{
    m_message->setText(u"<span style='color:#b00020'>%1</span>"_s.arg(text.toHtmlEscaped()));
}

void AcquirePage::acquire()
{
    auto& s = m_wizard.state();
    s.clearSession();
    m_fromRecordings = false;
    m_model->setRecords({});
    core::AcquireJobParams params;
    if (m_import->isChecked()) {
        params.kind = core::AcquireJobParams::Kind::Import;
        params.path = m_path->text();
    } else {
        if (!s.plan) {
            fail(tr("Go back and compute a plan first."));
            emit completeChanged();
            return;
        }
        params.kind = core::AcquireJobParams::Kind::Simulate;
        params.geometry = s.profile.geometry;
        params.centre = s.centre;
        params.poses = s.plan->poses;
        params.preset = static_cast<core::TruthPreset>(m_preset->currentData().toInt());
        params.seed = std::uint64_t(m_seed->value());
        params.noiseUm = m_noise->value();
        params.barLengthMm = s.barLengthMm;
    }
    // Read or simulated on a worker; a newer request replaces one still running.
    delete m_job;
    m_job = core::makeAcquireJob(std::move(params), this);
    core::AcquireJob* job = m_job;
    const bool importing = m_import->isChecked();
    connect(job, &core::JobBase::succeeded, this, [this, job, importing]() { show(*job->result(), importing); });
    connect(job, &core::JobBase::failed, this, [this, importing](const QString& message) {
        auto& state = m_wizard.state();
        if (importing) {
            state.rejectedRows = message;
            fail(tr("The file was refused, nothing was imported: %1").arg(message));
        } else {
            fail(tr("Simulation failed: %1").arg(message));
        }
        m_acquire->setEnabled(true);
        emit completeChanged();
    });
    m_acquire->setEnabled(false);
    m_message->setText(importing ? tr("Reading %1…").arg(m_path->text()) : tr("Simulating the session…"));
    job->start();
    emit completeChanged();
}

void AcquirePage::cleanupPage()
{
    delete m_job; // going Back: a read or simulation still running is not wanted any more
    m_acquire->setEnabled(true);
}

void AcquirePage::show(const core::AcquiredSession& acquired, bool fromFile)
{
    m_acquire->setEnabled(true);
    auto& s = m_wizard.state();
    s.session = acquired.session;
    s.source = acquired.source;
    s.sessionFromFile = fromFile;
    if (fromFile) {
        s.centre = s.session->centre;
        s.rejectedRows.clear();
    }
    QList<MeasurementView> rows;
    for (std::size_t i = 0; i < s.session->measurements.size(); ++i)
        rows.append({int(i) + 1, s.session->measurements[i]});
    m_model->setRecords(rows);
    if (acquired.problem) {
        fail(tr("%1 poses read, but the session cannot be identified: %2").arg(QString::number(rows.size()), findingText(*acquired.problem, {})));
        s.session.reset();
    } else {
        m_message->setText(tr("%1 poses ready (%2).")
                               .arg(rows.size())
                               .arg(s.source.kind == storage::SessionSource::Kind::Simulated ? tr("simulated, seed %1").arg(s.source.seed)
                                    : s.source.kind == storage::SessionSource::Kind::Machine   ? tr("measured on the machine: %1").arg(s.source.fileName)
                                                                                               : tr("imported from %1").arg(s.source.fileName)));
    }
    emit completeChanged();
}

} // namespace hc::ui
