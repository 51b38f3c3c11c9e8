#include "session/online_model.h"

#include "data/background.h"
#include "ident/record_csv.h"
#include "protocol/contract.h"
#include "session/app_session.h"

#include <QPointer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace piezo::session {

namespace {
// How often (wall clock) the device is asked whether the excitation's sequence is over.
constexpr int kExcitePollMs = 100;
// Tolerance of device-time comparisons: time stamps are servo ticks over the servo rate.
constexpr double kTimeEps = 1e-6;
constexpr int kStairLevels = 2 * OnlineModel::kStairIncrements + 1;
// A fit this many percent below the previous window's is searched again, wider.
constexpr double kRetryBelowPercent = 0.5;
}  // namespace

// --- the window and the fit -------------------------------------------------------------

std::optional<ident::IdentData> windowRecord(const std::vector<data::Sample>& window, QString* why,
                                             std::size_t* first) {
    auto refuse = [why](const QString& text) -> std::optional<ident::IdentData> {
        if (why)
            *why = text;
        return std::nullopt;
    };
    if (window.size() < static_cast<std::size_t>(OnlineModel::kMinSamples))
        return refuse(QObject::tr("the window holds %1 samples; at least %2 are needed")
                          .arg(window.size())
                          .arg(OnlineModel::kMinSamples));
    std::vector<double> codes(window.size());
    for (std::size_t k = 0; k < window.size(); ++k)
        codes[k] = protocol::voltsToCode(window[k].volts);
    // Where the window opens matters to the estimator: in the first seconds after an input
    // step the stack is far from rest, and ident::estimate (whose search runs under the
    // steady convention before the initial state is freed) then ends in a local optimum
    // (98.5-99.5% on exact data, the slow pole 10-50% off); a window that opens at the end
    // of a held level is fitted exactly. So it opens at the last sample before the first
    // input change. (Within the first quarter, as it was, a paused excitation left windows
    // that open in a long hold a few seconds after a step: on a loaded CI machine two such
    // windows of the device's record were fitted at 98.2% and 99.1% with the slow pole
    // 38-97% off, while every window of the same run opened at a level's end was within
    // 1e-4 of the truth.)
    // Wherever that change is, as long as a quarter of the window is left: a window that
    // opened two samples after a step, with the next one 35 s later (a staircase paused
    // under load), was fitted at 98.9 % from its first sample.
    std::size_t s0 = 0;
    const std::size_t reach =
        window.size() - std::max<std::size_t>(OnlineModel::kMinSamples, window.size() / 4);
    for (std::size_t k = 1; k <= reach; ++k)
        if (codes[k] != codes[k - 1]) {
            s0 = k - 1;
            break;
        }
    if (first)
        *first = s0;
    const std::size_t n = window.size() - s0;
    const auto w = [&](std::size_t k) -> const data::Sample& { return window[s0 + k]; };
    for (std::size_t k = 1; k < n; ++k)
        if (w(k).segment != w(0).segment)
            return refuse(QObject::tr("the window spans a gap in the record (a new trace segment "
                                      "starts at %1 s): fits resume when a whole window follows it")
                              .arg(w(k).t, 0, 'f', 2));
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k)
        t[k] = w(k).t;
    const ident::SamplingCheck sampling = ident::checkSampling(t);
    if (!sampling.even()) {
        const std::size_t k = sampling.firstUneven;
        return refuse(QObject::tr("the window is not evenly sampled: the step at %1 s is %2 s "
                                  "against the sample time %3 s (the record rate changed)")
                          .arg(t[k], 0, 'f', 3)
                          .arg(t[k] - t[k - 1], 0, 'g', 6)
                          .arg(sampling.medianStep, 0, 'g', 6));
    }
    ident::IdentData d;
    d.ts = sampling.ts;
    d.u = Eigen::Map<const Eigen::VectorXd>(codes.data() + s0, static_cast<Eigen::Index>(n));
    d.y.resize(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k)
        d.y[static_cast<Eigen::Index>(k)] = w(k).counts;
    if (d.u.maxCoeff() == d.u.minCoeff())
        return refuse(QObject::tr("the input is constant over the window (%1 V): excite the "
                                  "channel (staircase or sine)")
                          .arg(w(0).volts, 0, 'f', 3));
    return d;
}

