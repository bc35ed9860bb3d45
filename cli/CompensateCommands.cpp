// Compensated programs (machine-io §4): `compensate` turns a tool path into the axis program of
// §1 on a model, `run-program` runs an axis program on a (virtual) machine and reports the tool
// tip it draws.

#include "cli/Commands.h"

#include "core/CompensateJob.h"
#include "solver/ToolPathCompensation.h"
#include "solver/ToolPathRun.h"
#include "storage/AtomicFile.h"
#include "storage/AxisProgramFile.h"
#include "storage/NumberFormat.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "storage/ToolPathFile.h"

#include <QFileInfo>

#include <optional>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

std::expected<model::MachineGeometry, CommandError> profileGeometry(const Arguments& args)
{
    if (!args.has(u"profile"_s)) {
        if (args.has(u"db"_s))
            return std::unexpected(CommandError{u"--db goes with --profile NAME (the machine's geometry) or --calibration ID"_s});
        return model::MachineGeometry{};
    }
    const auto opened = openProfile(args, args.value(u"profile"_s), core::DatabaseCreation::MustExist, ProfileCheck::InDatabase);
    if (!opened)
        return std::unexpected(opened.error());
    return opened->profile.geometry;
}

/// `--calibration ID`: the stored calibration's model (its profile's geometry and estimates),
/// refused when the calibration cannot take an export (rejected).
struct StoredModel {
    model::Machine machine;
    qint64 calibrationId = 0;
    QString profileName;
};

std::expected<StoredModel, CommandError> storedModel(const Arguments& args, storage::Database& db)
{
    bool ok = false;
    const qint64 id = args.value(u"calibration"_s).toLongLong(&ok);
    if (!ok || id <= 0)
        return std::unexpected(CommandError{u"--calibration '%1' is not a record id (a positive integer)"_s.arg(args.value(u"calibration"_s))});
    const auto calibration = storage::CalibrationRepository(db).get(id);
    if (!calibration)
        return std::unexpected(storageFailure(calibration.error()));
    if (const auto allowed = storage::transition(id, calibration->state, storage::CalibrationEvent::CompensationExported); !allowed)
        return std::unexpected(CommandError{allowed.error()});
    const auto session = storage::SessionRepository(db).get(calibration->sessionId);
    if (!session)
        return std::unexpected(storageFailure(session.error()));
    const auto profile = storage::ProfileRepository(db).get(session->profileId);
    if (!profile)
        return std::unexpected(storageFailure(profile.error()));
    return StoredModel{model::Machine{profile->geometry, calibration->estimate}, id, profile->name};
}

} // namespace

