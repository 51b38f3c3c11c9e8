#include "pages/tuning_page.h"

#include "control/loop_analysis.h"
#include "data/background.h"
#include "data/json_number.h"
#include "experiment/catalog.h"
#include "experiment/kinds.h"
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
#include <QHeaderView>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace piezo::ui {

namespace {

const QColor kRed(0xc6, 0x28, 0x28);

QString fixed(double v, int decimals, const QString& unit = {}) {
    if (!std::isfinite(v))
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("—");
    return unit.isEmpty() ? QString::number(v, 'f', decimals)
                          : QStringLiteral("%1 %2").arg(QString::number(v, 'f', decimals), unit);
}

QString general(double v, int digits, const QString& unit = {}) {
    if (!std::isfinite(v))
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("—");
    return unit.isEmpty() ? QString::number(v, 'g', digits)
                          : QStringLiteral("%1 %2").arg(QString::number(v, 'g', digits), unit);
}

QVector<QPointF> points(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double shift = 0.0) {
    QVector<QPointF> p;
    const Eigen::Index n = std::min(x.size(), y.size());
    // From the step on: what comes before it (a shifted measurement's pre-step second)
    // would stretch the time axis to the left.
    Eigen::Index first = 0;
    while (first < n && x(first) + shift < 0)
        ++first;
    // A plot of ~1000 px needs no more than a few thousand points; keep the extremes of
    // each bucket so kicks and peaks stay visible.
    const Eigen::Index bucket = std::max<Eigen::Index>(1, n / 2000);
    p.reserve(static_cast<int>(2 * n / bucket + 2));
    for (Eigen::Index k = first; k < n; k += bucket) {
        const Eigen::Index end = std::min(n, k + bucket);
        Eigen::Index lo = k, hi = k;
        for (Eigen::Index j = k; j < end; ++j) {
            if (y(j) < y(lo))
                lo = j;
            if (y(j) > y(hi))
                hi = j;
        }
        const Eigen::Index a = std::min(lo, hi), b = std::max(lo, hi);
        p.append({x(a) + shift, y(a)});
        if (b != a)
            p.append({x(b) + shift, y(b)});
    }
    return p;
}

// "NUM/DEN[:DELAY]" with every digit a double needs, what parseTransferFunction and
// ident::modelFromArgument read back.
QString modelText(const ident::TransferFunction& g) {
    auto list = [](const std::vector<double>& c) {
        QStringList s;
        for (double v : c)
            s << QString::fromStdString(ident::formatNumber(v, 12));
        return s.join(QLatin1Char(','));
    };
    QString t = list(g.num) + QLatin1Char('/') + list(g.den);
    if (g.delay > 0)
        t += QLatin1Char(':') + QString::fromStdString(ident::formatNumber(g.delay, 12));
    return t;
}

enum MetricRow {
    Rise,
    Overshoot,
    Undershoot,
    Settling,
    Iae,
    PeakU,
    Gm,
    Pm,
    Ms,
    Stable,
    MetricCount
};

}  // namespace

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
    connect(&session_, &session::AppSession::pidApplied, this,
            [this](int ch, const session::ServoDesign& d, qint64) {
                if (ch != session_.channel())
                    return;
                applied_ = d.gains;
                appliedReference_ = d.reference;
                reloadTrials();
                schedulePrediction();
            });
    onChannelChanged();
}

TuningPage::~TuningPage() = default;

