// The command line at the edges of its files (issue 13), run as a user would (build/bin/hybridcal):
// a full disk is an error that keeps the old file, outputs are regular files, Ceres never floods
// stderr, and `calibrate S.csv` applies the session file's row limit as `import` does.

#include "tests/ProcessRunner.h"
#include "tests/SmallDisk.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

#include <functional>

using namespace Qt::Literals::StringLiterals;

namespace {

using Run = hc::test::ProcessResult;
Run hybridcal(const QStringList& arguments) { return hc::test::runProcess(arguments); }

const QString kProfile = u"Paper prototype (Table 3)"_s;

QString referencePath(const char* name) { return QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/") + QLatin1StringView(name); }

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size() && f.flush();
}

/// The file types of a folder's entries, by name (hidden ones too: a left-over temporary shows).
QStringList folderContent(const QString& dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

/// The reference session with `change` applied to the cells of every data row.
QByteArray changedSession(const std::function<void(QList<QByteArray>&)>& change)
{
    const QByteArray original = fileBytes(referencePath("session-paper-32.csv"));
    QByteArray out;
    bool header = false;
    for (const QByteArray& line : original.split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || !header) {
            header = header || (!line.isEmpty() && !line.startsWith('#'));
            out += line + '\n';
            continue;
        }
        QList<QByteArray> cells = line.split(',');
        change(cells);
        out += cells.join(',') + '\n';
    }
    return out;
}

/// stderr is one line: text, then at most one line break.
bool oneLine(const QString& err)
{
    const QString body = err.endsWith(u'\n') ? err.chopped(1) : err;
    return !body.trimmed().isEmpty() && !body.contains(u'\n') && !body.contains(u'\r');
}

} // namespace

class TestOutputs final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void fullDiskIsAnError();
    void outputsAreRegularFiles_data();
    void outputsAreRegularFiles();
    void ceresNeverFloodsStderr_data();
    void ceresNeverFloodsStderr();
    void calibrateHasTheImportRowLimit();
    void resultOntoAFullStdout_data();
    void resultOntoAFullStdout();

private:
    QTemporaryDir m_dir;
    QString m_db;         ///< a database holding session 1 (the reference session)
    QString m_session;    ///< the reference session file
};

void TestOutputs::initTestCase()
{
    QVERIFY2(QFile::exists(hc::test::hybridcalExecutable()), qPrintable(hc::test::hybridcalExecutable() + u" is not built"_s));
    QVERIFY(m_dir.isValid());
    m_session = referencePath("session-paper-32.csv");
    m_db = m_dir.filePath(u"outputs.sqlite"_s);
    const Run imported = hybridcal({u"import"_s, m_session, u"--profile"_s, kProfile, u"--db"_s, m_db});
    QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
    QCOMPARE(imported.json()[u"session_id"_s].toInteger(), 1);
}

