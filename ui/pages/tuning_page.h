#pragma once
// The PID tuning page (the paper's section IV-C, after MATLAB's PID Tuner): the channel's
// active model (or eq. (1), or one typed as NUM/DEN), the gains as spin boxes with
// logarithmic sliders, presets from core/control's tuning methods, and a prediction
// redrawn on every edit: the closed-loop step (y and u) against a baseline, the loop's
// Bode plot with its margins, |S| with Ms, and a metrics table. The step plot marks the
// limit the model's right-half-plane zero sets at the prediction's undershoot. A
// two-degree-of-freedom design (2dof) adds a reference path (shown read-only), predicted,
// applied and run with the gains. Apply sends the design to the running servo (bumpless)
// and stores the trial; "Run closed-loop step" runs the closed-loop test with it and
// overlays what the stack did on what the model predicted.
#include "control/tuning.h"
#include "ident/transfer_function.h"
#include "pages/tuning/device_bar.h"
#include "pages/tuning/gain_editor.h"
#include "pages/tuning/metrics_table.h"
#include "pages/tuning/model_box.h"
#include "pages/tuning/prediction_plots.h"
#include "pages/tuning/reference_path_box.h"
#include "pages/tuning/trials_view.h"
#include "pages/tuning/tune_presets.h"

#include <QElapsedTimer>
#include <QJsonObject>
#include <QPointer>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;
class QTableWidget;
class QStandardItemModel;
class QTabWidget;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotZoneItem;

namespace piezo::session {
class AppSession;
}
namespace piezo::experiment {
class Experiment;
}

namespace piezo::ui {

class LogSlider;

class TuningPage : public QWidget {
    Q_OBJECT
public:
    /// The order of GainEditor::Gain (the tests name the fields by it).
    enum Gain { Kp, Ki, Kd, N, GainCount };

    explicit TuningPage(session::AppSession& session, QWidget* parent = nullptr);
    ~TuningPage() override;

    // --- what the operator works with
    QDoubleSpinBox* gainSpin(Gain g) const {
        return gainEditor_->spin(static_cast<GainEditor::Gain>(g));
    }
    LogSlider* gainSlider(Gain g) const {
        return gainEditor_->slider(static_cast<GainEditor::Gain>(g));
    }
    QDoubleSpinBox* bSpin() const { return gainEditor_->bSpin(); }
    QDoubleSpinBox* cSpin() const { return gainEditor_->cSpin(); }
    QComboBox* presetCombo() const { return presets_->methodCombo(); }
    QPushButton* tuneButton() const { return presets_->tuneButton(); }
    QPushButton* applyButton() const { return deviceBar_->applyButton(); }
    QPushButton* revertButton() const { return deviceBar_->revertButton(); }
    QPushButton* runButton() const { return deviceBar_->runButton(); }
    QComboBox* baselineCombo() const { return deviceBar_->baselineCombo(); }
    QLineEdit* modelEdit() const { return modelBox_->modelEdit(); }
    QDoubleSpinBox* sampleTimeSpin() const { return modelBox_->sampleTimeSpin(); }
    QDoubleSpinBox* restVoltsSpin() const { return modelBox_->restVoltsSpin(); }
    QDoubleSpinBox* stepSpin() const { return modelBox_->stepSpin(); }
    QLabel* messageLabel() const { return message_; }
    // The parts (pages/tuning/): the figures, the trials, the plots.
    QTableWidget* metricsTable() const { return metrics_; }
    QTableView* trialsView() const { return trials_->table(); }
    PredictionPlots* plots() const { return plots_; }
    QwtPlot* stepPlot() const { return plots_->stepPlot(); }
    QwtPlotCurve* predictedCurve() const { return plots_->predictedCurve(); }
    QwtPlotCurve* baselineCurve() const { return plots_->baselineCurve(); }
    QwtPlotCurve* measuredCurve() const { return plots_->measuredCurve(); }
    /// The vertical line at the earliest settling the model's RHP zero allows at the
    /// prediction's undershoot (hidden when the model has no such zero).
    QwtPlotMarker* boundMarker() const { return plots_->boundMarker(); }
    /// Where the predicted input saturates: a band over the saturated interval of the u plot
    /// and a line at its start labelled with where and how long (hidden when it does not).
    QwtPlotZoneItem* saturationZone() const { return plots_->saturationZone(); }
    QwtPlotMarker* saturationMarker() const { return plots_->saturationMarker(); }
    QLineEdit* referenceSetpointEdit() const { return refBox_->setpointEdit(); }
    QLineEdit* referenceFeedforwardEdit() const { return refBox_->feedforwardEdit(); }
    QLineEdit* referenceImpulsesEdit() const { return refBox_->impulsesEdit(); }
    QPushButton* removeReferenceButton() const { return refBox_->removeButton(); }

