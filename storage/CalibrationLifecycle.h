#pragma once

// The life of a stored calibration (issue 12, "Resumable work"): measured → identified →
// compensation exported → verified, or rejected with a reason. The transitions are defined here
// and nowhere else; the repositories apply them inside their write transactions, the CLI and the
// window only ask for them.

#include <QString>

#include <expected>
#include <optional>

namespace hc::storage {

enum class CalibrationState {
    Measured,             ///< a session that has no calibration yet (never stored on a calibration)
    Identified,           ///< the errors were identified and stored
    CompensationExported, ///< its parameter file or a compensated program was written
    Verified,             ///< an "after" circular test is linked to it
    Rejected,             ///< the operator rejected it, with a reason
};

/// What happens to a calibration.
enum class CalibrationEvent {
    CompensationExported, ///< a parameter file or a compensated program was written from it
    AfterTestLinked,      ///< a circular test measured with its compensation was linked to it
    Rejected,             ///< the operator rejects it (a reason is required)
};

/// The word stored in calibrations.state and printed by the CLI: "measured", "identified",
/// "compensation-exported", "verified", "rejected".
QString stateName(CalibrationState state);
std::optional<CalibrationState> stateFromName(const QString& name);
QString eventName(CalibrationEvent event);

/// The state after `event`, or why the event is refused (one sentence naming the calibration):
///   - exporting the compensation: identified → compensation exported; exported again or
///     verified: the state stays (a verified calibration is not set back by another export);
///   - linking an after-test: identified or compensation exported → verified; verified stays
///     verified (a further test);
///   - rejecting (a non-empty reason): identified, compensation exported or verified → rejected;
///   - a rejected calibration takes no further event, a measured session none of these.
std::expected<CalibrationState, QString> transition(qint64 calibrationId, CalibrationState from, CalibrationEvent event,
                                                    const QString& reason = {});

/// The step at which a stored calibration is continued: after identification, export the
/// compensation; after the export, verify; verified or rejected: nothing is left but the review.
enum class NextStep { Identify, ExportCompensation, Verify, Review };
NextStep nextStep(CalibrationState state);

} // namespace hc::storage
