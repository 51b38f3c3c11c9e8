#include "widgets/online_model_panel.h"

#include "ident/model_table.h"
#include "ident/table_io.h"
#include "plots/plot_tools.h"
#include "protocol/contract.h"
#include "session/app_session.h"
#include "session/online_model.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>

#include <cmath>

namespace piezo::ui {

namespace {
QDoubleSpinBox* seconds(double lo, double hi, double v, const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(1);
    s->setValue(v);
    s->setSuffix(QObject::tr(" s"));
    s->setToolTip(tip);
    return s;
}
}  // namespace

OnlineModelPanel::OnlineModelPanel(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session), online_(new session::OnlineModel(session, this)) {
    // Controls on the left, the fits over time on the right.
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    auto* controls = new QVBoxLayout;
    auto* title =
        new QLabel(tr("<b>Online model</b>: the active structure re-identified on a "
                      "sliding window of the live record"));
    title->setWordWrap(true);
    controls->addWidget(title);
    auto* grid = new QGridLayout;
    grid->setVerticalSpacing(2);
    structure_ = new QComboBox;
    structure_->setObjectName(QStringLiteral("onlineStructure"));
    for (const ident::Structure& s : ident::allStructures(4))
        structure_->addItem(QString::fromStdString(s.label()), QString::fromStdString(s.spec()));
    structure_->setToolTip(tr("The structure fitted (the active model's, when there is one)"));
    window_ = seconds(1, 1e5, 60, tr("Device time of data in each fit"));
    period_ = seconds(0.1, 1e5, 10, tr("Device time between fits"));
    start_ = pushButton(tr("Start"), QStringLiteral("onlineStart"));
    start_->setCheckable(true);
    grid->addWidget(new QLabel(tr("Structure")), 0, 0);
    grid->addWidget(structure_, 0, 1);
    grid->addWidget(start_, 0, 2);
    grid->addWidget(new QLabel(tr("Window")), 1, 0);
    grid->addWidget(window_, 1, 1);
    grid->addWidget(new QLabel(tr("Every")), 2, 0);
    grid->addWidget(period_, 2, 1);
    exciteKind_ = new QComboBox;
    exciteKind_->addItem(tr("Staircase"), int(session::Excitation::Staircase));
    exciteKind_->addItem(tr("Sine"), int(session::Excitation::Sine));
    exciteKind_->setToolTip(
        tr("A staircase up and down (DC gain and poles stay identifiable); a "
           "sine fixes the response at its frequency only"));
    low_ = new QDoubleSpinBox;
    high_ = new QDoubleSpinBox;
    for (auto [s, v] : {std::pair{low_, 20.0}, std::pair{high_, 100.0}}) {
        s->setRange(protocol::kVoltMin, protocol::kVoltMax);
        s->setDecimals(1);
        s->setValue(v);
        s->setSuffix(tr(" V"));
    }
    low_->setToolTip(tr("The excitation's lowest output"));
    high_->setToolTip(tr("The excitation's highest output"));
    excitePeriod_ = seconds(0.1, 1e5, 600, tr("One staircase cycle or one sine period"));
    cycles_ = new QSpinBox;
    cycles_->setRange(1, 1000);
    cycles_->setValue(10);
    cycles_->setSuffix(tr(" cycles"));
    cycles_->setToolTip(tr("Cycles of the excitation"));
    excite_ = pushButton(tr("Excite"), QStringLiteral("onlineExcite"));
    excite_->setCheckable(true);
    grid->addWidget(new QLabel(tr("Excitation")), 3, 0);
    grid->addWidget(exciteKind_, 3, 1);
    grid->addWidget(excite_, 3, 2);
    auto* range = new QHBoxLayout;
    range->addWidget(low_);
    range->addWidget(high_);
    grid->addWidget(new QLabel(tr("From, to")), 4, 0);
    grid->addLayout(range, 4, 1, 1, 2);
    auto* timing = new QHBoxLayout;
    timing->addWidget(excitePeriod_);
    timing->addWidget(cycles_);
    grid->addWidget(new QLabel(tr("Period")), 5, 0);
    grid->addLayout(timing, 5, 1, 1, 2);
    controls->addLayout(grid);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    hint_->setStyleSheet(QStringLiteral("color: %1;").arg(warningColor(hint_)));
    controls->addWidget(hint_);
    status_ = new QLabel(tr("Not running"));
    status_->setObjectName(QStringLiteral("onlineStatus"));
    status_->setWordWrap(true);
    controls->addWidget(status_);
    use_ = pushButton(tr("Use this model"), QStringLiteral("onlineUse"),
                      tr("Make the latest fit the channel's active model and open the tuning "
                         "page"));
    controls->addWidget(use_);
    controls->addStretch(1);
    auto* controlsBox = new QWidget;
    controlsBox->setLayout(controls);
    // Scrolls when the live view leaves the panel little height.
    layout->addWidget(controlColumn(controlsBox, 350));

    // Side by side, each with the panel's whole height: stacked, the two were too short
    // for their own axis titles.
    auto* plots = new QHBoxLayout;
    plots->setSpacing(6);
    fitPlot_ = namedPlot(tr("Online model: fit, R² and DC gain over time"), tr("device time [s]"),
                         tr("fit, R² [%]"), tr("s"), tr("%"));
    fitPlot_->setAxisVisible(QwtAxis::YRight, true);
    setAxisTitle(fitPlot_, QwtAxis::YRight, tr("DC gain"));
    fitPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    // Explicit minimum sizes: the plots' own hints (their axes' widest labels) would widen
    // the window past 1280 px beside the form.
    fitPlot_->setMinimumSize(200, 70);
    fitCurve_ = addCurve(fitPlot_, tr("fit %"), colors::measured, 1.5);
    r2Curve_ = addCurve(fitPlot_, tr("R² %"), colors::predicted, 1.5);
    gainCurve_ = addCurve(fitPlot_, tr("DC gain"), colors::voltage, 1.5);
    gainCurve_->setYAxis(QwtAxis::YRight);
    polePlot_ = namedPlot(tr("Online model: the dominant pole over time"), tr("device time [s]"),
                          tr("Re p [1/s]"), tr("s"), tr("1/s"));
    polePlot_->setMinimumSize(160, 60);
    poleCurve_ = addCurve(polePlot_, tr("Re p"), colors::predicted, 1.5);
    for (QwtPlotCurve* c : {fitCurve_, r2Curve_, gainCurve_, poleCurve_})
        c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(c->pen().color()),
                                   QPen(c->pen().color()), QSize(5, 5)));
    plots->addWidget(fitPlot_, 1);
    plots->addWidget(polePlot_, 1);
    layout->addLayout(plots, 1);

    connect(start_, &QPushButton::clicked, this, [this](bool on) { on ? (void)start() : stop(); });
    connect(excite_, &QPushButton::clicked, this, [this](bool on) {
        if (!on)
            return online_->stopExcitation();
        QString error;
        if (!online_->excite(static_cast<session::Excitation>(exciteKind_->currentData().toInt()),
                             low_->value(), high_->value(), excitePeriod_->value(),
                             cycles_->value(), &error))
            status_->setText(error);
        updateButtons();
    });
    connect(use_, &QPushButton::clicked, this, [this] {
        if (online_->history().empty())
            return;
        const session::OnlineFit& f = online_->history().back();
        session::ActiveModel a;
        a.model = f.model.model;
        a.label = tr("%1 (online)").arg(QString::fromStdString(f.model.structure.label()));
        a.source =
            tr("the live record %1-%2 s").arg(f.startTime, 0, 'f', 0).arg(f.deviceTime, 0, 'f', 0);
        a.fitPercent = f.fitPercent;
        a.r2Percent = f.r2Percent;
        QString error;
        const int ch = online_->channel();
        if (!session_.setActiveModel(ch, a, &error))
            return status_->setText(error);
        Q_EMIT useForControl(ch);
    });
    connect(online_, &session::OnlineModel::fitted, this, &OnlineModelPanel::onFitted);
    connect(online_, &session::OnlineModel::skipped, this,
            [this](const QString& why) { status_->setText(tr("window skipped: %1").arg(why)); });
    connect(online_, &session::OnlineModel::excitationChanged, this,
            &OnlineModelPanel::updateButtons);
    connect(&session_, &session::AppSession::activeModelChanged, this,
            &OnlineModelPanel::syncStructure);
    connect(&session_, &session::AppSession::channelChanged, this,
            &OnlineModelPanel::syncStructure);
    connect(&session_, &session::AppSession::stateChanged, this, &OnlineModelPanel::updateButtons);
    for (QDoubleSpinBox* s : {window_, period_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &OnlineModelPanel::syncStructure);
    syncStructure();
    updateButtons();
}

