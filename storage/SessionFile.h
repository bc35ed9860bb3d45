#pragma once

#include "model/Measurement.h"
#include "storage/CsvReader.h"
#include "storage/AtomicFile.h" // writeFileAtomically, for the writers of every file kind
#include "storage/FileError.h"

#include <QByteArray>
#include <QList>
#include <QPair>
#include <QString>

#include <expected>

namespace hc::storage {

/// The limits of a session file, the same for every reader of one (import, `calibrate S.csv`,
/// the wizard): larger files are refused unread, and more rows are refused while parsing.
inline constexpr CsvLimits kSessionFileLimits{32 * 1024 * 1024, 100'000};

/// Columns of a measurement session (conventions §4), in file order.
const std::vector<std::string_view>& sessionColumns();
/// The optional columns after `length_mm` of a session assembled from recordings (machine-io
/// §3): `length_std_um,samples`, the ball-bar's standard deviation over the dwell and its sample
/// count. Both or neither. Then, for a session on several bars (issue 9), `bar_nominal_mm`: the
/// nominal length of the bar each pose was measured with (absent: every pose on the session's
/// `ballbar_nominal_mm`).
const std::vector<std::string_view>& sessionOptionalColumns();

/// Parse a session CSV. Every malformed cell, row or metadata value is refused with its file,
/// line and column; duplicate poses ("line N repeats line M"), non-positive lengths and more
/// than `limits` (never above kSessionFileLimits) allow are refused too.
std::expected<model::MeasurementSession, FileError> parseSession(const QByteArray& bytes, const QString& fileName,
                                                                 const CsvLimits& limits = kSessionFileLimits);
/// Read and parse a session file within kSessionFileLimits.
std::expected<model::MeasurementSession, FileError> readSessionFile(const QString& path);

/// Session CSV text; reading it back gives numerically identical values. The optional columns
/// are written when every measurement has both values, `# clock_offset_s` when it is known.
QByteArray formatSession(const model::MeasurementSession& session);
/// Write atomically (temporary file, then rename): a failed write leaves the old file intact.
std::expected<void, FileError> writeSessionFile(const QString& path, const model::MeasurementSession& session);

} // namespace hc::storage