ident::EstimationOptions onlineEstimationOptions() {
    ident::EstimationOptions o;
    // A sliding window opens mid-motion: the stack is still answering the input before the
    // window, so the at-rest readings (zero, steady) are wrong and the initial state must
    // be estimated. Measured with bench_online on eight 60 s windows of a staircase ending
    // at every phase of its 5 s levels, opened by windowRecord: `estimate` and `auto` reach
    // the same fits (worst 99.998% on exact data, DC gain and dominant pole within 1e-5),
    // `auto` at 8% more CPU (it first scans under steady and zero); `steady` fits them at
    // 98.7% worst with the slow pole 26% off. Opened at their first sample instead, estimate
    // and auto fail on the windows that open within 3 s of a step (worst 96.6% and 98.2%).
    o.initial = ident::InitialCondition::Estimate;
    // Three starts instead of eight: each fit is quicker (8 starts found nothing better on
    // those windows, at 10% more CPU), and the next window (10 s later) is another chance.
    o.starts = 3;
    o.threads = 1;
    return o;
}

double timeConstantsIn(double windowS, std::complex<double> slowestPole, bool hasPoles) {
    if (!hasPoles)
        return std::numeric_limits<double>::infinity();
    if (!(slowestPole.real() < 0))
        return 0;
    return windowS * -slowestPole.real();
}

std::complex<double> dominantPole(const ident::TransferFunction& g) {
    const auto poles = g.poleValues();
    if (poles.empty())
        return {};
    return *std::min_element(poles.begin(), poles.end(), [](const auto& a, const auto& b) {
        return std::abs(a.real()) < std::abs(b.real());
    });
}

// --- OnlineModel ------------------------------------------------------------------------

OnlineModel::OnlineModel(AppSession& session, QObject* parent)
    : QObject(parent), session_(session) {
    connect(&session_, &AppSession::samplesArrived, this, &OnlineModel::onSamples);
    connect(&session_, &AppSession::bufferReset, this, &OnlineModel::onBufferReset);
    // The live stream follows the operator's selection; the followed channel stays in it.
    connect(&session_, &AppSession::channelChanged, this, [this] {
        if (running_)
            ensureLive();
    });
    connect(&session_, &AppSession::stateChanged, this, [this] {
        if (exciting_ && !session_.connected())
            endExcitation(tr("channel %1: the excitation ended with the link (the device's "
                             "watchdog ramps the outputs to 0 V)")
                              .arg(exciteChannel_));
    });
    excitePoll_.setInterval(kExcitePollMs);
    connect(&excitePoll_, &QTimer::timeout, this, &OnlineModel::pollExcitation);
}

OnlineModel::~OnlineModel() {
    cancelFit();
    // An excitation left running would move the stack with nobody watching.
    if (exciting_ && session_.connected())
        session_.controller().abortSequence(exciteChannel_);
}

QString OnlineModel::validate(const OnlineModelOptions& o) const {
    const ident::Structure& s = o.structure;
    if (s.poles < 1 || s.poles > 6)
        return tr("The structure must have 1 to 6 poles, not %1.").arg(s.poles);
    if (s.zeros < 0 || s.zeros >= s.poles)
        return tr("The structure's zeros (%1) must be at least 0 and fewer than its poles (%2).")
            .arg(s.zeros)
            .arg(s.poles);
    if (!std::isfinite(o.windowS) || !(o.windowS > 0))
        return tr("The window must be a positive number of seconds.");
    const double rate = session_.liveRateHz();
    const double samples = o.windowS * rate;
    if (samples < kMinSamples)
        return tr("The window must hold at least %1 samples: %2 s at the live rate of %3 Hz "
                  "holds %4.")
            .arg(kMinSamples)
            .arg(o.windowS)
            .arg(rate)
            .arg(std::floor(samples));
    const double capacity = static_cast<double>(session_.buffer(1).capacity());
    if (samples > capacity)
        return tr("The window must fit in the channel's buffer: %1 s at %2 Hz is more than its "
                  "%3 samples.")
            .arg(o.windowS)
            .arg(rate)
            .arg(capacity);
    if (!std::isfinite(o.periodS) || !(o.periodS > 0))
        return tr("The period must be a positive number of seconds.");
    return {};
}

void OnlineModel::setOptions(const OnlineModelOptions& o) {
    const QString why = validate(o);
    if (!why.isEmpty()) {
        session_.log(tr("online model: options refused: %1").arg(why), Event::Level::Warning);
        return;
    }
    const bool windowGrew = o.windowS > options_.windowS;
    if (nextDue_)
        *nextDue_ += o.periodS - options_.periodS;  // the last attempt + the new period
    options_ = o;
    if (running_ && windowGrew)
        refill();
}

