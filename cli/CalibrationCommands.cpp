#include "cli/Commands.h"
#include "storage/DateText.h"

#include "core/ReportJson.h"
#include "core/TruthPresets.h"
#include "model/Units.h"
#include "solver/CircularTest.h"
#include "solver/Identification.h"
#include "solver/MonteCarlo.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "solver/ToolPathCompensation.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"
#include "storage/ToolPathFile.h"
#include "storage/TraceFile.h"

#include <QDateTime>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

CommandError solverError(const solver::SolverError& e) { return CommandError{QString::fromStdString(e.message), 2}; }

OptionSpec seedOption() { return valueOption(u"seed"_s, u"N"_s, u"random seed"_s, u"1"_s); }

OptionSpec modeOption()
{
    return choiceOption(u"mode"_s, {u"actuators"_s, u"central-leg"_s},
                        u"servo on the actuators and the wrist, or on the central-leg sensors"_s);
}

solver::ServoMode servoMode(const Arguments& args)
{
    return args.value(u"mode"_s) == u"central-leg" ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
}

QList<OptionSpec> noiseOptionTable()
{
    const solver::NoiseOptions n;
    return {choiceOption(u"noise"_s, {u"uniform"_s, u"gaussian"_s}, u"measurement noise distribution"_s),
            realOption(u"noise-um"_s, u"a"_s, u"ball-bar and actuator noise amplitude (µm)"_s, n.ballbarUm, 0, 1000),
            realOption(u"encoder-noise-arcsec"_s, u"a"_s, u"angle encoder noise amplitude (arc seconds)"_s, n.encoderArcsec, 0, 3600)};
}

QList<OptionSpec> errorBoundOptionTable()
{
    const solver::ErrorBounds b;
    return {realOption(u"error-bound-arcsec"_s, u"a"_s, u"bound of the random angular errors (arc seconds)"_s, b.angleArcsec, 0, 3600),
            realOption(u"error-bound-um"_s, u"a"_s, u"bound of the random length errors (µm)"_s, b.lengthUm, 0, 10000)};
}

std::expected<solver::NoiseOptions, CommandError> noiseOptions(const Arguments& args)
{
    solver::NoiseOptions n;
    const auto amplitude = args.number(u"noise-um"_s);
    const auto encoder = args.number(u"encoder-noise-arcsec"_s);
    if (const auto e = firstError(amplitude, encoder))
        return std::unexpected(*e);
    n.model = args.value(u"noise"_s) == u"gaussian" ? solver::NoiseModel::Gaussian : solver::NoiseModel::Uniform;
    n.ballbarUm = *amplitude;
    n.actuatorUm = *amplitude;
    n.encoderArcsec = *encoder;
    return n;
}

std::expected<solver::ErrorBounds, CommandError> errorBounds(const Arguments& args)
{
    solver::ErrorBounds b;
    const auto angle = args.number(u"error-bound-arcsec"_s);
    const auto length = args.number(u"error-bound-um"_s);
    if (const auto e = firstError(angle, length))
        return std::unexpected(*e);
    b.angleArcsec = *angle;
    b.lengthUm = *length;
    return b;
}

/// `circle`'s axis errors (diagnostics.md §3), feed, pitch and noise into `o`; absent options
/// leave the simulation exactly as without them.
std::expected<void, CommandError> circleAxisErrors(const Arguments& args, solver::CircleOptions& o)
{
    auto list = [&](const QString& name, int count) -> std::expected<Eigen::VectorXd, CommandError> {
        if (!args.has(name))
            return Eigen::VectorXd::Zero(count);
        return args.numbers(name, count);
    };
    const auto backlash = list(u"backlash"_s, 5);
    const auto lag = list(u"lag-ms"_s, 5);
    const auto cyclic = list(u"cyclic-um"_s, 3);
    if (const auto e = firstError(backlash, lag, cyclic))
        return std::unexpected(*e);
    o.axisErrors.backlash = *backlash;
    o.axisErrors.lagMs = *lag;
    o.axisErrors.cyclicSinUm = *cyclic;
    for (const QString& name : {u"feed-mm-per-min"_s, u"pitch-mm"_s, u"noise-um"_s}) {
        if (!args.has(name))
            continue;
        const auto v = args.number(name);
        if (!v)
            return std::unexpected(v.error());
        if (name == u"feed-mm-per-min")
            o.feedMmPerMin = *v;
        else if (name == u"pitch-mm")
            o.axisErrors.pitchMm = *v;
        else
            o.noiseUm = *v;
    }
    if (args.has(u"seed"_s)) {
        const auto seed = args.seed(u"seed"_s);
        if (!seed)
            return std::unexpected(seed.error());
        o.seed = *seed;
    }
    return {};
}

