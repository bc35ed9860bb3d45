#pragma once

#include "model/ErrorParameters.h"
#include "storage/FileError.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <expected>
#include <optional>

namespace hc::storage {

inline constexpr const char* kParameterFormat = "hybridcal-params/1";

/// A parameter file `hybridcal-params/1` (conventions §4): values, optional 1σ, metadata.
struct ParameterFileContent {
    model::ErrorParameters values;
    std::optional<model::ErrorParameters> uncertainty;
    QJsonObject metadata;
};

/// Parse and validate: wrong format tag, other units, unknown group or key, non-numeric or
/// non-finite values are refused with the line and column of the offending text.
std::expected<ParameterFileContent, FileError> parseParameters(const QByteArray& bytes, const QString& fileName);
std::expected<ParameterFileContent, FileError> readParameterFile(const QString& path);

/// JSON text in catalogue order with shortest round-trip numbers.
QByteArray formatParameters(const ParameterFileContent& content);
std::expected<void, FileError> writeParameterFile(const QString& path, const ParameterFileContent& content);

} // namespace hc::storage
