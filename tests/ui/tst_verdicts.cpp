// Tolerances in the window (issue 11): the verdict table of the circular-test viewer (pass /
// FAIL / unknown with the margin, coloured and in words), the Verdict column of the circular-test
// list, the PDF with verdicts, and the profile editor's limit fields (empty = no limit, the
// window's decimal comma, refusals next to the field).

#include "solver/CircularTest.h"
#include "ui/CircularReportViewer.h"
#include "ui/ProfileEditor.h"
#include "ui/VerdictModel.h"
#include "ui/records/CircularTestsPage.h"

#include <QAbstractItemModelTester>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

storage::CircularTestRecord simulatedTest(const QString& label)
{
    const model::Machine truth{model::MachineGeometry{}, solver::paperErrors(1)};
    solver::CircleOptions o;
    o.feedMmPerMin = 1000;
    o.axisErrors.backlash << 3, -2, 4, 0, 0;
    o.noiseUm = 0.2;
    const auto sim = solver::simulateCircle(truth, nullptr, o);
    if (!sim)
        qFatal("%s", sim.error().message.c_str());
    storage::CircularTestRecord r;
    r.label = label;
    r.profileId = 7;
    r.mode = u"actuators"_s;
    r.trace = sim->trace;
    return r;
}

int rowOf(const ui::VerdictModel& model, const QString& name)
{
    for (int r = 0; r < model.rowCount(); ++r)
        if (model.rowName(r) == name)
            return r;
    return -1;
}

} // namespace

class TestVerdicts final : public QObject {
    Q_OBJECT
private slots:
    void init() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
    void cleanup() { QLocale::setDefault(QLocale::c()); }

    void noLimitNoVerdict()
    {
        ui::CircularReportViewer viewer;
        storage::MachineProfile profile;
        viewer.setProfileLookup([profile](qint64) { return std::optional(profile); });
        QVERIFY(viewer.setTests({simulatedTest(u"before"_s)}));
        QVERIFY(!viewer.verdictModel()->hasVerdicts());
        QCOMPARE(viewer.verdictModel()->rowCount(), 0);
        QVERIFY(viewer.verdictTable()->isHidden());
    }

