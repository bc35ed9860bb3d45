#pragma once

#include <QString>
#include <QStringList>

#include <expected>

namespace hc::ui {

/// Render the main views (profile list, profile editor, each wizard page on a simulated session,
/// the report viewer with a before/after polar plot) to PNG files in `directory`, without a
/// display. Uses a temporary database so that the user's data is not touched. Returns the files.
std::expected<QStringList, QString> renderSnapshots(const QString& directory);

} // namespace hc::ui
