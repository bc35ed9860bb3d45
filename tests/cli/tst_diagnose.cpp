// `hybridcal circle` with axis errors and `hybridcal diagnose` (diagnostics.md), run as a user runs them.

#include "tests/ProcessRunner.h"
#include "storage/Database.h"
#include "storage/ProfileFile.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace Qt::Literals::StringLiterals;

class TestDiagnose final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void diagnosesWhatCirclePutIn();
    void circleWritesFeedAndPitch();
    void pitchOptionOverridesTheTrace();
    void profileGeometry();
    void verdictAgainstTheProfile();
    void pitchFromTheProfile();
    void refusals();

private:
    using Run = hc::test::ProcessResult;
    static Run run(const QStringList& arguments) { return hc::test::runProcess(arguments); }
    QString path(const QString& name) const { return m_dir.filePath(name); }
    QByteArray read(const QString& name) const
    {
        QFile f(path(name));
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
    QTemporaryDir m_dir;
};

void TestDiagnose::initTestCase()
{
    QVERIFY2(QFile::exists(hc::test::hybridcalExecutable()), qPrintable(hc::test::hybridcalExecutable()));
    QVERIFY(m_dir.isValid());
    const Run s = run({u"simulate"_s, u"--errors"_s, u"paper"_s, u"--out"_s, path(u"s.csv"_s), u"--truth-out"_s, path(u"T.json"_s)});
    QCOMPARE(s.exitCode, 0);
    const Run c = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--feed-mm-per-min"_s, u"1000"_s, u"--backlash"_s, u"3,-2,4,0,0"_s,
                       u"--lag-ms"_s, u"0.5,1,-0.5,0,0"_s, u"--cyclic-um"_s, u"0.8,0.5,-0.6"_s, u"--pitch-mm"_s, u"8"_s,
                       u"--noise-um"_s, u"0.5"_s, u"--out"_s, path(u"t.csv"_s)});
    QVERIFY2(c.exitCode == 0, qPrintable(c.err));
}

void TestDiagnose::diagnosesWhatCirclePutIn()
{
    const Run r = run({u"diagnose"_s, path(u"t.csv"_s)});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = r.json();
    for (const QString& key : {u"plane"_s, u"axes"_s, u"residual_rms_um"_s})
        QVERIFY2(o.contains(key), qPrintable(key));
    const QJsonObject plane = o.value(u"plane"_s).toObject();
    for (const QString& key : {u"radius_deviation_um"_s, u"radius_deviation_sigma_um"_s, u"centre_offset_um"_s, u"centre_offset_sigma_um"_s,
                               u"squareness_um_per_m"_s, u"squareness_sigma_um_per_m"_s, u"scale_mismatch_um_per_m"_s,
                               u"scale_mismatch_sigma_um_per_m"_s, u"backlash_um"_s, u"backlash_sigma_um"_s, u"servo_mismatch_ms"_s,
                               u"servo_mismatch_sigma_ms"_s})
        QVERIFY2(plane.contains(key), qPrintable(key));
    QCOMPARE(plane.value(u"backlash_um"_s).toArray().size(), 2);
    QVERIFY(plane.value(u"servo_mismatch_ms"_s).isDouble());

    const QJsonObject axes = o.value(u"axes"_s).toObject();
    QCOMPARE(axes.keys(), (QStringList{u"d1"_s, u"d2"_s, u"d3"_s, u"theta4"_s, u"theta5"_s}));
    const double backlash[] = {3, -2, 4}, lag[] = {0, 0.5, -1.0}, cyclic[] = {0.8, 0.5, 0.6};
    for (int a = 0; a < 3; ++a) {
        const QJsonObject d = axes.value(u"d%1"_s.arg(a + 1)).toObject();
        QVERIFY(std::abs(d.value(u"backlash_um"_s).toDouble() - backlash[a]) < 0.3);
        QVERIFY(std::abs(d.value(u"lag_ms"_s).toDouble() - lag[a]) < 0.15);
        QVERIFY(std::abs(d.value(u"cyclic_um"_s).toDouble() - cyclic[a]) < 0.15);
        for (const QString& key : {u"backlash_sigma_um"_s, u"lag_sigma_ms"_s, u"cyclic_sigma_um"_s})
            QVERIFY2(d.value(key).isDouble(), qPrintable(key));
    }
    QCOMPARE(axes.value(u"d1"_s).toObject().value(u"lag_ms"_s).toDouble(), 0.0);
    // The wrist on the horizontal circle: null, with the reason beside it, in arc seconds.
    const QJsonObject theta4 = axes.value(u"theta4"_s).toObject();
    QVERIFY(theta4.value(u"backlash_arcsec"_s).isNull());
    QVERIFY(theta4.value(u"backlash_sigma_arcsec"_s).isNull());
    QVERIFY(theta4.value(u"backlash_reason"_s).toString().startsWith(u"no reversal"_s));
    QVERIFY(!theta4.contains(u"cyclic_um"_s));
    const QJsonObject test = o.value(u"test"_s).toObject();
    QCOMPARE(test.value(u"mode"_s).toString(), u"actuators"_s);
    QCOMPARE(test.value(u"pitch_mm"_s).toDouble(), 8.0);
    QCOMPARE(test.value(u"feed_mm_per_min"_s).toDouble(), 1000.0);
    QCOMPARE(test.value(u"grid_angles"_s).toInt(), 360);
    QVERIFY(o.value(u"residual_rms_um"_s).toObject().value(u"D"_s).toDouble() < 0.3);
}

