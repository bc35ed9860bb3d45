#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>

namespace hc::model {

bool Tolerances::empty() const
{
    const auto set = [](const std::optional<double>& o) { return o.has_value(); };
    return !G_um && !G_bidirectional_um && !H_um && !cyclicUm && std::none_of(backlash.begin(), backlash.end(), set) &&
           std::none_of(lagMs.begin(), lagMs.end(), set);
}

std::string Tolerances::validate() const
{
    const auto bad = [](const std::optional<double>& o) { return o && !(std::isfinite(*o) && *o > 0); };
    if (bad(G_um))
        return "the G limit must be a positive number of µm";
    if (bad(G_bidirectional_um))
        return "the G(b) limit must be a positive number of µm";
    if (bad(H_um))
        return "the H limit must be a positive number of µm";
    if (bad(cyclicUm))
        return "the cyclic-error limit must be a positive number of µm";
    for (std::size_t a = 0; a < 5; ++a) {
        if (bad(backlash[a]))
            return "the backlash limit of axis " + std::to_string(a + 1) + " must be positive";
        if (bad(lagMs[a]))
            return "the lag limit of axis " + std::to_string(a + 1) + " must be a positive number of ms";
    }
    return {};
}

} // namespace hc::model
