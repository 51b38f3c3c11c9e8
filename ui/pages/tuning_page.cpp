#include "pages/tuning_page.h"

#include "control/loop_analysis.h"
#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "experiment/stored_runs.h"
#include "ident/table_io.h"
#include "session/app_session.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include <qwt_plot.h>

#include <algorithm>
#include <cmath>

namespace piezo::ui {

TuningPage::TuningPage(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    model_ = control::paperModel();
    buildUi();
    setGains(control::paperGains());
    setModel(model_, tr("the paper's eq. (1)"));
    connect(&session_, &session::AppSession::channelChanged, this, &TuningPage::onChannelChanged);
    connect(&session_, &session::AppSession::activeModelChanged, this, [this](int ch) {
        if (ch == session_.channel())
            useActiveModel();
    });
    connect(&session_, &session::AppSession::stateChanged, this, [this] {
        if (session_.connected())
            readAppliedGains();
        updateApplyState();
    });
    connect(&session_, &session::AppSession::runsChanged, this, &TuningPage::reloadTrials);
    connect(&session_, &session::AppSession::sessionChanged, this, &TuningPage::reloadTrials);
    connect(&session_, &session::AppSession::experimentEnded, this, &TuningPage::onExperimentEnded);
    // What the servo runs comes from the session only (applied, read back, or left by a
    // closed-loop run).
    connect(&session_, &session::AppSession::servoDesignChanged, this, [this](int ch) {
        if (ch == session_.channel())
            takeServoDesign();
    });
    connect(&session_, &session::AppSession::pidApplied, this,
            [this](int ch, const session::ServoDesign&, qint64) {
                if (ch == session_.channel())
                    reloadTrials();
            });
    onChannelChanged();
}

TuningPage::~TuningPage() = default;

void TuningPage::buildUi() {
    auto* left = new QWidget;
    auto* ll = new QVBoxLayout(left);
    ll->setContentsMargins(0, 0, 0, 0);

    // The model and the loop's conditions.
    modelBox_ = new ModelBox;
    ll->addWidget(modelBox_);

    // Gains: spin box + logarithmic slider each.
    gainEditor_ = new GainEditor;
    connect(gainEditor_, &GainEditor::edited, this, &TuningPage::schedulePrediction);
    ll->addWidget(gainEditor_);

    // Presets: the paper's gains and core/control's methods with their constraints.
    presets_ = new TunePresets;
    ll->addWidget(presets_);

    // The reference path of a 2dof design: what Apply and the closed-loop step send with
    // the gains, read-only (Tune fills it).
    refBox_ = new ReferencePathBox;
    ll->addWidget(refBox_);
    connect(refBox_, &ReferencePathBox::removeRequested, this,
            [this] { setReferencePath(control::ReferenceFilter{}); });

    // Device: a bar above the plots, always in view.
    deviceBar_ = new DeviceBar;
    message_ = piezo::ui::messageLabel(QStringLiteral("tuningMessage"));
    ll->addWidget(message_);
    ll->addStretch(1);
    auto* leftScroll = controlColumn(left, 300);

    auto* hl = new QHBoxLayout(this);
    hl->setContentsMargins(4, 4, 4, 4);
    hl->addWidget(leftScroll);
    auto* rightPane = new QWidget;
    auto* rl = new QVBoxLayout(rightPane);
    rl->setContentsMargins(0, 0, 0, 0);
    rl->setSpacing(2);
    rl->addWidget(deviceBar_);
    rl->addWidget(buildPlots(), 1);
    hl->addWidget(rightPane, 1);

    connect(modelBox_, &ModelBox::modelTyped, this,
            [this](const ident::TransferFunction& g) { setModel(g, tr("typed")); });
    connect(modelBox_, &ModelBox::modelRefused, this,
            [this](const QString& why) { setMessage(why, true); });
    connect(modelBox_, &ModelBox::activeModelRequested, this, [this] {
        if (!useActiveModel())
            setMessage(tr("channel %1 has no active model yet: identify one and press "
                          "\"Use for control\"")
                           .arg(session_.channel()),
                       true);
    });
    connect(modelBox_, &ModelBox::paperModelRequested, this,
            [this] { setModel(control::paperModel(), tr("the paper's eq. (1)")); });
    connect(modelBox_, &ModelBox::conditionsChanged, this, &TuningPage::schedulePrediction);
    connect(deviceBar_->baselineCombo(), &QComboBox::currentIndexChanged, this,
            &TuningPage::schedulePrediction);
    connect(presets_->tuneButton(), &QPushButton::clicked, this, &TuningPage::tune);
    connect(presets_, &TunePresets::finished, this, &TuningPage::onTuned);
    connect(presets_, &TunePresets::failed, this, [this](const QString& why) {
        setMessage(tr("tuning failed: %1").arg(why), true);
        Q_EMIT tuned(false);
    });
    connect(applyButton(), &QPushButton::clicked, this, &TuningPage::apply);
    connect(revertButton(), &QPushButton::clicked, this, [this] {
        if (!applied_)
            return;
        setGains(*applied_);
        setReferencePath(appliedReference_);
    });
    connect(runButton(), &QPushButton::clicked, this, &TuningPage::runClosedLoop);
}

QWidget* TuningPage::buildPlots() {
    plots_ = new PredictionPlots;
    plots_->stepPlot()->canvas()->installEventFilter(this);
    metrics_ = new MetricsTable;
    trials_ = new TrialsView;
    connect(trials_, &TrialsView::designChosen, this,
            [this](const control::PidGains& g, const control::ReferenceFilter& path) {
                setGains(g);
                setReferencePath(path);
            });
    // The figures take two thirds: four columns of them must read in German too (the trials
    // view scrolls).
    auto* bottom = splitPair(Qt::Horizontal, metrics_, trials_, 2, 1);
    auto* right = splitPair(Qt::Vertical, plots_, bottom, 3, 2);
    right->setSizes({360, 170});
    right->setChildrenCollapsible(false);
    return right;
}

// --- model and gains

control::PidGains TuningPage::gains() const {
    return gainEditor_->gains();
}

void TuningPage::setGains(const control::PidGains& g) {
    gainEditor_->setGains(g);
    schedulePrediction();
}

void TuningPage::setModel(const ident::TransferFunction& g, const QString& label) {
    // A reference path inverts the model it was designed on (Fr = G/K, Fu = 1/K).
    const bool sameModel = g.num == model_.num && g.den == model_.den && g.delay == model_.delay;
    if (!sameModel && !reference_.empty()) {
        setReferencePath(control::ReferenceFilter{});
        setMessage(tr("the reference path was designed for the previous model: removed (Tune "
                      "with 2dof designs one for this model)"),
                   false);
    }
    model_ = g;
    modelBox_->showModel(g, label);
    plots_->clearMeasured();
    lastMeasured_ = {};
    schedulePrediction();
}

bool TuningPage::useActiveModel() {
    const auto m = session_.activeModel(session_.channel());
    if (!m)
        return false;
    setModel(m->model, tr("%1 from %2").arg(m->label, m->source));
    return true;
}

void TuningPage::onChannelChanged() {
    useActiveModel();
    takeServoDesign();
    if (session_.connected())
        readAppliedGains();
    reloadTrials();
    updateApplyState();
}

void TuningPage::readAppliedGains() {
    const int ch = session_.channel();
    QPointer<TuningPage> self(this);
    session_.readServoDesign(ch, [self, ch](std::optional<session::ServoDesign> d, const QString&) {
        if (!self || !d || ch != self->session_.channel())
            return;
        self->modelBox_->setRestVolts(self->session_.status(ch).volts);
    });
}

void TuningPage::takeServoDesign() {
    const auto& d = session_.servoDesign(session_.channel());
    if (d) {
        applied_ = d->gains;
        appliedReference_ = d->reference;
    } else {
        applied_.reset();
        appliedReference_ = {};
    }
    schedulePrediction();
    updateApplyState();
}

void TuningPage::setReferencePath(const control::ReferenceFilter& f) {
    reference_ = f;
    refBox_->showPath(reference_);
    schedulePrediction();
}

// --- prediction

void TuningPage::schedulePrediction() {
    if (!editPending_) {
        editClock_.start();
        editPending_ = true;
    }
    if (predictionPending_)
        return;
    predictionPending_ = true;
    QTimer::singleShot(0, this, [this] {
        if (predictionPending_)
            predictNow();
    });
}

void TuningPage::predictNow() {
    predictionPending_ = false;
    const control::PidGains g = gains();
    const bool appliedBase = deviceBar_->baseline() == DeviceBar::Baseline::Applied && applied_;
    const control::PidGains base = appliedBase ? *applied_ : control::paperGains();
    const control::ReferenceFilter baseReference =
        appliedBase ? appliedReference_ : control::ReferenceFilter{};
    options_ = modelBox_->predictionConditions();
    options_.antiWindup = gainEditor_->antiWindup();
    predictionValid_ = false;
    predictionError_.clear();
    try {
        // One horizon for both, long enough for the slower of the two loops.
        const double horizon =
            std::max(control::suggestedStepDuration(model_, g, reference_),
                     control::suggestedStepDuration(model_, base, baseReference));
        options_.duration = std::min(horizon, 3000.0);
        control::PredictionOptions baseOptions = options_;
        baseOptions.reference = baseReference;
        control::predictLoop(model_, base, baseOptions, &baselinePrediction_);
        options_.reference = reference_;
        control::predictLoop(model_, g, options_, &current_);
        predictionValid_ = true;
        // predictLoop caps the record (200,000 samples) so every edit redraws at once.
        if (current_.duration < 0.999 * options_.duration)
            setMessage(tr("the prediction stops at %1 s (%2 samples of %3 s): a longer "
                          "sample time shows the whole %4 s")
                           .arg(current_.duration, 0, 'f', 0)
                           .arg(control::kMaxPredictionSamples)
                           .arg(options_.ts)
                           .arg(options_.duration, 0, 'f', 0),
                       true);
    } catch (const std::exception& e) {
        predictionError_ = QString::fromUtf8(e.what());
        current_ = {};
    }
    drawPrediction();
    updateMetrics();
    updateApplyState();
}

void TuningPage::drawPrediction() {
    const bool appliedBase = deviceBar_->baseline() == DeviceBar::Baseline::Applied && applied_;
    plots_->showPrediction(predictionValid_ ? &current_ : nullptr, &baselinePrediction_,
                           appliedBase, model_, options_.ts);
}

void TuningPage::updateMetrics() {
    using Column = MetricsTable::Column;
    metrics_->showColumn(Column::Predicted, predictionValid_ ? &current_.metrics : nullptr,
                         &current_.margins);
    metrics_->showColumn(Column::Baseline,
                         predictionValid_ ? &baselinePrediction_.metrics : nullptr,
                         &baselinePrediction_.margins);
    // Measured: the figures of the last closed-loop step run from this page.
    if (lastMeasured_.isEmpty()) {
        metrics_->showColumn(Column::Measured, nullptr, nullptr);
    } else {
        // Positions are not shown: any scale reads the times and percentages alike.
        const control::StepMetrics s = experiment::stepMetricsFromJson(lastMeasured_, 1.0);
        metrics_->showColumn(Column::Measured, &s, nullptr);
        metrics_->setMeasuredTrial(lastTrial_);
    }
    metrics_->markPredictedUnstable(predictionValid_ && !current_.margins.stable);
}

void TuningPage::updateApplyState() {
    const bool ok = predictionValid_ && current_.margins.stable;
    const bool running = session_.runningExperiment(session_.channel()) != nullptr;
    applyButton()->setEnabled(ok && session_.connected() && !running);
    runButton()->setEnabled(ok && session_.connected() && !running && !closedLoop_);
    // Edited: what the device would not read back as the applied design.
    DeviceBar::Standing st;
    st.predicted = predictionValid_;
    st.predictionError = predictionError_;
    st.stable = current_.margins.stable;
    st.known = applied_.has_value();
    st.gainsEdited = !applied_ || !control::samePidGains(*applied_, gains());
    st.pathEdited = applied_ && !control::sameReferenceFilter(appliedReference_, reference_);
    st.withPath = !reference_.empty();
    revertButton()->setEnabled(applied_.has_value() && (st.gainsEdited || st.pathEdited));
    gainEditor_->markEdited(st.gainsEdited);
    refBox_->markEdited(st.pathEdited);
    deviceBar_->showStanding(st);
}

bool TuningPage::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Paint && watched == plots_->stepPlot()->canvas() && editPending_ &&
        !predictionPending_) {
        // The paint itself counts too: the figure ends when the canvas has been repainted.
        watched->event(event);
        latencies_.push_back(editClock_.nsecsElapsed() * 1e-6);
        editPending_ = false;
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

// --- tuning, device

bool TuningPage::tune() {
    control::TuningOptions o = presets_->options();
    modelBox_->setTuningConditions(&o);
    ident::TransferFunction g = model_;
    // Through the inverse, the session's PI model also says which targets the stack cannot
    // come back to once it has risen (a 2dof feedforward keeps off them).
    if (modelBox_->throughInverse()) {
        QString why;
        const auto d = experiment::sessionInverseDesign(session_.store(), session_.channel(), g,
                                                        o.restOutput, o, &why);
        if (!d) {
            setMessage(why, true);
            return false;
        }
        g = d->design.model;
        o = d->design.options;
    }
    if (!presets_->start(g, o))
        return false;
    setMessage(tr("tuning (%1)…").arg(presets_->methodTitle()), false);
    return true;
}

void TuningPage::onTuned(const control::TuningResult& r) {
    if (!r.ok) {
        setMessage(tr("%1 found no design: %2")
                       .arg(presets_->methodTitle(), QString::fromStdString(r.error)),
                   true);
        Q_EMIT tuned(false);
        return;
    }
    setGains(r.gains);
    setReferencePath(r.reference);  // empty for the 1-DOF methods
    setMessage(r.note.empty() ? tr("%1: settling %2 s, overshoot %3%, Ms %4")
                                    .arg(presets_->methodTitle())
                                    .arg(r.step.settlingTime, 0, 'f', 1)
                                    .arg(r.step.overshootPercent, 0, 'f', 2)
                                    .arg(r.margins.ms, 0, 'f', 2)
                              : QString::fromStdString(r.note),
               r.step.saturates() || !r.rangeLimited.empty());
    Q_EMIT tuned(true);
}

bool TuningPage::stableForDevice(const QString& refusal) {
    if (predictionPending_)
        predictNow();
    if (!predictionValid_ || !current_.margins.stable) {
        setMessage(refusal, true);
        return false;
    }
    return true;
}

bool TuningPage::apply() {
    if (!stableForDevice(tr("an unstable loop is not applied")))
        return false;
    if (!session_.connected()) {
        setMessage(tr("not connected"), true);
        return false;
    }
    const QJsonObject predicted = session::predictedFigures(current_, options_);
    // The design as a whole: gains, weights, reference path and the inverse state it was
    // made for (a model identified through the PI inverse: "Run through the PI inverse").
    session::ServoDesign design{gains(), reference_, modelBox_->throughInverse()};
    const int ch = session_.channel();
    QPointer<TuningPage> self(this);
    session_.applyServoDesign(
        ch, design, predicted, [self, design](bool ok, const QString& why, qint64) {
            if (!self)
                return;
            if (ok) {
                const QString what = design.inverseOn.value_or(false)
                                         ? tr("applied, through the PI inverse")
                                         : tr("applied");
                self->setMessage(why.isEmpty() ? what : tr("%1; %2").arg(what, why),
                                 !why.isEmpty());
            } else {
                self->setMessage(tr("not applied: %1").arg(why), true);
            }
            self->updateApplyState();
            Q_EMIT self->applied(ok);
        });
    return true;
}

bool TuningPage::runClosedLoop() {
    if (!stableForDevice(tr("an unstable loop is not run")))
        return false;
    experiment::ClosedLoopStep step;
    step.gains = gains();
    step.stepNm = modelBox_->stepNm();
    // The loop closes at rest at the rest output, where the prediction's limits are.
    step.fromV = modelBox_->restVolts();
    step.throughInverse = modelBox_->throughInverse();
    step.predictedSettlingS = current_.metrics.settlingTime;
    step.predictionS = current_.duration;
    step.model = QString::fromStdString(ident::modelArgument(model_));
    step.reference = reference_;
    const double duration =
        experiment::closedLoopStepDuration(step.predictedSettlingS, step.predictionS);
    const experiment::ParameterValues v = experiment::closedLoopStepValues(step);
    QString error;
    auto* e = session_.startExperiment(experiment::kindName(experiment::Kind::ClosedLoop),
                                       session_.channel(), v, &error);
    if (!e) {
        setMessage(error, true);
        return false;
    }
    closedLoop_ = e;
    setMessage(tr("closed-loop step of %1 nm running (%2 s)…")
                   .arg(modelBox_->stepNm(), 0, 'f', 0)
                   .arg(duration, 0, 'f', 0),
               false);
    updateApplyState();
    return true;
}

void TuningPage::onExperimentEnded(experiment::Experiment* e) {
    updateApplyState();
    if (!e || e != closedLoop_)
        return;
    closedLoop_ = nullptr;
    auto* cl = qobject_cast<experiment::ClosedLoopExperiment*>(e);
    const bool ok = e->status() == experiment::Status::Completed && cl;
    if (ok) {
        const QJsonObject result = e->result();
        // The run's figures as it stored them (stepMetricsJson: peak_u among them).
        lastMeasured_ = result[QLatin1String("measured")].toObject();
        lastTrial_ = cl->trialId();
        // The test's records start before the step; the prediction at the step.
        const double pre =
            result[QLatin1String("reference")][QLatin1String("pre_step_s")].toDouble();
        plots_->showMeasured(cl->measured().t, cl->measured().y, cl->measured().u, -pre);
        setMessage(tr("closed-loop step done: settling %1 s measured, %2 s predicted")
                       .arg(lastMeasured_[QLatin1String("settling_time_s")].toDouble(), 0, 'f', 1)
                       .arg(current_.metrics.settlingTime, 0, 'f', 1),
                   false);
        updateMetrics();
    } else {
        setMessage(tr("the closed-loop step did not complete: %1").arg(e->failureReason()), true);
    }
    reloadTrials();
    updateApplyState();
    Q_EMIT closedLoopEnded(ok);
}

void TuningPage::reloadTrials() {
    trials_->reload(session_.store(), session_.channel());
}

void TuningPage::setMessage(const QString& text, bool error) {
    showMessage(message_, text, error);
    if (!text.isEmpty())
        Q_EMIT message(text);
}

}  // namespace piezo::ui
