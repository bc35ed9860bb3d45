#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <expected>

namespace hc::storage {

class Database;

/// Name of the profile every new database holds (resources/profiles/paper-prototype.json:
/// Table 3 geometry, stroke 800 mm, Renishaw QC10 ball-bar ±0.5 µm; see defaultMachineProfile()).
inline constexpr const char16_t* kPaperPrototypeName = u"Paper prototype (Table 3)";

/// Apply the migration that brings the schema from `version − 1` to `version`, inside the
/// caller's transaction. Version 1 is the first schema (with the prototype profile); 2 adds
/// circular tests; 3 moves session notes from one text column into their own table; 4 stores
/// each circular test's role ('before', or 'after' = verifies a calibration) so that deleting
/// a calibration does not turn its verification tests into "before" tests; 5 drops the emptied
/// sessions.notes_text column; 6 adds the measurement-program fields of a profile (axis letters,
/// capture code, dwell, feed) with the spec's defaults; 7 adds the optional ball-bar standard
/// deviation and sample count of each measurement and the clock offset of a session assembled
/// from recordings; 8 is the profile tolerances (another branch; empty here); 9 adds the state of
/// each calibration (identified, compensation-exported, verified, rejected; with its reason and
/// when it changed) and indexes the imports' SHA-256; 10 adds each measurement's bar; 11 adds the
/// bars of a session's plan on several bars (sessions.plan_bars_mm).
std::expected<void, StorageError> applyMigration(Database& db, int version);

} // namespace hc::storage
