#include "pages/experiment_page.h"

#include "control/reference_shaper.h"
#include "experiment/kinds.h"
#include "ident/table_io.h"
#include "pages/result_view.h"
#include "plots/plot_tools.h"
#include "plots/trace_item.h"
#include "session/app_session.h"
#include "session/run_figures.h"
#include "store/session_store.h"
#include "widgets/page_parts.h"
#include "widgets/parameter_form.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot.h>

namespace piezo::ui {

namespace {
QString etaText(double seconds) {
    if (seconds < 0)
        return {};
    const int s = static_cast<int>(seconds + 0.5);
    return s >= 3600 ? QStringLiteral("%1:%2:%3")
                           .arg(s / 3600)
                           .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
                           .arg(s % 60, 2, 10, QLatin1Char('0'))
                     : QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}
}  // namespace

ExperimentPage::ExperimentPage(const QString& kind, session::AppSession& session, QWidget* parent)
    : QWidget(parent), kind_(kind), session_(session), spec_(experiment::findExperiment(kind)) {
    setObjectName(QStringLiteral("page_") + kind);
    auto* outer = new QHBoxLayout(this);

    // Left: what to run.
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* title = new QLabel(QStringLiteral("<b>%1</b>").arg(spec_->title));
    auto* help = noteLabel(spec_->help);
    leftLayout->addWidget(title);
    leftLayout->addWidget(help);
    channelLabel_ = new QLabel;
    channelLabel_->setWordWrap(true);  // the column is narrow, longer in German
    leftLayout->addWidget(channelLabel_);
    auto* params = new QGroupBox(tr("Parameters"));
    auto* pl = new QVBoxLayout(params);
    form_ = new ParameterForm(*spec_);
    auto* scroll = new QScrollArea;
    scroll->setWidget(form_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumHeight(120);
    pl->addWidget(scroll, 1);
    note_ = new QLabel;
    note_->setWordWrap(true);
    pl->addWidget(note_);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("validationMessage"));
    message_->setWordWrap(true);
    message_->setStyleSheet(
        QStringLiteral("color:%1; font-weight:bold;").arg(errorColor(message_)));
    pl->addWidget(message_);
    if (experiment::isKind(kind_, experiment::Kind::ClosedLoop)) {
        // The form starts from the design the channel runs (Apply on the tuning page), not
        // from the paper's gains; the button brings those back for the paper's experiment.
        paperGains_ = pushButton(
            tr("Paper's gains"), QStringLiteral("paperGainsButton"),
            tr("The paper's experiment: Kp 0.25, Ki 0.005, Kd 1, N 100, no reference path, "
               "no inverse (the other fields stay as they are)"));
        auto* row = new QHBoxLayout;
        row->addWidget(paperGains_);
        row->addStretch(1);
        pl->addLayout(row);
        designNote_ = noteLabel({}, QStringLiteral("designNote"));
        pl->addWidget(designNote_);
    }
    leftLayout->addWidget(params, 1);
    auto* buttons = new QHBoxLayout;
    start_ = pushButton(tr("Start"), QStringLiteral("startButton"),
                        tr("Run the experiment on the selected channel (Ctrl+R)"),
                        QKeySequence(Qt::CTRL | Qt::Key_R));
    cancel_ = pushButton(tr("Cancel"), QStringLiteral("cancelButton"),
                         tr("Stop the run; the channel goes to 0 V in open loop and the data so "
                            "far is kept (Ctrl+.)"),
                         QKeySequence(Qt::CTRL | Qt::Key_Period));
    again_ = pushButton(tr("Run again"), QStringLiteral("againButton"),
                        tr("Run once more with the parameters of the last run"));
    auto* defaults = pushButton(tr("Defaults"), {}, tr("The paper's values"));
    buttons->addWidget(start_);
    buttons->addWidget(cancel_);
    buttons->addWidget(again_);
    buttons->addStretch(1);
    buttons->addWidget(defaults);
    leftLayout->addLayout(buttons);
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setFormat(QStringLiteral("%p%"));
    leftLayout->addWidget(progress_);
    status_ = new QLabel(tr("Idle"));
    status_->setObjectName(QStringLiteral("runStatus"));
    status_->setWordWrap(true);
    leftLayout->addWidget(status_);
    left->setMinimumWidth(300);
    left->setMaximumWidth(380);

    // Right: the run as it goes, then its result.
    // The run's live data while it runs, its result when it ends: two tabs, so each has
    // the page's full height at 1280 x 800; the page switches between them by itself.
    auto* right = new QTabWidget;
    right->setObjectName(QStringLiteral("runTabs"));
    tabs_ = right;
    auto* runBox = new QWidget;
    auto* rl = new QVBoxLayout(runBox);
    runPlot_ = new QwtPlot;
    runPlot_->setObjectName(QStringLiteral("runPlot"));
    setupPlot(runPlot_, tr("device time [s]"), tr("displacement [nm]"), tr("s"), tr("nm"));
    runPlot_->enableAxis(QwtAxis::YRight, true);
    setAxisTitle(runPlot_, QwtAxis::YRight, tr("output [V]"));
    auto* pos = new TraceItem(tr("displacement"), runPosition_, QPen(colors::measured, 1.0));
    pos->attach(runPlot_);
    auto* volts = new TraceItem(tr("output"), runVolts_, QPen(colors::voltage, 1.0));
    volts->setYAxis(QwtAxis::YRight);
    volts->attach(runPlot_);
    runPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    runPlot_->setMinimumHeight(120);
    rl->addWidget(runPlot_);
    result_ = new ResultView;
    right->addTab(runBox, tr("Live data of this run"));
    right->addTab(result_, tr("Result"));

    outer->addWidget(left);
    outer->addWidget(right, 1);

    connect(form_, &ParameterForm::edited, this, &ExperimentPage::validate);
    connect(start_, &QPushButton::clicked, this, &ExperimentPage::start);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (experiment_)
            experiment_->cancel();
    });
    connect(again_, &QPushButton::clicked, this, [this] {
        form_->setValues(lastValues_);
        start();
    });
    connect(defaults, &QPushButton::clicked, form_, &ParameterForm::resetToDefaults);
    if (paperGains_) {
        connect(paperGains_, &QPushButton::clicked, this, &ExperimentPage::usePaperGains);
        connect(&session_, &session::AppSession::pidApplied, this,
                [this](int ch, const session::ServoDesign& d, qint64) { showDesign(ch, d); });
        connect(&session_, &session::AppSession::channelChanged, this,
                &ExperimentPage::loadAppliedDesign);
        connect(&session_, &session::AppSession::activeModelChanged, this, [this](int ch) {
            if (ch == session_.channel())
                loadAppliedDesign();
        });
        connect(&session_, &session::AppSession::stateChanged, this, [this] {
            if (session_.connected())
                loadAppliedDesign();
        });
    }
    connect(&session_, &session::AppSession::channelChanged, this, [this] { validate(); });
    connect(&session_, &session::AppSession::stateChanged, this, [this] { updateButtons(); });
    connect(&session_, &session::AppSession::controlChanged, this, [this] { updateButtons(); });
    connect(&session_, &session::AppSession::runsChanged, this, [this] { updateInverseNote(); });
    connect(&session_, &session::AppSession::experimentEnded, this, [this] { updateButtons(); });
    connect(&session_, &session::AppSession::experimentStarted, this, [this] { updateButtons(); });
    // The run plot repaints at most 10 times a second, never per batch.
    auto* frame = new QTimer(this);
    frame->setInterval(100);
    connect(frame, &QTimer::timeout, this, [this] {
        if (!runDirty_)
            return;
        runDirty_ = false;
        rescaleToData(runPlot_);
    });
    frame->start();
    result_->clear(tr("Start a run to see its result here; stored runs are on the Session page."));
    validate();
}

