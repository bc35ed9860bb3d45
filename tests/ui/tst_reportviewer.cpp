#include "UiTestSupport.h"
#include "tests/SmallDisk.h"

#include "core/TraceImport.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/DateText.h"
#include "storage/ProfileRepository.h"
#include "storage/TraceFile.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/CircularFiguresModel.h"
#include "ui/CircularReportViewer.h"
#include "ui/PolarDeviationPlot.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QListWidget>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QWizardPage>
#include <QTest>

#include <sys/stat.h>

using namespace Qt::Literals::StringLiterals;
using hc::ui::CircularFiguresModel;
using hc::ui::CircularReportViewer;

class TestReportViewer final : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QString writeTrace(const QString& name, double ox, double oy, double lobe)
    {
        const QString path = m_dir.filePath(name);
        auto written = hc::storage::writeTraceFile(path, hc::uitest::trace(ox, oy, lobe));
        if (!written)
            qFatal("cannot write %s", qPrintable(written.error().toString()));
        return path;
    }

    /// The Date row of a viewer's only (or last) test, spaces made plain (a locale's time may
    /// use a narrow no-break space; pdftotext keeps it or not).
    static QString dateText(const CircularReportViewer& viewer)
    {
        auto* figures = viewer.figuresModel();
        return plain(figures->data(figures->index(CircularFiguresModel::Date, figures->columnCount() - 1)).toString());
    }
    static QString plain(QString text)
    {
        text.replace(QChar(0x202F), u' ').replace(QChar(0x00A0), u' ');
        return text.simplified();
    }

