#pragma once

#include "core/CalibrationReportData.h"

#include <QString>

#include <expected>

namespace hc::ui {

/// Write the complete report of a stored calibration (issue 12) as a multi-page A4 PDF: machine,
/// operator, conditions and instrument; set-up; the parameters with ±1σ and the poorly
/// determined ones flagged; the unidentifiable combinations in words; both stages' residuals;
/// the before/after circular tests with their ISO 230-4 figures, diagnostics and tolerance
/// verdicts; the compensation; "page k of n" and a sign-off block. In the window's language.
/// Written atomically (an existing file survives a failure). Runs on the GUI thread (the plots
/// are drawn by widgets). Returns the number of pages, or why not.
std::expected<int, QString> writeCalibrationReportPdf(const QString& path, const core::CalibrationReportData& data);

} // namespace hc::ui