static CommandResult runCompensate(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s}); !targets)
        return std::unexpected(targets.error());
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give one tool path: compensate PATH --out P.nc"_s});
    const QString input = args.positionals().front();
    const auto out = args.required(u"out"_s);
    const auto frame = args.numbers(u"frame"_s, 6);
    const auto tolerance = args.number(u"tolerance-um"_s);
    const auto angle = args.number(u"angle-tolerance-arcsec"_s);
    const auto threads = args.integer(u"threads"_s);
    if (const auto e = firstError(out, frame, tolerance, angle, threads))
        return std::unexpected(*e);
    const QString modelPath = args.value(u"model"_s);
    const bool stored = args.has(u"calibration"_s);
    if (stored && (args.has(u"model"_s) || args.has(u"profile"_s)))
        return std::unexpected(CommandError{u"--calibration ID brings its own model and profile: give it without --model and --profile"_s});
    std::optional<storage::Database> db;
    std::optional<StoredModel> calibration;
    std::expected<model::Machine, CommandError> machine = model::Machine{};
    if (stored) {
        auto opened = openDatabase(args, core::DatabaseCreation::MustExist);
        if (!opened)
            return std::unexpected(opened.error());
        db.emplace(std::move(*opened));
        auto found = storedModel(args, *db);
        if (!found)
            return std::unexpected(found.error());
        calibration = std::move(*found);
        machine = calibration->machine;
    } else {
        machine = loadModel(args, u"model"_s);
        if (!machine)
            return std::unexpected(machine.error());
        const auto geometry = profileGeometry(args);
        if (!geometry)
            return std::unexpected(geometry.error());
        machine->geometry = *geometry;
    }
    solver::ToolPathCompensationOptions options;
    options.frame.origin = frame->head<3>();
    options.frame.rotationDeg = frame->tail<3>();
    options.toleranceUm = *tolerance;
    options.angleToleranceArcsec = *angle;
    options.threads = *threads;
    if (const std::string problem = options.validate(); !problem.empty())
        return std::unexpected(CommandError{QString::fromStdString(problem)});

    core::CompensateParams params;
    params.input = input;
    params.output = *out;
    params.machine = *machine;
    params.modelLabel = calibration ? u"calibration %1"_s.arg(calibration->calibrationId)
                                    : modelPath.isEmpty() ? QString() : QFileInfo(modelPath).fileName();
    params.profileLabel = calibration ? calibration->profileName : args.value(u"profile"_s);
    params.options = options;
    const auto result = core::compensateProgram(params);
    if (!result)
        return std::unexpected(CommandError{result.error().message, result.error().exitCode});
    const solver::ToolPathCompensationSummary& summary = result->summary;
    const double seconds = result->seconds;
    // The program is written: the calibration's compensation is exported (the program stays
    // written when the database refuses, which the exit code says).
    std::optional<storage::CalibrationState> state;
    if (calibration) {
        const auto applied = storage::CalibrationRepository(*db).apply(calibration->calibrationId, storage::CalibrationEvent::CompensationExported);
        if (!applied)
            return std::unexpected(CommandError{u"the program %1 was written, but the calibration's state was not stored: %2"_s.arg(
                                                    *out, applied.error().message),
                                                1});
        state = *applied;
    }
    QJsonObject json{
        {u"input_blocks"_s, static_cast<double>(summary.inputItems)},
        {u"input_points"_s, static_cast<double>(summary.inputPoints)},
        {u"output_blocks"_s, static_cast<double>(summary.outputBlocks)},
        {u"inserted_blocks"_s, static_cast<double>(summary.insertedBlocks)},
        {u"max_chord_deviation_um"_s, summary.maxChordDeviationUm},
        {u"max_angle_deviation_arcsec"_s, summary.maxAngleDeviationArcsec},
        {u"seconds"_s, seconds},
        {u"blocks_per_second"_s, seconds > 0 ? static_cast<double>(summary.outputBlocks) / seconds : 0.0},
        {u"run_seconds"_s, summary.runSeconds},
        {u"format"_s, core::toolPathFormatName(result->format)},
        {u"compensated"_s, !modelPath.isEmpty() || calibration.has_value()},
        {u"feed_given"_s, result->feedGiven},
        {u"program"_s, *out},
    };
    if (calibration) {
        json.insert(u"calibration_id"_s, calibration->calibrationId);
        json.insert(u"calibration_state"_s, storage::stateName(*state));
    }
    return json;
}

