#pragma once

#include "model/CircularTrace.h"
#include "storage/CsvReader.h"
#include "storage/FileError.h"

#include <QByteArray>
#include <QString>

#include <expected>

namespace hc::storage {

/// Most samples one circular-test trace may hold.
inline constexpr std::size_t kMaxTraceSamples = 200'000;
/// The limits of a trace file, the same for every reader of one (import-trace, the viewer).
inline constexpr CsvLimits kTraceFileLimits{32 * 1024 * 1024, kMaxTraceSamples};

/// Parse a circular-test trace CSV (conventions §4), refusing anything malformed with its
/// file, line and column: two samples of one direction at the same angle are a duplicated row
/// ("line N repeats line M"). Within `limits`, never above kTraceFileLimits.
std::expected<model::CircularTrace, FileError> parseTrace(const QByteArray& bytes, const QString& fileName,
                                                          const CsvLimits& limits = kTraceFileLimits);
/// Read and parse a trace file within kTraceFileLimits.
std::expected<model::CircularTrace, FileError> readTraceFile(const QString& path);
QByteArray formatTrace(const model::CircularTrace& trace);
std::expected<void, FileError> writeTraceFile(const QString& path, const model::CircularTrace& trace);

} // namespace hc::storage
