// hybridcal-profile/1: the default profile resource, round trips, and refusals with the key named.

#include "storage/ProfileFile.h"
#include "storage/Schema.h"

#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using namespace hc::storage;

class TestProfileFile final : public QObject {
    Q_OBJECT
private slots:
    void defaultProfileIsThePapersPrototype()
    {
        const auto p = defaultMachineProfile();
        QVERIFY2(p, p ? "" : qPrintable(p.error().toString()));
        QCOMPARE(p->name, QString::fromUtf16(kPaperPrototypeName));
        // Table 3 and conventions §1.
        QCOMPARE(p->geometry, hc::model::MachineGeometry{});
        QCOMPARE(p->ballbar, BallbarInstrument{});
        QCOMPARE(p->program, ProgramSettings{}); // machine-io §1-§2 defaults: U V W A B, M100, 2 s, 1000 mm/min
        QCOMPARE(p->program.axisLetters, u"UVWAB"_s);
        QVERIFY(p->notes.contains(u"Table 3"_s));
    }

    void programFields()
    {
        MachineProfile p = *defaultMachineProfile();
        p.program.axisLetters = u"XYZCB"_s;
        p.program.captureCode = u"M123"_s;
        p.program.dwellSeconds = 0.75;
        p.program.feedMmPerMin = 2500;
        const auto back = parseProfile(formatProfile(p), u"p.json"_s);
        QVERIFY2(back, back ? "" : qPrintable(back.error().toString()));
        QCOMPARE(back->program, p.program);
        QCOMPARE(back->program.letters().letters, (std::array<char, 5>{'X', 'Y', 'Z', 'C', 'B'}));
        // A file written before the program fields existed is read with the defaults.
        const QByteArray old = R"({"format": "hybridcal-profile/1", "name": "old", "geometry_mm": {"ra": 600, "rb": 250, "L0": 840,
            "L1": 291, "L2": 340, "d0": 910, "stroke": 800}, "wrist_limit_deg": 90,
            "ballbar": {"model": "QC10", "accuracy_um": 0.5, "nominal_lengths_mm": [150]}, "notes": ""})";
        const auto fromOld = parseProfile(old, u"old.json"_s);
        QVERIFY2(fromOld, fromOld ? "" : qPrintable(fromOld.error().toString()));
        QCOMPARE(fromOld->program, ProgramSettings{});
        // A partial group keeps the defaults of what it leaves out.
        QByteArray partial = old;
        partial.replace("\"notes\": \"\"", "\"program\": {\"capture_code\": \"M7\"}, \"notes\": \"\"");
        const auto fromPartial = parseProfile(partial, u"partial.json"_s);
        QVERIFY2(fromPartial, fromPartial ? "" : qPrintable(fromPartial.error().toString()));
        QCOMPARE(fromPartial->program.captureCode, u"M7"_s);
        QCOMPARE(fromPartial->program.dwellSeconds, 2.0);
        const auto refusal = [&](const QByteArray& group) {
            QByteArray bad = old;
            bad.replace("\"notes\": \"\"", "\"program\": " + group + ", \"notes\": \"\"");
            const auto r = parseProfile(bad, u"bad.json"_s);
            return r ? QString() : r.error().toString();
        };
        QVERIFY2(refusal(R"({"axis_letters": "UVWAA"})").contains(u"given to two axes"_s), qPrintable(refusal(R"({"axis_letters": "UVWAA"})")));
        QVERIFY(refusal(R"({"axis_letters": "UVW"})").contains(u"five letters"_s));
        QVERIFY(refusal(R"({"axis_letters": "UVWFB"})").contains(u"uses itself"_s));
        QVERIFY(refusal(R"({"capture_code": "M30"})").contains(u"stops or ends"_s));
        QVERIFY(refusal(R"({"capture_code": "G4"})").contains(u"one M word"_s));
        QVERIFY(refusal(R"({"dwell_s": -1})").contains(u"dwell"_s));
        QVERIFY(refusal(R"({"feed_mm_per_min": 0})").contains(u"feed_mm_per_min"_s));
        QVERIFY(refusal(R"({"spindle": 1})").contains(u"unknown key 'spindle' in program"_s));
        QVERIFY(refusal(R"([1])").contains(u"'program' must be an object"_s));
    }

    void tolerancesAndPitch()
    {
        MachineProfile p = *defaultMachineProfile();
        QVERIFY(p.tolerances.empty());
        QCOMPARE(p.screwPitchMm, kDefaultScrewPitchMm);
        p.tolerances.G_um = 10;
        p.tolerances.G_bidirectional_um = 12.5;
        p.tolerances.H_um = 0.1 + 0.2;
        p.tolerances.backlash = {2.0, 2.0, 2.5, std::nullopt, 30.0};
        p.tolerances.lagMs[1] = 0.4;
        p.tolerances.cyclicUm = 1.0;
        p.screwPitchMm = 5.08;
        const QByteArray text = formatProfile(p);
        const auto back = parseProfile(text, u"p.json"_s);
        QVERIFY2(back, back ? "" : qPrintable(back.error().toString()));
        QCOMPARE(back->tolerances, p.tolerances);
        QCOMPARE(back->screwPitchMm, 5.08);
        // An axis without a limit is null in its list; a figure without one is left out.
        QVERIFY2(text.contains("null"), text.constData());
        p.tolerances = {};
        const QByteArray none = formatProfile(p);
        QVERIFY(!none.contains("G_um") && !none.contains("backlash"));
        QVERIFY(parseProfile(none, u"p.json"_s)->tolerances.empty());
        QCOMPARE(tolerancesJson({}), QJsonObject{});

        // A file from before the limits and the pitch: none, and the default pitch.
        const QByteArray old = R"({"format": "hybridcal-profile/1", "name": "old", "geometry_mm": {"ra": 600, "rb": 250, "L0": 840,
            "L1": 291, "L2": 340, "d0": 910, "stroke": 800}, "wrist_limit_deg": 90,
            "ballbar": {"model": "QC10", "accuracy_um": 0.5, "nominal_lengths_mm": [150]}, "notes": ""})";
        const auto fromOld = parseProfile(old, u"old.json"_s);
        QVERIFY2(fromOld, fromOld ? "" : qPrintable(fromOld.error().toString()));
        QVERIFY(fromOld->tolerances.empty());
        QCOMPARE(fromOld->screwPitchMm, 10.0);
        const auto with = [&](const QByteArray& fields) {
            QByteArray b = old;
            b.replace("\"notes\": \"\"", fields + ", \"notes\": \"\"");
            return parseProfile(b, u"t.json"_s);
        };
        const auto partial = with(R"("tolerances": {"lag_ms": [null, 0.5, null, null, null]}, "screw_pitch_mm": 4)");
        QVERIFY2(partial, partial ? "" : qPrintable(partial.error().toString()));
        QCOMPARE(partial->tolerances.lagMs[1], std::optional(0.5));
        QVERIFY(!partial->tolerances.lagMs[0] && !partial->tolerances.G_um);
        QCOMPARE(partial->screwPitchMm, 4.0);

        // Strict: every refusal names its field.
        const auto refusal = [&](const QByteArray& fields) {
            const auto r = with(fields);
            return r ? QString() : r.error().toString();
        };
        const QList<std::pair<QByteArray, QString>> refused{
            {R"("tolerances": {"G": 5})", u"unknown key 'G' in tolerances"_s},
            {R"("tolerances": {"G_um": 0})", u"'G_um' in tolerances must be a positive number"_s},
            {R"("tolerances": {"H_um": -1})", u"'H_um' in tolerances must be a positive number"_s},
            {R"("tolerances": {"cyclic_um": "1"})", u"'cyclic_um' in tolerances must be a positive number"_s},
            {R"("tolerances": {"G_bidirectional_um": 1e9})", u"'G_bidirectional_um' in tolerances"_s},
            {R"("tolerances": {"backlash": [1, 2, 3]})", u"'backlash' in tolerances must be a list of five"_s},
            {R"("tolerances": {"backlash": 2})", u"'backlash' in tolerances must be a list of five"_s},
            {R"("tolerances": {"lag_ms": [null, null, -0.5, null, null]})", u"'lag_ms' entry 3 in tolerances"_s},
            {R"("tolerances": {"lag_ms": [null, null, "x", null, null]})", u"'lag_ms' entry 3 in tolerances"_s},
            {R"("tolerances": [1])", u"'tolerances' must be an object"_s},
            {R"("screw_pitch_mm": 0)", u"'screw_pitch_mm' must be a positive number up to 1000"_s},
            {R"("screw_pitch_mm": "10")", u"'screw_pitch_mm' must be a number"_s},
        };
        for (const auto& [fields, expected] : refused)
            QVERIFY2(refusal(fields).contains(expected), qPrintable(QString::fromUtf8(fields) + u" -> "_s + refusal(fields)));
    }

    void roundTrip()
    {
        MachineProfile p = *defaultMachineProfile();
        p.name = u"Shop \"2\" — hall B"_s;
        p.geometry.ra = 600.0125;
        p.geometry.stroke = 812.5;
        p.geometry.wristLimitDeg = 37.25;
        p.ballbar.model = u"QC20-W"_s;
        p.ballbar.accuracyUm = 1.25;
        p.ballbar.nominalLengthsMm = {100.0, 0.1 + 0.2};
        p.notes = u"line 1\nline 2"_s;
        const auto back = parseProfile(formatProfile(p), u"p.json"_s);
        QVERIFY2(back, back ? "" : qPrintable(back.error().toString()));
        QCOMPARE(back->name, p.name);
        QCOMPARE(back->geometry, p.geometry);
        QCOMPARE(back->ballbar, p.ballbar);
        QCOMPARE(back->notes, p.notes);
        QCOMPARE(back->program, p.program);
    }

    void refusals_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray good = formatProfile(*defaultMachineProfile());
        QTest::newRow("not json") << QByteArray("{\"format\": ") << u"a value is missing"_s;
        QTest::newRow("array") << QByteArray("[1]") << u"one JSON object"_s;
        QByteArray wrongFormat = good;
        wrongFormat.replace("hybridcal-profile/1", "hybridcal-params/1");
        QTest::newRow("format") << wrongFormat << u"'format' must be"_s;
        QByteArray unknown = good;
        unknown.replace("\"ra\":", "\"rx\": 1, \"ra\":");
        QTest::newRow("unknown geometry key") << unknown << u"unknown key 'rx' in geometry_mm"_s;
        QByteArray hugeKey = good;
        hugeKey.replace("\"ra\":", "\"" + QByteArray(10 * 1024 * 1024, 'r') + "\\u001b\": 1, \"ra\":");
        QTest::newRow("10 MB unknown key") << hugeKey << u"unknown key 'rrrrrrrrrr"_s;
        QByteArray negative = good;
        negative.replace("\"stroke\": 800", "\"stroke\": -800");
        QTest::newRow("negative stroke") << negative << u"'stroke' in geometry_mm must be a positive number"_s;
        QByteArray text = good;
        text.replace("\"L0\": 840", "\"L0\": \"840\"");
        QTest::newRow("text for a number") << text << u"'L0' in geometry_mm must be a number"_s;
        QByteArray wrist = good;
        wrist.replace("\"wrist_limit_deg\": 90", "\"wrist_limit_deg\": 270");
        QTest::newRow("wrist limit") << wrist << u"'wrist_limit_deg' must be a positive number up to 180"_s;
        QByteArray noLengths = good;
        noLengths.replace("100,", "").replace("150,", "").replace("300", "");
        QTest::newRow("no bar lengths") << noLengths << u"at least one length"_s;
        QByteArray noName = good;
        noName.replace("\"Paper prototype (Table 3)\"", "\"  \"");
        QTest::newRow("empty name") << noName << u"'name' must not be empty"_s;
    }
    void refusals()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const auto p = parseProfile(json, u"shop.json"_s);
        QVERIFY2(!p, json.constData());
        QVERIFY2(p.error().toString().startsWith(u"shop.json"_s), qPrintable(p.error().toString()));
        QVERIFY2(p.error().message.contains(expected), qPrintable(p.error().toString().left(300)));
        // One short line whatever the file holds.
        QVERIFY2(p.error().message.size() < 300 && !p.error().message.contains(u'\n'), qPrintable(p.error().message.left(300)));
    }
};

QTEST_GUILESS_MAIN(TestProfileFile)
#include "tst_profilefile.moc"
