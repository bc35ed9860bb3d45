#include "ui/MainWindow.h"

#include <QApplication>

namespace hc::app {

int runWorkstation(QApplication& app)
{
    ui::MainWindow window;
    window.show();
    return app.exec();
}

} // namespace hc::app
