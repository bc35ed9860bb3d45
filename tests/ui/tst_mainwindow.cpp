#include "UiTestSupport.h"
#include "../storage/StorageTestSupport.h"

#include "storage/TraceFile.h"
#include "ui/CircularReportViewer.h"
#include "ui/MainWindow.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/records/CircularTestsPage.h"
#include "ui/records/ProfilesPage.h"
#include "ui/records/SessionsPage.h"

#include <QAbstractItemModelTester>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QApplication>
#include <QTimer>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using hc::ui::MainWindow;
using hc::ui::ProfileEditor;
namespace ProfileField = hc::ui::ProfileField;

namespace {

/// Import through the window's ImportJob and wait: true when stored. A refusal's message box is
/// dismissed so the test does not block on it.
bool importAndWait(hc::ui::MainWindow& w, hc::core::ImportJobParams::Kind kind, const QString& path, qint64 profile)
{
    QSignalSpy done(&w, &hc::ui::MainWindow::importFinished);
    QSignalSpy failed(&w, &hc::ui::MainWindow::importFailed);
    QTimer dismiss;
    QObject::connect(&dismiss, &QTimer::timeout, &w, [] {
        if (QWidget* box = QApplication::activeModalWidget())
            box->close();
    });
    dismiss.start(20);
    w.startImport(kind, path, profile);
    if (!QTest::qWaitFor([&] { return done.size() + failed.size() > 0; }, 30000))
        return false;
    return done.size() == 1;
}

} // namespace