private slots:
    /// One rule for dates: a trace's date is the one its file records (else the import time, not
    /// the file's modification time), and the wizard, the main window's viewer and the PDF show
    /// the same text for it, in local time with the zone.
    void oneDateEverywhere()
    {
        auto dated = hc::uitest::trace(5, 3, 2);
        dated.notes.emplace_back("date", "2026-03-04T05:06:07Z");
        const QString datedPath = m_dir.filePath(u"dated.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(datedPath, dated).has_value());
        const QDateTime recorded(QDate(2026, 3, 4), QTime(5, 6, 7), Qt::UTC);
        const QString expected = plain(hc::storage::displayTime(recorded));
        QVERIFY2(expected.contains(QDateTime(recorded).toLocalTime().timeZoneAbbreviation()), qPrintable(expected));

        // The guided calibration's Verify page.
        auto db = hc::storage::Database::open(m_dir.filePath(u"dates.sqlite"_s));
        QVERIFY(db.has_value());
        auto profiles = hc::storage::ProfileRepository(*db).list();
        QVERIFY(profiles.has_value() && !profiles->isEmpty());
        hc::ui::CalibrationWizard wizard(*profiles, &*db);
        auto* wizardViewer = wizard.page(hc::ui::CalibrationWizard::Verify)->findChild<CircularReportViewer*>();
        QVERIFY(wizardViewer);
        QVERIFY(wizardViewer->importTrace(datedPath).has_value());
        QCOMPARE(dateText(*wizardViewer), expected);

        // Stored as the main window stores an import, shown in the main window's viewer.
        auto prepared = hc::core::prepareTraceImport(datedPath);
        QVERIFY2(prepared.has_value(), qPrintable(hc::uitest::errorOf(prepared)));
        prepared->profileId = profiles->first().id;
        auto id = hc::storage::CircularTestRepository(*db).add(*prepared);
        QVERIFY(id.has_value());
        auto stored = hc::storage::CircularTestRepository(*db).get(*id);
        QVERIFY(stored.has_value());
        QCOMPARE(stored->created, recorded);
        CircularReportViewer viewer;
        QVERIFY(viewer.setTests({*stored}).has_value());
        QCOMPARE(dateText(viewer), expected);

        // The PDF report says the same.
        const QString pdf = m_dir.filePath(u"dates.pdf"_s);
        QVERIFY(viewer.exportPdf(pdf).has_value());
        if (QStandardPaths::findExecutable(u"pdftotext"_s).isEmpty())
            QSKIP("pdftotext (poppler-utils) is not installed");
        QProcess text;
        text.start(u"pdftotext"_s, {u"-layout"_s, pdf, u"-"_s});
        QVERIFY(text.waitForFinished(30000));
        const QString pdfText = plain(QString::fromUtf8(text.readAllStandardOutput()));
        QVERIFY2(pdfText.contains(expected), qPrintable(expected + u" not in: "_s + pdfText.left(600)));

        // No recorded date: the import time, in both paths -- not the file's modification time.
        const QString undated = writeTrace(u"undated.csv"_s, 5, 3, 2);
        {
            QFile f(undated);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(QDateTime(QDate(2001, 1, 1), QTime(12, 0), Qt::UTC), QFileDevice::FileModificationTime));
        }
        const QDateTime before = QDateTime::currentDateTimeUtc().addSecs(-1);
        auto read = CircularReportViewer::readTrace(undated);
        auto preparedUndated = hc::core::prepareTraceImport(undated);
        const QDateTime after = QDateTime::currentDateTimeUtc().addSecs(1);
        QVERIFY(read.has_value() && preparedUndated.has_value());
        QVERIFY2(read->created >= before && read->created <= after, qPrintable(read->created.toString(Qt::ISODate)));
        QVERIFY(preparedUndated->created >= before && preparedUndated->created <= after);

        // A date that is not one is refused, naming the file.
        auto bad = hc::uitest::trace(5, 3, 2);
        bad.notes.emplace_back("date", "yesterday");
        const QString badPath = m_dir.filePath(u"baddate.csv"_s);
        QVERIFY(hc::storage::writeTraceFile(badPath, bad).has_value());
        const auto refused = CircularReportViewer::readTrace(badPath);
        QVERIFY(!refused.has_value());
        QVERIFY2(refused.error().contains(u"baddate.csv"_s) && refused.error().contains(u"yesterday"_s), qPrintable(refused.error()));
    }

    void importShowsCurvesAndFigures()
    {
        CircularReportViewer viewer;
        QAbstractItemModelTester tester(viewer.figuresModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        QSignalSpy imported(&viewer, &CircularReportViewer::traceImported);
        QVERIFY(viewer.importTrace(writeTrace(u"before.csv"_s, 12, -7, 4)).has_value());
        QCOMPARE(imported.count(), 1);
        QCOMPARE(viewer.testCount(), 1);
        QCOMPARE(viewer.plot()->curveCount(), 2);
        QCOMPARE(viewer.plot()->legendItemCount(), 2);
        auto* figures = viewer.figuresModel();
        QCOMPARE(figures->columnCount(), 1);
        QCOMPARE(figures->headerData(0, Qt::Horizontal).toString(), u"before.csv"_s);
        // Centre offset of the trace is (12, −7) µm; G about the LSQ centre is the 2×4 µm lobe.
        const QString offsetX = figures->data(figures->index(CircularFiguresModel::CentreOffsetX, 0)).toString();
        QVERIFY2(offsetX.startsWith(u"12.0"_s) && offsetX.endsWith(u" µm"_s), qPrintable(offsetX));
        const QString g = figures->data(figures->index(CircularFiguresModel::GCcw, 0)).toString();
        QVERIFY2(g.startsWith(u"8.0"_s) || g.startsWith(u"7.9"_s), qPrintable(g));
        QVERIFY(figures->data(figures->index(CircularFiguresModel::Radius, 0)).toString().contains(u"mm"_s));
        QVERIFY(figures->data(figures->index(CircularFiguresModel::Feed, 0)).toString().contains(u"mm/min"_s));
        QVERIFY(figures->data(figures->index(CircularFiguresModel::Hysteresis, 0)).toString().startsWith(u"0.8"_s));
    }

    void badFileGivesMessageAndKeepsData()
    {
        CircularReportViewer viewer;
        QVERIFY(viewer.importTrace(writeTrace(u"good.csv"_s, 1, 1, 1)).has_value());
        const QString bad = m_dir.filePath(u"bad.csv"_s);
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# centre_mm: 0,0,1550\n# radius_mm: 150\n# plane: XY\nangle_deg,radial_deviation_um,direction\n0,abc,ccw\n");
        f.close();
        const auto result = viewer.importTrace(bad);
        QVERIFY(!result.has_value());
        QVERIFY2(result.error().contains(u"bad.csv"_s), qPrintable(result.error()));
        QCOMPARE(viewer.testCount(), 1);
        QVERIFY(!viewer.importTrace(m_dir.filePath(u"missing.csv"_s)).has_value());
        QCOMPARE(viewer.plot()->curveCount(), 2);
    }

    void compareTwoAndToggle()
    {
        CircularReportViewer viewer;
        viewer.resize(1200, 800);
        viewer.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewer));
        QVERIFY(viewer.importTrace(writeTrace(u"before.csv"_s, 12, -7, 4)).has_value());
        QVERIFY(viewer.importTrace(writeTrace(u"after.csv"_s, 1, 0.5, 0.8)).has_value());
        QCOMPARE(viewer.plot()->curveCount(), 4);
        QCOMPARE(viewer.plot()->legendItemCount(), 4);
        QCOMPARE(viewer.figuresModel()->columnCount(), 2);

        const double removed = viewer.plot()->micronsPerDivision();
        QVERIFY(viewer.centreToggle()->isChecked());
        QTest::mouseClick(viewer.centreToggle(), Qt::LeftButton, {}, QPoint(8, viewer.centreToggle()->height() / 2));
        QVERIFY(!viewer.plot()->centreRemoved());
        // With the 14 µm centre offset included the scale has to grow.
        QVERIFY(viewer.plot()->micronsPerDivision() > removed);

        // Untick "after": only the "before" curves remain.
        auto* list = viewer.findChild<QListWidget*>();
        QVERIFY(list);
        list->item(1)->setCheckState(Qt::Unchecked);
        QCOMPARE(viewer.plot()->curveCount(), 2);
        QCOMPARE(viewer.figuresModel()->columnCount(), 1);
    }

    void exportsAreCheckedWrites()
    {
        // PNG and PDF go through storage's one writer: a folder or FIFO is refused and left as
        // it is, and a full disk is an error that keeps the old file.
        CircularReportViewer viewer;
        QVERIFY(viewer.importTrace(writeTrace(u"checked.csv"_s, 12, -7, 4)).has_value());
        QTemporaryDir dir;
        const QString fifo = dir.filePath(u"fifo"_s), folder = dir.filePath(u"folder"_s);
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        QVERIFY(QDir().mkdir(folder));
        for (const QString& target : {fifo, folder}) {
            const auto png = viewer.exportPng(target, 400, 300);
            QVERIFY2(!png && png.error().contains(u"not a regular file"_s), png ? "PNG written" : qPrintable(png.error()));
            const auto pdf = viewer.exportPdf(target);
            QVERIFY2(!pdf && pdf.error().contains(u"not a regular file"_s), pdf ? "PDF written" : qPrintable(pdf.error()));
        }
        struct stat st {};
        QVERIFY(::lstat(QFile::encodeName(fifo).constData(), &st) == 0 && S_ISFIFO(st.st_mode));
        QVERIFY(QFileInfo(folder).isDir() && QDir(folder).isEmpty());
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot), (QStringList{u"fifo"_s, u"folder"_s}));

        const QString mountPoint = dir.filePath(u"disk"_s);
        QVERIFY(QDir().mkdir(mountPoint));
        hc::test::SmallDisk disk(mountPoint);
        if (!disk.mounted())
            QSKIP(qPrintable(disk.whyNot()));
        const QByteArray good = "a good file that a failed export must leave as it is\n";
        const QString png = mountPoint + u"/plot.png"_s, pdf = mountPoint + u"/report.pdf"_s;
        for (const QString& path : {png, pdf}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write(good) == good.size());
        }
        QVERIFY(disk.fill(u"filler"_s));
        const QStringList before = QDir(mountPoint).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
        const auto pngWritten = viewer.exportPng(png, 800, 700);
        QVERIFY2(!pngWritten && pngWritten.error().contains(png), pngWritten ? "PNG written onto a full disk" : qPrintable(pngWritten.error()));
        const auto pdfWritten = viewer.exportPdf(pdf);
        QVERIFY2(!pdfWritten && pdfWritten.error().contains(pdf), pdfWritten ? "PDF written onto a full disk" : qPrintable(pdfWritten.error()));
        QVERIFY(!viewer.exportPng(mountPoint + u"/new.png"_s, 800, 700));
        for (const QString& path : {png, pdf}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(f.readAll() == good, qPrintable(path + u" was changed"_s));
        }
        QCOMPARE(QDir(mountPoint).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot), before);
    }

    void exportPngAndPdf()
    {
        CircularReportViewer viewer;
        QVERIFY(viewer.importTrace(writeTrace(u"before.csv"_s, 12, -7, 4)).has_value());
        QVERIFY(viewer.importTrace(writeTrace(u"after.csv"_s, 1, 0.5, 0.8)).has_value());
        viewer.setMachineName(u"Prototype"_s);
        viewer.setCalibrationSummary(u"Stage 1: rank 18 of 26."_s);

        const QString png = m_dir.filePath(u"plot.png"_s);
        QVERIFY(viewer.exportPng(png, 800, 700).has_value());
        const QImage image(png);
        QCOMPARE(image.size(), QSize(800, 700));
        QVERIFY(hc::uitest::countColour(image, hc::ui::PolarDeviationPlot::paletteColour(0)) > 200);
        QVERIFY(hc::uitest::countColour(image, hc::ui::PolarDeviationPlot::paletteColour(1)) > 200);

        const QString pdf = m_dir.filePath(u"report.pdf"_s);
        QVERIFY(viewer.exportPdf(pdf).has_value());
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(5) == "%PDF-");
        QVERIFY(file.size() > 5000);
        file.close();

        QVERIFY(!viewer.exportPdf(m_dir.filePath(u"no/such/folder/report.pdf"_s)).has_value());

        const QString pdftoppm = QStandardPaths::findExecutable(u"pdftoppm"_s);
        if (pdftoppm.isEmpty())
            QSKIP("pdftoppm is not installed: the PDF was not rendered");
        QProcess render;
        render.start(pdftoppm, {u"-png"_s, u"-r"_s, u"100"_s, u"-f"_s, u"1"_s, u"-l"_s, u"1"_s, pdf, m_dir.filePath(u"page"_s)});
        QVERIFY(render.waitForFinished(60000));
        QCOMPARE(render.exitCode(), 0);
        QImage page(m_dir.filePath(u"page-1.png"_s));
        if (qEnvironmentVariableIsSet("HYBRIDCAL_TEST_OUT"))
            page.save(qEnvironmentVariable("HYBRIDCAL_TEST_OUT") + u"/report-page.png"_s);
        QVERIFY2(!page.isNull(), "pdftoppm produced no page");
        // A4 at 100 dpi, and the plot's curves in both colours on it.
        QVERIFY2(std::abs(page.width() - 827) < 4, qPrintable(QString::number(page.width())));
        QVERIFY(hc::uitest::countColour(page, hc::ui::PolarDeviationPlot::paletteColour(0), 60) > 50);
        QVERIFY(hc::uitest::countColour(page, hc::ui::PolarDeviationPlot::paletteColour(1), 60) > 50);
        QVERIFY(hc::uitest::countColour(page, Qt::black, 80) > 500); // the figures table's text
    }
};

QTEST_MAIN(TestReportViewer)
#include "tst_reportviewer.moc"
