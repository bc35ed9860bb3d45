// Resumable work in the window (issue 12): a stored calibration's state and the actions of its
// steps on the calibrations page, linking a trace imported later, calibrating a stored session,
// and the questions of an import (profile, operator, the same file already stored).

#include "UiTestSupport.h"

#include "core/ReportJson.h"
#include "model/ErrorParameters.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/ParameterFile.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"
#include "ui/CircularReportViewer.h"
#include "ui/ImportDialog.h"
#include "ui/MainWindow.h"
#include "ui/RecordBrowser.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/records/CircularTestsPage.h"
#include "ui/records/SessionsPage.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/VerifyPage.h"

#include <QJsonDocument>

#include <memory>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCryptographicHash>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QWizard>

using namespace Qt::Literals::StringLiterals;
using hc::core::ImportJobParams;
using hc::storage::CalibrationState;
using hc::ui::MainWindow;

namespace {

const QString kSession = QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv");

/// Wait for the window's import job: the new record's id, 0 when it was refused.
qint64 waitForImport(MainWindow& w, const std::function<void()>& start)
{
    QSignalSpy done(&w, &MainWindow::importFinished);
    QSignalSpy failed(&w, &MainWindow::importFailed);
    QTimer dismiss; // a refusal's message box must not block the test
    QObject::connect(&dismiss, &QTimer::timeout, &w, [] {
        if (QWidget* box = QApplication::activeModalWidget())
            box->close();
    });
    dismiss.start(20);
    start();
    if (!QTest::qWaitFor([&] { return done.size() + failed.size() > 0; }, 30000) || done.isEmpty())
        return 0;
    return done.first().first().toLongLong();
}

hc::storage::CalibrationRecord someCalibration(qint64 sessionId)
{
    hc::storage::CalibrationRecord c;
    c.sessionId = sessionId;
    for (int i = 0; i < hc::model::kParameterCount; ++i) {
        c.estimate.at(i) = (i + 1) / 30.0;
        c.sigma.at(i) = 0.1 / (i + 7);
    }
    c.stage1Rank = 18;
    c.stage2Rank = 21;
    c.stage1ResidualRmsUm = 0.29;
    c.stage2ResidualRmsUm = 0.31;
    c.reportJson = R"({"stage1":{"rank":18}})";
    return c;
}

/// A calibration as the wizard stores it: its report is calibrationReportJson() of a summary
/// with both stages (32 poses, 3 residuals each in stage 2), an hour old.
hc::storage::CalibrationRecord reportedCalibration(qint64 sessionId)
{
    hc::storage::CalibrationRecord c = someCalibration(sessionId);
    c.created = QDateTime::currentDateTimeUtc().addSecs(-3600);
    hc::solver::CalibrationSummary summary;
    summary.status = hc::solver::CalibrationStatus::Ok;
    summary.message = "stage 1 rank 18 of 26";
    auto fill = [](hc::solver::StageReport& stage, std::span<const hc::model::ParameterInfo> params, int rank, int perPose) {
        stage.parameters = int(params.size());
        stage.rank = rank;
        stage.measurements = 32;
        stage.residuals = 32 * perPose;
        // Written in reverse: the report's JSON objects sort their keys, the reader restores the
        // catalogue's order.
        for (auto it = params.rbegin(); it != params.rend(); ++it) {
            stage.names.emplace_back(it->name);
            stage.estimate.push_back(double(stage.names.size()));
            stage.sigma.push_back(0.25);
        }
        for (int i = 0; i < stage.residuals; ++i)
            stage.residualsUm.push_back(0.1 * ((i % 7) - 3));
        stage.residualRmsUm = 0.2;
        stage.termination = hc::solver::Termination::Convergence;
        stage.iterations = 4;
        stage.unidentifiable = {{{std::string(params[0].name), 0.7}, {std::string(params[1].name), -0.7}}};
    };
    fill(summary.stage1, hc::model::serialParameters(), 18, 1);
    fill(summary.stage2, hc::model::legParameters(), 21, 3);
    c.reportJson = QJsonDocument(hc::core::calibrationReportJson(summary)).toJson(QJsonDocument::Compact);
    return c;
}

int stateColumn(const hc::ui::CalibrationTableModel* model)
{
    for (int c = 0; c < model->columnCount(); ++c)
        if (model->headerData(c, Qt::Horizontal).toString() == u"State"_s)
            return c;
    return -1;
}

/// The set-up of the reopen cases: a window on a fresh database with the reference session
/// imported into the first profile; stored calibrations are opened as a double-click does.
struct Reopen {
    std::unique_ptr<MainWindow> window;
    qint64 profile = 0;
    qint64 session = 0; ///< 0: the import was refused

