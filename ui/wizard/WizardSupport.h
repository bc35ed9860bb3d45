#pragma once

// Small pieces the guided calibration's pages share: a spin box factory, number formatting,
// the parameter catalogue's descriptions, the plain sentence for an unidentifiable combination,
// default output file names, the records of simulated circular tests, and retiring a job.

#include "model/ErrorParameters.h"
#include "solver/CircularTest.h"
#include "solver/Identification.h"
#include "storage/Records.h"

#include <QCoreApplication>
#include <QObject>
#include <QString>

#include <string_view>
#include <vector>

class QDoubleSpinBox;
class QWidget;

namespace hc::ui {

/// The translation context of the wizard's shared texts.
class WizardText final {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::WizardText)
};

/// A spin box with its range, decimals, value, unit suffix and object name (tests find it by name).
QDoubleSpinBox* doubleSpinBox(QWidget* parent, double min, double max, double value, int decimals, const QString& suffix,
                              const QString& name);

/// `value` with `decimals` decimals in the user's locale.
QString formatNumber(double value, int decimals);
QString fromUtf8View(std::string_view text);

/// The catalogue entry of an error parameter, or nullptr for an unknown name.
const model::ParameterInfo* parameterInfo(const std::string& name);

/// Plain sentence for one unidentifiable combination of parameters (review page).
QString explainCombination(const std::vector<solver::WeightedName>& combination);

/// A default output name that does not overwrite the previous calibration's files:
/// hybridcal-<profile words>-<yyyyMMdd-HHmmss>.<suffix>.
QString defaultOutputName(const QString& profile, const QString& suffix);
/// Where the Save page writes by default: "HybridCal" in the user's documents folder (made on
/// save when missing).
QString defaultOutputFolder();

/// A circular test simulated on the virtual prototype, as shown and stored (figures included).
storage::CircularTestRecord virtualBallbarTest(const solver::CircleSimulation& simulation, const QString& label);


} // namespace hc::ui