static CommandResult runRunProgram(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s}); !targets)
        return std::unexpected(targets.error());
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give one axis program: run-program P.nc --truth T.json"_s});
    const QString program = args.positionals().front();
    const auto truth = loadModel(args, u"truth"_s, ModelOption::Required);
    if (!truth)
        return std::unexpected(truth.error());
    const QString truthPath = args.value(u"truth"_s);

    std::optional<storage::AtomicStreamWriter> tips;
    if (args.has(u"out"_s)) {
        tips.emplace(args.value(u"out"_s));
        if (auto opened = tips->open(); !opened)
            return std::unexpected(CommandError{opened.error().toString()});
        const QByteArray head = "# hybridcal program run\n# program: " + QFileInfo(program).fileName().toUtf8() + "\n# truth: "
                                + QFileInfo(truthPath).fileName().toUtf8()
                                + "\nline,s,x_mm,y_mm,z_mm,wx,wy,wz,d1_mm,d2_mm,d3_mm,theta4_deg,theta5_deg\n";
        if (auto w = tips->write(head); !w)
            return std::unexpected(CommandError{w.error().toString()});
    }
    QByteArray row;
    solver::AxisProgramRunner runner(*truth, {}, [&](const solver::ProgramSample& s) -> std::expected<void, std::string> {
        if (!tips)
            return {};
        row = QByteArray::number(s.line);
        row += ',' + storage::formatNumber(s.s);
        for (int i = 0; i < 3; ++i)
            row += ',' + storage::formatNumber(s.q[i]);
        for (int i = 0; i < 3; ++i)
            row += ',' + storage::formatNumber(s.w[i]);
        for (int i = 0; i < 5; ++i)
            row += ',' + storage::formatNumber(s.axes[i]);
        row += '\n';
        if (auto w = tips->write(row); !w)
            return std::unexpected(w.error().toString().toStdString());
        return {};
    });
    std::optional<QString> runFailure;
    const auto read = storage::readAxisProgram(program, [&](const model::AxisBlock& block) -> std::expected<void, storage::FileError> {
        if (auto added = runner.add(block); !added) {
            runFailure = QString::fromStdString(added.error());
            return std::unexpected(storage::FileError{program, block.line, 0, *runFailure});
        }
        return {};
    });
    if (runFailure)
        return std::unexpected(CommandError{u"%1: %2"_s.arg(program, *runFailure), 1});
    if (!read)
        return std::unexpected(CommandError{read.error().toString()});
    if (tips)
        if (auto committed = tips->commit(); !committed)
            return std::unexpected(CommandError{committed.error().toString()});
    const solver::ProgramRunSummary& s = runner.summary();
    QJsonObject result{{u"program_kind"_s, QString::fromStdString(read->header.kind)},
                       {u"blocks"_s, static_cast<double>(s.blocks)},
                       {u"motion_blocks"_s, static_cast<double>(s.motionBlocks)},
                       {u"samples"_s, static_cast<double>(s.samples)},
                       {u"path_mm"_s, s.pathMm},
                       {u"run_seconds"_s, s.runSeconds}};
    if (tips)
        result.insert(u"tips"_s, args.value(u"out"_s));
    return result;
}

CommandInfo compensateCommand()
{
    const solver::ToolPathCompensationOptions o;
    return {{.name = u"compensate"_s,
             .summary = u"recompute a tool path (CSV, G-code subset, APT CL) as an axis program on the calibrated model"_s,
             .positional = u"PATH"_s,
             .details = u"Each block is the compensated inverse kinematics of an intended pose (nominal without --model: the uncompensated "
                        u"program). Blocks are inserted until the model's tool tip stays within --tolerance-um of the intended segment and "
                        u"its axis within --angle-tolerance-arcsec. A path outside the strokes or through the singularity is refused with "
                        u"its line, and nothing is written."_s,
             .options = {valueOption(u"model"_s, u"M.json"_s, u"the identified model (default: nominal, uncompensated)"_s),
                         valueOption(u"profile"_s, u"NAME"_s, u"take the machine's geometry from this stored profile"_s),
                         valueOption(u"calibration"_s, u"ID"_s,
                                     u"instead of --model and --profile: a stored calibration (marked compensation-exported)"_s),
                         databaseOption(),
                         valueOption(u"frame"_s, u"x,y,z,a,b,c"_s,
                                     u"work-piece frame in frame A: origin (mm), rotations about x, then y, then z (deg)"_s, u"0,0,0,0,0,0"_s),
                         realOption(u"tolerance-um"_s, u"um"_s, u"largest tool-tip deviation from the intended segment (µm)"_s, o.toleranceUm,
                                    0.01, 10000),
                         realOption(u"angle-tolerance-arcsec"_s, u"arcsec"_s, u"largest tool-axis deviation (arc seconds)"_s,
                                    o.angleToleranceArcsec, 0.01, 36000),
                         integerOption(u"threads"_s, u"N"_s, u"worker threads (the program does not depend on them)"_s, o.threads, 1, 256),
                         requiredOption(u"out"_s, u"P.nc"_s, u"the axis program to write"_s)}},
            &runCompensate};
}

CommandInfo runProgramCommand()
{
    return {{.name = u"run-program"_s,
             .summary = u"run an axis program on the virtual prototype: the tool tip its true machine draws"_s,
             .positional = u"P.nc"_s,
             .details = u"The controller interpolates the five axis words linearly between blocks; each block is sampled so that no actuator "
                        u"moves more than 0.05 mm and no wrist axis more than 0.01° between samples."_s,
             .options = {requiredOption(u"truth"_s, u"T.json"_s, u"the prototype's true errors"_s),
                         valueOption(u"out"_s, u"tips.csv"_s, u"also write the sampled tool tips and axes"_s)}},
            &runRunProgram};
}

} // namespace hc::cli
