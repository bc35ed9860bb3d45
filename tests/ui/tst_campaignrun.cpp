// A calibration campaign over two application runs (issue 12, "Tests"), driven through the
// window's own widgets. Run 1, on a fresh SQLite database: plan, export the measurement program
// (acquire page, "Measure on the machine"), the recordings of that program made on a virtual
// machine with the paper's errors loaded through the page, identify, import the circular test
// before compensation, save (the parameter file written: compensation exported), close the window
// and the database. Run 2, a new window on the same file: the circular test measured with the
// compensation loaded (the same virtual machine driven by the identified model, `circle --truth
// --model`) imported, the calibration reopened in the wizard at its verify step and the trace
// linked there, the PDF report written from the calibrations page (its text read back with
// pdftotext), and the history page with both tests, G after below G before.

#include "UiTestSupport.h"

#include "core/TruthPresets.h"
#include "solver/CircularTest.h"
#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/ProfileRepository.h"
#include "storage/RecordingFiles.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"
#include "ui/CircularReportViewer.h"
#include "ui/MainWindow.h"
#include "ui/RecordBrowser.h"
#include "ui/acquire/RecordingsPanel.h"
#include "ui/history/HistoryPage.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/wizard/AcquirePage.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/VerifyPage.h"

#include <QAbstractButton>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QLocale>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace hc;
using namespace Qt::Literals::StringLiterals;
using ui::CalibrationWizard;
using ui::MainWindow;