int OnlineModel::channel() const {
    return channel_ > 0 ? channel_ : session_.channel();
}

bool OnlineModel::start(int channel, QString* error) {
    auto refuse = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (channel < 1 || channel > AppSession::kChannels)
        return refuse(
            tr("channel %1 does not exist (1 to %2)").arg(channel).arg(AppSession::kChannels));
    const QString why = validate(options_);
    if (!why.isEmpty())
        return refuse(why);
    cancelFit();
    running_ = true;
    channel_ = channel;
    ensureLive();
    refill();
    // What the buffer already holds may make a full window: tried from the event loop, so
    // no signal comes from inside start().
    const std::uint64_t gen = generation_;
    QTimer::singleShot(0, this, [this, gen] {
        if (running_ && gen == generation_)
            maybeAttempt();
    });
    return true;
}

void OnlineModel::stop() {
    running_ = false;
    cancelFit();
    window_.clear();
    haveFirst_ = false;
    nextDue_.reset();
    stopExcitation();
}

void OnlineModel::clearHistory() {
    history_.clear();
}

void OnlineModel::ensureLive() {
    QList<int> live = session_.liveChannels();
    if (live.contains(channel_))
        return;
    live << channel_;
    session_.setLiveChannels(live);
}

void OnlineModel::cancelFit() {
    if (cancel_)
        cancel_->store(true);
    cancel_.reset();
    fitInFlight_ = false;
    ++generation_;
}

void OnlineModel::refill() {
    // The samples of the last window at the live rate (with a margin); a record sampled
    // faster than that is simply waited for.
    const data::SampleBuffer& buf = session_.buffer(channel_);
    const double rate = std::max(1.0, session_.liveRateHz());
    const auto want = static_cast<std::uint64_t>(std::ceil(options_.windowS * rate * 1.25)) + 2;
    const std::uint64_t end = buf.end();
    cursor_ = end > want ? end - want : 0;
    window_.clear();
    haveFirst_ = false;
    nextDue_.reset();
    ingest();
}

void OnlineModel::ingest() {
    std::vector<data::Sample> fresh;
    std::uint64_t lost = 0;
    cursor_ = session_.buffer(channel_).copySince(cursor_, fresh, &lost);
    if (lost > 0) {
        // Samples this model never saw: what it holds is not joined to what follows.
        window_.clear();
        haveFirst_ = false;
    }
    for (const data::Sample& s : fresh) {
        if (!haveFirst_) {
            firstT_ = s.t;
            haveFirst_ = true;
        }
        window_.push_back(s);
    }
    if (window_.empty())
        return;
    const double from = window_.back().t - options_.windowS - kTimeEps;
    while (window_.size() > 1 && window_.front().t < from)
        window_.pop_front();
}

void OnlineModel::onSamples(int channel) {
    if (!running_ || channel != channel_)
        return;
    ingest();
    maybeAttempt();
}

void OnlineModel::maybeAttempt() {
    if (window_.empty() || !haveFirst_)
        return;
    const double tEnd = window_.back().t;
    if (tEnd - firstT_ < options_.windowS - kTimeEps)
        return;  // not yet a whole window
    if (!nextDue_)
        nextDue_ = tEnd;  // the first whole window: now
    if (tEnd < *nextDue_ - kTimeEps)
        return;
    // The next period after this batch (periods it jumped over are not attempted).
    *nextDue_ +=
        (std::floor((tEnd + kTimeEps - *nextDue_) / options_.periodS) + 1) * options_.periodS;
    attempt();
}

void OnlineModel::onBufferReset(int channel) {
    if (!running_ || channel != channel_)
        return;
    // The old samples are gone and the device clock starts again; a fit of them would be
    // stamped in the old clock.
    cancelFit();
    cursor_ = 0;
    window_.clear();
    haveFirst_ = false;
    nextDue_.reset();
    Q_EMIT skipped(tr("channel %1's buffer was reset (the controller restarted): the next fit "
                      "waits for %2 s of new data")
                       .arg(channel)
                       .arg(options_.windowS));
}

