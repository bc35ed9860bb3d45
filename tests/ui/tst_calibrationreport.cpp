// The complete report from the window (issue 12): Calibrations → Export PDF report… (and the
// same action in the File menu) is enabled with a selected calibration and writes the report
// through a job, so the window keeps running while the records are read.

#include "tests/ProcessRunner.h"

#include "ui/MainWindow.h"
#include "ui/RecordBrowser.h"
#include "ui/records/CalibrationsPage.h"

#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using hc::test::runProcess;
using hc::ui::MainWindow;

class TestCalibrationReport final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_db;

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_s));
        m_db = m_dir.filePath(u"window.sqlite"_s);
        const QString session = m_dir.filePath(u"s.csv"_s);
        auto simulated = runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"2"_s, u"--out"_s, session});
        QVERIFY2(simulated.exitCode == 0, qPrintable(simulated.err));
        auto imported = runProcess({u"import"_s, session, u"--profile"_s, u"Paper prototype (Table 3)"_s, u"--operator"_s, u"B. Window"_s,
                                    u"--db"_s, m_db});
        QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
        auto calibrated = runProcess({u"calibrate"_s, u"--session"_s, QString::number(imported.json().value(u"session_id"_s).toInteger()),
                                      u"--db"_s, m_db});
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.err));
    }

    void exportRunsAsAJob()
    {
        MainWindow w(m_db);
        QVERIFY(w.database());
        w.reload();
        hc::ui::CalibrationsPage* page = w.calibrationsPage();
        QCOMPARE(page->model()->rowCount(), 1);
        QAction* action = page->reportAction();
        QVERIFY(!action->isEnabled()); // nothing selected yet
        // The same action in the File menu.
        QMenu* file = w.menuBar()->actions().first()->menu();
        QVERIFY(file && file->actions().contains(action));
        page->browser()->selectSourceRow(0);
        QVERIFY(action->isEnabled());

        const QString pdf = m_dir.filePath(u"window-report.pdf"_s);
        QSignalSpy finished(page, &hc::ui::CalibrationsPage::reportFinished);
        page->exportReport(page->model()->record(0).id, pdf);
        // Read by a job: nothing is written before the event loop delivers its result, and no
        // second report starts meanwhile.
        QVERIFY(!QFile::exists(pdf));
        QVERIFY(!action->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(0).toString(), pdf);
        QVERIFY2(finished.first().at(1).toString().isEmpty(), qPrintable(finished.first().at(1).toString()));
        QVERIFY(action->isEnabled());
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.read(5) == "%PDF-");
        f.close();
        if (!QStandardPaths::findExecutable(u"pdftotext"_s).isEmpty()) {
            QProcess p;
            p.start(u"pdftotext"_s, {pdf, u"-"_s});
            QVERIFY(p.waitForFinished(60000));
            const QString text = QString::fromUtf8(p.readAllStandardOutput());
            QVERIFY2(text.contains(u"B. Window"_s), qPrintable(text.left(300)));
            QVERIFY(text.contains(u"No circular test belongs to this calibration"_s));
            QVERIFY(text.contains(u"page 1 of"_s));
        }

        // A report to a folder that does not exist: refused, said, nothing written.
        finished.clear();
        const QString nowhere = m_dir.filePath(u"no/such/folder/r.pdf"_s);
        page->exportReport(page->model()->record(0).id, nowhere);
        QVERIFY(finished.wait(60000));
        QVERIFY(!finished.first().at(1).toString().isEmpty());
        QVERIFY(!QFile::exists(nowhere));
    }
};

QTEST_MAIN(TestCalibrationReport)
#include "tst_calibrationreport.moc"
