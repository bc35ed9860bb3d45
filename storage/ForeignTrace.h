#pragma once

// Circular-test traces exported by other instruments' software: text with a column mapping
// (issue 11, "Other instruments' files"). As strict as the native reader: a cell that does not
// parse is an error with its line and column, never a silent zero.

#include "model/CircularTrace.h"
#include "storage/FileError.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <expected>
#include <optional>
#include <vector>

namespace hc::storage {

enum class DeviationUnit { Micrometre, Millimetre, Inch };

/// How a foreign text file maps onto a trace. Columns are 1-based; 0 = not in the file.
struct ForeignTraceMapping {
    char delimiter = ',';      ///< ',', ';', '\t' or ' ' (a run of blanks is one separator)
    bool decimalComma = false; ///< numbers written "1,5" (then the delimiter cannot be ',')
    int skipLines = 0;         ///< header lines before the first row

    int angleColumn = 1;       ///< angle in degrees; 0: computed from timeColumn
    int timeColumn = 0;        ///< seconds; used when angleColumn is 0: angle = start ± feed·t / radius
    double startAngleDeg = 0;  ///< the angle of each direction's first row (time mapping)

    int deviationColumn = 2;
    DeviationUnit unit = DeviationUnit::Micrometre;

    int directionColumn = 3;   ///< 0: the whole file is `fileDirection`
    QString ccwValue = QStringLiteral("ccw"); ///< the cell text of a ccw row
    QString cwValue = QStringLiteral("cw");
    model::Direction fileDirection = model::Direction::Ccw;

    // What a foreign file does not say about the test.
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1550);
    double radius = 150.0;               ///< mm
    model::TestPlane plane = model::TestPlane::XY;
    std::optional<double> feed;          ///< mm/min; required by the time mapping
};

/// Why a mapping cannot be used (columns missing or shared, a decimal comma with ',' delimiter,
/// equal direction values, a time mapping without a feed...), or nothing.
std::optional<QString> mappingProblem(const ForeignTraceMapping& mapping);

/// Micrometres per unit.
double micrometresPer(DeviationUnit unit);

/// Parse one foreign file into a trace. Every refusal names file, line and column.
std::expected<model::CircularTrace, FileError> parseForeignTrace(const QByteArray& bytes, const QString& fileName,
                                                                 const ForeignTraceMapping& mapping);
/// The first rows of a file for a preview: each line's cells and the parsed sample, or the
/// error of that line (the preview goes on after an error).
struct ForeignPreviewRow {
    int line = 0;
    QStringList cells;
    std::optional<model::CircularTrace::Sample> sample;
    std::optional<FileError> error;
};
std::vector<ForeignPreviewRow> previewForeignTrace(const QByteArray& bytes, const QString& fileName,
                                                   const ForeignTraceMapping& mapping, int maxRows);

/// The samples of `other` appended to `trace` (two files, one per direction); a repeated
/// (direction, angle) pair is refused naming both files.
std::expected<void, FileError> appendDirection(model::CircularTrace& trace, const model::CircularTrace& other,
                                               const QString& otherFileName);

} // namespace hc::storage
