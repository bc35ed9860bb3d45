#pragma once

// "Compensate a program…" (issue 10, in the window): from a stored calibration or at the end of
// the wizard. Pick the tool path and the axis program to write, the work-piece frame and the
// tolerances; the compensation runs as core::CompensateJob (progress, Cancel), then the path is
// evaluated on a second job and shown: XY and XZ projections, the predicted deviation along the
// path before and after compensation (on the virtual prototype when the calibration came from
// one, otherwise the model-to-nominal correction), block counts and the limits. The last frame
// is remembered per profile.

#include "core/CompensateJob.h"
#include "model/ErrorParameters.h"
#include "model/Kinematics.h"
#include "ui/compensation/CompensationPreview.h"

#include <QDialog>
#include <QPointer>

#include <array>
#include <optional>

class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace hc::ui {

/// What a program is compensated with.
struct CompensationSource {
    model::Machine model;                        ///< geometry of the profile, errors of the calibration
    std::optional<model::ErrorParameters> truth; ///< the prototype's, when the session was simulated
    QString profileName;                         ///< the frame is remembered under it
    QString calibrationLabel;                    ///< e.g. "calibration 12" (the program's metadata)
};

class CompensateDialog final : public QDialog {
    Q_OBJECT
public:
    explicit CompensateDialog(CompensationSource source, QWidget* parent = nullptr);
    ~CompensateDialog() override;

    QLineEdit* inputEdit() const { return m_input; }
    QLineEdit* outputEdit() const { return m_output; }
    /// x, y, z (mm), a, b, c (deg).
    QDoubleSpinBox* frameBox(int index) const { return m_frame.at(std::size_t(index)); }
    QDoubleSpinBox* toleranceBox() const { return m_tolerance; }
    QDoubleSpinBox* angleToleranceBox() const { return m_angleTolerance; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QProgressBar* progressBar() const { return m_progress; }
    QLabel* statusLabel() const { return m_status; }
    QLabel* figuresLabel() const { return m_figures; }
    QWidget* xyPlot() const;
    QWidget* xzPlot() const;
    QWidget* deviationPlot() const;

    bool isRunning() const { return m_job || m_previewJob; }
    const std::optional<core::CompensateResult>& result() const { return m_result; }
    const std::optional<CompensationPreview>& preview() const { return m_preview; }
    const CompensationSource& source() const { return m_source; }

    /// The frame as it is set.
    solver::WorkpieceFrame frame() const;
    /// The frame remembered for a profile (zero when none).
    static solver::WorkpieceFrame rememberedFrame(const QString& profileName);

public slots:
    /// Start the compensation with what is set (refused with a message when something is missing).
    void start();
    void cancel();

signals:
    /// The compensation and its evaluation have ended: with a result shown, or not.
    void runFinished(bool ok);

protected:
    void reject() override;

private:
    void browseInput();
    void browseOutput();
    /// The program beside the tool path, "<name>-compensated.nc".
    void suggestOutput();
    void startPreview();
    void showResult();
    void clearResult();
    void setRunning(bool running);
    void fail(const QString& message);
    QString defaultFolder() const;

    CompensationSource m_source;
    QLineEdit *m_input = nullptr, *m_output = nullptr;
    std::array<QDoubleSpinBox*, 6> m_frame{};
    QDoubleSpinBox *m_tolerance = nullptr, *m_angleTolerance = nullptr;
    QPushButton *m_run = nullptr, *m_cancel = nullptr, *m_close = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel *m_status = nullptr, *m_figures = nullptr;
    QCustomPlot *m_xy = nullptr, *m_xz = nullptr, *m_deviation = nullptr;
    QPointer<core::CompensateJob> m_job;
    QPointer<CompensationPreviewJob> m_previewJob;
    std::optional<core::CompensateResult> m_result;
    std::optional<CompensationPreview> m_preview;
    QString m_suggestedOutput; ///< the output last suggested (replaced when the input changes)
    QString m_runInput; ///< the input of the run shown
    solver::WorkpieceFrame m_runFrame;
};

} // namespace hc::ui
