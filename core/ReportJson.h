#pragma once

// JSON of solver results, shared by the command line (stdout, --report files), the database
// (CalibrationRecord::reportJson) and the UI's exports.

#include "solver/CircularTest.h"
#include "solver/Diagnostics.h"
#include "solver/Identification.h"
#include "solver/MonteCarlo.h"
#include "solver/Planning.h"
#include "solver/Tolerances.h"

#include <QJsonObject>
#include <QString>

#include <expected>

namespace hc::core {

/// The `calibrate` report of conventions §5: {"stage1": {...}, "stage2": {...}, ...}.
QJsonObject calibrationReportJson(const solver::CalibrationSummary& summary);
/// The summary back from a stored report (CalibrationRecord::reportJson), for reopening a stored
/// calibration: the stages as written (names in the parameter catalogue's order), the excluded
/// rows and the message. Only calibrations that were a result are stored, so a report without
/// "ok" reads as one. The findings are not in the report and stay empty. Fails on bytes that
/// are not a JSON object.
std::expected<solver::CalibrationSummary, QString> calibrationSummaryFromReportJson(const QByteArray& json);
/// The `circle` output of conventions §5 plus test conditions.
QJsonObject circleJson(const solver::CircleSimulation& simulation, const solver::CircleOptions& options);
QJsonObject observabilityJson(const solver::ObservabilityIndices& indices);
QJsonObject monteCarloJson(const solver::MonteCarloSummary& summary);
/// The `diagnose` output of diagnostics.md §2: {"plane": {…}, "axes": {"d1": {…}, …},
/// "residual_rms_um": {"S", "D"}} plus the test conditions ("test"). A null figure carries its
/// reason beside it (`…_reason`).
QJsonObject diagnosticsJson(const solver::TraceDiagnostics& diagnostics, const model::CircularTrace& trace);
/// A test's verdict against a profile's tolerances (solver::judge): {"overall": "pass" | "fail" |
/// "unknown", "smallest_margin": m | null, "closest_figure": name | null, "figures": [{"figure", "state", "value", "limit",
/// "margin"} or, for a figure the test cannot see, {"figure", "state": "unknown", "limit",
/// "reason"}]}. Values, limits and margins are in the figure's unit: µm, arcsec for the backlash
/// of an angular axis, ms for a lag. Only for limits that are set (no verdict, no object).
QJsonObject verdictJson(const solver::TestVerdict& verdict);

} // namespace hc::core
