#include "ui/PolarDeviationPlot.h"

#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

#include <cmath>
#include <numbers>

using namespace Qt::Literals::StringLiterals;
using hc::ui::PolarDeviationPlot;
using hc::ui::PolarSeries;

namespace {

/// A trace whose centre is off by (ox, oy) µm plus a two-lobe form error of `lobeUm`.
hc::model::CircularTrace offsetTrace(double ox, double oy, double lobeUm)
{
    hc::model::CircularTrace trace;
    trace.radius = 150;
    for (auto dir : {hc::model::Direction::Ccw, hc::model::Direction::Cw}) {
        for (int k = 0; k < 360; ++k) {
            const double a = k * std::numbers::pi / 180.0;
            const double dev = ox * std::cos(a) + oy * std::sin(a) + lobeUm * std::cos(2 * a) +
                               (dir == hc::model::Direction::Cw ? 0.5 : 0.0);
            trace.samples.push_back({double(k), dev, dir});
        }
    }
    return trace;
}

} // namespace

class TestPolarPlot final : public QObject {
    Q_OBJECT
private slots:
    void niceScale_data()
    {
        QTest::addColumn<double>("maxAbs");
        QTest::addColumn<double>("expected");
        QTest::newRow("3.4 um") << 3.4 << 1.0;
        QTest::newRow("6 um") << 6.0 << 2.0;
        QTest::newRow("12 um") << 12.0 << 5.0;
        QTest::newRow("30 um") << 30.0 << 10.0;
        QTest::newRow("0.3 um") << 0.3 << 0.1;
    }
    void niceScale()
    {
        QFETCH(double, maxAbs);
        QFETCH(double, expected);
        QCOMPARE(hc::ui::niceMicronsPerDivision(maxAbs), expected);
        QVERIFY(4 * hc::ui::niceMicronsPerDivision(maxAbs) >= maxAbs);
    }

    void centreRemovalIsExact()
    {
        // A pure centre offset disappears completely when the offset is removed.
        const auto trace = offsetTrace(8.0, -5.0, 0.0);
        for (const auto& s : trace.samples) {
            const double d = hc::ui::deviationAbout(s.angleDeg, s.deviationUm, trace.radius, Eigen::Vector2d(8.0, -5.0));
            QVERIFY2(std::abs(d - (s.direction == hc::model::Direction::Cw ? 0.5 : 0.0)) < 1e-3, qPrintable(QString::number(d)));
        }
    }

