#include "cli/Commands.h"

#include "core/ReportJson.h"
#include "core/TruthPresets.h"
#include "model/Units.h"
#include "solver/CircularTest.h"
#include "solver/Identification.h"
#include "solver/MonteCarlo.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"
#include "storage/TraceFile.h"

#include <QDateTime>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

CommandError solverError(const solver::SolverError& e) { return CommandError{QString::fromStdString(e.message), 2}; }

template <typename T>
std::expected<T, CommandError> vector3(const Arguments& args, const QString& name, const T& fallback)
{
    if (!args.has(name))
        return fallback;
    const auto v = args.numbers(name, 3);
    if (!v)
        return std::unexpected(v.error());
    return T((*v)[0], (*v)[1], (*v)[2]);
}

std::expected<solver::PlanOptions, CommandError> planOptions(const Arguments& args)
{
    solver::PlanOptions o;
    const auto plan = args.choice(u"plan"_s, {u"paper"_s, u"optimal"_s});
    if (!plan)
        return std::unexpected(plan.error());
    o.kind = *plan == u"optimal" ? solver::PlanKind::Optimal : solver::PlanKind::Paper;
    const auto points = args.integer(u"points"_s, o.points, 20, 2000);
    const auto radius = args.number(u"radius"_s, o.radius, 1e-3, 1000);
    const auto tilt = args.number(u"tilt-deg"_s, o.tiltLimitDeg, 0, 80);
    const auto centre = vector3<Eigen::Vector3d>(args, u"centre"_s, o.centre);
    if (const auto e = firstError(points, radius, tilt, centre))
        return std::unexpected(*e);
    o.points = *points;
    o.radius = *radius;
    o.tiltLimitDeg = *tilt;
    o.centre = *centre;
    return o;
}

std::expected<solver::NoiseOptions, CommandError> noiseOptions(const Arguments& args)
{
    solver::NoiseOptions n;
    const auto kind = args.choice(u"noise"_s, {u"uniform"_s, u"gaussian"_s});
    const auto amplitude = args.number(u"noise-um"_s, n.ballbarUm, 0, 1000);
    const auto encoder = args.number(u"encoder-noise-arcsec"_s, 0.0, 0, 3600);
    if (const auto e = firstError(kind, amplitude, encoder))
        return std::unexpected(*e);
    n.model = *kind == u"gaussian" ? solver::NoiseModel::Gaussian : solver::NoiseModel::Uniform;
    n.ballbarUm = *amplitude;
    n.actuatorUm = *amplitude;
    n.encoderArcsec = *encoder;
    return n;
}

std::expected<solver::ErrorBounds, CommandError> errorBounds(const Arguments& args)
{
    solver::ErrorBounds b;
    const auto angle = args.number(u"error-bound-arcsec"_s, b.angleArcsec, 0, 3600);
    const auto length = args.number(u"error-bound-um"_s, b.lengthUm, 0, 10000);
    if (const auto e = firstError(angle, length))
        return std::unexpected(*e);
    b.angleArcsec = *angle;
    b.lengthUm = *length;
    return b;
}

QString errorsLabel(const QString& errors) { return errors == u"paper" || errors == u"random" ? errors : QFileInfo(errors).fileName(); }

} // namespace

