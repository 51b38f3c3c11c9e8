#pragma once
// The identification page's plots, as tabs: the record (y and u, the selected range
// shaded; a left drag picks the range) and, for the models it is given, their simulated
// output over the measured one (Figs. 3-4), the residuals, the pole-zero map, the step
// responses and the Bode plot. Every curve is core's (IdentifiedModel::simulate,
// ident::stepResponse over ident::stepHorizon, ident::bode on ident::modelFrequencies).
#include "ident/model_table.h"

#include <Eigen/Core>
#include <QTabWidget>

#include <map>
#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotZoneItem;

namespace piezo::ui {

class ModelPlots : public QTabWidget {
    Q_OBJECT
public:
    explicit ModelPlots(QWidget* parent = nullptr);

    /// The record (t in s from its start); empty vectors clear it.
    void showRecord(const Eigen::VectorXd& t, const Eigen::VectorXd& u, const Eigen::VectorXd& y);
    /// The range the fit uses, shaded when `shown`.
    void showRange(double from, double to, bool shown);
    /// The models `rows` of `table` over `data`, the record the table was fitted to, whose
    /// first sample is at `start` s; no rows: the measured output alone (none without a
    /// table).
    void showModels(const ident::ModelTable& table, const std::vector<int>& rows,
                    const ident::IdentData& data, double start);
    /// Every model curve gone (a new record).
    void clearModels();
    void showOutput();

    /// The simulated-output curve of a model of the table (null when it is not drawn).
    QwtPlotCurve* overlayCurve(int modelIndex) const;

Q_SIGNALS:
    /// A left drag on the record picked the range [from, to] s.
    void rangePicked(double from, double to);

private:
    std::vector<QwtPlot*> modelPlots() const;

    QwtPlot* dataPlot_ = nullptr;
    QwtPlotCurve* dataY_ = nullptr;
    QwtPlotCurve* dataU_ = nullptr;
    QwtPlotZoneItem* zone_ = nullptr;
    QwtPlot* outputPlot_ = nullptr;
    QwtPlot* residualPlot_ = nullptr;
    QwtPlot* pzPlot_ = nullptr;
    QwtPlot* stepPlot_ = nullptr;
    QwtPlot* magPlot_ = nullptr;
    QwtPlot* phasePlot_ = nullptr;
    std::map<int, QwtPlotCurve*> overlays_;  // model index -> output curve
};

}  // namespace piezo::ui