void TuningPage::buildUi() {
    auto* left = new QWidget;
    auto* ll = new QVBoxLayout(left);
    ll->setContentsMargins(0, 0, 0, 0);

    // The model and the loop's conditions.
    auto* modelBox = new QGroupBox(tr("Model (DAC codes → sensor counts)"));
    auto* mf = new QFormLayout(modelBox);
    mf->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    modelLabel_ = new QLabel;
    modelLabel_->setObjectName(QStringLiteral("tuningModelLabel"));
    modelLabel_->setWordWrap(true);
    modelLabel_->setTextFormat(Qt::RichText);
    modelLabel_->setMinimumWidth(10);
    mf->addRow(modelLabel_);
    modelEdit_ = new QLineEdit;
    modelEdit_->setObjectName(QStringLiteral("tuningModelEdit"));
    modelEdit_->setToolTip(
        tr("NUM/DEN[:DELAY], coefficients highest power of s first, e.g. "
           "-0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter uses it)"));
    modelEdit_->setAccessibleName(tr("Model as NUM/DEN"));
    mf->addRow(tr("G(&s)"), modelEdit_);
    auto* modelButtons = new QHBoxLayout;
    auto* activeButton = new QPushButton(tr("Active model"));
    activeButton->setToolTip(tr("The channel's model chosen on the identification page"));
    auto* paperButton = new QPushButton(tr("Eq. (1)"));
    paperButton->setToolTip(tr("The paper's identified model, eq. (1)"));
    modelButtons->addWidget(activeButton);
    modelButtons->addWidget(paperButton);
    mf->addRow(modelButtons);
    ts_ = new QDoubleSpinBox;
    ts_->setDecimals(4);
    ts_->setRange(0.0001, 1);
    ts_->setValue(0.01);
    ts_->setSuffix(tr(" s"));
    ts_->setToolTip(
        tr("The sample time the prediction's discrete PID runs at (the paper's "
           "10 ms; the virtual PC/104's servo runs at 1 ms, which changes the "
           "figures of eq. (1)'s slow loop by less than 1%)"));
    mf->addRow(tr("Sample &time"), ts_);
    restVolts_ = new QDoubleSpinBox;
    restVolts_->setObjectName(QStringLiteral("restOutput"));
    restVolts_->setRange(0, protocol::kVoltMax);
    restVolts_->setDecimals(1);
    restVolts_->setValue(30);
    restVolts_->setSuffix(tr(" V"));
    restVolts_->setToolTip(
        tr("The output before the step: with 0-150 V it sets how far the PID "
           "can push up and down (the device's output limits)"));
    mf->addRow(tr("Rest &output"), restVolts_);
    throughInverse_ = new QCheckBox(tr("Run through the PI inverse"));
    throughInverse_->setObjectName(QStringLiteral("runThroughInverse"));
    throughInverse_->setToolTip(
        tr("Apply and the closed-loop step with the controller's hysteresis inverse on (the PI "
           "model of the session's last up-down sweep; Apply switches it on or off with the "
           "design); the model should then come from a step test through it"));
    mf->addRow(throughInverse_);
    stepNm_ = new QDoubleSpinBox;
    stepNm_->setRange(-1e5, 1e5);
    stepNm_->setDecimals(0);
    stepNm_->setValue(experiment::ClosedLoopParams{}.stepNm);
    stepNm_->setSuffix(tr(" nm"));
    stepNm_->setToolTip(tr("The setpoint step predicted and run by \"Run closed-loop step\""));
    mf->addRow(tr("Ste&p"), stepNm_);
    ll->addWidget(modelBox);

    // Gains: spin box + logarithmic slider each.
    auto* gainBox = new QGroupBox(tr("Gains (codes per count, s)"));
    auto* gg = new QGridLayout(gainBox);
    const char* names[GainCount] = {QT_TR_NOOP("K&p"), QT_TR_NOOP("K&i"), QT_TR_NOOP("K&d"),
                                    QT_TR_NOOP("&N")};
    const char* tips[GainCount] = {
        QT_TR_NOOP("Proportional gain, codes per count"),
        QT_TR_NOOP("Integral gain, codes per count and second"),
        QT_TR_NOOP("Derivative gain, codes s per count"),
        QT_TR_NOOP("Derivative filter corner, rad/s: D(s) = Kd s / (1 + s/N)")};
    for (int i = 0; i < GainCount; ++i) {
        auto* label = new QLabel(tr(names[i]));
        auto* spin = new QDoubleSpinBox;
        spin->setObjectName(QStringLiteral("gain_%1").arg(i));
        spin->setDecimals(6);
        spin->setRange(i == N ? 1e-4 : 0.0, 1e6);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tr(tips[i]));
        spin->setAccessibleName(tr(tips[i]));
        label->setBuddy(spin);
        auto* slider = new LogSlider;
        slider->setObjectName(QStringLiteral("slider_%1").arg(i));
        slider->setAccessibleName(tr("%1, logarithmic").arg(tr(tips[i])));
        slider->setFloor(i == Ki ? 1e-5 : 1e-3);
        spins_[i] = spin;
        sliders_[i] = slider;
        gg->addWidget(label, i, 0);
        gg->addWidget(spin, i, 1);
        gg->addWidget(slider, i, 2);
        connect(slider, &LogSlider::valueMoved, this, [this, spin](double v) {
            const bool blocked = spin->blockSignals(true);
            spin->setValue(v);
            spin->blockSignals(blocked);
            schedulePrediction();
        });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, slider](double v) {
            slider->setCenter(v);
            schedulePrediction();
        });
    }
    gg->setColumnStretch(2, 1);
    // Advanced: setpoint weights and anti-windup.
    auto* advancedToggle = new QToolButton;
    advancedToggle->setText(tr("Advanced"));
    advancedToggle->setCheckable(true);
    advancedToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    advancedToggle->setArrowType(Qt::RightArrow);
    advancedToggle->setAutoRaise(true);
    gg->addWidget(advancedToggle, GainCount, 0, 1, 3);
    auto* advanced = new QWidget;
    auto* af = new QFormLayout(advanced);
    af->setContentsMargins(12, 0, 0, 0);
    b_ = new QDoubleSpinBox;
    c_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* w : {b_, c_}) {
        w->setRange(0, 1);
        w->setDecimals(2);
        w->setSingleStep(0.1);
        w->setKeyboardTracking(false);
        connect(w, &QDoubleSpinBox::valueChanged, this, &TuningPage::schedulePrediction);
    }
    b_->setToolTip(tr("Setpoint weight of P: kp (b r - y); 1 = the error"));
    c_->setToolTip(
        tr("Setpoint weight of D: 1 = the error (the paper's C(s)), 0 = the "
           "derivative of the measurement only (no kick on a setpoint step)"));
    af->addRow(tr("&b (P weight)"), b_);
    af->addRow(tr("&c (D weight)"), c_);
    antiWindup_ = new QComboBox;
    antiWindup_->addItem(tr("back-calculation (the device's)"),
                         int(control::AntiWindup::BackCalculation));
    antiWindup_->addItem(tr("clamping (prediction only)"), int(control::AntiWindup::Clamping));
    antiWindup_->addItem(tr("none (prediction only)"), int(control::AntiWindup::None));
    antiWindup_->setToolTip(
        tr("The device's servo integrates with back-calculation; the other "
           "choices show what it buys"));
    connect(antiWindup_, &QComboBox::currentIndexChanged, this, &TuningPage::schedulePrediction);
    af->addRow(tr("Anti-&windup"), antiWindup_);
    advanced->setVisible(false);
    gg->addWidget(advanced, GainCount + 1, 0, 1, 3);
    connect(advancedToggle, &QToolButton::toggled, this, [advanced, advancedToggle](bool on) {
        advanced->setVisible(on);
        advancedToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
    ll->addWidget(gainBox);

    // Presets: the paper's gains and core/control's methods with their constraints.
    auto* presetBox = new QGroupBox(tr("Automatic tuning"));
    auto* pf = new QFormLayout(presetBox);
    method_ = new QComboBox;
    method_->setObjectName(QStringLiteral("tuningMethod"));
    method_->addItem(tr("The paper's gains"), QStringLiteral("paper"));
    method_->addItem(tr("Phase margin (pm)"), QStringLiteral("pm"));
    method_->addItem(tr("Least ITAE (itae)"), QStringLiteral("itae"));
    method_->addItem(tr("SIMC PI (simc)"), QStringLiteral("simc"));
    method_->addItem(tr("Two degrees of freedom (2dof)"), QStringLiteral("2dof"));
    method_->setCurrentIndex(2);
    pf->addRow(tr("&Method"), method_);
    auto spin = [](double lo, double hi, double v, const QString& suffix, const QString& tip) {
        auto* s = new QDoubleSpinBox;
        s->setRange(lo, hi);
        s->setDecimals(2);
        s->setValue(v);
        s->setSuffix(suffix);
        s->setToolTip(tip);
        s->setMinimumWidth(10);
        return s;
    };
    const control::TuningOptions defaults;
    pm_ = spin(10, 89, defaults.phaseMarginDeg, tr(" °"), tr("pm: the phase margin to meet"));
    maxOvershoot_ = spin(0, 100, defaults.maxOvershootPercent, tr(" %"),
                         tr("itae, 2dof: the largest overshoot allowed"));
    maxMs_ = spin(1.0, 10, 1.0, QString(),
                  tr("pm, itae, 2dof: the largest sensitivity peak allowed (1.0 = the method's "
                     "own default: 1.8 for pm, 1.6 for itae and 2dof)"));
    maxMs_->setSpecialValueText(tr("auto"));
    maxUndershoot_ = spin(0, 100, defaults.maxUndershootPercent, tr(" %"),
                          tr("itae, 2dof: the largest inverse response (the RHP zero's dip) "
                             "allowed"));
    auto* constraints = new QGridLayout;
    constraints->addWidget(new QLabel(tr("PM ≥")), 0, 0);
    constraints->addWidget(pm_, 0, 1);
    constraints->addWidget(new QLabel(tr("OS ≤")), 0, 2);
    constraints->addWidget(maxOvershoot_, 0, 3);
    constraints->addWidget(new QLabel(tr("Ms ≤")), 1, 0);
    constraints->addWidget(maxMs_, 1, 1);
    constraints->addWidget(new QLabel(tr("US ≤")), 1, 2);
    constraints->addWidget(maxUndershoot_, 1, 3);
    pf->addRow(constraints);
    tune_ = new QPushButton(tr("&Tune"));
    tune_->setObjectName(QStringLiteral("tuneButton"));
    tune_->setToolTip(tr("Fill the gains with the method's design for the model (Ctrl+T)"));
    tune_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    pf->addRow(tune_);
    ll->addWidget(presetBox);

    // The reference path of a 2dof design: what Apply and the closed-loop step send with
    // the gains, read-only (Tune fills it).
    auto* refBox = new QGroupBox(tr("Reference path (2dof)"));
    auto* refLayout = new QVBoxLayout(refBox);
    refSummary_ = new QLabel;
    refSummary_->setObjectName(QStringLiteral("referenceSummary"));
    refSummary_->setWordWrap(true);
    refSummary_->setMinimumWidth(10);
    refLayout->addWidget(refSummary_);
    refFields_ = new QWidget;
    auto* rf = new QFormLayout(refFields_);
    rf->setContentsMargins(0, 0, 0, 0);
    rf->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto readOnly = [](const char* name, const QString& tip) {
        auto* e = new QLineEdit;
        e->setObjectName(QString::fromLatin1(name));
        e->setReadOnly(true);
        e->setToolTip(tip);
        e->setAccessibleName(tip);
        e->setMinimumWidth(10);
        return e;
    };
    refSetpoint_ = readOnly("referenceSetpoint",
                            tr("Setpoint filter Fr(s) = G(s)/K: the PID's setpoint follows the "
                               "model's own response"));
    refFeedforward_ =
        readOnly("referenceFeedforward",
                 tr("Feedforward Fu(s) = 1/K, DAC codes per count, added to the PID's output"));
    refImpulses_ = readOnly("referenceImpulses",
                            tr("Impulse shaper T:A,... (s, amplitude): the setpoint enters in "
                               "these parts"));
    rf->addRow(tr("Fr(s)"), refSetpoint_);
    rf->addRow(tr("Fu(s)"), refFeedforward_);
    rf->addRow(tr("Shaper"), refImpulses_);
    refLayout->addWidget(refFields_);
    removeRef_ = new QPushButton(tr("Remove path"));
    removeRef_->setObjectName(QStringLiteral("removeReference"));
    removeRef_->setToolTip(tr("Predict, apply and run the PID alone"));
    refLayout->addWidget(removeRef_);
    ll->addWidget(refBox);
    connect(removeRef_, &QPushButton::clicked, this,
            [this] { setReferencePath(control::ReferenceFilter{}); });
    showReferencePath();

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

    connect(modelEdit_, &QLineEdit::returnPressed, this, [this] {
        std::string why;
        const auto g = ident::parseTransferFunction(modelEdit_->text().toStdString(), &why);
        if (!g)
            return setMessage(tr("model: %1").arg(QString::fromStdString(why)), true);
        if (g->zeros() >= g->poles())
            return setMessage(tr("model: it must have fewer zeros than poles"), true);
        setModel(*g, tr("typed"));
    });
    connect(activeButton, &QPushButton::clicked, this, [this] {
        if (!useActiveModel())
            setMessage(tr("channel %1 has no active model yet: identify one and press "
                          "\"Use for control\"")
                           .arg(session_.channel()),
                       true);
    });
    connect(paperButton, &QPushButton::clicked, this,
            [this] { setModel(control::paperModel(), tr("the paper's eq. (1)")); });
    for (QDoubleSpinBox* s : {ts_, restVolts_, stepNm_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &TuningPage::schedulePrediction);
    connect(baseline_, &QComboBox::currentIndexChanged, this, &TuningPage::schedulePrediction);
    connect(tune_, &QPushButton::clicked, this, &TuningPage::tune);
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
    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("tuningTabs"));
    auto* stepTab = new QWidget;
    auto* sl = new QVBoxLayout(stepTab);
    sl->setContentsMargins(0, 0, 0, 0);
    sl->setSpacing(0);
    yPlot_ = new QwtPlot;
    setupPlot(yPlot_, QString(), tr("y [counts]"), tr("s"), tr("counts"));
    yPlot_->setAccessibleName(tr("Predicted closed-loop step response"));
    yPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    uPlot_ = new QwtPlot;
    setupPlot(uPlot_, tr("time from the step [s]"), tr("u [codes]"), tr("s"), tr("codes"));
    uPlot_->setAccessibleName(tr("Predicted controller output"));
    yPlot_->setMinimumHeight(100);
    uPlot_->setMinimumHeight(100);
    sl->addWidget(yPlot_, 3);
    sl->addWidget(uPlot_, 2);
    yReference_ = addCurve(yPlot_, tr("setpoint"), colors::reference, 1.0);
    yReference_->setPen(colors::reference, 1.0, Qt::DashLine);
    yBaseline_ = addCurve(yPlot_, tr("baseline"), colors::band, 1.5);
    yCurrent_ = addCurve(yPlot_, tr("predicted"), colors::predicted, 2.0);
    yMeasured_ = addCurve(yPlot_, tr("measured"), colors::measured, 1.5);
    uBaseline_ = addCurve(uPlot_, tr("baseline"), colors::band, 1.5);
    uCurrent_ = addCurve(uPlot_, tr("predicted"), colors::predicted, 2.0);
    uMeasured_ = addCurve(uPlot_, tr("measured"), colors::measured, 1.5);
    yCurrent_->setZ(30);
    yMeasured_->setZ(31);
    // What the model's RHP zero allows at the prediction's undershoot (performance_limits.h).
    boundMarker_ = new QwtPlotMarker;
    boundMarker_->setLineStyle(QwtPlotMarker::VLine);
    boundMarker_->setLinePen(colors::descending, 1.5, Qt::DashLine);
    boundMarker_->setZ(40);
    boundMarker_->setVisible(false);
    boundMarker_->attach(yPlot_);
    // Where the predicted input sits at a limit of the DAC's range (0..65535 codes).
    saturationZone_ = new QwtPlotZoneItem;
    saturationZone_->setOrientation(Qt::Vertical);
    QColor zone = colors::descending;
    zone.setAlpha(40);
    saturationZone_->setBrush(zone);
    saturationZone_->setZ(5);
    saturationZone_->setVisible(false);
    saturationZone_->attach(uPlot_);
    saturationMarker_ = new QwtPlotMarker;
    saturationMarker_->setLineStyle(QwtPlotMarker::VLine);
    saturationMarker_->setLinePen(colors::descending, 1.0, Qt::DotLine);
    saturationMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    saturationMarker_->setZ(40);
    saturationMarker_->setVisible(false);
    saturationMarker_->attach(uPlot_);
    yPlot_->canvas()->installEventFilter(this);
    tabs_->addTab(stepTab, tr("Closed-loop step"));

    auto* bodeTab = new QWidget;
    auto* bl = new QVBoxLayout(bodeTab);
    bl->setContentsMargins(0, 0, 0, 0);
    bl->setSpacing(0);
    magPlot_ = new QwtPlot;
    setupPlot(magPlot_, QString(), tr("|L| [dB]"), tr("rad/s"), tr("dB"));
    magPlot_->setAccessibleName(tr("Loop gain"));
    phasePlot_ = new QwtPlot;
    setupPlot(phasePlot_, tr("frequency [rad/s]"), tr("arg L [°]"), tr("rad/s"), tr("°"));
    phasePlot_->setAccessibleName(tr("Loop phase"));
    for (QwtPlot* p : {magPlot_, phasePlot_}) {
        p->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
        p->setMinimumHeight(70);
        bl->addWidget(p);
    }
    mag_ = addCurve(magPlot_, tr("|L|"), colors::measured, 1.5);
    phase_ = addCurve(phasePlot_, tr("arg L"), colors::measured, 1.5);
    auto zeroLine = [](QwtPlot* p, double y) {
        auto* m = new QwtPlotMarker;
        m->setLineStyle(QwtPlotMarker::HLine);
        m->setYValue(y);
        m->setLinePen(QColor(0x88, 0x88, 0x88), 0, Qt::DashLine);
        m->attach(p);
    };
    zeroLine(magPlot_, 0);
    zeroLine(phasePlot_, -180);
    gmMarker_ = new QwtPlotMarker;
    gmMarker_->setLineStyle(QwtPlotMarker::VLine);
    gmMarker_->setLinePen(colors::descending, 1.0, Qt::DotLine);
    gmMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    gmMarker_->attach(magPlot_);
    pmMarker_ = new QwtPlotMarker;
    pmMarker_->setLineStyle(QwtPlotMarker::VLine);
    pmMarker_->setLinePen(colors::predicted, 1.0, Qt::DotLine);
    pmMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    pmMarker_->attach(phasePlot_);
    tabs_->addTab(bodeTab, tr("Loop Bode (GM, PM)"));

    sPlot_ = new QwtPlot;
    setupPlot(sPlot_, tr("frequency [rad/s]"), tr("|S| [dB]"), tr("rad/s"), tr("dB"));
    sPlot_->setAccessibleName(tr("Sensitivity"));
    sPlot_->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
    sPlot_->setMinimumHeight(100);
    sens_ = addCurve(sPlot_, tr("|S|"), colors::voltage, 1.5);
    msMarker_ = new QwtPlotMarker;
    msMarker_->setSymbol(
        new QwtSymbol(QwtSymbol::Diamond, QBrush(colors::voltage), QPen(Qt::black), QSize(9, 9)));
    msMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    msMarker_->attach(sPlot_);
    tabs_->addTab(sPlot_, tr("Sensitivity |S| (Ms)"));

    // Metrics and trials.
    metrics_ = new QTableWidget(MetricCount, 3);
    metrics_->setObjectName(QStringLiteral("metricsTable"));
    metrics_->setAccessibleName(tr("Predicted and measured figures"));
    metrics_->setHorizontalHeaderLabels({tr("Predicted"), tr("Baseline"), tr("Measured")});
    metrics_->setVerticalHeaderLabels(
        {tr("Rise 10-90%"), tr("Overshoot"), tr("Undershoot"), tr("Settling 2%"), tr("IAE"),
         tr("Peak u"), tr("Gain margin"), tr("Phase margin"), tr("Ms"), tr("Stable")});
    metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    metrics_->verticalHeader()->setDefaultSectionSize(metrics_->fontMetrics().height() + 2);
    metrics_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    metrics_->setMinimumHeight(80);
    metrics_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    for (int r = 0; r < MetricCount; ++r)
        for (int c = 0; c < 3; ++c) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            metrics_->setItem(r, c, item);
        }
    trialsModel_ = new QStandardItemModel(0, 7, this);
    trialsModel_->setHorizontalHeaderLabels({tr("Trial"), tr("Kind"), tr("Kp"), tr("Ki"), tr("Kd"),
                                             tr("Settling pred."), tr("Settling meas.")});
    trials_ = new QTableView;
    trials_->setObjectName(QStringLiteral("trialsTable"));
    trials_->setAccessibleName(tr("PID trials of the channel"));
    trials_->setModel(trialsModel_);
    trials_->setSelectionBehavior(QAbstractItemView::SelectRows);
    trials_->setSelectionMode(QAbstractItemView::SingleSelection);
    trials_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    trials_->verticalHeader()->hide();
    trials_->verticalHeader()->setDefaultSectionSize(trials_->fontMetrics().height() + 2);
    trials_->setMinimumHeight(60);
    trials_->horizontalHeader()->setStretchLastSection(true);
    auto* trialsPane = new QWidget;
    auto* tl = new QVBoxLayout(trialsPane);
    tl->setContentsMargins(0, 0, 0, 0);
    tl->addWidget(trials_, 1);
    auto* back = new QPushButton(tr("&Back to this trial"));
    back->setToolTip(tr("Put the selected trial's gains in the fields"));
    tl->addWidget(back);
    connect(back, &QPushButton::clicked, this, [this] {
        const auto rows = trials_->selectionModel()->selectedRows();
        if (rows.isEmpty())
            return;
        const QStandardItem* item = trialsModel_->item(rows.front().row(), 0);
        setGains(item->data(Qt::UserRole + 1).value<control::PidGains>());
        setReferencePath(item->data(Qt::UserRole + 2).value<control::ReferenceFilter>());
    });
    auto* bottom = new QSplitter(Qt::Horizontal);
    bottom->addWidget(metrics_);
    bottom->addWidget(trialsPane);
    bottom->setStretchFactor(0, 3);
    bottom->setStretchFactor(1, 2);
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(tabs_);
    right->addWidget(bottom);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    right->setSizes({360, 170});
    right->setChildrenCollapsible(false);
    return right;
}

