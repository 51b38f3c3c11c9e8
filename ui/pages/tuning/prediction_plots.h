#pragma once
// The tuning page's plots, as tabs: the closed-loop step (y with the setpoint, the
// baseline and what a run measured; u with where the prediction saturates) with the bound
// the model's right-half-plane zero sets, the loop's Bode plot with GM and PM, and |S|
// with Ms. It draws the predictions and the measurement it is given.
#include "control/tuning.h"
#include "ident/transfer_function.h"

#include <QTabWidget>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotZoneItem;

namespace piezo::ui {

class PredictionPlots : public QTabWidget {
    Q_OBJECT
public:
    explicit PredictionPlots(QWidget* parent = nullptr);

    /// Draws `current` against `baseline` (titled "baseline (applied)" or "(paper)"), the
    /// settling bound of `model` at the prediction's undershoot and the saturation of its
    /// input; null `current` clears the predictions.
    void showPrediction(const control::LoopPrediction* current,
                        const control::LoopPrediction* baseline, bool appliedBaseline,
                        const ident::TransferFunction& model, double ts);
    /// What a closed-loop step measured, `shift` seconds to move its step to t = 0.
    void showMeasured(const Eigen::VectorXd& t, const Eigen::VectorXd& y, const Eigen::VectorXd& u,
                      double shift);
    void clearMeasured();

    QwtPlot* stepPlot() const { return yPlot_; }
    QwtPlotCurve* predictedCurve() const { return yCurrent_; }
    QwtPlotCurve* baselineCurve() const { return yBaseline_; }
    QwtPlotCurve* measuredCurve() const { return yMeasured_; }
    QwtPlotMarker* boundMarker() const { return boundMarker_; }
    QwtPlotZoneItem* saturationZone() const { return saturationZone_; }
    QwtPlotMarker* saturationMarker() const { return saturationMarker_; }

private:
    void drawBound(const control::LoopPrediction* current, const ident::TransferFunction& model);
    void drawSaturation(const control::LoopPrediction* current, double ts);

    QwtPlot* yPlot_ = nullptr;
    QwtPlot* uPlot_ = nullptr;
    QwtPlot* magPlot_ = nullptr;
    QwtPlot* phasePlot_ = nullptr;
    QwtPlot* sPlot_ = nullptr;
    QwtPlotCurve* yCurrent_ = nullptr;
    QwtPlotCurve* yBaseline_ = nullptr;
    QwtPlotCurve* yMeasured_ = nullptr;
    QwtPlotCurve* yReference_ = nullptr;
    QwtPlotCurve* uCurrent_ = nullptr;
    QwtPlotCurve* uBaseline_ = nullptr;
    QwtPlotCurve* uMeasured_ = nullptr;
    QwtPlotCurve* mag_ = nullptr;
    QwtPlotCurve* phase_ = nullptr;
    QwtPlotCurve* sens_ = nullptr;
    QwtPlotMarker* gmMarker_ = nullptr;
    QwtPlotMarker* pmMarker_ = nullptr;
    QwtPlotMarker* msMarker_ = nullptr;
    QwtPlotMarker* boundMarker_ = nullptr;
    QwtPlotZoneItem* saturationZone_ = nullptr;
    QwtPlotMarker* saturationMarker_ = nullptr;
};

}  // namespace piezo::ui