void TestOutputs::fullDiskIsAnError()
{
    const QString mountPoint = m_dir.filePath(u"disk"_s);
    QVERIFY(QDir().mkpath(mountPoint));
    hc::test::SmallDisk disk(mountPoint);
    if (!disk.mounted())
        QSKIP(qPrintable(disk.whyNot()));

    // Good files at the targets, written while there was room; then the disk is filled.
    const QByteArray good = "a good file that a failed write must leave as it is\n";
    const QString exported = mountPoint + u"/exported.csv"_s, session = mountPoint + u"/session.csv"_s,
                  truth = mountPoint + u"/truth.json"_s, model = mountPoint + u"/model.json"_s;
    for (const QString& path : {exported, session, truth, model})
        QVERIFY(writeBytes(path, good));
    QVERIFY2(disk.fill(u"filler"_s), "the 200 kB tmpfs did not fill up");
    const QStringList before = folderContent(mountPoint);

    struct Case {
        const char* name;
        QStringList arguments;
        QStringList targets; ///< existing good files that must stay as they were
        QString created;     ///< a new target that must not appear
    };
    const QList<Case> cases{
        {"export onto a good file", {u"export"_s, u"--session"_s, u"1"_s, u"--out"_s, exported, u"--db"_s, m_db}, {exported}, {}},
        {"export, new file", {u"export"_s, u"--session"_s, u"1"_s, u"--out"_s, mountPoint + u"/new.csv"_s, u"--db"_s, m_db}, {}, mountPoint + u"/new.csv"_s},
        {"simulate --out --truth-out onto good files",
         {u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, session, u"--truth-out"_s, truth}, {session, truth}, {}},
        {"simulate, new files", {u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, mountPoint + u"/new-s.csv"_s}, {}, mountPoint + u"/new-s.csv"_s},
        {"calibrate --out onto a good file", {u"calibrate"_s, m_session, u"--out"_s, model}, {model}, {}},
        {"calibrate, new file", {u"calibrate"_s, m_session, u"--out"_s, mountPoint + u"/new-m.json"_s}, {}, mountPoint + u"/new-m.json"_s},
    };
    for (const Case& c : cases) {
        const Run r = hybridcal(c.arguments);
        const QString what = QLatin1StringView(c.name) + u": exit "_s + QString::number(r.exitCode) + u", stderr: "_s + r.err;
        QVERIFY2(r.exitCode > 0, qPrintable(what));
        QVERIFY2(oneLine(r.err), qPrintable(what));
        QVERIFY2(r.err.contains(u"cannot write"_s), qPrintable(what));
        for (const QString& target : c.targets) {
            QVERIFY2(r.err.contains(target) || c.targets.size() > 1, qPrintable(what));
            QVERIFY2(fileBytes(target) == good, qPrintable(what + u" -- and "_s + target + u" was changed"_s));
        }
        if (!c.created.isEmpty())
            QVERIFY2(!QFileInfo::exists(c.created), qPrintable(what + u" -- and "_s + c.created + u" was created"_s));
        // No 0-byte file, no temporary left behind.
        QCOMPARE(folderContent(mountPoint), before);
    }

    // With room again, the same export succeeds: the failures were the disk's.
    QVERIFY(QFile::remove(mountPoint + u"/filler"_s));
    const Run again = hybridcal(cases.front().arguments);
    QVERIFY2(again.exitCode == 0, qPrintable(again.err));
    QVERIFY(fileBytes(exported).startsWith("# hybridcal session"));
}

void TestOutputs::outputsAreRegularFiles_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("option");
    QTest::newRow("FIFO, export --out") << u"fifo"_s << u"export --out"_s;
    QTest::newRow("FIFO, simulate --out") << u"fifo"_s << u"simulate --out"_s;
    QTest::newRow("FIFO, simulate --truth-out") << u"fifo"_s << u"simulate --truth-out"_s;
    QTest::newRow("FIFO, calibrate --out") << u"fifo"_s << u"calibrate --out"_s;
    QTest::newRow("FIFO, calibrate --report") << u"fifo"_s << u"calibrate --report"_s;
    QTest::newRow("folder, export --out") << u"folder"_s << u"export --out"_s;
    QTest::newRow("folder, simulate --out") << u"folder"_s << u"simulate --out"_s;
    QTest::newRow("folder, simulate --truth-out") << u"folder"_s << u"simulate --truth-out"_s;
    QTest::newRow("folder, calibrate --out") << u"folder"_s << u"calibrate --out"_s;
    QTest::newRow("folder, calibrate --report") << u"folder"_s << u"calibrate --report"_s;
    // Refused before any work: the missing session file, the unknown stored session and the
    // missing database are not even looked at.
    QTest::newRow("FIFO, calibrate of a missing file") << u"fifo"_s << u"calibrate missing.csv --out"_s;
    QTest::newRow("FIFO, calibrate --session --report") << u"fifo"_s << u"calibrate --session --report"_s;
    QTest::newRow("folder, export from a missing database") << u"folder"_s << u"export missing db --out"_s;
}