// --- model and gains

control::PidGains TuningPage::gains() const {
    control::PidGains g;
    g.kp = spins_[Kp]->value();
    g.ki = spins_[Ki]->value();
    g.kd = spins_[Kd]->value();
    g.n = spins_[N]->value();
    g.b = b_->value();
    g.c = c_->value();
    return g;
}

void TuningPage::setGains(const control::PidGains& g) {
    const double v[GainCount] = {g.kp, g.ki, g.kd, g.n};
    for (int i = 0; i < GainCount; ++i) {
        const bool blocked = spins_[i]->blockSignals(true);
        spins_[i]->setValue(v[i]);
        spins_[i]->blockSignals(blocked);
        sliders_[i]->setCenter(v[i]);
    }
    for (auto [spin, value] : {std::pair{b_, g.b}, std::pair{c_, g.c}}) {
        const bool blocked = spin->blockSignals(true);
        spin->setValue(value);
        spin->blockSignals(blocked);
    }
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
    modelEdit_->setText(modelText(g));
    modelLabel_->setText(tr("<b>%1</b>: %2<br>DC gain %3 counts/code")
                             .arg(label.toHtmlEscaped(), QString::fromStdString(g.toHtml(4)))
                             .arg(g.dcGain(), 0, 'g', 4));
    yMeasured_->setSamples(QVector<QPointF>{});
    uMeasured_->setSamples(QVector<QPointF>{});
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
    applied_.reset();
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
        self->applied_ = d->gains;
        self->appliedReference_ = d->reference;
        self->restVolts_->setValue(self->session_.status(ch).volts);
        self->schedulePrediction();
    });
}

