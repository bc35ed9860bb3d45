#include "UiTestSupport.h"
#include "tests/SmallDisk.h"

#include "core/CalibrationJob.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ParameterFile.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"
#include "ui/CircularReportViewer.h"
#include "ui/PolarDeviationPlot.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/SavePage.h"
#include "ui/compensation/CompensateDialog.h"
#include "ui/wizard/WizardSupport.h"

#include <qcustomplot.h>

#include <QAbstractButton>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QDate>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <qcustomplot.h>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>

#include <atomic>
#include <QPointer>
#include <QThread>

using namespace Qt::Literals::StringLiterals;
using hc::ui::CalibrationWizard;

class TestWizard final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    static hc::storage::Database openDb(const QString& path)
    {
        auto db = hc::storage::Database::open(path);
        if (!db)
            qFatal("cannot open %s", qPrintable(db.error().toString()));
        return std::move(*db);
    }

    /// Walk to the identify page on a simulated session.
    static void toIdentify(CalibrationWizard& wizard)
    {
        QElapsedTimer clock;
        clock.start();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Setup));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Plan));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 60000);
        QVERIFY(wizard.state().plan.has_value());
        QCOMPARE(int(wizard.state().plan->poses.size()), 32);
        qDebug("plan after %lld ms", clock.elapsed());
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Acquire));
        QVERIFY(!wizard.currentPage()->isComplete());
        auto* acquire = wizard.currentPage()->findChild<QPushButton*>(u"acquire"_s);
        QVERIFY(acquire);
        QTest::mouseClick(acquire, Qt::LeftButton);
        // Simulated off the UI thread.
        QTRY_VERIFY2_WITH_TIMEOUT(wizard.currentPage()->isComplete(), qPrintable(wizard.currentPage()->findChild<QLabel*>(u"acquireMessage"_s)->text()), 30000);
        QCOMPARE(int(wizard.state().session->measurements.size()), 32);
        QVERIFY(wizard.state().source.truth.has_value());
        auto* table = wizard.currentPage()->findChild<QTableView*>();
        QCOMPARE(table->model()->rowCount(), 32);
        qDebug("acquired after %lld ms", clock.elapsed());
    }

    /// Walk from Setup to a finished identification.
    static void toSolved(CalibrationWizard& wizard)
    {
        toIdentify(wizard);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY(wizard.state().summary.has_value());
    }

    /// From a finished identification through Review and Verify (its run finished) to Save.
    static void solvedToSave(CalibrationWizard& wizard)
    {
        wizard.next(); // review
        wizard.next(); // verify
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Save));
    }

    /// The save page's parameter file and PDF: NAME.json and NAME.pdf in the test's folder.
    void setSavePaths(QWizardPage* page, const QString& name) const
    {
        page->findChild<QLineEdit*>(u"paramsPath"_s)->setText(m_dir.filePath(name + u".json"_s));
        page->findChild<QLineEdit*>(u"pdfPath"_s)->setText(m_dir.filePath(name + u".pdf"_s));
    }

    static void backTo(CalibrationWizard& wizard, int id)
    {
        while (wizard.currentId() != id && wizard.currentId() != int(CalibrationWizard::Setup))
            wizard.back();
        QCOMPARE(wizard.currentId(), id);
    }

