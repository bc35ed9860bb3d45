// Tolerances: no limit, no verdict; pass / fail with the margin per figure; a limit on a figure
// the test cannot see is "unknown" with the diagnostic's reason; the overall verdict and the
// closest margin.

#include "solver/Tolerances.h"

#include <QTest>

using namespace hc;
using namespace hc::solver;

namespace {

CircularAnalysis figures()
{
    CircularAnalysis a;
    a.directions.resize(2);
    a.G_um = 5.0;
    a.G_bidirectional_um = 6.0;
    a.hysteresis_um = 1.5;
    return a;
}

TraceDiagnostics diagnostics()
{
    TraceDiagnostics d;
    const char* names[] = {"d1", "d2", "d3", "θ4", "θ5"};
    for (std::size_t i = 0; i < 5; ++i) {
        d.axes[i].name = names[i];
        d.axes[i].cyclicApplies = i < 3;
        d.axes[i].backlash = {0.5 * double(i + 1), 0.01, {}};
        d.axes[i].lagMs = {-0.2, 0.01, {}};
        d.axes[i].cyclicUm = i < 3 ? DiagnosticFigure{0.3, 0.02, {}} : DiagnosticFigure::null("no cyclic error");
    }
    d.axes[4].backlash = DiagnosticFigure::null("no reversal of θ5");
    return d;
}

} // namespace

class TestTolerances final : public QObject {
    Q_OBJECT
private slots:
    void noLimitNoVerdict()
    {
        const Tolerances none;
        QVERIFY(none.empty());
        QVERIFY(none.validate().empty());
        const auto d = diagnostics();
        const TestVerdict v = judge(none, figures(), &d);
        QCOMPARE(v.overall, VerdictState::None);
        QVERIFY(v.figures.empty());
        QVERIFY(!v.smallestMargin);
    }

    void passAndFailWithMargin()
    {
        Tolerances t;
        t.G_um = 8.0;
        t.G_bidirectional_um = 5.0;
        QVERIFY(!t.empty());
        const TestVerdict v = judge(t, figures(), nullptr);
        QCOMPARE(v.figures.size(), std::size_t(2));
        QCOMPARE(v.figures[0].figure, std::string("G"));
        QCOMPARE(v.figures[0].state, VerdictState::Pass);
        QCOMPARE(*v.figures[0].margin, 3.0);
        QCOMPARE(v.figures[1].state, VerdictState::Fail);
        QCOMPARE(*v.figures[1].margin, -1.0);
        QCOMPARE(v.overall, VerdictState::Fail);
        QCOMPARE(*v.smallestMargin, -1.0);
        t.G_bidirectional_um = 6.0; // on the limit passes
        QCOMPARE(judge(t, figures(), nullptr).overall, VerdictState::Pass);
        QCOMPARE(*judge(t, figures(), nullptr).smallestMargin, 0.0);
    }

    void closestCallIsRelativeToTheLimit()
    {
        // Margins in µm and ms are not comparable: the closest call is the smallest margin as a
        // fraction of its limit. G: 1 µm of a 6 µm limit (17 %); lag: 0.8 ms of 1 ms (80 %).
        Tolerances t;
        t.G_um = 6.0;
        t.lagMs[1] = 1.0;
        const auto d = diagnostics();
        const TestVerdict v = judge(t, figures(), &d);
        QCOMPARE(v.overall, VerdictState::Pass);
        QCOMPARE(v.closestFigure, std::string("G"));
        QCOMPARE(*v.smallestMargin, 1.0);
        t.lagMs[1] = 0.21; // 0.01 ms of 0.21 ms (5 %) is now the closest
        const TestVerdict w = judge(t, figures(), &d);
        QCOMPARE(w.closestFigure, std::string("lag of d2"));
        QVERIFY(std::abs(*w.smallestMargin - 0.01) < 1e-12);
    }

    void axisLimitsUseTheDiagnostics()
    {
        Tolerances t;
        t.backlash[1] = 0.8;  // d2: 1.0 µm → fail by 0.2
        t.lagMs[2] = 0.25;    // |−0.2| → pass by 0.05
        t.cyclicUm = 0.35;    // d1..d3: 0.3 → pass
        const auto d = diagnostics();
        const TestVerdict v = judge(t, figures(), &d);
        QCOMPARE(v.figures.size(), std::size_t(5));
        QCOMPARE(v.figures[0].figure, std::string("backlash of d2"));
        QCOMPARE(v.figures[0].state, VerdictState::Fail);
        QVERIFY(std::abs(*v.figures[0].margin + 0.2) < 1e-12);
        QCOMPARE(v.figures[1].figure, std::string("lag of d3"));
        QCOMPARE(*v.figures[1].value, 0.2); // the magnitude is compared
        QCOMPARE(v.figures[1].state, VerdictState::Pass);
        QCOMPARE(v.figures[4].figure, std::string("cyclic error of d3"));
        QCOMPARE(v.overall, VerdictState::Fail);
    }

    void unseenFiguresAreUnknownWithTheReason()
    {
        Tolerances t;
        t.backlash[4] = 10;
        t.G_um = 100;
        const auto d = diagnostics();
        TestVerdict v = judge(t, figures(), &d);
        QCOMPARE(v.figures.size(), std::size_t(2));
        QCOMPARE(v.figures[1].state, VerdictState::Unknown);
        QCOMPARE(v.figures[1].reason, std::string("no reversal of θ5"));
        QVERIFY(!v.figures[1].margin);
        QCOMPARE(v.overall, VerdictState::Unknown);
        QCOMPARE(*v.smallestMargin, 95.0);
        // Without diagnostics an axis limit cannot be judged.
        v = judge(t, figures(), nullptr);
        QCOMPARE(v.figures[1].state, VerdictState::Unknown);
        QCOMPARE(v.figures[1].reason, std::string("not diagnosed"));
        // H needs both directions.
        Tolerances h;
        h.H_um = 2;
        CircularAnalysis one = figures();
        one.directions.resize(1);
        QCOMPARE(judge(h, one, nullptr).figures[0].state, VerdictState::Unknown);
        QCOMPARE(judge(h, figures(), nullptr).figures[0].state, VerdictState::Pass);
    }

    void invalidLimitsAreNamed()
    {
        Tolerances t;
        t.H_um = 0;
        QVERIFY(t.validate().find("H") != std::string::npos);
        t = {};
        t.lagMs[3] = -1;
        QVERIFY(t.validate().find("axis 4") != std::string::npos);
        t = {};
        t.cyclicUm = std::numeric_limits<double>::infinity();
        QVERIFY(!t.validate().empty());
        QCOMPARE(std::string(verdictName(VerdictState::Fail)), std::string("fail"));
    }
};

QTEST_GUILESS_MAIN(TestTolerances)
#include "tst_tolerances.moc"
