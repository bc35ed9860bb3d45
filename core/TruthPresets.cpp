#include "core/TruthPresets.h"

#include <random>

namespace hc::core {

model::ErrorParameters truthPresetErrors(TruthPreset preset, std::uint64_t seed, const solver::ErrorBounds& bounds)
{
    switch (preset) {
    case TruthPreset::Paper:
        return solver::paperErrors(seed, bounds);
    case TruthPreset::Random: {
        std::mt19937_64 rng(seed);
        return solver::randomErrors(rng, bounds);
    }
    case TruthPreset::Nominal:
        break;
    }
    return {};
}

} // namespace hc::core
