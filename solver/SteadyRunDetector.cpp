#include "solver/SteadyRunDetector.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hc::solver {

namespace {

/// Committed phase: at most this many samples wait for the tree (bounded memory).
constexpr std::size_t kMaxPendingSamples = 4096;

} // namespace

SteadyRunDetector::SteadyRunDetector(Options options) : m_options(std::move(options))
{
    m_width = m_options.tolerances.size();
    m_channels.resize(m_width);
    for (std::size_t i = 0; i < m_width; ++i) {
        assert(m_options.tolerances[i] > 0);
        m_channels[i].tolerance = m_options.tolerances[i];
        m_channels[i].quantum = m_options.tolerances[i] / 1000.0;
        m_channels[i].tree.assign(kBins + 1, 0);
    }
}

int SteadyRunDetector::bin(const Channel& c, double x) const
{
    return static_cast<int>(std::lround((x - c.anchor) / c.quantum)) + kHalfBins;
}

bool SteadyRunDetector::inRange(const Channel& c, double x) const
{
    return std::abs(x - c.anchor) <= (kHalfBins - 1) * c.quantum;
}

void SteadyRunDetector::treeAdd(Channel& c, int b, int delta)
{
    for (int i = b + 1; i <= kBins; i += i & -i)
        c.tree[static_cast<std::size_t>(i)] += delta;
}

double SteadyRunDetector::kth(const Channel& c, std::int64_t k) const
{
    int pos = 0;
    int step = 1;
    while (step * 2 <= kBins)
        step *= 2;
    for (; step > 0; step /= 2) {
        const int next = pos + step;
        if (next <= kBins && c.tree[static_cast<std::size_t>(next)] < k) {
            pos = next;
            k -= c.tree[static_cast<std::size_t>(next)];
        }
    }
    return c.anchor + (pos - kHalfBins) * c.quantum; // 0-based bin `pos`
}

double SteadyRunDetector::extreme(const Channel& c, bool max) const
{
    if (m_committed)
        return max ? c.max : c.min;
    return max ? c.maxQueue.front().second : c.minQueue.front().second;
}

void SteadyRunDetector::syncTree()
{
    if (m_committed) {
        const std::size_t n = m_pending.size() / m_width;
        for (std::size_t i = 0; i < m_width; ++i) {
            Channel& c = m_channels[i];
            for (std::size_t s = 0; s < n; ++s)
                treeAdd(c, bin(c, m_pending[s * m_width + i]), 1);
        }
        m_treeEnd += static_cast<std::int64_t>(n);
        m_pending.clear();
        return;
    }
    const std::size_t held = m_bufferTimes.size();
    const auto from = static_cast<std::size_t>(m_treeEnd - m_bufferFirstIndex);
    for (std::size_t i = 0; i < m_width; ++i) {
        Channel& c = m_channels[i];
        for (std::size_t s = from; s < held; ++s)
            treeAdd(c, bin(c, m_bufferValues[s * m_width + i]), 1);
    }
    m_treeEnd = m_bufferFirstIndex + static_cast<std::int64_t>(held);
}

bool SteadyRunDetector::valid(std::int64_t count)
{
    if (count <= 1)
        return true;
    for (const Channel& c : m_channels) {
        const double lo = extreme(c, false), hi = extreme(c, true);
        const double range = hi - lo;
        if (range <= c.tolerance)
            continue; // every value is within the tolerance of any value between the extremes
        if (range > 2 * c.tolerance + 2 * c.quantum)
            return false;
        syncTree();
        const double median = count % 2 == 1 ? kth(c, (count + 1) / 2) : 0.5 * (kth(c, count / 2) + kth(c, count / 2 + 1));
        // The median is known to half a bin: the tolerance is widened by one bin.
        if (hi - median > c.tolerance + c.quantum || median - lo > c.tolerance + c.quantum)
            return false;
    }
    return true;
}

