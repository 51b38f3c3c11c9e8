#include "plots/live_view.h"

#include "plots/plot_tools.h"
#include "plots/trace_item.h"
#include "session/app_session.h"
#include "settings.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace piezo::ui {

namespace {
constexpr int kFrameMs = 33;          // at most ~30 repaints a second
constexpr int kSlowestFrameMs = 250;  // at least 4, whatever the history
}  // namespace

LiveView::LiveView(session::AppSession& session, bool compact, QWidget* parent)
    : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(compact ? 2 : 6, compact ? 2 : 6, compact ? 2 : 6, compact ? 2 : 6);
    if (!compact) {
        auto* tools = new QHBoxLayout;
        pauseButton_ = pushButton(tr("Pause"), QStringLiteral("livePause"),
                                  tr("Freeze the view; the data keep arriving (Space)"),
                                  QKeySequence(Qt::Key_Space));
        pauseButton_->setCheckable(true);
        tools->addWidget(pauseButton_);
        tools->addWidget(new QLabel(tr("History")));
        historyCombo_ = new QComboBox;
        historyCombo_->setObjectName(QStringLiteral("liveHistory"));
        for (auto [label, s] :
             {std::pair{QT_TR_NOOP("10 s"), 10}, std::pair{QT_TR_NOOP("30 s"), 30},
              std::pair{QT_TR_NOOP("1 min"), 60}, std::pair{QT_TR_NOOP("2 min"), 120},
              std::pair{QT_TR_NOOP("5 min"), 300}, std::pair{QT_TR_NOOP("10 min"), 600}})
            historyCombo_->addItem(tr(label), s);
        historyCombo_->setCurrentIndex(3);
        tools->addWidget(historyCombo_);
        tools->addWidget(new QLabel(tr("Left axis")));
        unitCombo_ = new QComboBox;
        unitCombo_->setObjectName(QStringLiteral("liveUnit"));
        unitCombo_->addItem(tr("displacement [nm]"));
        unitCombo_->addItem(tr("sensor [counts]"));
        tools->addWidget(unitCombo_);
        connect(unitCombo_, &QComboBox::currentIndexChanged, this,
                [this](int i) { setShowCounts(i == 1); });
        // Which channels, at what rate.
        channelsButton_ = new QToolButton;
        channelsButton_->setObjectName(QStringLiteral("liveChannels"));
        channelsButton_->setText(tr("Channels"));
        channelsButton_->setToolTip(
            tr("The channels drawn: the selected one, and any others checked here"));
        channelsButton_->setPopupMode(QToolButton::InstantPopup);
        auto* menu = new QMenu(channelsButton_);
        for (int ch = 1; ch <= session::AppSession::kChannels; ++ch) {
            QAction* a = menu->addAction(tr("%1 (%2)").arg(ch).arg(session::channelName(ch)));
            a->setCheckable(true);
            a->setData(ch);
        }
        channelsButton_->setMenu(menu);
        tools->addWidget(channelsButton_);
        connect(menu, &QMenu::triggered, this, [this, menu](QAction*) {
            QList<int> chosen;
            for (QAction* a : menu->actions())
                if (a->isChecked())
                    chosen << a->data().toInt();
            setLiveChoice(chosen, session_.liveRateHz());
        });
        // No label of its own: "100 /s" says what it is (and the row must fit 1280 px).
        rateCombo_ = new QComboBox;
        rateCombo_->setObjectName(QStringLiteral("liveRate"));
        for (int hz : {10, 50, 100, 200, 500, 1000})
            rateCombo_->addItem(tr("%1 /s").arg(hz), hz);
        rateCombo_->setToolTip(tr("Records per second of each live channel (device time)"));
        tools->addWidget(rateCombo_);
        connect(rateCombo_, &QComboBox::activated, this, [this](int i) {
            setLiveChoice(session_.liveChannels(), rateCombo_->itemData(i).toDouble());
        });
        planLabel_ = new QLabel;
        planLabel_->setObjectName(QStringLiteral("livePlan"));
        planLabel_->setStyleSheet(QStringLiteral("color: %1;").arg(warningColor(planLabel_)));
        tools->addWidget(planLabel_);
        connect(&session_, &session::AppSession::liveRecorderPlanChanged, this,
                [this] { updateChoiceWidgets(); });
        readout_ = new QLabel;
        readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
        readout_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        // A fixed size: its text changes every frame, and a label that keeps its size
        // repaints without re-laying out the tool row. Two lines, so that the row fits a
        // 1280 px window in every language.
        const QSize most =
            QFontMetrics(readout_->font())
                .size(0, tr("%1 counts   %2 V\nt = %3 s")
                             .arg(QStringLiteral("-88888.8"), QStringLiteral("150.000"),
                                  QStringLiteral("888888.88")));
        readout_->setFixedSize(most.width() + 8, most.height() + 2);
        tools->addStretch(1);
        tools->addWidget(readout_);
        layout->addLayout(tools);
        connect(pauseButton_, &QPushButton::toggled, this, &LiveView::setPaused);
        connect(historyCombo_, &QComboBox::currentIndexChanged, this,
                [this] { setHistorySeconds(historyCombo_->currentData().toDouble()); });
    }
    plot_ = new QwtPlot;
    // The dock's small view has no titles: its axes say all there is room for.
    setupPlot(plot_, compact ? QString() : tr("device time [s]"),
              compact ? QString() : tr("displacement [nm]"), tr("s"), tr("nm"));
    plot_->setAccessibleName(tr("Live displacement and output of the selected channel"));
    plot_->enableAxis(QwtAxis::YRight, true);
    if (!compact)
        setAxisTitle(plot_, QwtAxis::YRight, tr("output [V]"));
    compact_ = compact;
    plot_->setAxisScale(QwtAxis::YRight, 0.0, 150.0);
    plot_->setAxisScale(QwtAxis::XBottom, 0.0, historyS_);
    plot_->setAxisScale(QwtAxis::YLeft, -100.0, 100.0);
    if (!compact)
        plot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    layout->addWidget(plot_, 1);
    if (auto* z = plotZoomer(plot_))
        connect(z, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) {
            // Zoomed in: the operator is reading; stop following. Zoomed out fully: follow.
            setPaused(plotZoomer(plot_)->zoomRectIndex() > 0);
        });

    connect(&session_, &session::AppSession::samplesArrived, this, [this](int ch) {
        if (traces_.count(ch))
            dirty_ = true;
    });
    connect(&session_, &session::AppSession::bufferReset, this, [this](int ch) {
        if (auto it = traces_.find(ch); it != traces_.end()) {
            it->second->position.clear();
            it->second->volts.clear();
            it->second->next = 0;
            dirty_ = true;
        }
    });
    connect(&session_, &session::AppSession::channelChanged, this, [this] { syncChannels(); });
    frameTimer_.setInterval(kFrameMs);
    connect(&frameTimer_, &QTimer::timeout, this, &LiveView::repaint);
    frameTimer_.start();
    if (!compact) {
        // The operator's last choice (the compact dock follows the page's).
        Settings& settings = Settings::instance();
        QList<int> channels;
        for (const QString& c : settings.value(Settings::kLiveChannels).toStringList())
            channels << c.toInt();
        const double hz = settings.value(Settings::kLiveRateHz, session_.liveRateHz()).toDouble();
        if (!channels.isEmpty())
            session_.setLiveChannels(channels);
        session_.setLiveRateHz(hz);
    }
    syncChannels();
}

