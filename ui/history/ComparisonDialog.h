#pragma once

#include "core/ComparisonJob.h"

#include <QDialog>
#include <QPointer>

class QCustomPlot;
class QLabel;
class QTableWidget;

namespace hc::ui {

/// "Compare with…" (issue 12): what two stored calibrations predict over the workspace, as a
/// table (max, RMS, combined σ per actuator and tool-tip component) and a plot of |B − A| / σ
/// per pose against the simultaneous bound. The comparison runs as a core::ComparisonJob.
class ComparisonDialog final : public QDialog {
    Q_OBJECT
public:
    ComparisonDialog(const QString& databaseLocation, qint64 calibrationA, qint64 calibrationB, QWidget* parent = nullptr);

    /// Show a finished comparison (what the job delivers).
    void setComparison(const core::StoredComparison& comparison);
    QTableWidget* table() const { return m_table; }
    QLabel* verdict() const { return m_verdict; }
    QCustomPlot* plot() const { return m_plot; }

signals:
    void comparisonShown();

private:
    QPointer<core::ComparisonJob> m_job;
    QLabel* m_verdict = nullptr;
    QTableWidget* m_table = nullptr;
    QCustomPlot* m_plot = nullptr;
};

} // namespace hc::ui