void SteadyRunDetector::insert(std::int64_t index, const double* values)
{
    // The tree later (syncTree): the sample is in the buffer (short phase) or pending.
    if (m_committed) {
        m_pending.insert(m_pending.end(), values, values + m_width);
        if (m_pending.size() >= kMaxPendingSamples * m_width)
            syncTree();
    }
    for (std::size_t i = 0; i < m_width; ++i) {
        Channel& c = m_channels[i];
        const double v = values[i];
        if (m_committed) {
            c.min = std::min(c.min, v);
            c.max = std::max(c.max, v);
        } else {
            while (!c.minQueue.empty() && c.minQueue.back().second >= v)
                c.minQueue.pop_back();
            c.minQueue.emplace_back(index, v);
            while (!c.maxQueue.empty() && c.maxQueue.back().second <= v)
                c.maxQueue.pop_back();
            c.maxQueue.emplace_back(index, v);
        }
    }
    ++m_count;
}

void SteadyRunDetector::popFront()
{
    assert(!m_committed && !m_bufferTimes.empty());
    const bool inTree = m_treeEnd > m_bufferFirstIndex;
    for (std::size_t i = 0; i < m_width; ++i) {
        Channel& c = m_channels[i];
        if (inTree)
            treeAdd(c, bin(c, m_bufferValues[i]), -1);
        if (c.minQueue.front().first == m_bufferFirstIndex)
            c.minQueue.pop_front();
        if (c.maxQueue.front().first == m_bufferFirstIndex)
            c.maxQueue.pop_front();
    }
    m_bufferTimes.pop_front();
    m_bufferValues.erase(m_bufferValues.begin(), m_bufferValues.begin() + static_cast<std::ptrdiff_t>(m_width));
    ++m_bufferFirstIndex;
    m_treeEnd = std::max(m_treeEnd, m_bufferFirstIndex);
    --m_count;
}

void SteadyRunDetector::reanchor(const double* values)
{
    // The tree empties; its samples enter it again on the new anchor when a median is asked for.
    const auto n = static_cast<std::size_t>(m_treeEnd - m_bufferFirstIndex);
    for (std::size_t i = 0; i < m_width; ++i) {
        Channel& c = m_channels[i];
        for (std::size_t s = 0; s < n; ++s)
            treeAdd(c, bin(c, m_bufferValues[s * m_width + i]), -1);
        c.anchor = values[i];
    }
    m_treeEnd = m_bufferFirstIndex;
}

void SteadyRunDetector::startWindow(double time, const double* values, double startEdge)
{
    m_open = true;
    m_committed = false;
    m_count = 0;
    m_averaged = 0;
    m_first = m_last = time;
    m_startEdge = startEdge;
    m_bufferFirstIndex = m_nextIndex;
    m_treeEnd = m_nextIndex;
    m_pending.clear();
    for (std::size_t i = 0; i < m_width; ++i) {
        m_channels[i].anchor = values[i];
        m_channels[i].sum = 0;
    }
    m_bufferTimes.push_back(time);
    m_bufferValues.insert(m_bufferValues.end(), values, values + m_width);
    insert(m_nextIndex++, values);
}

void SteadyRunDetector::commit()
{
    for (Channel& c : m_channels) {
        c.min = c.minQueue.front().second;
        c.max = c.maxQueue.front().second;
        c.minQueue.clear();
        c.maxQueue.clear();
    }
    const double settled = m_first + m_options.settle;
    for (std::size_t s = 0; s < m_bufferTimes.size(); ++s) {
        if (m_bufferTimes[s] < settled)
            continue;
        for (std::size_t i = 0; i < m_width; ++i)
            m_channels[i].sum += m_bufferValues[s * m_width + i] - m_channels[i].anchor;
        ++m_averaged;
    }
    // The samples not yet in the tree wait on as pending ones.
    const auto from = static_cast<std::size_t>(m_treeEnd - m_bufferFirstIndex);
    m_pending.assign(m_bufferValues.begin() + static_cast<std::ptrdiff_t>(from * m_width), m_bufferValues.end());
    m_bufferTimes.clear();
    m_bufferValues.clear();
    m_committed = true;
}

