#pragma once
// Live strip chart of one channel: displacement (left axis, nm) and output voltage
// (right axis, V) against device time, over a rolling window. Repaints are capped by a
// timer (25 Hz by default) instead of following every sample, and the axis label width
// is fixed so the canvas does not jump when the numbers grow.
#include "data/sample_buffer.h"

#include <QTimer>
#include <qwt_plot.h>

#include <vector>

class QwtPlotCurve;

namespace piezo::ui {

class LivePlot : public QwtPlot {
    Q_OBJECT
public:
    explicit LivePlot(const data::SampleBuffer& buffer, QWidget* parent = nullptr);

    void setWindowSeconds(double s) { windowSeconds_ = s; }
    double windowSeconds() const { return windowSeconds_; }
    void setRefreshHz(double hz);
    /// Forgets the plotted history (e.g. on a channel change); the buffer is untouched.
    void resetHistory();

    /// Samples the plot holds and has drawn since the last reset (for tests and the status bar).
    std::size_t plottedSamples() const { return samples_.size(); }
    std::uint64_t lostSamples() const { return lost_; }
    const std::vector<data::Sample>& samples() const { return samples_; }

public Q_SLOTS:
    /// Pulls new samples from the buffer and replots if any arrived.
    void refresh();

private:
    const data::SampleBuffer& buffer_;
    std::vector<data::Sample> samples_;
    std::uint64_t next_ = 0;
    std::uint64_t lost_ = 0;
    double windowSeconds_ = 120.0;
    QTimer refreshTimer_;
    QwtPlotCurve* positionCurve_ = nullptr;
    QwtPlotCurve* voltageCurve_ = nullptr;
};

}  // namespace piezo::ui
