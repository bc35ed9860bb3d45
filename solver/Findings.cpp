#include "solver/Identification.h"

#include "model/Units.h"

#include <fmt/format.h>

#include <cmath>

namespace hc::solver {

namespace {

const char* stageName(int stage)
{
    return stage == 2 ? "stage 2 (legs)" : "stage 1 (serial chain and centre)";
}

std::string rowList(const std::vector<int>& rows)
{
    std::string out;
    for (std::size_t i = 0; i < rows.size(); ++i)
        out += (i == 0 ? "" : i + 1 == rows.size() ? " and " : ", ") + std::to_string(rows[i]);
    return out;
}

} // namespace

std::string describe(const Finding& f, const CalibrationSummary& summary)
{
    using Kind = Finding::Kind;
    switch (f.kind) {
    case Kind::Summary: {
        std::string out = fmt::format("stage 1: rank {} of {}, residual RMS {:.3g} µm", summary.stage1.rank, summary.stage1.parameters,
                                      summary.stage1.residualRmsUm);
        if (summary.stage2.termination)
            out += fmt::format("; stage 2: rank {} of {}, residual RMS {:.3g} µm", summary.stage2.rank, summary.stage2.parameters,
                               summary.stage2.residualRmsUm);
        return out;
    }
    case Kind::Cancelled:
        return f.stage == 0 ? std::string("cancelled while looking for the inconsistent poses") : fmt::format("cancelled during stage {}", f.stage);
    case Kind::StageFailed:
        return fmt::format("{} failed: {}", stageName(f.stage), f.detail);
    case Kind::Degenerate:
        return fmt::format("{}: the poses determine only {} of the {} parameter combinations they should (rank {} "
                           "of {}): the plan is degenerate; spread the poses over the hemisphere and vary the tool tilt",
                           stageName(f.stage), f.rank, f.expectedRank, f.rank, f.parameters);
    case Kind::ResidualsHigh:
        return fmt::format("{}: residual RMS {:.3g} µm is far above ball-bar noise: wrong bar length, wrong centre or "
                           "misread rows{}",
                           stageName(f.stage), f.magnitude, f.rows.empty() ? std::string() : " (suspect rows: " + rowList(f.rows) + ")");
    case Kind::EstimateImplausible:
        return fmt::format("the fit gives {} = {:.6g} {}, beyond the ±{:g} {} of any kinematic error: wrong data, not a "
                           "machine to compensate; check the readings, the centre and the nominal geometry",
                           f.parameter, f.magnitude, model::unitSymbol(f.unit), f.limit, model::unitSymbol(f.unit));
    case Kind::SigmaImplausible:
        return fmt::format("the data do not determine {} (1σ = {:.6g} {}, beyond ±{:g} {}): check the readings and the plan", f.parameter,
                           f.magnitude, model::unitSymbol(f.unit), f.limit, model::unitSymbol(f.unit));
    case Kind::CentreOff: {
        const std::string direction = f.axis >= 0 ? fmt::format(" along {}", "xyz"[f.axis])
                                                  : fmt::format(" (by {:.3g}, {:.3g}, {:.3g} mm along x, y, z)", f.offset.x(),
                                                                f.offset.y(), f.offset.z());
        return fmt::format("the nominal centre looks wrong by about {:.3g} mm{}: the poses put the ball-bar centre at ({:.2f}, "
                           "{:.2f}, {:.2f}) mm, not ({:.2f}, {:.2f}, {:.2f}) mm; correct the session's centre",
                           f.magnitude, direction, f.found.x(), f.found.y(), f.found.z(), f.nominal.x(), f.nominal.y(), f.nominal.z());
    }
    case Kind::InconsistentPose: {
        using Channel = Finding::Channel;
        std::string check;
        if (f.channel == Channel::Both)
            check = "its θ1, θ2 and t3 readings";
        else if (f.channel == Channel::Actuators)
            check = fmt::format("its actuator reading d{}", f.actuator + 1);
        else
            check = "its θ4 and θ5 readings and the bar length";
        const std::string amount = f.magnitude < 1000 ? fmt::format("{:.3g} µm", f.magnitude) : fmt::format("{:.3g} mm", f.magnitude * model::kMmPerUm);
        return fmt::format("pose {} is inconsistent with the others by {}{}; remove it or check {}", f.pose, amount,
                           f.channel == Channel::Both ? "" : f.channel == Channel::Length ? " in the bar length" : " in the actuator readings", check);
    }
    case Kind::OptionInvalid:
        switch (f.option) {
        case Finding::Option::MaxIterations:
            return fmt::format("invalid options: maximum iterations must be between 1 and 10000 (got {})", static_cast<int>(f.magnitude));
        case Finding::Option::RankTolerance:
            return fmt::format("invalid options: rank tolerance must be in (0, 1) (got {:g})", f.magnitude);
        case Finding::Option::LossScale:
            return fmt::format("invalid options: robust loss scale must be positive (got {:g} µm)", f.magnitude);
        case Finding::Option::OutlierThreshold:
            return "invalid options: outlier threshold must be positive";
        case Finding::Option::LengthTolerance:
            return "invalid options: length tolerance must be positive";
        }
        return "invalid options";
    case Kind::RowNotInSession:
        return fmt::format("row {} cannot be excluded: the session has rows 1 to {}", f.pose, f.count);
    case Kind::NoCentre:
        return "the session has no valid nominal ball-bar centre";
    case Kind::TooFewPoses:
        return fmt::format("{} measurements{} are too few: one ball-bar centre identifies 18 parameters, so at least {} poses are needed",
                           f.count, f.excluded > 0 ? fmt::format(" (after excluding {})", f.excluded) : std::string(), f.minimum);
    case Kind::NotFinite:
        return fmt::format("measurement {} holds a value that is not a finite number", f.pose);
    case Kind::LengthNotPositive:
        return fmt::format("measurement {}: ball-bar length {:g} mm is not positive", f.pose, f.magnitude);
    case Kind::EncoderBeyondTurn:
        return fmt::format("measurement {}: encoder θ{} reads {:g}°, beyond a full turn", f.pose, f.axis + 1, f.magnitude);
    case Kind::TravelUnreal:
        return fmt::format("measurement {}: central-leg reading t3 = {:g} mm is not a real travel", f.pose, f.magnitude);
    case Kind::ActuatorUnreal:
        return fmt::format("measurement {}: actuator d{} reads {:g} mm, not a real actuator length", f.pose, f.actuator + 1, f.magnitude);
    case Kind::LengthOff:
        return fmt::format("measurement {}: ball-bar length {:.6f} mm is {:.3f} mm from the {} {:.3f} mm (more than {:.3g} mm): wrong "
                           "bar or a misread",
                           f.pose, f.magnitude, f.magnitude - f.reference, f.medianReference ? "median length" : "nominal bar length",
                           f.reference, f.limit);
    case Kind::DuplicatePose:
        return fmt::format("measurements {} and {} are the same pose (identical encoder readings)", f.rows.at(0), f.rows.at(1));
    }
    return f.detail;
}

std::string describe(const Finding& finding)
{
    return describe(finding, CalibrationSummary{});
}

std::string describe(const std::vector<Finding>& findings, const CalibrationSummary& summary)
{
    std::string out;
    for (std::size_t i = 0; i < findings.size(); ++i)
        out += (i == 0 ? "" : "; ") + describe(findings[i], summary);
    return out;
}

} // namespace hc::solver
