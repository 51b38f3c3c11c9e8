#pragma once
// A Qwt plot item that draws a data::MinMaxTrace: one min/max column per pixel at most,
// so its cost follows the canvas width, not the number of points; segments (restarts,
// gaps) are never joined. Use a 1-pixel pen: wider pens go through Qt's stroker, which
// costs ten times as much per frame (bench_live_view: 1.4 ms against 16 ms for six traces).
#include "data/minmax_trace.h"

#include <QPen>
#include <QPolygonF>

#include <qwt_plot_item.h>

#include <vector>

namespace piezo::ui {

/// The points a column is drawn with, placed by x(t) and y(value): its first value, its min
/// and max half-way (in the order that joins the first and the last without a spike), its
/// last value. The live traces draw their columns so, and so does a decimated curve.
template <class X, class Y>
void appendColumnPoints(QPolygonF& line, const data::MinMaxTrace::Column& c, X x, Y y) {
    const double xa = x(c.tFirst);
    const double xb = x(c.tLast);
    line << QPointF(xa, y(c.yFirst));
    if (c.yMin != c.yMax) {
        const double xm = 0.5 * (xa + xb);
        const bool risingFirst = c.yFirst <= c.yLast;
        line << QPointF(xm, y(risingFirst ? c.yMin : c.yMax))
             << QPointF(xm, y(risingFirst ? c.yMax : c.yMin));
    }
    if (c.tLast != c.tFirst || c.yLast != c.yFirst)
        line << QPointF(xb, y(c.yLast));
}

class TraceItem : public QwtPlotItem {
public:
    TraceItem(const QString& title, const data::MinMaxTrace& trace, const QPen& pen);
    int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 1; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QRectF boundingRect() const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;
    /// Columns drawn by the last draw() (for the self-test's figures).
    std::size_t lastColumns() const { return lastColumns_; }

private:
    const data::MinMaxTrace& trace_;
    QPen pen_;
    mutable std::vector<data::MinMaxTrace::Column> columns_;
    mutable std::size_t lastColumns_ = 0;
};

}  // namespace piezo::ui
