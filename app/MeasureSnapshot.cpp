#include "app/MeasureSnapshot.h"

#include "core/TruthPresets.h"
#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/RecordingFiles.h"
#include "ui/acquire/ManualLengthsPanel.h"
#include "ui/acquire/RecordingsPanel.h"
#include "ui/wizard/AcquirePage.h"
#include "ui/wizard/CalibrationWizard.h"

#include <QApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QRadioButton>
#include <QTabWidget>
#include <QThread>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

namespace {

bool waitUntil(const std::function<bool()>& done, int timeoutMs)
{
    QDeadlineTimer deadline(timeoutMs);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(5);
    }
    return true;
}

/// The two logs of the program run on the paper's prototype, or why not.
QString simulateRun(const QString& program, const ui::CalibrationState& s, const QString& machineLog, const QString& ballbarLog)
{
    std::vector<model::AxisBlock> blocks;
    const auto read = storage::readAxisProgram(program, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        blocks.push_back(b);
        return {};
    });
    if (!read)
        return read.error().toString();
    const model::Machine truth{s.profile.geometry, core::truthPresetErrors(core::TruthPreset::Paper, 1)};
    solver::RecordingSimulationOptions o;
    o.centre = s.centre;
    o.barLengthMm = s.planOptions.radius;
    o.clockOffsetSeconds = 3.5;
    o.ballbarNoiseUm = 0.2;
    o.encoderNoiseUm = 0.05;
    o.disturbedPoses = {5};
    storage::RecordingWriter machine(machineLog), ballbar(ballbarLog);
    if (!machine.openMachineLog() || !ballbar.openBallbarLog(o.barLengthMm))
        return QApplication::translate("hc::app::Snapshot", "cannot write the simulated recordings");
    const auto summary = solver::simulateRecordings(
        truth, blocks, o, [&](const model::MachineSample& m) { return machine.write(m).has_value(); },
        [&](const model::BallbarSample& b) { return ballbar.write(b).has_value(); });
    if (!summary)
        return QString::fromStdString(summary.error().message);
    if (!machine.commit() || !ballbar.commit())
        return QApplication::translate("hc::app::Snapshot", "cannot write the simulated recordings");
    return {};
}

} // namespace

void snapshotMeasureOnMachine(ui::CalibrationWizard& wizard, const QString& workDir, const std::function<void(QWidget*, const QString&)>& save,
                              QStringList& problems)
{
    auto* page = qobject_cast<ui::AcquirePage*>(wizard.currentPage());
    auto* measure = page ? page->findChild<QRadioButton*>(u"measureOnMachine"_s) : nullptr;
    auto* simulate = page ? page->findChild<QRadioButton*>(u"simulateSession"_s) : nullptr;
    if (!page || !measure) {
        problems << QApplication::translate("hc::app::Snapshot", "the acquire page has no \"Measure on the machine\"");
        return;
    }
    const QSize size = wizard.size();
    measure->setChecked(true);
    ui::RecordingsPanel* panel = page->recordingsPanel();
    const QDir dir(workDir);
    const QString program = dir.filePath(u"measure.nc"_s);
    panel->exportProgramTo(program);
    if (!waitUntil([&]() { return panel->exportJob() && !panel->exportJob()->isRunning(); }, 60000)
        || panel->exportJob()->outcome() != core::JobBase::Outcome::Succeeded) {
        problems << QApplication::translate("hc::app::Snapshot", "the measurement program was not exported");
        return;
    }
    const QString machineLog = dir.filePath(u"machine.csv"_s), ballbarLog = dir.filePath(u"ballbar.csv"_s);
    if (const QString why = simulateRun(program, wizard.state(), machineLog, ballbarLog); !why.isEmpty()) {
        problems << why;
        return;
    }
    panel->load(machineLog, {ballbarLog}, program);
    if (!waitUntil([&]() { return panel->loadJob() && !panel->loadJob()->isRunning(); }, 120000) || !panel->loaded()) {
        problems << QApplication::translate("hc::app::Snapshot", "the simulated recordings were not loaded");
        return;
    }
    for (std::size_t i = 0; i < panel->loaded()->dwells.size(); ++i)
        if (panel->loaded()->dwells[i].measurement == 1)
            panel->setDwellUsed(static_cast<int>(i), false);
    wizard.resize(1024, 700);
    save(&wizard, u"06a-wizard-3-measure-1024x700.png"_s);
    // Maximised on a full-HD screen (the snapshot renders offscreen, whose own screen is small).
    wizard.resize(1920, 1040);
    save(&wizard, u"06b-wizard-3-measure-1920x1040.png"_s);
    wizard.showNormal();
    wizard.resize(size);

    // The manual table with a refused paste (the bad cell highlighted and named).
    auto* tabs = page->findChild<QTabWidget*>(u"measurePanel"_s);
    tabs->setCurrentIndex(1);
    ui::ManualLengthsPanel* manual = page->manualPanel();
    manual->paste(QString::fromLatin1("150.0012\n150.0031\n149.9987\n15O.0020\n"));
    save(&wizard, u"06c-wizard-3-measure-manual.png"_s);
    tabs->setCurrentIndex(0);
    if (simulate)
        simulate->setChecked(true);
}

} // namespace hc::app
