#include "storage/ParameterFile.h"
#include "tests/TestData.h"

#include <QTest>

#include <cmath>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

/// The `hybridcal-params/1` reader and writer (conventions §4).
class TestParameterFile final : public QObject {
    Q_OBJECT
private slots:
    void readsReference();
    void missingGroupsAndKeysAreZero();
    void roundTripIsExact();
    void refused_data();
    void refused();
};

void TestParameterFile::readsReference()
{
    const auto p = storage::readParameterFile(referencePath("truth-paper.json"));
    QVERIFY(p.has_value());
    QCOMPARE(p->values.serial[model::U1Y], 22.5065);
    QCOMPARE(p->values.serial[model::DTH5], 11.9104);
    QCOMPARE(p->values.centre[model::DCZ], 9.1112);
    QCOMPARE(p->values.legs[static_cast<std::size_t>(model::legOffsetIndex(2))], 1.2908);
}

void TestParameterFile::missingGroupsAndKeysAreZero()
{
    const auto p = storage::parseParameters(R"({"format": "hybridcal-params/1", "serial": {"dth1": 3.5}})", u"p.json"_s);
    QVERIFY(p.has_value());
    QCOMPARE(p->values.serial[model::DTH1], 3.5);
    for (int i = 0; i < model::kParameterCount; ++i)
        if (i != model::DTH1)
            QCOMPARE(p->values.at(i), 0.0);
    QVERIFY(!p->uncertainty);
}

void TestParameterFile::roundTripIsExact()
{
    storage::ParameterFileContent c;
    for (int i = 0; i < model::kParameterCount; ++i)
        c.values.at(i) = (i + 1) * 0.1 / 3.0 - 7.0 / (i + 2);
    c.uncertainty = c.values;
    for (int i = 0; i < model::kParameterCount; ++i)
        c.uncertainty->at(i) = std::abs(c.values.at(i)); // 1σ is never negative
    c.uncertainty->at(5) = 1e-300;
    c.metadata = QJsonObject{{u"note"_s, u"test"_s}};
    const QByteArray text = storage::formatParameters(c);
    const auto back = storage::parseParameters(text, u"p.json"_s);
    QVERIFY2(back.has_value(), back ? "" : qPrintable(back.error().toString()));
    QVERIFY(back->values == c.values);
    QVERIFY(back->uncertainty && *back->uncertainty == *c.uncertainty);
    QCOMPARE(back->metadata.value(u"note"_s).toString(), u"test"_s);
}

void TestParameterFile::refused_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray("  \n") << 0 << u"empty"_s;
    QTest::newRow("not JSON") << QByteArray("{\"format\": \"hybridcal-params/1\",\n \"serial\": {\"u1y\": 1,}}") << 2 << u"trailing commas are not JSON"_s;
    QTest::newRow("NaN literal") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\"u1y\": NaN}}") << 2 << u"unexpected character 'N'"_s;
    QTest::newRow("string value") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\n\"u1y\": \"nan\"}}") << 3 << u"finite number"_s;
    const QByteArray huge(10 * 1024 * 1024, 'k');
    QTest::newRow("10 MB unknown key") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"" + huge + "\": 1}") << 2
                                       << u"unknown key 'kkkkkkkkkk"_s;
    QTest::newRow("10 MB unknown parameter") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\"" + huge + "\": 1}}") << 2
                                             << u"unknown parameter 'kkkkkkkkkk"_s;
    QTest::newRow("10 MB unknown unit kind") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"units\": {\"" + huge + "\": \"um\"}}") << 2
                                             << u"unknown unit kind 'kkkkkkkkkk"_s;
    QTest::newRow("unknown key") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\"u1y\": 1,\n \"u9q\": 2}}") << 3 << u"unknown parameter 'u9q'"_s;
    QTest::newRow("key in wrong group") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"legs\": {\"dcx\": 2}}") << 2 << u"unknown parameter 'dcx' in group 'legs'"_s;
    QTest::newRow("unknown group") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"wrist\": {}}") << 2 << u"unknown key 'wrist'"_s;
    QTest::newRow("wrong format") << QByteArray("{\"format\": \"hybridcal-params/2\"}") << 1 << u"format must be"_s;
    QTest::newRow("no format") << QByteArray("{\"serial\": {}}") << 1 << u"missing \"format\""_s;
    QTest::newRow("radian units") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"units\": {\"angle\": \"rad\", \"length\": \"um\"}}") << 2 << u"angle unit must be"_s;
    QTest::newRow("mm units") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"units\": {\"angle\": \"arcsec\",\n\"length\": \"mm\"}}") << 3 << u"length unit must be"_s;
    QTest::newRow("array top level") << QByteArray("[1, 2]") << 1 << u"object"_s;
    QTest::newRow("repeated key") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\"u1y\": 1,\n\"u1y\": 2}}") << 3 << u"appears twice"_s;
    QTest::newRow("angle in degrees") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"serial\": {\"u1y\": 1e9}}") << 2 << u"beyond"_s;
    QTest::newRow("length in mm?") << QByteArray("{\"format\": \"hybridcal-params/1\",\n\"legs\": {\"dd1\": 25000}}") << 2 << u"beyond"_s;
}

void TestParameterFile::refused()
{
    QFETCH(QByteArray, text);
    QFETCH(int, line);
    QFETCH(QString, message);
    const auto p = storage::parseParameters(text, u"bad.json"_s);
    QVERIFY(!p.has_value());
    QCOMPARE(p.error().file, u"bad.json"_s);
    QCOMPARE(p.error().line, line);
    QVERIFY2(p.error().message.contains(message), qPrintable(p.error().toString()));
    // One short line whatever the file holds (a 10 MB key is not echoed).
    QVERIFY2(p.error().message.size() < 200 && !p.error().message.contains(u'\n'), qPrintable(p.error().message.left(300)));
}

QTEST_GUILESS_MAIN(TestParameterFile)
#include "tst_parameterfile.moc"
