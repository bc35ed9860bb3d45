#pragma once

// Conversions between the value structs and database columns, shared by the repositories and
// migrations. Internal to storage/.

#include "model/CircularTrace.h"
#include "model/ErrorParameters.h"

#include <QByteArray>
#include <QDateTime>
#include <QList>
#include <QString>
#include <QVariant>

#include <expected>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hc::storage::sql {

/// Text for a NOT NULL column: Qt binds a null QString as SQL NULL.
QVariant text(const QString& s);
QVariant text(const std::string& s);
/// A nullable double.
QVariant optionalNumber(const std::optional<double>& v);
std::optional<double> optionalNumber(const QVariant& v);
QVariant optionalId(const std::optional<qint64>& v);
std::optional<qint64> optionalId(const QVariant& v);

/// UTC timestamps as ISO 8601 text with milliseconds (sorts as time on both backends).
QString timestamp(const QDateTime& t);
QDateTime timestamp(const QVariant& v);
QString now();

/// Numbers as comma-separated shortest round-trip text (reads back bit for bit).
QString numberList(const QList<double>& values);
/// The numbers of `text`, or why they cannot be read (a cell that is not a finite number):
/// a damaged value is an error, never silently 0.
std::expected<QList<double>, QString> numberList(const QString& text);
QString parameters(const model::ErrorParameters& p);
/// Exactly kParameterCount finite numbers, or why not.
std::expected<model::ErrorParameters, QString> parameters(const QString& text);
/// The name of the first non-finite parameter of `p`, or nullopt when all are finite.
std::optional<QString> firstNonFinite(const model::ErrorParameters& p);

/// `key: value` lines.
QString notes(const std::vector<std::pair<std::string, std::string>>& notes);
std::vector<std::pair<std::string, std::string>> notes(const QString& text);

/// Trace samples packed little-endian: "HCS1", count (u32), then per sample angle (f64),
/// deviation (f64), direction (u8). One BLOB keeps a 200 000-sample test one row.
QByteArray samples(const std::vector<model::CircularTrace::Sample>& samples);
std::optional<std::vector<model::CircularTrace::Sample>> samples(const QByteArray& blob);

} // namespace hc::storage::sql
