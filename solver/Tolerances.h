#pragma once

// Acceptance limits of a machine's circular test (issue 11, "Tolerances") and the verdict of a
// test against them: pass / fail with the margin, per figure. No limit set: no verdict.

#include "solver/CircularAnalysis.h"
#include "solver/Diagnostics.h"
#include "model/Tolerances.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hc::solver {

using model::Tolerances;

enum class VerdictState {
    None,    ///< no limit for this figure
    Pass,    ///< |value| ≤ limit
    Fail,    ///< |value| > limit
    Unknown, ///< a limit is set but the test cannot see the figure (its diagnostic is null)
};

struct FigureVerdict {
    std::string figure;           ///< "G", "G(b)", "H", "backlash of d2", "lag of d3", "cyclic error of d1"
    VerdictState state = VerdictState::None;
    std::optional<double> value;  ///< |value| compared
    double limit = 0;
    std::optional<double> margin; ///< limit − |value|: positive passes, negative fails
    std::string reason;           ///< Unknown: why the figure is null
};

struct TestVerdict {
    std::vector<FigureVerdict> figures; ///< only the figures that have a limit
    /// None without limits; Fail if one fails; else Unknown if one is unknown; else Pass.
    VerdictState overall = VerdictState::None;
    /// The closest call over the judged figures, if any was judged: the figure whose margin is the
    /// smallest fraction of its limit (the units differ), and that margin in the figure's unit.
    std::optional<double> smallestMargin;
    std::string closestFigure;
};

/// The verdict of a test's ISO figures and (when given) its diagnostics against `limits`.
/// Without diagnostics, the axis limits are Unknown ("not diagnosed").
TestVerdict judge(const Tolerances& limits, const CircularAnalysis& figures, const TraceDiagnostics* diagnostics);

const char* verdictName(VerdictState state); ///< "none", "pass", "fail", "unknown"

} // namespace hc::solver
