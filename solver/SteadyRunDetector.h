#pragma once

// Streaming detection of steady intervals in a multi-channel time series (machine-io §3,
// dwells): a run is a maximal interval in which every channel stays within ±tolerance of its
// median over the interval. Constant memory apart from the samples of one interval shorter than
// the minimum duration: the medians come from a Fenwick tree of counts at tolerance/1000
// resolution (1 nm for ±1 µm) over ±2.1 tolerances around an anchor, which is all a valid
// interval can span. The tree is filled lazily: a sample enters it only when a median is asked
// for (the extremes decide most samples, in motion and in a quiet dwell), so that the tree
// holds the window's samples binned on the current anchor whenever it is read.

#include <cstdint>
#include <deque>
#include <vector>

namespace hc::solver {

/// One steady interval.
struct SteadyRun {
    double first = 0, last = 0;         ///< times of its first and last sample
    double startEdge = 0, endEdge = 0;  ///< halfway to the samples just outside it (the onset of motion)
    std::int64_t samples = 0;           ///< samples in the run
    std::vector<double> mean;           ///< per channel, over the samples at or after first + settle
    std::int64_t averaged = 0;          ///< samples in that mean (0: none after the settling time)
};

class SteadyRunDetector final {
public:
    struct Options {
        std::vector<double> tolerances; ///< one per channel, > 0
        double minDuration = 1.0;       ///< s, shorter steady intervals are not runs
        double settle = 0.0;            ///< s, left out of the means at the start of a run
        double maxGapFactor = 5.0;      ///< a gap longer than this many shortest sample intervals ends a run
    };
    explicit SteadyRunDetector(Options options);

    /// Samples in strictly increasing time; `values` has one value per channel.
    void add(double time, const double* values);
    /// Ends the last run (at the end of the recording).
    void finish();
    const std::vector<SteadyRun>& runs() const { return m_runs; }
    std::vector<SteadyRun> takeRuns() { return std::move(m_runs); }
    /// The most samples held at once (they are only held while a run is shorter than minDuration).
    std::size_t peakBufferedSamples() const { return m_peakBuffered; }

private:
    static constexpr int kHalfBins = 2100; ///< bins either side of the anchor, in tolerance/1000
    static constexpr int kBins = 2 * kHalfBins + 1;

    struct Channel {
        double tolerance = 0, quantum = 0, anchor = 0;
        std::vector<std::int32_t> tree; ///< Fenwick tree of counts per bin, 1-based
        std::deque<std::pair<std::int64_t, double>> minQueue, maxQueue; ///< sliding extremes (short phase)
        double min = 0, max = 0;        ///< extremes (committed phase)
        double sum = 0;                 ///< Σ (x − anchor) over the averaged samples
    };

    int bin(const Channel& c, double x) const;
    bool inRange(const Channel& c, double x) const;
    void treeAdd(Channel& c, int bin, int delta);
    double kth(const Channel& c, std::int64_t k) const; ///< value of the k-th smallest (1-based)
    bool valid(std::int64_t count);
    void syncTree(); ///< the pending samples into the tree
    void startWindow(double time, const double* values, double startEdge);
    void insert(std::int64_t index, const double* values);
    void popFront();
    void reanchor(const double* values);
    void commit();
    void endRun(double endEdge);
    double extreme(const Channel& c, bool max) const;

    Options m_options;
    std::vector<Channel> m_channels;
    std::size_t m_width = 0;

    bool m_open = false, m_committed = false;
    std::int64_t m_count = 0;       ///< samples in the window
    std::int64_t m_nextIndex = 0;   ///< index given to the next sample
    double m_first = 0, m_last = 0, m_startEdge = 0;
    std::deque<double> m_bufferTimes;  ///< short phase: the window's samples
    std::deque<double> m_bufferValues; ///< m_width per sample
    std::int64_t m_bufferFirstIndex = 0;
    /// The tree holds the samples [m_bufferFirstIndex, m_treeEnd); the later ones of the window
    /// are pending: in the buffer (short phase) or in m_pending (committed phase).
    std::int64_t m_treeEnd = 0;
    std::vector<double> m_pending;     ///< committed phase: m_width per sample not yet in the tree
    std::int64_t m_averaged = 0;
    bool m_haveLast = false;
    double m_lastTime = 0, m_minDt = 0;
    std::size_t m_peakBuffered = 0;
    std::vector<SteadyRun> m_runs;
    std::vector<std::pair<double, double>> m_saved; ///< extremes before a tentative sample
};

} // namespace hc::solver
