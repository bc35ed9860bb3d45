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

/// Parse a circular-test trace CSV (conventions §4), refusing anything malformed with its
/// file, line and column: two samples of one direction at the same angle are a duplicated row
/// ("line N repeats line M"). At most min(limits.maxRows, kMaxTraceSamples) samples.
std::expected<model::CircularTrace, FileError> parseTrace(const QByteArray& bytes, const QString& fileName,
                                                          const CsvLimits& limits = {});
std::expected<model::CircularTrace, FileError> readTraceFile(const QString& path);
QByteArray formatTrace(const model::CircularTrace& trace);
std::expected<void, FileError> writeTraceFile(const QString& path, const model::CircularTrace& trace);

} // namespace hc::storage
