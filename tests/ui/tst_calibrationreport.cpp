// The complete report from the window (issue 12): Calibrations → Export PDF report… (and the
// same action in the File menu) is enabled with a selected calibration and writes the report
// through a job, so the window keeps running while the records are read.

#include "tests/ProcessRunner.h"

#include "core/CalibrationReportData.h"
#include "storage/Database.h"
#include "ui/MainWindow.h"
#include "ui/RecordBrowser.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/report/CalibrationReport.h"

#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QRegularExpression>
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

    /// With acceptance limits on the profile, each test of the report gets its verdict (solver::judge).
    void verdictsAgainstTheProfilesLimits()
    {
        const QString db = m_dir.filePath(u"verdicts.sqlite"_s);
        const QString session = m_dir.filePath(u"v.csv"_s), truth = m_dir.filePath(u"truth.json"_s), model = m_dir.filePath(u"model.json"_s);
        const QString profile = u"Paper prototype (Table 3)"_s;
        QCOMPARE(runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"3"_s, u"--out"_s, session, u"--truth-out"_s, truth}).exitCode, 0);
        auto imported = runProcess({u"import"_s, session, u"--profile"_s, profile, u"--db"_s, db});
        QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
        QCOMPARE(runProcess({u"circle"_s, u"--truth"_s, truth, u"--out"_s, m_dir.filePath(u"b.csv"_s)}).exitCode, 0);
        auto before = runProcess({u"import-trace"_s, m_dir.filePath(u"b.csv"_s), u"--profile"_s, profile, u"--label"_s, u"before"_s, u"--db"_s, db});
        QVERIFY2(before.exitCode == 0, qPrintable(before.err));
        QTest::qWait(1100);
        auto calibrated = runProcess({u"calibrate"_s, u"--session"_s, QString::number(imported.json().value(u"session_id"_s).toInteger()),
                                      u"--out"_s, model, u"--db"_s, db});
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.err));
        const qint64 id = calibrated.json().value(u"calibration_id"_s).toInteger();
        QCOMPARE(runProcess({u"circle"_s, u"--truth"_s, truth, u"--model"_s, model, u"--out"_s, m_dir.filePath(u"a.csv"_s)}).exitCode, 0);
        auto after = runProcess({u"import-trace"_s, m_dir.filePath(u"a.csv"_s), u"--profile"_s, profile, u"--label"_s, u"after"_s,
                                 u"--calibration"_s, QString::number(id), u"--db"_s, db});
        QVERIFY2(after.exitCode == 0, qPrintable(after.err));
        const double gBefore = before.json().value(u"G_um"_s).toDouble(), gAfter = after.json().value(u"G_um"_s).toDouble();
        QVERIFY2(gAfter < gBefore / 2, qPrintable(u"%1 %2"_s.arg(gBefore).arg(gAfter)));

        auto opened = hc::storage::Database::open(db);
        QVERIFY(opened.has_value());
        auto data = hc::core::loadCalibrationReportData(*opened, id);
        QVERIFY2(data.has_value(), qPrintable(data ? QString() : data.error()));
        QVERIFY(data->before.has_value());
        QCOMPARE(data->after.size(), 1);
        // A G limit between the two: the test before fails it, the one after passes.
        data->profile.tolerances.G_um = (gBefore + gAfter) / 2;
        const QString pdf = m_dir.filePath(u"verdicts.pdf"_s);
        auto written = hc::ui::writeCalibrationReportPdf(pdf, *data);
        QVERIFY2(written.has_value(), qPrintable(written ? QString() : written.error()));
        QVERIFY(*written > 2);
        if (QStandardPaths::findExecutable(u"pdftotext"_s).isEmpty())
            QSKIP("pdftotext (poppler-utils) is not installed");
        QProcess p;
        p.start(u"pdftotext"_s, {u"-layout"_s, pdf, u"-"_s});
        QVERIFY(p.waitForFinished(60000));
        const QString text = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY(!text.contains(u"No acceptance limits set"_s));
        const QString verdicts = text.section(u"Tolerance verdicts"_s, 1).section(u"Compensation"_s, 0, 0);
        QVERIFY2(QRegularExpression(u"before\\s+G\\s.*FAIL"_s).match(verdicts).hasMatch(), qPrintable(verdicts));
        QVERIFY2(QRegularExpression(u"after\\s+G\\s.*pass"_s).match(verdicts).hasMatch(), qPrintable(verdicts));
        QVERIFY2(QRegularExpression(u"before\\s+overall.*FAIL"_s).match(verdicts).hasMatch(), qPrintable(verdicts));
        QVERIFY2(QRegularExpression(u"after\\s+overall.*pass"_s).match(verdicts).hasMatch(), qPrintable(verdicts));

        // Diagnostics: a figure the test does not have reads "—", never a blank cell, and the
        // reason is printed under the table (the wrist has no cyclic term, the lag of d1 is the
        // reference).
        const QString diagnostics = text.section(u"Diagnostics (1σ)"_s, 1).section(u"Tolerance verdicts"_s, 0, 0);
        for (const QString& axis : {u"θ4"_s, u"θ5"_s})
            QVERIFY2(QRegularExpression(u"Cyclic error of %1\\s+—\\s+—\\s*\\n"_s.arg(axis)).match(diagnostics).hasMatch(), qPrintable(diagnostics));
        QVERIFY2(QRegularExpression(u"— Cyclic error of θ4; Cyclic error of θ5: no cyclic error term: only the screw-driven"_s).match(diagnostics).hasMatch(),
                 qPrintable(diagnostics));
        for (const QString& line : diagnostics.split(u'\n'))
            if (line.trimmed().startsWith(u"Cyclic error of"_s) || line.trimmed().startsWith(u"Servo lag of"_s) || line.trimmed().startsWith(u"Backlash of"_s))
                QVERIFY2(QRegularExpression(u"\\S+\\s{2,}\\S+.*\\s{2,}\\S+"_s).match(line).hasMatch(), qPrintable(line)); // a value or "—" in both columns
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
