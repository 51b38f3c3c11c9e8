#include "live_plot.h"

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_series_data.h>
#include <qwt_text.h>

#include <algorithm>

namespace piezo::ui {

namespace {

// Adapts the plot's sample vector to Qwt without copying it: x = time, y = one field.
class SampleSeries : public QwtSeriesData<QPointF> {
public:
    SampleSeries(const std::vector<data::Sample>& samples, double data::Sample::*field)
        : samples_(samples), field_(field) {}
    size_t size() const override { return samples_.size(); }
    QPointF sample(size_t i) const override { return {samples_[i].t, samples_[i].*field_}; }
    QRectF boundingRect() const override {
        if (samples_.empty()) return {1.0, 1.0, -2.0, -2.0};  // Qwt's "invalid" rectangle
        double lo = samples_.front().*field_, hi = lo;
        for (const auto& s : samples_) {
            lo = std::min(lo, s.*field_);
            hi = std::max(hi, s.*field_);
        }
        return {samples_.front().t, lo, samples_.back().t - samples_.front().t, hi - lo};
    }

private:
    const std::vector<data::Sample>& samples_;
    double data::Sample::*field_;
};

}  // namespace

LivePlot::LivePlot(const data::SampleBuffer& buffer, QWidget* parent)
    : QwtPlot(parent), buffer_(buffer) {
    setCanvasBackground(QColor(0xfb, 0xfb, 0xfd));
    auto* canvas = new QwtPlotCanvas(this);
    canvas->setFrameStyle(QFrame::NoFrame);
    canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, true);
    setCanvas(canvas);

    enableAxis(QwtAxis::YRight, true);
    setAxisTitle(QwtAxis::XBottom, tr("device time [s]"));
    setAxisTitle(QwtAxis::YLeft, tr("displacement [nm]"));
    setAxisTitle(QwtAxis::YRight, tr("output [V]"));
    setAxisScale(QwtAxis::YRight, 0.0, 150.0);
    // A fixed label extent keeps the canvas still when the numbers change width.
    for (QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)}) {
        axisScaleDraw(axis)->setMinimumExtent(fontMetrics().horizontalAdvance(QStringLiteral("-000000")));
    }

    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0xdd, 0xdd, 0xe3), 0.0, Qt::DotLine);
    grid->attach(this);

    positionCurve_ = new QwtPlotCurve(tr("displacement"));
    positionCurve_->setPen(QColor(0x1f, 0x5f, 0xbf), 2.0);
    positionCurve_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    positionCurve_->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
    positionCurve_->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    positionCurve_->setData(new SampleSeries(samples_, &data::Sample::positionNm));
    positionCurve_->attach(this);

    voltageCurve_ = new QwtPlotCurve(tr("output voltage"));
    voltageCurve_->setPen(QColor(0xd0, 0x6a, 0x10), 1.5);
    voltageCurve_->setStyle(QwtPlotCurve::Steps);
    voltageCurve_->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    voltageCurve_->setYAxis(QwtAxis::YRight);
    voltageCurve_->setData(new SampleSeries(samples_, &data::Sample::volts));
    voltageCurve_->attach(this);

    insertLegend(new QwtLegend, QwtPlot::TopLegend);
    setAutoReplot(false);

    connect(&refreshTimer_, &QTimer::timeout, this, &LivePlot::refresh);
    refreshTimer_.start(250);
    pendingRefresh_.setSingleShot(true);
    connect(&pendingRefresh_, &QTimer::timeout, this, &LivePlot::refresh);
    sinceRefresh_.start();
}

void LivePlot::requestRefresh() {
    constexpr qint64 kMinSpacingMs = 20;
    const qint64 since = sinceRefresh_.elapsed();
    if (since >= kMinSpacingMs) refresh();
    else if (!pendingRefresh_.isActive()) pendingRefresh_.start(static_cast<int>(kMinSpacingMs - since));
}

LivePlot::Latency LivePlot::latency() const {
    Latency l;
    l.repaints = latencyMs_.size();
    if (latencyMs_.empty()) return l;
    std::vector<float> sorted(latencyMs_);
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (float v : sorted) sum += v;
    l.meanMs = sum / static_cast<double>(sorted.size());
    l.p95Ms = sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size())))];
    l.maxMs = sorted.back();
    return l;
}

void LivePlot::resetHistory() {
    samples_.clear();
    next_ = buffer_.end();
    lost_ = 0;
    replot();
}

void LivePlot::refresh() {
    std::uint64_t lost = 0;
    const std::size_t before = samples_.size();
    next_ = buffer_.copySince(next_, samples_, &lost);
    lost_ += lost;
    if (samples_.size() == before) return;
    // Keep one window (plus a margin) of history; older samples leave the plot.
    const double tEnd = samples_.back().t;
    const auto keepFrom = std::lower_bound(samples_.begin(), samples_.end(), tEnd - 1.2 * windowSeconds_,
                                           [](const data::Sample& s, double t) { return s.t < t; });
    samples_.erase(samples_.begin(), keepFrom);
    setAxisScale(QwtAxis::XBottom, std::max(0.0, tEnd - windowSeconds_),
                 std::max(windowSeconds_, tEnd));
    replot();
    sinceRefresh_.restart();
    if (deviceClock_ && latencyMs_.size() < 100000)
        latencyMs_.push_back(static_cast<float>(1000.0 * (deviceClock_() - tEnd)));
}

}  // namespace piezo::ui
