// Number lists typed in the window (the profile's bar lengths) are read in the user's notation:
// "150,5" is 150.5 in a German window; the command line and the files keep the C notation.
#include "storage/Records.h"
#include "ui/NumberList.h"
#include "ui/ProfileEditor.h"

#include <QApplication>
#include <QLineEdit>
#include <QLocale>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using hc::ui::parseNumberList;

class TestNumberList final : public QObject {
    Q_OBJECT
private slots:
    void cleanup() { QLocale::setDefault(QLocale::c()); }

    void germanDecimalComma()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QCOMPARE(parseNumberList(u"150,5"_s), (QList<double>{150.5}));
        QCOMPARE(parseNumberList(u" 150,5 ;300; 99,125 "_s), (QList<double>{150.5, 300, 99.125}));
        QCOMPARE(parseNumberList(u""_s), QList<double>());
        // A point is not the German decimal separator, nor is a group separator accepted: refused,
        // never read as 1.5 or 1500.
        QVERIFY(!parseNumberList(u"1.500"_s));
        QVERIFY(!parseNumberList(u"150.5"_s));
        QVERIFY(!parseNumberList(u"150,5 mm"_s));
        QCOMPARE(hc::ui::formatNumberList({100, 150.25}), u"100; 150,25"_s);
        QCOMPARE(parseNumberList(hc::ui::formatNumberList({100, 150.25, 1234.5})), (QList<double>{100, 150.25, 1234.5}));
    }

    void englishDecimalPoint()
    {
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
        QCOMPARE(parseNumberList(u"150.5, 300; 99"_s), (QList<double>{150.5, 300, 99}));
        QVERIFY(!parseNumberList(u"150.5x"_s));
        QCOMPARE(hc::ui::formatNumberList({1500, 150.25}), u"1500; 150.25"_s);
    }

    void profileEditorReadsTheUsersNotation()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        hc::ui::ProfileEditor editor;
        hc::storage::MachineProfile profile;
        profile.name = u"Prüfstand"_s;
        profile.ballbar.nominalLengthsMm = {100, 150.25};
        editor.setProfile(profile);
        auto* lengths = editor.findChild<QLineEdit*>(QString::fromLatin1(hc::ui::ProfileField::BarLengths));
        QVERIFY(lengths);
        QCOMPARE(lengths->text(), u"100; 150,25"_s);
        lengths->setText(u"150,5; 300"_s);
        QCOMPARE(editor.profile().ballbar.nominalLengthsMm, (QList<double>{150.5, 300}));
    }
};

QTEST_MAIN(TestNumberList)
#include "tst_numberlist.moc"