/// A number option without a default: absent means "not given" (the simulation without it).
OptionSpec optionalReal(const QString& name, const QString& valueName, const QString& description, double min, double max)
{
    OptionSpec o = realOption(name, valueName, description, 0, min, max);
    o.defaultValue.clear();
    return o;
}

QString errorsLabel(const QString& errors) { return errors == u"paper" || errors == u"random" ? errors : QFileInfo(errors).fileName(); }

} // namespace

std::expected<Eigen::Vector3d, CommandError> vector3(const Arguments& args, const QString& name)
{
    const auto v = args.numbers(name, 3);
    if (!v)
        return std::unexpected(v.error());
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

QList<OptionSpec> planOptionTable()
{
    const solver::PlanOptions o;
    return {choiceOption(u"plan"_s, {u"paper"_s, u"optimal"_s, u"task"_s},
                         u"measurement plan: the paper's poses, a D-optimal set, or a set chosen for the circular test after calibration"_s),
            integerOption(u"points"_s, u"N"_s, u"measurement poses"_s, o.points, 20, 2000),
            realOption(u"radius"_s, u"mm"_s, u"ball-bar length"_s, o.radius, 1e-3, 1000),
            valueOption(u"centre"_s, u"x,y,z"_s, u"ball-bar centre (mm)"_s, numbersText(o.centre)),
            realOption(u"tilt-deg"_s, u"deg"_s, u"largest tool tilt of the poses"_s, o.tiltLimitDeg, 0, 80),
            valueOption(u"bars"_s, u"mm,mm,..."_s,
                        u"--plan optimal|task: the ball-bars the plan may use (e.g. 100,150,300; program: 'profile' for the profile's); "
                        u"poses on several bars are kept only where they predict a smaller p95 of G than the best single bar (default: --radius alone)"_s),
            // The task plan's regions (issue 14): the default circular test, a box, a tool path, weighted.
            realOption(u"task-circle-weight"_s, u"w"_s, u"--plan task: weight of the default circular test (0: not part of the task)"_s, 1, 0, 1000),
            valueOption(u"task-box"_s, u"x0,y0,z0,x1,y1,z1"_s,
                        u"--plan task: a work box (mm, opposite corners) whose 3-D tool-tip error after the best rigid set-up is part of the task"_s),
            realOption(u"task-box-tilt-deg"_s, u"deg"_s, u"--plan task: the box's tool directions, within this of vertical"_s, 0, 0, 80),
            realOption(u"task-box-weight"_s, u"w"_s, u"--plan task: weight of the box"_s, 1, 1e-6, 1000),
            valueOption(u"task-toolpath"_s, u"FILE"_s,
                        u"--plan task: a tool path (CSV, G-code or APT, machine-io §4) whose points' 3-D error after the best rigid set-up is part of the task"_s),
            valueOption(u"task-toolpath-origin"_s, u"x,y,z"_s, u"--plan task: the tool path's work-piece origin in frame A (mm)"_s, u"0,0,1550"_s),
            realOption(u"task-toolpath-weight"_s, u"w"_s, u"--plan task: weight of the tool path"_s, 1, 1e-6, 1000),
            integerOption(u"task-samples"_s, u"N"_s, u"--plan task: poses a box or tool path is sampled to"_s, solver::TaskRegion{}.samples, 3, 2000)};
}

namespace {

/// The task regions the options name (none: the default circular test alone).
std::expected<std::vector<solver::TaskRegion>, CommandError> taskRegions(const Arguments& args)
{
    const auto circleWeight = args.number(u"task-circle-weight"_s);
    const auto boxTilt = args.number(u"task-box-tilt-deg"_s);
    const auto boxWeight = args.number(u"task-box-weight"_s);
    const auto pathWeight = args.number(u"task-toolpath-weight"_s);
    const auto samples = args.integer(u"task-samples"_s);
    const auto origin = vector3(args, u"task-toolpath-origin"_s);
    if (const auto e = firstError(circleWeight, boxTilt, boxWeight, pathWeight, samples, origin))
        return std::unexpected(*e);
    std::vector<solver::TaskRegion> regions;
    if (*circleWeight > 0) {
        solver::TaskRegion circle;
        circle.weight = *circleWeight;
        regions.push_back(circle);
    }
    if (args.has(u"task-box"_s)) {
        const auto corners = args.numbers(u"task-box"_s, 6);
        if (!corners)
            return std::unexpected(corners.error());
        solver::TaskRegion box;
        box.kind = solver::TaskRegion::Kind::Box;
        box.boxMin = corners->head<3>().cwiseMin(corners->tail<3>());
        box.boxMax = corners->head<3>().cwiseMax(corners->tail<3>());
        box.boxTiltDeg = *boxTilt;
        box.weight = *boxWeight;
        box.samples = *samples;
        if (const std::string why = box.validate(); !why.empty())
            return std::unexpected(CommandError{u"--task-box: "_s + QString::fromStdString(why)});
        regions.push_back(box);
    }
    if (args.has(u"task-toolpath"_s)) {
        solver::TaskRegion path;
        path.kind = solver::TaskRegion::Kind::Poses;
        path.weight = *pathWeight;
        path.samples = *samples;
        solver::WorkpieceFrame frame;
        frame.origin = *origin;
        const auto read = storage::readToolPath(args.value(u"task-toolpath"_s), [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
            if (item.kind == model::ToolPathItem::Kind::Point)
                path.poses.push_back(solver::TargetPose{frame.toFrameA(item.position), frame.approach(item.toolVector)});
            return {};
        });
        if (!read)
            return std::unexpected(CommandError{u"--task-toolpath: "_s + read.error().toString()});
        if (path.poses.empty())
            return std::unexpected(CommandError{u"--task-toolpath: the tool path has no points"_s});
        regions.push_back(std::move(path));
    }
    if (regions.empty())
        return std::unexpected(CommandError{u"--task-circle-weight 0 leaves no task: give --task-box or --task-toolpath"_s});
    return regions;
}

QString regionName(solver::TaskRegion::Kind kind)
{
    switch (kind) {
    case solver::TaskRegion::Kind::Circle:
        return u"circle"_s;
    case solver::TaskRegion::Kind::Box:
        return u"box"_s;
    case solver::TaskRegion::Kind::Poses:
        return u"toolpath"_s;
    }
    return {};
}

} // namespace

std::expected<solver::PlanOptions, CommandError> planOptions(const Arguments& args, bool barsFromProfile)
{
    solver::PlanOptions o;
    const QString kind = args.value(u"plan"_s);
    o.kind = kind == u"optimal" ? solver::PlanKind::Optimal : kind == u"task" ? solver::PlanKind::Task : solver::PlanKind::Paper;
    const auto points = args.integer(u"points"_s);
    const auto radius = args.number(u"radius"_s);
    const auto tilt = args.number(u"tilt-deg"_s);
    const auto centre = vector3(args, u"centre"_s);
    if (const auto e = firstError(points, radius, tilt, centre))
        return std::unexpected(*e);
    o.points = *points;
    o.radius = *radius;
    o.tiltLimitDeg = *tilt;
    o.centre = *centre;
    if (args.has(u"bars"_s) && !(barsFromProfile && args.value(u"bars"_s) == u"profile")) {
        if (args.value(u"bars"_s) == u"profile")
            return std::unexpected(CommandError{u"--bars profile takes the bars of --profile NAME, which this command does not read: list them (--bars 100,150,300)"_s});
        auto bars = args.numberList(u"bars"_s);
        if (!bars)
            return std::unexpected(bars.error());
        o.bars = std::move(*bars);
    }
    for (const double b : o.bars)
        if (!(b > 0 && b <= 1000))
            return std::unexpected(CommandError{u"--bars: a bar length must be in (0, 1000] mm (got %1)"_s.arg(b)});
    if (o.kind == solver::PlanKind::Paper && solver::planBars(o).size() > 1)
        return std::unexpected(CommandError{u"--bars: several bars need --plan optimal or task (the paper plan lies on one sphere)"_s});
    if (o.kind == solver::PlanKind::Task) {
        auto regions = taskRegions(args);
        if (!regions)
            return std::unexpected(regions.error());
        // The default circular test alone at weight 1 stays the default task (no regions).
        if (!(regions->size() == 1 && regions->front().kind == solver::TaskRegion::Kind::Circle && regions->front().weight == 1))
            o.task.regions = std::move(*regions);
    }
    return o;
}

QString planKindName(solver::PlanKind kind)
{
    switch (kind) {
    case solver::PlanKind::Paper:
        return u"paper"_s;
    case solver::PlanKind::Optimal:
        return u"optimal"_s;
    case solver::PlanKind::Task:
        return u"task"_s;
    }
    return {};
}

QJsonObject taskPlanJson(const solver::MeasurementPlan& plan)
{
    if (!plan.task)
        return {};
    const solver::TaskFigures& t = *plan.task;
    QJsonArray regions;
    for (const solver::TaskRegionFigures& r : t.regions) {
        const bool circle = r.kind == solver::TaskRegion::Kind::Circle;
        regions.append(QJsonObject{{u"region"_s, regionName(r.kind)},
                                   {u"weight"_s, r.weight},
                                   {u"poses"_s, r.poses},
                                   {u"criterion_rms_um"_s, std::sqrt(r.criterionUm2)},
                                   {circle ? u"G_after_median_um"_s : u"rigid_after_median_um"_s, r.medianUm},
                                   {circle ? u"G_after_p95_um"_s : u"rigid_after_p95_um"_s, r.p95Um}});
    }
    const bool defaultTask = t.regions.size() == 1 && t.regions.front().kind == solver::TaskRegion::Kind::Circle;
    return QJsonObject{{u"task"_s, defaultTask ? u"default circular test"_s : u"regions"_s},
                       {u"G_after_median_um"_s, t.gMedianUm},
                       {u"G_after_p95_um"_s, t.gP95Um},
                       {u"criterion_rms_um"_s, std::sqrt(t.criterionUm2)},
                       {u"start_criterion_rms_um"_s, std::sqrt(t.startCriterionUm2)},
                       {u"exchanges"_s, t.exchanges},
                       {u"pool_criterion_rms_um"_s, std::sqrt(t.poolCriterionUm2)},
                       {u"refined_moves"_s, t.refinedMoves},
                       {u"regions"_s, regions}};
}

QJsonObject barChoiceJson(const solver::MeasurementPlan& plan)
{
    if (!plan.bars)
        return {};
    const solver::BarChoice& c = *plan.bars;
    QJsonArray offered, perPose;
    for (const double b : c.offeredMm)
        offered.append(b);
    for (const double b : plan.barLengths)
        perPose.append(b);
    return QJsonObject{{u"offered_mm"_s, offered},
                       {u"kept"_s, c.multiBar ? u"several bars"_s : u"single bar"_s},
                       {u"single_bar"_s, QJsonObject{{u"bar_mm"_s, c.singleBarMm},
                                                     {u"G_after_median_um"_s, c.singleGMedianUm},
                                                     {u"G_after_p95_um"_s, c.singleGP95Um}}},
                       {u"several_bars"_s, QJsonObject{{u"G_after_median_um"_s, c.multiGMedianUm}, {u"G_after_p95_um"_s, c.multiGP95Um}}},
                       {u"pose_bars_mm"_s, perPose}};
}

static CommandResult runSimulate(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s, u"truth-out"_s}); !targets)
        return std::unexpected(targets.error());
    const auto errors = args.required(u"errors"_s);
    const auto out = args.required(u"out"_s);
    const auto seed = args.seed(u"seed"_s);
    const auto plan = planOptions(args);
    const auto noise = noiseOptions(args);
    const auto bounds = errorBounds(args);
    if (const auto e = firstError(errors, out, plan, noise, bounds))
        return std::unexpected(*e);
    if (!seed)
        return std::unexpected(seed.error());

    model::Machine truth;
    if (*errors == u"paper" || *errors == u"random") {
        truth.errors = core::truthPresetErrors(*errors == u"paper" ? core::TruthPreset::Paper : core::TruthPreset::Random, *seed, *bounds);
    } else {
        const auto file = machineFromParams(*errors);
        if (!file)
            return std::unexpected(file.error());
        truth = *file;
    }
    solver::PlanOptions planOpts = *plan;
    planOpts.seed = *seed;
    planOpts.task.noise = *noise;
    planOpts.task.bounds = *bounds;
    const auto measurementPlan = solver::planMeasurements(truth.geometry, planOpts);
    if (!measurementPlan)
        return std::unexpected(solverError(measurementPlan.error()));
    solver::SimulationOptions sim;
    sim.noise = *noise;
    sim.seed = *seed ^ 0x9E3779B97F4A7C15ULL;
    sim.mode = servoMode(args);
    auto session = solver::simulateSession(truth, planOpts.centre, measurementPlan->poses, sim);
    if (!session)
        return std::unexpected(solverError(session.error()));
    session->nominalLength = planOpts.radius;
    solver::attachPlanBars(*measurementPlan, *session); // offered several: each pose names its bar
    session->notes.emplace_back("note", QStringLiteral("virtual prototype, %1 plan, %2 poses on the %3 mm hemisphere, tilt <= %4 deg, %5 noise %6 um")
                                            .arg(planKindName(planOpts.kind))
                                            .arg(planOpts.points)
                                            .arg(planOpts.radius)
                                            .arg(planOpts.tiltLimitDeg)
                                            .arg(sim.noise.model == solver::NoiseModel::Uniform ? u"uniform"_s : u"gaussian"_s)
                                            .arg(sim.noise.ballbarUm)
                                            .toStdString());
    session->notes.emplace_back("errors", errorsLabel(*errors).toStdString());
    session->notes.emplace_back("seed", std::to_string(*seed));
    QJsonObject result{{u"session"_s, *out},
                       {u"measurements"_s, static_cast<int>(session->measurements.size())},
                       {u"plan"_s, planKindName(planOpts.kind)},
                       {u"observability"_s, core::observabilityJson(measurementPlan->indices)}};
    if (measurementPlan->task)
        result.insert(u"task_prediction"_s, taskPlanJson(*measurementPlan));
    if (measurementPlan->bars)
        result.insert(u"bars"_s, barChoiceJson(*measurementPlan));
    QJsonArray planNotes;
    for (const std::string& note : measurementPlan->notes)
        planNotes.append(QString::fromStdString(note));
    result.insert(u"plan_notes"_s, planNotes);
    // The session and the truth are written together or not at all.
    QList<QPair<QString, QByteArray>> files{{*out, storage::formatSession(*session)}};
    if (args.has(u"truth-out"_s)) {
        storage::ParameterFileContent truthFile;
        truthFile.values = truth.errors;
        truthFile.metadata = QJsonObject{{u"kind"_s, u"virtual prototype truth"_s}, {u"errors"_s, errorsLabel(*errors)},
                                         {u"seed"_s, QString::number(*seed)}};
        files.append({args.value(u"truth-out"_s), storage::formatParameters(truthFile)});
        result.insert(u"truth"_s, args.value(u"truth-out"_s));
    }
    if (const auto written = storage::writeFilesAtomically(files); !written)
        return std::unexpected(CommandError{written.error().toString()});
    return result;
}

