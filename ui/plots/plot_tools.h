#pragma once
// What every plot of the window shares: the canvas and grid, zoom with the mouse
// (rectangle zoom, right click back), pan with the middle button, wheel magnify, a picker
// that reads out the values under the cursor, fixed axis label extents (the canvas does
// not jump when the numbers change width), curves over plain point vectors, and export
// to PNG, SVG or PDF through QwtPlotRenderer.
#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <functional>

class QwtPlotZoomer;

namespace piezo::ui {

/// A fresh plot with the house style and mouse tools; the picker text says `xUnit`/`yUnit`.
void setupPlot(QwtPlot* plot, const QString& xTitle, const QString& yTitle, const QString& xUnit,
               const QString& yUnit);
/// A new plot set up by setupPlot, with the name a screen reader gives it.
QwtPlot* namedPlot(const QString& accessibleName, const QString& xTitle, const QString& yTitle,
                   const QString& xUnit, const QString& yUnit);
/// An axis title in the plots' small font (all titles of a plot look alike).
void setAxisTitle(QwtPlot* plot, QwtAxisId axis, const QString& title);
/// The zoomer installed by setupPlot (to reset it when new data arrive).
QwtPlotZoomer* plotZoomer(QwtPlot* plot);
/// Rescales to the data and makes that the zoomer's base.
void rescaleToData(QwtPlot* plot);

/// A curve attached to `plot`.
QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QColor& color, double width = 1.5,
                       QwtPlotCurve::CurveStyle style = QwtPlotCurve::Lines);
void setCurvePoints(QwtPlotCurve* curve, const QVector<QPointF>& points);

/// Writes the plot as PNG, SVG or PDF (by the file's suffix) at `widthMm` x `heightMm`
/// and 96 dpi; false and *error on failure.
bool exportPlot(QwtPlot* plot, const QString& path, double widthMm, double heightMm,
                QString* error);

/// Palette shared by every plot (colour-blind safe).
namespace colors {
inline const QColor measured{0x1f, 0x5f, 0xbf};
inline const QColor voltage{0xd0, 0x6a, 0x10};
inline const QColor predicted{0x2c, 0xa0, 0x2c};
inline const QColor reference{0x55, 0x55, 0x55};
inline const QColor descending{0xc6, 0x28, 0x28};
inline const QColor band{0x99, 0x99, 0xaa};
QColor series(int i);
}  // namespace colors

}  // namespace piezo::ui
