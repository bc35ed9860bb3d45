// `hybridcal compare --calibration A --with B [--db DB]` end to end (issue 12): two stored
// calibrations of one simulated machine with different noise agree within their combined
// uncertainty; a calibration of another machine does not; bad ids are refused with exit 2.

#include "storage/Schema.h"
#include "tests/ProcessRunner.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;

class TestCompare final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void sameMachineAgrees();
    void otherMachineDiffers();
    void itselfIsZero();
    void refusals();

private:
    using Run = hc::test::ProcessResult;
    static Run run(const QStringList& arguments) { return hc::test::runProcess(arguments); }
    QString path(const QString& name) const { return m_dir.filePath(name); }
    /// Import session file `file` and calibrate it: the calibration's id.
    qint64 calibrated(const QString& file);
    Run compare(qint64 a, qint64 b) const
    {
        return run({u"compare"_s, u"--calibration"_s, QString::number(a), u"--with"_s, QString::number(b), u"--db"_s, m_db});
    }
    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_first = 0, m_second = 0, m_other = 0;
};

qint64 TestCompare::calibrated(const QString& file)
{
    const Run imported = run({u"import"_s, path(file), u"--profile"_s, QString::fromUtf16(hc::storage::kPaperPrototypeName), u"--db"_s, m_db});
    if (imported.exitCode != 0)
        qFatal("import: %s", qPrintable(imported.err));
    const Run c = run({u"calibrate"_s, u"--session"_s, QString::number(imported.json()[u"session_id"_s].toInteger()), u"--db"_s, m_db});
    if (c.exitCode != 0)
        qFatal("calibrate: %s", qPrintable(c.err));
    return c.json()[u"calibration_id"_s].toInteger();
}

void TestCompare::initTestCase()
{
    QVERIFY2(QFile::exists(hc::test::hybridcalExecutable()), qPrintable(hc::test::hybridcalExecutable()));
    QVERIFY(m_dir.isValid());
    m_db = path(u"db.sqlite"_s);
    // One machine measured twice (its truth file, new noise), and another machine.
    QCOMPARE(run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--seed"_s, u"1"_s, u"--out"_s, path(u"s1.csv"_s), u"--truth-out"_s, path(u"T.json"_s)}).exitCode, 0);
    QCOMPARE(run({u"simulate"_s, u"--errors"_s, path(u"T.json"_s), u"--seed"_s, u"2"_s, u"--out"_s, path(u"s2.csv"_s)}).exitCode, 0);
    QCOMPARE(run({u"simulate"_s, u"--errors"_s, u"random"_s, u"--seed"_s, u"5"_s, u"--out"_s, path(u"s3.csv"_s)}).exitCode, 0);
    m_first = calibrated(u"s1.csv"_s);
    m_second = calibrated(u"s2.csv"_s);
    m_other = calibrated(u"s3.csv"_s);
    QVERIFY(m_first > 0 && m_second > m_first && m_other > m_second);
}

void TestCompare::sameMachineAgrees()
{
    const Run r = compare(m_first, m_second);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = r.json();
    QCOMPARE(o[u"calibration"_s].toInteger(), m_first);
    QCOMPARE(o[u"with"_s].toInteger(), m_second);
    QCOMPARE(o[u"exceeds"_s].toBool(true), false);
    QCOMPARE(o[u"confidence"_s].toDouble(), 0.99);
    QVERIFY(o[u"poses"_s].toInt() > 100);
    const double bound = o[u"bound"_s].toDouble();
    QVERIFY(bound > 2.58);
    for (const QString& group : {u"actuators"_s, u"tip"_s}) {
        const QJsonArray list = o[group].toArray();
        QCOMPARE(list.size(), 3);
        for (const auto& v : list) {
            const QJsonObject q = v.toObject();
            QVERIFY(q[u"max_um"_s].toDouble() > 0);
            QVERIFY(q[u"rms_um"_s].toDouble() <= q[u"max_um"_s].toDouble());
            QVERIFY(q[u"max_sigma_um"_s].toDouble() > 0);
            QVERIFY(q[u"max_ratio"_s].toDouble() <= bound);
            QCOMPARE(q[u"exceeds"_s].toBool(true), false);
        }
    }
    QCOMPARE(o[u"actuators"_s].toArray()[1].toObject()[u"name"_s].toString(), u"d2"_s);
    QCOMPARE(o[u"tip"_s].toArray()[2].toObject()[u"name"_s].toString(), u"z"_s);
    const QJsonArray sources = o[u"uncertainty"_s].toObject()[u"calibrations"_s].toArray();
    QCOMPARE(sources.size(), 2);
    QCOMPARE(sources[0].toObject()[u"poses"_s].toInt(), 32);
    QVERIFY(o[u"uncertainty"_s].toObject()[u"source"_s].toString().contains(u"recomputed"_s));
}

void TestCompare::otherMachineDiffers()
{
    const Run r = compare(m_first, m_other);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(r.json()[u"exceeds"_s].toBool(), true);
    double largest = 0;
    for (const auto& v : r.json()[u"actuators"_s].toArray())
        largest = std::max(largest, v.toObject()[u"max_um"_s].toDouble());
    QVERIFY(largest > 10);
}

void TestCompare::itselfIsZero()
{
    const Run r = compare(m_second, m_second);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(r.json()[u"exceeds"_s].toBool(true), false);
    for (const QString& group : {u"actuators"_s, u"tip"_s})
        for (const auto& v : r.json()[group].toArray())
            QVERIFY(v.toObject()[u"max_um"_s].toDouble() < 1e-6);
}

void TestCompare::refusals()
{
    const Run missing = compare(m_first, 9999);
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.startsWith(u"hybridcal compare: "_s), qPrintable(missing.err));
    const Run notAnId = run({u"compare"_s, u"--calibration"_s, u"x"_s, u"--with"_s, u"1"_s, u"--db"_s, m_db});
    QCOMPARE(notAnId.exitCode, 2);
    QVERIFY(notAnId.err.contains(u"not a calibration id"_s));
    const Run noWith = run({u"compare"_s, u"--calibration"_s, u"1"_s, u"--db"_s, m_db});
    QCOMPARE(noWith.exitCode, 2);
    const Run noDb = run({u"compare"_s, u"--calibration"_s, u"1"_s, u"--with"_s, u"2"_s, u"--db"_s, path(u"none.sqlite"_s)});
    QCOMPARE(noDb.exitCode, 2);
    QVERIFY(!QFile::exists(path(u"none.sqlite"_s)));
    const Run confidence = run({u"compare"_s, u"--calibration"_s, u"1"_s, u"--with"_s, u"2"_s, u"--confidence"_s, u"1.5"_s, u"--db"_s, m_db});
    QCOMPARE(confidence.exitCode, 2);
}

QTEST_GUILESS_MAIN(TestCompare)
#include "tst_compare.moc"