static CommandResult runCalibrate(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s, u"report"_s}); !targets)
        return std::unexpected(targets.error());
    if (args.has(u"session"_s))
        return runCalibrateStored(args);
    if (args.has(u"db"_s))
        return std::unexpected(CommandError{u"--db goes with --session ID; a session file is calibrated without a database"_s});
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give a session file (calibrate S.csv --out M.json) or --session ID"_s});
    const auto out = args.required(u"out"_s);
    if (!out)
        return std::unexpected(out.error());
    const auto session = storage::readSessionFile(args.positionals().front());
    if (!session)
        return std::unexpected(CommandError{session.error().toString()});
    const auto options = identificationOptions(args);
    if (!options)
        return std::unexpected(options.error());
    const auto repeat = args.integer(u"repeat"_s);
    if (!repeat)
        return std::unexpected(repeat.error());
    const auto summary = calibrateRepeated(model::MachineGeometry{}, *session, *options, *repeat);
    if (!summary.ok())
        return std::unexpected(calibrationFailure(summary));
    const QJsonObject report = core::calibrationReportJson(summary);
    if (const auto written = writeCalibrationOutputs(args, summary, report,
                                                     QJsonObject{{u"session"_s, QFileInfo(args.positionals().front()).fileName()}});
        !written)
        return std::unexpected(written.error());
    return report;
}