    void passFailUnknownWithMargin()
    {
        const storage::CircularTestRecord test = simulatedTest(u"before"_s);
        const auto analysis = solver::analyseTrace(test.trace);
        QVERIFY(analysis);
        storage::MachineProfile profile;
        profile.tolerances.G_um = analysis->G_um / 2;         // fails by half of G
        profile.tolerances.backlash[1] = 5;                   // d2 has 2 µm: passes by about 3
        profile.tolerances.backlash[3] = 10;                  // θ4 is not seen on this circle
        ui::CircularReportViewer viewer;
        QAbstractItemModelTester tester(viewer.verdictModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        qint64 asked = 0;
        viewer.setProfileLookup([&](qint64 id) {
            asked = id;
            return std::optional(profile);
        });
        QVERIFY(viewer.setTests({test}));
        QCOMPARE(asked, 7); // the test's own profile
        const ui::VerdictModel& m = *viewer.verdictModel();
        QVERIFY(m.hasVerdicts());
        QVERIFY(!viewer.verdictTable()->isHidden());
        QCOMPARE(m.rowCount(), 4); // overall + three limits
        QCOMPARE(m.columnCount(), 1);
        QCOMPARE(m.cellState(0, 0), solver::VerdictState::Fail);
        QVERIFY2(m.cellText(0, 0).startsWith(u"FAIL (1 of 3"_s), qPrintable(m.cellText(0, 0)));

        const int g = rowOf(m, u"G"_s);
        QVERIFY(g > 0);
        QCOMPARE(m.cellState(g, 0), solver::VerdictState::Fail);
        const QString over = QLocale().toString(analysis->G_um / 2, 'f', 2);
        QCOMPARE(m.cellText(g, 0), u"FAIL, %1 µm over"_s.arg(over));
        // Colour and words: the background says the same as the text.
        QCOMPARE(m.data(m.index(g, 0), Qt::BackgroundRole).value<QColor>(), ui::verdictColour(solver::VerdictState::Fail));
        QVERIFY(m.data(m.index(g, 0), Qt::ToolTipRole).toString().contains(u"limit"_s));

        const int d2 = rowOf(m, u"Backlash of d2"_s);
        QVERIFY(d2 > 0);
        QCOMPARE(m.cellState(d2, 0), solver::VerdictState::Pass);
        QVERIFY2(m.cellText(d2, 0).startsWith(u"pass, margin 2."_s) || m.cellText(d2, 0).startsWith(u"pass, margin 3."_s),
                 qPrintable(m.cellText(d2, 0)));
        QVERIFY(m.cellText(d2, 0).endsWith(u" µm"_s));
        QCOMPARE(m.data(m.index(d2, 0), Qt::BackgroundRole).value<QColor>(), ui::verdictColour(solver::VerdictState::Pass));

        const int theta4 = rowOf(m, u"Backlash of θ4"_s);
        QVERIFY(theta4 > 0);
        QCOMPARE(m.cellState(theta4, 0), solver::VerdictState::Unknown);
        QVERIFY2(m.cellText(theta4, 0).startsWith(u"unknown: no reversal"_s), qPrintable(m.cellText(theta4, 0)));
        QVERIFY(m.data(m.index(theta4, 0), Qt::ToolTipRole).toString().contains(u"arcsec"_s));

        // Every limit met but one not seen: unknown overall.
        profile.tolerances.G_um = analysis->G_um * 2;
        QVERIFY(viewer.setTests({test}));
        QCOMPARE(viewer.verdictModel()->cellState(0, 0), solver::VerdictState::Unknown);
        profile.tolerances.backlash[3].reset();
        QVERIFY(viewer.setTests({test}));
        QCOMPARE(viewer.verdictModel()->cellState(0, 0), solver::VerdictState::Pass);
        QVERIFY2(viewer.verdictModel()->cellText(0, 0).startsWith(u"pass (closest: "_s), qPrintable(viewer.verdictModel()->cellText(0, 0)));

        // The PDF carries the verdicts.
        QTemporaryDir dir;
        const QString pdf = dir.filePath(u"r.pdf"_s);
        QVERIFY(viewer.exportPdf(pdf));
        QVERIFY(QFile(pdf).size() > 1000);
    }

    void profileScrewPitchDiagnoses()
    {
        // The profile's pitch is the one the viewer diagnoses a trace with that does not name its own.
        storage::CircularTestRecord test = simulatedTest(u"t"_s);
        storage::MachineProfile profile;
        profile.screwPitchMm = 4;
        const auto entry = ui::makeReportEntry(test, &profile);
        QVERIFY(entry && entry->diagnostics);
        QCOMPARE(entry->diagnostics->pitchMm, 4.0);
        QCOMPARE(entry->verdict.overall, solver::VerdictState::None);
        test.trace.notes.emplace_back("pitch_mm", "8");
        QCOMPARE(ui::makeReportEntry(test, &profile)->diagnostics->pitchMm, 8.0);
    }

    void listVerdict()
    {
        storage::CircularTestRecord t;
        t.figures.G_um = 6;
        t.figures.G_bidirectional_um = 7;
        t.figures.hysteresis_um = 1;
        storage::MachineProfile p;
        QVERIFY(ui::CircularTestsPage::listVerdict(t, p).isEmpty());
        p.tolerances.G_um = 8;
        QCOMPARE(ui::CircularTestsPage::listVerdict(t, p), u"pass (closest: G, margin 2.00 µm)"_s);
        p.tolerances.H_um = 0.5;
        QCOMPARE(ui::CircularTestsPage::listVerdict(t, p), u"FAIL (1 of 2 figures over the limit)"_s);
        p.tolerances.backlash[0] = 2;
        QVERIFY(ui::CircularTestsPage::listVerdict(t, p).endsWith(u"; axes: open the test"_s));
        p.tolerances = {};
        p.tolerances.lagMs[1] = 1;
        QCOMPARE(ui::CircularTestsPage::listVerdict(t, p), u"axes: open the test"_s);

        ui::CircularTestsPage page;
        page.setMachineProfiles([p](qint64) { return std::optional(p); });
        storage::CircularTestRecord other = t;
        other.id = 2;
        page.model()->setRecords({t, other});
        int column = -1;
        for (int c = 0; c < page.model()->columnCount(); ++c)
            if (page.model()->headerData(c, Qt::Horizontal).toString() == u"Verdict"_s)
                column = c;
        QVERIFY(column >= 0);
        QCOMPARE(page.model()->data(page.model()->index(0, column)).toString(), u"axes: open the test"_s);
        page.setMachineProfiles([](qint64) { return std::optional(storage::MachineProfile{}); });
        QCOMPARE(page.model()->data(page.model()->index(1, column)).toString(), u"no limit"_s);
    }

    void editorLimitFields()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        ui::ProfileEditor editor;
        storage::MachineProfile p;
        p.name = u"M"_s;
        p.tolerances.G_um = 12.5;
        p.tolerances.backlash[3] = 20;
        p.screwPitchMm = 5.08;
        editor.setProfile(p);
        namespace F = ui::ProfileField;
        const QString g = QString::fromLatin1(F::LimitG), backlash = QString::fromLatin1(F::LimitBacklash);
        QCOMPARE(editor.limitEdit(g)->text(), u"12,5"_s);
        QCOMPARE(editor.limitEdit(backlash, 3)->text(), u"20"_s);
        QVERIFY(editor.limitEdit(backlash, 0)->text().isEmpty());
        QCOMPARE(editor.field(QString::fromLatin1(F::ScrewPitch))->value(), 5.08);
        QCOMPARE(editor.profile().tolerances, p.tolerances);
        QVERIFY(editor.isValid());

        editor.limitEdit(QString::fromLatin1(F::LimitLag), 1)->setText(u"0,75"_s);
        editor.limitEdit(g)->clear(); // empty: no limit
        QVERIFY(editor.isValid());
        QCOMPARE(editor.profile().tolerances.lagMs[1], std::optional(0.75));
        QVERIFY(!editor.profile().tolerances.G_um);
        QVERIFY(editor.isModified());

        for (const QString& bad : {u"abc"_s, u"-1"_s, u"0"_s, u"1;2"_s}) {
            editor.limitEdit(QString::fromLatin1(F::LimitH))->setText(bad);
            QVERIFY2(!editor.isValid(), qPrintable(bad));
            QVERIFY2(editor.message(QString::fromLatin1(F::LimitH)).contains(u"2,5"_s), qPrintable(editor.message(QString::fromLatin1(F::LimitH))));
            QVERIFY(!editor.saveButton()->isEnabled());
        }
        editor.limitEdit(QString::fromLatin1(F::LimitH))->setText(u" "_s);
        QVERIFY(editor.isValid());
        QVERIFY(editor.message(QString::fromLatin1(F::LimitH)).isEmpty());
        editor.field(QString::fromLatin1(F::ScrewPitch))->setValue(0);
        QVERIFY(!editor.isValid());
        QVERIFY(!editor.message(QString::fromLatin1(F::ScrewPitch)).isEmpty());
    }
};

QTEST_MAIN(TestVerdicts)
#include "tst_verdicts.moc"