void TestDiagnose::circleWritesFeedAndPitch()
{
    const QByteArray withErrors = read(u"t.csv"_s);
    QVERIFY(withErrors.contains("\n# feed_mm_per_min: 1000\n"));
    QVERIFY(withErrors.contains("\n# pitch_mm: 8\n"));
    // Without the new options the trace and the output are what they always were.
    const Run plain = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--out"_s, path(u"plain.csv"_s)});
    QCOMPARE(plain.exitCode, 0);
    const QByteArray trace = read(u"plain.csv"_s);
    QVERIFY(!trace.contains("feed_mm_per_min") && !trace.contains("pitch_mm"));
    QVERIFY(trace.contains("\n# plane: XY\n"));
    QCOMPARE(plain.json().value(u"plane"_s).toString(), u"XY"_s);
    const Run zeros = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--backlash"_s, u"0,0,0,0,0"_s, u"--out"_s, path(u"zeros.csv"_s)});
    QCOMPARE(zeros.exitCode, 0);
    QCOMPARE(zeros.out, plain.out);
    QCOMPARE(read(u"zeros.csv"_s), trace);
}

void TestDiagnose::pitchOptionOverridesTheTrace()
{
    // The trace's # pitch_mm is what the cyclic error was simulated with; another pitch does
    // not explain it.
    const Run wrong = run({u"diagnose"_s, path(u"t.csv"_s), u"--pitch-mm"_s, u"10"_s});
    QCOMPARE(wrong.exitCode, 0);
    const QJsonObject d1 = wrong.json().value(u"axes"_s).toObject().value(u"d1"_s).toObject();
    QVERIFY2(std::abs(d1.value(u"cyclic_um"_s).toDouble() - 0.8) > 0.3, qPrintable(QString::number(d1.value(u"cyclic_um"_s).toDouble())));
    QCOMPARE(wrong.json().value(u"test"_s).toObject().value(u"pitch_mm"_s).toDouble(), 10.0);
}

void TestDiagnose::profileGeometry()
{
    const QString db = path(u"d.sqlite"_s);
    const Run r = run({u"diagnose"_s, path(u"t.csv"_s), u"--profile"_s, QString::fromUtf16(hc::storage::kPaperPrototypeName), u"--db"_s, db});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const Run plain = run({u"diagnose"_s, path(u"t.csv"_s)});
    // The paper prototype's profile is the nominal geometry.
    QCOMPARE(r.json().value(u"axes"_s), plain.json().value(u"axes"_s));
    const Run unknown = run({u"diagnose"_s, path(u"t.csv"_s), u"--profile"_s, u"no such machine"_s, u"--db"_s, db});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(unknown.out.isEmpty());
}

namespace {

/// Add a profile to the database at `db` (created if missing); false on failure.
bool addProfile(const QString& db, const QString& name, const hc::model::Tolerances& limits, double pitchMm = 10)
{
    auto opened = hc::storage::Database::open(db);
    if (!opened)
        return false;
    hc::storage::MachineProfile p = *hc::storage::defaultMachineProfile();
    p.name = name;
    p.tolerances = limits;
    p.screwPitchMm = pitchMm;
    return hc::storage::ProfileRepository(*opened).add(p).has_value();
}

QJsonObject figure(const QJsonObject& verdict, const QString& name)
{
    for (const QJsonValue& f : verdict.value(u"figures"_s).toArray())
        if (f.toObject().value(u"figure"_s).toString() == name)
            return f.toObject();
    return {};
}

} // namespace