CommandError calibrationFailure(const solver::CalibrationSummary& summary)
{
    return CommandError{QString::fromStdString(summary.message), summary.status == solver::CalibrationStatus::InputRejected ? 2 : 1};
}

std::expected<void, CommandError> writeCalibrationOutputs(const Arguments& args, const solver::CalibrationSummary& summary,
                                                          const QJsonObject& report, const QJsonObject& source)
{
    storage::ParameterFileContent model;
    model.values = summary.estimate;
    model.uncertainty = summary.sigma;
    model.metadata = QJsonObject{{u"kind"_s, u"identified model"_s},
                                 {u"created"_s, storage::isoTime(QDateTime::currentDateTimeUtc())},
                                 {u"software"_s, u"hybridcal " HYBRIDCAL_VERSION ""_s},
                                 {u"stage1_rank"_s, summary.stage1.rank},
                                 {u"stage2_rank"_s, summary.stage2.rank},
                                 {u"solution"_s, u"minimum-norm"_s}};
    for (auto it = source.begin(); it != source.end(); ++it)
        model.metadata.insert(it.key(), it.value());
    QList<QPair<QString, QByteArray>> files;
    if (args.has(u"out"_s))
        files.append({args.value(u"out"_s), storage::formatParameters(model)});
    if (args.has(u"report"_s))
        files.append({args.value(u"report"_s), QJsonDocument(report).toJson()});
    if (const auto written = storage::writeFilesAtomically(files); !written)
        return std::unexpected(CommandError{written.error().toString()});
    return {};
}