void TuningPage::setReferencePath(const control::ReferenceFilter& f) {
    reference_ = f;
    showReferencePath();
    schedulePrediction();
}

void TuningPage::showReferencePath() {
    const bool on = !reference_.empty();
    refFields_->setVisible(on);
    removeRef_->setEnabled(on);
    if (!on) {
        refSummary_->setText(
            tr("None: the PID alone follows the setpoint (the 2dof method "
               "designs one)."));
        for (QLineEdit* e : {refSetpoint_, refFeedforward_, refImpulses_})
            e->clear();
        return;
    }
    refSummary_->setText(tr("%n impulse(s) over %1 s, then Fr and Fu; the PID corrects what the "
                            "model misses.",
                            nullptr, static_cast<int>(reference_.impulses.size()))
                             .arg(control::lastImpulseTime(reference_), 0, 'f', 1));
    refSetpoint_->setText(
        QString::fromStdString(control::referenceFilterText(reference_.setpoint)));
    refFeedforward_->setText(
        QString::fromStdString(control::referenceFilterText(reference_.feedforward)));
    refImpulses_->setText(QString::fromStdString(control::shaperImpulsesText(reference_.impulses)));
    for (QLineEdit* e : {refSetpoint_, refFeedforward_, refImpulses_})
        e->setCursorPosition(0);
}