void TestDiagnose::verdictAgainstTheProfile()
{
    const QString db = path(u"verdict.sqlite"_s);
    hc::model::Tolerances limits;
    limits.G_um = 0.5;          // the uncompensated circle is far rounder than that: fail
    limits.backlash[1] = 5;     // d2 has 2 µm: pass by about 3
    limits.backlash[3] = 10;    // θ4 on the horizontal circle: not seen, unknown
    limits.cyclicUm = 2;        // every actuator's cyclic error is below 1 µm
    QVERIFY(addProfile(db, u"tight"_s, limits, 8));
    QVERIFY(addProfile(db, u"no limits"_s, {}));

    // No limit, no verdict: the output is the plain one.
    const Run none = run({u"diagnose"_s, path(u"t.csv"_s), u"--profile"_s, u"no limits"_s, u"--db"_s, db});
    QVERIFY2(none.exitCode == 0, qPrintable(none.err));
    QVERIFY(!none.json().contains(u"verdict"_s));
    QVERIFY(!run({u"diagnose"_s, path(u"t.csv"_s)}).json().contains(u"verdict"_s));

    const Run r = run({u"diagnose"_s, path(u"t.csv"_s), u"--profile"_s, u"tight"_s, u"--db"_s, db});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject v = r.json().value(u"verdict"_s).toObject();
    QCOMPARE(v.value(u"overall"_s).toString(), u"fail"_s);
    const QJsonObject g = figure(v, u"G"_s);
    QCOMPARE(g.value(u"state"_s).toString(), u"fail"_s);
    QCOMPARE(g.value(u"limit"_s).toDouble(), 0.5);
    QVERIFY(g.value(u"value"_s).toDouble() > 0.5);
    QCOMPARE(g.value(u"margin"_s).toDouble(), 0.5 - g.value(u"value"_s).toDouble());
    const QJsonObject d2 = figure(v, u"backlash of d2"_s);
    QCOMPARE(d2.value(u"state"_s).toString(), u"pass"_s);
    QVERIFY2(std::abs(d2.value(u"margin"_s).toDouble() - 3) < 0.3, qPrintable(QString::number(d2.value(u"margin"_s).toDouble())));
    const QJsonObject theta4 = figure(v, u"backlash of theta4"_s);
    QCOMPARE(theta4.value(u"state"_s).toString(), u"unknown"_s);
    QVERIFY2(theta4.value(u"reason"_s).toString().startsWith(u"no reversal"_s), qPrintable(theta4.value(u"reason"_s).toString()));
    QVERIFY(!theta4.contains(u"margin"_s));
    for (const QString& axis : {u"d1"_s, u"d2"_s, u"d3"_s})
        QCOMPARE(figure(v, u"cyclic error of "_s + axis).value(u"state"_s).toString(), u"pass"_s);
    QCOMPARE(v.value(u"figures"_s).toArray().size(), 6); // only the figures that have a limit
    QCOMPARE(v.value(u"smallest_margin"_s).toDouble(), g.value(u"margin"_s).toDouble());

    // The same limits judge a simulated circle; a circle without a profile has no verdict.
    const QStringList circle{u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--backlash"_s, u"3,-2,4,0,0"_s};
    const Run c = run(circle + QStringList{u"--profile"_s, u"tight"_s, u"--db"_s, db});
    QVERIFY2(c.exitCode == 0, qPrintable(c.err));
    const QJsonObject cv = c.json().value(u"verdict"_s).toObject();
    QCOMPARE(cv.value(u"overall"_s).toString(), u"fail"_s);
    QCOMPARE(figure(cv, u"G"_s).value(u"value"_s).toDouble(), c.json().value(u"G_um"_s).toDouble());
    QCOMPARE(figure(cv, u"backlash of d2"_s).value(u"state"_s).toString(), u"pass"_s);
    const Run plain = run(circle);
    QVERIFY(!plain.json().contains(u"verdict"_s));
    QVERIFY(!run(circle + QStringList{u"--profile"_s, u"no limits"_s, u"--db"_s, db}).json().contains(u"verdict"_s));
    const Run unknown = run(circle + QStringList{u"--profile"_s, u"nope"_s, u"--db"_s, db});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(unknown.out.isEmpty());
}

void TestDiagnose::pitchFromTheProfile()
{
    // A trace that does not say its pitch is diagnosed with the profile's.
    QByteArray bytes = read(u"t.csv"_s);
    QVERIFY(bytes.contains("# pitch_mm: 8\n"));
    bytes.replace("# pitch_mm: 8\n", "");
    QFile f(path(u"nopitch.csv"_s));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
    f.close();
    const QString db = path(u"pitch.sqlite"_s);
    QVERIFY(addProfile(db, u"eight"_s, {}, 8));
    const Run withProfile = run({u"diagnose"_s, path(u"nopitch.csv"_s), u"--profile"_s, u"eight"_s, u"--db"_s, db});
    QVERIFY2(withProfile.exitCode == 0, qPrintable(withProfile.err));
    QCOMPARE(withProfile.json().value(u"test"_s).toObject().value(u"pitch_mm"_s).toDouble(), 8.0);
    const double cyclic = withProfile.json().value(u"axes"_s).toObject().value(u"d1"_s).toObject().value(u"cyclic_um"_s).toDouble();
    QVERIFY2(std::abs(cyclic - 0.8) < 0.15, qPrintable(QString::number(cyclic)));
    const Run without = run({u"diagnose"_s, path(u"nopitch.csv"_s)});
    QCOMPARE(without.json().value(u"test"_s).toObject().value(u"pitch_mm"_s).toDouble(), 10.0);
    // --pitch-mm still wins over the profile.
    const Run option = run({u"diagnose"_s, path(u"nopitch.csv"_s), u"--profile"_s, u"eight"_s, u"--db"_s, db, u"--pitch-mm"_s, u"10"_s});
    QCOMPARE(option.json().value(u"test"_s).toObject().value(u"pitch_mm"_s).toDouble(), 10.0);
}

void TestDiagnose::refusals()
{
    // A malformed cell: exit 2 with file, line and column.
    QByteArray bytes = read(u"t.csv"_s);
    const qsizetype header = bytes.indexOf("angle_deg,radial_deviation_um,direction\n");
    QVERIFY(header > 0);
    QByteArray bad = bytes.left(header) + "angle_deg,radial_deviation_um,direction\n1.5,1.2x,ccw\n";
    QFile f(path(u"bad.csv"_s));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bad);
    f.close();
    const Run r = run({u"diagnose"_s, path(u"bad.csv"_s)});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(u"bad.csv:"_s) && r.err.count(u'\n') == 1, qPrintable(r.err));
    QVERIFY(r.out.isEmpty());

    // An arc the fit cannot trust: exit 1, one line saying so.
    QByteArray arc = bytes.left(header) + "angle_deg,radial_deviation_um,direction\n";
    for (int k = 0; k <= 120; ++k)
        arc += QByteArray::number(k) + ",0.5,ccw\n";
    for (int k = 120; k >= 0; --k)
        arc += QByteArray::number(k) + ",-0.5,cw\n";
    QFile g(path(u"arc.csv"_s));
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write(arc);
    g.close();
    const Run a = run({u"diagnose"_s, path(u"arc.csv"_s)});
    QCOMPARE(a.exitCode, 1);
    QVERIFY2(a.err.contains(u"at least 180°"_s) && a.err.count(u'\n') == 1, qPrintable(a.err));

    // A lag without a feed, cyclic errors in central-leg mode: refused before simulating.
    const Run lag = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--lag-ms"_s, u"1,0,0,0,0"_s});
    QCOMPARE(lag.exitCode, 2);
    QVERIFY(lag.err.contains(u"feed"_s));
    const Run cyclic = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--mode"_s, u"central-leg"_s, u"--cyclic-um"_s, u"1,0,0"_s});
    QCOMPARE(cyclic.exitCode, 2);
    const Run count = run({u"circle"_s, u"--truth"_s, path(u"T.json"_s), u"--backlash"_s, u"1,2"_s});
    QCOMPARE(count.exitCode, 2);
    QVERIFY(count.err.contains(u"5 comma-separated numbers"_s));
}

QTEST_GUILESS_MAIN(TestDiagnose)
#include "tst_diagnose.moc"