void SteadyRunDetector::endRun(double endEdge)
{
    if (!m_open)
        return;
    if (m_committed) {
        SteadyRun run;
        run.first = m_first;
        run.last = m_last;
        run.startEdge = m_startEdge;
        run.endEdge = endEdge;
        run.samples = m_count;
        run.averaged = m_averaged;
        run.mean.resize(m_width);
        for (std::size_t i = 0; i < m_width; ++i)
            run.mean[i] = m_averaged > 0 ? m_channels[i].anchor + m_channels[i].sum / static_cast<double>(m_averaged) : 0.0;
        m_runs.push_back(std::move(run));
        if (m_treeEnd > m_bufferFirstIndex)
            for (Channel& c : m_channels)
                std::fill(c.tree.begin(), c.tree.end(), 0);
        m_pending.clear();
    } else {
        while (!m_bufferTimes.empty())
            popFront();
    }
    for (Channel& c : m_channels) {
        c.minQueue.clear();
        c.maxQueue.clear();
    }
    m_bufferTimes.clear();
    m_bufferValues.clear();
    m_open = false;
    m_committed = false;
    m_count = 0;
}

void SteadyRunDetector::add(double time, const double* values)
{
    const double previous = m_lastTime;
    bool gap = false;
    if (m_haveLast) {
        const double dt = time - previous;
        gap = m_minDt > 0 && dt > m_options.maxGapFactor * m_minDt;
        if (m_minDt == 0 || dt < m_minDt)
            m_minDt = dt;
    }
    m_lastTime = time;
    const bool hadLast = m_haveLast;
    m_haveLast = true;

    if (m_open && gap)
        endRun(previous);
    if (!m_open) {
        startWindow(time, values, hadLast && !gap ? 0.5 * (previous + time) : time);
        return;
    }

    if (m_committed) {
        bool fits = true;
        for (std::size_t i = 0; i < m_width && fits; ++i)
            fits = inRange(m_channels[i], values[i]);
        if (fits) {
            auto& saved = m_saved;
            saved.resize(m_width);
            for (std::size_t i = 0; i < m_width; ++i)
                saved[i] = {m_channels[i].min, m_channels[i].max};
            insert(m_nextIndex, values);
            if (valid(m_count)) {
                ++m_nextIndex;
                m_last = time;
                if (time >= m_first + m_options.settle) {
                    for (std::size_t i = 0; i < m_width; ++i)
                        m_channels[i].sum += values[i] - m_channels[i].anchor;
                    ++m_averaged;
                }
                return;
            }
            const bool inTree = m_treeEnd > m_nextIndex;
            if (inTree)
                m_treeEnd = m_nextIndex;
            else
                m_pending.resize(m_pending.size() - m_width);
            for (std::size_t i = 0; i < m_width; ++i) {
                if (inTree)
                    treeAdd(m_channels[i], bin(m_channels[i], values[i]), -1);
                m_channels[i].min = saved[i].first;
                m_channels[i].max = saved[i].second;
            }
            --m_count;
        }
        const double edge = 0.5 * (previous + time);
        endRun(edge);
        startWindow(time, values, edge);
        return;
    }

    // Short phase: drop the samples the new one cannot share an interval with, then as many
    // more as the median test needs.
    bool popped = false;
    double lastPopped = 0;
    auto dropFront = [&] {
        lastPopped = m_bufferTimes.front();
        popFront();
        popped = true;
    };
    while (m_count > 0) {
        bool compatible = true;
        for (std::size_t i = 0; i < m_width && compatible; ++i) {
            const Channel& c = m_channels[i];
            compatible = extreme(c, true) - values[i] <= 2 * c.tolerance && values[i] - extreme(c, false) <= 2 * c.tolerance;
        }
        if (compatible)
            break;
        dropFront();
    }
    bool anchored = true;
    for (std::size_t i = 0; i < m_width && anchored; ++i)
        anchored = inRange(m_channels[i], values[i]);
    if (!anchored)
        reanchor(values);
    m_bufferTimes.push_back(time);
    m_bufferValues.insert(m_bufferValues.end(), values, values + m_width);
    insert(m_nextIndex++, values);
    while (!valid(m_count))
        dropFront();
    m_first = m_bufferTimes.front();
    m_last = time;
    if (popped)
        m_startEdge = 0.5 * (lastPopped + m_first);
    m_peakBuffered = std::max(m_peakBuffered, m_bufferTimes.size());
    if (m_last - m_first >= m_options.minDuration)
        commit();
}

void SteadyRunDetector::finish()
{
    endRun(m_last);
}

} // namespace hc::solver