    void radiusErrorIsRemovedWithTheCentre()
    {
        // A trace 60 µm inside the nominal circle with a ±3 µm two-lobe form error: with the
        // least-squares circle removed the curve spans the form error alone (G = 6 µm).
        hc::model::CircularTrace trace = offsetTrace(0, 0, 3.0);
        for (auto& sample : trace.samples)
            sample.deviationUm -= sample.direction == hc::model::Direction::Cw ? 60.5 : 60.0;
        PolarDeviationPlot plot;
        PolarSeries series{u"Before"_s, trace, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), -60.0, -60.0, {}};
        plot.setSeries({series});
        const QList<double> ccw = plot.curveValues(0);
        QVERIFY(!ccw.isEmpty());
        const auto [lo, hi] = std::minmax_element(ccw.begin(), ccw.end());
        QVERIFY2(std::abs(*hi - 3.0) < 1e-6 && std::abs(*lo + 3.0) < 1e-6, qPrintable(u"%1 … %2"_s.arg(*lo).arg(*hi)));
        plot.setCentreRemoved(false);
        const QList<double> raw = plot.curveValues(0);
        QVERIFY(*std::max_element(raw.begin(), raw.end()) < -50.0);
    }

    void beforeAfterCurvesAndToggle()
    {
        PolarDeviationPlot plot;
        QSignalSpy spy(&plot, &PolarDeviationPlot::replotted);
        PolarSeries before{tr("Before"), offsetTrace(8.0, -5.0, 6.0), Eigen::Vector2d(8.0, -5.0), Eigen::Vector2d(8.0, -5.0), {}, {}, {}};
        PolarSeries after{tr("After"), offsetTrace(0.5, 0.2, 0.8), Eigen::Vector2d(0.5, 0.2), Eigen::Vector2d(0.5, 0.2), {}, {}, {}};
        plot.setSeries({before, after});
        QCOMPARE(plot.curveCount(), 4);
        QCOMPARE(plot.curveNames().at(0), u"Before · CCW"_s);
        QCOMPARE(plot.curveNames().at(3), u"After · CW"_s);
        // Centre removed: only the 6 µm lobe remains, so the scale is 2 µm/div.
        QCOMPARE(plot.micronsPerDivision(), 2.0);
        QVERIFY(plot.scaleText().contains(u"2 µm/div"_s));
        double maxRemoved = 0;
        for (double v : plot.curveValues(0))
            maxRemoved = std::max(maxRemoved, std::abs(v));
        QVERIFY(maxRemoved < 6.1);
        plot.setCentreRemoved(false);
        double maxRaw = 0;
        for (double v : plot.curveValues(0))
            maxRaw = std::max(maxRaw, std::abs(v));
        QVERIFY(maxRaw > 12.0);
        QCOMPARE(plot.micronsPerDivision(), 5.0);
        QVERIFY(spy.count() >= 2);
        plot.setCentreRemoved(true);
        if (qEnvironmentVariableIsSet("HYBRIDCAL_TEST_OUT"))
            plot.savePng(qEnvironmentVariable("HYBRIDCAL_TEST_OUT") + u"/polar-before-after.png"_s, 900, 800);
        plot.setMicronsPerDivision(10.0);
        QCOMPARE(plot.micronsPerDivision(), 10.0);
    }

    void dataBeyondAFixedScaleAreMarked()
    {
        PolarDeviationPlot plot;
        plot.setCentreRemoved(false); // raw deviations: |dev| ≤ 1.5 µm
        auto trace = offsetTrace(0, 0, 1.0);
        plot.setSeries({PolarSeries{u"Before"_s, trace, {}, {}, {}, {}, {}}});
        QCOMPARE(plot.clippedCount(), 0); // the automatic scale holds the data
        QVERIFY(!plot.scaleText().contains(u"beyond"_s));
        const int legend = plot.legendItemCount();
        // A fixed scale of ±4 µm (1 µm/div) and one sample at +26 µm.
        plot.setMicronsPerDivision(1.0);
        QCOMPARE(plot.clippedCount(), 0);
        trace.samples[120].deviationUm += 25.0;
        plot.setSeries({PolarSeries{u"Before"_s, trace, {}, {}, {}, {}, {}}});
        QCOMPARE(plot.clippedCount(), 1);
        // (sample 120 of the CCW run: −0.5 + 25 µm)
        QVERIFY2(plot.scaleText().contains(u"One sample beyond the ±4 µm scale (24.5 µm)"_s), qPrintable(plot.scaleText()));
        trace.samples[300].deviationUm -= 40.0;
        plot.setSeries({PolarSeries{u"Before"_s, trace, {}, {}, {}, {}, {}}});
        QCOMPARE(plot.clippedCount(), 2);
        QVERIFY2(plot.scaleText().contains(u"2 samples beyond the ±4 µm scale (up to 40.5 µm)"_s), qPrintable(plot.scaleText()));
        QVERIFY(plot.legendItemCount() > legend); // the clip marker is in the legend
        // A scale that holds everything: no marker, no note.
        plot.setMicronsPerDivision(20.0);
        QCOMPARE(plot.clippedCount(), 0);
        QVERIFY(!plot.scaleText().contains(u"beyond"_s));
        QCOMPARE(plot.legendItemCount(), legend);
    }

    void pngHasCurveColours()
    {
        PolarDeviationPlot plot;
        plot.setSeries({PolarSeries{u"Before"_s, offsetTrace(0, 0, 6.0), {}, {}, {}, {}, {}}});
        QTemporaryDir dir;
        const QString path = dir.filePath(u"polar.png"_s);
        QVERIFY(plot.savePng(path, 600, 500));
        QImage image(path);
        QCOMPARE(image.width(), 600);
        // The "before" red must appear: the curve was actually drawn.
        int red = 0;
        const QColor want = PolarDeviationPlot::paletteColour(0);
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                if (std::abs(c.red() - want.red()) < 30 && std::abs(c.green() - want.green()) < 30 && std::abs(c.blue() - want.blue()) < 30)
                    ++red;
            }
        QVERIFY2(red > 300, qPrintable(QString::number(red)));
    }
};

QTEST_MAIN(TestPolarPlot)
#include "tst_polarplot.moc"
