#pragma once

#include <QString>
#include <QStringList>

#include <expected>

#include "cli/Commands.h"

namespace hc::app {

/// Render the main views (profile list, profile editor, each wizard page on a simulated session,
/// the report viewer with a before/after polar plot) to PNG files in `directory`, without a
/// display. Uses a temporary database so that the user's data is not touched. Returns the files.
std::expected<QStringList, QString> renderSnapshots(const QString& directory);

/// `hybridcal snapshot --out DIR`: registered by main(), so that the command-line library does
/// not depend on QtWidgets.
cli::CommandInfo snapshotCommand();

} // namespace hc::app
