#pragma once

// The virtual prototype's "true" machine errors, chosen by name: the command line's
// `simulate --errors paper|random` and the wizard's Acquire page draw them the same way.

#include "model/ErrorParameters.h"
#include "solver/Prototype.h"

#include <cstdint>

namespace hc::core {

enum class TruthPreset {
    Nominal, ///< no errors: the nominal machine
    Paper,   ///< the paper's Table 4 "assumed" serial and centre errors, legs drawn from the seed
    Random,  ///< all 47 errors uniform within the bounds, drawn from the seed
};

/// The true errors of a virtual prototype. The same preset, seed and bounds always give the
/// same errors.
model::ErrorParameters truthPresetErrors(TruthPreset preset, std::uint64_t seed, const solver::ErrorBounds& bounds = {});

} // namespace hc::core
