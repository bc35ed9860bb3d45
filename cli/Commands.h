#pragma once

#include "cli/Arguments.h"
#include "model/Kinematics.h"
#include "solver/Identification.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <expected>

namespace hc::cli {

/// A headless command: arguments after the command name in, JSON for stdout out (an object, or
/// a list for the listing commands).
using CommandResult = std::expected<QJsonValue, CommandError>;
using CommandFunction = CommandResult (*)(const QStringList& words);

struct CommandInfo {
    QString name;
    QString synopsis;
    CommandFunction run = nullptr;
};

const QList<CommandInfo>& commandTable();
/// Add a command that lives outside this library (the executable's `snapshot`, which needs
/// QtWidgets): registered by main() before the command line is read.
void registerCommand(const CommandInfo& command);
const CommandInfo* findCommand(const QString& name);
/// Run a command: its JSON on stdout, a one-line reason on stderr and a non-zero exit on failure.
int runCommand(const CommandInfo& command, const QStringList& words);
QString usage();

// Kinematics (KinematicsCommands.cpp)
CommandResult runForwardKinematics(const QStringList& words);
CommandResult runInverseKinematics(const QStringList& words);
// Calibration engine (CalibrationCommands.cpp)
CommandResult runSimulate(const QStringList& words);
CommandResult runCalibrate(const QStringList& words);
CommandResult runCircle(const QStringList& words);
CommandResult runMonteCarlo(const QStringList& words);
std::expected<solver::IdentificationOptions, CommandError> identificationOptions(const Arguments& args);
/// Calibrate `repeat` times; the stages' solve_seconds become the medians.
solver::CalibrationSummary calibrateRepeated(const model::MachineGeometry& geometry, const model::MeasurementSession& session,
                                             const solver::IdentificationOptions& options, int repeat);
/// Exit 2 when the input was refused before solving, 1 when the computation failed.
CommandError calibrationFailure(const solver::CalibrationSummary& summary);
/// `--out` (model with 1σ and `source` metadata) and `--report`, written together or not at all.
std::expected<void, CommandError> writeCalibrationOutputs(const Arguments& args, const solver::CalibrationSummary& summary,
                                                          const QJsonObject& report, const QJsonObject& source);
/// `calibrate --session ID`: calibrate a stored session and store the result (StorageCommands.cpp).
CommandResult runCalibrateStored(const Arguments& args);
// Storage (StorageCommands.cpp); each takes --db FILE.sqlite|postgresql://… (default $HYBRIDCAL_DB or the app-data file)
CommandResult runProfiles(const QStringList& words);
CommandResult runImportSession(const QStringList& words);
CommandResult runSessions(const QStringList& words);
CommandResult runExportSession(const QStringList& words);
CommandResult runImportTrace(const QStringList& words);

// Shared helpers
QJsonArray jsonArray(const Eigen::VectorXd& v);
/// Nominal machine, or the nominal geometry with the error parameters of `paramsPath`.
std::expected<model::Machine, CommandError> machineFromParams(const QString& paramsPath);

} // namespace hc::cli
