#pragma once

// Tool paths in the three input forms of machine-io §4 -- the CSV tool path, the G-code subset
// with tool vectors, APT CL data -- read strictly and as a stream: each item goes to a callback
// as soon as its line is read, in constant memory. Anything outside the subset is refused with
// file:line:column, never guessed.

#include "model/ToolPath.h"
#include "storage/FileError.h"

#include <QString>

#include <expected>
#include <functional>

namespace hc::storage {

enum class ToolPathFormat { Csv, GCode, Apt };

/// Called for each item in input order; an error stops the reading and is returned.
using ToolPathSink = std::function<std::expected<void, FileError>(const model::ToolPathItem&)>;

/// Told now and then (every 4096 lines) how far the reading is: bytes read of the file's size.
using ToolPathProgress = std::function<void(qint64 position, qint64 size)>;

struct ToolPathInfo {
    ToolPathFormat format = ToolPathFormat::GCode;
    qint64 items = 0;  ///< items passed to the callback
    qint64 points = 0; ///< of which points
    bool feedGiven = false; ///< a CSV with a feed column, or any F / FEDRAT
};

/// The form of a file: CSV when its first line is "# hybridcal tool path" or it ends in .csv, APT for the
/// extensions .apt .cl .cls .aptsource, else the G-code subset.
std::expected<ToolPathFormat, FileError> detectToolPathFormat(const QString& path);

/// Reads a tool path of the given form. Refused with line and column: a malformed number, a
/// zero tool vector, a motion before the position (X Y Z) and the tool vector (I J K) are all
/// known, G91 / G20 / any G word outside the subset (arcs, cycles, G93, G95 …), an unknown
/// address, a G01 before any feed, a non-positive feed, anything after M02/M30.
std::expected<ToolPathInfo, FileError> readToolPath(const QString& path, ToolPathFormat format, const ToolPathSink& onItem,
                                                    const ToolPathProgress& onProgress = {});
/// As above, the form detected.
std::expected<ToolPathInfo, FileError> readToolPath(const QString& path, const ToolPathSink& onItem);

} // namespace hc::storage
