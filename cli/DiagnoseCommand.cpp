// `hybridcal diagnose T.csv` (diagnostics.md): plane and machine-axis diagnostics of a trace.

#include "cli/Commands.h"

#include "core/ReportJson.h"
#include "solver/CircularAnalysis.h"
#include "solver/Diagnostics.h"
#include "solver/Tolerances.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/TraceFile.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

/// A trace's `# name: value` note, if it has one.
std::optional<std::string> note(const model::CircularTrace& trace, const std::string& name)
{
    for (const auto& [key, value] : trace.notes)
        if (key == name)
            return value;
    return std::nullopt;
}

} // namespace

std::expected<std::optional<storage::MachineProfile>, CommandError> namedProfile(const Arguments& args, const QString& what)
{
    if (!args.has(u"profile"_s)) {
        if (args.has(u"db"_s))
            return std::unexpected(CommandError{u"--db goes with --profile NAME (%1)"_s.arg(what)});
        return std::nullopt;
    }
    auto opened = openProfile(args, args.value(u"profile"_s), core::DatabaseCreation::MayCreate, ProfileCheck::BeforeOpening);
    if (!opened)
        return std::unexpected(opened.error());
    return std::optional(std::move(opened->profile));
}

std::optional<QJsonObject> verdictFor(const storage::MachineProfile& profile, const model::CircularTrace& trace,
                                      const solver::TraceDiagnostics* diagnostics)
{
    if (profile.tolerances.empty())
        return std::nullopt;
    const auto figures = solver::analyseTrace(trace);
    if (!figures)
        return std::nullopt;
    return core::verdictJson(solver::judge(profile.tolerances, *figures, diagnostics));
}

namespace {

CommandResult runDiagnose(const Arguments& args)
{
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give one trace file: diagnose T.csv"_s});
    if (args.has(u"db"_s) && !args.has(u"profile"_s))
        return std::unexpected(CommandError{u"--db goes with --profile NAME (the machine the trace was measured on)"_s});
    const QString path = args.positionals().front();
    const auto trace = storage::readTraceFile(path);
    if (!trace)
        return std::unexpected(CommandError{trace.error().toString()});
    const auto profile = namedProfile(args, u"the machine the trace was measured on"_s);
    if (!profile)
        return std::unexpected(profile.error());

    solver::DiagnosticsOptions options;
    const auto mode = note(*trace, "mode");
    if (mode && *mode == "central-leg")
        options.mode = solver::ServoMode::CentralLeg;
    else if (mode && *mode != "actuators")
        return std::unexpected(CommandError{
            u"%1: '# mode: %2' is neither actuators nor central-leg"_s.arg(path, QString::fromStdString(*mode).left(60))});
    if (args.has(u"pitch-mm"_s)) {
        const auto pitch = args.number(u"pitch-mm"_s);
        if (!pitch)
            return std::unexpected(pitch.error());
        options.pitchMm = *pitch;
    } else if (const auto pitch = note(*trace, "pitch_mm")) {
        bool ok = false;
        options.pitchMm = QString::fromStdString(*pitch).toDouble(&ok);
        if (!ok || !(options.pitchMm > 0) || !std::isfinite(options.pitchMm))
            return std::unexpected(CommandError{
                u"%1: '# pitch_mm: %2' is not a positive pitch in mm"_s.arg(path, QString::fromStdString(*pitch).left(60))});
    } else if (*profile) {
        options.pitchMm = (*profile)->screwPitchMm; // the machine's screws, when the trace does not say
    }
    if (*profile)
        options.geometry = (*profile)->geometry;
    const auto diagnostics = solver::diagnoseTrace(*trace, options);
    if (!diagnostics)
        return std::unexpected(CommandError{u"%1: %2"_s.arg(path, QString::fromStdString(diagnostics.error().message)), 1});
    QJsonObject result = core::diagnosticsJson(*diagnostics, *trace);
    if (*profile)
        if (const auto verdict = verdictFor(**profile, *trace, &*diagnostics))
            result.insert(u"verdict"_s, *verdict);
    return result;
}

} // namespace

CommandInfo diagnoseCommand()
{
    return {{.name = u"diagnose"_s,
             .summary = u"plane and machine-axis diagnostics of a circular-test trace: backlash, servo lag, cyclic error with 1σ"_s,
             .positional = u"T.csv"_s,
             .details = u"Both directions on a 1° grid; the machine's five axes along the commanded circle on the profile's geometry "
                        u"(nominal without --profile), in the trace's servo mode (# mode). A figure the test cannot see is null "
                        u"with its reason. A trace the fit cannot trust (one direction, samples over 5° apart, a common arc under "
                        u"180°) is refused with exit 1. With a profile that sets tolerances, \"verdict\" judges the ISO figures and the "
                        u"axis figures against them."_s,
             .options = {valueOption(u"profile"_s, u"NAME"_s,
                                     u"the machine profile the trace was measured on: its geometry, screw pitch and tolerances (a \"verdict\" when it sets limits)"_s),
                         databaseOption(),
                         realOption(u"pitch-mm"_s, u"P"_s, u"actuator screw pitch of the cyclic error (else # pitch_mm of the trace, else the profile's)"_s,
                                    10.0, 1e-3, 1000)}},
            &runDiagnose};
}

} // namespace hc::cli