void TestOutputs::outputsAreRegularFiles()
{
    // As root `--out /dev/null` would have replaced /dev/null: a FIFO shows the same without
    // touching the system (and a writer that opened it would block: the timeout catches that).
    QFETCH(QString, kind);
    QFETCH(QString, option);
    QTemporaryDir dir;
    const QString target = dir.filePath(u"target"_s);
    if (kind == u"fifo")
        QCOMPARE(::mkfifo(QFile::encodeName(target).constData(), 0600), 0);
    else
        QVERIFY(QDir().mkdir(target));
    const QString other = dir.filePath(u"other-output"_s); // a regular output of the same run
    QStringList arguments;
    if (option == u"export --out")
        arguments = {u"export"_s, u"--session"_s, u"1"_s, u"--out"_s, target, u"--db"_s, m_db};
    else if (option == u"simulate --out")
        arguments = {u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, target, u"--truth-out"_s, other};
    else if (option == u"simulate --truth-out")
        arguments = {u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, other, u"--truth-out"_s, target};
    else if (option == u"calibrate --out")
        arguments = {u"calibrate"_s, m_session, u"--out"_s, target, u"--report"_s, other};
    else if (option == u"calibrate --report")
        arguments = {u"calibrate"_s, m_session, u"--out"_s, other, u"--report"_s, target};
    else if (option == u"calibrate missing.csv --out")
        arguments = {u"calibrate"_s, dir.filePath(u"missing.csv"_s), u"--out"_s, target};
    else if (option == u"calibrate --session --report")
        arguments = {u"calibrate"_s, u"--session"_s, u"999"_s, u"--db"_s, m_db, u"--report"_s, target};
    else
        arguments = {u"export"_s, u"--session"_s, u"1"_s, u"--out"_s, target, u"--db"_s, dir.filePath(u"missing.sqlite"_s)};
    hc::test::ProcessOptions options;
    options.timeoutMs = 60000;
    const Run r = hc::test::runProcess(arguments, options);
    const QString what = arguments.join(u' ') + u": exit "_s + QString::number(r.exitCode) + u", stderr: "_s + r.err;
    QVERIFY2(!r.timedOut, qPrintable(what));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(oneLine(r.err), qPrintable(what));
    QVERIFY2(r.err.contains(target), qPrintable(what));
    QVERIFY2(r.err.contains(u"not a regular file"_s), qPrintable(what));
    QVERIFY2(r.out.isEmpty(), qPrintable(what));

    struct stat st {};
    QCOMPARE(::lstat(QFile::encodeName(target).constData(), &st), 0);
    if (kind == u"fifo")
        QVERIFY2(S_ISFIFO(st.st_mode), "the FIFO was replaced");
    else
        QVERIFY2(S_ISDIR(st.st_mode) && folderContent(target).isEmpty(), "the folder was replaced or written into");
    // Written together or not at all: the regular output of the refused run is not there either,
    // and nothing else (no temporary) is left beside the target.
    QVERIFY2(!QFileInfo::exists(other), qPrintable(what + u" -- but "_s + other + u" was written"_s));
    QCOMPARE(folderContent(dir.path()), QStringList{u"target"_s});
}

void TestOutputs::ceresNeverFloodsStderr_data()
{
    QTest::addColumn<QByteArray>("session");
    QTest::newRow("t3 = 0 on every row") << changedSession([](QList<QByteArray>& c) { c[2] = "0"; });
    QTest::newRow("t3 = 1e-300 on every row") << changedSession([](QList<QByteArray>& c) { c[2] = "1e-300"; });
    int row = 0;
    QTest::newRow("t3 = 0 on every other row") << changedSession([&row](QList<QByteArray>& c) {
        if (row++ % 2 == 0)
            c[2] = "0";
    });
    // Finite numbers, but no wrist motion: a degenerate session.
    QTest::newRow("degenerate: θ4 = θ5 = 0") << changedSession([](QList<QByteArray>& c) { c[3] = "0"; c[4] = "0"; });
}

