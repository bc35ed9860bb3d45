#pragma once

#include "storage/FileError.h"

#include <QByteArray>
#include <QString>

#include <Eigen/Core>

#include <array>
#include <expected>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

namespace hc::storage {

/// A '#'-commented CSV file with `# key: value` metadata and a header row (conventions §4),
/// split into cells but not interpreted. Cells are views into `bytes`.
struct CsvContent {
    struct Meta {
        std::string key;
        std::string value;
        int line = 0;
    };
    struct Row {
        int line = 0;
        std::vector<std::string_view> cells; ///< in the order of the expected columns
        std::vector<int> columns;            ///< 1-based character column of each cell
    };
    QString fileName;
    QByteArray bytes;
    std::vector<Meta> metadata;
    std::vector<Row> rows;
    int headerLine = 0;
    std::vector<bool> present; ///< per expected column: in the header (optional ones may be absent)

    /// A located error for cell `index` of `row`.
    FileError errorAt(const Row& row, std::size_t index, const QString& message) const;
    /// The number in cell `index`, or an error naming file, line, column and the column name.
    std::expected<double, FileError> number(const Row& row, std::size_t index, std::string_view columnName) const;
    const Meta* meta(std::string_view key) const;
    /// An error for a known metadata key given twice (notes may repeat).
    std::optional<FileError> repeatedKey(const std::vector<std::string_view>& known) const;
};

struct CsvLimits {
    qint64 maxBytes = 64 * 1024 * 1024;
    std::size_t maxRows = 1'000'000;
};

/// Split `bytes` and map the header onto `columns` (any order; missing, unknown or repeated
/// columns are errors, except that the last `optionalColumns` of `columns` may be absent: their
/// cells are then empty and `present` says so). Empty files and files without rows are errors.
std::expected<CsvContent, FileError> parseCsv(QByteArray bytes, const QString& fileName,
                                              const std::vector<std::string_view>& columns,
                                              const CsvLimits& limits = {}, std::size_t optionalColumns = 0);
/// Read a file (refusing it when over `limits.maxBytes`) and parse it.
std::expected<CsvContent, FileError> readCsvFile(const QString& path, const std::vector<std::string_view>& columns,
                                                 const CsvLimits& limits = {});

/// The whole of a regular file no larger than `maxBytes`, or why it cannot be read (FIFOs,
/// devices and folders are refused before they are opened).
std::expected<QByteArray, FileError> readWholeFile(const QString& path, qint64 maxBytes = 64 * 1024 * 1024);

/// `# key: value` metadata lines: the centre as x,y,z, and notes kept as they were read.
QByteArray metadataLine(const char* key, const QByteArray& value);
QByteArray centreMetadata(const Eigen::Vector3d& centre);
QByteArray notesMetadata(const std::vector<std::pair<std::string, std::string>>& notes);

/// Parse "x,y,z" (metadata value) as three finite numbers.
std::expected<std::array<double, 3>, QString> parseTriple(std::string_view text);

} // namespace hc::storage
