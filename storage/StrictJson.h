#pragma once

// JSON as RFC 8259 writes it, checked before QJsonDocument reads it (which accepts more: `.5`,
// `1.`, raw control characters in strings, and keeps only the last of two equal keys). Every
// JSON file the program reads goes through here.

#include "storage/FileError.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace hc::storage {

/// The first violation of the grammar (with its line and column, 1-based, columns in
/// characters), or a key that repeats within one object after its escapes are decoded
/// (`"dth1"` and `"dth\u0031"` are the same key). nullopt when the text is strict JSON.
std::optional<FileError> checkStrictJson(const QByteArray& bytes, const QString& fileName);

/// Line and column (1-based; the column counts characters, not bytes) of byte `offset`.
std::pair<int, int> textPosition(const QByteArray& bytes, qsizetype offset);

} // namespace hc::storage