OnlineModelPanel::~OnlineModelPanel() = default;

bool OnlineModelPanel::start() {
    session::OnlineModelOptions o;
    std::string why;
    const auto list =
        ident::parseStructures(structure_->currentData().toString().toStdString(), &why);
    if (!list || list->empty()) {
        status_->setText(tr("structure: %1").arg(QString::fromStdString(why)));
        return false;
    }
    o.structure = list->front();
    o.windowS = window_->value();
    o.periodS = period_->value();
    const QString refused = online_->validate(o);
    if (!refused.isEmpty()) {
        status_->setText(refused);
        updateButtons();
        return false;
    }
    online_->setOptions(o);
    QString error;
    if (!online_->start(session_.channel(), &error)) {
        status_->setText(error);
        updateButtons();
        return false;
    }
    online_->clearHistory();
    redraw();
    status_->setText(tr("following channel %1: the first fit after %2 s of data")
                         .arg(online_->channel())
                         .arg(o.windowS, 0, 'f', 0));
    updateButtons();
    return true;
}

void OnlineModelPanel::stop() {
    online_->stop();
    status_->setText(tr("stopped"));
    updateButtons();
}

void OnlineModelPanel::syncStructure() {
    const auto m = session_.activeModel(session_.channel());
    hint_->clear();
    if (!m)
        return;
    const ident::Structure s{m->model.poles(), m->model.zeros(), m->model.delay > 0};
    const int i = structure_->findText(QString::fromStdString(s.label()));
    if (i >= 0 && !online_->running())
        structure_->setCurrentIndex(i);
    // A window shorter than a few of the slowest time constants cannot pin the DC gain.
    double slowest = 0;
    for (const auto& p : m->model.poleValues())
        if (p.real() < 0)
            slowest = std::max(slowest, -1.0 / p.real());
    if (slowest > 0 && window_->value() < session::OnlineFit::kPinnedTimeConstants * slowest)
        hint_->setText(tr("The window holds %1 of the active model's slowest time constant "
                          "(%2 s); three or more pin its DC gain and poles")
                           .arg(window_->value() / slowest, 0, 'f', 1)
                           .arg(slowest, 0, 'f', 0));
}

