// `hybridcal report --calibration ID --out R.pdf` (issue 12, "A complete report"), run as a user
// would: a database made by the command line (simulate → import with operator and temperature →
// calibrate --session → circle before and after, imported as traces), then the report, read
// back with poppler's pdftotext and pdfinfo.

#include "tests/ProcessRunner.h"

#include "model/ErrorParameters.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using hc::test::runProcess;

namespace {
const QString kProfile = u"Paper prototype (Table 3)"_s;

QByteArray readAll(const QString& file)
{
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Output of a poppler tool, or empty when it did not run.
QString poppler(const QString& tool, const QStringList& arguments)
{
    QProcess p;
    p.start(tool, arguments);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

int pageCount(const QString& pdf)
{
    const auto match = QRegularExpression(u"Pages:\\s+(\\d+)"_s).match(poppler(u"pdfinfo"_s, {pdf}));
    return match.hasMatch() ? match.captured(1).toInt() : -1;
}
} // namespace

class TestReport final : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_calibration = 0;
    double m_afterG = 0, m_afterFMax = 0;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase()
    {
        if (QStandardPaths::findExecutable(u"pdftotext"_s).isEmpty() || QStandardPaths::findExecutable(u"pdfinfo"_s).isEmpty())
            QSKIP("poppler-utils (pdftotext, pdfinfo) are not installed");
        m_db = path(u"campaign.sqlite"_s);
        auto simulated = runProcess({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"4"_s, u"--out"_s, path(u"s.csv"_s),
                                     u"--truth-out"_s, path(u"truth.json"_s)});
        QVERIFY2(simulated.exitCode == 0, qPrintable(simulated.err));
        // What the operator wrote on the sheet: the air temperature, as metadata of the session.
        QFile session(path(u"s.csv"_s));
        QVERIFY(session.open(QIODevice::ReadOnly));
        const QByteArray text = "# temperature_c: 21.4\n" + session.readAll();
        session.close();
        QVERIFY(session.open(QIODevice::WriteOnly | QIODevice::Truncate));
        session.write(text);
        session.close();

        auto imported = runProcess({u"import"_s, path(u"s.csv"_s), u"--profile"_s, kProfile, u"--operator"_s, u"Ada Tester"_s, u"--db"_s, m_db});
        QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
        const qint64 sessionId = imported.json().value(u"session_id"_s).toInteger();
        QVERIFY(sessionId > 0);

        // The machine before calibration, stored before the calibration exists.
        auto before = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s), u"--out"_s, path(u"before.csv"_s)});
        QVERIFY2(before.exitCode == 0, qPrintable(before.err));
        auto beforeTest = runProcess({u"import-trace"_s, path(u"before.csv"_s), u"--profile"_s, kProfile, u"--label"_s, u"before"_s, u"--db"_s, m_db});
        QVERIFY2(beforeTest.exitCode == 0, qPrintable(beforeTest.err));
        QTest::qWait(1100); // the calibration is newer than the "before" test (timestamps of one second)

        auto calibrated = runProcess({u"calibrate"_s, u"--session"_s, QString::number(sessionId), u"--out"_s, path(u"model.json"_s), u"--db"_s, m_db});
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.err));
        m_calibration = calibrated.json().value(u"calibration_id"_s).toInteger();
        QVERIFY(m_calibration > 0);

        auto after = runProcess({u"circle"_s, u"--truth"_s, path(u"truth.json"_s), u"--model"_s, path(u"model.json"_s), u"--out"_s, path(u"after.csv"_s)});
        QVERIFY2(after.exitCode == 0, qPrintable(after.err));
        auto afterTest = runProcess({u"import-trace"_s, path(u"after.csv"_s), u"--profile"_s, kProfile, u"--label"_s, u"after"_s, u"--calibration"_s,
                                     QString::number(m_calibration), u"--db"_s, m_db});
        QVERIFY2(afterTest.exitCode == 0, qPrintable(afterTest.err));
        m_afterG = afterTest.json().value(u"G_um"_s).toDouble();
        m_afterFMax = afterTest.json().value(u"F_max_um"_s).toDouble();
        QVERIFY(m_afterG > 0);
    }

    void completeReport()
    {
        const QString pdf = path(u"R.pdf"_s);
        auto run = runProcess({u"report"_s, u"--calibration"_s, QString::number(m_calibration), u"--out"_s, pdf, u"--db"_s, m_db,
                               u"--language"_s, u"en"_s});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const QJsonObject out = run.json();
        QCOMPARE(out.value(u"calibration"_s).toInteger(), m_calibration);
        QCOMPARE(out.value(u"circular_tests"_s).toInt(), 2);
        const int pages = pageCount(pdf);
        QVERIFY2(pages > 2, qPrintable(QString::number(pages)));
        QCOMPARE(out.value(u"pages"_s).toInt(), pages);

        const QString text = poppler(u"pdftotext"_s, {pdf, u"-"_s});
        QVERIFY(!text.isEmpty());
        // Everything the operator entered, and the instrument and bar.
        QVERIFY2(text.contains(u"Ada Tester"_s), "operator");
        QVERIFY2(text.contains(u"21.4 °C"_s), "temperature");
        QVERIFY(text.contains(kProfile));
        QVERIFY(text.contains(u"Renishaw QC10"_s));
        QVERIFY(text.contains(u"150.000 mm"_s));
        QVERIFY(text.contains(u"Predicted accuracy"_s));
        // Every parameter of the catalogue, and the flags of the review page's rule.
        for (const auto& info : hc::model::parameterCatalogue()) {
            const QString name = QString::fromLatin1(info.name.data(), qsizetype(info.name.size()));
            QVERIFY2(text.contains(QRegularExpression(u"(^|\\s)%1\\s"_s.arg(QRegularExpression::escape(name)))), qPrintable(name));
        }
        QVERIFY(text.contains(u"poorly determined"_s));
        QVERIFY(text.contains(u"cannot tell"_s)); // the unidentifiable combinations in words
        // The ISO figures of the after test as import-trace computed them.
        QVERIFY2(text.contains(QLocale().toString(m_afterG, 'f', 2) + u" µm"_s), qPrintable(QString::number(m_afterG)));
        QVERIFY2(text.contains(QLocale().toString(m_afterFMax, 'f', 2) + u" µm"_s), qPrintable(QString::number(m_afterFMax)));
        QVERIFY(text.contains(u"Diagnostics"_s));
        QVERIFY(text.contains(u"No acceptance limits set"_s)); // the profile has no tolerances
        QVERIFY(text.contains(u"Compensation exported"_s));
        // The calibration's stored state: the after test imported with --calibration verified it.
        const QString plain = QString(text).replace(QChar(0xFB01), u"fi"_s); // pdftotext keeps the "fi" ligature
        QVERIFY2(plain.contains(QRegularExpression(u"State\\s+verified \\(since "_s)), "state");
        QVERIFY(plain.contains(u"not recorded (the calibration has been verified since)"_s));
        // Page numbers on every page, and the sign-off block.
        for (int k = 1; k <= pages; ++k)
            QVERIFY2(text.contains(u"page %1 of %2"_s.arg(k).arg(pages)), qPrintable(QString::number(k)));
        QVERIFY(text.contains(u"Prepared by"_s));
        QVERIFY(text.contains(u"Checked by"_s));
        // The summary once.
        QCOMPARE(text.count(u"Calibration %1 of session"_s.arg(m_calibration)), 1);
    }

    void germanReport()
    {
        const QString pdf = path(u"R-de.pdf"_s);
        auto run = runProcess({u"report"_s, u"--calibration"_s, QString::number(m_calibration), u"--out"_s, pdf, u"--db"_s, m_db,
                               u"--language"_s, u"de"_s});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const int pages = pageCount(pdf);
        const QString text = poppler(u"pdftotext"_s, {pdf, u"-"_s});
        QVERIFY2(text.contains(u"Seite 1 von %1"_s.arg(pages)), qPrintable(text.left(400)));
        QVERIFY(text.contains(u"Kalibrierbericht"_s));
        QVERIFY(text.contains(u"Ada Tester"_s));
        QVERIFY(text.contains(u"21,4 °C"_s));
    }

    void refusalsWriteNothing()
    {
        const QString existing = path(u"kept.pdf"_s);
        {
            QFile f(existing);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("an older report");
        }
        // Unknown calibration id: named, and the existing file is untouched.
        auto unknown = runProcess({u"report"_s, u"--calibration"_s, u"999"_s, u"--out"_s, existing, u"--db"_s, m_db});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains(u"unknown calibration id 999"_s), qPrintable(unknown.err));
        // One line (the offscreen platform may say something about itself first, as for snapshot).
        QVERIFY2(unknown.err.trimmed().section(u'\n', -1).startsWith(u"hybridcal report: unknown calibration id 999"_s), qPrintable(unknown.err));
        QCOMPARE(unknown.err.count(u"hybridcal report:"_s), 1);
        QCOMPARE(readAll(existing), QByteArray("an older report"));
        QVERIFY(unknown.out.isEmpty());

        // Not a record id.
        auto notId = runProcess({u"report"_s, u"--calibration"_s, u"abc"_s, u"--out"_s, path(u"x.pdf"_s), u"--db"_s, m_db});
        QCOMPARE(notId.exitCode, 2);
        QVERIFY2(notId.err.contains(u"--calibration"_s), qPrintable(notId.err));
        QVERIFY(!QFileInfo::exists(path(u"x.pdf"_s)));

        // Missing database: named, not created, no report.
        const QString missing = path(u"missing.sqlite"_s);
        auto noDb = runProcess({u"report"_s, u"--calibration"_s, QString::number(m_calibration), u"--out"_s, path(u"y.pdf"_s), u"--db"_s, missing});
        QCOMPARE(noDb.exitCode, 2);
        QVERIFY2(noDb.err.contains(missing), qPrintable(noDb.err));
        QVERIFY(!QFileInfo::exists(missing));
        QVERIFY(!QFileInfo::exists(path(u"y.pdf"_s)));

        // Unwritable out: a folder that does not exist, and a folder in place of the file.
        const QString nowhere = path(u"no/such/folder/R.pdf"_s);
        auto noFolder = runProcess({u"report"_s, u"--calibration"_s, QString::number(m_calibration), u"--out"_s, nowhere, u"--db"_s, m_db});
        QCOMPARE(noFolder.exitCode, 2);
        QVERIFY2(noFolder.err.contains(u"R.pdf"_s), qPrintable(noFolder.err));
        QVERIFY(!QFileInfo::exists(path(u"no"_s)));
        QVERIFY(QDir().mkpath(path(u"folder.pdf"_s)));
        auto folder = runProcess({u"report"_s, u"--calibration"_s, QString::number(m_calibration), u"--out"_s, path(u"folder.pdf"_s), u"--db"_s, m_db});
        QCOMPARE(folder.exitCode, 2);
        QVERIFY2(folder.err.contains(u"folder.pdf"_s), qPrintable(folder.err));
        QVERIFY(QFileInfo(path(u"folder.pdf"_s)).isDir());
    }
};

QTEST_GUILESS_MAIN(TestReport)
#include "tst_report.moc"
