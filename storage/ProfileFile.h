#pragma once

// A machine profile as a JSON file, `hybridcal-profile/1`: the nominal geometry (Table 3), the
// wrist limit, the ball-bar, the measurement-program fields (optional object "program":
// axis_letters, capture_code, dwell_s, feed_mm_per_min; a file without it gets the defaults) and
// notes. The default profile every new database holds ships as
// such a file in resources/profiles/ (compiled in as :/profiles/paper-prototype.json).

#include "storage/FileError.h"
#include "storage/Records.h"

#include <QByteArray>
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

/// The profile every new database is created with (resources/profiles/paper-prototype.json).
std::expected<MachineProfile, FileError> defaultMachineProfile();

} // namespace hc::storage
