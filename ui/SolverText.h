#pragma once

// The solver's findings and termination words in the window's language: the solver stays
// Qt-free and returns them as data (solver::Finding, solver::Termination); the CLI keeps their
// English words (solver::describe).

#include "solver/Identification.h"

#include <QCoreApplication>
#include <QString>

namespace hc::ui {

/// The translation context of the solver's words ("hc::ui::SolverText").
struct SolverText {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::SolverText)
};

/// How a stage's solve ended ("converged", "iteration limit reached", …).
QString terminationText(solver::Termination termination);
/// One finding of `summary`, as a sentence without its final full stop.
QString findingText(const solver::Finding& finding, const solver::CalibrationSummary& summary);
/// What the summary says (its findings joined by "; "), the translation of summary.message.
QString summaryMessage(const solver::CalibrationSummary& summary);

} // namespace hc::ui