std::expected<solver::IdentificationOptions, CommandError> identificationOptions(const Arguments& args)
{
    solver::IdentificationOptions o;
    const QString loss = args.value(u"loss"_s);
    o.loss = loss == u"huber" ? solver::RobustLoss::Huber : loss == u"cauchy" ? solver::RobustLoss::Cauchy : solver::RobustLoss::None;
    const auto scale = args.number(u"loss-scale-um"_s);
    if (!scale)
        return std::unexpected(scale.error());
    o.lossScaleUm = *scale;
    o.identifyLegs = !args.has(u"no-legs"_s);
    if (args.has(u"exclude"_s)) {
        // "27" or "27,31": session rows, 1-based as the reports number them. Whether the session
        // has them is the solver's check (a row it does not have is refused).
        const QString text = args.value(u"exclude"_s);
        for (const QString& item : text.split(u',')) {
            bool ok = false;
            const int row = item.trimmed().toInt(&ok);
            if (!ok || row < 1)
                return std::unexpected(CommandError{u"--exclude '%1': give session row numbers, e.g. 27 or 27,31"_s.arg(text.left(60))});
            o.excludedRows.push_back(row);
        }
    }
    return o;
}

solver::CalibrationSummary calibrateRepeated(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                                             const solver::IdentificationOptions& options, int repeat)
{
    solver::CalibrationSummary summary = solver::calibrate(geometry, session, options);
    if (repeat <= 1 || !summary.ok())
        return summary;
    std::vector<double> t1{summary.stage1.solveSeconds}, t2{summary.stage2.solveSeconds};
    for (int i = 1; i < repeat; ++i) {
        const auto again = solver::calibrate(geometry, session, options);
        t1.push_back(again.stage1.solveSeconds);
        t2.push_back(again.stage2.solveSeconds);
    }
    summary.stage1.solveSeconds = solver::distributionOf(t1).median;
    summary.stage2.solveSeconds = solver::distributionOf(t2).median;
    return summary;
}

