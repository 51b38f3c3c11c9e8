#pragma once
// What a completed run shows, described without widgets: a headline, its tables (the
// recommended model's row marked) and its figures (series, markers, axis titles, and the
// ranges that hold them). The window's result panel (ui/pages/result_view) and the PDF
// report (ui/report) draw the same description, so a stored run looks alike on screen
// and on paper, and tests read it without a display.
//   init        the readings with their mean (the zero)
//   sweep       y against the output, ascending and descending (Fig. 5), eq. (2)'s line;
//               the residuals
//   step        the response with the step, the settling band and time; the output
//   verify      target against measured (eqs. 8-9), the errors; the points as a table
//   closed-loop reference, measured and predicted (stored since the response is kept in
//               the result; older runs: setpoint and measured); the output; the figures
//   identify    TABLE I as a table (fit %, R² %); the record with the recommended
//               model's output over it when the record is given
#include "store/records.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QStringList>

#include <vector>

namespace piezo::experiment {
struct StepRecord;
}
namespace piezo::store {
class SessionStore;
}

namespace piezo::session {

/// The role of a line, which the drawing maps to the house palette.
enum class Tone { Measured, Output, Predicted, Reference, Descending, Band, Model };

struct FigureSeries {
    enum class Style { Line, Steps, Dots, Sticks };
    QString name;
    Tone tone = Tone::Measured;
    Style style = Style::Line;
    double width = 1.5;
    bool dashed = false;
    std::vector<double> x, y;
};

struct FigureMarker {
    bool vertical = true;  ///< else a horizontal line at `value`
    double value = 0;
    QString label;
    Tone tone = Tone::Reference;
};

struct AxisRange {
    double lo = 0, hi = 1;
};

struct Figure {
    QString title;  ///< what the figure shows, for the report's caption
    QString xTitle, yTitle;
    int maxXTicks = 8;
    std::vector<FigureSeries> series;
    std::vector<FigureMarker> markers;

    bool hasData() const;
    /// Every series' x and the vertical markers, widened by 2 % (a constant: +-0.5), or
    /// by 6 % when a series draws symbols (dots, sticks), so that none sits on the border.
    AxisRange xRange() const;
    /// Every series' y and the horizontal markers, widened by 5 % (a constant: +-0.5).
    AxisRange yRange() const;
    /// The corner of the ranges above where a legend hides the fewest points of the
    /// series (each line sampled along its segments, each stick along its stem): top
    /// right unless data is there, then top left, bottom right, bottom left.
    Qt::Alignment emptiestCorner() const;
};

struct FigureTable {
    QStringList header;
    std::vector<QStringList> rows;
    int highlighted = -1;  ///< the row to mark (the recommended model), -1 none
    QString note;          ///< plain text under the table
};

struct RunFigures {
    Q_DECLARE_TR_FUNCTIONS(piezo::session::RunFigures)
public:
    QString headline;  ///< rich text (an HTML fragment)
    QStringList warnings;
    std::vector<FigureTable> tables;
    std::vector<Figure> figures;  ///< the main figure first

    /// The description of a run of `kind` from its result and its own samples; `record`
    /// (an identify run's step record) adds the recommended model's output over it.
    static RunFigures describe(const QString& kind, const QJsonObject& result,
                               const std::vector<store::SampleRecord>& samples,
                               const experiment::StepRecord* record = nullptr);
    /// The same for a run of `store`, with its samples and, for an identify run, its step
    /// record (read as the Identify page reads it).
    static RunFigures ofStoredRun(store::SessionStore& store, const store::RunInfo& run);
};

}  // namespace piezo::session
