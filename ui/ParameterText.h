#pragma once

#include "model/ErrorParameters.h"

#include <QCoreApplication>
#include <QString>

namespace hc::ui {

/// What an error parameter means, in the window's language (model/ keeps the English text; the
/// ui translates it under the context "hc::model::ErrorParameters").
QString parameterMeaning(const model::ParameterInfo& info);
/// Whether every meaning of the catalogue has an entry for the translation (a test guard).
bool everyParameterMeaningTranslatable();

/// The translation context of the determination flags ("hc::ui::ParameterDetermination").
struct ParameterDetermination {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::ParameterDetermination)
};

/// How well the data determine an estimate (issue 12): poorly when its 1σ exceeds
/// poorSigmaLimit() (the data barely constrain it), or when |estimate| < 2σ (it is not told
/// apart from zero).
enum class Determination { Good, SigmaHigh, NotSignificant };
/// The 1σ above which an estimate is poorly determined whatever its size: 100 µm, 30 arcsec
/// (tenfold what a ball-bar calibration of this machine gives the well-determined parameters).
inline constexpr double poorSigmaLimit(model::ParameterUnit unit)
{
    return unit == model::ParameterUnit::Arcsec ? 30.0 : 100.0;
}
Determination determination(double estimate, double sigma, model::ParameterUnit unit);
/// The flag of a poorly determined estimate, in the window's language; empty when good.
QString determinationText(Determination determination, model::ParameterUnit unit);

} // namespace hc::ui
