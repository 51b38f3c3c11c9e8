#pragma once
// The session report as PDF: the model core builds (session::SessionReport: cover, run
// list, per channel each completed run with its parameters, headline, tables and figures)
// laid out on A4 pages with QTextDocument tables, each figure drawn on a plot built for
// the page (plots/figure_plot: axes fixed on the figure's ranges, never Qwt's 0..1000
// defaults) and rendered by QwtPlotRenderer, every page numbered. `piezodesk --report
// SESSION --out report.pdf` writes it without a window; File → Report from the window.
#include <QString>

#include <memory>

class QwtPlot;

namespace piezo::session {
struct Figure;
}
namespace piezo::store {
class SessionStore;
}

namespace piezo::ui {

/// Writes the report of `store`; false and *error (naming the file) when it cannot.
/// *pages receives the number of pages written.
bool writeSessionReport(store::SessionStore& store, const QString& pdfPath, QString* error,
                        int* pages = nullptr);

/// The plot a figure is drawn on for the report (house style, the legend in the canvas,
/// `caption` as its title, laid out at the size it is rendered at); exposed so tests can
/// read its axes.
std::unique_ptr<QwtPlot> reportPlot(const session::Figure& figure, const QString& caption = {});

}  // namespace piezo::ui