static CommandResult runCircle(const Arguments& args)
{
    const auto truth = loadModel(args, u"truth"_s, ModelOption::Required);
    if (!truth)
        return std::unexpected(truth.error());
    std::optional<model::Machine> compensation;
    if (args.has(u"model"_s)) {
        const auto m = loadModel(args, u"model"_s);
        if (!m)
            return std::unexpected(m.error());
        compensation = *m;
    }
    solver::CircleOptions o;
    const auto centre = vector3(args, u"centre"_s);
    const auto radius = args.number(u"radius"_s);
    const auto points = args.integer(u"points"_s);
    if (const auto e = firstError(centre, radius, points))
        return std::unexpected(*e);
    o.centre = *centre;
    o.radius = *radius;
    o.points = *points;
    o.mode = servoMode(args);
    o.allowOutOfStroke = args.has(u"allow-out-of-stroke"_s);
    const QString plane = args.value(u"plane"_s);
    o.plane = plane == u"YZ" ? model::TestPlane::YZ : plane == u"ZX" ? model::TestPlane::ZX : model::TestPlane::XY;
    if (const auto axisErrors = circleAxisErrors(args, o); !axisErrors)
        return std::unexpected(axisErrors.error());
    if (const std::string why = o.validate(); !why.empty())
        return std::unexpected(CommandError{QString::fromStdString(why)});
    const auto profile = namedProfile(args, u"the machine whose tolerances judge the test"_s);
    if (!profile)
        return std::unexpected(profile.error());
    auto sim = solver::simulateCircle(*truth, compensation ? &*compensation : nullptr, o);
    if (!sim)
        return std::unexpected(solverError(sim.error()));
    // What `diagnose` needs besides the feed: the pitch the cyclic error was simulated with.
    if (args.has(u"pitch-mm"_s))
        sim->trace.notes.emplace_back("pitch_mm", numberText(o.axisErrors.pitchMm).toStdString());
    if (args.has(u"out"_s))
        if (const auto written = storage::writeTraceFile(args.value(u"out"_s), sim->trace); !written)
            return std::unexpected(CommandError{written.error().toString()});
    QJsonObject result = core::circleJson(*sim, o);
    result.insert(u"compensated"_s, compensation.has_value());
    if (*profile && !(*profile)->tolerances.empty()) {
        // The axis limits are judged on the trace's diagnostics, as `diagnose` of the written
        // trace would give them (nominal geometry, as the prototype is simulated).
        solver::DiagnosticsOptions d;
        d.mode = o.mode;
        d.pitchMm = args.has(u"pitch-mm"_s) ? o.axisErrors.pitchMm : (*profile)->screwPitchMm;
        const auto diagnostics = solver::diagnoseTrace(sim->trace, d);
        if (const auto verdict = verdictFor(**profile, sim->trace, diagnostics ? &*diagnostics : nullptr))
            result.insert(u"verdict"_s, *verdict);
    }
    return result;
}

