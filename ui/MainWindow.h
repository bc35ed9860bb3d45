#pragma once

#include <QMainWindow>

namespace hc::ui {

class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
};

} // namespace hc::ui