class TestMainWindow final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    int rowOf(MainWindow& w, const QString& name)
    {
        for (int r = 0; r < w.profilesModel()->rowCount(); ++r)
            if (w.profilesModel()->record(r).name == name)
                return r;
        return -1;
    }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_s));
    }

    void firstStartHasPrototypeAndModelsPassTester()
    {
        MainWindow w(m_dir.filePath(u"first.sqlite"_s));
        QVERIFY(w.database());
        QCOMPARE(w.profilesModel()->rowCount(), 1);
        QVERIFY(w.profilesModel()->record(0).name.contains(u"rototype"_s));
        QAbstractItemModelTester t1(w.profilesModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester t2(w.sessionsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester t3(w.calibrationsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester t4(w.circularTestsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester t5(w.browser(MainWindow::Page::Profiles)->proxy(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        w.reload();
        // Every number carries its unit.
        QCOMPARE(w.profilesModel()->data(w.profilesModel()->index(0, 1)).toString(), u"600.0 mm"_s);
        // The editor shows the selected profile.
        QCOMPARE(w.profileEditor()->nameEdit()->text(), w.profilesModel()->record(0).name);
    }

    void emptyPagesSayWhatToDoFirst()
    {
        MainWindow w(m_dir.filePath(u"empty.sqlite"_s));
        w.setConfirmation([](const QString&) { return true; });
        w.reload();
        // First start: the default profile, nothing else. The other pages say what to do
        // instead of an empty table; the profiles page shows the first steps.
        for (const auto page : {MainWindow::Page::Sessions, MainWindow::Page::Calibrations, MainWindow::Page::CircularTests}) {
            const auto* browser = w.browser(page);
            QVERIFY(!browser->emptyLabel()->isHidden());
            QVERIFY(browser->table()->isHidden());
            QVERIFY2(browser->emptyLabel()->text().contains(u"→"_s), qPrintable(browser->emptyLabel()->text())); // names a menu action
        }
        QVERIFY(w.browser(MainWindow::Page::Profiles)->emptyLabel()->isHidden());
        QVERIFY(!w.browser(MainWindow::Page::Profiles)->table()->isHidden());
        auto* hint = w.profilesPage()->findChild<QLabel*>(u"firstStartHint"_s);
        QVERIFY(hint && !hint->isHidden());
        // A stored session: its page shows the table, the first-start hint goes.
        const qint64 profile = w.profilesModel()->record(0).id;
        QVERIFY(importAndWait(w, hc::core::ImportJobParams::Kind::Session, QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"),
                              profile));
        w.reload();
        QVERIFY(w.browser(MainWindow::Page::Sessions)->emptyLabel()->isHidden());
        QVERIFY(!w.browser(MainWindow::Page::Sessions)->table()->isHidden());
        QVERIFY(hint->isHidden());
        // No profile at all: the profiles page says how to make one.
        QVERIFY(w.deleteProfile(profile).has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 0);
        QVERIFY(!w.browser(MainWindow::Page::Profiles)->emptyLabel()->isHidden());
        QVERIFY(w.browser(MainWindow::Page::Profiles)->emptyLabel()->text().contains(u"No machine profile yet"_s));
        QVERIFY(!w.browser(MainWindow::Page::Sessions)->emptyLabel()->isHidden());
    }

    void createProfileWithKeyboard()
    {
        MainWindow w(m_dir.filePath(u"create.sqlite"_s));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        ProfileEditor* editor = w.profileEditor();
        QTest::mouseClick(editor->newButton(), Qt::LeftButton);
        QLineEdit* name = editor->nameEdit();
        name->selectAll();
        QTest::keyClicks(name, u"Cell 3 hexapod"_s);
        QDoubleSpinBox* stroke = editor->field(QString::fromLatin1(ProfileField::Stroke));
        stroke->selectAll();
        QTest::keyClicks(stroke, u"0"_s);
        QVERIFY(!editor->message(QString::fromLatin1(ProfileField::Stroke)).isEmpty());
        QVERIFY(!editor->saveButton()->isEnabled());
        stroke->selectAll();
        QTest::keyClicks(stroke, u"650"_s);
        QVERIFY(editor->message(QString::fromLatin1(ProfileField::Stroke)).isEmpty());
        QVERIFY(editor->saveButton()->isEnabled());
        QTest::mouseClick(editor->saveButton(), Qt::LeftButton);
        QCOMPARE(w.profilesModel()->rowCount(), 2);
        const int row = rowOf(w, u"Cell 3 hexapod"_s);
        QVERIFY(row >= 0);
        QCOMPARE(w.profilesModel()->record(row).geometry.stroke, 650.0);
    }

    void validationMessagesNextToFields()
    {
        ProfileEditor editor;
        editor.setProfile([] { hc::storage::MachineProfile p; p.name = u"x"_s; return p; }());
        QVERIFY(editor.isValid());
        editor.field(QString::fromLatin1(ProfileField::Ra))->setValue(-5);
        QVERIFY(editor.message(QString::fromLatin1(ProfileField::Ra)).contains(u"positive"_s));
        editor.field(QString::fromLatin1(ProfileField::Ra))->setValue(600);
        editor.field(QString::fromLatin1(ProfileField::D0))->setValue(900);
        QVERIFY(editor.message(QString::fromLatin1(ProfileField::D0)).contains(u"not reachable"_s));
        QVERIFY(!editor.isValid());
        editor.nameEdit()->clear();
        QVERIFY(!editor.message(QString::fromLatin1(ProfileField::Name)).isEmpty());
        QVERIFY(!editor.saveButton()->isEnabled());
    }

    void programFieldsOfTheProfile()
    {
        // Axis letters, capture code, dwell and feed (machine-io §1-§2): shown, validated next to
        // their fields, and part of the edited profile.
        ProfileEditor editor;
        hc::storage::MachineProfile p;
        p.name = u"x"_s;
        p.program.axisLetters = u"XYZCB"_s;
        p.program.captureCode = u"M123"_s;
        p.program.dwellSeconds = 3.5;
        editor.setProfile(p);
        QVERIFY(editor.isValid());
        QCOMPARE(editor.axisLettersEdit()->text(), u"XYZCB"_s);
        QCOMPARE(editor.captureCodeEdit()->text(), u"M123"_s);
        QCOMPARE(editor.field(QString::fromLatin1(ProfileField::Dwell))->value(), 3.5);
        QCOMPARE(editor.field(QString::fromLatin1(ProfileField::Feed))->value(), 1000.0);
        editor.axisLettersEdit()->setText(u"UVWAA"_s);
        QVERIFY(editor.message(QString::fromLatin1(ProfileField::AxisLetters)).contains(u"different"_s));
        QVERIFY(!editor.isValid());
        editor.axisLettersEdit()->setText(u"uvwab"_s); // taken as capitals
        QVERIFY(editor.message(QString::fromLatin1(ProfileField::AxisLetters)).isEmpty());
        editor.captureCodeEdit()->setText(u"M30"_s);
        QVERIFY(editor.message(QString::fromLatin1(ProfileField::CaptureCode)).contains(u"M code"_s));
        QVERIFY(!editor.saveButton()->isEnabled());
        editor.captureCodeEdit()->setText(u"M101"_s);
        editor.field(QString::fromLatin1(ProfileField::Feed))->setValue(0);
        QVERIFY(!editor.message(QString::fromLatin1(ProfileField::Feed)).isEmpty());
        editor.field(QString::fromLatin1(ProfileField::Feed))->setValue(1500);
        QVERIFY(editor.isValid());
        const auto edited = editor.profile();
        QCOMPARE(edited.program.axisLetters, u"UVWAB"_s);
        QCOMPARE(edited.program.captureCode, u"M101"_s);
        QCOMPARE(edited.program.feedMmPerMin, 1500.0);
        QCOMPARE(edited.program.dwellSeconds, 3.5);
    }

    void duplicateDeleteAndFilter()
    {
        MainWindow w(m_dir.filePath(u"dup.sqlite"_s));
        bool answer = false;
        int asked = 0;
        w.setConfirmation([&](const QString&) {
            ++asked;
            return answer;
        });
        const qint64 original = w.profilesModel()->record(0).id;
        auto copy = w.duplicateProfile(original);
        QVERIFY2(copy.has_value(), qPrintable(hc::uitest::errorOf(copy)));
        QCOMPARE(w.profilesModel()->rowCount(), 2);
        auto copy2 = w.duplicateProfile(original);
        QVERIFY(copy2.has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 3);

        // Filter and sort through the proxy.
        auto* browser = w.browser(MainWindow::Page::Profiles);
        QTest::keyClicks(browser->filterEdit(), u"copy 2"_s);
        QCOMPARE(browser->proxy()->rowCount(), 1);
        browser->filterEdit()->clear();
        QCOMPARE(browser->proxy()->rowCount(), 3);
        browser->table()->sortByColumn(0, Qt::DescendingOrder);
        QVERIFY(browser->proxy()->index(0, 0).data().toString() >= browser->proxy()->index(2, 0).data().toString());

        // Delete through the editor's button: refused when the user says no.
        browser->selectSourceRow(rowOf(w, w.profilesModel()->record(0).name));
        for (int r = 0; r < w.profilesModel()->rowCount(); ++r)
            if (w.profilesModel()->record(r).id == *copy)
                browser->selectSourceRow(r);
        QCOMPARE(w.profileEditor()->profile().id, *copy);
        QTest::mouseClick(w.profileEditor()->deleteButton(), Qt::LeftButton);
        QCOMPARE(asked, 1);
        QCOMPARE(w.profilesModel()->rowCount(), 3);
        answer = true;
        QTest::mouseClick(w.profileEditor()->deleteButton(), Qt::LeftButton);
        QCOMPARE(asked, 2);
        QCOMPARE(w.profilesModel()->rowCount(), 2);
    }

    void deleteRefusedWhileSessionsExist()
    {
        MainWindow w(m_dir.filePath(u"cascade.sqlite"_s));
        QStringList questions;
        bool answer = false;
        w.setConfirmation([&](const QString& q) {
            questions << q;
            return answer;
        });
        const qint64 profile = w.profilesModel()->record(0).id;
        QVERIFY(importAndWait(w, hc::core::ImportJobParams::Kind::Session, QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"),
                              profile));
        QCOMPARE(w.sessionsModel()->rowCount(), 1);
        QCOMPARE(w.sessionsModel()->record(0).measurements, 32);
        // A refused import changes nothing.
        QVERIFY(!importAndWait(w, hc::core::ImportJobParams::Kind::Session, m_dir.filePath(u"missing.csv"_s), profile));
        QCOMPARE(w.sessionsModel()->rowCount(), 1);

        const auto kept = w.deleteProfile(profile);
        QVERIFY(!kept.has_value());
        QCOMPARE(questions.size(), 1); // "delete with its sessions?" — answered no
        // One question, in plain words, naming what goes with the profile.
        QVERIFY2(questions.first().contains(u"1 session,"_s) && questions.first().contains(u"0 calibrations"_s)
                     && questions.first().contains(u"This cannot be undone"_s),
                 qPrintable(questions.first()));
        QCOMPARE(w.profilesModel()->rowCount(), 1);
        QCOMPARE(w.sessionsModel()->rowCount(), 1);
        answer = true;
        QVERIFY(w.deleteProfile(profile).has_value());
        QCOMPARE(questions.size(), 2); // asked once, not twice
        QCOMPARE(w.profilesModel()->rowCount(), 0);
        QCOMPARE(w.sessionsModel()->rowCount(), 0);
    }

    void recordCountsComeFromTheModels()
    {
        MainWindow w(m_dir.filePath(u"counts.sqlite"_s));
        w.setConfirmation([](const QString&) { return true; });
        auto* browser = w.browser(MainWindow::Page::Profiles);
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 1"_s);
        QVERIFY(w.duplicateProfile(w.profilesModel()->record(0).id).has_value());
        QVERIFY(w.duplicateProfile(w.profilesModel()->record(0).id).has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 3);
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 3"_s);
        // Filtered: the rows the proxy lets through, of all the model holds.
        QTest::keyClicks(browser->filterEdit(), u"copy"_s);
        QCOMPARE(browser->proxy()->rowCount(), 2);
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 2 of 3"_s);
        QTest::keyClicks(browser->filterEdit(), u" 2"_s);
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 1 of 3"_s);
        browser->filterEdit()->clear();
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 3"_s);
        // Every page counts its own records.
        QCOMPARE(w.browser(MainWindow::Page::Sessions)->countLabel()->text(), u"Sessions: 0"_s);
        QCOMPARE(w.browser(MainWindow::Page::Calibrations)->countLabel()->text(), u"Calibrations: 0"_s);
        QCOMPARE(w.browser(MainWindow::Page::CircularTests)->countLabel()->text(), u"Circular tests: 0"_s);
        const QString trace = m_dir.filePath(u"counts-trace.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(trace, hc::uitest::trace(5, 3, 2)).has_value());
        QVERIFY(importAndWait(w, hc::core::ImportJobParams::Kind::Trace, trace, w.profilesModel()->record(0).id));
        QCOMPARE(w.browser(MainWindow::Page::CircularTests)->countLabel()->text(), u"Circular tests: 1"_s);
        // A cascade from the profiles page empties the other pages, and their counts follow.
        QVERIFY(w.deleteProfile(w.circularTestsModel()->record(0).profileId).has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 2);
        QCOMPARE(w.circularTestsModel()->rowCount(), 0);
        QCOMPARE(w.browser(MainWindow::Page::CircularTests)->countLabel()->text(), u"Circular tests: 0"_s);
        QCOMPARE(browser->countLabel()->text(), u"Machine profiles: 2"_s);
    }

    void sessionDetailShowsTheSelectedSession()
    {
        MainWindow w(m_dir.filePath(u"session-detail.sqlite"_s));
        QAbstractItemModelTester tester(w.sessionsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester proxyTester(w.browser(MainWindow::Page::Sessions)->proxy(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QVERIFY(importAndWait(w, hc::core::ImportJobParams::Kind::Session, QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"),
                              w.profilesModel()->record(0).id));
        QTextBrowser* detail = w.sessionsPage()->detail();
        w.browser(MainWindow::Page::Sessions)->selectSourceRow(0);
        const QString text = detail->toPlainText();
        QVERIFY2(text.contains(u"Session %1"_s.arg(w.sessionsModel()->record(0).id)), qPrintable(text));
        QVERIFY2(text.contains(u"32 poses"_s), qPrintable(text));
        QCOMPARE(w.browser(MainWindow::Page::Sessions)->countLabel()->text(), u"Sessions: 1"_s);
        // No selection, no detail.
        QTest::keyClicks(w.browser(MainWindow::Page::Sessions)->filterEdit(), u"no such session"_s);
        QCOMPARE(w.browser(MainWindow::Page::Sessions)->countLabel()->text(), u"Sessions: 0 of 1"_s);
        QVERIFY(detail->toPlainText().isEmpty());
    }

    void calibrationDetailNamesStageSizes()
    {
        hc::ui::CalibrationsPage page;
        QAbstractItemModelTester tester(page.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        hc::storage::CalibrationRecord c;
        c.id = 7;
        c.sessionId = 3;
        c.created = QDateTime::currentDateTimeUtc();
        c.softwareVersion = u"9.9"_s;
        c.stage1Rank = 24;
        c.stage2Rank = 21;
        c.stage1ResidualRmsUm = 1.5;
        c.stage2ResidualRmsUm = 0.75;
        c.estimate.serial[0] = 12.34;
        c.sigma.serial[0] = 0.56;
        page.model()->setRecords({c});
        QCOMPARE(page.browser()->countLabel()->text(), u"Calibrations: 1"_s);
        QCOMPARE(page.model()->data(page.model()->index(0, 5)).toString(), u"24 / 21"_s); // after Id, Machine, Session, Created, State
        page.browser()->selectSourceRow(0);
        const QString text = page.detail()->toPlainText();
        // Stage 1: 23 serial + 3 centre parameters; stage 2: the 21 leg parameters.
        QVERIFY2(text.contains(u"Stage 1 rank 24 of 26"_s), qPrintable(text));
        QVERIFY2(text.contains(u"stage 2 rank 21 of 21"_s), qPrintable(text));
        QVERIFY2(text.contains(u"12.34"_s) && text.contains(u"0.56"_s), qPrintable(text));
        QVERIFY(hc::ui::CalibrationsPage::summary(c).contains(u"stage 1 rank 24 of 26"_s));
        page.model()->setRecords({});
        QVERIFY(page.detail()->toPlainText().isEmpty());
        QCOMPARE(page.browser()->countLabel()->text(), u"Calibrations: 0"_s);
    }

    void bothBackends_data() { hc::test::addBackendRows(); }
    void bothBackends()
    {
        // The same workstation on an SQLite file and on a PostgreSQL server (HYBRIDCAL_TEST_PG).
        HC_SCRATCH_DATABASE(scratch);
        MainWindow w(m_dir.filePath(u"start.sqlite"_s));
        const auto opened = w.openDatabase(scratch.location());
        QVERIFY2(opened.has_value(), qPrintable(hc::uitest::errorOf(opened)));
        QCOMPARE(w.profilesModel()->rowCount(), 1);
        auto p = w.profilesModel()->record(0);
        p.id = 0;
        p.name = u"Second machine"_s;
        QVERIFY(w.saveProfile(p).has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 2);
    }

    void badDatabaseKeepsCurrent()
    {
        MainWindow w(m_dir.filePath(u"keep.sqlite"_s));
        QSignalSpy changed(&w, &MainWindow::databaseChanged);
        const QString junk = m_dir.filePath(u"junk.sqlite"_s);
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a database at all, just some text that is long enough to be a header......");
        f.close();
        const auto opened = w.openDatabase(junk);
        QVERIFY(!opened.has_value());
        QVERIFY(!opened.error().isEmpty());
        QCOMPARE(changed.count(), 0);
        QVERIFY(w.database());
        QVERIFY(w.database()->location().endsWith(u"keep.sqlite"_s));
        QCOMPARE(w.profilesModel()->rowCount(), 1);
        QVERIFY(w.openDatabase(m_dir.filePath(u"other.sqlite"_s)).has_value());
        QCOMPARE(changed.count(), 1);
    }

    void importTraceAndOpenReport()
    {
        MainWindow w(m_dir.filePath(u"trace.sqlite"_s));
        QAbstractItemModelTester tester(w.circularTestsModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QAbstractItemModelTester proxyTester(w.browser(MainWindow::Page::CircularTests)->proxy(),
                                             QAbstractItemModelTester::FailureReportingMode::QtTest);
        const QString path = m_dir.filePath(u"t.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(path, hc::uitest::trace(5, 3, 2)).has_value());
        QVERIFY(importAndWait(w, hc::core::ImportJobParams::Kind::Trace, path, w.profilesModel()->record(0).id));
        QCOMPARE(w.circularTestsModel()->rowCount(), 1);
        QVERIFY(w.circularTestsModel()->record(0).figures.G_um > 3.9);
        w.showPage(MainWindow::Page::CircularTests);
        QCOMPARE(w.currentPage(), MainWindow::Page::CircularTests);
        w.browser(MainWindow::Page::CircularTests)->selectSourceRow(0);
        // The samples are loaded off the UI thread.
        QTRY_COMPARE(w.reportViewer()->testCount(), 1);
        QVERIFY(!importAndWait(w, hc::core::ImportJobParams::Kind::Trace, m_dir.filePath(u"missing.csv"_s), w.profilesModel()->record(0).id));
        QCOMPARE(w.circularTestsModel()->rowCount(), 1);
    }

    void unsavedProfileEditsAreNotLostSilently()
    {
        MainWindow w(m_dir.filePath(u"edits.sqlite"_s));
        QVERIFY(w.duplicateProfile(w.profilesModel()->record(0).id).has_value());
        QCOMPARE(w.profilesModel()->rowCount(), 2);
        using Choice = hc::ui::ProfilesPage::UnsavedChoice;
        QStringList questions;
        Choice answer = Choice::Cancel;
        w.setUnsavedChoice([&](const QString& q) {
            questions << q;
            return answer;
        });
        w.setConfirmation([](const QString& q) -> bool { qFatal("unexpected question: %s", qPrintable(q)); });
        w.browser(MainWindow::Page::Profiles)->selectSourceRow(0);
        const qint64 edited = w.profilesModel()->record(0).id;
        w.profileEditor()->nameEdit()->setText(u"Edited but not saved"_s);
        QVERIFY(w.profileEditor()->isModified());
        // Another row: asked, answered "Cancel", so the edits and the selection stay.
        w.browser(MainWindow::Page::Profiles)->selectSourceRow(1);
        QCOMPARE(questions.size(), 1);
        QCOMPARE(w.profileEditor()->nameEdit()->text(), u"Edited but not saved"_s);
        QCOMPARE(w.profileEditor()->profile().id, edited);
        // A reload (after an import, say) keeps them without asking.
        w.reload();
        QCOMPARE(questions.size(), 1);
        QCOMPARE(w.profileEditor()->nameEdit()->text(), u"Edited but not saved"_s);
        QVERIFY(questions.first().contains(u"not saved"_s));
        // Answered "Discard": the other profile is shown, the edited one is as stored.
        answer = Choice::Discard;
        const qint64 other = w.profilesModel()->record(1).id;
        w.browser(MainWindow::Page::Profiles)->selectSourceRow(1);
        QCOMPARE(questions.size(), 2);
        QCOMPARE(w.profileEditor()->profile().id, other);
        QVERIFY(w.profileEditor()->nameEdit()->text() != u"Edited but not saved"_s);
        QVERIFY(!w.profileEditor()->isModified());
        for (const auto& p : w.profilesModel()->records())
            QVERIFY(p.name != u"Edited but not saved"_s);

        // Answered "Save": stored, and the chosen profile is shown.
        w.profileEditor()->nameEdit()->setText(u"Edited and saved"_s);
        answer = Choice::Save;
        int rowOfEdited = -1;
        for (int r = 0; r < w.profilesModel()->rowCount(); ++r)
            if (w.profilesModel()->record(r).id == edited)
                rowOfEdited = r;
        w.browser(MainWindow::Page::Profiles)->selectSourceRow(rowOfEdited);
        QCOMPARE(questions.size(), 3);
        QCOMPARE(w.profileEditor()->profile().id, edited);
        QVERIFY(!w.profileEditor()->isModified());
        bool stored = false;
        for (const auto& p : w.profilesModel()->records())
            stored = stored || (p.id == other && p.name == u"Edited and saved"_s);
        QVERIFY2(stored, "the edits were saved into the profile they were made on");

        // Revert: back to the stored values without asking.
        auto* revert = w.profileEditor()->revertButton();
        QVERIFY(!revert->isEnabled());
        const QString storedName = w.profileEditor()->nameEdit()->text();
        w.profileEditor()->nameEdit()->setText(u"Reverted"_s);
        QVERIFY(revert->isEnabled());
        QTest::mouseClick(revert, Qt::LeftButton);
        QCOMPARE(w.profileEditor()->nameEdit()->text(), storedName);
        QVERIFY(!w.profileEditor()->isModified());
        // Cancel on a new profile: dropped, the stored one is shown again, nothing stored.
        const int before = w.profilesModel()->rowCount();
        QTest::mouseClick(w.profileEditor()->newButton(), Qt::LeftButton);
        QCOMPARE(w.profileEditor()->profile().id, qint64(0));
        QCOMPARE(revert->text(), u"&Cancel"_s);
        QTest::mouseClick(revert, Qt::LeftButton);
        QVERIFY(w.profileEditor()->profile().id != 0);
        QVERIFY(!w.profileEditor()->isModified());
        QCOMPARE(w.profilesModel()->rowCount(), before);
        QCOMPARE(questions.size(), 3);
    }

    void importsRunOffTheUiThread()
    {
        MainWindow w(m_dir.filePath(u"async.sqlite"_s));
        const qint64 profile = w.profilesModel()->record(0).id;
        QSignalSpy done(&w, &MainWindow::importFinished);
        QSignalSpy failed(&w, &MainWindow::importFailed);
        w.startImport(hc::core::ImportJobParams::Kind::Session, QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv"), profile);
        QVERIFY(done.wait(30000));
        QCOMPARE(w.sessionsModel()->rowCount(), 1);
        QCOMPARE(w.currentPage(), MainWindow::Page::Sessions);
        const QString trace = m_dir.filePath(u"async-trace.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(trace, hc::uitest::trace(5, 3, 2)).has_value());
        w.startImport(hc::core::ImportJobParams::Kind::Trace, trace, profile);
        QVERIFY(done.wait(30000));
        QCOMPARE(w.circularTestsModel()->rowCount(), 1);
        QVERIFY(w.circularTestsModel()->record(0).figures.G_um > 3.9);
        // A refused file: the reason is shown (the message box is dismissed here) and nothing is stored.
        QTimer dismiss;
        connect(&dismiss, &QTimer::timeout, &w, [] {
            if (QWidget* box = QApplication::activeModalWidget())
                box->close();
        });
        dismiss.start(20);
        w.startImport(hc::core::ImportJobParams::Kind::Session, m_dir.filePath(u"missing.csv"_s), profile);
        QVERIFY(failed.wait(30000));
        QVERIFY(failed.first().first().toString().contains(u"missing.csv"_s));
        QCOMPARE(w.sessionsModel()->rowCount(), 1);
        // A trace imported with the report viewer's own toolbar is stored too.
        const QString second = m_dir.filePath(u"viewer-trace.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(second, hc::uitest::trace(2, 1, 1)).has_value());
        w.browser(MainWindow::Page::Profiles)->selectSourceRow(0);
        const int shownBefore = w.reportViewer()->testCount();
        QSignalSpy shown(w.reportViewer(), &hc::ui::CircularReportViewer::traceImported);
        w.reportViewer()->importFile(second);
        QVERIFY(done.wait(30000));
        QCOMPARE(w.circularTestsModel()->rowCount(), 2);
        // One job read, analysed and stored it; the viewer shows the stored test (with its id)
        // and never read the file itself.
        QVERIFY(!w.reportViewer()->findChild<QObject*>(u"readTraceJob"_s));
        QCOMPARE(shown.count(), 1);
        const auto stored = shown.first().first().value<hc::storage::CircularTestRecord>();
        QCOMPARE(stored.id, done.last().first().toLongLong());
        QCOMPARE(w.reportViewer()->testCount(), shownBefore + 1);
    }

    void navigationShortcutsAndWindowState()
    {
        {
            MainWindow w(m_dir.filePath(u"state.sqlite"_s));
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QTest::keyClick(&w, Qt::Key_3, Qt::ControlModifier);
            QCOMPARE(w.currentPage(), MainWindow::Page::Calibrations);
            QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
            QCOMPARE(w.currentPage(), MainWindow::Page::Sessions);
            w.close();
        }
        MainWindow again(m_dir.filePath(u"state.sqlite"_s));
        QCOMPARE(again.currentPage(), MainWindow::Page::Sessions);
    }

    /// No stored geometry (first start): maximised. A stored one is restored as it was.
    void opensMaximisedUntilAGeometryIsStored()
    {
        QSettings().remove(u"mainWindow/geometry"_s);
        {
            MainWindow w(m_dir.filePath(u"geometry.sqlite"_s));
            QVERIFY(w.windowState() & Qt::WindowMaximized);
            w.setWindowState(Qt::WindowNoState);
            w.resize(900, 640);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QTRY_COMPARE(w.size(), QSize(900, 640));
            w.close();
        }
        QVERIFY(QSettings().contains(u"mainWindow/geometry"_s));
        MainWindow again(m_dir.filePath(u"geometry.sqlite"_s));
        QVERIFY(!(again.windowState() & Qt::WindowMaximized));
        QCOMPARE(again.size(), QSize(900, 640));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
