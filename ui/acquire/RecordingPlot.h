#pragma once

#include "core/MachineRun.h"

#include <QString>
#include <QWidget>

#include <vector>

class QCustomPlot;
class QCPGraph;
class QCPTextElement;

namespace hc::ui {

/// The two recordings of a measurement run on one time axis (machine clock): the ball-bar's
/// deviation (left axis, µm) and one machine reading (right axis), each drawn as its min/max
/// band per pixel column -- never more points than the plot is wide, whatever the length of
/// the recording. The dwells are shaded (green: measured, grey: excluded by the operator, red:
/// left out, with the reason), and the clock offset between the two recordings is named.
class RecordingPlot final : public QWidget {
    Q_OBJECT
public:
    explicit RecordingPlot(QWidget* parent = nullptr);

    /// What each dwell is shown as.
    enum class DwellState { Measured, Excluded, LeftOut };

    void setRecordings(const core::RecordingLoadResult& loaded);
    void clear();
    /// The machine reading drawn on the right axis (0..7: θ1 θ2 t3 θ4 θ5 d1 d2 d3).
    void setMachineReading(int index);
    int machineReading() const { return m_reading; }
    /// One state per dwell of the recordings, in their order.
    void setDwellStates(const std::vector<DwellState>& states);

    /// Points drawn in the fullest graph (≤ the plot's width in pixels) and the plot's width.
    int plottedPoints() const;
    int plotWidthPixels() const;
    /// Dwells shaded in each state and the labels of the left-out ones.
    int shadedDwells(DwellState state) const;
    QStringList leftOutLabels() const;
    QString offsetText() const;
    QCustomPlot* customPlot() const { return m_plot; }

    /// A left-out dwell's reason (solver::assembleSession's words) in a few words for its label.
    static QString shortReason(const QString& reason);
    /// The readings' names as the axis label says them.
    static QString readingName(int index);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebin();
    void drawDwells();

    QCustomPlot* m_plot;
    QCPGraph *m_barMin, *m_barMax, *m_axisMin, *m_axisMax;
    QCPTextElement* m_title;
    const core::RecordingLoadResult* m_data = nullptr;
    core::RecordingLoadResult m_own;
    std::vector<DwellState> m_states;
    int m_reading = 5; // d1
    bool m_rebinning = false;
    int m_columns = 0; ///< the pixel columns the graphs were reduced to
};

} // namespace hc::ui
