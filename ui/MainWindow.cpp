#include "ui/MainWindow.h"

#include <QLabel>

namespace hc::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("HybridCal — calibration workstation"));
    auto* label = new QLabel(tr("HybridCal"), this);
    label->setAlignment(Qt::AlignCenter);
    setCentralWidget(label);
    resize(1200, 800);
}

} // namespace hc::ui