// --- prediction

double TuningPage::stepCounts() const {
    return stepNm_->value() / experiment::ClosedLoopParams{}.nominalNmPerCount;
}

control::PredictionOptions TuningPage::predictionOptions(const control::PidGains&) const {
    control::PredictionOptions o;
    o.ts = ts_->value();
    o.amplitude = stepCounts();
    const double u0 = protocol::voltsToCode(restVolts_->value());
    o.limits = {-u0, double(protocol::kDacMax) - u0, 0.0};
    o.antiWindup = static_cast<control::AntiWindup>(antiWindup_->currentData().toInt());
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
    if (!predictionValid_) {
        for (QwtPlotCurve* c :
             {yCurrent_, yBaseline_, yReference_, uCurrent_, uBaseline_, mag_, phase_, sens_})
            c->setSamples(QVector<QPointF>{});
    } else {
        const auto& p = current_.step;
        const auto& b = baselinePrediction_.step;
        yCurrent_->setSamples(points(p.t, p.y));
        yReference_->setSamples(points(p.t, p.r));
        yBaseline_->setSamples(points(b.t, b.y));
        uCurrent_->setSamples(points(p.t, p.u));
        uBaseline_->setSamples(points(b.t, b.u));
        yBaseline_->setTitle(baseline_->currentData().toInt() == int(Baseline::Applied) && applied_
                                 ? tr("baseline (applied)")
                                 : tr("baseline (paper)"));
        QVector<QPointF> mag, phase, sens;
        for (const auto& q : current_.bode) {
            mag.append({q.omega, q.magnitudeDb});
            phase.append({q.omega, q.phaseDeg});
            sens.append({q.omega, q.sensitivityDb});
        }
        mag_->setSamples(mag);
        phase_->setSamples(phase);
        sens_->setSamples(sens);
        const auto& m = current_.margins;
        gmMarker_->setVisible(std::isfinite(m.phaseCrossoverRadS));
        gmMarker_->setXValue(m.phaseCrossoverRadS);
        gmMarker_->setLabel(QwtText(tr("GM %1 dB").arg(m.gainMarginDb, 0, 'f', 1)));
        pmMarker_->setVisible(std::isfinite(m.crossoverRadS));
        pmMarker_->setXValue(m.crossoverRadS);
        pmMarker_->setLabel(QwtText(tr("PM %1°").arg(m.phaseMarginDeg, 0, 'f', 1)));
        msMarker_->setVisible(std::isfinite(m.msRadS));
        msMarker_->setValue(m.msRadS, 20 * std::log10(m.ms));
        msMarker_->setLabel(QwtText(tr("Ms %1").arg(m.ms, 0, 'f', 2)));
    }
    drawBound();
    drawSaturation();
    for (QwtPlot* p : {yPlot_, uPlot_, magPlot_, phasePlot_, sPlot_})
        rescaleToData(p);
}

