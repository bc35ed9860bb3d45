#pragma once

// Acceptance limits of a machine's circular test (issue 11, "Tolerances"): a value type a machine
// profile holds. The verdict of a test against them is solver::judge (solver/Tolerances.h).

#include <array>
#include <optional>
#include <string>

namespace hc::model {

/// Limits of a machine profile; each empty until a user sets it. Backlash is per machine axis in
/// the axis's unit (µm, arcsec for an angular axis); lag is the magnitude of the relative servo
/// lag; cyclic is the amplitude of any linear axis's cyclic error.
struct Tolerances {
    std::optional<double> G_um;
    std::optional<double> G_bidirectional_um;
    std::optional<double> H_um;
    std::array<std::optional<double>, 5> backlash;
    std::array<std::optional<double>, 5> lagMs;
    std::optional<double> cyclicUm;

    bool operator==(const Tolerances&) const = default;
    bool empty() const;
    /// Empty when every set limit is a positive finite number, else what is wrong.
    std::string validate() const;
};

} // namespace hc::model
