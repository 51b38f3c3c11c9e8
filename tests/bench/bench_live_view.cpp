// The live view's cost with the load: three channels at 1 kHz and a 10-minute
// history (1.8 million points per quantity). Taking points in (MinMaxTrace::append, per
// point) and drawing a frame (TraceItem::draw of displacement and output for three
// channels into a 1200 x 500 canvas) are measured separately; the GUI thread's share at
// real time is 3000 points/s x 2 quantities x append + 30 frames/s x frame.
#include "data/minmax_trace.h"
#include "plots/trace_item.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>
#include <qwt_scale_map.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

constexpr double kRateHz = 1000.0;
constexpr double kHistoryS = 600.0;

void fill(piezo::data::MinMaxTrace& t, double phase, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / kRateHz;
        t.append(s, 5000.0 * std::sin(0.05 * s + phase) + 3.0 * std::sin(977.0 * s), 0);
    }
}

void BM_AppendPoint(benchmark::State& state) {
    piezo::data::MinMaxTrace t;
    double s = 0;
    for (auto _ : state) {
        t.append(s, std::sin(s), 0);
        s += 1e-3;
        if (t.size() > 2'000'000)
            t.trimBefore(s - kHistoryS);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AppendPoint);

void BM_DrawFrame3x1kHz10min(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(kRateHz * kHistoryS);
    std::vector<std::unique_ptr<piezo::data::MinMaxTrace>> traces;
    std::vector<std::unique_ptr<piezo::ui::TraceItem>> items;
    for (int c = 0; c < 6; ++c) {
        traces.push_back(std::make_unique<piezo::data::MinMaxTrace>());
        fill(*traces.back(), c, n);
        items.push_back(std::make_unique<piezo::ui::TraceItem>(QStringLiteral("t"), *traces.back(),
                                                               QPen(Qt::blue, 1.0)));
    }
    QImage canvas(1200, 500, QImage::Format_ARGB32_Premultiplied);
    const QRectF rect(0, 0, canvas.width(), canvas.height());
    QwtScaleMap x, y;
    x.setPaintInterval(0, canvas.width());
    x.setScaleInterval(0, kHistoryS);
    y.setPaintInterval(canvas.height(), 0);
    y.setScaleInterval(-6000, 6000);
    std::size_t columns = 0;
    for (auto _ : state) {
        canvas.fill(Qt::white);
        QPainter p(&canvas);
        for (auto& item : items) {
            item->draw(&p, x, y, rect);
            columns += item->lastColumns();
        }
    }
    state.counters["points_in_view"] = static_cast<double>(6 * n);
    state.counters["columns_per_trace"] =
        static_cast<double>(columns) / static_cast<double>(6 * state.iterations());
}
BENCHMARK(BM_DrawFrame3x1kHz10min)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    // QPainter's text and pen code wants a GUI application; no window is shown.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
