// `hybridcal program` (machine-io §2): a plan as an axis program for the machine, with the
// operator's pose sheet and the accuracy predicted before measuring.

#include "cli/Commands.h"

#include "core/MachineRun.h"
#include "core/ReportJson.h"
#include "model/Units.h"
#include "solver/MeasurementProgram.h"
#include "solver/Prediction.h"
#include "storage/AtomicFile.h"
#include "storage/AxisProgramFile.h"
#include "storage/Database.h"
#include "storage/NumberFormat.h"

#include <QFileInfo>

#include <algorithm>

#include <fmt/format.h>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {


static CommandResult runProgram(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s, u"poses-out"_s}); !targets)
        return std::unexpected(targets.error());
    const auto out = args.required(u"out"_s);
    auto plan = planOptions(args, true);
    const auto range = args.number(u"range-mm"_s);
    if (const auto e = firstError(out, plan, range))
        return std::unexpected(*e);
    if (args.has(u"poses-out"_s) && QFileInfo(args.value(u"poses-out"_s)).absoluteFilePath() == QFileInfo(*out).absoluteFilePath())
        return std::unexpected(CommandError{u"--poses-out and --out name the same file"_s});
    std::optional<double> target;
    if (args.has(u"target-g-um"_s)) {
        if (args.has(u"points"_s))
            return std::unexpected(CommandError{u"give --points N or --target-g-um g, not both: the target chooses the number of poses"_s});
        const auto g = args.number(u"target-g-um"_s);
        if (!g)
            return std::unexpected(g.error());
        target = *g;
    }

    // The machine profile: geometry, instrument and the program fields; without --profile the
    // paper's prototype with the spec's defaults.
    storage::MachineProfile profile;
    profile.name = u"built-in paper prototype"_s;
    if (args.has(u"profile"_s)) {
        auto opened = openProfile(args, args.value(u"profile"_s), core::DatabaseCreation::MustExist, ProfileCheck::InDatabase);
        if (!opened)
            return std::unexpected(opened.error());
        profile = std::move(opened->profile);
    } else if (args.has(u"db"_s)) {
        return std::unexpected(CommandError{u"--db goes with --profile NAME: the profile is read from the database"_s});
    }
    if (args.value(u"bars"_s) == u"profile") {
        if (!args.has(u"profile"_s))
            return std::unexpected(CommandError{u"--bars profile takes the bars of --profile NAME: give the profile or list the bars"_s});
        plan->bars.assign(profile.ballbar.nominalLengthsMm.begin(), profile.ballbar.nominalLengthsMm.end());
        if (plan->kind == solver::PlanKind::Paper && solver::planBars(*plan).size() > 1)
            return std::unexpected(CommandError{u"--bars: several bars need --plan optimal or task (the paper plan lies on one sphere)"_s});
    }
    storage::ProgramSettings settings = profile.program;
    if (args.has(u"capture-code"_s))
        settings.captureCode = args.value(u"capture-code"_s);
    if (args.has(u"dwell-s"_s)) {
        const auto d = args.number(u"dwell-s"_s);
        if (!d)
            return std::unexpected(d.error());
        settings.dwellSeconds = *d;
    }
    if (args.has(u"feed-mm-per-min"_s)) {
        const auto f = args.number(u"feed-mm-per-min"_s);
        if (!f)
            return std::unexpected(f.error());
        settings.feedMmPerMin = *f;
    }
    if (const QString why = settings.problem(); !why.isEmpty())
        return std::unexpected(CommandError{why});
    double noise = profile.ballbar.accuracyUm;
    if (args.has(u"noise-um"_s) || !args.has(u"profile"_s)) {
        const auto n = args.number(u"noise-um"_s);
        if (!n)
            return std::unexpected(n.error());
        noise = *n;
    }
    solver::ProgramOptions programOptions;
    programOptions.dwellSeconds = settings.dwellSeconds;
    programOptions.feedMmPerMin = settings.feedMmPerMin;
    programOptions.captureCode = settings.captureCode.toStdString();
    programOptions.rangeMm = *range;
    if (const std::string why = programOptions.validate(); !why.empty())
        return std::unexpected(CommandError{QString::fromStdString(why)});

    // Plan (or the smallest one reaching the target) and its prediction.
    const model::MachineGeometry& geometry = profile.geometry;
    solver::PredictionOptions prediction;
    prediction.noise.ballbarUm = prediction.noise.actuatorUm = noise;
    plan->task.noise = prediction.noise;
    solver::MeasurementPlan planned;
    solver::AccuracyPrediction predicted;
    if (target) {
        auto found = solver::smallestPlanForTarget(geometry, *plan, prediction, *target);
        if (!found)
            return std::unexpected(CommandError{QString::fromStdString(found.error().message), 1});
        planned = std::move(found->plan);
        predicted = found->prediction;
        plan->points = static_cast<int>(planned.poses.size());
    } else {
        auto p = solver::planMeasurements(geometry, *plan);
        if (!p)
            return std::unexpected(CommandError{QString::fromStdString(p.error().message), 2}); // the set-up is not reachable
        planned = std::move(*p);
        const auto g = solver::predictAccuracy(geometry, planned.readings, plan->centre, prediction);
        if (!g)
            return std::unexpected(CommandError{u"prediction: "_s + QString::fromStdString(g.error().message), 1});
        predicted = *g;
    }
    // The bar of the first pose (of the only one, or the shortest of several: the program starts there).
    const double bar = core::programFirstBarMm(planned, plan->radius);
    const auto program = solver::buildMeasurementProgram(geometry, planned, plan->centre, bar, programOptions);
    if (!program)
        return std::unexpected(CommandError{QString::fromStdString(program.error().message), 1});

    // The program and the pose sheet, written together or not at all.
    // The same header as the window's export (core::measurementProgramHeader).
    const storage::AxisProgramHeader header = core::measurementProgramHeader(profile.name, planKindName(plan->kind), planned,
                                                                             program->poses.size(), plan->centre, plan->radius, *range,
                                                                             plan->tiltLimitDeg, settings, predicted.gP95Um);
    QList<QPair<QString, QByteArray>> files{{*out, storage::formatAxisProgram(header, program->blocks, settings.letters())}};
    if (args.has(u"poses-out"_s))
        files.append({args.value(u"poses-out"_s), core::formatPoseSheet(*program, plan->centre, bar)});
    if (const auto written = storage::writeFilesAtomically(files); !written)
        return std::unexpected(CommandError{written.error().toString()});

    int blocks = 0;
    for (const model::AxisBlock& b : program->blocks)
        blocks += b.kind != model::AxisBlock::Kind::Comment;
    QJsonObject result{
        {u"program"_s, *out},
        {u"profile"_s, profile.name},
        {u"plan"_s, planKindName(plan->kind)},
        {u"poses"_s, static_cast<int>(program->poses.size())},
        {u"blocks"_s, blocks},
        {u"motion_blocks"_s, program->motionBlocks},
        {u"inserted_blocks"_s, program->insertedBlocks},
        {u"detours"_s, program->detours},
        {u"path_mm"_s, program->pathMm},
        {u"run_seconds"_s, program->runSeconds},
        {u"max_range_deviation_mm"_s, program->maxRangeDeviationMm},
        // run_seconds and path_mm include the bar changes' rapids; their operator stops (M00) take
        // as long as the operator needs and are counted instead.
        {u"bar_changes"_s, program->barChanges},
        {u"operator_stops"_s, program->operatorStops},
        {u"observability"_s, core::observabilityJson(planned.indices)},
        {u"predicted"_s, QJsonObject{{u"G_after_median_um"_s, predicted.gMedianUm},
                                     {u"G_after_p95_um"_s, predicted.gP95Um},
                                     {u"noise_um"_s, noise},
                                     {u"method"_s, u"linearised two-stage identification, 4000 draws through the default circular test"_s}}},
    };
    if (planned.task)
        result.insert(u"task_prediction"_s, taskPlanJson(planned));
    if (planned.bars)
        result.insert(u"bars"_s, barChoiceJson(planned));
    if (target)
        result.insert(u"target_G_p95_um"_s, *target);
    if (args.has(u"poses-out"_s))
        result.insert(u"poses_out"_s, args.value(u"poses-out"_s));
    return result;
}

