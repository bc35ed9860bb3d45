#pragma once

#include <QString>
#include <QStringList>

#include <functional>

class QWidget;

namespace hc::ui {
class CalibrationWizard;
}

namespace hc::app {

/// On the wizard's acquire page: "Measure on the machine" with the plan's program exported to
/// `workDir`, recordings of it simulated on the paper's prototype (a clock offset, one vibrating
/// dwell) and loaded, one dwell excluded -- saved at 1024×700 and maximised -- then the manual
/// table with a refused paste. Leaves the page in its simulate mode.
void snapshotMeasureOnMachine(ui::CalibrationWizard& wizard, const QString& workDir,
                              const std::function<void(QWidget*, const QString&)>& save, QStringList& problems);

} // namespace hc::app
