#include "pages/tuning_page.h"

#include "control/loop_analysis.h"
#include "data/background.h"
#include "data/json_number.h"
#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "experiment/stored_runs.h"
#include "plots/plot_tools.h"
#include "protocol/contract.h"
#include "session/app_session.h"
#include "store/session_store.h"
#include "widgets/log_slider.h"
#include "widgets/page_parts.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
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
    auto* deviceBar = new QWidget;
    auto* dl = new QHBoxLayout(deviceBar);
    dl->setContentsMargins(0, 0, 0, 2);
    baseline_ = new QComboBox;
    baseline_->setObjectName(QStringLiteral("baselineCombo"));
    baseline_->addItem(tr("Baseline: the paper's gains"), int(Baseline::Paper));
    baseline_->addItem(tr("Baseline: the applied gains"), int(Baseline::Applied));
    baseline_->setToolTip(tr("What the prediction is compared with"));
    apply_ = new QPushButton(tr("&Apply to device"));
    apply_->setObjectName(QStringLiteral("applyGains"));
    apply_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    apply_->setToolTip(tr("Send the gains to the channel's servo, bumpless (Ctrl+Shift+A)"));
    revert_ = new QPushButton(tr("Re&vert"));
    revert_->setToolTip(tr("Back to the gains the device runs"));
    run_ = new QPushButton(tr("&Run closed-loop step"));
    run_->setObjectName(QStringLiteral("runClosedLoop"));
    run_->setToolTip(
        tr("The closed-loop test with these gains; the measured response is drawn "
           "over the prediction (Ctrl+R)"));
    run_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    dl->addWidget(baseline_);
    dl->addWidget(apply_);
    dl->addWidget(revert_);
    dl->addWidget(run_);
    editedLabel_ = new QLabel;
    editedLabel_->setWordWrap(true);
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
    rl->addWidget(deviceBar);
    rl->addWidget(editedLabel_);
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
    connect(baseline_, &QComboBox::currentIndexChanged, this, &TuningPage::schedulePrediction);
    connect(presets_->tuneButton(), &QPushButton::clicked, this, &TuningPage::tune);
    connect(apply_, &QPushButton::clicked, this, &TuningPage::apply);
    connect(revert_, &QPushButton::clicked, this, [this] {
        if (!applied_)
            return;
        setGains(*applied_);
        setReferencePath(appliedReference_);
    });
    connect(run_, &QPushButton::clicked, this, &TuningPage::runClosedLoop);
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
    auto* bottom = new QSplitter(Qt::Horizontal);
    bottom->addWidget(metrics_);
    bottom->addWidget(trials_);
    bottom->setStretchFactor(0, 3);
    bottom->setStretchFactor(1, 2);
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(plots_);
    right->addWidget(bottom);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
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

double TuningPage::stepCounts() const {
    return modelBox_->stepNm() / experiment::ClosedLoopParams{}.nominalNmPerCount;
}

