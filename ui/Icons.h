#pragma once

#include <QIcon>

namespace hc::ui {

enum class IconKind { OpenDatabase, ImportSession, ImportTrace, Calibrate, Reload, ExportPng, ExportPdf, Application };

/// The icon theme's icon when the desktop has one, otherwise a small drawn one (so that the
/// toolbar is legible on any platform, offscreen snapshots included).
QIcon workstationIcon(IconKind kind);

} // namespace hc::ui
