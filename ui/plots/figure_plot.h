#pragma once
// Draws a run's figure (core/session/run_figures.h) on a QwtPlot: the series in the house
// palette and styles, the markers, the axis titles, and the axes set to the figure's own
// ranges, so a plot is right whether or not it was ever shown or replotted (the report
// renders plots that never reach the screen). The result panel and the report use it.
#include "session/run_figures.h"

#include <QColor>

class QwtPlot;

namespace piezo::ui {

/// The colour of a line of `tone`; models take the series palette by `index`.
QColor toneColor(session::Tone tone, int index = 1);
/// Replaces the plot's curves and markers by the figure's and fixes its axes on the
/// figure's ranges (the zoomer's base follows).
void drawFigure(QwtPlot* plot, const session::Figure& figure);

}  // namespace piezo::ui
