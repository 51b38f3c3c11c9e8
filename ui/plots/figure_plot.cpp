#include "plots/figure_plot.h"

#include "plots/plot_tools.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoomer.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

namespace piezo::ui {

QColor toneColor(session::Tone tone, int index) {
    using session::Tone;
    switch (tone) {
        case Tone::Measured:
            return colors::measured;
        case Tone::Output:
            return colors::voltage;
        case Tone::Predicted:
            return colors::predicted;
        case Tone::Reference:
            return colors::reference;
        case Tone::Descending:
            return colors::descending;
        case Tone::Band:
            return colors::band;
        case Tone::Model:
            return colors::series(index);
    }
    return colors::measured;
}

void drawFigure(QwtPlot* plot, const session::Figure& figure) {
    using Style = session::FigureSeries::Style;
    plot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    setAxisTitle(plot, QwtAxis::XBottom, figure.xTitle);
    setAxisTitle(plot, QwtAxis::YLeft, figure.yTitle);
    plot->setAxisMaxMajor(QwtAxis::XBottom, figure.maxXTicks);
    plot->setAxisVisible(QwtAxis::YRight, false);
    int models = 0;
    for (const session::FigureSeries& s : figure.series) {
        const QColor color = toneColor(s.tone, s.tone == session::Tone::Model ? ++models : 1);
        QwtPlotCurve::CurveStyle style = QwtPlotCurve::Lines;
        if (s.style == Style::Dots)
            style = QwtPlotCurve::NoCurve;
        else if (s.style == Style::Steps)
            style = QwtPlotCurve::Steps;
        else if (s.style == Style::Sticks)
            style = QwtPlotCurve::Sticks;
        auto* c = addCurve(plot, s.name, color, s.width, style);
        if (s.dashed)
            c->setPen(color, s.width, Qt::DashLine);
        if (s.style == Style::Dots || s.style == Style::Sticks) {
            const int size = s.style == Style::Dots ? 5 : 7;
            c->setSymbol(
                new QwtSymbol(QwtSymbol::Ellipse, QBrush(color), QPen(color), QSize(size, size)));
            c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        }
        QVector<QPointF> points;
        points.reserve(static_cast<int>(s.x.size()));
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
            points << QPointF(s.x[i], s.y[i]);
        setCurvePoints(c, points);
    }
    for (const session::FigureMarker& m : figure.markers) {
        auto* marker = new QwtPlotMarker(m.label);
        const QColor color = toneColor(m.tone);
        marker->setLineStyle(m.vertical ? QwtPlotMarker::VLine : QwtPlotMarker::HLine);
        marker->setLinePen(color, 1.0, m.vertical ? Qt::DashLine : Qt::DotLine);
        if (m.vertical)
            marker->setXValue(m.value);
        else
            marker->setYValue(m.value);
        if (!m.label.isEmpty()) {
            QwtText t(m.label);
            t.setColor(color);
            marker->setLabel(t);
            marker->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
        }
        marker->attach(plot);
    }
    const session::AxisRange x = figure.xRange(), y = figure.yRange();
    plot->setAxisScale(QwtAxis::XBottom, x.lo, x.hi);
    plot->setAxisScale(QwtAxis::YLeft, y.lo, y.hi);
    plot->replot();
    if (auto* z = plotZoomer(plot))
        z->setZoomBase(true);
}

}  // namespace piezo::ui
