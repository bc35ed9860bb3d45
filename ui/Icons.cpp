#include "ui/Icons.h"

#include <QFile>

using namespace Qt::Literals::StringLiterals;

// Q_INIT_RESOURCE must be used outside a namespace; calling it also keeps the resource's object
// file in the static library's link.
static void initUiResources()
{
    Q_INIT_RESOURCE(ui);
}

namespace hc::ui {

namespace {

struct IconFiles {
    const char* theme; ///< freedesktop name, used when the desktop has an icon theme
    const char* file;  ///< resources/icons/<file>.svg otherwise
};

IconFiles filesOf(IconKind kind)
{
    switch (kind) {
    case IconKind::OpenDatabase: return {"document-open", "open-database"};
    case IconKind::ImportSession: return {"document-import", "import-session"};
    case IconKind::ImportTrace: return {"document-import", "import-trace"};
    case IconKind::Calibrate: return {"system-run", "calibrate"};
    case IconKind::Reload: return {"view-refresh", "reload"};
    case IconKind::ExportPng: return {"image-x-generic", "export-png"};
    case IconKind::ExportPdf: return {"document-export", "export-pdf"};
    case IconKind::Application: return {"", "hybridcal"};
    }
    return {"", "hybridcal"};
}

} // namespace

QString iconResourcePath(IconKind kind)
{
    initUiResources();
    return u":/icons/%1.svg"_s.arg(QLatin1String(filesOf(kind).file));
}

QIcon workstationIcon(IconKind kind)
{
    const QString theme = QString::fromLatin1(filesOf(kind).theme);
    if (!theme.isEmpty() && QIcon::hasThemeIcon(theme))
        return QIcon::fromTheme(theme);
    return QIcon(iconResourcePath(kind));
}

} // namespace hc::ui
