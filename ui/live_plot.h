#pragma once
// Live strip chart of one channel: displacement (left axis, nm) and output voltage
// (right axis, V) against device time, over a rolling window. New data asks for a
// repaint (requestRefresh); repaints are at most one per 20 ms (50 Hz), never one per
// sample, and a slow 4 Hz timer catches anything missed. The axis label width is fixed
// so the canvas does not jump when the numbers grow.
#include "data/sample_buffer.h"

#include <QElapsedTimer>
#include <QTimer>
#include <qwt_plot.h>

#include <functional>
#include <vector>

class QwtPlotCurve;

namespace piezo::ui {

class LivePlot : public QwtPlot {
    Q_OBJECT
public:
    explicit LivePlot(const data::SampleBuffer& buffer, QWidget* parent = nullptr);

    void setWindowSeconds(double s) { windowSeconds_ = s; }
    double windowSeconds() const { return windowSeconds_; }
    /// Display latency statistics need "now" on the device's clock; the embedded
    /// controller can tell (see piezodesk --selftest). Without it none are kept.
    void setDeviceClock(std::function<double()> nowSeconds) { deviceClock_ = std::move(nowSeconds); }
    struct Latency {
        double meanMs = 0, p95Ms = 0, maxMs = 0;
        std::size_t repaints = 0;
    };
    /// Device time between the newest sample drawn and the moment it was drawn.
    Latency latency() const;
    /// Forgets the plotted history (e.g. on a channel change); the buffer is untouched.
    void resetHistory();

    /// Samples the plot holds and has drawn since the last reset (for tests and the status bar).
    std::size_t plottedSamples() const { return samples_.size(); }
    std::uint64_t lostSamples() const { return lost_; }
    const std::vector<data::Sample>& samples() const { return samples_; }

public Q_SLOTS:
    /// Pulls new samples from the buffer and replots if any arrived.
    void refresh();
    /// New samples are in the buffer: repaint now, or as soon as 20 ms have passed since
    /// the last repaint.
    void requestRefresh();

private:
    const data::SampleBuffer& buffer_;
    std::vector<data::Sample> samples_;
    std::uint64_t next_ = 0;
    std::uint64_t lost_ = 0;
    double windowSeconds_ = 120.0;
    QTimer refreshTimer_;       // the slow catch-all
    QTimer pendingRefresh_;     // single shot: the rest of the 20 ms spacing
    QElapsedTimer sinceRefresh_;
    std::function<double()> deviceClock_;
    std::vector<float> latencyMs_;
    QwtPlotCurve* positionCurve_ = nullptr;
    QwtPlotCurve* voltageCurve_ = nullptr;
};

}  // namespace piezo::ui