ExperimentPage::~ExperimentPage() = default;

void ExperimentPage::validate() {
    const int ch = session_.channel();
    channelLabel_->setText(tr("Channel <b>%1 (%2)</b> — choose another in the channel overview")
                               .arg(ch)
                               .arg(session::channelName(ch)));
    invalid_ = experiment::checkParameters(kind_, ch, form_->values(), session_.store());
    message_->setText(invalid_);
    message_->setVisible(!invalid_.isEmpty());
    form_->markInvalid(invalid_);
    updateInverseNote();
    updateButtons();
}

void ExperimentPage::loadAppliedDesign() {
    if (!session_.connected())
        return;
    const int ch = session_.channel();
    QPointer<ExperimentPage> self(this);
    session_.readServoDesign(ch, [self, ch](std::optional<session::ServoDesign> d, const QString&) {
        if (!self || !d)
            return;
        // The controller's power-on zeros are no design: the form keeps what it has.
        if (!(d->gains.kp > 0 || d->gains.ki > 0 || d->gains.kd > 0))
            return;
        self->showDesign(ch, *d);
    });
}

void ExperimentPage::showDesign(int channel, const session::ServoDesign& d) {
    if (channel != session_.channel() || !form_ || session_.runningExperiment(channel))
        return;
    experiment::ParameterValues v;
    v[QStringLiteral("kp")] = d.gains.kp;
    v[QStringLiteral("ki")] = d.gains.ki;
    v[QStringLiteral("kd")] = d.gains.kd;
    v[QStringLiteral("n")] = d.gains.n;
    v[QStringLiteral("b")] = d.gains.b;
    v[QStringLiteral("c")] = d.gains.c;
    const bool path = !d.reference.empty();
    v[QStringLiteral("setpoint-filter")] =
        path ? QString::fromStdString(control::referenceFilterText(d.reference.setpoint))
             : QString();
    v[QStringLiteral("feedforward-filter")] =
        path ? QString::fromStdString(control::referenceFilterText(d.reference.feedforward))
             : QString();
    v[QStringLiteral("impulses")] =
        path ? QString::fromStdString(control::shaperImpulsesText(d.reference.impulses))
             : QString();
    if (d.inverseOn)
        v[QStringLiteral("inverse")] = *d.inverseOn ? QStringLiteral("pi") : QStringLiteral("none");
    // The prediction simulates the model the channel controls with, as the tuning page's
    // run does; none chosen: the form's default (eq. (1)).
    const auto model = session_.activeModel(channel);
    v[QStringLiteral("model")] =
        model ? QString::fromStdString(ident::modelArgument(model->model)) : QString();
    form_->setValues(v);
    const bool inverse = d.inverseOn.value_or(false);
    QString note =
        path ? (inverse ? tr("The design channel %1 runs: its gains and reference path, "
                             "through the PI inverse")
                        : tr("The design channel %1 runs: its gains and reference path"))
                   .arg(channel)
             : (inverse ? tr("The design channel %1 runs: its gains, through the PI inverse")
                        : tr("The design channel %1 runs: its gains"))
                   .arg(channel);
    if (model)
        note += tr("; predicted with %1 (%2), the model it controls with")
                    .arg(model->label, model->source);
    designNote_->setText(note);
    validate();
}

