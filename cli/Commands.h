#pragma once

#include "cli/Arguments.h"
#include "core/CommandDatabase.h"
#include "model/Kinematics.h"
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Diagnostics.h"
#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <expected>

namespace hc::cli {

/// A headless command: its parsed arguments in, JSON for stdout out (an object, or a list for
/// the listing commands).
using CommandResult = std::expected<QJsonValue, CommandError>;
using CommandFunction = CommandResult (*)(const Arguments& args);

/// A command: its table (name, summary, options: what is parsed and what `--help` prints) and
/// what it runs.
struct CommandInfo {
    CommandSpec spec;
    CommandFunction run = nullptr;
};

const QList<CommandInfo>& commandTable();
/// Add a command that lives outside this library (the executable's `snapshot`, which needs
/// QtWidgets): registered by main() before the command line is read.
void registerCommand(const CommandInfo& command);
const CommandInfo* findCommand(const QString& name);
/// Run a command: parse `words` with its table, then its JSON on stdout, or its help on stdout
/// (`-h`, `--help`), or a one-line reason on stderr and a non-zero exit on failure.
int runCommand(const CommandInfo& command, const QStringList& words);
/// `hybridcal --help`: every command with its one-line summary.
QString usage();

// Kinematics (KinematicsCommands.cpp)
CommandInfo forwardKinematicsCommand();
CommandInfo inverseKinematicsCommand();
// Calibration engine (CalibrationCommands.cpp)
CommandInfo simulateCommand();
CommandInfo calibrateCommand();
CommandInfo circleCommand();
CommandInfo monteCarloCommand();
// Diagnostics (DiagnoseCommand.cpp)
CommandInfo diagnoseCommand();
std::expected<solver::IdentificationOptions, CommandError> identificationOptions(const Arguments& args);
/// Calibrate `repeat` times; the stages' solve_seconds become the medians.
solver::CalibrationSummary calibrateRepeated(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                                             const solver::IdentificationOptions& options, int repeat);
/// Exit 2 when the input was refused before solving, 1 when the computation failed.
CommandError calibrationFailure(const solver::CalibrationSummary& summary);
/// `--out` (model with 1σ and `source` metadata) and `--report`, written together or not at all.
/// The targets of the output options among `options` that are given: refused (exit 2, naming
/// the path) when one exists and is not a regular file, before the command does any work.
std::expected<void, CommandError> checkOutputTargets(const Arguments& args, const QStringList& options);
std::expected<void, CommandError> writeCalibrationOutputs(const Arguments& args, const solver::CalibrationSummary& summary,
                                                          const QJsonObject& report, const QJsonObject& source);
/// `calibrate --session ID`: calibrate a stored session and store the result (StoredCalibrationCommand.cpp).
CommandResult runCalibrateStored(const Arguments& args);
// Compensated programs (CompensateCommands.cpp)
CommandInfo compensateCommand();
CommandInfo runProgramCommand();
// Recordings (AssembleCommands.cpp)
CommandInfo assembleCommand();
CommandInfo simulateRecordingsCommand();
// Storage (StorageCommands.cpp); each takes --db FILE.sqlite|postgresql://… (default $HYBRIDCAL_DB or the app-data file)
CommandInfo profilesCommand();
CommandInfo importSessionCommand();
CommandInfo sessionsCommand();
CommandInfo exportSessionCommand();
CommandInfo importTraceCommand();
CommandInfo calibrationStateCommand();
/// The `--db` option of every storage command.
OptionSpec databaseOption();
/// The one exit-code rule for storage failures: 1 when the database itself failed (SQL error,
/// busy), 2 for everything the user can correct (no such database, record or profile, a refused
/// file).
CommandError storageFailure(const storage::StorageError& error);
/// The database of a storage command (`--db`, see core::openCommandDatabase), its failure under
/// the rule of storageFailure.
std::expected<storage::Database, CommandError> openDatabase(const Arguments& args, core::DatabaseCreation creation);
/// A database of openDatabase and the stored profile `profileName` in it.
struct ProfileInDatabase {
    storage::Database db;
    storage::MachineProfile profile;
};
/// Whether an unknown profile name is refused before the database is opened (so that it creates
/// no database), or by the lookup in the opened one.
enum class ProfileCheck { BeforeOpening, InDatabase };
/// The preamble of the commands that store or read under a named profile: open `--db`, look the
/// profile up, each failure under the rule of storageFailure.
std::expected<ProfileInDatabase, CommandError> openProfile(const Arguments& args, const QString& profileName,
                                                           core::DatabaseCreation creation, ProfileCheck check);

/// The stored profile `--profile NAME` names (in `--db`), none without the option; `--db` alone is
/// refused ("--db goes with --profile NAME (what)"). An unknown name creates no database.
std::expected<std::optional<storage::MachineProfile>, CommandError> namedProfile(const Arguments& args, const QString& what);
/// The "verdict" object of a test against `profile`'s tolerances (core::verdictJson), none when it
/// sets no limit. Without diagnostics the axis limits are unknown.
std::optional<QJsonObject> verdictFor(const storage::MachineProfile& profile, const model::CircularTrace& trace,
                                      const solver::TraceDiagnostics* diagnostics);
// Comparing two stored calibrations (CompareCommand.cpp)
CommandInfo compareCommand();

// Measurement programs (ProgramCommand.cpp)
CommandInfo programCommand();

// Shared helpers
QJsonArray jsonArray(const Eigen::VectorXd& v);
/// `--NAME x,y,z`.
std::expected<Eigen::Vector3d, CommandError> vector3(const Arguments& args, const QString& name);
/// The plan options every planning command shares (--plan --points --radius --centre --tilt-deg) and their values.
QList<OptionSpec> planOptionTable();
/// `--bars profile` (the profile's bars) is left to the caller when `barsFromProfile`, an error else.
std::expected<solver::PlanOptions, CommandError> planOptions(const Arguments& args, bool barsFromProfile = false);
/// "paper", "optimal" or "task", as --plan spells it.
QString planKindName(solver::PlanKind kind);
/// The task plan's predicted figures for its task (circular test), beside O1–O5; empty for the
/// other plans.
QJsonObject taskPlanJson(const solver::MeasurementPlan& plan);
/// How a plan offered several bars chose (the bars offered, both predictions, the bar of each
/// pose); empty when it was offered one.
QJsonObject barChoiceJson(const solver::MeasurementPlan& plan);
/// Nominal machine, or the nominal geometry with the error parameters of `paramsPath`.
std::expected<model::Machine, CommandError> machineFromParams(const QString& paramsPath);
/// Whether a parameter-file option may be left out (then the machine is nominal).
enum class ModelOption { NominalWhenAbsent, Required };
/// The machine of a parameter-file option (`--truth T.json`, `--model M.json`, `--params P.json`):
/// machineFromParams of its value; a Required option left out is the usual "--NAME is required".
std::expected<model::Machine, CommandError> loadModel(const Arguments& args, const QString& option,
                                                      ModelOption presence = ModelOption::NominalWhenAbsent);

} // namespace hc::cli