void OnlineModelPanel::onFitted(const session::OnlineFit& f) {
    const auto p = f.dominantPole;
    QString text =
        tr("t = %1 s: fit %2 %, R² %3 %, DC gain %4 counts/code, slowest pole %5%6%7i 1/s")
            .arg(f.deviceTime, 0, 'f', 0)
            .arg(ident::percentQText(f.fitPercent), ident::percentQText(f.r2Percent))
            .arg(f.dcGain, 0, 'g', 4)
            .arg(p.real(), 0, 'g', 3)
            .arg(p.imag() < 0 ? QStringLiteral(" − ") : QStringLiteral(" + "))
            .arg(std::abs(p.imag()), 0, 'g', 3);
    // A fit whose slowest pole the window does not hold three times over: its DC gain is
    // no measurement, whatever its fit percent.
    if (!f.dcGainPinned())
        text += QStringLiteral("<br><span style='color:#b06000'>%1</span>")
                    .arg(tr("The window holds %1 of this fit's slowest time constant: its DC "
                            "gain is extrapolated past the record; do not use it for control")
                             .arg(f.windowTimeConstants, 0, 'f', 1));
    if (!f.startWithinWindow())
        text += QStringLiteral("<br><span style='color:#b06000'>%1</span>")
                    .arg(tr("This fit's estimated initial state leaves twice the span of the "
                            "window's readings: it cancels the level, so its DC gain says nothing "
                            "about the "
                            "stack; do not use it for control"));
    status_->setText(text);
    redraw();
    updateButtons();
}

void OnlineModelPanel::redraw() {
    QVector<QPointF> fit, r2, gain, pole;
    for (const session::OnlineFit& f : online_->history()) {
        fit.append({f.deviceTime, f.fitPercent});
        r2.append({f.deviceTime, f.r2Percent});
        gain.append({f.deviceTime, f.dcGain});
        pole.append({f.deviceTime, f.dominantPole.real()});
    }
    fitCurve_->setSamples(fit);
    r2Curve_->setSamples(r2);
    gainCurve_->setSamples(gain);
    poleCurve_->setSamples(pole);
    rescaleToData(fitPlot_);
    rescaleToData(polePlot_);
}

void OnlineModelPanel::updateButtons() {
    const bool running = online_->running();
    {
        const QSignalBlocker b(start_);
        start_->setChecked(running);
    }
    start_->setText(running ? tr("Stop") : tr("Start"));
    structure_->setEnabled(!running);
    const bool exciting = online_->exciting();
    {
        const QSignalBlocker b(excite_);
        excite_->setChecked(exciting);
    }
    excite_->setText(exciting ? tr("Stop excitation") : tr("Excite"));
    excite_->setEnabled(session_.connected());
    // The last fit, once its window pins its DC gain from a start inside the window.
    use_->setEnabled(!online_->history().empty() && online_->history().back().usableForControl());
}

}  // namespace piezo::ui