static CommandResult runMonteCarlo(const Arguments& args)
{
    solver::MonteCarloOptions o;
    const auto runs = args.integer(u"runs"_s);
    const auto threads = args.integer(u"threads"_s);
    const auto seed = args.seed(u"seed"_s);
    const auto plan = planOptions(args);
    const auto noise = noiseOptions(args);
    const auto circlePoints = args.integer(u"circle-points"_s);
    const auto bounds = errorBounds(args);
    if (const auto e = firstError(runs, threads, plan, noise, circlePoints, bounds))
        return std::unexpected(*e);
    if (!seed)
        return std::unexpected(seed.error());
    o.runs = *runs;
    o.threads = *threads;
    o.seed = *seed;
    o.plan = *plan;
    o.plan.task.noise = *noise;
    o.plan.task.bounds = *bounds;
    o.noise = *noise;
    o.bounds = *bounds;
    o.circle.points = *circlePoints;
    o.circle.mode = servoMode(args);
    const auto summary = solver::runMonteCarlo(model::MachineGeometry{}, o);
    if (summary.runs == 0)
        return std::unexpected(CommandError{QString::fromStdString(summary.message), 1});
    QJsonObject result = core::monteCarloJson(summary);
    if (summary.plan.task)
        result.insert(u"task_prediction"_s, taskPlanJson(summary.plan));
    if (summary.plan.bars)
        result.insert(u"bars"_s, barChoiceJson(summary.plan));
    return result;
}

CommandInfo simulateCommand()
{
    return {{.name = u"simulate"_s,
             .summary = u"simulate a measurement session on the virtual prototype (and write its true errors)"_s,
             .details = u"The session and the truth are written together or not at all."_s,
             .options = QList<OptionSpec>{requiredOption(u"errors"_s, u"paper|random|P.json"_s,
                                                         u"the prototype's errors: the paper's, random within the bounds, or a parameter file"_s),
                                          requiredOption(u"out"_s, u"S.csv"_s, u"the session file to write"_s),
                                          valueOption(u"truth-out"_s, u"T.json"_s, u"also write the prototype's true errors"_s), seedOption()}
                        + planOptionTable() + noiseOptionTable() + QList<OptionSpec>{modeOption()} + errorBoundOptionTable()},
            &runSimulate};
}

