#pragma once
// The tuning page's table of figures: the predicted step and loop, the baseline's, and the
// last measured closed-loop step, one column each (rise, overshoot, undershoot, settling,
// IAE, peak input or its saturation, GM, PM, Ms, stability). It formats what it is given
// and knows nothing of where the figures come from.
#include "control/closed_loop.h"
#include "control/loop_analysis.h"

#include <QTableWidget>

namespace piezo::ui {

class MetricsTable : public QTableWidget {
    Q_OBJECT
public:
    enum Column { Predicted, Baseline, Measured, ColumnCount };
    explicit MetricsTable(QWidget* parent = nullptr);

    /// Fills a column; null step metrics clear it, null margins leave the loop rows empty.
    void showColumn(Column column, const control::StepMetrics* step,
                    const control::LoopMargins* margins);
    /// The measured column's header ("Trial 7"; "Measured" for trial < 0).
    void setMeasuredTrial(qint64 trial);
    /// The predicted column tinted red (an unstable loop).
    void markPredictedUnstable(bool unstable);

    /// "saturates at 65535 codes from 0.15 s to 1.36 s (1.22 s in all)": the tooltip of the
    /// peak input, and the label the step plot puts at the saturation.
    static QString saturationSummary(const control::StepMetrics& m);
};

}  // namespace piezo::ui