void ExperimentPage::usePaperGains() {
    experiment::ParameterValues v;
    for (const experiment::ParameterSpec& p : spec_->parameters)
        if (p.key == QLatin1String("kp") || p.key == QLatin1String("ki") ||
            p.key == QLatin1String("kd") || p.key == QLatin1String("n") ||
            p.key == QLatin1String("b") || p.key == QLatin1String("c") ||
            p.key == QLatin1String("inverse"))
            v[p.key] = p.defaultValue;
    for (const char* key : {"setpoint-filter", "feedforward-filter", "impulses"})
        v[QLatin1String(key)] = QString();
    form_->setValues(v);
    designNote_->setText(tr("The paper's gains (section IV-C), without a reference path"));
    validate();
}

void ExperimentPage::updateInverseNote() {
    const experiment::ExperimentKind* k = experiment::findKind(kind_);
    if (!k || !k->inverseNote)
        return;
    note_->setText(k->inverseNote(form_->values(), session_.store(), session_.channel()));
}

void ExperimentPage::updateButtons() {
    const bool running = experiment_ && experiment_->status() == experiment::Status::Running;
    const bool channelBusy = session_.runningExperiment(session_.channel()) != nullptr;
    start_->setEnabled(invalid_.isEmpty() && session_.connected() && !running && !channelBusy);
    start_->setToolTip(!session_.connected() ? tr("Not connected")
                       : channelBusy         ? tr("This channel is running an experiment")
                       : !invalid_.isEmpty()
                           ? invalid_
                           : tr("Run on channel %1 (Ctrl+R)").arg(session_.channel()));
    cancel_->setEnabled(running);
    again_->setEnabled(!running && !lastValues_.isEmpty() && experiment_ &&
                       experiment_->status() != experiment::Status::Completed &&
                       session_.connected());
    form_->setFieldsEnabled(!running);
}