control::PredictionOptions TuningPage::predictionOptions(const control::PidGains&) const {
    control::PredictionOptions o;
    o.ts = modelBox_->sampleTime();
    o.amplitude = stepCounts();
    const double u0 = protocol::voltsToCode(modelBox_->restVolts());
    o.limits = {-u0, double(protocol::kDacMax) - u0, 0.0};
    o.antiWindup = gainEditor_->antiWindup();
    return o;
}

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
    const bool appliedBase = baseline_->currentData().toInt() == int(Baseline::Applied) && applied_;
    const control::PidGains base = appliedBase ? *applied_ : control::paperGains();
    const control::ReferenceFilter baseReference =
        appliedBase ? appliedReference_ : control::ReferenceFilter{};
    options_ = predictionOptions(g);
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
    const bool appliedBase = baseline_->currentData().toInt() == int(Baseline::Applied) && applied_;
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
    apply_->setEnabled(ok && session_.connected() && !running);
    run_->setEnabled(ok && session_.connected() && !running && !closedLoop_);
    presets_->tuneButton()->setEnabled(!tuning_);
    const control::PidGains g = gains();
    // Edited: what the device would not read back as the applied design.
    const bool gainsEdited = !applied_ || !control::samePidGains(*applied_, g);
    const bool pathEdited =
        applied_ && !control::sameReferenceFilter(appliedReference_, reference_);
    const bool edited = gainsEdited || pathEdited;
    revert_->setEnabled(applied_.has_value() && edited);
    gainEditor_->markEdited(gainsEdited);
    refBox_->markEdited(pathEdited);
    const QString red = QStringLiteral("<span style='color:%1'>%2</span>")
                            .arg(errorColor(editedLabel_), QStringLiteral("%1"));
    if (!predictionValid_)
        editedLabel_->setText(
            red.arg(tr("No prediction: %1").arg(predictionError_.toHtmlEscaped())));
    else if (!current_.margins.stable)
        editedLabel_->setText(red.arg(tr("<b>Unstable loop</b>: these gains cannot be applied")));
    else if (!applied_)
        editedLabel_->setText(tr("The device's gains are not known yet (not connected)"));
    else if (gainsEdited)
        editedLabel_->setText(tr("<b>Edited</b>: not applied yet (highlighted)"));
    else if (pathEdited && reference_.empty())
        editedLabel_->setText(
            tr("The device runs these gains with a reference path: Apply "
               "runs them without it"));
    else if (pathEdited)
        editedLabel_->setText(
            tr("The device runs these gains without this reference path: "
               "Apply sends it (highlighted)"));
    else if (!reference_.empty())
        editedLabel_->setText(tr("The device runs these gains and this reference path"));
    else
        editedLabel_->setText(tr("The device runs these gains"));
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
    if (tuning_)
        return false;
    control::TuningMethod method;
    if (!presets_->method(&method))
        return false;
    control::TuningOptions o = presets_->options();
    o.ts = modelBox_->sampleTime();
    // The step asked from the rest output, inside the DAC's range: every method's prediction
    // simulates it, itae searches within it, 2dof's feedforward stays in its headroom.
    o.restOutput = protocol::voltsToCode(modelBox_->restVolts());
    o.step = stepCounts();
    o.uMin = 0;
    o.uMax = protocol::kDacMax;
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
    tuning_ = true;
    updateApplyState();
    setMessage(tr("tuning (%1)…").arg(presets_->methodTitle()), false);
    data::runInBackground(
        this, [g, method, o] { return control::tunePid(g, method, o); },
        [this](control::TuningResult r) {
            tuning_ = false;
            if (!r.ok) {
                setMessage(tr("%1 found no design: %2")
                               .arg(presets_->methodTitle(), QString::fromStdString(r.error)),
                           true);
                updateApplyState();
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
        },
        [this](const QString& why) {
            tuning_ = false;
            setMessage(tr("tuning failed: %1").arg(why), true);
            updateApplyState();
            Q_EMIT tuned(false);
        });
    return true;
}

bool TuningPage::apply() {
    if (predictionPending_)
        predictNow();
    if (!predictionValid_ || !current_.margins.stable) {
        setMessage(tr("an unstable loop is not applied"), true);
        return false;
    }
    if (!session_.connected()) {
        setMessage(tr("not connected"), true);
        return false;
    }
    QJsonObject predicted;
    for (const auto& [key, value] : control::loopFigures(current_.metrics, current_.margins))
        predicted.insert(QString::fromStdString(key), data::jsonNumber(value));
    predicted.insert(QStringLiteral("stable"), current_.margins.stable);
    predicted.insert(QStringLiteral("ts"), options_.ts);
    predicted.insert(QStringLiteral("amplitude_counts"), options_.amplitude);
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
    if (predictionPending_)
        predictNow();
    if (!predictionValid_ || !current_.margins.stable) {
        setMessage(tr("an unstable loop is not run"), true);
        return false;
    }
    experiment::ClosedLoopStep step;
    step.gains = gains();
    step.stepNm = modelBox_->stepNm();
    // The loop closes at rest at the rest output, where the prediction's limits are.
    step.fromV = modelBox_->restVolts();
    step.throughInverse = modelBox_->throughInverse();
    step.predictedSettlingS = current_.metrics.settlingTime;
    step.predictionS = current_.duration;
    step.model = ModelBox::modelText(model_);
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
        lastMeasured_ = result[QLatin1String("measured")].toObject();
        lastMeasured_.insert(QStringLiteral("peak_u"),
                             cl->measured().u.size() ? cl->measured().u.cwiseAbs().maxCoeff()
                                                     : std::numeric_limits<double>::quiet_NaN());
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