    explicit Reopen(const QString& database) : window(std::make_unique<MainWindow>(database))
    {
        profile = window->profilesModel()->record(0).id;
        session = waitForImport(*window, [&] { window->startImport(ImportJobParams::Kind::Session, kSession, profile); });
    }
    /// The records reloaded (after writes behind the window's back), the calibrations page shown.
    hc::ui::CalibrationsPage* showCalibrations()
    {
        window->reload();
        window->showPage(MainWindow::Page::Calibrations);
        return window->calibrationsPage();
    }
    /// Select calibration `id` and double-click it: the wizard it opened, or none.
    hc::ui::CalibrationWizard* openByDoubleClick(qint64 id)
    {
        auto* page = window->calibrationsPage();
        page->browser()->selectSourceRow(page->rowOf(id));
        const QModelIndex index = page->browser()->table()->currentIndex();
        emit page->browser()->table()->doubleClicked(index); // what a double-click emits
        for (auto* wizard : window->findChildren<hc::ui::CalibrationWizard*>())
            if (wizard->state().savedCalibrationId == id)
                return wizard;
        return nullptr;
    }
};

} // namespace

class TestCampaign final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    QString writeTrace(const QString& name, double lobe)
    {
        const QString path = m_dir.filePath(name);
        if (!hc::storage::writeTraceFile(path, hc::uitest::trace(3, -2, lobe)))
            qFatal("cannot write the trace");
        return path;
    }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_s));
    }

    void calibrationActionsFollowTheState()
    {
        MainWindow w(m_dir.filePath(u"states.sqlite"_s));
        QVERIFY(w.database());
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 profile = w.profilesModel()->record(0).id;
        const qint64 session = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Session, kSession, profile); });
        QVERIFY(session > 0);
        const auto id = hc::storage::CalibrationRepository(*w.database()).add(someCalibration(session));
        QVERIFY(id);
        w.reload();
        w.showPage(MainWindow::Page::Calibrations);
        auto* page = w.calibrationsPage();
        auto* model = w.calibrationsModel();
        const int column = stateColumn(model);
        QVERIFY(column >= 0);
        QCOMPARE(model->rowCount(), 1);
        page->browser()->selectSourceRow(0);
        auto stateShown = [&] { return model->data(model->index(page->rowOf(*id), column)).toString(); };
        QCOMPARE(stateShown(), u"identified"_s);
        for (QAction* a : {page->exportParametersAction(), page->compensateAction(), page->verifyAction(), page->rejectAction()}) {
            QVERIFY2(a->isEnabled(), qPrintable(a->text()));
            QVERIFY(page->browser()->table()->actions().contains(a)); // the context menu has it too
        }
        // At 1024×700 every action is on the toolbar itself, none behind its » extension.
        auto* tools = page->findChild<QToolBar*>(u"calibrationsToolBar"_s);
        QVERIFY(tools);
        QApplication::processEvents();
        for (QAction* a : tools->actions())
            QVERIFY2(tools->widgetForAction(a) && tools->widgetForAction(a)->isVisible(), qPrintable(a->text()));
        // The next step of an identified calibration is its export.
        QCOMPARE(page->nextStepAction(0), page->exportParametersAction());

        const QString params = m_dir.filePath(u"calibration.json"_s);
        QString suggested;
        qint64 offeredTest = 0;
        int testsOffered = -1;
        page->setPrompts(
            [&](const QString& s) -> std::optional<QString> {
                suggested = s;
                return params;
            },
            [&](const QList<hc::storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
                testsOffered = int(candidates.size());
                return candidates.isEmpty() ? std::nullopt : std::optional(offeredTest);
            },
            [] { return std::optional<QString>(u"ball slipped at pose 7"_s); });
        page->nextStepAction(0)->trigger();
        QVERIFY2(QFile::exists(params), qPrintable(params));
        QVERIFY(suggested.endsWith(u"calibration-%1.json"_s.arg(*id)));
        const auto written = hc::storage::readParameterFile(params);
        QVERIFY(written);
        QCOMPARE(written->values, someCalibration(session).estimate);
        QCOMPARE(stateShown(), u"compensation exported"_s);
        QCOMPARE(page->nextStepAction(page->rowOf(*id)), page->verifyAction());

        // A trace imported later is offered and, once chosen, verifies the calibration; the
        // tests page shows which calibration it verifies.
        offeredTest = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Trace, writeTrace(u"after.csv"_s, 1.5), profile); });
        QVERIFY(offeredTest > 0);
        w.showPage(MainWindow::Page::Calibrations);
        page->browser()->selectSourceRow(page->rowOf(*id));
        page->verifyAction()->trigger();
        QCOMPARE(testsOffered, 1);
        QCOMPARE(stateShown(), u"verified"_s);
        QCOMPARE(hc::storage::CircularTestRepository(*w.database()).pairForCalibration(*id)->after->id, offeredTest);
        const auto* tests = w.circularTestsModel();
        QCOMPARE(tests->rowCount(), 1);
        QCOMPARE(tests->record(0).calibrationId, std::optional<qint64>(*id));
        QVERIFY(!page->nextStepAction(page->rowOf(*id)));

        // Mark rejected: the list shows it, the detail says why, the actions are off.
        QVERIFY(!page->reject(page->rowOf(*id), u"   "_s)); // no reason, no rejection
        QCOMPARE(stateShown(), u"verified"_s);
        page->browser()->selectSourceRow(page->rowOf(*id));
        page->rejectAction()->trigger();
        QCOMPARE(stateShown(), u"rejected"_s);
        QCOMPARE(hc::storage::CalibrationRepository(*w.database()).get(*id)->stateReason, u"ball slipped at pose 7"_s);
        QVERIFY2(page->detail()->toPlainText().contains(u"ball slipped at pose 7"_s), qPrintable(page->detail()->toPlainText()));
        for (QAction* a : {page->exportParametersAction(), page->compensateAction(), page->verifyAction(), page->rejectAction()})
            QVERIFY2(!a->isEnabled(), qPrintable(a->text()));
        const auto refused = page->exportParameters(page->rowOf(*id), m_dir.filePath(u"rejected.json"_s));
        QVERIFY(!refused);
        QVERIFY2(refused.error().contains(u"was rejected"_s), qPrintable(refused.error()));
        QVERIFY(!QFile::exists(m_dir.filePath(u"rejected.json"_s)));
    }

    void failedActionWarnsOnceCancelledSaysNothing()
    {
        MainWindow w(m_dir.filePath(u"guarded.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        const qint64 session = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Session, kSession, profile); });
        QVERIFY(session > 0);
        const auto id = hc::storage::CalibrationRepository(*w.database()).add(someCalibration(session));
        QVERIFY(id);
        w.reload();
        w.showPage(MainWindow::Page::Calibrations);
        auto* page = w.calibrationsPage();
        page->browser()->selectSourceRow(page->rowOf(*id));
        QStringList boxes;
        QTimer dismiss;
        QObject::connect(&dismiss, &QTimer::timeout, &w, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                boxes << box->text();
                box->close();
            }
        });
        dismiss.start(20);
        std::optional<QString> reason; // cancelled
        std::optional<QString> path;
        page->setPrompts([&](const QString&) { return path; }, [](const auto&) { return std::optional<qint64>(); }, [&] { return reason; });
        page->rejectAction()->trigger();
        page->exportParametersAction()->trigger();
        QVERIFY2(boxes.isEmpty(), qPrintable(boxes.join(u" | "_s))); // the user cancelled: nothing to say
        reason = u"  "_s; // no reason: refused, said once
        page->rejectAction()->trigger();
        QCOMPARE(boxes.size(), 1);
        QVERIFY2(boxes.first().startsWith(u"The calibration was not rejected: "_s), qPrintable(boxes.first()));
        QCOMPARE(hc::storage::CalibrationRepository(*w.database()).get(*id)->state, CalibrationState::Identified);
    }

    void laterTraceLinkedFromTheTestsPage()
    {
        MainWindow w(m_dir.filePath(u"link.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        const qint64 session = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Session, kSession, profile); });
        QVERIFY(session > 0);
        hc::storage::CalibrationRepository repo(*w.database());
        const auto old = repo.add(someCalibration(session));
        const auto rejected = repo.add(someCalibration(session));
        const auto latest = repo.add(someCalibration(session));
        QVERIFY(old && rejected && latest);
        QVERIFY(repo.apply(*rejected, hc::storage::CalibrationEvent::Rejected, u"wrong bar"_s));
        const qint64 test = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Trace, writeTrace(u"later.csv"_s, 2.0), profile); });
        QVERIFY(test > 0);
        w.showPage(MainWindow::Page::CircularTests);
        auto* page = w.circularTestsPage();
        QCOMPARE(w.circularTestsModel()->rowCount(), 1);
        page->browser()->selectSourceRow(0);
        QVERIFY(page->linkAction()->isEnabled());
        QVERIFY(page->browser()->table()->actions().contains(page->linkAction()));
        QList<qint64> offered;
        page->setCalibrationPrompt([&](const QList<hc::storage::CalibrationRecord>& candidates) -> std::optional<qint64> {
            for (const auto& c : candidates)
                offered << c.id;
            return candidates.first().id;
        });
        page->linkAction()->trigger();
        QCOMPARE(offered, (QList<qint64>{*latest, *old})); // newest first, not the rejected one
        QCOMPARE(w.circularTestsModel()->record(0).calibrationId, std::optional<qint64>(*latest));
        QVERIFY(!page->linkAction()->isEnabled()); // it verifies one calibration now
        const int column = stateColumn(w.calibrationsModel());
        const int row = w.calibrationsPage()->rowOf(*latest);
        QCOMPARE(w.calibrationsModel()->data(w.calibrationsModel()->index(row, column)).toString(), u"verified"_s);
        QCOMPARE(repo.get(*old)->state, CalibrationState::Identified);
    }

    void storedSessionOpensTheWizardAtIdentify()
    {
        MainWindow w(m_dir.filePath(u"wizard.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        const qint64 session = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Session, kSession, profile); });
        QVERIFY(session > 0);
        QVERIFY(hc::storage::SessionRepository(*w.database()).setExcluded(session, 4, true, u"bar slipped"_s));
        w.reload();
        w.showPage(MainWindow::Page::Sessions);
        auto* page = w.sessionsPage();
        page->browser()->selectSourceRow(0);
        QVERIFY(page->calibrateAction()->isEnabled());
        page->calibrateAction()->trigger();
        auto* wizard = w.findChild<hc::ui::CalibrationWizard*>();
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitFor([&] { return wizard->isVisible(); }, 5000));
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Identify));
        const auto& s = wizard->state();
        QCOMPARE(s.storedSessionId, session);
        QCOMPARE(s.profile.id, profile);
        QVERIFY(s.session);
        QCOMPARE(s.session->measurements.size(), std::size_t(32));
        QCOMPARE(s.identification.excludedRows, std::vector<int>{5}); // the stored exclusion, 1-based
        // The identification runs on the stored measurements.
        QTRY_VERIFY_WITH_TIMEOUT(wizard->currentPage()->isComplete(), 120000);
        QVERIFY(wizard->state().summary->ok());
        // On to the end: the calibration is stored with the stored session (no copy), and with
        // its after-test and parameter file it is verified.
        wizard->next();
        wizard->next();
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        auto* viewer = wizard->currentPage()->findChild<hc::ui::CircularReportViewer*>();
        QVERIFY(viewer);
        QVERIFY(viewer->importTrace(writeTrace(u"w-before.csv"_s, 6)).has_value());
        QVERIFY(viewer->importTrace(writeTrace(u"w-after.csv"_s, 1)).has_value());
        wizard->next();
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Save));
        const QString params = m_dir.filePath(u"wizard.json"_s);
        wizard->currentPage()->findChild<QLineEdit*>(u"paramsPath"_s)->setText(params);
        wizard->currentPage()->findChild<QLineEdit*>(u"pdfPath"_s)->setText(m_dir.filePath(u"wizard.pdf"_s));
        QSignalSpy closed(wizard, &QDialog::finished);
        const qint64 savedSession = wizard->state().storedSessionId;
        wizard->button(QWizard::FinishButton)->click();
        QTRY_COMPARE_WITH_TIMEOUT(closed.size(), 1, 60000);
        QCOMPARE(closed.first().first().toInt(), int(QDialog::Accepted));
        QVERIFY(QFile::exists(params));
        const auto sessions = hc::storage::SessionRepository(*w.database()).list();
        QVERIFY(sessions);
        QCOMPARE(sessions->size(), 1); // calibrated in place
        const auto calibrations = hc::storage::CalibrationRepository(*w.database()).listForSession(savedSession);
        QVERIFY(calibrations);
        QCOMPARE(calibrations->size(), 1);
        QCOMPARE(calibrations->first().state, CalibrationState::Verified);
        const auto excluded = hc::storage::SessionRepository(*w.database()).get(session);
        QVERIFY(excluded->rows[4].excluded); // the stored session is as it was
    }

    void storedCalibrationReopensAtItsNextStep()
    {
        Reopen bench(m_dir.filePath(u"reopen.sqlite"_s));
        QVERIFY(bench.session > 0);
        MainWindow& w = *bench.window;
        const qint64 profile = bench.profile;
        const qint64 session = bench.session;
        hc::storage::CalibrationRepository repo(*w.database());
        const auto identified = repo.add(reportedCalibration(session));
        const auto exported = repo.add(reportedCalibration(session));
        const auto verified = repo.add(reportedCalibration(session));
        const auto rejected = repo.add(reportedCalibration(session));
        QVERIFY(identified && exported && verified && rejected);
        QVERIFY(repo.apply(*exported, hc::storage::CalibrationEvent::CompensationExported));
        QVERIFY(repo.apply(*rejected, hc::storage::CalibrationEvent::Rejected, u"bar length wrong"_s));
        const qint64 linked = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Trace, writeTrace(u"r-linked.csv"_s, 1.2), profile); });
        const qint64 free = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Trace, writeTrace(u"r-free.csv"_s, 0.8), profile); });
        QVERIFY(linked > 0 && free > 0);
        QVERIFY(hc::storage::CircularTestRepository(*w.database()).linkToCalibration(linked, *verified));
        auto* page = bench.showCalibrations();
        auto openByDoubleClick = [&](qint64 id) { return bench.openByDoubleClick(id); };

        // Identified: the review, with the stored report's tables, the session and the model.
        page->browser()->selectSourceRow(page->rowOf(*identified));
        QVERIFY(page->openAction()->isEnabled());
        QVERIFY(page->browser()->table()->actions().contains(page->openAction()));
        auto* wizard = openByDoubleClick(*identified);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitFor([&] { return wizard->isVisible(); }, 5000));
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Review));
        {
            const auto& s = wizard->state();
            QCOMPARE(s.storedSessionId, session);
            QCOMPARE(s.profile.id, profile);
            QVERIFY(s.session);
            QCOMPARE(s.session->measurements.size(), std::size_t(32));
            QVERIFY(s.summary && s.summary->ok());
            QCOMPARE(s.summary->estimate, reportedCalibration(session).estimate);
            QCOMPARE(s.summary->stage1.residualsUm.size(), std::size_t(32));
            QCOMPARE(s.summary->stage2.residualsUm.size(), std::size_t(96));
            QCOMPARE(s.summary->stage1.rank, 18);
            // The catalogue's order, as solved (the JSON object had them sorted by name).
            QCOMPARE(s.summary->stage1.names.front(), std::string(hc::model::serialParameters().front().name));
            QCOMPARE(s.summary->stage1.estimate.front(), double(hc::model::serialParameters().size())); // its value came along
            QCOMPARE(s.summary->stage1.unidentifiable.size(), std::size_t(1));
            QVERIFY(!s.hasUnsavedCalibration());
        }
        QVERIFY(wizard->currentPage()->isComplete());
        auto* parameters = wizard->currentPage()->findChild<QTableView*>();
        QVERIFY(parameters);
        QCOMPARE(parameters->model()->rowCount(),
                 int(hc::model::serialParameters().size() + hc::model::legParameters().size()));
        wizard->reject();

        // Compensation exported: the verify page; a stored trace taken there is linked on Next.
        wizard = openByDoubleClick(*exported);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        auto* verify = qobject_cast<hc::ui::VerifyPage*>(wizard->currentPage());
        QVERIFY(verify);
        QVERIFY(verify->storedTraceButton()->isVisibleTo(verify));
        QCOMPARE(wizard->state().measuredTests.size(), 0); // no test before it, none linked
        QList<qint64> offered;
        verify->setStoredTracePrompt([&](const QList<hc::storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
            for (const auto& t : candidates)
                offered << t.id;
            return free;
        });
        verify->storedTraceButton()->click();
        QCOMPARE(offered, QList<qint64>{free}); // the linked one is not free
        QCOMPARE(repo.get(*exported)->state, CalibrationState::CompensationExported);
        wizard->next(); // linked by a job; the page is left once it has committed
        QVERIFY(verify->linkJob());
        QVERIFY(!verify->isComplete()); // no second Next while it links
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        QTRY_COMPARE_WITH_TIMEOUT(wizard->currentId(), int(hc::ui::CalibrationWizard::Save), 30000);
        QVERIFY(!verify->linkJob());
        QCOMPARE(repo.get(*exported)->state, CalibrationState::Verified);
        QCOMPARE(hc::storage::CircularTestRepository(*w.database()).get(free)->calibrationId, std::optional<qint64>(*exported));
        wizard->back();
        wizard->next(); // linked once: nothing is linked again
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Save));
        wizard->reject();
        QTRY_COMPARE(w.calibrationsModel()->record(page->rowOf(*exported)).state, CalibrationState::Verified);

        // Verified: the save and report end, with its after-test loaded (samples and all).
        wizard = openByDoubleClick(*verified);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Save));
        QCOMPARE(wizard->state().measuredTests.size(), 1);
        QCOMPARE(wizard->state().measuredTests.first().id, linked);
        QCOMPARE(wizard->state().measuredTests.first().trace.samples.size(), std::size_t(720));
        wizard->reject();

        // Rejected: refused with the reason; the action is off, a double-click says why.
        page->browser()->selectSourceRow(page->rowOf(*rejected));
        QVERIFY(!page->openAction()->isEnabled());
        hc::ui::CalibrationWizard direct(w.profilesModel()->records(), w.database());
        const auto refused = direct.openStoredCalibration(*repo.get(*rejected));
        QVERIFY(!refused);
        QVERIFY2(refused.error().contains(u"bar length wrong"_s), qPrintable(refused.error()));
        QString shown;
        QTimer dismiss;
        QObject::connect(&dismiss, &QTimer::timeout, &w, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                shown = box->text();
                box->close();
            }
        });
        dismiss.start(20);
        QVERIFY(!openByDoubleClick(*rejected));
        QVERIFY2(shown.contains(u"bar length wrong"_s), qPrintable(shown));
    }

    void reopenedVerifyRefusesAnAfterTestThatCannotBeAnalysed()
    {
        // The link job analyses a test imported on the page before storing it: one that cannot
        // be analysed (here: no samples) is refused with the reason, nothing is stored or linked.
        Reopen bench(m_dir.filePath(u"unanalysable.sqlite"_s));
        QVERIFY(bench.session > 0);
        hc::storage::CalibrationRepository repo(*bench.window->database());
        const auto exported = repo.add(reportedCalibration(bench.session));
        QVERIFY(exported);
        QVERIFY(repo.apply(*exported, hc::storage::CalibrationEvent::CompensationExported));
        bench.showCalibrations();
        auto* wizard = bench.openByDoubleClick(*exported);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        auto* verify = qobject_cast<hc::ui::VerifyPage*>(wizard->currentPage());
        QVERIFY(verify);
        hc::storage::CircularTestRecord empty;
        empty.label = u"empty after-test"_s;
        empty.trace = hc::uitest::trace(0, 0, 0, 0);
        QVERIFY(empty.trace.samples.empty());
        wizard->state().measuredTests.append(empty);
        wizard->next();
        QVERIFY(verify->linkJob());
        QTRY_VERIFY_WITH_TIMEOUT(!verify->linkJob(), 30000);
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify)); // the page is kept
        QVERIFY(verify->isComplete());
        const QString status = verify->findChild<QLabel*>(u"verifyStatus"_s)->text();
        QVERIFY2(status.contains(u"cannot be analysed"_s) && status.contains(u"no samples"_s) && status.contains(u"empty after-test"_s),
                 qPrintable(status));
        QCOMPARE(repo.get(*exported)->state, CalibrationState::CompensationExported);
        QCOMPARE(hc::storage::CircularTestRepository(*bench.window->database()).list()->size(), 0);
        QCOMPARE(wizard->state().storedTestCount, 0);
        QCOMPARE(wizard->state().measuredTests.first().id, qint64(0));

        // With a test that can be analysed instead, the same Next stores and links it.
        wizard->state().measuredTests.first().trace = hc::uitest::trace(2, 1, 0.5);
        wizard->next();
        QVERIFY(verify->linkJob());
        // Nothing can join the batch while it is being stored.
        QVERIFY(!verify->storedTraceButton()->isEnabled());
        QVERIFY(!verify->viewer()->importAction()->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(wizard->currentId(), int(hc::ui::CalibrationWizard::Save), 30000);
        QCOMPARE(repo.get(*exported)->state, CalibrationState::Verified);
        const auto pair = hc::storage::CircularTestRepository(*bench.window->database()).pairForCalibration(*exported);
        QVERIFY(pair && pair->after);
        QCOMPARE(pair->after->label, u"empty after-test"_s);
        QVERIFY(pair->after->figures.G_um > 0); // analysed on the worker
        QCOMPARE(wizard->state().measuredTests.first().id, pair->after->id);
        wizard->reject();
    }

    void linkCommittedAfterBackIsKeptOnce()
    {
        // Back while the link job runs: the committed records are written back (never stored a
        // second time by the next Next) and the wizard does not move on from another page.
        Reopen bench(m_dir.filePath(u"linkback.sqlite"_s));
        QVERIFY(bench.session > 0);
        hc::storage::CalibrationRepository repo(*bench.window->database());
        // Identified: the wizard opens at the review, so the verify page has a page before it.
        const auto exported = repo.add(reportedCalibration(bench.session));
        QVERIFY(exported);
        bench.showCalibrations();
        auto* wizard = bench.openByDoubleClick(*exported);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Review));
        wizard->next();
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        auto* verify = qobject_cast<hc::ui::VerifyPage*>(wizard->currentPage());
        QVERIFY(verify);
        hc::storage::CircularTestRecord after;
        after.label = u"after, linked while away"_s;
        after.trace = hc::uitest::trace(2, 1, 0.5);
        wizard->state().measuredTests.append(after);
        wizard->next();
        QVERIFY(verify->linkJob());
        const int verifyId = wizard->currentId();
        wizard->back();
        QVERIFY(wizard->currentId() != verifyId);
        const int away = wizard->currentId();
        QTRY_VERIFY_WITH_TIMEOUT(!verify->linkJob(), 30000);
        QCOMPARE(wizard->currentId(), away); // not moved from the page shown
        QCOMPARE(repo.get(*exported)->state, CalibrationState::Verified);
        hc::storage::CircularTestRepository tests(*bench.window->database());
        QCOMPARE(tests.list()->size(), 1);
        QCOMPARE(wizard->state().storedTestCount, 1);
        QVERIFY(wizard->state().measuredTests.first().id > 0);
        wizard->next(); // back on the verify page
        QCOMPARE(wizard->currentId(), verifyId);
        wizard->next(); // nothing left to link: on to Save at once
        QTRY_COMPARE_WITH_TIMEOUT(wizard->currentId(), int(hc::ui::CalibrationWizard::Save), 30000);
        QCOMPARE(tests.list()->size(), 1);
        wizard->reject();
    }

    void verifyPageTakesAStoredTrace()
    {
        // The after-test was imported on its own; the wizard's verify page takes it from the
        // database and, on save, links it instead of storing a copy.
        MainWindow w(m_dir.filePath(u"storedtrace.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        const qint64 session = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Session, kSession, profile); });
        const qint64 after = waitForImport(w, [&] { w.startImport(ImportJobParams::Kind::Trace, writeTrace(u"s-after.csv"_s, 1), profile); });
        QVERIFY(session > 0 && after > 0);
        auto* wizard = w.calibrateStoredSession(session);
        QVERIFY(wizard);
        QTRY_VERIFY_WITH_TIMEOUT(wizard->currentPage()->isComplete(), 120000);
        wizard->next();
        wizard->next();
        QCOMPARE(wizard->currentId(), int(hc::ui::CalibrationWizard::Verify));
        auto* page = qobject_cast<hc::ui::VerifyPage*>(wizard->currentPage());
        QVERIFY(page);
        QVERIFY(page->viewer()->importTrace(writeTrace(u"s-before.csv"_s, 6)).has_value());
        QList<qint64> offered;
        page->setStoredTracePrompt([&](const QList<hc::storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
            for (const auto& t : candidates)
                offered << t.id;
            return after;
        });
        page->storedTraceButton()->click();
        QCOMPARE(offered, QList<qint64>{after});
        QCOMPARE(wizard->state().measuredTests.size(), 2);
        QCOMPARE(wizard->state().measuredTests.last().id, after);
        wizard->next();
        wizard->currentPage()->findChild<QLineEdit*>(u"paramsPath"_s)->setText(m_dir.filePath(u"s.json"_s));
        wizard->currentPage()->findChild<QLineEdit*>(u"pdfPath"_s)->setText(m_dir.filePath(u"s.pdf"_s));
        QSignalSpy closed(wizard, &QDialog::finished);
        wizard->button(QWizard::FinishButton)->click();
        QTRY_COMPARE_WITH_TIMEOUT(closed.size(), 1, 60000);
        QCOMPARE(closed.first().first().toInt(), int(QDialog::Accepted));
        const auto calibrations = hc::storage::CalibrationRepository(*w.database()).listForSession(session);
        QVERIFY(calibrations && calibrations->size() == 1);
        QCOMPARE(calibrations->first().state, CalibrationState::Verified);
        const auto pair = hc::storage::CircularTestRepository(*w.database()).pairForCalibration(calibrations->first().id);
        QVERIFY(pair && pair->after);
        QCOMPARE(pair->after->id, after); // linked, not copied
        QCOMPARE(hc::storage::CircularTestRepository(*w.database()).list()->size(), 2); // the stored one and the new "before"
    }

    void assembledSessionIsKnownByItsRecordings()
    {
        // A session file assembled from recordings is stored with the recordings' SHA-256, not
        // the file's: importing the same file again, or another file of the same recordings
        // (another note line), is flagged as stored and opens the stored one.
        MainWindow w(m_dir.filePath(u"assembled.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        QFile reference(kSession);
        QVERIFY(reference.open(QIODevice::ReadOnly));
        const QByteArray text = reference.readAll();
        const qsizetype firstLine = text.indexOf('\n') + 1; // "# hybridcal session"
        const QByteArray head = text.left(firstLine), body = text.mid(firstLine);
        const QByteArray recordings = QCryptographicHash::hash("the recordings", QCryptographicHash::Sha256).toHex();
        const QByteArray notes = "# source: assembled from recordings\n# machine_log: m.csv\n# ballbar_log: b-100.csv\n"
                                 "# ballbar_log: b-150.csv\n# recordings_sha256: "
                                 + recordings + "\n";
        const auto write = [&](const QString& name, const QByteArray& text) {
            QFile f(m_dir.filePath(name));
            if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
                qFatal("cannot write %s", qPrintable(name));
            return f.fileName();
        };
        const QString assembled = write(u"assembled.csv"_s, head + notes + body);
        const QString again = write(u"assembled-again.csv"_s, head + notes + "# note: the same run, written once more\n" + body);
        const QString other = write(u"assembled-other.csv"_s,
                                    head + QByteArray(notes).replace(recordings, QCryptographicHash::hash("other", QCryptographicHash::Sha256).toHex())
                                        + body);

        bool warned = true;
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            warned = !dialog.duplicateLabel()->isHidden();
            return dialog.profileBox()->currentData().toLongLong() == profile ? int(QDialog::Accepted) : int(QDialog::Rejected);
        });
        const qint64 first = waitForImport(w, [&] { w.importWithQuestions(ImportJobParams::Kind::Session, assembled); });
        QVERIFY(first > 0);
        QVERIFY(!warned);
        const auto stored = hc::storage::SessionRepository(*w.database()).get(first);
        QCOMPARE(stored->source.kind, hc::storage::SessionSource::Kind::Machine);
        QCOMPARE(stored->source.sha256, QString::fromLatin1(recordings));

        QCOMPARE(*w.storedCopiesOf(ImportJobParams::Kind::Session, assembled), QList<qint64>{first});
        QCOMPARE(*w.storedCopiesOf(ImportJobParams::Kind::Session, again), QList<qint64>{first});
        QVERIFY(w.storedCopiesOf(ImportJobParams::Kind::Session, other)->isEmpty());
        QVERIFY(w.storedCopiesOf(ImportJobParams::Kind::Session, kSession)->isEmpty());

        qint64 offered = 0;
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            warned = !dialog.duplicateLabel()->isHidden();
            offered = dialog.openExistingButton() ? dialog.existingId() : 0;
            return offered ? int(hc::ui::ImportDialog::OpenExisting) : int(QDialog::Rejected);
        });
        for (const QString& file : {assembled, again}) {
            warned = false;
            offered = 0;
            w.importWithQuestions(ImportJobParams::Kind::Session, file);
            QVERIFY2(warned, qPrintable(file));
            QCOMPARE(offered, first);
        }
        QCOMPARE(w.sessionsModel()->rowCount(), 1); // not imported again
    }

    void importAsksAndWarnsOfTheSameFile()
    {
        MainWindow w(m_dir.filePath(u"imports.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        int asked = 0;
        bool warned = true;
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            ++asked;
            warned = !dialog.duplicateLabel()->isHidden();
            if (dialog.profileBox()->currentData().toLongLong() != profile || !dialog.operatorEdit())
                return int(QDialog::Rejected);
            dialog.operatorEdit()->setText(u"A. Tester"_s);
            return int(QDialog::Accepted);
        });
        const qint64 first = waitForImport(w, [&] { w.importWithQuestions(ImportJobParams::Kind::Session, kSession); });
        QCOMPARE(asked, 1);
        QVERIFY(!warned);
        QVERIFY(first > 0);
        QCOMPARE(hc::storage::SessionRepository(*w.database()).get(first)->operatorName, u"A. Tester"_s);

        // The same file again: the dialog says it is stored and offers to open it.
        QString warning;
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            ++asked;
            warning = dialog.duplicateLabel()->isHidden() ? QString() : dialog.duplicateLabel()->text();
            return dialog.openExistingButton() ? int(hc::ui::ImportDialog::OpenExisting) : int(QDialog::Rejected);
        });
        w.showPage(MainWindow::Page::Profiles);
        w.importWithQuestions(ImportJobParams::Kind::Session, kSession);
        QCOMPARE(asked, 2);
        QVERIFY2(warning.contains(u"already stored"_s) && warning.contains(QString::number(first)), qPrintable(warning));
        QCOMPARE(w.currentPage(), MainWindow::Page::Sessions);
        QCOMPARE(w.sessionsModel()->rowCount(), 1); // not imported again
        QCOMPARE(w.sessionsModel()->record(w.sessionsPage()->browser()->currentSourceRow()).id, first);

        // A trace: the same question (no operator), the same warning for the same bytes only.
        const QString trace = writeTrace(u"dup.csv"_s, 1.0);
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            ++asked;
            warned = !dialog.duplicateLabel()->isHidden();
            return dialog.operatorEdit() ? int(QDialog::Rejected) : int(QDialog::Accepted);
        });
        const qint64 test = waitForImport(w, [&] { w.importWithQuestions(ImportJobParams::Kind::Trace, trace); });
        QVERIFY(test > 0);
        QVERIFY(!warned);
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            ++asked;
            warned = !dialog.duplicateLabel()->isHidden();
            return dialog.existingId() == test ? int(hc::ui::ImportDialog::OpenExisting) : int(QDialog::Rejected);
        });
        w.importWithQuestions(ImportJobParams::Kind::Trace, trace);
        QVERIFY(warned);
        QCOMPARE(w.currentPage(), MainWindow::Page::CircularTests);
        QCOMPARE(w.circularTestsModel()->rowCount(), 1);
        w.setImportPrompt([&](hc::ui::ImportDialog& dialog) {
            warned = !dialog.duplicateLabel()->isHidden();
            return int(QDialog::Rejected);
        });
        w.importWithQuestions(ImportJobParams::Kind::Trace, writeTrace(u"other.csv"_s, 2.5));
        QVERIFY(!warned); // other bytes: no warning
        QCOMPARE(w.circularTestsModel()->rowCount(), 1); // cancelled: nothing stored
    }
};

QTEST_MAIN(TestCampaign)
#include "tst_campaign.moc"
