#include "UiTestSupport.h"

#include "ui/PolarDeviationPlot.h"
#include "app/Snapshot.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;

class TestSnapshot final : public QObject {
    Q_OBJECT
private slots:
    void rendersEveryView()
    {
        QTemporaryDir dir;
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.filePath(u"settings"_s));
        // HYBRIDCAL_TEST_OUT keeps a copy of the pictures for a look.
        if (qEnvironmentVariableIsSet("HYBRIDCAL_TEST_OUT"))
            (void)hc::app::renderSnapshots(qEnvironmentVariable("HYBRIDCAL_TEST_OUT"));
        const auto files = hc::app::renderSnapshots(dir.filePath(u"out"_s));
        QVERIFY2(files.has_value(), qPrintable(hc::uitest::errorOf(files)));
        QVERIFY(files->size() >= 14);
        for (const char* name : {"01-profiles.png", "02-profile-editor.png", "04-wizard-1-setup.png", "05-wizard-2-plan.png",
                                 "06-wizard-3-acquire.png", "07-wizard-4-identify.png", "08-wizard-5-review.png",
                                 "09-wizard-6-verify.png", "10-wizard-7-save.png", "11-report-viewer.png", "17-circular-tests-tolerances.png", "18-report-viewer-tolerances.png",
                                 "20-history.png", "21-compare.png"}) {
            const QString path = dir.filePath(u"out/"_s + QLatin1StringView(name));
            const QImage image(path);
            QVERIFY2(!image.isNull(), name);
            QVERIFY(image.width() >= 600 && image.height() >= 600);
        }
        // The pages of the stored calibration's complete report, one portrait picture each.
        const QImage first(dir.filePath(u"out/22-report-page-1.png"_s));
        QVERIFY(!first.isNull());
        QVERIFY(first.height() > first.width() && first.width() >= 500);
        QVERIFY(!QImage(dir.filePath(u"out/22-report-page-2.png"_s)).isNull());
        QVERIFY(files->contains(dir.filePath(u"out/22-report-page-1.png"_s)));
        // The report viewer shows the before (red) and after (blue) curves.
        const QImage report(dir.filePath(u"out/12-polar-before-after.png"_s));
        QVERIFY(hc::uitest::countColour(report, hc::ui::PolarDeviationPlot::paletteColour(0)) > 300);
        QVERIFY(hc::uitest::countColour(report, hc::ui::PolarDeviationPlot::paletteColour(1)) > 300);
    }

    void unwritablePictureIsAnError()
    {
        // A picture that cannot be written is named in the error (with the reason), not skipped
        // in silence; the others are still written.
        QTemporaryDir dir;
        QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.filePath(u"settings"_s));
        QVERIFY(QDir().mkpath(dir.filePath(u"out/01-profiles.png"_s))); // a folder where the picture goes
        const auto files = hc::app::renderSnapshots(dir.filePath(u"out"_s));
        QVERIFY(!files.has_value());
        QVERIFY2(files.error().contains(u"01-profiles.png"_s), qPrintable(files.error()));
        QVERIFY2(files.error().contains(u"not a regular file"_s), qPrintable(files.error())); // why, too
        QVERIFY2(!files.error().contains(u'\n'), qPrintable(files.error()));
        QVERIFY(QFileInfo(dir.filePath(u"out/01-profiles.png"_s)).isDir()); // not replaced
        QVERIFY(!QImage(dir.filePath(u"out/02-profile-editor.png"_s)).isNull());
        QVERIFY(QDir(dir.filePath(u"out"_s)).entryList({u"*.tmp"_s, u".*"_s}, QDir::Files | QDir::Hidden).isEmpty());
    }
};

QTEST_MAIN(TestSnapshot)
#include "tst_snapshot.moc"