CommandInfo programCommand()
{
    const solver::ProgramOptions o;
    const storage::ProgramSettings s;
    OptionSpec target = realOption(u"target-g-um"_s, u"g"_s, u"choose the smallest number of poses (<= 200) whose predicted p95 of G is at most g (µm)"_s,
                                   1.0, 1e-3, 1000);
    target.defaultValue.clear();
    return {{.name = u"program"_s,
             .summary = u"write a plan as an axis program for the machine (ball-bar attached on every transit), with its predicted accuracy"_s,
             .details = u"The poses are reached on the nominal model in a short-travel order; transits follow the ball-bar's sphere with blocks "
                        u"inserted until linear interpolation of the axis words keeps the bar within --range-mm. --dwell-s, --feed-mm-per-min "
                        u"and --capture-code default from the profile (--profile NAME, read from --db). The program and the pose sheet are "
                        u"written together or not at all."_s,
             .options = planOptionTable()
                        + QList<OptionSpec>{valueOption(u"profile"_s, u"NAME"_s, u"machine profile (geometry, ball-bar, axis letters, capture code, dwell, feed)"_s),
                                            databaseOption(),
                                            realOption(u"dwell-s"_s, u"s"_s, u"dwell at each pose"_s, s.dwellSeconds, 0, 3600),
                                            realOption(u"range-mm"_s, u"mm"_s, u"keep |centre to tip| within this of the bar length on every transit"_s, o.rangeMm, 1e-3, 10),
                                            realOption(u"feed-mm-per-min"_s, u"f"_s, u"tool-tip feed of the transits"_s, s.feedMmPerMin, 1e-3, 1e5),
                                            valueOption(u"capture-code"_s, u"Mnnn"_s, u"M code that makes the ball-bar record a pose"_s, s.captureCode),
                                            realOption(u"noise-um"_s, u"a"_s, u"ball-bar and actuator noise of the prediction (µm, uniform; default: the profile's ball-bar accuracy)"_s,
                                                       solver::NoiseOptions{}.ballbarUm, 0, 1000),
                                            target,
                                            requiredOption(u"out"_s, u"P.nc"_s, u"the axis program to write"_s),
                                            valueOption(u"poses-out"_s, u"poses.csv"_s, u"also write the operator's pose sheet"_s)}},
            &runProgram};
}

} // namespace hc::cli
