#include "ui/Language.h"
#include "ui/MainWindow.h"

#include <QApplication>

namespace hc::app {

/// The workstation window on the default database (conventions §5: $HYBRIDCAL_DB or the
/// SQLite file in the user's application-data folder, created with the paper's prototype), in
/// the language of Settings or of the system (LANG=de_DE.UTF-8: German).
int runWorkstation(QApplication& app)
{
    ui::installTranslations(app);
    ui::MainWindow window;
    window.show();
    return app.exec();
}

} // namespace hc::app
