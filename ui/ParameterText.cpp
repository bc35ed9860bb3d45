#include "ui/ParameterText.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

#include <algorithm>
#include <array>
#include <string_view>

namespace hc::ui {

namespace {

// The catalogue's meanings as literals, so that lupdate puts them into the translation; they
// must stay equal to model/ErrorParameters.cpp (tst_language checks every one).
constexpr std::array kMeanings{
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 1 (θ1) axis towards y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 1 (θ1) axis towards z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 1 axis location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 1 axis location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 1 encoder zero offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 2 (θ2) axis towards x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 2 (θ2) axis towards z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 2 axis location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 2 axis location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 2 encoder zero offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of the central prismatic axis (t3) towards x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of the central prismatic axis (t3) towards y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "central linear encoder zero offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 4 (θ4) axis towards x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 4 (θ4) axis towards y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 4 axis location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 4 axis location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 4 encoder zero offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 5 (θ5) axis towards x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "tilt of joint 5 (θ5) axis towards z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 5 axis location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 5 axis location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "joint 5 encoder zero offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "ball-bar centre offset along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "ball-bar centre offset along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "ball-bar centre offset along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 base joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 base joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 base joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 platform joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 platform joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 1 platform joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 base joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 base joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 base joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 platform joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 platform joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 2 platform joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 base joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 base joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 base joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 platform joint location error along x"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 platform joint location error along y"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "leg 3 platform joint location error along z"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "actuator 1 length offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "actuator 2 length offset"),
    QT_TRANSLATE_NOOP("hc::model::ErrorParameters", "actuator 3 length offset"),
};

} // namespace

QString parameterMeaning(const model::ParameterInfo& info)
{
    const std::string text(info.meaning);
    return QCoreApplication::translate("hc::model::ErrorParameters", text.c_str());
}

bool everyParameterMeaningTranslatable()
{
    return std::ranges::all_of(model::parameterCatalogue(), [](const model::ParameterInfo& info) {
        return std::ranges::any_of(kMeanings, [&](const char* m) { return std::string_view(m) == info.meaning; });
    });
}

Determination determination(double estimate, double sigma, model::ParameterUnit unit)
{
    if (sigma > poorSigmaLimit(unit))
        return Determination::SigmaHigh;
    if (std::abs(estimate) < 2 * sigma)
        return Determination::NotSignificant;
    return Determination::Good;
}

QString determinationText(Determination determination, model::ParameterUnit unit)
{
    switch (determination) {
    case Determination::Good:
        return {};
    case Determination::SigmaHigh:
        return ParameterDetermination::tr("poorly determined: 1σ above %1 %2")
            .arg(QLocale().toString(poorSigmaLimit(unit), 'g', 3),
                 unit == model::ParameterUnit::Arcsec ? ParameterDetermination::tr("arcsec") : ParameterDetermination::tr("µm"));
    case Determination::NotSignificant:
        return ParameterDetermination::tr("poorly determined: |estimate| < 2σ");
    }
    return {};
}

} // namespace hc::ui