void LiveView::setLiveChoice(const QList<int>& channels, double hz) {
    session_.setLiveChannels(channels);
    session_.setLiveRateHz(hz);
    QStringList kept;
    for (int ch : session_.liveChannels())
        kept << QString::number(ch);
    Settings& settings = Settings::instance();
    settings.setValue(Settings::kLiveChannels, kept);
    settings.setValue(Settings::kLiveRateHz, session_.liveRateHz());
    syncChannels();
}

void LiveView::updateChoiceWidgets() {
    if (!channelsButton_)
        return;
    const QList<int> live = session_.liveChannels();
    for (QAction* a : channelsButton_->menu()->actions()) {
        const int ch = a->data().toInt();
        const QSignalBlocker block(a);
        a->setChecked(live.contains(ch) || ch == session_.channel());
        a->setEnabled(ch != session_.channel());  // the selected channel is always drawn
    }
    channelsButton_->setText(live.size() > 1 ? tr("Channels (%1)").arg(live.size())
                                             : tr("Channels"));
    const int i = rateCombo_->findData(static_cast<int>(std::lround(session_.liveRateHz())));
    if (i >= 0 && i != rateCombo_->currentIndex())
        rateCombo_->setCurrentIndex(i);
    const QString plan = session_.liveRecorderPlan();
    planLabel_->setText(session_.liveRecorderLimited() ? tr("limited by the link") : QString());
    planLabel_->setToolTip(plan);
    rateCombo_->setToolTip(tr("Records per second of each live channel (device time)") +
                           (plan.isEmpty() ? QString() : QStringLiteral("\n") + plan));
}