CommandResult runSimulate(const QStringList& words)
{
    const auto args = Arguments::parse(u"simulate"_s, words,
                                       {u"errors"_s, u"seed"_s, u"points"_s, u"radius"_s, u"centre"_s, u"tilt-deg"_s, u"noise-um"_s,
                                        u"noise"_s, u"encoder-noise-arcsec"_s, u"plan"_s, u"out"_s, u"truth-out"_s, u"mode"_s,
                                        u"error-bound-arcsec"_s, u"error-bound-um"_s});
    if (!args)
        return std::unexpected(args.error());
    const auto errors = args->required(u"errors"_s);
    const auto out = args->required(u"out"_s);
    const auto seed = args->seed(u"seed"_s, 1);
    const auto plan = planOptions(*args);
    const auto noise = noiseOptions(*args);
    const auto mode = args->choice(u"mode"_s, {u"actuators"_s, u"central-leg"_s});
    const auto bounds = errorBounds(*args);
    if (const auto e = firstError(errors, out, plan, noise, mode, bounds))
        return std::unexpected(*e);
    if (!seed)
        return std::unexpected(seed.error());

    model::Machine truth;
    if (*errors == u"paper" || *errors == u"random") {
        truth.errors = core::truthPresetErrors(*errors == u"paper" ? core::TruthPreset::Paper : core::TruthPreset::Random, *seed, *bounds);
    } else {
        const auto content = storage::readParameterFile(*errors);
        if (!content)
            return std::unexpected(CommandError{content.error().toString()});
        truth.errors = content->values;
    }
    solver::PlanOptions planOpts = *plan;
    planOpts.seed = *seed;
    const auto measurementPlan = solver::planMeasurements(truth.geometry, planOpts);
    if (!measurementPlan)
        return std::unexpected(solverError(measurementPlan.error()));
    solver::SimulationOptions sim;
    sim.noise = *noise;
    sim.seed = *seed ^ 0x9E3779B97F4A7C15ULL;
    sim.mode = *mode == u"central-leg" ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    auto session = solver::simulateSession(truth, planOpts.centre, measurementPlan->poses, sim);
    if (!session)
        return std::unexpected(solverError(session.error()));
    session->nominalLength = planOpts.radius;
    session->notes.emplace_back("note", QStringLiteral("virtual prototype, %1 plan, %2 poses on the %3 mm hemisphere, tilt <= %4 deg, %5 noise %6 um")
                                            .arg(planOpts.kind == solver::PlanKind::Paper ? u"paper"_s : u"optimal"_s)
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
                       {u"plan"_s, planOpts.kind == solver::PlanKind::Paper ? u"paper"_s : u"optimal"_s},
                       {u"observability"_s, core::observabilityJson(measurementPlan->indices)}};
    QJsonArray planNotes;
    for (const std::string& note : measurementPlan->notes)
        planNotes.append(QString::fromStdString(note));
    result.insert(u"plan_notes"_s, planNotes);
    // The session and the truth are written together or not at all.
    QList<QPair<QString, QByteArray>> files{{*out, storage::formatSession(*session)}};
    if (args->has(u"truth-out"_s)) {
        storage::ParameterFileContent truthFile;
        truthFile.values = truth.errors;
        truthFile.metadata = QJsonObject{{u"kind"_s, u"virtual prototype truth"_s}, {u"errors"_s, errorsLabel(*errors)},
                                         {u"seed"_s, QString::number(*seed)}};
        files.append({args->value(u"truth-out"_s), storage::formatParameters(truthFile)});
        result.insert(u"truth"_s, args->value(u"truth-out"_s));
    }
    if (const auto written = storage::writeFilesAtomically(files); !written)
        return std::unexpected(CommandError{written.error().toString()});
    return result;
}

