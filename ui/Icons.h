#pragma once

#include <QIcon>
#include <QString>

namespace hc::ui {

enum class IconKind { OpenDatabase, ImportSession, ImportTrace, Calibrate, Reload, ExportPng, ExportPdf, Application };

/// The icon theme's icon when the desktop has one, otherwise the workstation's own SVG from
/// resources/icons (so that the toolbar is legible on any platform, offscreen snapshots included).
QIcon workstationIcon(IconKind kind);
/// The resource path of the workstation's own icon (":/icons/….svg").
QString iconResourcePath(IconKind kind);

} // namespace hc::ui
