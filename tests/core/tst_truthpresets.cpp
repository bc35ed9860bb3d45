#include "core/TruthPresets.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

using namespace hc;
using core::TruthPreset;

namespace {

/// The paper's Table 4, "Assumed" values in parentheses (arcsec for angles, µm for lengths),
/// typed from the table by parameter name, independently of the solver's own constant.
const std::pair<const char*, double> kTable4Assumed[] = {
    {"u1y", 22.5065},  {"u1z", -13.4431}, {"dy1", -16.1867}, {"dz1", -4.7147},  {"dth1", 5.7716},
    {"u2x", 5.3421},   {"u2z", -0.7009},  {"dx2", 21.7735},  {"dz2", 20.8452},  {"dth2", 14.5969},
    {"u3x", 19.5649},  {"u3y", 13.1048},  {"dt3", 15.6583},
    {"u4x", -2.1766},  {"u4y", -24.0748}, {"dx4", -4.4865},  {"dy4", 19.6825},  {"dth4", 21.0906},
    {"u5x", 16.0704},  {"u5z", -2.7648},  {"dx5", -22.1054}, {"dz5", -7.3566},  {"dth5", 11.9104},
    {"dcx", -15.5173}, {"dcy", -15.3284}, {"dcz", 9.1112},
};

bool isAngle(int index) { return model::parameterCatalogue()[std::size_t(index)].unit == model::ParameterUnit::Arcsec; }

double boundOf(int index, const solver::ErrorBounds& bounds) { return isAngle(index) ? bounds.angleArcsec : bounds.lengthUm; }

} // namespace

class TestTruthPresets final : public QObject {
    Q_OBJECT
private slots:
    void paperIsTable4()
    {
        const auto errors = core::truthPresetErrors(TruthPreset::Paper, 7);
        static_assert(std::size(kTable4Assumed) == model::kStage1Count);
        for (const auto& [name, value] : kTable4Assumed) {
            const auto index = model::parameterIndex(name);
            QVERIFY2(index.has_value(), name);
            QCOMPARE(errors.at(*index), value);
        }
        // Table 4 leaves the legs out: drawn within ±25 µm, not all zero.
        double largest = 0;
        for (double leg : errors.legs) {
            QVERIFY(std::abs(leg) <= 25.0);
            largest = std::max(largest, std::abs(leg));
        }
        QVERIFY(largest > 1.0);
    }

    void sameSeedSameErrors_data()
    {
        QTest::addColumn<int>("preset");
        QTest::newRow("paper") << int(TruthPreset::Paper);
        QTest::newRow("random") << int(TruthPreset::Random);
    }
    void sameSeedSameErrors()
    {
        QFETCH(int, preset);
        const auto p = TruthPreset(preset);
        QCOMPARE(core::truthPresetErrors(p, 42), core::truthPresetErrors(p, 42));
        QVERIFY(core::truthPresetErrors(p, 42) != core::truthPresetErrors(p, 43));
        // Only the legs are drawn for the paper preset; everything for the random one.
        const auto a = core::truthPresetErrors(p, 42), b = core::truthPresetErrors(p, 43);
        QVERIFY(a.legs != b.legs);
        QCOMPARE(a.serial == b.serial, p == TruthPreset::Paper);
    }

    void boundsRespected_data()
    {
        QTest::addColumn<double>("angleArcsec");
        QTest::addColumn<double>("lengthUm");
        QTest::newRow("paper's ±25″, ±25 µm") << 25.0 << 25.0;
        QTest::newRow("tight angles") << 2.0 << 40.0;
        QTest::newRow("tight lengths") << 60.0 << 0.5;
    }
    void boundsRespected()
    {
        QFETCH(double, angleArcsec);
        QFETCH(double, lengthUm);
        const solver::ErrorBounds bounds{angleArcsec, lengthUm};
        double largestAngle = 0, largestLength = 0;
        for (std::uint64_t seed = 1; seed <= 50; ++seed) {
            const auto random = core::truthPresetErrors(TruthPreset::Random, seed, bounds);
            for (int i = 0; i < model::kParameterCount; ++i) {
                QVERIFY2(std::abs(random.at(i)) <= boundOf(i, bounds), qPrintable(QString::number(i)));
                double& largest = isAngle(i) ? largestAngle : largestLength;
                largest = std::max(largest, std::abs(random.at(i)));
            }
            const auto paper = core::truthPresetErrors(TruthPreset::Paper, seed, bounds);
            for (double leg : paper.legs)
                QVERIFY(std::abs(leg) <= lengthUm);
        }
        // The bounds are used, not merely respected: some error comes close to each.
        QVERIFY(largestAngle > 0.9 * angleArcsec);
        QVERIFY(largestLength > 0.9 * lengthUm);
    }

    void nominalHasNoErrors()
    {
        QCOMPARE(core::truthPresetErrors(TruthPreset::Nominal, 9), model::ErrorParameters{});
    }
};

QTEST_GUILESS_MAIN(TestTruthPresets)
#include "tst_truthpresets.moc"