CommandResult runCalibrate(const QStringList& words)
{
    const auto args = Arguments::parse(u"calibrate"_s, words, {u"out"_s, u"report"_s, u"repeat"_s, u"loss"_s, u"loss-scale-um"_s, u"session"_s, u"db"_s},
                                       {u"no-legs"_s}, 1);
    if (!args)
        return std::unexpected(args.error());
    if (args->has(u"session"_s))
        return runCalibrateStored(*args);
    if (args->has(u"db"_s))
        return std::unexpected(CommandError{u"--db goes with --session ID; a session file is calibrated without a database"_s});
    if (args->positionals().size() != 1)
        return std::unexpected(CommandError{u"give a session file (calibrate S.csv --out M.json) or --session ID"_s});
    const auto out = args->required(u"out"_s);
    if (!out)
        return std::unexpected(out.error());
    const auto session = storage::readSessionFile(args->positionals().front());
    if (!session)
        return std::unexpected(CommandError{session.error().toString()});
    const auto options = identificationOptions(*args);
    if (!options)
        return std::unexpected(options.error());
    const auto repeat = args->integer(u"repeat"_s, 1, 1, 100000);
    if (!repeat)
        return std::unexpected(repeat.error());
    const auto summary = calibrateRepeated(model::MachineGeometry{}, *session, *options, *repeat);
    if (!summary.ok())
        return std::unexpected(calibrationFailure(summary));
    const QJsonObject report = core::calibrationReportJson(summary);
    if (const auto written = writeCalibrationOutputs(*args, summary, report,
                                                     QJsonObject{{u"session"_s, QFileInfo(args->positionals().front()).fileName()}});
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
                                 {u"created"_s, QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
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
    const auto loss = args.choice(u"loss"_s, {u"none"_s, u"huber"_s, u"cauchy"_s});
    if (!loss)
        return std::unexpected(loss.error());
    o.loss = *loss == u"huber" ? solver::RobustLoss::Huber : *loss == u"cauchy" ? solver::RobustLoss::Cauchy : solver::RobustLoss::None;
    const auto scale = args.number(u"loss-scale-um"_s, o.lossScaleUm, 1e-6, 1e6);
    if (!scale)
        return std::unexpected(scale.error());
    o.lossScaleUm = *scale;
    o.identifyLegs = !args.has(u"no-legs"_s);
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

CommandResult runCircle(const QStringList& words)
{
    const auto args = Arguments::parse(u"circle"_s, words, {u"truth"_s, u"model"_s, u"centre"_s, u"radius"_s, u"points"_s, u"mode"_s, u"out"_s},
                                       {u"allow-out-of-stroke"_s});
    if (!args)
        return std::unexpected(args.error());
    const auto truthPath = args->required(u"truth"_s);
    if (!truthPath)
        return std::unexpected(truthPath.error());
    const auto truth = machineFromParams(*truthPath);
    if (!truth)
        return std::unexpected(truth.error());
    std::optional<model::Machine> compensation;
    if (args->has(u"model"_s)) {
        const auto m = machineFromParams(args->value(u"model"_s));
        if (!m)
            return std::unexpected(m.error());
        compensation = *m;
    }
    solver::CircleOptions o;
    const auto centre = vector3<Eigen::Vector3d>(*args, u"centre"_s, o.centre);
    const auto radius = args->number(u"radius"_s, o.radius, 10, 1000);
    const auto points = args->integer(u"points"_s, o.points, 8, 100000);
    const auto mode = args->choice(u"mode"_s, {u"actuators"_s, u"central-leg"_s});
    if (const auto e = firstError(centre, radius, points, mode))
        return std::unexpected(*e);
    o.centre = *centre;
    o.radius = *radius;
    o.points = *points;
    o.mode = *mode == u"central-leg" ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    o.allowOutOfStroke = args->has(u"allow-out-of-stroke"_s);
    const auto sim = solver::simulateCircle(*truth, compensation ? &*compensation : nullptr, o);
    if (!sim)
        return std::unexpected(solverError(sim.error()));
    if (args->has(u"out"_s))
        if (const auto written = storage::writeTraceFile(args->value(u"out"_s), sim->trace); !written)
            return std::unexpected(CommandError{written.error().toString()});
    QJsonObject result = core::circleJson(*sim, o);
    result.insert(u"compensated"_s, compensation.has_value());
    return result;
}

CommandResult runMonteCarlo(const QStringList& words)
{
    const auto args = Arguments::parse(u"montecarlo"_s, words,
                                       {u"runs"_s, u"threads"_s, u"seed"_s, u"points"_s, u"plan"_s, u"radius"_s, u"centre"_s, u"tilt-deg"_s,
                                        u"noise-um"_s, u"noise"_s, u"encoder-noise-arcsec"_s, u"circle-points"_s, u"mode"_s,
                                        u"error-bound-arcsec"_s, u"error-bound-um"_s});
    if (!args)
        return std::unexpected(args.error());
    solver::MonteCarloOptions o;
    if (!args->has(u"runs"_s))
        return std::unexpected(CommandError{u"--runs is required"_s});
    const auto runs = args->integer(u"runs"_s, 100, 1, 1000000);
    const auto threads = args->integer(u"threads"_s, 2, 1, 256);
    const auto seed = args->seed(u"seed"_s, 1);
    const auto plan = planOptions(*args);
    const auto noise = noiseOptions(*args);
    const auto circlePoints = args->integer(u"circle-points"_s, 72, 8, 100000);
    const auto mode = args->choice(u"mode"_s, {u"actuators"_s, u"central-leg"_s});
    const auto bounds = errorBounds(*args);
    if (const auto e = firstError(runs, threads, plan, noise, circlePoints, mode, bounds))
        return std::unexpected(*e);
    if (!seed)
        return std::unexpected(seed.error());
    o.runs = *runs;
    o.threads = *threads;
    o.seed = *seed;
    o.plan = *plan;
    o.noise = *noise;
    o.bounds = *bounds;
    o.circle.points = *circlePoints;
    o.circle.mode = *mode == u"central-leg" ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    const auto summary = solver::runMonteCarlo(model::MachineGeometry{}, o);
    if (summary.runs == 0)
        return std::unexpected(CommandError{QString::fromStdString(summary.message), 1});
    return core::monteCarloJson(summary);
}

} // namespace hc::cli