void ExperimentPage::start() {
    validate();
    if (!invalid_.isEmpty() || !start_->isEnabled())
        return;
    QString error;
    lastValues_ = form_->values();
    runPosition_.clear();
    runVolts_.clear();
    runPlot_->replot();
    result_->clear(tr("Running…"));
    auto* e = session_.startExperiment(kind_, session_.channel(), lastValues_, &error);
    if (!e) {
        status_->setText(tr("Not started: %1").arg(error));
        updateButtons();
        return;
    }
    experiment_ = e;
    tabs_->setCurrentIndex(0);
    progress_->setValue(0);
    status_->setText(tr("Running on channel %1 (run %2)…").arg(e->channel()).arg(e->runId()));
    connect(e, &experiment::Experiment::progress, this,
            [this](double f, double eta, const QString& message) {
                progress_->setValue(static_cast<int>(f * 1000));
                const QString etaS = etaText(eta);
                status_->setText(etaS.isEmpty() ? message : tr("%1 — ETA %2").arg(message, etaS));
            });
    connect(e, &experiment::Experiment::recorded, this, &ExperimentPage::onRecorded);
    connect(e, &experiment::Experiment::finished, this, &ExperimentPage::onEnded);
    connect(e, &experiment::Experiment::failed, this, &ExperimentPage::onEnded);
    updateButtons();
}

void ExperimentPage::onRecorded(int, const std::vector<device::Record>& batch) {
    for (const auto& r : batch) {
        runPosition_.append(r.t, r.positionNm, 0);
        runVolts_.append(r.t, r.volts, 0);
    }
    runDirty_ = true;
}

void ExperimentPage::onEnded() {
    experiment::Experiment* e = experiment_;
    if (!e)
        return;
    rescaleToData(runPlot_);
    tabs_->setCurrentIndex(1);
    std::vector<store::SampleRecord> samples;
    if (auto* store = session_.store(); store && e->runId() >= 0)
        samples = store->samples(e->runId());
    using experiment::Status;
    if (e->status() == Status::Completed) {
        progress_->setValue(1000);
        status_->setText(tr("Completed: run %1 on channel %2, stored in the session")
                             .arg(e->runId())
                             .arg(e->channel()));
        const auto stored =
            session_.store() && e->runId() >= 0 ? session_.store()->run(e->runId()) : std::nullopt;
        result_->show(stored ? session::RunFigures::ofStoredRun(*session_.store(), *stored)
                             : session::RunFigures::describe(kind_, e->result(), samples));
    } else {
        const bool cancelled = e->status() == Status::Cancelled;
        status_->setText(
            (cancelled ? tr("Cancelled: %1") : tr("<b>Failed:</b> %1"))
                .arg(e->failureReason().toHtmlEscaped()) +
            tr(" — the channel is left at 0 V in open loop; what was measured is kept in run %1 "
               "(%2 samples). \"Run again\" repeats it with the same parameters.")
                .arg(e->runId())
                .arg(samples.size()));
        result_->clear(cancelled
                           ? tr("Cancelled.")
                           : tr("The run failed: %1").arg(e->failureReason().toHtmlEscaped()));
    }
    updateButtons();
    Q_EMIT runEnded(e->runId());
}

}  // namespace piezo::ui
