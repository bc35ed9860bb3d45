#pragma once

#include "model/ErrorParameters.h"

#include <QString>

namespace hc::ui {

/// What an error parameter means, in the window's language (model/ keeps the English text; the
/// ui translates it under the context "hc::model::ErrorParameters").
QString parameterMeaning(const model::ParameterInfo& info);
/// Whether every meaning of the catalogue has an entry for the translation (a test guard).
bool everyParameterMeaningTranslatable();

} // namespace hc::ui
