// Strict JSON (RFC 8259) before QJsonDocument: what QJsonDocument would accept but JSON does not,
// keys equal after decoding, and where the error is (line, column in characters).

#include "storage/ParameterFile.h"
#include "storage/StrictJson.h"

#include <QJsonDocument>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using namespace hc::storage;

class TestStrictJson final : public QObject {
    Q_OBJECT
private slots:
    void accepted_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::newRow("object") << QByteArray("{\"a\": 1, \"b\": [true, false, null], \"c\": {\"d\": \"e\"}}");
        QTest::newRow("numbers") << QByteArray("[0, -0, 1.5, -2.25e-3, 1E+9, 0.5]");
        QTest::newRow("escapes") << QByteArray("{\"t\": \"tab\\tquote\\\"slash\\/u\\u00e9\\ud83d\\ude00\"}");
        QTest::newRow("unicode") << QByteArray("{\"n\": \"µm — Grad\"}");
        QTest::newRow("space") << QByteArray(" \r\n\t{ } \n");
        QTest::newRow("same key, other objects") << QByteArray("{\"a\": {\"x\": 1}, \"b\": {\"x\": 2}}");
    }
    void accepted()
    {
        QFETCH(QByteArray, json);
        const auto error = checkStrictJson(json, u"f.json"_s);
        QVERIFY2(!error, error ? qPrintable(error->toString()) : "");
        QJsonParseError qt;
        QJsonDocument::fromJson(json, &qt);
        QCOMPARE(qt.error, QJsonParseError::NoError); // and Qt agrees
    }

    void refused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("message");
        QTest::newRow(".5") << QByteArray("{\"a\": .5}") << 1 << 7 << u"0.5, not .5"_s;
        QTest::newRow("1.") << QByteArray("{\"a\":\n  1.}") << 2 << 3 << u"1.0, not 1."_s;
        QTest::newRow("leading zero") << QByteArray("[01]") << 1 << 2 << u"leading zero"_s;
        QTest::newRow("raw tab") << QByteArray("{\"a\": \"x\ty\"}") << 1 << 9 << u"raw control character (0x09)"_s;
        QTest::newRow("raw newline") << QByteArray("{\"a\": \"x\ny\"}") << 1 << 9 << u"raw control character (0x0a)"_s;
        QTest::newRow("bad escape") << QByteArray("{\"a\": \"\\q\"}") << 1 << 8 << u"invalid escape '\\q'"_s;
        QTest::newRow("short \\u") << QByteArray("{\"a\": \"\\u12\"}") << 1 << 8 << u"four hexadecimal digits"_s;
        QTest::newRow("escaped duplicate") << QByteArray("{\"dth1\": 1,\n \"dth\\u0031\": 2}") << 2 << 2 << u"key 'dth1' appears twice"_s;
        QTest::newRow("plain duplicate") << QByteArray("{\"a\": 1, \"a\": 2}") << 1 << 10 << u"key 'a' appears twice"_s;
        QTest::newRow("trailing comma") << QByteArray("[1, 2,]") << 1 << 7 << u"trailing commas"_s;
        QTest::newRow("after value") << QByteArray("{} x") << 1 << 4 << u"after the JSON value"_s;
        QTest::newRow("unclosed") << QByteArray("{\"a\": \"x") << 1 << 9 << u"not closed"_s;
        QTest::newRow("column in characters") << QByteArray("{\"µµµ\": 1, \"µµµ\": 2}") << 1 << 12 << u"appears twice"_s;
        QTest::newRow("too deep") << QByteArray(100, '[') << 1 << 66 << u"nested deeper"_s;
    }
    void refused()
    {
        QFETCH(QByteArray, json);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, message);
        const auto error = checkStrictJson(json, u"f.json"_s);
        QVERIFY2(error.has_value(), json.constData());
        QVERIFY2(error->message.contains(message), qPrintable(error->toString()));
        QCOMPARE(error->line, line);
        QCOMPARE(error->column, column);
    }

    void parameterFileRefusesWhatQtWouldTake()
    {
        // Each of these QJsonDocument reads without complaint (the last key winning).
        const QByteArray escapedGroup = "{\"format\": \"hybridcal-params/1\", \"serial\": {\"dth1\": 1}, \"\\u0073erial\": {\"dth1\": 2}}";
        const QByteArray escapedKey = "{\"format\": \"hybridcal-params/1\", \"serial\": {\"dth1\": 1, \"dth\\u0031\": 2}}";
        for (const QByteArray& json : {escapedGroup, escapedKey}) {
            QJsonParseError qt;
            QJsonDocument::fromJson(json, &qt);
            QCOMPARE(qt.error, QJsonParseError::NoError);
            const auto read = parseParameters(json, u"p.json"_s);
            QVERIFY2(!read, json.constData());
            QVERIFY2(read.error().message.contains(u"appears twice"_s), qPrintable(read.error().toString()));
        }
        const auto negative = parseParameters("{\"format\": \"hybridcal-params/1\", \"serial\": {\"dth1\": 1},\n            \"uncertainty\": {\"serial\": {\"dth1\": -0.5}}}", u"p.json"_s);
        QVERIFY(!negative);
        QVERIFY2(negative.error().message.contains(u"cannot be negative"_s), qPrintable(negative.error().toString()));
        QCOMPARE(negative.error().line, 2);
        const auto point5 = parseParameters("{\"format\": \"hybridcal-params/1\", \"serial\": {\"dth1\": .5}}", u"p.json"_s);
        QVERIFY(!point5);
        QVERIFY2(point5.error().message.contains(u"not .5"_s), qPrintable(point5.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TestStrictJson)
#include "tst_strictjson.moc"
