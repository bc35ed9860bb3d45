// "Measure on the machine" on the acquire page (issue 9, in the window): the plan's program
// exported, recordings simulated on the virtual prototype from that very program, loaded through
// the page in a job, the dwells and the clock offset shown, one dwell excluded by the operator,
// the session accepted and stored; a cancelled load stores nothing; a manual paste with a bad
// cell is refused naming it. A program on several bars exported from the window (before or after
// the plan page's prediction) is the command's; its recordings, one ball-bar log per bar, load in
// program order and give the session `hybridcal assemble` gives; a wrong order, the same log
// twice or a log of a bar the plan does not use is refused naming the file.

#include "core/MachineRun.h"
#include "core/TruthPresets.h"
#include "model/Units.h"
#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/RecordingFiles.h"
#include "storage/NumberFormat.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "tests/ProcessRunner.h"
#include "tests/TestData.h"
#include "ui/acquire/ManualLengthsPanel.h"
#include "ui/acquire/RecordingPlot.h"
#include "ui/acquire/RecordingsPanel.h"
#include "ui/wizard/AcquirePage.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QSet>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace hc;
using namespace Qt::Literals::StringLiterals;
using ui::CalibrationWizard;

namespace {

constexpr double kOffsetS = 7.25;
constexpr int kDisturbedPose = 5;

storage::Database openDb(const QString& path)
{
    auto db = storage::Database::open(path);
    if (!db)
        qFatal("cannot open %s", qPrintable(db.error().toString()));
    return std::move(*db);
}

/// The two logs of `program` run on `truth` (a clock offset, noise, one vibrating dwell).
QString simulate(const QString& program, const model::Machine& truth, const ui::CalibrationState& s, const QString& machineLog,
                 const QString& ballbarLog)
{
    std::vector<model::AxisBlock> blocks;
    const auto read = storage::readAxisProgram(program, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        blocks.push_back(b);
        return {};
    });
    if (!read)
        return read.error().toString();
    solver::RecordingSimulationOptions o;
    o.centre = s.centre;
    o.barLengthMm = s.planOptions.radius;
    o.clockOffsetSeconds = kOffsetS;
    o.ballbarNoiseUm = 0.2;
    o.encoderNoiseUm = 0.05;
    o.disturbedPoses = {kDisturbedPose};
    o.seed = 3;
    storage::RecordingWriter machine(machineLog), ballbar(ballbarLog);
    if (!machine.openMachineLog() || !ballbar.openBallbarLog(o.barLengthMm))
        return u"cannot open the logs"_s;
    const auto summary = solver::simulateRecordings(
        truth, blocks, o, [&](const model::MachineSample& m) { return machine.write(m).has_value(); },
        [&](const model::BallbarSample& b) { return ballbar.write(b).has_value(); });
    if (!summary)
        return QString::fromStdString(summary.error().message);
    if (!machine.commit() || !ballbar.commit())
        return u"cannot commit the logs"_s;
    return {};
}

/// |measured − true| of the worst measurement (µm): the truth's centre-to-tool distance at the
/// session's averaged readings.
double worstLengthErrorUm(const model::MeasurementSession& session, const model::Machine& truth)
{
    const Eigen::Vector3d centre = session.centre + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);
    double worst = 0;
    for (const model::Measurement& m : session.measurements) {
        const model::ToolPose tool = model::forwardKinematics(truth, m.readings());
        worst = std::max(worst, std::abs((tool.q - centre).norm() - m.length) * 1000.0);
    }
    return worst;
}

} // namespace

class TestMeasureOnMachine final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    static ui::AcquirePage* toAcquire(CalibrationWizard& wizard)
    {
        wizard.show();
        if (!QTest::qWaitForWindowExposed(&wizard))
            return nullptr;
        wizard.next();
        if (wizard.currentId() != CalibrationWizard::Plan || !QTest::qWaitFor([&]() { return wizard.currentPage()->isComplete(); }, 60000))
            return nullptr;
        wizard.next();
        if (wizard.currentId() != CalibrationWizard::Acquire)
            return nullptr;
        auto* page = qobject_cast<ui::AcquirePage*>(wizard.currentPage());
        if (auto* measure = page ? page->findChild<QRadioButton*>(u"measureOnMachine"_s) : nullptr)
            measure->setChecked(true);
        return page;
    }

