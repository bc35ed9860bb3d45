#include "app/Snapshot.h"

#include "app/MeasureSnapshot.h"

#include "core/CalibrationReportData.h"
#include "storage/AtomicFile.h"
#include "ui/report/CalibrationReport.h"
#include "ui/CircularReportViewer.h"
#include "ui/MainWindow.h"
#include "ui/PolarDeviationPlot.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"
#include "ui/records/CircularTestsPage.h"
#include "ui/history/ComparisonDialog.h"
#include "ui/history/HistoryPage.h"
#include "solver/CalibrationComparison.h"
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <QApplication>
#include <QBuffer>
#include <QCheckBox>
#include <QDeadlineTimer>
#include <QDir>
#include <QAbstractButton>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QLineEdit>
#include <QPushButton>
#include <QLabel>
#include <QRadioButton>
#include <QTableView>
#include <QTemporaryDir>
#include <QThread>
#include <QWidget>

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

using ui::CalibrationWizard;
using ui::CircularReportViewer;
using ui::MainWindow;
using ui::ProfileEditor;
namespace ProfileField = ui::ProfileField;

namespace {

/// Let queued signals, layouts and replots settle.
void settle(int ms = 50)
{
    QDeadlineTimer deadline(ms);
    while (!deadline.hasExpired()) {
        QApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

/// Process events until `done()` or the timeout.
bool waitFor(const std::function<bool()>& done, int timeoutMs)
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

} // namespace

std::expected<QStringList, QString> renderSnapshots(const QString& directory, std::optional<QSize> size)
{
    const auto sized = [&size](int width, int height) { return size.value_or(QSize(width, height)); };
    QDir dir(directory);
    if (!dir.mkpath(u"."_s))
        return std::unexpected(QApplication::translate("hc::app::Snapshot", "cannot create the folder %1").arg(directory));
    QTemporaryDir temp;
    if (!temp.isValid())
        return std::unexpected(QApplication::translate("hc::app::Snapshot", "cannot create a temporary folder"));
    QStringList files;
    QStringList problems;
    auto save = [&](QWidget* widget, const QString& name) {
        settle();
        const QString path = dir.filePath(name);
        // Encoded in memory, then written like every other output (storage/AtomicFile): checked
        // write by write and renamed into place, so a full disk leaves no half picture.
        QByteArray png;
        QBuffer buffer(&png);
        if (!buffer.open(QIODevice::WriteOnly) || !widget->grab().save(&buffer, "PNG")) {
            problems << QApplication::translate("hc::app::Snapshot", "cannot encode %1 as PNG").arg(path);
            return;
        }
        if (const auto written = storage::writeFileAtomically(path, png); !written)
            problems << written.error().toString();
        else
            files << path;
    };

    MainWindow window(temp.filePath(u"snapshot.sqlite"_s));
    window.setConfirmation([](const QString&) { return true; });
    window.setWindowState(Qt::WindowNoState); // a first start opens maximised: here, the size asked for
    window.resize(sized(1400, 860));
    window.show();
    window.showPage(MainWindow::Page::Profiles);
    // A second profile so that the list is a list.
    if (window.profilesModel()->rowCount() > 0)
        (void)window.duplicateProfile(window.profilesModel()->record(0).id);
    window.browser(MainWindow::Page::Profiles)->selectSourceRow(0);
    save(&window, u"01-profiles.png"_s);

    // The editor with one refused field, to show the message next to it.
    ProfileEditor editor;
    editor.resize(sized(620, 900));
    if (window.profilesModel()->rowCount() > 0)
        editor.setProfile(window.profilesModel()->record(0));
    editor.show();
    save(&editor, u"02-profile-editor.png"_s);
    editor.field(QString::fromLatin1(ProfileField::Stroke))->setValue(0);
    editor.field(QString::fromLatin1(ProfileField::D0))->setValue(900);
    save(&editor, u"03-profile-editor-validation.png"_s);
    editor.hide();

    // The wizard on a simulated session of the paper's prototype.
    CalibrationWizard wizard(window.profilesModel()->records(), window.database(), &window);
    wizard.resize(sized(1150, 800));
    wizard.show();
    const char* pageNames[] = {"04-wizard-1-setup.png", "05-wizard-2-plan.png", "06-wizard-3-acquire.png", "07-wizard-4-identify.png",
                               "08-wizard-5-review.png", "09-wizard-6-verify.png", "10-wizard-7-save.png"};
    if (auto* operatorEdit = wizard.currentPage()->findChild<QLineEdit*>(u"operator"_s))
        operatorEdit->setText(QApplication::translate("hc::app::Snapshot", "A. Technician"));
    for (int page = CalibrationWizard::Setup; page <= CalibrationWizard::Save; ++page) {
        QWizardPage* current = wizard.currentPage();
        if (page == CalibrationWizard::Acquire) {
            snapshotMeasureOnMachine(wizard, temp.path(), save, problems);
            if (auto* acquire = current->findChild<QPushButton*>(u"acquire"_s))
                acquire->click();
        }
        bool complete = waitFor([&]() { return current->isComplete(); }, page == CalibrationWizard::Plan ? 30000 : 120000);
        if (!complete && page == CalibrationWizard::Plan) {
            // The paper's plan can be out of reach on a modified profile: show the optimal one.
            auto* optimal = current->findChild<QRadioButton*>(u"optimalPlan"_s);
            auto* update = current->findChild<QPushButton*>(u"updatePlan"_s);
            if (optimal && update) {
                optimal->setChecked(true);
                update->click();
                complete = waitFor([&]() { return current->isComplete(); }, 120000);
            }
        }
        if (!complete) {
            problems << QApplication::translate("hc::app::Snapshot", "wizard page %1 did not complete").arg(page + 1);
            save(&wizard, QString::fromLatin1(pageNames[page]));
            break;
        }
        save(&wizard, QString::fromLatin1(pageNames[page]));
        if (page == CalibrationWizard::Plan) {
            // The task plan with the D-optimal plan's prediction beside it (issue 14), then back
            // to the plan the other pages show.
            auto* task = current->findChild<QRadioButton*>(u"taskPlan"_s);
            auto* comparison = current->findChild<QLabel*>(u"comparison"_s);
            auto* prediction = current->findChild<QLabel*>(u"prediction"_s);
            auto* paper = current->findChild<QRadioButton*>(u"paperPlan"_s);
            const bool wasPaper = paper && paper->isChecked();
            if (task && comparison && prediction) {
                task->setChecked(true);
                if (waitFor([&]() { return current->isComplete() && comparison->text().contains(u"95"_s) && prediction->text().contains(u"95"_s); }, 120000))
                    save(&wizard, u"05b-wizard-2-task-plan.png"_s);
                else
                    problems << QApplication::translate("hc::app::Snapshot", "the task plan did not complete");
                // The optimal plan across the profile's bars (issue 9), each pose coloured by its bar.
                auto* optimal = current->findChild<QRadioButton*>(u"optimalPlan"_s);
                auto* bars = current->findChild<QCheckBox*>(u"profileBars"_s);
                auto* choice = current->findChild<QLabel*>(u"barChoice"_s);
                if (optimal && bars && choice) {
                    optimal->setChecked(true);
                    if (bars->isEnabled()) {
                        bars->setChecked(true);
                        if (waitFor([&]() { return current->isComplete() && !choice->text().isEmpty() && prediction->text().contains(u"95"_s)
                                                   && comparison->text().contains(u"95"_s); },
                                    240000))
                            save(&wizard, u"05c-wizard-2-plan-bars.png"_s);
                        else
                            problems << QApplication::translate("hc::app::Snapshot", "the plan on several bars did not complete");
                        bars->setChecked(false);
                    }
                }
                if (wasPaper)
                    paper->setChecked(true);
                if (!waitFor([&]() { return current->isComplete(); }, 120000)) {
                    problems << QApplication::translate("hc::app::Snapshot", "wizard page %1 did not complete").arg(page + 1);
                    break;
                }
            }
        }
        if (page < CalibrationWizard::Save) {
            wizard.next();
            if (wizard.currentId() != page + 1) {
                problems << QApplication::translate("hc::app::Snapshot", "wizard stopped at page %1").arg(page + 1);
                break;
            }
        }
    }

    // Save into the temporary database (files into the temporary folder) so that the lists
    // below show a session, its calibration and its circular tests.
    if (wizard.currentId() == CalibrationWizard::Save) {
        if (auto* params = wizard.currentPage()->findChild<QLineEdit*>(u"paramsPath"_s))
            params->setText(temp.filePath(u"model.json"_s));
        if (auto* pdf = wizard.currentPage()->findChild<QLineEdit*>(u"pdfPath"_s))
            pdf->setText(temp.filePath(u"report.pdf"_s));
        wizard.button(QWizard::FinishButton)->click();
        // Stored in the background; the wizard closes once everything is written.
        if (!waitFor([&]() { return wizard.result() == QDialog::Accepted; }, 60000))
            problems << QApplication::translate("hc::app::Snapshot", "the wizard did not save");
        settle();
    }
    window.reload();

    // The report viewer with the wizard's before/after tests.
    CircularReportViewer viewer;
    viewer.resize(sized(1400, 860));
    const auto& state = wizard.state();
    if (state.verification) {
        auto record = [](const solver::CircleSimulation& sim, const QString& label) {
            storage::CircularTestRecord r = ui::virtualBallbarTest(sim, label);
            r.temperatureC = 20.0; // so that the viewer shows a recorded temperature
            return r;
        };
        if (auto set = viewer.setTests({record(state.verification->before, QApplication::translate("hc::app::Snapshot", "Before")),
                                         record(state.verification->after, QApplication::translate("hc::app::Snapshot", "After"))});
            !set)
            problems << set.error();
    } else {
        problems << QApplication::translate("hc::app::Snapshot", "no before/after circular tests to show");
    }
    viewer.show();
    save(&viewer, u"11-report-viewer.png"_s);
    const QString polar = dir.filePath(u"12-polar-before-after.png"_s);
    if (viewer.exportPng(polar, 1200, 1100))
        files << polar;
    viewer.centreToggle()->setChecked(false);
    save(&viewer, u"13-report-viewer-centre-included.png"_s);

    window.showPage(MainWindow::Page::CircularTests);
    window.reload();
    window.browser(MainWindow::Page::CircularTests)->table()->selectAll(); // compare before and after
    // The selected tests are read by a job: pictured once they are shown.
    const auto testsShown = [&window]() { return window.circularTestsPage()->viewer()->testCount() >= 2; };
    if (!waitFor(testsShown, 60000))
        problems << QApplication::translate("hc::app::Snapshot", "the circular tests page did not show the tests");
    save(&window, u"14-circular-tests.png"_s);
    window.showPage(MainWindow::Page::Sessions);
    window.browser(MainWindow::Page::Sessions)->selectSourceRow(0);
    save(&window, u"15-sessions.png"_s);
    window.showPage(MainWindow::Page::Calibrations);
    window.browser(MainWindow::Page::Calibrations)->selectSourceRow(0);
    save(&window, u"16-calibrations.png"_s);
    // The calibrations page at the smallest supported size: every action of a stored
    // calibration visible, none behind the toolbar's ».
    window.resize(1024, 700);
    window.browser(MainWindow::Page::Calibrations)->selectSourceRow(0);
    save(&window, u"16-calibrations-1024x700.png"_s);
    window.resize(1400, 860);

    // Tolerances on the machine profiles (issue 11): a G limit between the before and the after
    // test's G (the first fails, the second passes), an H limit, and backlash limits on d1 (seen
    // on this circle) and θ4 (not seen: unknown). The list's Verdict column and the viewer's
    // verdict table show them.
    if (state.verification) {
        const double before = state.verification->before.analysis.G_um, after = state.verification->after.analysis.G_um;
        QList<storage::MachineProfile> profiles = window.profilesModel()->records();
        std::optional<storage::MachineProfile> judged;
        for (storage::MachineProfile& p : profiles) {
            p.tolerances.G_um = std::round(10 * std::sqrt(before * after)) / 10;
            p.tolerances.H_um = 5.0;
            p.tolerances.backlash[0] = 1.0;
            p.tolerances.backlash[3] = 20.0;
            if (auto saved = window.saveProfile(p); !saved)
                problems << saved.error();
            judged = p;
        }
        window.reload();
        window.showPage(MainWindow::Page::CircularTests);
        window.browser(MainWindow::Page::CircularTests)->table()->selectAll();
        settle();
        if (!waitFor(testsShown, 60000))
            problems << QApplication::translate("hc::app::Snapshot", "the circular tests page did not show the tests");
        save(&window, u"17-circular-tests-tolerances.png"_s);
        viewer.setProfileLookup([judged](qint64) { return judged; });
        viewer.centreToggle()->setChecked(true);
        if (auto set = viewer.setTests({ui::virtualBallbarTest(state.verification->before, QApplication::translate("hc::app::Snapshot", "Before")),
                                         ui::virtualBallbarTest(state.verification->after, QApplication::translate("hc::app::Snapshot", "After"))});
            !set)
            problems << set.error();
        save(&viewer, u"18-report-viewer-tolerances.png"_s);
        ProfileEditor limits;
        limits.resize(620, 1300); // tall enough for the tolerances group below the programs
        if (judged)
            limits.setProfile(*judged);
        limits.show();
        save(&limits, u"19-profile-editor-tolerances.png"_s);
    }

    // The machine's history: the wizard's session, calibration and tests, diagnosed by the job.
    window.showPage(MainWindow::Page::History);
    {
        ui::HistoryPage* history = window.historyPage();
        bool shown = false;
        const auto connection = QObject::connect(history, &ui::HistoryPage::historyShown, history, [&shown]() { shown = true; });
        if (window.profilesModel()->rowCount() > 0)
            history->selectProfile(window.profilesModel()->record(0).id);
        history->reload();
        if (!waitFor([&]() { return shown && history->model()->rowCount() > 0; }, 60000))
            problems << QApplication::translate("hc::app::Snapshot", "the machine history did not load");
        QObject::disconnect(connection);
    }
    save(&window, u"20-history.png"_s);
    window.resize(1024, 700); // the smallest screen the workstation is laid out for
    save(&window, u"20-history-1024x700.png"_s);
    window.resize(1400, 860);

    // The complete report of the calibration the wizard stored (issue 12), page by page: the
    // PDF as the calibrations page writes it, its pages rendered by pdftoppm (poppler-utils).
    if (const qint64 calibrationId = state.savedCalibrationId; calibrationId > 0 && window.database()) {
        const QString pdf = temp.filePath(u"calibration-report.pdf"_s);
        const auto data = core::loadCalibrationReportData(*window.database(), calibrationId);
        const auto written = data ? ui::writeCalibrationReportPdf(pdf, *data) : std::expected<int, QString>(std::unexpected(data.error()));
        const QString pdftoppm = QStandardPaths::findExecutable(u"pdftoppm"_s);
        if (!written) {
            problems << written.error();
        } else if (pdftoppm.isEmpty()) {
            problems << QApplication::translate("hc::app::Snapshot", "the report pages need pdftoppm (poppler-utils)");
        } else {
            QProcess render;
            render.start(pdftoppm, {u"-png"_s, u"-r"_s, u"72"_s, pdf, temp.filePath(u"report-page"_s)});
            if (!render.waitForFinished(120000) || render.exitStatus() != QProcess::NormalExit || render.exitCode() != 0) {
                problems << QApplication::translate("hc::app::Snapshot", "pdftoppm failed: %1").arg(QString::fromLocal8Bit(render.readAllStandardError()).trimmed());
            } else {
                // pdftoppm numbers the pages report-page-1.png or report-page-01.png (by their count).
                const QStringList pages = QDir(temp.path()).entryList({u"report-page-*.png"_s}, QDir::Files, QDir::Name);
                if (pages.size() != *written)
                    problems << QApplication::translate("hc::app::Snapshot", "the report has %1 pages, %2 were rendered").arg(*written).arg(pages.size());
                for (int i = 0; i < pages.size(); ++i) {
                    QFile page(QDir(temp.path()).filePath(pages[i]));
                    const QString path = dir.filePath(u"22-report-page-%1.png"_s.arg(i + 1));
                    if (!page.open(QIODevice::ReadOnly))
                        problems << QApplication::translate("hc::app::Snapshot", "cannot read %1").arg(page.fileName());
                    else if (const auto copied = storage::writeFileAtomically(path, page.readAll()); !copied)
                        problems << copied.error().toString();
                    else
                        files << path;
                }
            }
        }
    } else {
        problems << QApplication::translate("hc::app::Snapshot", "no stored calibration to report");
    }

    // "Compare with…": two calibrations of one simulated machine, each from its own noise.
    {
        const model::MachineGeometry g;
        solver::ComparedCalibration compared[2];
        const auto plan = solver::planMeasurements(g, {});
        for (int i = 0; plan && i < 2; ++i) {
            solver::SimulationOptions sim;
            sim.seed = std::uint64_t(11 + i);
            if (const auto session = solver::simulateSession(model::Machine{g, solver::paperErrors(7)}, Eigen::Vector3d(0, 0, 1500), plan->poses, sim)) {
                compared[i].session = *session;
                compared[i].estimate = solver::calibrate(g, *session).estimate;
            }
        }
        ui::ComparisonDialog dialog(QString(), 1, 2, &window);
        if (const auto r = solver::compareCalibrations(g, compared[0], compared[1])) {
            dialog.setComparison(core::StoredComparison{1, 2, QString(), QString(), *r});
        } else {
            problems << QString::fromStdString(r.error().message);
        }
        dialog.show();
        save(&dialog, u"21-compare.png"_s);
        dialog.hide();
    }

    if (!problems.isEmpty())
        return std::unexpected(problems.join(u"; "_s));
    return files;
}

} // namespace hc::app