void OnlineModel::attempt() {
    if (fitInFlight_) {
        Q_EMIT skipped(tr("the previous fit is still running: the window ending at %1 s was "
                          "skipped (a longer period or a shorter window avoids this)")
                           .arg(window_.back().t, 0, 'f', 2));
        return;
    }
    const std::vector<data::Sample> w(window_.begin(), window_.end());
    QString why;
    std::size_t first = 0;
    auto record = windowRecord(w, &why, &first);
    if (!record) {
        Q_EMIT skipped(why);
        return;
    }
    const double tStart = w[first].t;
    const double tEnd = w.back().t;
    const int samples = static_cast<int>(record->u.size());
    const ident::Structure structure = options_.structure;
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    cancel_ = cancel;
    fitInFlight_ = true;
    const std::uint64_t gen = generation_;
    // A fit well below the previous window's (which shares most of its samples) is a local
    // optimum of the search far more often than a change of the stack: CI saw 1 window in
    // 6 fitted at 98.2-98.9 % with the slow pole 38-97 % off between windows fitted within
    // 1e-4. Such a fit gets a second, wider search (all starts, the initial state scanned
    // first), and the better of the two is kept.
    const double previousFit = history_.empty() ? std::nan("") : history_.back().fitPercent;
    // The worker sees only its copies and the shared cancel flag.
    data::runInBackground(
        this,
        [data = std::move(*record), structure, cancel, previousFit] {
            ident::EstimationOptions o = onlineEstimationOptions();
            o.cancel = cancel.get();
            ident::IdentifiedModel m = ident::estimate(data, structure, o);
            if (std::isfinite(previousFit) &&
                m.figures.fitPercent < previousFit - kRetryBelowPercent && !cancel->load()) {
                ident::EstimationOptions wide = o;
                wide.starts = ident::EstimationOptions{}.starts;
                wide.initial = ident::InitialCondition::Auto;
                ident::IdentifiedModel second = ident::estimate(data, structure, wide);
                if (second.figures.fitPercent > m.figures.fitPercent)
                    m = std::move(second);
            }
            return m;
        },
        [this, gen, tStart, tEnd, samples](ident::IdentifiedModel m) {
            finishFit(gen, tStart, tEnd, samples, std::move(m));
        },
        [this, gen](const QString& error) {
            if (gen != generation_)
                return;  // cancelled by stop(), a restart or a reset
            fitInFlight_ = false;
            cancel_.reset();
            Q_EMIT skipped(tr("the fit of the window failed: %1").arg(error));
        });
}

void OnlineModel::finishFit(std::uint64_t generation, double startTime, double deviceTime,
                            int samples, ident::IdentifiedModel model) {
    if (generation != generation_)
        return;
    fitInFlight_ = false;
    cancel_.reset();
    OnlineFit fit;
    fit.deviceTime = deviceTime;
    fit.startTime = startTime;
    fit.fitPercent = model.figures.fitPercent;
    fit.r2Percent = model.figures.r2Percent;
    fit.dcGain = model.model.dcGain();
    fit.dominantPole = dominantPole(model.model);
    fit.windowTimeConstants = timeConstantsIn(deviceTime - startTime, fit.dominantPole,
                                              !model.model.poleValues().empty());
    fit.samples = samples;
    fit.model = std::move(model);
    if (history_.size() >= kMaxHistory)
        history_.erase(history_.begin(),
                       history_.begin() + static_cast<long>(history_.size() - kMaxHistory + 1));
    history_.push_back(std::move(fit));
    Q_EMIT fitted(history_.back());
}

// --- excitation -------------------------------------------------------------------------