LiveView::~LiveView() = default;

void LiveView::setHistorySeconds(double s) {
    historyS_ = std::clamp(s, 1.0, 3600.0);
    if (historyCombo_) {
        const int seconds = static_cast<int>(historyS_);
        int i = historyCombo_->findData(seconds);
        if (i < 0) {  // a span the list does not offer (--screenshot, a test): add it in order
            i = 0;
            while (i < historyCombo_->count() && historyCombo_->itemData(i).toInt() < seconds)
                ++i;
            historyCombo_->insertItem(
                i, seconds % 60 == 0 ? tr("%1 min").arg(seconds / 60) : tr("%1 s").arg(seconds),
                seconds);
        }
        if (i != historyCombo_->currentIndex())
            historyCombo_->setCurrentIndex(i);
    }
    dirty_ = true;
}

void LiveView::setPaused(bool paused) {
    paused_ = paused;
    if (pauseButton_) {
        const QSignalBlocker block(pauseButton_);
        pauseButton_->setChecked(paused);
        pauseButton_->setText(paused ? tr("Resume") : tr("Pause"));
    }
    if (!paused) {
        if (auto* z = plotZoomer(plot_); z && z->zoomRectIndex() > 0) {
            const QSignalBlocker block(z);
            z->zoom(0);
        }
        dirty_ = true;
    }
}

void LiveView::setShowCounts(bool counts) {
    if (counts == showCounts_)
        return;
    showCounts_ = counts;
    if (unitCombo_ && unitCombo_->currentIndex() != (counts ? 1 : 0))
        unitCombo_->setCurrentIndex(counts ? 1 : 0);
    setAxisTitle(plot_, QwtAxis::YLeft, counts ? tr("sensor [counts]") : tr("displacement [nm]"));
    // Read the history again in the other unit.
    for (auto& [ch, t] : traces_) {
        t->position.clear();
        t->volts.clear();
        t->next = 0;
    }
    yLo_ = yHi_ = 0;
    dirty_ = true;
}

LiveView::Traces& LiveView::traces(int channel) {
    auto& slot = traces_[channel];
    if (!slot) {
        slot = std::make_unique<Traces>();
        const QColor c =
            channel == session_.channel() ? colors::measured : colors::series(channel + 1);
        slot->positionItem = new TraceItem(tr("%1 displacement").arg(session::channelName(channel)),
                                           slot->position, QPen(c, 1.0));
        slot->positionItem->attach(plot_);
        slot->voltsItem = new TraceItem(tr("%1 output").arg(session::channelName(channel)),
                                        slot->volts, QPen(colors::voltage, 1.0));
        slot->voltsItem->setYAxis(QwtAxis::YRight);
        slot->voltsItem->attach(plot_);
    }
    return *slot;
}

void LiveView::syncChannels() {
    // The current channel is drawn (its displacement and output); other live channels are
    // dropped from this view.
    const int current = session_.channel();
    for (auto it = traces_.begin(); it != traces_.end();) {
        if (it->first != current && !session_.liveChannels().contains(it->first)) {
            it->second->positionItem->detach();
            it->second->voltsItem->detach();
            delete it->second->positionItem;
            delete it->second->voltsItem;
            it = traces_.erase(it);
        } else {
            ++it;
        }
    }
    for (int ch : session_.liveChannels())
        traces(ch);
    traces(current);
    updateChoiceWidgets();
    if (!compact_) {
        QwtText title(tr("Channel %1 (%2)").arg(current).arg(session::channelName(current)));
        QFont f = plot_->font();
        f.setBold(true);
        title.setFont(f);
        plot_->setTitle(title);
    }
    dirty_ = true;
}

void LiveView::pull(int channel) {
    Traces& tr = traces(channel);
    static thread_local std::vector<data::Sample> fresh;
    fresh.clear();
    const auto& buffer = session_.buffer(channel);
    if (buffer.end() < tr.next) {  // the buffer was cleared under us
        tr.position.clear();
        tr.volts.clear();
        tr.next = 0;
    }
    tr.next = buffer.copySince(tr.next, fresh);
    for (const auto& s : fresh) {
        tr.position.append(s.t, showCounts_ ? s.counts : s.positionNm, s.segment);
        tr.volts.append(s.t, s.volts, s.segment);
    }
    // Keep what the longest history shows, plus a margin.
    const double keepFrom = tr.position.lastTime() - 1.1 * std::max(historyS_, 600.0);
    tr.position.trimBefore(keepFrom);
    tr.volts.trimBefore(keepFrom);
}

