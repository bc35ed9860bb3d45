#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include <expected>
#include <optional>

#include "cli/Commands.h"

namespace hc::app {

/// Render the main views (profile list, profile editor, each wizard page on a simulated session,
/// the report viewer with a before/after polar plot) to PNG files in `directory`, without a
/// display. Uses a temporary database so that the user's data is not touched. Returns the files.
/// With `size`, every view is rendered at that size (the layout check at 1024×700, or a
/// maximised window) instead of its own.
std::expected<QStringList, QString> renderSnapshots(const QString& directory, std::optional<QSize> size = std::nullopt);

/// `hybridcal snapshot --out DIR`: registered by main(), so that the command-line library does
/// not depend on QtWidgets.
cli::CommandInfo snapshotCommand();

} // namespace hc::app