CommandInfo calibrateCommand()
{
    const solver::IdentificationOptions o;
    return {{.name = u"calibrate"_s,
             .summary = u"identify the error parameters (both stages) from a session file or a stored session"_s,
             .positional = u"[S.csv]"_s,
             .details = u"Either a session file S.csv (with --out M.json) or --session ID, a stored session (with --db; the result is stored "
                        u"with it). With --repeat N the solve runs N times and solve_seconds is the median."_s,
             .options = {valueOption(u"out"_s, u"M.json"_s, u"the identified model, with 1σ (required with S.csv)"_s),
                         valueOption(u"report"_s, u"R.json"_s, u"also write the report"_s),
                         integerOption(u"repeat"_s, u"N"_s, u"solve N times"_s, 1, 1, 100000),
                         choiceOption(u"loss"_s, {u"none"_s, u"huber"_s, u"cauchy"_s}, u"robust loss"_s),
                         realOption(u"loss-scale-um"_s, u"a"_s, u"scale of the robust loss (µm)"_s, o.lossScaleUm, 1e-6, 1e6),
                         flagOption(u"no-legs"_s, u"stage 1 only: do not identify the legs"_s),
                         valueOption(u"exclude"_s, u"ROWS"_s, u"leave these session rows (1-based, as reported) out of the fit, e.g. 27,31"_s),
                         valueOption(u"session"_s, u"ID"_s, u"calibrate this stored session instead of a file"_s), databaseOption()}},
            &runCalibrate};
}

CommandInfo circleCommand()
{
    const solver::CircleOptions o;
    return {{.name = u"circle"_s,
             .summary = u"circular test on the virtual prototype, before (nominal commands) or after compensation (--model)"_s,
             .options = {requiredOption(u"truth"_s, u"T.json"_s, u"the prototype's true errors"_s),
                         valueOption(u"model"_s, u"M.json"_s, u"compensate with this identified model"_s),
                         valueOption(u"centre"_s, u"x,y,z"_s, u"ball-bar centre (mm)"_s, numbersText(o.centre)),
                         realOption(u"radius"_s, u"mm"_s, u"circle radius"_s, o.radius, 10, 1000),
                         integerOption(u"points"_s, u"N"_s, u"points per direction"_s, o.points, 8, 100000), modeOption(),
                         valueOption(u"out"_s, u"trace.csv"_s, u"also write the ball-bar trace"_s),
                         flagOption(u"allow-out-of-stroke"_s, u"run a circle that leaves the strokes or wrist limits, and report them"_s),
                         choiceOption(u"plane"_s, {u"XY"_s, u"YZ"_s, u"ZX"_s}, u"test plane through the centre (the tool stays vertical)"_s),
                         optionalReal(u"feed-mm-per-min"_s, u"v"_s, u"feed along the circle (written to the trace; lags need it)"_s, 1e-3, 1e6),
                         valueOption(u"backlash"_s, u"b1,..,b5"_s,
                                     u"backlash per axis: µm for d1 d2 d3 (t3), arc seconds for the angles (θ1 θ2 θ4 θ5)"_s),
                         valueOption(u"lag-ms"_s, u"l1,..,l5"_s, u"servo lag per axis (ms; needs --feed-mm-per-min)"_s),
                         valueOption(u"cyclic-um"_s, u"k1,k2,k3"_s, u"cyclic screw error k^s of d1 d2 d3 (µm, actuator mode)"_s),
                         optionalReal(u"pitch-mm"_s, u"P"_s, u"actuator screw pitch of the cyclic error (mm; default 10)"_s, 1e-3, 1000),
                         optionalReal(u"noise-um"_s, u"a"_s, u"ball-bar noise, uniform in ±a (µm; default 0)"_s, 0, 1000),
                         valueOption(u"seed"_s, u"N"_s, u"random seed of the noise"_s, u"1"_s),
                         valueOption(u"profile"_s, u"NAME"_s, u"judge the test against this stored profile's tolerances (\"verdict\")"_s),
                         databaseOption()}},
            &runCircle};
}

CommandInfo monteCarloCommand()
{
    const solver::MonteCarloOptions o;
    return {{.name = u"montecarlo"_s,
             .summary = u"distribution of G and of the rigid-aligned error before/after calibration over N random prototypes"_s,
             .options = QList<OptionSpec>{mandatory(integerOption(u"runs"_s, u"N"_s, u"random prototypes"_s, o.runs, 1, 1000000)),
                                          integerOption(u"threads"_s, u"T"_s, u"worker threads"_s, o.threads, 1, 256),
                                          seedOption()}
                        + planOptionTable() + noiseOptionTable()
                        + QList<OptionSpec>{integerOption(u"circle-points"_s, u"N"_s, u"circular-test points per direction"_s, 72, 8, 100000),
                                            modeOption()}
                        + errorBoundOptionTable()},
            &runMonteCarlo};
}

} // namespace hc::cli