namespace {

/// The virtual machine of the campaign: the profile's geometry with the paper's errors.
model::Machine truthOf(const storage::MachineProfile& profile) { return {profile.geometry, core::truthPresetErrors(core::TruthPreset::Paper, 1)}; }

/// The two logs of `program` run on `truth` (noise and a clock offset between the instruments).
QString simulateRecordings(const QString& program, const model::Machine& truth, const ui::CalibrationState& s, const QString& machineLog,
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
    o.clockOffsetSeconds = 3.5;
    o.ballbarNoiseUm = 0.2;
    o.encoderNoiseUm = 0.05;
    o.seed = 11;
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

/// The ball-bar trace of the ISO 230-4 circle on `truth`, commanded by `compensation` (nominal
/// inverse kinematics when null), written as a trace file.
QString writeCircle(const QString& path, const model::Machine& truth, const model::Machine* compensation)
{
    solver::CircleOptions options;
    options.noiseUm = 0.1;
    options.seed = compensation ? 2 : 1;
    const auto circle = solver::simulateCircle(truth, compensation, options);
    if (!circle)
        return QString::fromStdString(circle.error().message);
    if (auto written = storage::writeTraceFile(path, circle->trace); !written)
        return written.error().toString();
    return {};
}

void clickNext(QWizard& wizard) { QTest::mouseClick(wizard.button(QWizard::NextButton), Qt::LeftButton); }

/// Wait for the window's import job: the new record's id, 0 when it was refused.
qint64 waitForImport(MainWindow& w, const std::function<void()>& start)
{
    QSignalSpy done(&w, &MainWindow::importFinished);
    QSignalSpy failed(&w, &MainWindow::importFailed);
    start();
    if (!QTest::qWaitFor([&] { return done.size() + failed.size() > 0; }, 30000) || done.isEmpty())
        return 0;
    return done.first().first().toLongLong();
}

} // namespace

class TestCampaignRun final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        // The default output folders are made under the documents folder: a private one here.
        qputenv("HOME", m_dir.filePath(u"home"_s).toLocal8Bit());
        qunsetenv("XDG_CONFIG_HOME");
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_s));
    }

    void campaignOverTwoRuns()
    {
        QElapsedTimer clock;
        clock.start();
        const QString dbPath = m_dir.filePath(u"campaign.sqlite"_s);
        QVERIFY(!QFile::exists(dbPath));
        const QString params = m_dir.filePath(u"campaign-params.json"_s);
        qint64 profileId = 0, calibrationId = 0;
        storage::MachineProfile profile;

        // ---- Run 1 ----
        {
            auto w = std::make_unique<MainWindow>(dbPath);
            QVERIFY(w->database());
            w->resize(1024, 700);
            w->show();
            QVERIFY(QTest::qWaitForWindowExposed(w.get()));
            QVERIFY(w->profilesModel()->rowCount() > 0);
            profile = w->profilesModel()->record(0);
            profileId = profile.id;
            w->startCalibration();
            auto* wizard = w->findChild<CalibrationWizard*>();
            QVERIFY(wizard);
            QTRY_VERIFY(wizard->isVisible());
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Setup));
            QCOMPARE(wizard->state().profile.id, profileId);
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Plan));
            QTRY_VERIFY_WITH_TIMEOUT(wizard->currentPage()->isComplete(), 60000); // the plan job
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Acquire));
            auto* acquire = qobject_cast<ui::AcquirePage*>(wizard->currentPage());
            QVERIFY(acquire);
            auto* measure = acquire->findChild<QRadioButton*>(u"measureOnMachine"_s);
            QVERIFY(measure);
            QTest::mouseClick(measure, Qt::LeftButton, {}, QPoint(8, measure->height() / 2));
            QVERIFY(measure->isChecked());

            // The measurement program, exported as the operator would (the panel's job).
            ui::RecordingsPanel* panel = acquire->recordingsPanel();
            const QString program = m_dir.filePath(u"campaign.nc"_s);
            panel->exportProgramTo(program);
            QVERIFY(panel->exportJob());
            QTRY_VERIFY_WITH_TIMEOUT(!panel->exportJob()->isRunning(), 60000);
            QCOMPARE(panel->exportJob()->outcome(), core::JobBase::Outcome::Succeeded);
            const int poses = int(wizard->state().plan->poses.size());
            QCOMPARE(panel->exportJob()->result()->poses, poses);

            // Run on the machine: its two logs, loaded and accepted through the page.
            const model::Machine truth = truthOf(wizard->state().profile);
            const QString machineLog = m_dir.filePath(u"machine.csv"_s), ballbarLog = m_dir.filePath(u"ballbar.csv"_s);
            const QString simulated = simulateRecordings(program, truth, wizard->state(), machineLog, ballbarLog);
            QVERIFY2(simulated.isEmpty(), qPrintable(simulated));
            panel->load(machineLog, {ballbarLog}, program);
            QVERIFY(panel->loadJob());
            QTRY_VERIFY_WITH_TIMEOUT(!panel->loadJob()->isRunning(), 60000);
            QVERIFY2(panel->loadJob()->outcome() == core::JobBase::Outcome::Succeeded, qPrintable(panel->loadJob()->errorMessage()));
            auto* accept = panel->findChild<QPushButton*>(u"acceptRecordings"_s);
            QVERIFY(accept && accept->isEnabled());
            QTest::mouseClick(accept, Qt::LeftButton);
            QVERIFY(acquire->isComplete());
            QCOMPARE(int(wizard->state().session->measurements.size()), poses);

            // Identify (both stages, on a worker), review.
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Identify));
            QTRY_VERIFY_WITH_TIMEOUT(wizard->currentPage()->isComplete(), 120000);
            QVERIFY(wizard->state().summary && wizard->state().summary->ok());
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Review));
            QVERIFY(wizard->currentPage()->isComplete());
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Verify));

            // The circular test before compensation, measured on the machine and imported here.
            const QString before = m_dir.filePath(u"before.csv"_s);
            const QString wroteBefore = writeCircle(before, truth, nullptr);
            QVERIFY2(wroteBefore.isEmpty(), qPrintable(wroteBefore));
            auto* verify = qobject_cast<ui::VerifyPage*>(wizard->currentPage());
            QVERIFY(verify);
            QVERIFY(verify->viewer()->importTrace(before).has_value());
            QCOMPARE(wizard->state().measuredTests.size(), 1);
            clickNext(*wizard);
            QCOMPARE(wizard->currentId(), int(CalibrationWizard::Save));

            // Save: records, parameter file and the wizard's PDF, all at once.
            auto* paramsPath = wizard->currentPage()->findChild<QLineEdit*>(u"paramsPath"_s);
            auto* pdfPath = wizard->currentPage()->findChild<QLineEdit*>(u"pdfPath"_s);
            QVERIFY(paramsPath && pdfPath);
            paramsPath->selectAll();
            QTest::keyClicks(paramsPath, params);
            pdfPath->selectAll();
            QTest::keyClicks(pdfPath, m_dir.filePath(u"run1.pdf"_s));
            QSignalSpy closed(wizard, &QDialog::finished);
            QTest::mouseClick(wizard->button(QWizard::FinishButton), Qt::LeftButton);
            QTRY_COMPARE_WITH_TIMEOUT(closed.size(), 1, 60000);
            QCOMPARE(closed.first().first().toInt(), int(QDialog::Accepted));
            QVERIFY(QFile::exists(params));
            QTRY_COMPARE(w->calibrationsModel()->rowCount(), 1);
            calibrationId = w->calibrationsModel()->record(0).id;
            QCOMPARE(w->calibrationsModel()->record(0).state, storage::CalibrationState::CompensationExported);
            QCOMPARE(w->circularTestsModel()->rowCount(), 1);
            QVERIFY(!w->circularTestsModel()->record(0).calibrationId); // the test before: no calibration's

            // Quit: the window and its database connection go.
            w->close();
            w.reset();
        }
        QVERIFY(calibrationId > 0);
        qDebug("run 1: %lld ms", clock.elapsed());

        // ---- Run 2 ----
        auto w = std::make_unique<MainWindow>(dbPath);
        QVERIFY(w->database());
        w->resize(1024, 700);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QCOMPARE(w->calibrationsModel()->rowCount(), 1);
        QCOMPARE(w->calibrationsModel()->record(0).id, calibrationId);
        const auto stored = storage::CalibrationRepository(*w->database()).get(calibrationId);
        QVERIFY(stored);

        // The controller ran with the parameter file: the same virtual machine, commanded by
        // the identified model; its trace imported days later.
        const model::Machine truth = truthOf(profile);
        const model::Machine identified{profile.geometry, stored->estimate};
        const QString after = m_dir.filePath(u"after.csv"_s);
        const QString wroteAfter = writeCircle(after, truth, &identified);
        QVERIFY2(wroteAfter.isEmpty(), qPrintable(wroteAfter));
        const qint64 afterId = waitForImport(*w, [&] { w->startImport(core::ImportJobParams::Kind::Trace, after, profileId); });
        QVERIFY(afterId > 0);

        // Reopened in the wizard (double-click): the verify step; the stored trace linked on Next.
        w->showPage(MainWindow::Page::Calibrations);
        auto* page = w->calibrationsPage();
        page->browser()->selectSourceRow(page->rowOf(calibrationId));
        QTableView* table = page->browser()->table();
        const QRect cell = table->visualRect(table->currentIndex());
        QVERIFY(cell.isValid());
        // A press on the row, then the double-click (the view acts on the pressed index).
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
        QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
        auto* wizard = w->findChild<CalibrationWizard*>();
        QVERIFY(wizard);
        QTRY_VERIFY(wizard->isVisible());
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::Verify));
        QCOMPARE(wizard->state().savedCalibrationId, calibrationId);
        QCOMPARE(wizard->state().measuredTests.size(), 1); // the test before, from the database
        auto* verify = qobject_cast<ui::VerifyPage*>(wizard->currentPage());
        QVERIFY(verify);
        verify->setStoredTracePrompt([&](const QList<storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
            for (const auto& t : candidates)
                if (t.id == afterId)
                    return t.id;
            return std::nullopt;
        });
        QTest::mouseClick(verify->storedTraceButton(), Qt::LeftButton);
        QCOMPARE(wizard->state().measuredTests.size(), 2);
        clickNext(*wizard); // the link runs as a job; the page is left once it has committed
        QTRY_COMPARE_WITH_TIMEOUT(wizard->currentId(), int(CalibrationWizard::Save), 30000);
        QSignalSpy closed(wizard, &QDialog::finished);
        wizard->reject(); // nothing else to save: the link is stored
        QTRY_COMPARE(closed.size(), 1);
        QTRY_COMPARE(w->calibrationsModel()->record(page->rowOf(calibrationId)).state, storage::CalibrationState::Verified);

        const auto pair = storage::CircularTestRepository(*w->database()).pairForCalibration(calibrationId);
        QVERIFY(pair && pair->before && pair->after);
        QCOMPARE(pair->after->id, afterId);
        const double gBefore = pair->before->figures.G_um, gAfter = pair->after->figures.G_um;
        qDebug("G before %.2f µm, after %.2f µm", gBefore, gAfter);
        QVERIFY2(gAfter < 0.5 * gBefore, qPrintable(u"G before %1, after %2"_s.arg(gBefore).arg(gAfter)));

        // The complete report, from the calibrations page.
        const QString report = m_dir.filePath(u"campaign-report.pdf"_s);
        QSignalSpy finished(page, &ui::CalibrationsPage::reportFinished);
        page->browser()->selectSourceRow(page->rowOf(calibrationId));
        QVERIFY(page->reportAction()->isEnabled());
        page->exportReport(calibrationId, report);
        QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, 60000);
        QVERIFY2(finished.first().at(1).toString().isEmpty(), qPrintable(finished.first().at(1).toString()));
        QVERIFY(QFile::exists(report));
        if (QStandardPaths::findExecutable(u"pdftotext"_s).isEmpty())
            QSKIP("pdftotext (poppler-utils) is not installed");
        QProcess p;
        p.start(u"pdftotext"_s, {u"-layout"_s, report, u"-"_s});
        QVERIFY(p.waitForFinished(60000));
        // NFKC: the PDF's typographic ligatures ("ﬁ") read as their letters.
        const QString text = QString::fromUtf8(p.readAllStandardOutput()).normalized(QString::NormalizationForm_KC);
        QVERIFY2(QRegularExpression(u"State\\s+verified"_s).match(text).hasMatch(), qPrintable(text.left(2000)));
        const QString gBeforeText = QLocale().toString(gBefore, 'f', 2), gAfterText = QLocale().toString(gAfter, 'f', 2);
        QVERIFY2(text.contains(gBeforeText), qPrintable(gBeforeText + u" in "_s + text.left(3000)));
        QVERIFY2(text.contains(gAfterText), qPrintable(gAfterText));
        QVERIFY(text.contains(u"page 1 of"_s));

        // The machine's history: both tests, the one after below the one before.
        ui::HistoryPage* history = w->historyPage();
        QSignalSpy shown(history, &ui::HistoryPage::historyShown);
        w->showPage(MainWindow::Page::History);
        history->selectProfile(profileId);
        history->reload();
        QTRY_VERIFY_WITH_TIMEOUT(shown.size() > 0 && !history->series(u"G after"_s).isEmpty(), 30000);
        const QList<QPointF> gb = history->series(u"G before"_s), ga = history->series(u"G after"_s);
        QCOMPARE(gb.size(), 1);
        QCOMPARE(ga.size(), 1);
        QVERIFY(std::abs(gb.first().y() - gBefore) < 1e-6);
        QVERIFY(std::abs(ga.first().y() - gAfter) < 1e-6);
        QVERIFY(ga.first().y() < gb.first().y());
        QVERIFY(ga.first().x() >= gb.first().x()); // later in time
        qDebug("campaign: %lld ms", clock.elapsed());
        QVERIFY(clock.elapsed() < 60000);
    }
};

QTEST_MAIN(TestCampaignRun)
#include "tst_campaignrun.moc"
