#include "plots/trace_item.h"

#include <QPainter>
#include <QPolygonF>

#include <qwt_graphic.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <algorithm>

namespace piezo::ui {

TraceItem::TraceItem(const QString& title, const data::MinMaxTrace& trace, const QPen& pen)
    : QwtPlotItem(QwtText(title)), trace_(trace), pen_(pen) {
    setItemAttribute(QwtPlotItem::Legend, true);
    setItemAttribute(QwtPlotItem::AutoScale, true);
    setRenderHint(QwtPlotItem::RenderAntialiased, false);
    setZ(20);
}

QRectF TraceItem::boundingRect() const {
    if (trace_.empty())
        return {1.0, 1.0, -2.0, -2.0};  // Qwt's "no extent"
    double lo = 0, hi = 0;
    if (!trace_.range(trace_.firstTime(), trace_.lastTime(), &lo, &hi))
        return {1.0, 1.0, -2.0, -2.0};
    return {trace_.firstTime(), lo, trace_.lastTime() - trace_.firstTime(), hi - lo};
}

QwtGraphic TraceItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic g;
    g.setDefaultSize(size);
    g.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter p(&g);
    p.setPen(pen_);
    p.drawLine(QLineF(0, size.height() / 2, size.width(), size.height() / 2));
    return g;
}

void TraceItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                     const QRectF& canvasRect) const {
    const double t0 = std::min(xMap.s1(), xMap.s2());
    const double t1 = std::max(xMap.s1(), xMap.s2());
    const auto width = static_cast<std::size_t>(std::max(2.0, canvasRect.width()));
    trace_.columns(t0, t1, width, columns_);
    lastColumns_ = columns_.size();
    if (columns_.empty())
        return;
    painter->save();
    painter->setPen(pen_);
    QPolygonF line;
    line.reserve(static_cast<int>(4 * columns_.size()));
    auto flush = [&] {
        if (line.size() > 1)
            painter->drawPolyline(line);
        line.clear();
    };
    std::uint32_t segment = columns_.front().firstSegment;
    for (const auto& c : columns_) {
        if (c.firstSegment != segment)
            flush();  // never a line across a restart or a gap
        appendColumnPoints(
            line, c, [&](double t) { return xMap.transform(t); },
            [&](double v) { return yMap.transform(v); });
        if (c.lastSegment != c.firstSegment) {
            flush();
        }
        segment = c.lastSegment;
    }
    flush();
    painter->restore();
}

}  // namespace piezo::ui
