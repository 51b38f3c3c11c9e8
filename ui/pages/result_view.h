#pragma once
// The result panel of a run: the headline, the main and second figure and the table of
// figures that core/session/run_figures describes from the result JSON and the run's own
// samples, drawn by plots/figure_plot. Used by the experiment pages (the run just done)
// and the session page (any stored run), so a stored run looks exactly as it did when it
// ended, and alike in the PDF report.
#include <QWidget>

class QLabel;
class QScrollArea;
class QSplitter;
class QTableWidget;
class QwtPlot;

namespace piezo::session {
struct RunFigures;
}

namespace piezo::ui {

class ResultView : public QWidget {
    Q_OBJECT
public:
    explicit ResultView(QWidget* parent = nullptr);

    void clear(const QString& message = {});
    /// Draws what core described of a run (session::RunFigures::describe or ofStoredRun).
    void show(const session::RunFigures& figures);

    QLabel* summary() const { return summary_; }
    QwtPlot* mainPlot() const { return main_; }
    QTableWidget* table() const { return table_; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    /// The headline's area as tall as its text at the present width (at most 240 px, then
    /// it scrolls), so that a one-line headline leaves the height to the figures.
    void fitSummary();

    QLabel* summary_ = nullptr;
    QScrollArea* summaryScroll_ = nullptr;
    QwtPlot* main_ = nullptr;
    QwtPlot* second_ = nullptr;
    QTableWidget* table_ = nullptr;
    QSplitter* figuresOverTable_ = nullptr;
};

}  // namespace piezo::ui