// The bound of performance_limits.h for the model's smallest RHP zero at the prediction's
// undershoot: a dashed line with its sentence, on the side of the line with more room.
void TuningPage::drawBound() {
    const control::SettlingLimit limit =
        predictionValid_ ? control::settlingLimit(model_, current_.metrics.undershootPercent)
                         : control::SettlingLimit{};
    const bool show =
        limit.zeroRadS > 0 && std::isfinite(limit.settlingTime) && limit.settlingTime > 0;
    boundMarker_->setVisible(show);
    if (show) {
        boundMarker_->setXValue(limit.settlingTime);
        QwtText label(tr("no controller settles before this at this undershoot") +
                      QLatin1Char('\n') +
                      tr("%1 s at %2 % undershoot (RHP zero %3 rad/s)")
                          .arg(limit.settlingTime, 0, 'f', 1)
                          .arg(limit.undershootPercent, 0, 'f', 1)
                          .arg(limit.zeroRadS, 0, 'g', 3));
        label.setColor(colors::descending);
        QColor back = yPlot_->canvasBackground().color();
        back.setAlpha(215);
        label.setBackgroundBrush(back);
        label.setRenderFlags(Qt::AlignLeft);
        boundMarker_->setLabel(label);
        // The time axis spans the prediction (0 .. its duration, rounded out to ticks): the
        // label goes right of the line where it fits, else left of it.
        const double width = yPlot_->canvas()->width();
        const double at = width * limit.settlingTime / std::max(current_.duration, 1e-9);
        const double needed = label.textSize(yPlot_->canvas()->font()).width() + 8;
        const bool left = at + needed > width && at - needed >= 0;
        boundMarker_->setLabelAlignment((left ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignBottom);
    }
}

// The prediction's saturation (StepMetrics: first and last saturated sample, time at each
// limit) as a band on the u plot and a labelled line at its start.
void TuningPage::drawSaturation() {
    const control::StepMetrics& m = current_.metrics;
    const bool show = predictionValid_ && m.saturates() && std::isfinite(m.saturationStart);
    saturationZone_->setVisible(show);
    saturationMarker_->setVisible(show);
    if (!show)
        return;
    const double end = std::max(m.saturationEnd, m.saturationStart + options_.ts);
    saturationZone_->setInterval(m.saturationStart, end);
    saturationMarker_->setXValue(m.saturationStart);
    QwtText label(saturationSummary(m));
    label.setColor(colors::descending);
    QColor back = uPlot_->canvasBackground().color();
    back.setAlpha(215);
    label.setBackgroundBrush(back);
    saturationMarker_->setLabel(label);
}

QString TuningPage::saturationSummary(const control::StepMetrics& m) const {
    const bool upper = m.timeAtUpperLimit > 0, lower = m.timeAtLowerLimit > 0;
    const QString where = upper && lower ? tr("at 0 and at 65535 codes")
                          : upper        ? tr("at 65535 codes")
                          : lower        ? tr("at 0 codes")
                                         : tr("in the slew limit");
    return tr("saturates %1 from %2 s to %3 s (%4 s in all)")
        .arg(where)
        .arg(m.saturationStart, 0, 'g', 4)
        .arg(m.saturationEnd, 0, 'g', 4)
        .arg(m.timeInSaturation, 0, 'g', 3);
}

void TuningPage::updateMetrics() {
    auto column = [this](int col, const control::StepMetrics* s, const control::LoopMargins* m) {
        auto set = [this, col](int row, const QString& text) {
            metrics_->item(row, col)->setText(text);
        };
        if (!s) {
            for (int r = 0; r < MetricCount; ++r)
                set(r, QString());
            return;
        }
        set(Rise, fixed(s->riseTime, 1, tr("s")));
        set(Overshoot, fixed(s->overshootPercent, 2, tr("%")));
        set(Undershoot, fixed(s->undershootPercent, 2, tr("%")));
        set(Settling, fixed(s->settlingTime, 1, tr("s")));
        set(Iae, general(s->iae, 3));
        // A predicted or measured input at a limit of the range says so, not a plain 65535.
        set(PeakU, s->timeInSaturation > 0
                       ? tr("saturates, %1 s").arg(s->timeInSaturation, 0, 'g', 3)
                       : general(s->peakU, 5));
        metrics_->item(PeakU, col)
            ->setToolTip(s->timeInSaturation > 0 && std::isfinite(s->saturationStart)
                             ? saturationSummary(*s)
                             : QString());
        set(Gm, m ? fixed(m->gainMarginDb, 1, tr("dB")) : QString());
        set(Pm, m ? fixed(m->phaseMarginDeg, 1, tr("°")) : QString());
        set(Ms, m ? fixed(m->ms, 2) : QString());
        set(Stable, m ? (m->stable ? tr("yes") : tr("NO")) : QString());
    };
    if (predictionValid_) {
        column(0, &current_.metrics, &current_.margins);
        column(1, &baselinePrediction_.metrics, &baselinePrediction_.margins);
    } else {
        column(0, nullptr, nullptr);
        column(1, nullptr, nullptr);
    }
    // Measured: the figures of the last closed-loop step run from this page.
    if (lastMeasured_.isEmpty()) {
        column(2, nullptr, nullptr);
    } else {
        // Positions are not shown: any scale reads the times and percentages alike.
        const control::StepMetrics s = experiment::stepMetricsFromJson(lastMeasured_, 1.0);
        column(2, &s, nullptr);
        metrics_->horizontalHeaderItem(2)->setText(lastTrial_ >= 0 ? tr("Trial %1").arg(lastTrial_)
                                                                   : tr("Measured"));
    }
    const bool bad = predictionValid_ && !current_.margins.stable;
    for (int r = 0; r < MetricCount; ++r)
        metrics_->item(r, 0)->setBackground(bad ? QBrush(QColor(0xfd, 0xe0, 0xe0)) : QBrush());
}

void TuningPage::updateApplyState() {
    const bool ok = predictionValid_ && current_.margins.stable;
    const bool running = session_.runningExperiment(session_.channel()) != nullptr;
    apply_->setEnabled(ok && session_.connected() && !running);
    run_->setEnabled(ok && session_.connected() && !running && !closedLoop_);
    tune_->setEnabled(!tuning_);
    const control::PidGains g = gains();
    // Edited: what the device would not read back as the applied design.
    const bool gainsEdited = !applied_ || !control::samePidGains(*applied_, g);
    const bool pathEdited =
        applied_ && !control::sameReferenceFilter(appliedReference_, reference_);
    const bool edited = gainsEdited || pathEdited;
    revert_->setEnabled(applied_.has_value() && edited);
    for (QDoubleSpinBox* s : {spins_[Kp], spins_[Ki], spins_[Kd], spins_[N], b_, c_})
        s->setStyleSheet(
            gainsEdited ? QStringLiteral("QDoubleSpinBox { background: #fff4d6; color: #222; }")
                        : QString());
    for (QLineEdit* e : {refSetpoint_, refFeedforward_, refImpulses_})
        e->setStyleSheet(pathEdited
                             ? QStringLiteral("QLineEdit { background: #fff4d6; color: #222; }")
                             : QString());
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
    if (event->type() == QEvent::Paint && watched == yPlot_->canvas() && editPending_ &&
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
    if (!control::parseTuningMethod(method_->currentData().toString().toStdString(), &method))
        return false;
    control::TuningOptions o;
    o.phaseMarginDeg = pm_->value();
    o.maxOvershootPercent = maxOvershoot_->value();
    o.maxUndershootPercent = maxUndershoot_->value();
    if (maxMs_->value() > 1.0)
        o.maxMs = maxMs_->value();
    o.ts = ts_->value();
    // The step asked from the rest output, inside the DAC's range: every method's prediction
    // simulates it, itae searches within it, 2dof's feedforward stays in its headroom.
    o.restOutput = protocol::voltsToCode(restVolts_->value());
    o.step = stepCounts();
    o.uMin = 0;
    o.uMax = protocol::kDacMax;
    tuning_ = true;
    updateApplyState();
    setMessage(tr("tuning (%1)…").arg(method_->currentText()), false);
    data::runInBackground(
        this, [g = model_, method, o] { return control::tunePid(g, method, o); },
        [this](control::TuningResult r) {
            tuning_ = false;
            if (!r.ok) {
                setMessage(tr("%1 found no design: %2")
                               .arg(method_->currentText(), QString::fromStdString(r.error)),
                           true);
                updateApplyState();
                Q_EMIT tuned(false);
                return;
            }
            setGains(r.gains);
            setReferencePath(r.reference);  // empty for the 1-DOF methods
            setMessage(r.note.empty() ? tr("%1: settling %2 s, overshoot %3%, Ms %4")
                                            .arg(method_->currentText())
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
    session::ServoDesign design{gains(), reference_, throughInverse_->isChecked()};
    const int ch = session_.channel();
    QPointer<TuningPage> self(this);
    session_.applyServoDesign(
        ch, design, predicted, [self, design](bool ok, const QString& why, qint64) {
            if (!self)
                return;
            if (ok) {
                self->applied_ = design.gains;
                self->appliedReference_ = design.reference;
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
    step.stepNm = stepNm_->value();
    // The loop closes at rest at the rest output, where the prediction's limits are.
    step.fromV = restVolts_->value();
    step.throughInverse = throughInverse_->isChecked();
    step.predictedSettlingS = current_.metrics.settlingTime;
    step.predictionS = current_.duration;
    step.model = modelText(model_);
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
                   .arg(stepNm_->value(), 0, 'f', 0)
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
        yMeasured_->setSamples(points(cl->measured().t, cl->measured().y, -pre));
        uMeasured_->setSamples(points(cl->measured().t, cl->measured().u, -pre));
        // The run set the gains and switched the reference path off when it ended.
        applied_ = gains();
        appliedReference_ = {};
        setMessage(tr("closed-loop step done: settling %1 s measured, %2 s predicted")
                       .arg(lastMeasured_[QLatin1String("settling_time_s")].toDouble(), 0, 'f', 1)
                       .arg(current_.metrics.settlingTime, 0, 'f', 1),
                   false);
        updateMetrics();
        for (QwtPlot* p : {yPlot_, uPlot_})
            rescaleToData(p);
    } else {
        setMessage(tr("the closed-loop step did not complete: %1").arg(e->failureReason()), true);
    }
    reloadTrials();
    updateApplyState();
    Q_EMIT closedLoopEnded(ok);
}

void TuningPage::reloadTrials() {
    trialsModel_->removeRows(0, trialsModel_->rowCount());
    auto* store = session_.store();
    if (!store)
        return;
    const int ch = session_.channel();
    auto number = [](const QJsonObject& o, const char* key) {
        const QJsonValue v = o[QLatin1String(key)];
        return v.isDouble() ? QString::number(v.toDouble(), 'f', 1) : QStringLiteral("—");
    };
    for (const store::PidTrialRecord& t : store->pidTrials()) {
        if (t.channel && *t.channel != ch)
            continue;
        const session::ServoDesign design = session::trialDesign(t);
        const bool run = t.runId.has_value();
        QList<QStandardItem*> row{
            new QStandardItem(QString::number(t.id)),
            new QStandardItem(run ? tr("step run %1").arg(*t.runId) : tr("applied")),
            new QStandardItem(QString::number(t.kp, 'g', 5)),
            new QStandardItem(QString::number(t.ki, 'g', 5)),
            new QStandardItem(QString::number(t.kd, 'g', 5)),
            new QStandardItem(number(t.predicted, "settling_time_s")),
            new QStandardItem(run ? number(t.measured, "settling_time_s") : QString())};
        row.front()->setData(QVariant::fromValue(design.gains), Qt::UserRole + 1);
        row.front()->setData(QVariant::fromValue(design.reference), Qt::UserRole + 2);
        trialsModel_->insertRow(0, row);  // newest first
    }
    trials_->resizeColumnsToContents();
}

void TuningPage::setMessage(const QString& text, bool error) {
    showMessage(message_, text, error);
    if (!text.isEmpty())
        Q_EMIT message(text);
}

}  // namespace piezo::ui