void LiveView::repaint() {
    if (!dirty_ || !isVisible())
        return;
    // A frame when the newest data have moved about a pixel: the history over the
    // canvas's width, between 30 and 4 frames a second (2 min over 850 px: 7 a second).
    // Painting is what the view costs; frames that move nothing cost the same.
    const double pixelMs = 1000.0 * historyS_ / std::max(1, plot_->canvas()->width());
    const int interval = std::clamp(static_cast<int>(pixelMs), kFrameMs, kSlowestFrameMs);
    if (frameTimer_.interval() != interval)
        frameTimer_.setInterval(interval);
    dirty_ = false;
    for (auto& [ch, t] : traces_)
        pull(ch);
    if (!paused_)
        followScales();
    QElapsedTimer paint;
    paint.start();
    plot_->replot();
    const double ms = static_cast<double>(paint.nsecsElapsed()) / 1e6;
    ++repaints_;
    paintMsSum_ += ms;
    paintMsMax_ = std::max(paintMsMax_, ms);
    const double now = session_.deviceSeconds();
    const auto it = traces_.find(session_.channel());
    if (now >= 0 && it != traces_.end() && !it->second->position.empty() &&
        latencyMs_.size() < 100000)
        latencyMs_.push_back(static_cast<float>(1000.0 * (now - it->second->position.lastTime())));
    if (readout_ && it != traces_.end() && !it->second->position.empty())
        readout_->setText(
            (showCounts_ ? tr("%1 counts   %2 V\nt = %3 s") : tr("%1 nm   %2 V\nt = %3 s"))
                .arg(it->second->position.point(it->second->position.size() - 1).y, 0, 'f', 1)
                .arg(it->second->volts.point(it->second->volts.size() - 1).y, 0, 'f', 3)
                .arg(it->second->position.lastTime(), 0, 'f', 2));
}

void LiveView::followScales() {
    double tEnd = 0;
    for (auto& [ch, t] : traces_)
        tEnd = std::max(tEnd, t->position.lastTime());
    const double t0 = std::max(0.0, tEnd - historyS_);
    plot_->setAxisScale(QwtAxis::XBottom, t0, std::max(historyS_, tEnd));
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    bool any = false;
    for (auto& [ch, t] : traces_) {
        double a = 0, b = 0;
        if (t->position.range(t0, tEnd, &a, &b)) {
            lo = std::min(lo, a);
            hi = std::max(hi, b);
            any = true;
        }
    }
    if (!any)
        return;
    // Grow at once (with 10% headroom), shrink only when the data use under half the axis.
    const double span = std::max(hi - lo, 20.0);
    const bool outside = lo < yLo_ || hi > yHi_;
    const bool tooLoose = (yHi_ - yLo_) > 2.0 * span * 1.2;
    if (outside || tooLoose || yHi_ <= yLo_) {
        yLo_ = lo - 0.1 * span;
        yHi_ = hi + 0.1 * span;
        plot_->setAxisScale(QwtAxis::YLeft, yLo_, yHi_);
    }
    if (auto* z = plotZoomer(plot_))
        z->setZoomBase(false);
}

LiveView::Figures LiveView::figures() const {
    Figures f;
    f.repaints = repaints_;
    f.meanPaintMs = repaints_ ? paintMsSum_ / static_cast<double>(repaints_) : 0;
    f.maxPaintMs = paintMsMax_;
    if (!latencyMs_.empty()) {
        std::vector<float> s(latencyMs_);
        std::sort(s.begin(), s.end());
        double sum = 0;
        for (float v : s)
            sum += v;
        f.latencyMeanMs = sum / static_cast<double>(s.size());
        f.latencyP95Ms = s[std::min(
            s.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(s.size())))];
    }
    for (const auto& [ch, t] : traces_)
        f.points += t->position.size() + t->volts.size();
    return f;
}

void LiveView::resetFigures() {
    repaints_ = 0;
    paintMsSum_ = paintMsMax_ = 0;
    latencyMs_.clear();
}

double LiveView::latestPositionNm(int channel) const {
    const auto it = traces_.find(channel);
    if (it == traces_.end() || it->second->position.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return it->second->position.point(it->second->position.size() - 1).y;
}

double LiveView::latestVolts(int channel) const {
    const auto it = traces_.find(channel);
    if (it == traces_.end() || it->second->volts.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return it->second->volts.point(it->second->volts.size() - 1).y;
}

std::size_t LiveView::pointCount(int channel) const {
    const auto it = traces_.find(channel);
    return it == traces_.end() ? 0 : it->second->position.size();
}

}  // namespace piezo::ui
