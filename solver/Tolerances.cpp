#include "solver/Tolerances.h"

#include <algorithm>
#include <cmath>

namespace hc::solver {

namespace {

void add(TestVerdict& v, std::string figure, const std::optional<double>& limit, std::optional<double> value, const std::string& reason)
{
    if (!limit)
        return;
    FigureVerdict f;
    f.figure = std::move(figure);
    f.limit = *limit;
    if (!value) {
        f.state = VerdictState::Unknown;
        f.reason = reason.empty() ? std::string("not diagnosed") : reason;
    } else {
        f.value = std::abs(*value);
        f.margin = *limit - *f.value;
        f.state = *f.margin >= 0 ? VerdictState::Pass : VerdictState::Fail;
    }
    v.figures.push_back(std::move(f));
}

} // namespace

TestVerdict judge(const Tolerances& limits, const CircularAnalysis& figures, const TraceDiagnostics* diagnostics)
{
    TestVerdict v;
    add(v, "G", limits.G_um, figures.G_um, {});
    add(v, "G(b)", limits.G_bidirectional_um, figures.G_bidirectional_um, {});
    const bool twoDirections = figures.directions.size() >= 2;
    add(v, "H", limits.H_um, twoDirections ? std::optional(figures.hysteresis_um) : std::nullopt, "one direction only");
    for (std::size_t a = 0; a < 5; ++a) {
        const std::string name = diagnostics ? diagnostics->axes[a].name : "axis " + std::to_string(a + 1);
        add(v, "backlash of " + name, limits.backlash[a], diagnostics ? diagnostics->axes[a].backlash.value : std::nullopt,
            diagnostics ? diagnostics->axes[a].backlash.reason : std::string());
        add(v, "lag of " + name, limits.lagMs[a], diagnostics ? diagnostics->axes[a].lagMs.value : std::nullopt,
            diagnostics ? diagnostics->axes[a].lagMs.reason : std::string());
    }
    if (limits.cyclicUm) {
        // One limit for every axis that has a cyclic error.
        bool any = false;
        if (diagnostics)
            for (const AxisDiagnostics& axis : diagnostics->axes)
                if (axis.cyclicApplies) {
                    add(v, "cyclic error of " + axis.name, limits.cyclicUm, axis.cyclicUm.value, axis.cyclicUm.reason);
                    any = true;
                }
        if (!any)
            add(v, "cyclic error", limits.cyclicUm, std::nullopt, diagnostics ? "no axis with a cyclic error in this servo mode" : "");
    }
    if (v.figures.empty())
        return v;
    const auto has = [&](VerdictState s) { return std::any_of(v.figures.begin(), v.figures.end(), [s](const FigureVerdict& f) { return f.state == s; }); };
    v.overall = has(VerdictState::Fail) ? VerdictState::Fail : has(VerdictState::Unknown) ? VerdictState::Unknown : VerdictState::Pass;
    // The closest call is the smallest margin relative to its limit: the figures have different
    // units (µm, ms, arcsec), so their margins are compared as fractions of their limits.
    std::optional<double> closest;
    for (const FigureVerdict& f : v.figures)
        if (f.margin && f.limit > 0 && (!closest || *f.margin / f.limit < *closest)) {
            closest = *f.margin / f.limit;
            v.smallestMargin = f.margin;
            v.closestFigure = f.figure;
        }
    return v;
}

const char* verdictName(VerdictState state)
{
    switch (state) {
    case VerdictState::None: return "none";
    case VerdictState::Pass: return "pass";
    case VerdictState::Fail: return "fail";
    case VerdictState::Unknown: return "unknown";
    }
    return "none";
}

} // namespace hc::solver