void TestOutputs::ceresNeverFloodsStderr()
{
    // Ceres (glog) would print up to ~2000 lines of its own before our reason.
    QFETCH(QByteArray, session);
    QTemporaryDir dir;
    const QString input = dir.filePath(u"session.csv"_s);
    QVERIFY(writeBytes(input, session));
    const QString model = dir.filePath(u"model.json"_s);
    const Run r = hybridcal({u"calibrate"_s, input, u"--out"_s, model});
    const QString what = u"exit %1, %2 stderr line(s): %3"_s.arg(r.exitCode).arg(r.err.count(u'\n')).arg(r.err.left(2000));
    QVERIFY2(r.exitCode == 1 || r.exitCode == 2, qPrintable(what));
    QVERIFY2(oneLine(r.err), qPrintable(what));
    QVERIFY2(r.err.startsWith(u"hybridcal calibrate: "_s), qPrintable(what));
    QVERIFY2(!QFileInfo::exists(model), "a failed calibration wrote a model");
}

void TestOutputs::calibrateHasTheImportRowLimit()
{
    // One limit per file kind for every reader: 100 000 rows of a session file.
    QTemporaryDir dir;
    const QString input = dir.filePath(u"big.csv"_s);
    QByteArray big = "# centre_mm: 0,0,1500\n# ballbar_nominal_mm: 150\n"
                     "theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm,length_mm\n";
    big.reserve(5'000'000);
    for (int i = 0; i <= 100'000; ++i) // 100 001 distinct poses within the encoders' ranges
        big += QByteArray::number((i % 1000) * 0.3) + ',' + QByteArray::number((i / 1000) * 0.1) + ",100,0,0,1000,1000,1000,150\n";
    QVERIFY(writeBytes(input, big));
    const QString limit = u"more than 100000 data rows"_s;
    const QString lastLine = u":100004"_s; // 3 header lines, then the row after the 100 000th

    hc::test::ProcessOptions options;
    options.timeoutMs = 60000;
    const QString model = dir.filePath(u"model.json"_s);
    const Run calibrated = hc::test::runProcess({u"calibrate"_s, input, u"--out"_s, model}, options);
    QVERIFY2(!calibrated.timedOut, qPrintable(calibrated.err));
    QCOMPARE(calibrated.exitCode, 2);
    QVERIFY2(calibrated.err.contains(limit) && calibrated.err.contains(input + lastLine), qPrintable(calibrated.err));
    QVERIFY(!QFileInfo::exists(model));

    const QString db = dir.filePath(u"big.sqlite"_s);
    const Run imported = hc::test::runProcess({u"import"_s, input, u"--profile"_s, kProfile, u"--db"_s, db}, options);
    QCOMPARE(imported.exitCode, 2);
    QVERIFY2(imported.err.contains(limit) && imported.err.contains(input + lastLine), qPrintable(imported.err));

    // One row fewer is within the limit for both (the import stores it; calibrate gets past the reader).
    big.chop(big.size() - big.lastIndexOf('\n', big.size() - 2) - 1);
    QVERIFY(writeBytes(input, big));
    const Run stored = hc::test::runProcess({u"import"_s, input, u"--profile"_s, kProfile, u"--db"_s, db}, options);
    QVERIFY2(stored.exitCode == 0, qPrintable(stored.err));
    QCOMPARE(stored.json()[u"measurements"_s].toInt(), 100'000);
}

void TestOutputs::resultOntoAFullStdout_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::newRow("fk") << QStringList{u"fk"_s, u"--joints"_s, u"10,-10,50,150,10"_s};
    QTest::newRow("help") << QStringList{u"fk"_s, u"--help"_s};
    QTest::newRow("sessions") << QStringList{u"sessions"_s, u"--db"_s, m_db};
}

void TestOutputs::resultOntoAFullStdout()
{
    // `hybridcal fk … > out.json` on a full disk: the result is lost, so the exit code says so.
    // /dev/full refuses every write with ENOSPC (it is only opened for writing, as a shell would).
    if (!QFileInfo::exists(u"/dev/full"_s))
        QSKIP("no /dev/full");
    QFETCH(QStringList, arguments);
    QProcess p;
    p.setStandardOutputFile(u"/dev/full"_s);
    p.start(hc::test::hybridcalExecutable(), arguments);
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 1);
    QVERIFY2(oneLine(err), qPrintable(err));
    QVERIFY2(err.contains(u"cannot write the result to standard output"_s), qPrintable(err));
}

QTEST_GUILESS_MAIN(TestOutputs)
#include "tst_outputs.moc"