private slots:
    void initTestCase()
    {
        // The default program folder is created under the documents folder: a private one here.
        qputenv("HOME", m_dir.filePath(u"home"_s).toLocal8Bit());
        qunsetenv("XDG_CONFIG_HOME");
    }

    void recordingsBecomeTheSession()
    {
        auto db = openDb(m_dir.filePath(u"measure.sqlite"_s));
        auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles.has_value() && !profiles->isEmpty());
        CalibrationWizard wizard(*profiles, &db);
        wizard.resize(1024, 700);
        ui::AcquirePage* page = toAcquire(wizard);
        QVERIFY(page);
        QVERIFY(page->findChild<QTabWidget*>(u"measurePanel"_s)->isVisible());
        QVERIFY(!page->isComplete());
        const ui::CalibrationState& s = wizard.state();
        const int poses = static_cast<int>(s.plan->poses.size());

        // 1. The program and its pose sheet, through the existing writer, in a job.
        ui::RecordingsPanel* panel = page->recordingsPanel();
        const QString program = m_dir.filePath(u"run.nc"_s);
        panel->exportProgramTo(program);
        QVERIFY(panel->exportJob());
        QTRY_VERIFY_WITH_TIMEOUT(!panel->exportJob()->isRunning(), 60000);
        QCOMPARE(panel->exportJob()->outcome(), core::JobBase::Outcome::Succeeded);
        QCOMPARE(panel->exportJob()->result()->poses, poses);
        QVERIFY(QFile::exists(m_dir.filePath(u"run-poses.csv"_s)));
        const QString folder = ui::RecordingsPanel::defaultProgramFolder();
        QVERIFY2(folder.startsWith(m_dir.path()) && QDir(folder).exists(), qPrintable(folder));

        // Recordings of that program on a prototype with the paper's errors.
        const model::Machine truth{s.profile.geometry, core::truthPresetErrors(core::TruthPreset::Paper, 1)};
        const QString machineLog = m_dir.filePath(u"machine.csv"_s), ballbarLog = m_dir.filePath(u"ballbar.csv"_s);
        const QString simulated = simulate(program, truth, s, machineLog, ballbarLog);
        QVERIFY2(simulated.isEmpty(), qPrintable(simulated));

        // 2. A load cancelled at once stores nothing and shows nothing.
        panel->load(machineLog, {ballbarLog}, program);
        QVERIFY(panel->loadJob());
        panel->cancelLoad();
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 60000);
        QCOMPARE(panel->loadJob()->outcome(), core::JobBase::Outcome::Canceled);
        QVERIFY(!panel->loaded().has_value());
        auto* progress = panel->findChild<QProgressBar*>(u"loadProgress"_s);
        QVERIFY(progress);
        QTRY_VERIFY(!progress->isVisible()); // shown only while a load runs
        QVERIFY(!panel->findChild<QPushButton*>(u"acceptRecordings"_s)->isEnabled());
        QCOMPARE(panel->findChild<QTableWidget*>(u"dwellTable"_s)->rowCount(), 0);
        QVERIFY(!s.session.has_value());
        QVERIFY(!page->isComplete());

        // 3. The real load: the window stays responsive while the job runs.
        panel->load(machineLog, {ballbarLog}, program);
        QVERIFY(progress->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 60000);
        QVERIFY2(panel->loadJob()->outcome() == core::JobBase::Outcome::Succeeded, qPrintable(panel->loadJob()->errorMessage()));
        // Finished: the bar is gone and reset, not left full beside the result.
        QTRY_VERIFY(!progress->isVisible());
        QCOMPARE(progress->value(), 0);
        QVERIFY(panel->loaded().has_value());
        const core::RecordingLoadResult& loaded = *panel->loaded();
        const solver::AssemblyResult& a = loaded.outcome.result;
        QVERIFY(a.clockOffsetEstimated);
        QVERIFY2(std::abs(a.clockOffsetSeconds - kOffsetS) <= 0.01, qPrintable(QString::number(a.clockOffsetSeconds)));
        QCOMPARE(a.missingPoses, std::vector<int>{kDisturbedPose});
        QCOMPARE(int(a.session.measurements.size()), poses - 1);
        auto* table = panel->findChild<QTableWidget*>(u"dwellTable"_s);
        QCOMPARE(table->rowCount(), int(loaded.dwells.size()));
        // The disturbed dwell is listed as left out, with its pose and reason, unchecked and not checkable.
        int disturbedRow = -1;
        for (int r = 0; r < table->rowCount(); ++r)
            if (loaded.dwells[std::size_t(r)].pose == kDisturbedPose)
                disturbedRow = r;
        QVERIFY(disturbedRow >= 0);
        QVERIFY(table->item(disturbedRow, 8)->text().contains(u"standard deviation"_s));
        QVERIFY(!(table->item(disturbedRow, 0)->flags() & Qt::ItemIsUserCheckable));
        QCOMPARE(table->item(disturbedRow, 4)->text(), QString::number(kDisturbedPose));
        // The plot: the offset named, every dwell shaded, the left-out one labelled with its
        // reason, and never more points than pixel columns.
        ui::RecordingPlot* plot = panel->plot();
        QVERIFY2(plot->offsetText().contains(ui::formatNumber(a.clockOffsetSeconds, 3)), qPrintable(plot->offsetText()));
        QCOMPARE(plot->shadedDwells(ui::RecordingPlot::DwellState::LeftOut), int(a.leftOut.size()));
        QCOMPARE(plot->shadedDwells(ui::RecordingPlot::DwellState::Measured), poses - 1);
        bool labelled = false;
        for (const QString& label : plot->leftOutLabels())
            labelled = labelled || label == u"%1: noisy bar"_s.arg(disturbedRow + 1);
        QVERIFY2(labelled, qPrintable(plot->leftOutLabels().join(u" | "_s)));
        QTRY_VERIFY(plot->plottedPoints() > 10);
        // Once the plot has laid itself out (the axis labels take their room), one min/max pair per pixel column.
        QTRY_VERIFY2(plot->plottedPoints() <= plot->plotWidthPixels() && plot->plottedPoints() > plot->plotWidthPixels() / 2,
                     qPrintable(u"%1 points, %2 px"_s.arg(plot->plottedPoints()).arg(plot->plotWidthPixels())));
        QVERIFY(loaded.outcome.machineRows > 10 * plot->plotWidthPixels());

        // 4. The operator excludes the dwell of the first measurement.
        int firstMeasurement = -1;
        for (int r = 0; r < table->rowCount() && firstMeasurement < 0; ++r)
            if (loaded.dwells[std::size_t(r)].measurement == 0)
                firstMeasurement = r;
        QVERIFY(firstMeasurement >= 0);
        QVERIFY(!s.session.has_value()); // nothing is taken before the operator accepts
        panel->setDwellUsed(firstMeasurement, false);
        QCOMPARE(table->item(firstMeasurement, 0)->checkState(), Qt::Unchecked);
        QCOMPARE(plot->shadedDwells(ui::RecordingPlot::DwellState::Excluded), 1);
        QVERIFY(plot->leftOutLabels().contains(u"%1: excluded"_s.arg(firstMeasurement + 1)));
        QVERIFY(!page->isComplete());

        // 5. Accepted: the session of the wizard, its excluded row stored with the reason.
        auto* accept = panel->findChild<QPushButton*>(u"acceptRecordings"_s);
        QVERIFY(accept->isEnabled());
        accept->click();
        QVERIFY2(page->isComplete(), qPrintable(page->findChild<QLabel*>(u"acquireMessage"_s)->text()));
        QCOMPARE(int(s.session->measurements.size()), poses - 1);
        QCOMPARE(s.identification.excludedRows, std::vector<int>{1});
        QVERIFY(s.session->clockOffsetSeconds.has_value());
        const double worst = worstLengthErrorUm(*s.session, truth);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));

        const storage::SessionRecord record = s.sessionRecord();
        const auto id = storage::SessionRepository(db).add(record);
        QVERIFY2(id.has_value(), qPrintable(id ? QString() : id.error().toString()));
        const auto stored = storage::SessionRepository(db).get(*id);
        QVERIFY(stored.has_value());
        QCOMPARE(int(stored->rows.size()), poses - 1);
        QVERIFY(stored->rows[0].excluded);
        QCOMPARE(stored->rows[0].excludedReason, u"excluded by the operator"_s);
        for (int r = 1; r < stored->rows.size(); ++r)
            QVERIFY(!stored->rows[r].excluded);
        QVERIFY(stored->clockOffsetSeconds.has_value());
        QVERIFY(std::abs(*stored->clockOffsetSeconds - kOffsetS) <= 0.01);
        for (int r = 0; r < stored->rows.size(); ++r)
            QVERIFY(std::abs(stored->rows[r].measurement.length - s.session->measurements[std::size_t(r)].length) < 1e-9);
    }

    void multiBarProgramIsTheCommandLines()
    {
        // A profile with three bars: the plan page's "use the profile's bars" plans the optimal
        // plan across them (in a job), says which bars it kept, and the program the acquire page
        // exports is the one `hybridcal program --bars profile` writes for the same plan, byte
        // for byte (header, poses, bar stops), with the same pose sheet. The session record keeps
        // the bars and the machine source and reads them back.
        const QString dbPath = m_dir.filePath(u"bars.sqlite"_s);
        auto db = openDb(dbPath);
        auto prototype = storage::ProfileRepository(db).findByName(QString::fromUtf16(storage::kPaperPrototypeName));
        QVERIFY(prototype.has_value());
        storage::MachineProfile three = *prototype;
        three.id = 0;
        three.name = u"Three bars"_s;
        three.ballbar.nominalLengthsMm = {300.0, 100.0, 150.0};
        const auto added = storage::ProfileRepository(db).add(three);
        QVERIFY2(added, added ? "" : qPrintable(added.error().toString()));
        const auto stored = storage::ProfileRepository(db).get(*added);
        QVERIFY(stored.has_value());
        CalibrationWizard wizard(QList<storage::MachineProfile>{*stored}, &db);
        wizard.resize(1024, 700);
        wizard.show();
        QVERIFY(QTest::qWaitForWindowExposed(&wizard));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Plan));
        QWizardPage* plan = wizard.currentPage();
        auto* bars = plan->findChild<QCheckBox*>(u"profileBars"_s);
        QVERIFY(bars);
        QVERIFY(!bars->isEnabled()); // the paper plan lies on one sphere
        plan->findChild<QRadioButton*>(u"optimalPlan"_s)->setChecked(true);
        QVERIFY(bars->isEnabled());
        QVERIFY2(bars->toolTip().contains(u"100, 150, 300 mm"_s), qPrintable(bars->toolTip()));
        bars->setChecked(true);
        const ui::CalibrationState& s = wizard.state();
        QCOMPARE(s.planOptions.bars, (std::vector<double>{100.0, 150.0, 300.0}));
        QTRY_VERIFY_WITH_TIMEOUT(plan->isComplete() && s.predictedP95Um.has_value(), 240000);
        QVERIFY(s.plan->bars.has_value());
        const bool multiBar = s.plan->bars->multiBar;
        QList<double> used;
        for (const double b : s.plan->barLengths)
            if (!used.contains(b))
                used.append(b);
        std::sort(used.begin(), used.end());
        QStringList usedNames;
        for (const double b : used)
            usedNames << QString::number(b);
        const QString choice = plan->findChild<QLabel*>(u"barChoice"_s)->text();
        QVERIFY2(multiBar ? choice.contains(u"bars: "_s + usedNames.join(u", "_s) + u" mm"_s) : choice.contains(u"bar alone predicts better"_s),
                 qPrintable(choice));
        // The plot shows each pose's bar: on several bars one graph per bar in each view, holding
        // that bar's poses, and a legend naming the bars.
        auto* plot = plan->findChild<QCustomPlot*>();
        QVERIFY(plot);
        for (const double bar : used) {
            const int onBar = static_cast<int>(std::count(s.plan->barLengths.begin(), s.plan->barLengths.end(), bar));
            int graphs = 0;
            for (int g = 0; g < plot->graphCount(); ++g)
                if (plot->graph(g)->name() == u"%1 mm bar"_s.arg(bar)) {
                    ++graphs;
                    QCOMPARE(plot->graph(g)->dataCount(), onBar);
                }
            QCOMPARE(graphs, multiBar ? 2 : 0);
        }
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Acquire));
        auto* page = qobject_cast<ui::AcquirePage*>(wizard.currentPage());
        page->findChild<QRadioButton*>(u"measureOnMachine"_s)->setChecked(true);
        ui::RecordingsPanel* panel = page->recordingsPanel();
        const QString window = m_dir.filePath(u"window.nc"_s);
        panel->exportProgramTo(window);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->exportJob()->isRunning(), 60000);
        QCOMPARE(panel->exportJob()->outcome(), core::JobBase::Outcome::Succeeded);
        const core::ProgramExportResult exported = *panel->exportJob()->result();

        test::ProcessOptions cliOptions;
        cliOptions.timeoutMs = 600000;
        const auto cli = test::runProcess({u"program"_s, u"--plan"_s, u"optimal"_s, u"--points"_s, QString::number(s.planOptions.points),
                                           u"--bars"_s, u"profile"_s, u"--profile"_s, u"Three bars"_s, u"--db"_s, dbPath, u"--out"_s,
                                           m_dir.filePath(u"cli.nc"_s), u"--poses-out"_s, m_dir.filePath(u"cli-poses.csv"_s)},
                                          cliOptions);
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        const auto readAll = [](const QString& file) {
            QFile f(file);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const QByteArray fromWindow = readAll(window), fromCli = readAll(m_dir.filePath(u"cli.nc"_s));
        QVERIFY(!fromCli.isEmpty());
        QCOMPARE(fromWindow, fromCli);
        QCOMPARE(readAll(m_dir.filePath(u"window-poses.csv"_s)), readAll(m_dir.filePath(u"cli-poses.csv"_s)));
        // Exported before the plan page's prediction finished: the job predicts it (never the UI
        // thread) and the header is still the command's, predicted_G_after_p95_um included.
        QVERIFY(fromCli.contains("(predicted_G_after_p95_um: "));
        {
            ui::RecordingsPanel early;
            early.setSetup(ui::MachineRunSetup{s.profile, s.centre, s.barLengthMm, s.planOptions, s.plan, std::nullopt});
            early.exportProgramTo(m_dir.filePath(u"early.nc"_s));
            QVERIFY(early.exportJob());
            QTRY_VERIFY_WITH_TIMEOUT(!early.exportJob()->isRunning(), 240000);
            QVERIFY2(early.exportJob()->outcome() == core::JobBase::Outcome::Succeeded, qPrintable(early.exportJob()->errorMessage()));
            QVERIFY(early.exportJob()->result()->predictedHere);
            QVERIFY(early.exportJob()->result()->predictedP95Um == s.predictedP95Um);
            QCOMPARE(readAll(m_dir.filePath(u"early.nc"_s)), fromCli);
        }
        QCOMPARE(fromWindow.contains("M00 (change to the "), multiBar);
        QCOMPARE(exported.barChanges, cli.json()[u"bar_changes"_s].toInt());
        QCOMPARE(exported.runSeconds, cli.json()[u"run_seconds"_s].toDouble());
        if (multiBar) {
            QVERIFY(exported.barChanges >= 1);
            const QString message = panel->findChild<QLabel*>(u"exportMessage"_s)->text();
            QVERIFY2(message.contains(u"bar change"_s) && message.contains(usedNames.join(u", "_s) + u" mm"_s), qPrintable(message));
        }

        // What the plan page stores reads back: a session on this plan, measured on the machine.
        ui::CalibrationState state = s;
        model::MeasurementSession session;
        session.centre = s.centre;
        const model::Machine nominal{s.profile.geometry, {}};
        for (std::size_t k = 0; k < s.plan->readings.size(); ++k) {
            model::Measurement m;
            m.setReadings(s.plan->readings[k]);
            m.actuators = model::actuatorReadings(nominal, s.plan->readings[k]);
            m.length = s.plan->barLengths.empty() ? s.barLengthMm : s.plan->barLengths[k];
            if (multiBar)
                m.barNominalMm = s.plan->barLengths[k];
            session.measurements.push_back(m);
        }
        session.nominalLength = session.measurements.front().length;
        state.session = session;
        state.source.kind = storage::SessionSource::Kind::Machine;
        state.source.fileName = u"m.csv + b.csv"_s;
        const auto id = storage::SessionRepository(db).add(state.sessionRecord());
        QVERIFY2(id, id ? "" : qPrintable(id.error().toString()));
        const auto back = storage::SessionRepository(db).get(*id);
        QVERIFY(back.has_value());
        QCOMPARE(back->source.kind, storage::SessionSource::Kind::Machine);
        QCOMPARE(back->planning.plan, u"optimal"_s);
        QCOMPARE(back->planning.points, s.planOptions.points);
        QCOMPARE(back->planning.barsMm, multiBar ? used : QList<double>{});
        const auto list = storage::SessionRepository(db).list();
        QVERIFY(list && list->back().source == u"machine: m.csv + b.csv"_s);

        // The exported program run on the prototype (`simulate-recordings`, one ball-bar log per
        // bar) and loaded in the window, the logs in the program's order: the session is the one
        // `hybridcal assemble` gives on the same files, each length on its own bar; a wrong
        // order is refused naming the file, and nothing is taken.
        QVERIFY2(multiBar, "the three-bar profile's optimal plan keeps several bars");
        const QString machineLog = m_dir.filePath(u"bars-m.csv"_s);
        const QString centreText = QString::fromLatin1(storage::formatNumber(s.centre.x()) + ',' + storage::formatNumber(s.centre.y()) + ','
                                                       + storage::formatNumber(s.centre.z()));
        const auto simulated = test::runProcess(
            {u"simulate-recordings"_s, u"--program"_s, window, u"--truth"_s, referencePath("truth-paper.json"), u"--centre"_s,
             centreText, u"--out-machine"_s, machineLog, u"--out-ballbar"_s,
             m_dir.filePath(u"bars-b-{bar}.csv"_s), u"--clock-offset-s"_s, u"3.5"_s, u"--noise-um"_s, u"0.2"_s, u"--seed"_s, u"4"_s},
            cliOptions);
        QVERIFY2(simulated.exitCode == 0, qPrintable(simulated.err));
        QStringList logs; // program order
        for (const double bar : exported.barsMm)
            logs << m_dir.filePath(u"bars-b-%1.csv"_s.arg(QString::fromLatin1(storage::formatNumber(bar))));
        for (const QString& log : logs)
            QVERIFY2(QFile::exists(log), qPrintable(log));
        QCOMPARE(logs.size(), exported.barChanges + 1);

        auto* accept = panel->findChild<QPushButton*>(u"acceptRecordings"_s);
        auto* summary = panel->findChild<QLabel*>(u"recordingSummary"_s);
        QStringList swapped = logs;
        swapped.swapItemsAt(0, 1);
        panel->load(machineLog, swapped, window);
        QCOMPARE(panel->ballbarLogs(), swapped); // the list shows what is loaded
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 120000);
        QCOMPARE(panel->loadJob()->outcome(), core::JobBase::Outcome::Failed);
        QVERIFY(!panel->loaded().has_value());
        QVERIFY(!accept->isEnabled());
        QVERIFY(!s.session.has_value());
        QVERIFY(!page->isComplete());
        const QString refusal = summary->text();
        QVERIFY2(refusal.contains(u"were not assembled"_s) && refusal.contains(QFileInfo(swapped[1]).fileName()), qPrintable(refusal));
        QVERIFY2(!refusal.contains(u'\n'), qPrintable(refusal));
        QVERIFY2(refusal.contains(u"program order"_s), qPrintable(refusal));
        // A log of a bar the plan does not use, named.
        const QString foreign = m_dir.filePath(u"bars-b-foreign.csv"_s);
        {
            QFile in(logs[1]), out(foreign);
            QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            bool replaced = false;
            while (!in.atEnd()) {
                QByteArray line = in.readLine();
                if (!replaced && line.startsWith("# ballbar_calibrated_mm:")) {
                    line = "# ballbar_calibrated_mm: 250\n";
                    replaced = true;
                }
                out.write(line);
            }
            QVERIFY(replaced);
        }
        panel->load(machineLog, {logs[0], foreign}, window);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 120000);
        QCOMPARE(panel->loadJob()->outcome(), core::JobBase::Outcome::Failed);
        QVERIFY2(summary->text().contains(u"which the plan does not use"_s) && summary->text().contains(u"bars-b-foreign.csv"_s),
                 qPrintable(summary->text()));
        QVERIFY(!accept->isEnabled());
        QVERIFY(!s.session.has_value());
        // The same log twice, named.
        panel->load(machineLog, {logs[0], logs[0]}, window);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 120000);
        QCOMPARE(panel->loadJob()->outcome(), core::JobBase::Outcome::Failed);
        QVERIFY2(summary->text().contains(u"given twice"_s) && summary->text().contains(QFileInfo(logs[0]).fileName()), qPrintable(summary->text()));
        QVERIFY(!s.session.has_value());

        // The list's Up / Down put the swapped logs back in program order.
        panel->load(machineLog, swapped, window);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 120000);
        auto* logList = panel->findChild<QListWidget*>(u"ballbarLogs"_s);
        QVERIFY(logList);
        logList->setCurrentRow(1);
        QVERIFY(!panel->findChild<QPushButton*>(u"ballbarLogDown"_s)->isEnabled() || logs.size() > 2);
        panel->findChild<QPushButton*>(u"ballbarLogUp"_s)->click();
        QCOMPARE(panel->ballbarLogs(), logs);
        QCOMPARE(logList->currentRow(), 0);
        QCOMPARE(logList->item(0)->text(), u"1. "_s + QFileInfo(logs[0]).fileName()); // numbered in program order
        QCOMPARE(logList->item(1)->text(), u"2. "_s + QFileInfo(logs[1]).fileName());
        QVERIFY(!panel->findChild<QPushButton*>(u"ballbarLogUp"_s)->isEnabled());
        panel->findChild<QPushButton*>(u"loadRecordings"_s)->click();
        QVERIFY(panel->loadJob()->isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 120000);
        QVERIFY2(panel->loadJob()->outcome() == core::JobBase::Outcome::Succeeded, qPrintable(panel->loadJob()->errorMessage()));
        const core::RecordingLoadResult& loaded = *panel->loaded();
        // The plot holds every log's stream: all the samples of the last pass over the logs.
        QCOMPARE(loaded.ballbar.count(), loaded.outcome.ballbarRows);
        QCOMPARE(loaded.ballbarLogName, QFileInfo(logs[0]).fileName() + u" + "_s + QFileInfo(logs[1]).fileName()
                                            + (logs.size() > 2 ? u" + "_s + QFileInfo(logs[2]).fileName() : QString()));
        QVERIFY(accept->isEnabled());
        accept->click();
        QVERIFY2(page->isComplete(), qPrintable(page->findChild<QLabel*>(u"acquireMessage"_s)->text()));
        QVERIFY(s.session.has_value());

        QStringList assembleArgs{u"assemble"_s, u"--machine-log"_s, machineLog, u"--centre"_s,
                                 centreText, u"--program"_s, window,
                                 u"--out"_s, m_dir.filePath(u"bars-s.csv"_s)};
        for (const QString& log : logs)
            assembleArgs << u"--ballbar-log"_s << log;
        const auto assembled = test::runProcess(assembleArgs, cliOptions);
        QVERIFY2(assembled.exitCode == 0, qPrintable(assembled.err));
        const auto assembledSession = storage::readSessionFile(m_dir.filePath(u"bars-s.csv"_s));
        QVERIFY2(assembledSession, assembledSession ? "" : qPrintable(assembledSession.error().toString()));
        QString cliSha;
        for (const auto& [key, value] : assembledSession->notes)
            if (key == "recordings_sha256")
                cliSha = QString::fromStdString(value);
        QCOMPARE(cliSha.size(), 64);

        const auto storedId = storage::SessionRepository(db).add(s.sessionRecord());
        QVERIFY2(storedId, storedId ? "" : qPrintable(storedId.error().toString()));
        const auto measured = storage::SessionRepository(db).get(*storedId);
        QVERIFY(measured.has_value());
        QCOMPARE(measured->source.kind, storage::SessionSource::Kind::Machine);
        QCOMPARE(measured->source.sha256, cliSha);
        QCOMPARE(measured->source.sha256, core::recordingsSha256(machineLog, logs));
        QCOMPARE(measured->planning.barsMm, used);
        QCOMPARE(std::size_t(measured->rows.size()), assembledSession->measurements.size());
        QSet<double> barsSeen;
        for (int r = 0; r < measured->rows.size(); ++r) {
            const model::Measurement& mine = measured->rows[r].measurement;
            const model::Measurement& theirs = assembledSession->measurements[std::size_t(r)];
            QVERIFY2(std::abs(mine.length - theirs.length) < 1e-9, qPrintable(u"row %1: %2 vs %3"_s.arg(r).arg(mine.length, 0, 'g', 17).arg(theirs.length, 0, 'g', 17)));
            QCOMPARE(mine.barNominalMm.has_value(), theirs.barNominalMm.has_value());
            QVERIFY(mine.barNominalMm.has_value());
            QCOMPARE(*mine.barNominalMm, *theirs.barNominalMm);
            QVERIFY(std::abs(mine.length - *mine.barNominalMm) < 0.5);
            barsSeen.insert(*mine.barNominalMm);
            for (int k = 0; k < 5; ++k)
                QVERIFY(std::abs(mine.readings()[k] - theirs.readings()[k]) < 1e-9);
            QVERIFY(!measured->rows[r].excluded);
        }
        QCOMPARE(barsSeen.size(), used.size());
    }

    void hourLongStreamPlotsFast()
    {
        // A one-hour run at 1 kHz: 3.6 M rows reduced in bounded memory, and drawn with at most
        // one min/max pair per pixel column.
        core::RecordingLoadResult loaded;
        double lo = 1e9, hi = -1e9;
        for (long long k = 0; k < 3'600'000; ++k) {
            const double t = 10.0 + 1e-3 * double(k);
            const double v = 100.0 * std::sin(0.01 * t) + (k == 1'234'567 ? 900.0 : 0.0); // one spike must survive
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            loaded.ballbar.add(t, v);
            model::MachineSample m;
            m.time = t;
            m.readings[5] = 1000.0 + 0.1 * t;
            for (std::size_t c = 0; c < m.readings.size(); ++c)
                loaded.machine[c].add(t, m.readings[c]);
        }
        const core::StreamEnvelope& e = loaded.ballbar;
        QCOMPARE(e.count(), 3'600'000LL);
        QCOMPARE(e.bins(), 4096);
        QVERIFY(e.usedBins() <= e.bins() && e.usedBins() > e.bins() / 2);
        QVERIFY(e.binWidth() * e.usedBins() >= 3599.999);
        double elo = 1e9, ehi = -1e9;
        for (int i = 0; i < e.usedBins(); ++i)
            if (e.hasBin(i)) {
                elo = std::min(elo, e.minimum(i));
                ehi = std::max(ehi, e.maximum(i));
            }
        QCOMPARE(elo, lo);
        QCOMPARE(ehi, hi); // the spike is kept

        ui::RecordingPlot plot;
        plot.resize(900, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QElapsedTimer clock;
        clock.start();
        plot.setRecordings(loaded);
        QTRY_VERIFY(plot.plottedPoints() > plot.plotWidthPixels() / 2 && plot.plottedPoints() <= plot.plotWidthPixels());
        qDebug("3.6 M rows drawn as %d points per graph on %d px in %lld ms", plot.plottedPoints(), plot.plotWidthPixels(), clock.elapsed());
        QVERIFY(clock.elapsed() < 2000);
        // Zoomed in, still one pair per column.
        plot.customPlot()->xAxis->setRange(1000, 1010);
        QTRY_VERIFY(plot.plottedPoints() <= plot.plotWidthPixels());
    }

    void manualPasteIsCheckedCellByCell()
    {
        // The parser alone: German decimal comma and semicolons, pose numbers, each bad cell named.
        const QLocale de(QLocale::German, QLocale::Germany);
        const auto ok = ui::parsePastedLengths(u"150,0012\n150.0021\r\n149,9990\t\n"_s, de, 32, 3, 150.0, 1.0);
        QVERIFY(ok.has_value());
        QCOMPARE(int(ok->size()), 3);
        QCOMPARE((*ok)[0].first, 3);
        QCOMPARE((*ok)[0].second, 150.0012);
        QCOMPARE((*ok)[2].second, 149.999);
        const auto withPoses = ui::parsePastedLengths(u"7;150,5\n2\t149,5"_s, de, 32, 0, 150.0, 1.0);
        QVERIFY(withPoses.has_value());
        QCOMPARE((*withPoses)[0].first, 6);
        QCOMPARE((*withPoses)[1].first, 1);
        const auto badNumber = ui::parsePastedLengths(u"150,001\n15O,002\n"_s, de, 32, 0, 150.0, 1.0);
        QVERIFY(!badNumber.has_value());
        QVERIFY2(badNumber.error().row == 2 && badNumber.error().column == 1, qPrintable(badNumber.error().message));
        QVERIFY(badNumber.error().message.contains(u"15O,002"_s));
        QVERIFY(!ui::parsePastedLengths(u"150,001"_s, QLocale::c(), 32, 0, 150.0, 1.0).has_value()); // no decimal comma in the C locale
        const auto badPose = ui::parsePastedLengths(u"1;150\n40;150"_s, de, 32, 0, 150.0, 1.0);
        QVERIFY(!badPose.has_value());
        QCOMPARE(badPose.error().row, 2);
        QCOMPARE(badPose.error().column, 1);
        const auto outOfRange = ui::parsePastedLengths(u"1;150\n2;152,5"_s, de, 32, 0, 150.0, 1.0);
        QVERIFY(!outOfRange.has_value());
        QCOMPARE(outOfRange.error().row, 2);
        QCOMPARE(outOfRange.error().column, 2);
        QVERIFY(!ui::parsePastedLengths(u"150\n150"_s, de, 32, 31, 150.0, 1.0).has_value()); // beyond the last pose

        // Through the page: refused whole with the cell named and highlighted, then accepted.
        auto db = openDb(m_dir.filePath(u"manual.sqlite"_s));
        auto profiles = storage::ProfileRepository(db).list();
        QVERIFY(profiles.has_value() && !profiles->isEmpty());
        CalibrationWizard wizard(*profiles, &db);
        ui::AcquirePage* page = toAcquire(wizard);
        QVERIFY(page);
        ui::ManualLengthsPanel* manual = page->manualPanel();
        manual->setLocale(de);
        QTableWidget* table = manual->table();
        const int poses = table->rowCount();
        QCOMPARE(poses, int(wizard.state().plan->poses.size()));
        QVERIFY(!manual->paste(u"150,0011\n150,0012\n15O,0013\n"_s));
        QVERIFY2(manual->messageText().contains(u"row 3, column 1"_s), qPrintable(manual->messageText()));
        QVERIFY(manual->messageText().contains(u"15O,0013"_s));
        QCOMPARE(table->item(2, 6)->background().color(), QColor(255, 205, 205));
        QVERIFY(table->item(0, 6)->text().isEmpty()); // refused whole: nothing taken
        QVERIFY(!manual->session().has_value());
        manual->findChild<QPushButton*>(u"acceptLengths"_s)->click();
        QVERIFY(!page->isComplete());

        // A typed bad cell is highlighted as well.
        table->item(1, 6)->setText(u"abc"_s);
        QCOMPARE(table->item(1, 6)->background().color(), QColor(255, 205, 205));
        QVERIFY(manual->messageText().contains(u"Pose 2"_s));

        QString text;
        std::vector<double> lengths;
        for (int k = 1; k <= poses; ++k) {
            lengths.push_back(150.0 + 0.001 * k);
            text += u"%1;%2\n"_s.arg(k).arg(de.toString(lengths.back(), 'f', 4));
        }
        table->setCurrentCell(0, 6);
        QVERIFY2(manual->paste(text), qPrintable(manual->messageText()));
        QCOMPARE(table->item(1, 6)->background().style(), Qt::NoBrush); // the highlight is gone
        manual->findChild<QPushButton*>(u"acceptLengths"_s)->click();
        QVERIFY2(page->isComplete(), qPrintable(page->findChild<QLabel*>(u"acquireMessage"_s)->text()));
        const auto& session = *wizard.state().session;
        QCOMPARE(int(session.measurements.size()), poses);
        for (int k = 0; k < poses; ++k) {
            QVERIFY(std::abs(session.measurements[std::size_t(k)].length - lengths[std::size_t(k)]) < 1e-9);
            QVERIFY((session.measurements[std::size_t(k)].readings() - wizard.state().plan->readings[std::size_t(k)]).norm() < 1e-9);
        }
    }
};

QTEST_MAIN(TestMeasureOnMachine)
#include "tst_measureonmachine.moc"