    // --- state
    /// The gains in the fields (kp, ki, kd, n, b, c).
    control::PidGains gains() const;
    void setGains(const control::PidGains& g);
    /// The reference path of the design in the fields (a 2dof design's; empty: the PID
    /// alone). Tune sets it (1-DOF methods clear it), a new model clears it.
    const control::ReferenceFilter& referencePath() const { return reference_; }
    void setReferencePath(const control::ReferenceFilter& f);
    /// The gains the device runs (AppSession::servoDesign: applied, read back or left by a
    /// closed-loop run; none before).
    const std::optional<control::PidGains>& appliedGains() const { return applied_; }
    /// The reference path the device runs with them (empty: none or off).
    const control::ReferenceFilter& appliedReferencePath() const { return appliedReference_; }
    const ident::TransferFunction& model() const { return model_; }
    /// Uses this model (label says where it came from).
    void setModel(const ident::TransferFunction& g, const QString& label);
    /// The channel's active model of the session; false when it has none.
    bool useActiveModel();
    const control::LoopPrediction& prediction() const { return current_; }
    const control::LoopPrediction& baselinePrediction() const { return baselinePrediction_; }
    const control::PredictionOptions& predictionOptions() const { return options_; }
    /// True when the loop of the fields is stable (Apply is enabled only then).
    bool stable() const { return current_.margins.stable; }
    /// Recomputes the prediction now (edits schedule it for the next event-loop turn).
    void predictNow();
    /// Runs the preset's method on the model; the gains arrive asynchronously
    /// (tuned(ok)). False when it cannot start (the reason in messageLabel()).
    bool tune();
    /// Sends the fields' gains to the device (what Apply does).
    bool apply();
    /// Starts the closed-loop step with the fields' gains; false with the reason.
    bool runClosedLoop();
    /// True while the closed-loop step started from this page runs.
    bool closedLoopRunning() const { return closedLoop_ != nullptr; }
    /// Slider/spin edit -> repainted step plot, ms, one entry per repaint that followed an
    /// edit (the figure of "updated on every edit within 50 ms").
    const std::vector<double>& repaintLatenciesMs() const { return latencies_; }

Q_SIGNALS:
    void tuned(bool ok);
    void applied(bool ok);
    /// The closed-loop step started from this page ended (any outcome).
    void closedLoopEnded(bool ok);
    void message(const QString& text);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildUi();
    QWidget* buildPlots();
    void schedulePrediction();
    void drawPrediction();
    void updateMetrics();
    /// The loop of the fields is predicted stable (a pending prediction made first): what
    /// Apply and Run need; else false with `refusal` in the message line.
    bool stableForDevice(const QString& refusal);
    void updateApplyState();
    void onChannelChanged();
    void readAppliedGains();
    /// applied_ and appliedReference_ from AppSession::servoDesign of the channel.
    void takeServoDesign();
    void reloadTrials();
    void onExperimentEnded(experiment::Experiment* e);
    void onTuned(const control::TuningResult& r);
    void setMessage(const QString& text, bool error);

    session::AppSession& session_;
    ident::TransferFunction model_;
    ModelBox* modelBox_ = nullptr;
    GainEditor* gainEditor_ = nullptr;
    TunePresets* presets_ = nullptr;
    DeviceBar* deviceBar_ = nullptr;
    QLabel* message_ = nullptr;
    PredictionPlots* plots_ = nullptr;
    MetricsTable* metrics_ = nullptr;
    TrialsView* trials_ = nullptr;
    ReferencePathBox* refBox_ = nullptr;
    control::PredictionOptions options_;
    control::LoopPrediction current_, baselinePrediction_;
    control::ReferenceFilter reference_;
    std::optional<control::PidGains> applied_;
    control::ReferenceFilter appliedReference_;
    bool predictionPending_ = false;
    bool predictionValid_ = false;
    QString predictionError_;
    QElapsedTimer editClock_;
    bool editPending_ = false;  // an edit waits for its repaint to be timed
    std::vector<double> latencies_;
    QPointer<experiment::Experiment> closedLoop_;
    QJsonObject lastMeasured_;  // figures of the last closed-loop step from this page
    qint64 lastTrial_ = -1;
};

}  // namespace piezo::ui
