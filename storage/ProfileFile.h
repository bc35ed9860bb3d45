#pragma once

// A machine profile as a JSON file, `hybridcal-profile/1`: the nominal geometry (Table 3), the
// wrist limit, the ball-bar, the measurement-program fields (optional object "program":
// axis_letters, capture_code, dwell_s, feed_mm_per_min; a file without it gets the defaults), the
// actuator screw pitch of the cyclic error (optional "screw_pitch_mm", default 10), the
// acceptance limits of the circular test (optional object "tolerances", see tolerancesJson; a
// file without it sets no limit) and notes. The default profile every new database holds ships as
// such a file in resources/profiles/ (compiled in as :/profiles/paper-prototype.json).

#include "storage/FileError.h"
#include "storage/Records.h"

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <expected>

namespace hc::storage {

inline constexpr const char* kProfileFormat = "hybridcal-profile/1";

/// Parse and validate: the format tag, every key known, every number finite and within the
/// profile's limits (the same the profile editor enforces); errors name the file and the key.
std::expected<MachineProfile, FileError> parseProfile(const QByteArray& bytes, const QString& fileName);
std::expected<MachineProfile, FileError> readProfileFile(const QString& path);

/// JSON text; parseProfile reads it back to an equal profile (id and times are not written).
QByteArray formatProfile(const MachineProfile& profile);

/// A profile's acceptance limits as the profile file and the database's profiles.tolerances
/// column hold them: "G_um", "G_bidirectional_um", "H_um", "cyclic_um" (µm) and "backlash",
/// "lag_ms" (lists of five, one per machine axis d1 d2 d3 θ4 θ5, null where the axis has no
/// limit; backlash in µm for a linear and arcsec for an angular axis). A limit not set is left
/// out; no limit at all is {}.
QJsonObject tolerancesJson(const model::Tolerances& tolerances);
/// Read it back strictly: an object with only those keys, every limit a positive finite number
/// (at most 1e6), each list exactly five entries of numbers or null. The error names the field.
std::expected<model::Tolerances, QString> tolerancesFromJson(const QJsonValue& value);

/// The profile every new database is created with (resources/profiles/paper-prototype.json).
std::expected<MachineProfile, FileError> defaultMachineProfile();

} // namespace hc::storage