bool OnlineModel::excite(Excitation kind, double lowV, double highV, double periodS, int cycles,
                         QString* error) {
    const int ch = channel();
    auto refuse = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (!session_.connected())
        return refuse(tr("not connected: channel %1 was not excited").arg(ch));
    if (!session_.hasControl())
        return refuse(tr("another host holds control of the controller: channel %1 was not "
                         "excited")
                          .arg(ch));
    if (auto* e = session_.runningExperiment(ch))
        return refuse(tr("channel %1 is running a %2: cancel it first").arg(ch).arg(e->kind()));
    // In closed loop the device reads a level as a target in nanometres: a staircase of
    // 20..100 would move the stack by 100 nm at most and fit the loop, not the stack.
    if (session_.status(ch).closedLoop)
        return refuse(tr("channel %1 is in closed loop: open its loop (Position page) before "
                         "exciting it for the online model")
                          .arg(ch));
    const auto inRange = [](double v) {
        return v >= protocol::kVoltMin && v <= protocol::kVoltMax;
    };
    if (!inRange(lowV) || !inRange(highV))
        return refuse(tr("the excitation's levels must be within 0..150 V, not %1..%2 V")
                          .arg(lowV)
                          .arg(highV));
    if (!(lowV < highV))
        return refuse(tr("the excitation's low level (%1 V) must be below its high level (%2 V)")
                          .arg(lowV)
                          .arg(highV));
    if (!std::isfinite(periodS) || !(periodS > 0))
        return refuse(tr("the excitation's period must be a positive number of seconds"));
    if (cycles < 1)
        return refuse(tr("the excitation needs at least one cycle, not %1").arg(cycles));

    ++exciteGeneration_;
    exciting_ = true;
    exciteChannel_ = ch;
    exciteKind_ = kind;
    pollInFlight_ = false;
    if (kind == Excitation::Staircase) {
        stairLow_ = lowV;
        stairHigh_ = highV;
        stairDwell_ = periodS / kStairLevels;
        cyclesLeft_ = cycles;
        startStairCycle();
        session_.log(tr("channel %1: online-model staircase %2..%3 V, %4 cycles of %5 s")
                         .arg(ch)
                         .arg(lowV)
                         .arg(highV)
                         .arg(cycles)
                         .arg(periodS));
    } else {
        cyclesLeft_ = 0;
        const std::uint64_t gen = exciteGeneration_;
        QPointer<OnlineModel> guard(this);
        session_.controller().startWave(
            ch, device::Controller::Wave::Sine, (lowV + highV) / 2, (highV - lowV) / 2, periodS,
            cycles, [guard, gen, ch](const device::Reply& r) {
                if (guard && gen == guard->exciteGeneration_ && !r.ok)
                    guard->endExcitation(
                        tr("channel %1: the sine excitation was refused: %2").arg(ch).arg(r.error));
            });
        session_.log(tr("channel %1: online-model sine %2..%3 V, %4 cycles of %5 s")
                         .arg(ch)
                         .arg(lowV)
                         .arg(highV)
                         .arg(cycles)
                         .arg(periodS));
    }
    excitePoll_.start();
    Q_EMIT excitationChanged(true);
    return true;
}

void OnlineModel::startStairCycle() {
    --cyclesLeft_;
    // Slightly under a quarter of the range: the increment travels as text with 10 digits,
    // and the device counts floor(range / increment) levels, so a rounding up would cost
    // the top level (the top is then lower by 1e-8 of the range, far below one DAC code).
    const double increment = (stairHigh_ - stairLow_) / kStairIncrements * (1.0 - 1e-8);
    const int ch = exciteChannel_;
    const std::uint64_t gen = exciteGeneration_;
    QPointer<OnlineModel> guard(this);
    session_.controller().startStaircase(
        ch, stairLow_, stairHigh_, increment, stairDwell_, device::Controller::Direction::UpDown,
        [guard, gen, ch](const device::Reply& r) {
            if (guard && gen == guard->exciteGeneration_ && !r.ok)
                guard->endExcitation(tr("channel %1: the staircase excitation was refused: %2")
                                         .arg(ch)
                                         .arg(r.error));
        });
}

void OnlineModel::pollExcitation() {
    if (!exciting_ || pollInFlight_ || !session_.connected())
        return;
    pollInFlight_ = true;
    const std::uint64_t gen = exciteGeneration_;
    const int ch = exciteChannel_;
    QPointer<OnlineModel> guard(this);
    session_.controller().sequenceState(ch, [guard, gen, ch](
                                                std::optional<device::SequenceState> st,
                                                const QString&) {
        if (!guard || gen != guard->exciteGeneration_ || !guard->exciting_)
            return;
        guard->pollInFlight_ = false;
        if (!st || st->status == QLatin1String("RUNNING"))
            return;
        if (st->status == QLatin1String("DONE")) {
            if (guard->exciteKind_ == Excitation::Staircase && guard->cyclesLeft_ > 0)
                return guard->startStairCycle();
            return guard->endExcitation(tr("channel %1: the excitation is done").arg(ch));
        }
        guard->endExcitation(
            tr("channel %1: the excitation was aborted (%2)").arg(ch).arg(st->status.toLower()));
    });
}

void OnlineModel::stopExcitation() {
    if (!exciting_)
        return;
    if (session_.connected())
        session_.controller().abortSequence(exciteChannel_);
    endExcitation(tr("channel %1: the excitation was stopped (the output holds its last value)")
                      .arg(exciteChannel_));
}

void OnlineModel::endExcitation(const QString& why) {
    if (!exciting_)
        return;
    exciting_ = false;
    cyclesLeft_ = 0;
    pollInFlight_ = false;
    ++exciteGeneration_;
    excitePoll_.stop();
    session_.log(why);
    Q_EMIT excitationChanged(false);
}

}  // namespace piezo::session