private slots:
    void endToEndOnSimulatedSession()
    {
        auto db = openDb(m_dir.filePath(u"wizard.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        QVERIFY(profiles.has_value() && !profiles->isEmpty());
        CalibrationWizard wizard(*profiles, &db);
        QSignalSpy saved(&wizard, &CalibrationWizard::saved);
        wizard.show();
        QVERIFY(QTest::qWaitForWindowExposed(&wizard));
        toIdentify(wizard);

        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY(wizard.state().summary.has_value());
        const auto& summary = *wizard.state().summary;
        QVERIFY2(summary.ok(), summary.message.c_str());
        QCOMPARE(summary.stage1.rank, 18);
        QVERIFY(!wizard.currentPage()->findChild<QLabel*>(u"solveCost"_s)->text().isEmpty());

        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Review));
        auto* parameters = wizard.currentPage()->findChild<QTableView*>();
        QCOMPARE(parameters->model()->rowCount(), 47);
        const QString first = parameters->model()->index(0, 2).data().toString();
        QVERIFY2(first.contains(u"±"_s) && first.contains(u"arcsec"_s), qPrintable(first));
        const QString identifiability = wizard.currentPage()->findChild<QTextBrowser*>(u"identifiability"_s)->toPlainText();
        QVERIFY(identifiability.contains(u"rank 18 of 26"_s));
        QVERIFY2(identifiability.contains(u"cannot tell"_s), qPrintable(identifiability));
        QVERIFY2(identifiability.contains(u"8 combinations cannot be identified"_s), qPrintable(identifiability));
        // Each estimate's flag follows the rule (|estimate| < 2σ or 1σ above the limit) on the
        // solver's numbers, and the flagged ones are named above the stages.
        int flagged = 0;
        for (int row = 0; row < parameters->model()->rowCount(); ++row) {
            const auto& stage = parameters->model()->index(row, 0).data().toInt() == 1 ? summary.stage1 : summary.stage2;
            const std::string name = parameters->model()->index(row, 1).data().toString().toStdString();
            const auto at = std::find(stage.names.begin(), stage.names.end(), name) - stage.names.begin();
            const double estimate = stage.estimate[std::size_t(at)], sigma = stage.sigma[std::size_t(at)];
            const bool arcsec = parameters->model()->index(row, 2).data().toString().contains(u"arcsec"_s);
            const bool poor = sigma > (arcsec ? 30.0 : 100.0) || std::abs(estimate) < 2 * sigma;
            const QString flag = parameters->model()->index(row, 3).data().toString();
            QCOMPARE(flag.startsWith(u"poorly determined"_s), poor);
            if (poor) {
                ++flagged;
                QVERIFY2(identifiability.contains(QString::fromStdString(name)), name.c_str());
            }
        }
        QVERIFY(flagged > 0); // the paper's stage-2 legs include estimates within 2σ of zero
        QVERIFY2(identifiability.contains(u"%1 estimates are poorly determined"_s.arg(flagged)), qPrintable(identifiability));
        // Stage 2 residuals beside stage 1: d1, d2, d3 of every pose.
        auto* stage2 = wizard.currentPage()->findChild<QCustomPlot*>(u"stage2Residuals"_s);
        QVERIFY(stage2 && stage2->isVisible());
        QCOMPARE(stage2->plottableCount(), 3);
        int bars = 0;
        for (int i = 0; i < 3; ++i)
            bars += qobject_cast<QCPBars*>(stage2->plottable(i))->data()->size();
        QCOMPARE(bars, int(summary.stage2.residualsUm.size()));
        QCOMPARE(bars, 3 * summary.stage2.measurements);

        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Verify));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.state().verification.has_value(), 120000);
        QTRY_VERIFY(wizard.currentPage()->isComplete());
        const auto& v = *wizard.state().verification;
        QVERIFY2(v.after.analysis.G_um < v.before.analysis.G_um, "compensation must improve the circular test");
        auto* viewer = wizard.currentPage()->findChild<hc::ui::CircularReportViewer*>();
        QCOMPARE(viewer->testCount(), 2);
        QCOMPARE(viewer->plot()->curveCount(), 4);

        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Save));
        // Compensate a program… with the identified model; the session is simulated, so the
        // dialog predicts on the prototype's true errors.
        {
            auto* savePage = qobject_cast<hc::ui::SavePage*>(wizard.currentPage());
            QVERIFY(savePage && savePage->findChild<QPushButton*>(u"wizardCompensate"_s)->isEnabled());
            const auto source = savePage->compensationSource();
            QCOMPARE(source.model.errors, summary.estimate);
            QVERIFY(source.truth.has_value() && wizard.state().source.truth.has_value());
            QCOMPARE(*source.truth, *wizard.state().source.truth);
            QCOMPARE(source.profileName, wizard.state().profile.name);
        }
        // Default names carry the time, so they do not overwrite the previous calibration's.
        const QString defaultPdf = wizard.currentPage()->findChild<QLineEdit*>(u"pdfPath"_s)->text();
        QVERIFY2(QFileInfo(defaultPdf).fileName().startsWith(u"hybridcal-"_s) && defaultPdf.endsWith(u".pdf"_s)
                     && QFileInfo(defaultPdf).fileName() != u"hybridcal-report.pdf"_s,
                 qPrintable(defaultPdf));
        QVERIFY(QFileInfo(defaultPdf).fileName().contains(QDate::currentDate().toString(u"yyyyMMdd"_s)));
        const QString params = m_dir.filePath(u"model.json"_s);
        const QString pdf = m_dir.filePath(u"report.pdf"_s);
        wizard.currentPage()->findChild<QLineEdit*>(u"paramsPath"_s)->setText(params);
        wizard.currentPage()->findChild<QLineEdit*>(u"pdfPath"_s)->setText(pdf);
        QTest::mouseClick(wizard.button(QWizard::FinishButton), Qt::LeftButton);
        // Stored off the UI thread; the wizard closes once everything is written.
        QTRY_COMPARE(saved.count(), 1);
        QTRY_COMPARE(wizard.result(), int(QDialog::Accepted));

        auto content = hc::storage::readParameterFile(params);
        QVERIFY(content.has_value());
        QCOMPARE(content->values, summary.estimate);
        QVERIFY(content->uncertainty.has_value());
        QFile report(pdf);
        QVERIFY(report.open(QIODevice::ReadOnly));
        QVERIFY(report.read(5) == "%PDF-");

        auto sessions = hc::storage::SessionRepository(db).list();
        QVERIFY(sessions.has_value());
        QCOMPARE(sessions->size(), 1);
        QCOMPARE(sessions->first().measurements, 32);
        auto calibrations = hc::storage::CalibrationRepository(db).listForSession(sessions->first().id);
        QVERIFY(calibrations.has_value());
        QCOMPARE(calibrations->size(), 1);
        QCOMPARE(calibrations->first().stage1Rank, 18);
        auto pair = hc::storage::CircularTestRepository(db).pairForCalibration(calibrations->first().id);
        QVERIFY(pair.has_value() && pair->after.has_value());
    }

    void cancelSolve()
    {
        auto db = openDb(m_dir.filePath(u"cancel.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toIdentify(wizard);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        // The job was started by initializePage; cancel before it can report.
        auto* cancel = wizard.currentPage()->findChild<QPushButton*>(u"cancelSolve"_s);
        QVERIFY(cancel->isEnabled());
        QVERIFY(!wizard.currentPage()->isComplete());
        // click() rather than a mouse event: nothing may process the solver's queued result
        // between the page start and the press, or the (fast) solve could be delivered first.
        cancel->click();
        auto* status = wizard.currentPage()->findChild<QLabel*>(u"solveStatus"_s);
        QTRY_VERIFY2_WITH_TIMEOUT(status->text().contains(u"Cancelled"_s), qPrintable(status->text()), 20000);
        QVERIFY(!wizard.state().summary.has_value());
        QVERIFY(!wizard.currentPage()->isComplete());
        // And it can be solved again afterwards.
        QTest::mouseClick(wizard.currentPage()->findChild<QPushButton*>(u"restartSolve"_s), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY(wizard.state().summary->ok());
    }

    void importedSessionAndMeasuredTraces()
    {
        auto db = openDb(m_dir.filePath(u"imported.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        // Setup and plan say otherwise; the file (150 mm, 32 poses) must win.
        wizard.currentPage()->findChild<QDoubleSpinBox*>(u"barLength"_s)->setValue(100);
        wizard.next();
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 60000);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Acquire));
        auto* page = wizard.currentPage();
        page->findChild<QRadioButton*>()->setChecked(true); // "Import a session file" comes first
        auto* path = page->findChild<QLineEdit*>(u"sessionPath"_s);
        auto* acquire = page->findChild<QPushButton*>(u"acquire"_s);
        auto* message = page->findChild<QLabel*>(u"acquireMessage"_s);

        // An unreadable file: a message naming it, and nothing acquired.
        path->setText(m_dir.filePath(u"nope.csv"_s));
        QTest::mouseClick(acquire, Qt::LeftButton);
        QTRY_VERIFY2(message->text().contains(u"refused"_s), qPrintable(message->text()));
        QVERIFY2(message->text().contains(u"nope.csv"_s), qPrintable(message->text()));
        QVERIFY(!page->isComplete());

        path->setText(QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"));
        QTest::mouseClick(acquire, Qt::LeftButton);
        QTRY_VERIFY2(page->isComplete(), qPrintable(message->text()));
        QCOMPARE(wizard.state().source.kind, hc::storage::SessionSource::Kind::Imported);
        QVERIFY(!wizard.state().source.sha256.isEmpty());

        wizard.next();
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY(wizard.state().summary->ok());
        wizard.next();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Verify));
        QVERIFY(wizard.currentPage()->findChild<QLabel*>(u"verifyStatus"_s)->text().contains(u"measured"_s));
        auto* viewer = wizard.currentPage()->findChild<hc::ui::CircularReportViewer*>();
        const QString before = m_dir.filePath(u"before.csv"_s), after = m_dir.filePath(u"after.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(before, hc::uitest::trace(20, -9, 6)).has_value());
        QVERIFY(hc::storage::writeTraceFile(after, hc::uitest::trace(2, 1, 1)).has_value());
        QVERIFY(viewer->importTrace(before).has_value());
        QVERIFY(viewer->importTrace(after).has_value());
        QCOMPARE(wizard.state().measuredTests.size(), 2);

        wizard.next();
        wizard.currentPage()->findChild<QLineEdit*>(u"paramsPath"_s)->setText(m_dir.filePath(u"imported.json"_s));
        wizard.currentPage()->findChild<QLineEdit*>(u"pdfPath"_s)->setText(m_dir.filePath(u"imported.pdf"_s));
        wizard.button(QWizard::FinishButton)->click();
        QTRY_COMPARE(wizard.result(), int(QDialog::Accepted));
        auto pair = hc::storage::CircularTestRepository(db).pairForCalibration(wizard.state().savedCalibrationId);
        QVERIFY(pair.has_value());
        QVERIFY(pair->after.has_value());
        QCOMPARE(pair->after->label, u"after.csv"_s);
        QVERIFY(pair->after->figures.G_um > 1.5);
        auto stored = hc::storage::SessionRepository(db).get(wizard.state().savedSessionId);
        QVERIFY(stored.has_value());
        QCOMPARE(stored->barLengthMm, 150.0);
        QCOMPARE(stored->planning.plan, u"imported"_s);
        QCOMPARE(stored->planning.points, 32);
    }

    void assembledSessionFileIsAnImportedPlan()
    {
        // A session file `hybridcal assemble` wrote is stored as measured on the machine (source
        // kind Machine), but it came from a file: its plan is "imported", not the plan page's.
        QFile reference(QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"));
        QVERIFY(reference.open(QIODevice::ReadOnly));
        QByteArray bytes = reference.readAll();
        const QByteArray notes = "# source: assembled from recordings\n# machine_log: m.csv\n# ballbar_log: b.csv\n"
                                 "# recordings_sha256: 9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08\n";
        bytes.insert(bytes.indexOf('\n') + 1, notes);
        const QString file = m_dir.filePath(u"assembled.csv"_s);
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly) && out.write(bytes) == bytes.size());
        out.close();
        auto db = openDb(m_dir.filePath(u"assembled.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        wizard.next();
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 60000);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Acquire));
        auto* page = wizard.currentPage();
        page->findChild<QRadioButton*>()->setChecked(true);
        page->findChild<QLineEdit*>(u"sessionPath"_s)->setText(file);
        QTest::mouseClick(page->findChild<QPushButton*>(u"acquire"_s), Qt::LeftButton);
        QTRY_VERIFY2(page->isComplete(), qPrintable(page->findChild<QLabel*>(u"acquireMessage"_s)->text()));
        QCOMPARE(wizard.state().source.kind, hc::storage::SessionSource::Kind::Machine);
        QVERIFY(wizard.state().sessionFromFile);
        const auto record = wizard.state().sessionRecord();
        QCOMPARE(record.planning.plan, u"imported"_s);
        QCOMPARE(record.planning.points, 32);
        QCOMPARE(record.source.fileName, u"m.csv + b.csv"_s);
    }

    void planPageShowsThePredictionAndFollowsThePlan()
    {
        // machine-io §2: the plan page predicts G after calibration and updates it as the plan
        // changes; choosing "Optimal" replaces the paper plan's poses and figures at once.
        auto db = openDb(m_dir.filePath(u"plan.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        QVERIFY(QTest::qWaitForWindowExposed(&wizard));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Plan));
        QWizardPage* page = wizard.currentPage();
        auto* prediction = page->findChild<QLabel*>(u"prediction"_s);
        auto* indices = page->findChild<QLabel*>(u"indices"_s);
        QVERIFY(prediction && indices);
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), 60000);
        QTRY_VERIFY2_WITH_TIMEOUT(prediction->text().contains(u"95 %"_s), qPrintable(prediction->text()), 60000);
        const QString paperPrediction = prediction->text();
        const QString paperIndices = indices->text();

        page->findChild<QRadioButton*>(u"optimalPlan"_s)->setChecked(true);
        // At once: nothing of the paper plan stays on the page while the optimal one is computed.
        QVERIFY(!wizard.state().plan.has_value());
        QVERIFY(indices->text() != paperIndices);
        QVERIFY(!prediction->text().contains(u"95 %"_s));
        auto* plot = page->findChild<QCustomPlot*>();
        QVERIFY(plot);
        QCOMPARE(plot->graphCount(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), 60000);
        QCOMPARE(wizard.state().planOptions.kind, hc::solver::PlanKind::Optimal);
        QVERIFY(plot->graphCount() > 0);
        QTRY_VERIFY2_WITH_TIMEOUT(prediction->text().contains(u"95 %"_s), qPrintable(prediction->text()), 60000);
        QVERIFY(prediction->text() != paperPrediction);

        // A new pose count replans (after a pause in typing) and predicts again.
        const QString optimalPrediction = prediction->text();
        page->findChild<QRadioButton*>(u"paperPlan"_s)->setChecked(true);
        page->findChild<QSpinBox*>(u"points"_s)->setValue(120);
        QTRY_VERIFY_WITH_TIMEOUT(wizard.state().plan.has_value() && wizard.state().plan->poses.size() == 120, 60000);
        QTRY_VERIFY2_WITH_TIMEOUT(prediction->text().contains(u"95 %"_s), qPrintable(prediction->text()), 60000);
        QVERIFY(prediction->text() != paperPrediction && prediction->text() != optimalPrediction);

        // The task plan, with the D-optimal plan's prediction beside it (and the other way round).
        auto* comparison = page->findChild<QLabel*>(u"comparison"_s);
        QVERIFY(comparison);
        QVERIFY(comparison->text().isEmpty()); // the paper plan is compared with nothing
        page->findChild<QSpinBox*>(u"points"_s)->setValue(32);
        page->findChild<QRadioButton*>(u"taskPlan"_s)->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), 120000);
        QCOMPARE(wizard.state().planOptions.kind, hc::solver::PlanKind::Task);
        QVERIFY(wizard.state().plan->task.has_value());
        QCOMPARE(int(wizard.state().plan->poses.size()), 32);
        QTRY_VERIFY2_WITH_TIMEOUT(prediction->text().contains(u"95 %"_s), qPrintable(prediction->text()), 60000);
        QTRY_VERIFY2_WITH_TIMEOUT(comparison->text().contains(u"D-optimal"_s) && comparison->text().contains(u"95 %"_s),
                                  qPrintable(comparison->text()), 120000);
        const QRegularExpression within(u"within ([0-9.]+) µm"_s);
        const auto taskP95 = within.match(prediction->text()), optimalP95 = within.match(comparison->text());
        QVERIFY(taskP95.hasMatch() && optimalP95.hasMatch());
        QVERIFY2(taskP95.captured(1).toDouble() < optimalP95.captured(1).toDouble(), qPrintable(prediction->text() + comparison->text()));
        page->findChild<QRadioButton*>(u"optimalPlan"_s)->setChecked(true);
        QVERIFY(comparison->text().contains(u"Computing the task plan"_s));
        QTRY_VERIFY2_WITH_TIMEOUT(comparison->text().contains(u"task plan"_s) && comparison->text().contains(u"95 %"_s),
                                  qPrintable(comparison->text()), 120000);
    }

    void changingSetupDiscardsResults()
    {
        auto db = openDb(m_dir.filePath(u"reset.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toSolved(wizard);
        wizard.state().savedSessionId = 7; // as if stored already
        wizard.state().savedCalibrationId = 8;
        backTo(wizard, CalibrationWizard::Setup);

        // Back and Next without a change keeps everything.
        wizard.next();
        QVERIFY(wizard.state().summary.has_value());
        QVERIFY(wizard.state().session.has_value());
        backTo(wizard, CalibrationWizard::Setup);

        wizard.currentPage()->findChild<QDoubleSpinBox*>(u"centreZ"_s)->setValue(1490);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Plan));
        const auto& s = wizard.state();
        QVERIFY(!s.summary.has_value());
        QVERIFY(!s.session.has_value());
        QVERIFY(!s.verification.has_value());
        QCOMPARE(s.savedSessionId, qint64(0));
        QCOMPARE(s.savedCalibrationId, qint64(0));
        QCOMPARE(s.centre.z(), 1490.0);
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 60000);
        QCOMPARE(s.plan->poses.size(), std::size_t(32));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Acquire));
        QVERIFY(!wizard.currentPage()->isComplete());
        QCOMPARE(wizard.currentPage()->findChild<QTableView*>()->model()->rowCount(), 0);
    }

    void secondCalibrationIsStored()
    {
        auto db = openDb(m_dir.filePath(u"second.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toSolved(wizard);
        solvedToSave(wizard);
        auto* page = wizard.currentPage();
        setSavePaths(page, u"second"_s);
        QTRY_VERIFY(page->validatePage()); // the store runs in the background
        const qint64 first = wizard.state().savedCalibrationId;
        QVERIFY(first > 0);

        // Acquire another session and solve it: it is a new calibration and must be stored too.
        backTo(wizard, CalibrationWizard::Acquire);
        QTest::mouseClick(wizard.currentPage()->findChild<QPushButton*>(u"acquire"_s), Qt::LeftButton);
        QTRY_VERIFY(wizard.currentPage()->isComplete());
        QCOMPARE(wizard.state().savedCalibrationId, qint64(0));
        wizard.next();
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        solvedToSave(wizard);
        setSavePaths(page, u"second"_s);
        QTRY_VERIFY2(wizard.currentPage()->validatePage(), qPrintable(wizard.currentPage()->findChild<QLabel*>(u"saveStatus"_s)->text()));
        QVERIFY(wizard.state().savedCalibrationId > first);
        auto sessions = hc::storage::SessionRepository(db).list();
        QVERIFY(sessions.has_value());
        QCOMPARE(sessions->size(), 2);
    }

    /// The save is all or nothing: a PDF that cannot be written (a full disk, a read-only folder)
    /// leaves no parameter file, no folder made for it, no temporary and no record; once the
    /// target is writable the same press saves everything. The default paths lie in a folder
    /// the save creates, and every path has a Browse button.
    void saveIsAllOrNothing()
    {
        auto db = openDb(m_dir.filePath(u"allornothing.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toSolved(wizard);
        solvedToSave(wizard);
        auto* page = wizard.currentPage();
        auto* params = page->findChild<QLineEdit*>(u"paramsPath"_s);
        auto* pdf = page->findChild<QLineEdit*>(u"pdfPath"_s);
        auto* status = page->findChild<QLabel*>(u"saveStatus"_s);
        QVERIFY(page->findChild<QPushButton*>(u"browseParams"_s) && page->findChild<QPushButton*>(u"browsePdf"_s));
        QCOMPARE(QFileInfo(params->text()).dir().dirName(), u"HybridCal"_s);
        QCOMPARE(QFileInfo(pdf->text()).absolutePath(), QFileInfo(params->text()).absolutePath());

        const QString mount = m_dir.filePath(u"savedisk"_s);
        QVERIFY(QDir().mkpath(mount));
        hc::test::SmallDisk disk(mount, 64);
        if (!disk.mounted())
            QSKIP(qPrintable(disk.whyNot()));
        QVERIFY(disk.fill(u"filler"_s));
        const QString folder = m_dir.filePath(u"made-on-save"_s);
        const auto nothingSaved = [&](const char* what) {
            QVERIFY2(!page->validatePage(), what);
            QVERIFY2(status->text().contains(u"Nothing was saved"_s), qPrintable(status->text()));
            QVERIFY2(!QFileInfo::exists(folder), "the folder made for the parameter file is gone again");
            QCOMPARE(QDir(mount).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), QStringList{u"filler"_s});
            QCOMPARE(wizard.state().savedCalibrationId, qint64(0));
            auto sessions = hc::storage::SessionRepository(db).list();
            QVERIFY(sessions.has_value() && sessions->isEmpty());
            auto tests = hc::storage::CircularTestRepository(db).list();
            QVERIFY(tests.has_value() && tests->isEmpty());
        };
        params->setText(folder + u"/deeper/model.json"_s);
        pdf->setText(mount + u"/report.pdf"_s);
        nothingSaved("full disk");
        QVERIFY(disk.makeReadOnly());
        nothingSaved("read-only folder");

        // A writable place: the same press saves the files and the records together.
        pdf->setText(folder + u"/report.pdf"_s);
        QTRY_VERIFY2_WITH_TIMEOUT(page->validatePage(), qPrintable(status->text()), 60000);
        QVERIFY(wizard.state().savedCalibrationId > 0);
        QVERIFY(hc::storage::readParameterFile(folder + u"/deeper/model.json"_s).has_value());
        QFile report(folder + u"/report.pdf"_s);
        QVERIFY(report.open(QIODevice::ReadOnly) && report.read(5) == "%PDF-");
        QCOMPARE(QDir(folder).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), (QStringList{u"deeper"_s, u"report.pdf"_s}));
        auto sessions = hc::storage::SessionRepository(db).list();
        QVERIFY(sessions.has_value());
        QCOMPARE(sessions->size(), 1);
    }

    void saveWithoutDatabaseSaysSo()
    {
        auto db = openDb(m_dir.filePath(u"nodb.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, nullptr);
        wizard.show();
        toSolved(wizard);
        // What the operator entered on the set-up page goes into the summary (and the PDF).
        wizard.state().operatorName = u"C. Save"_s;
        wizard.state().temperatureC = 19.5;
        solvedToSave(wizard);
        auto* page = wizard.currentPage();
        {
            // The summary once: the stages' ranks are not repeated by the solver's own summary.
            const QString toSave = page->findChild<QLabel*>(u"saveStatus"_s)->text();
            QCOMPARE(toSave.count(u"rank"_s), 2);
            QVERIFY2(toSave.contains(u"C. Save"_s) && toSave.contains(u"19.5 °C"_s), qPrintable(toSave));
        }
        setSavePaths(page, u"nodb"_s);
        QVERIFY(page->validatePage());
        const QString status = page->findChild<QLabel*>(u"saveStatus"_s)->text();
        QVERIFY2(status.contains(u"database"_s), qPrintable(status));
    }

    void implausibleFitOffersTheRefit()
    {
        auto db = openDb(m_dir.filePath(u"misread.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toIdentify(wizard);
        // θ5 of pose 27 misread by 2°.
        wizard.state().session->measurements[26].encodersDeg[4] += 2.0;
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        const auto& summary = *wizard.state().summary;
        QVERIFY(summary.status == hc::solver::CalibrationStatus::Implausible);
        QCOMPARE(summary.suspectRows, std::vector<int>{27});
        auto* status = wizard.currentPage()->findChild<QLabel*>(u"solveStatus"_s);
        QVERIFY2(status->text().contains(u"Not a result: pose 27 is inconsistent with the others"_s), qPrintable(status->text()));

        // The review page says the same, offers the refit, and goes no further with this fit.
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Review));
        auto* problem = wizard.currentPage()->findChild<QLabel*>(u"fitProblem"_s);
        QVERIFY(problem && problem->isVisible());
        QVERIFY2(problem->text().contains(QString::fromStdString(summary.message)), qPrintable(problem->text()));
        QVERIFY(!wizard.currentPage()->isComplete());
        auto* refit = wizard.currentPage()->findChild<QPushButton*>(u"refitWithoutSuspects"_s);
        QVERIFY(refit && refit->isVisible());
        QCOMPARE(refit->text(), u"Refit without pose 27"_s);
        QVERIFY(wizard.state().identification.excludedRows.empty()); // nothing left out until asked
        QTest::mouseClick(refit, Qt::LeftButton);

        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        status = wizard.currentPage()->findChild<QLabel*>(u"solveStatus"_s);
        QVERIFY2(status->text().contains(u"left out: 27"_s), qPrintable(status->text()));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY2(wizard.state().summary->ok(), wizard.state().summary->message.c_str());
        QCOMPARE(wizard.state().summary->excludedRows, std::vector<int>{27});
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Review));
        QVERIFY(wizard.currentPage()->isComplete());
        QVERIFY(!wizard.currentPage()->findChild<QLabel*>(u"fitProblem"_s)->isVisible());
        const QString identifiability = wizard.currentPage()->findChild<QTextBrowser*>(u"identifiability"_s)->toPlainText();
        QVERIFY2(identifiability.contains(u"Left out of the fit at your request: poses 27"_s), qPrintable(identifiability));
        // Stored, the row is marked excluded with why.
        const auto record = wizard.state().sessionRecord();
        QVERIFY(record.rows[26].excluded && !record.rows[25].excluded);
        QVERIFY(!record.rows[26].excludedReason.isEmpty());
    }

    void identifyRestartsAfterBack()
    {
        auto db = openDb(m_dir.filePath(u"restart.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toIdentify(wizard);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        // Back cancels the running solve; Next again must start a new one, not wait on the old.
        wizard.back();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Identify));
        auto* status = wizard.currentPage()->findChild<QLabel*>(u"solveStatus"_s);
        QVERIFY2(status->text().contains(u"Solving"_s), qPrintable(status->text()));
        QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 120000);
        QVERIFY(wizard.state().summary.has_value() && wizard.state().summary->ok());
        QVERIFY2(!status->text().contains(u"Cancelled"_s), qPrintable(status->text()));
    }

    void verifyStartsOneJob()
    {
        auto db = openDb(m_dir.filePath(u"verify.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        wizard.show();
        toSolved(wizard);
        wizard.next();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Verify));
        wizard.back();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Verify));
        QCOMPARE(wizard.currentPage()->findChildren<hc::core::JobBase*>(u"verificationJob"_s).size(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(wizard.state().verification.has_value(), 120000);
        QTRY_VERIFY(wizard.currentPage()->isComplete());
    }

    void closeAsksBeforeDiscardingUnsaved()
    {
        auto db = openDb(m_dir.filePath(u"close.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        CalibrationWizard wizard(*profiles, &db);
        QStringList asked;
        bool answer = false;
        wizard.setConfirmation([&](const QString& question) {
            asked << question;
            return answer;
        });
        wizard.show();
        toSolved(wizard);
        wizard.reject();
        QCOMPARE(asked.size(), 1);
        QVERIFY(wizard.isVisible());
        answer = true;
        wizard.reject();
        QCOMPARE(asked.size(), 2);
        QVERIFY(!wizard.isVisible());
        QCOMPARE(wizard.result(), int(QDialog::Rejected));
    }

    void closeDuringSolveDoesNotBlock()
    {
        auto db = openDb(m_dir.filePath(u"closesolve.sqlite"_s));
        auto profiles = hc::storage::ProfileRepository(db).list();
        auto* wizard = new CalibrationWizard(*profiles, &db);
        int asked = 0;
        wizard->setConfirmation([&](const QString&) { return ++asked, true; });
        wizard->show();
        toIdentify(*wizard);
        wizard->next();
        QPointer<hc::core::JobBase> job = wizard->currentPage()->findChild<hc::core::JobBase*>(u"calibrationJob"_s);
        QVERIFY(job && job->isRunning());
        QElapsedTimer clock;
        clock.start();
        wizard->reject();
        QCOMPARE(asked, 0); // nothing to lose yet
        QVERIFY(!wizard->isVisible());
        delete wizard;
        // The job went with the wizard without waiting for its worker, which ends on its own.
        QVERIFY2(clock.elapsed() < 100, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(job.isNull());
    }

    void explainsCombination()
    {
        const QString text = hc::ui::explainCombination({{"dcx", 0.66}, {"dx2", -0.52}});
        QVERIFY(text.contains(u"dcx"_s));
        QVERIFY(text.contains(u"− 0.52 dx2"_s));
        QVERIFY(text.contains(u"minimum-norm"_s));
    }
};

QTEST_MAIN(TestWizard)
#include "tst_wizard.moc"
