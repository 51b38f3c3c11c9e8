#include "session/app_session.h"

#include "data/json_number.h"
#include "experiment/kinds.h"
#include "ident/estimator.h"
#include "link/device_address.h"
#include "link/sim_link.h"
#include "store/session_store.h"
#include "store/session_writer.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QPointer>

#include <algorithm>
#include <cmath>

namespace piezo::session {

namespace {
// How often the channel overview is read (wall clock): fast enough to follow a stack by
// eye, slow enough to cost the link nothing (one line of 48 queries).
constexpr int kStatusPeriodMs = 250;
// How often a coarse run is asked whether it is over (wall clock): one short query per
// running axis.
constexpr int kCoarsePollMs = 100;

QString coarseAxisName(int channel) {
    return AppSession::tr("coarse axis %1 (%2)").arg(channel).arg(channelName(channel));
}
}  // namespace

QString channelName(int channel) {
    static const char* axes[] = {"X", "Y", "Z"};
    if (channel < 1 || channel > protocol::kChannelCount)
        return QStringLiteral("?");
    return QStringLiteral("M%1 %2")
        .arg((channel - 1) / 3 + 1)
        .arg(QLatin1String(axes[(channel - 1) % 3]));
}

AppSession::AppSession(QObject* parent) : QObject(parent) {
    for (auto& b : buffers_)
        b = std::make_unique<data::SampleBuffer>(1u << 20);  // 17 min at 1 kHz, grown lazily
    connect(&client_, &device::DeviceClient::stateChanged, this, &AppSession::onStateChanged);
    connect(&client_, &device::DeviceClient::message, this, [this](const QString& m, bool notice) {
        log(m, notice ? Event::Level::Info : Event::Level::Warning);
    });
    statusTimer_.setInterval(kStatusPeriodMs);
    connect(&statusTimer_, &QTimer::timeout, this, &AppSession::pollStatus);
    coarseTimer_.setInterval(kCoarsePollMs);
    connect(&coarseTimer_, &QTimer::timeout, this, &AppSession::pollCoarse);
}

AppSession::~AppSession() {
    // Experiments first (each makes its channel safe on the way out), then the writer
    // (it flushes), then the store.
    experiments_.clear();
    stream_.reset();
    writer_.reset();
    store_.reset();
}

// --- device ---------------------------------------------------------------------------

bool AppSession::connectTo(const QString& text, QString* why) {
    QString error;
    const auto address = link::DeviceAddress::parse(text, &error);
    if (!address) {
        log(error, Event::Level::Error);
        if (why)
            *why = error;
        return false;
    }
    log(tr("connecting to %1").arg(address->text));
    client_.connectTo(*address);
    return true;
}

void AppSession::disconnectDevice() {
    client_.disconnectFromDevice();
}

void AppSession::onStateChanged(State s) {
    const bool live = s == State::Connected;
    if (!live) {
        stream_.reset();
        statusTimer_.stop();
        statusKnown_ = false;
        if (hasControl_) {
            hasControl_ = false;
            Q_EMIT controlChanged(false);
        }
        // Whatever comes after this is not joined to what came before.
        for (int ch = 1; ch <= kChannels; ++ch)
            markGap(ch);
        // A coarse run cannot be followed without the link; the device's watchdog stops it.
        coarseTimer_.stop();
        const auto runs = std::move(coarseRuns_);
        coarseRuns_.clear();
        for (const auto& [ch, run] : runs) {
            log(tr("%1: the link was lost during the run of %2 steps (the controller's watchdog "
                   "stops it)")
                    .arg(coarseAxisName(ch))
                    .arg(run.steps),
                Event::Level::Error);
            Q_EMIT coarseRunEnded(ch, false);
        }
        if (s == State::Reconnecting)
            log(tr("link to %1 lost: reconnecting (the device's watchdog ramps its outputs to 0 V)")
                    .arg(client_.addressText()),
                Event::Level::Error);
        else if (s == State::Disconnected)
            log(tr("disconnected"));
    } else {
        log(tr("connected: %1").arg(client_.identity()));
        device_.servoRate([this](std::optional<double> rate, const QString&) {
            if (rate)
                servoRateHz_ = *rate;
            takeControl();
            restartStream();
        });
        settingsReadReason_ = tr("at connection");
        readDeviceSettings();
        statusTimer_.start();
        pollStatus();
    }
    Q_EMIT stateChanged(s);
}

void AppSession::takeControl() {
    // One connection at a time may move the stack; the window asks for it and says plainly
    // when another host has it (then it can still watch and record).
    device_.setLock(true, [this](const device::Reply& r) {
        if (r.ok == hasControl_)
            return;
        hasControl_ = r.ok;
        if (!r.ok)
            log(tr("read-only: another host holds control of the controller"),
                Event::Level::Warning);
        Q_EMIT controlChanged(hasControl_);
    });
}

void AppSession::requestedVoltage(int channel, device::Controller::Value<double> done) {
    device_.requestedVoltage(channel, std::move(done));
}

void AppSession::setVoltage(double volts) {
    if (!connected())
        return log(tr("not connected: %1 V not sent").arg(volts), Event::Level::Warning);
    if (runningExperiment(channel_))
        return log(tr("channel %1 is running an experiment: cancel it first").arg(channel_),
                   Event::Level::Warning);
    const int ch = channel_;
    device_.setVoltage(ch, volts, [this, ch, volts](const device::Reply& r) {
        if (r.ok)
            log(tr("channel %1 set to %2 V").arg(ch).arg(volts, 0, 'f', 3));
        else
            log(tr("channel %1: %2 V refused: %3").arg(ch).arg(volts, 0, 'f', 3).arg(r.error),
                Event::Level::Error);
    });
}

void AppSession::emergencyStop() {
    Q_EMIT emergencyStopRequested();
    cancelAll();
    for (auto& [ch, run] : coarseRuns_)
        run.stop = CoarseRun::Stop::EmergencyStop;
    device_.emergencyStop([this](const device::Reply& r) {
        log(r.ok ? tr("EMERGENCY STOP: every output ramped to 0 V")
                 : tr("emergency stop failed: %1").arg(r.error),
            r.ok ? Event::Level::Warning : Event::Level::Error);
    });
}

double AppSession::deviceSeconds() const {
    if (auto* sim = dynamic_cast<link::SimLink*>(client_.link()))
        return sim->deviceSeconds();
    return -1.0;
}

// --- channels and live data --------------------------------------------------------------

void AppSession::setChannel(int channel) {
    if (channel < 1 || channel > kChannels || channel == channel_)
        return;
    channel_ = channel;
    if (!liveChannels_.contains(channel)) {
        // The live stream follows the selection; extra channels the operator added stay.
        if (liveChannels_.size() <= 1)
            liveChannels_ = {channel};
        else
            liveChannels_.append(channel);
        restartStream();
    }
    Q_EMIT channelChanged(channel);
}

const device::ChannelStatus& AppSession::status(int channel) const {
    return status_[static_cast<std::size_t>(std::clamp(channel, 1, kChannels) - 1)];
}

const data::SampleBuffer& AppSession::buffer(int channel) const {
    return *buffers_[static_cast<std::size_t>(std::clamp(channel, 1, kChannels) - 1)];
}

void AppSession::setLiveChannels(QList<int> channels) {
    channels.erase(std::remove_if(channels.begin(), channels.end(),
                                  [](int c) { return c < 1 || c > kChannels; }),
                   channels.end());
    if (!channels.contains(channel_))
        channels.prepend(channel_);
    std::sort(channels.begin(), channels.end());
    channels.erase(std::unique(channels.begin(), channels.end()), channels.end());
    liveChannels_ = channels;
    restartStream();
}

QList<int> AppSession::liveChannels() const {
    return liveChannels_;
}

void AppSession::setLiveRateHz(double hz) {
    hz = std::clamp(hz, 1.0, 1000.0);
    if (hz == liveRateHz_)
        return;
    liveRateHz_ = hz;
    restartStream();
}

void AppSession::restartStream() {
    stream_.reset();
    if (!connected())
        return;
    QList<int> channels;
    for (int ch : liveChannels_)
        if (!runningExperiment(ch))
            channels << ch;
    if (channels.isEmpty())
        return;
    // While an experiment runs, the recorder's decimation is the experiment's.
    const int decimation =
        anyExperimentRunning()
            ? 0
            : std::max(1, static_cast<int>(std::lround(servoRateHz_ / liveRateHz_)));
    stream_ = std::make_unique<device::RecorderStream>(client_, channels, decimation);
    connect(stream_.get(), &device::RecorderStream::records, this, &AppSession::append);
    connect(stream_.get(), &device::RecorderStream::gap, this, [this](int ch, quint64 lost) {
        markGap(ch);
        log(tr("channel %1: the recorder lost %2 records (a gap in the trace)").arg(ch).arg(lost),
            Event::Level::Warning);
    });
    connect(stream_.get(), &device::RecorderStream::failed, this,
            [this](const QString& why) { log(why, Event::Level::Error); });
    QStringList streamed;
    for (int ch : channels)
        streamed << QString::number(ch);
    connect(stream_.get(), &device::RecorderStream::planChosen, this,
            [this, streamed = streamed.join(QStringLiteral(", "))](const QString& why) {
                const auto& plan = stream_->plan();
                liveRecorderLimited_ = plan.limited;
                liveRecorderPlan_ =
                    plan.limited ? why
                                 : tr("%1 records/s of channels %2, as asked")
                                       .arg(plan.recordRateHz > 0 ? plan.recordRateHz : liveRateHz_,
                                            0, 'f', 0)
                                       .arg(streamed);
                Q_EMIT liveRecorderPlanChanged(liveRecorderPlan_);
            });
    stream_->start();
}

void AppSession::markGap(int channel) {
    gapPending_[static_cast<std::size_t>(channel - 1)] = true;
}

void AppSession::append(int channel, const std::vector<device::Record>& batch) {
    if (channel < 1 || channel > kChannels || batch.empty())
        return;
    const auto i = static_cast<std::size_t>(channel - 1);
    data::SampleBuffer& buf = *buffers_[i];
    for (const device::Record& r : batch) {
        if (buf.end() > 0 && r.t < lastT_[i] - 1e-9) {
            // The device clock went back: the controller restarted. Its old trace would
            // be drawn over the new one; it goes, and the log says why.
            log(tr("channel %1: the controller restarted (its clock went back from %2 s to "
                   "%3 s); the trace starts again")
                    .arg(channel)
                    .arg(lastT_[i], 0, 'f', 2)
                    .arg(r.t, 0, 'f', 2),
                Event::Level::Warning);
            buf.clear();
            segment_[i] = 0;
            gapPending_[i] = false;
            Q_EMIT bufferReset(channel);
            // What it runs now is what it recalled at start (or nothing): read it back.
            if (settingsReadsPending_ == 0) {
                settingsReadReason_ = tr("after the restart");
                readDeviceSettings();
            }
        }
        if (gapPending_[i]) {
            gapPending_[i] = false;
            if (buf.end() > 0)
                ++segment_[i];
        }
        buf.append({r.t, r.volts, r.positionNm, segment_[i], static_cast<double>(r.counts)});
        lastT_[i] = r.t;
    }
    Q_EMIT samplesArrived(channel);
}

void AppSession::pollStatus() {
    if (!connected() || statusInFlight_)
        return;
    statusInFlight_ = true;
    device_.overview(kChannels,
                     [this](std::optional<std::vector<device::ChannelStatus>> v, const QString&) {
                         statusInFlight_ = false;
                         if (!v)
                             return;
                         std::copy(v->begin(), v->end(), status_.begin());
                         statusKnown_ = true;
                         Q_EMIT statusUpdated();
                     });
}

// --- session database -------------------------------------------------------------------

std::optional<ActiveModel> activeModelFrom(const store::CalibrationRecord& c) {
    ActiveModel a;
    a.label = c.values[QLatin1String("label")].toString();
    a.source = c.values[QLatin1String("source")].toString();
    a.model.num = data::doubles(c.values[QLatin1String("num")]);
    a.model.den = data::doubles(c.values[QLatin1String("den")]);
    a.model.delay = c.values[QLatin1String("delay_s")].toDouble();
    a.runId = c.runId;
    const QJsonValue fit = c.values[QLatin1String("fit_percent")];
    if (fit.isDouble())
        a.fitPercent = fit.toDouble();
    const QJsonValue r2 = c.values[QLatin1String("r2_percent")];
    if (r2.isDouble())
        a.r2Percent = r2.toDouble();
    else if (fit.isDouble())
        a.r2Percent = ident::r2PercentFromFit(a.fitPercent);
    if (a.model.den.empty() || a.model.num.empty())
        return std::nullopt;
    return a;
}

bool AppSession::setActiveModel(int channel, const ActiveModel& m, QString* error) {
    if (!store_) {
        if (error)
            *error = tr("no session is open: the model cannot be kept");
        return false;
    }
    store::CalibrationRecord c;
    c.channel = channel;
    c.runId = m.runId;
    c.kind = QStringLiteral("model");
    c.values = {{"label", m.label},
                {"source", m.source},
                {"num", data::jsonArray(m.model.num)},
                {"den", data::jsonArray(m.model.den)},
                {"delay_s", m.model.delay},
                {"fit_percent", data::jsonNumber(m.fitPercent)},
                {"r2_percent", data::jsonNumber(m.r2Percent)}};
    if (!store_->addCalibration(c)) {
        if (error)
            *error = store_->lastError();
        return false;
    }
    activeModels_[channel] = m;
    log(tr("channel %1 controls with %2 (%3): %4")
            .arg(channel)
            .arg(m.label, m.source, QString::fromStdString(m.model.toString())));
    Q_EMIT activeModelChanged(channel);
    return true;
}

std::optional<ActiveModel> AppSession::activeModel(int channel) const {
    if (const auto it = activeModels_.find(channel); it != activeModels_.end())
        return it->second;
    std::optional<ActiveModel> m;
    if (store_) {
        if (const auto c = store_->latestCalibration(channel, QStringLiteral("model")))
            m = activeModelFrom(*c);
    }
    activeModels_[channel] = m;
    return m;
}

void AppSession::applyPidGains(int channel, const control::PidGains& gains,
                               const control::ReferenceFilter& reference,
                               const QJsonObject& predicted, Applied done) {
    applyServoDesign(channel, ServoDesign{gains, reference, std::nullopt}, predicted,
                     std::move(done));
}

void AppSession::sendServoDesign(int channel, const ServoDesign& d, SentDesign done) {
    // Gains, then the path, then the inverse: each change is bumpless on the device.
    QPointer<AppSession> self(this);
    auto inverse = [self, channel, d, done] {
        if (!self)
            return;
        if (!d.inverseOn)
            return done(QString(), QString());
        auto state = [self, channel, d, done] {
            self->device_.setHysteresisState(
                channel, *d.inverseOn, [d, done](const device::Reply& r) {
                    if (!r.ok)
                        return done(*d.inverseOn ? tr("switching the PI inverse on")
                                                 : tr("switching the PI inverse off"),
                                    r.error);
                    done(QString(), QString());
                });
        };
        if (!*d.inverseOn)
            return state();
        // The form the design was made for, before the inverse joins the servo: the
        // feedforward form of every host design, or the cascade form a design read back
        // (and now put back by a failed Apply) ran in.
        const auto mode = d.inverseCascade ? control::HysteresisMode::Cascade
                                           : control::HysteresisMode::Feedforward;
        self->device_.setHysteresisMode(
            channel, mode, [self, d, done, state](const device::Reply& r) {
                if (!self)
                    return;
                if (!r.ok)
                    return done(d.inverseCascade ? tr("the inverse's cascade form")
                                                 : tr("the inverse's feedforward form"),
                                r.error);
                state();
            });
    };
    device_.setPidGains(
        channel, d.gains, [self, channel, d, done, inverse](const device::Reply& r) {
            if (!self)
                return;
            if (!r.ok)
                return done(tr("PID gains"), r.error);
            if (d.reference.empty())
                return self->device_.setReferenceState(
                    channel, false, [done, inverse](const device::Reply& off) {
                        if (!off.ok)
                            return done(tr("switching the reference path off"), off.error);
                        inverse();
                    });
            self->device_.setReferenceFilter(
                channel, d.reference, [self, channel, done, inverse](const device::Reply& f) {
                    if (!self)
                        return;
                    if (!f.ok)
                        return done(tr("reference path"), f.error);
                    self->device_.setReferenceState(
                        channel, true, [done, inverse](const device::Reply& on) {
                            if (!on.ok)
                                return done(tr("switching the reference path on"), on.error);
                            inverse();
                        });
                });
        });
}

void AppSession::applyServoDesign(int channel, const ServoDesign& design,
                                  const QJsonObject& predicted, Applied done) {
    if (!connected())
        return done(false, tr("not connected: the gains were not sent"), -1);
    const control::ReferenceFilter& reference = design.reference;
    if (const std::string why = control::validateReferenceFilter(reference); !why.empty()) {
        const QString text = tr("channel %1: reference path refused: %2")
                                 .arg(channel)
                                 .arg(QString::fromStdString(why));
        log(text, Event::Level::Error);
        return done(false, text, -1);
    }
    QPointer<AppSession> self(this);
    auto stored = [this, channel, design, predicted, done] {
        const control::PidGains& gains = design.gains;
        const control::ReferenceFilter& reference = design.reference;
        log(tr("channel %1 runs Kp %2, Ki %3, Kd %4, N %5, b %6, c %7")
                .arg(channel)
                .arg(gains.kp, 0, 'g', 5)
                .arg(gains.ki, 0, 'g', 5)
                .arg(gains.kd, 0, 'g', 5)
                .arg(gains.n, 0, 'g', 5)
                .arg(gains.b, 0, 'g', 3)
                .arg(gains.c, 0, 'g', 3) +
            (reference.empty() ? QString()
                               : tr("; reference path: %n impulse(s) over %1 s", nullptr,
                                    static_cast<int>(reference.impulses.size()))
                                     .arg(control::lastImpulseTime(reference), 0, 'f', 1)) +
            (design.inverseOn && *design.inverseOn ? tr("; through the PI inverse") : QString()));
        qint64 trialId = -1;
        QString why;
        if (store_) {
            store::EventRecord e;
            e.channel = channel;
            e.who = QStringLiteral("operator");
            e.what = QStringLiteral("pid-gains");
            e.detail = servoDesignJson(design);
            store_->logEvent(e);
            if (const auto id = store_->addPidTrial(appliedTrial(channel, design, predicted)))
                trialId = *id;
            else
                why = store_->lastError();
        }
        if (auto& known = deviceSettings_[static_cast<std::size_t>(channel - 1)]) {
            known->gains = gains;  // what the controller runs now (it answered every part)
            known->referenceOn = !reference.empty();
            if (design.inverseOn)
                known->hysteresisOn = *design.inverseOn;
        }
        setServoDesign(channel, design);
        Q_EMIT pidApplied(channel, design, trialId);
        done(true, why, trialId);
    };
    // Any part refused or read back otherwise: the previous design goes back, and the
    // answer names the part and says whether the restore worked.
    auto failed = [self, channel, done](const std::optional<ServoDesign>& previous,
                                        const QString& part, const QString& why) {
        if (!self)
            return;
        const QString text = tr("channel %1: %2 failed: %3").arg(channel).arg(part, why);
        if (!previous) {
            self->log(text, Event::Level::Error);
            return done(false, text, -1);
        }
        ServoDesign back = *previous;
        self->sendServoDesign(
            channel, back, [self, text, done](const QString& restorePart, const QString& err) {
                if (!self)
                    return;
                const QString full = restorePart.isEmpty()
                                         ? tr("%1; the previous design was restored").arg(text)
                                         : tr("%1; restoring the previous design failed too "
                                              "(%2: %3)")
                                               .arg(text, restorePart, err);
                self->log(full, Event::Level::Error);
                done(false, full, -1);
            });
    };
    // 1. What runs now, so that a failure can put it back.
    readDesign(channel, [self, channel, design, stored, failed, done](
                            std::optional<ServoDesign> previous, const QString& why) {
        if (!self)
            return;
        if (!previous) {
            const QString text =
                tr("channel %1: the design it runs could not be read (%2): nothing was sent")
                    .arg(channel)
                    .arg(why);
            self->log(text, Event::Level::Error);
            return done(false, text, -1);
        }
        if (!design.inverseOn)
            previous->inverseOn.reset();  // not part of this design: left alone both ways
        // 2. Send every part.
        self->sendServoDesign(
            channel, design,
            [self, channel, design, previous, stored, failed](const QString& part,
                                                              const QString& why) {
                if (!self)
                    return;
                if (!part.isEmpty())
                    return failed(previous, part, why);
                // 3. Read every part back.
                self->readDesign(channel, [design, previous, stored, failed](
                                              std::optional<ServoDesign> back, const QString& why) {
                    if (!back)
                        return failed(previous, tr("reading the design back"), why);
                    if (!control::samePidGains(back->gains, design.gains))
                        return failed(previous, tr("the gains' read-back"),
                                      tr("the device runs other gains than were sent"));
                    if (!control::sameReferenceFilter(back->reference, design.reference))
                        return failed(previous, tr("the reference path's read-back"),
                                      design.reference.empty()
                                          ? tr("the device still runs a reference path")
                                          : tr("the device runs another reference path "
                                               "than was sent"));
                    if (design.inverseOn && back->inverseOn != design.inverseOn)
                        return failed(previous, tr("the PI inverse's read-back"),
                                      *design.inverseOn ? tr("the inverse is not on")
                                                        : tr("the inverse is not off"));
                    if (design.inverseOn.value_or(false) && back->inverseCascade)
                        return failed(previous, tr("the PI inverse's read-back"),
                                      tr("the inverse runs in the cascade form, not the "
                                         "feedforward form the design is for"));
                    stored();
                });
            });
    });
}

std::optional<ServoDesign> AppSession::lastAppliedDesign(int channel) const {
    if (!store_)
        return std::nullopt;
    std::optional<ServoDesign> last;
    for (const store::PidTrialRecord& t : store_->pidTrials()) {
        if (t.channel != channel || !isAppliedTrial(t))
            continue;
        bool pathRead = true;
        ServoDesign d = trialDesign(t, &pathRead);
        if (pathRead)  // a path this build cannot read is not re-applied half
            last = d;
    }
    return last;
}

const std::optional<ServoDesign>& AppSession::servoDesign(int channel) const {
    static const std::optional<ServoDesign> none;
    if (channel < 1 || channel > kChannels)
        return none;
    return servoDesigns_[static_cast<std::size_t>(channel - 1)];
}

void AppSession::setServoDesign(int channel, const ServoDesign& design) {
    if (channel < 1 || channel > kChannels)
        return;
    servoDesigns_[static_cast<std::size_t>(channel - 1)] = design;
    Q_EMIT servoDesignChanged(channel);
}

void AppSession::readServoDesign(int channel, DesignRead done) {
    QPointer<AppSession> self(this);
    // What was read is what the channel runs: kept before the caller hears of it.
    readDesign(channel, [self, channel, done](std::optional<ServoDesign> d, const QString& why) {
        if (self && d)
            self->setServoDesign(channel, *d);
        done(d, why);
    });
}

void AppSession::readDesign(int channel, DesignRead done) {
    QPointer<AppSession> self(this);
    device_.channelSettings(channel, [self, channel, done](std::optional<device::ChannelSettings> s,
                                                           const QString& why) {
        if (!self)
            return;
        if (!s)
            return done(std::nullopt, why);
        ServoDesign d{
            s->gains, {}, s->hysteresisOn, s->hysteresisMode == control::HysteresisMode::Cascade};
        if (!s->referenceOn)
            return done(d, QString());
        self->device_.referenceFilter(channel, [d, done](std::optional<control::ReferenceFilter> f,
                                                         const QString& why) mutable {
            if (!f)
                return done(std::nullopt, why);
            d.reference = *f;
            done(d, QString());
        });
    });
}

bool AppSession::attachStore(std::unique_ptr<store::SessionStore> s, QString* error) {
    auto writer = s->createWriter();
    if (!writer) {
        if (error)
            *error = s->lastError();
        log(s->lastError(), Event::Level::Error);
        return false;
    }
    writer_.reset();
    store_ = std::move(s);
    writer_ = std::move(writer);
    activeModels_.clear();
    for (qint64 id : store_->recoveredRuns())
        log(tr("run %1 was interrupted (the program or the machine stopped during it); its data "
               "up to then is kept")
                .arg(id),
            Event::Level::Warning);
    log(tr("session %1").arg(QDir::toNativeSeparators(store_->path())));
    Q_EMIT sessionChanged(store_->path());
    Q_EMIT runsChanged();
    for (int ch = 1; ch <= kChannels; ++ch)
        Q_EMIT activeModelChanged(ch);
    return true;
}

bool AppSession::openSession(const QString& path, QString* error) {
    if (anyExperimentRunning()) {
        const QString why = tr("an experiment is running: the session cannot change now");
        if (error)
            *error = why;
        log(why, Event::Level::Warning);
        return false;
    }
    if (store_ && QFileInfo(store_->path()) == QFileInfo(path))
        return true;
    QDir().mkpath(QFileInfo(path).absolutePath());
    auto s = std::make_unique<store::SessionStore>();
    if (!s->open(path)) {
        if (error)
            *error = s->lastError();
        log(s->lastError(), Event::Level::Error);
        return false;
    }
    // The old writer must stop before its store closes (it holds the file's lock).
    experiments_.clear();
    writer_.reset();
    store_.reset();
    return attachStore(std::move(s), error);
}

bool AppSession::newSession(QString* error) {
    return openSession(store::SessionStore::defaultPath(), error);
}

QString AppSession::sessionPath() const {
    return store_ ? store_->path() : QString();
}

// --- experiments ------------------------------------------------------------------------

experiment::Experiment* AppSession::startExperiment(const QString& kind, int channel,
                                                    const experiment::ParameterValues& values,
                                                    QString* error) {
    auto refuse = [&](const QString& why) -> experiment::Experiment* {
        if (error)
            *error = why;
        log(why, Event::Level::Warning);
        return nullptr;
    };
    if (!connected())
        return refuse(tr("not connected: the %1 was not started").arg(experiment::kindTitle(kind)));
    if (runningExperiment(channel))
        return refuse(tr("channel %1 is already running a %2")
                          .arg(channel)
                          .arg(experiment::kindTitle(runningExperiment(channel)->kind())));
    if (!store_ && !newSession(error))
        return nullptr;
    QString why;
    auto e = experiment::createExperiment(kind, client_, channel, values, store_.get(), &why);
    if (!e)
        return refuse(why);
    why = e->validate();
    if (!why.isEmpty())
        return refuse(why);
    e->attachStore(store_.get(), writer_.get());
    experiment::Experiment* raw = e.get();
    connect(raw, &experiment::Experiment::recorded, this, &AppSession::append);
    connect(raw, &experiment::Experiment::finished, this, [this, raw] { onExperimentEnded(raw); });
    connect(raw, &experiment::Experiment::failed, this, [this, raw] { onExperimentEnded(raw); });
    // The previous experiment of this channel (ended) goes later: a page may still be
    // inside one of its signals.
    if (auto it = experiments_.find(channel); it != experiments_.end())
        it->second.release()->deleteLater();
    experiments_[channel] = std::move(e);
    log(tr("%1 on channel %2 started").arg(experiment::kindTitle(kind)).arg(channel));
    if (!raw->start()) {
        const QString reason = raw->failureReason();
        experiments_.erase(channel);
        return refuse(reason);
    }
    // This channel's records now come from the experiment alone: the device's recorder has
    // one cursor per connection, so a second reader would take half of them. The live
    // stream stops reading it before the experiment's first recorder command is sent
    // (start() has only queued the lock and the safe start).
    restartStream();
    Q_EMIT experimentStarted(raw);
    Q_EMIT runsChanged();
    return raw;
}

void AppSession::onExperimentEnded(experiment::Experiment* e) {
    using experiment::Status;
    const QString what = tr("%1 on channel %2 (run %3)")
                             .arg(experiment::kindTitle(e->kind()))
                             .arg(e->channel())
                             .arg(e->runId());
    if (e->status() == Status::Completed)
        log(tr("%1 completed").arg(what));
    else if (e->status() == Status::Cancelled)
        log(tr("%1 cancelled: the channel is at 0 V in open loop").arg(what),
            Event::Level::Warning);
    else
        log(tr("%1 failed: %2").arg(what, e->failureReason()), Event::Level::Error);
    for (const auto& w : e->warnings())
        log(tr("%1: %2").arg(what, w), Event::Level::Warning);
    // The experiment released the control lock and the recorder's rate: take both back.
    if (connected()) {
        hasControl_ = false;
        takeControl();
    }
    QTimer::singleShot(0, this, [this] { restartStream(); });
    // A closed-loop run that completed leaves its gains on the servo, the path switched off.
    if (e->status() == Status::Completed &&
        experiment::isKind(e->kind(), experiment::Kind::ClosedLoop)) {
        const QJsonObject g = e->result()[QLatin1String("gains")].toObject();
        ServoDesign d;
        d.gains.kp = g[QLatin1String("kp")].toDouble();
        d.gains.ki = g[QLatin1String("ki")].toDouble();
        d.gains.kd = g[QLatin1String("kd")].toDouble();
        d.gains.n = g[QLatin1String("n")].toDouble(d.gains.n);
        d.gains.b = g[QLatin1String("b")].toDouble(d.gains.b);
        d.gains.c = g[QLatin1String("c")].toDouble(d.gains.c);
        setServoDesign(e->channel(), d);
    }
    Q_EMIT experimentEnded(e);
    Q_EMIT runsChanged();
}

experiment::Experiment* AppSession::runningExperiment(int channel) const {
    const auto it = experiments_.find(channel);
    if (it == experiments_.end() || !it->second)
        return nullptr;
    return it->second->status() == experiment::Status::Running ? it->second.get() : nullptr;
}

bool AppSession::anyExperimentRunning() const {
    for (const auto& [ch, e] : experiments_)
        if (e && e->status() == experiment::Status::Running)
            return true;
    return false;
}

void AppSession::cancelAll() {
    for (auto& [ch, e] : experiments_)
        if (e)
            e->cancel();
}

// --- positioning --------------------------------------------------------------------------

namespace {
// Gives `done` a failed reply on the event loop, as the controller's host-side refusals do.
void refuseLater(QObject* context, const device::Controller::Done& done, const QString& why) {
    if (!done)
        return;
    device::Reply r;
    r.error = why;
    QTimer::singleShot(0, context, [done, r] { done(r); });
}
}  // namespace

void AppSession::moveTo(int channel, double nm, device::Controller::Done done) {
    QString why;
    if (!connected())
        why =
            tr("not connected: the move of channel %1 to %2 nm was not sent").arg(channel).arg(nm);
    else if (runningExperiment(channel))
        why = tr("channel %1 is running an experiment: cancel it first").arg(channel);
    if (!why.isEmpty()) {
        log(why, Event::Level::Warning);
        return refuseLater(this, done, why);
    }
    device_.moveTo(
        channel, nm,
        loggedReply(tr("channel %1 (%2): moving to %3 nm")
                        .arg(channel)
                        .arg(channelName(channel))
                        .arg(nm, 0, 'f', 1),
                    tr("channel %1: move to %2 nm refused: %3").arg(channel).arg(nm, 0, 'f', 1),
                    std::move(done)));
}

void AppSession::moveManipulator(int manipulator, const std::array<double, 3>& nm,
                                 device::Controller::Done done) {
    QString why;
    if (!connected())
        why = tr("not connected: the move of manipulator %1 was not sent").arg(manipulator);
    for (int ch = 3 * manipulator - 2; why.isEmpty() && ch <= 3 * manipulator; ++ch)
        if (ch >= 1 && ch <= kChannels && runningExperiment(ch))
            why = tr("channel %1 is running an experiment: cancel it first").arg(ch);
    if (!why.isEmpty()) {
        log(why, Event::Level::Warning);
        return refuseLater(this, done, why);
    }
    device_.moveManipulator(manipulator, nm, [this, manipulator, nm, done](const device::Reply& r) {
        const QString where = QStringLiteral("(%1, %2, %3)")
                                  .arg(nm[0], 0, 'f', 1)
                                  .arg(nm[1], 0, 'f', 1)
                                  .arg(nm[2], 0, 'f', 1);
        if (r.ok)
            log(tr("manipulator %1: moving to %2 nm").arg(manipulator).arg(where));
        else
            log(tr("manipulator %1: move to %2 nm refused: %3")
                    .arg(manipulator)
                    .arg(where, r.error),
                Event::Level::Error);
        if (done)
            done(r);
    });
}

void AppSession::stopMove(int channel, device::Controller::Done done) {
    device_.stopMove(channel, std::move(done));
}

void AppSession::setPositioning(int channel, const device::PositioningSettings& settings,
                                device::Controller::Done done) {
    device_.setPositioning(
        channel, settings,
        loggedReply({}, tr("channel %1: positioning settings refused: %2").arg(channel),
                    std::move(done), [this, channel, settings] {
                        if (auto& known = deviceSettings_[static_cast<std::size_t>(channel - 1)])
                            known->positioning = settings;
                    }));
}

void AppSession::saveToController(int reg, device::Controller::Done done) {
    device_.saveSettings(
        reg, loggedReply(tr("the controller saved its settings to register %1 (*SAV %1)").arg(reg),
                         tr("the controller did not save its settings: %1"), std::move(done)));
}

void AppSession::recallFromController(int reg, device::Controller::Done done) {
    device_.recallSettings(reg,
                           loggedReply(tr("the controller recalled register %1 (*RCL %1)").arg(reg),
                                       tr("the controller did not recall register %1: %2").arg(reg),
                                       std::move(done), [this] {
                                           settingsReadReason_ = tr("after the recall");
                                           readDeviceSettings();
                                       }));
}

const std::optional<device::ChannelSettings>& AppSession::deviceSettings(int channel) const {
    return deviceSettings_[static_cast<std::size_t>(std::clamp(channel, 1, kChannels) - 1)];
}

void AppSession::readDeviceSettings() {
    settingsReadsPending_ = kChannels;
    const quint64 generation = ++settingsReadGeneration_;
    for (int ch = 1; ch <= kChannels; ++ch) {
        device_.channelSettings(ch, [this, ch, generation](std::optional<device::ChannelSettings> s,
                                                           const QString&) {
            if (generation != settingsReadGeneration_)
                return;  // a newer read (a restart during the connection's) follows
            deviceSettings_[static_cast<std::size_t>(ch - 1)] = s;
            if (--settingsReadsPending_ > 0)
                return;
            // One line for the operator: which channels run a design, an inverse.
            QStringList designs, inverses;
            for (int c = 1; c <= kChannels; ++c) {
                const auto& known = deviceSettings_[static_cast<std::size_t>(c - 1)];
                if (known && known->hasDesign())
                    designs << QString::number(c);
                if (known && known->hysteresisOperators > 0)
                    inverses << QString::number(c);
            }
            log(designs.isEmpty() && inverses.isEmpty()
                    ? tr("controller settings read back %1: no channel runs a design")
                          .arg(settingsReadReason_)
                    : tr("controller settings read back %1: designs on channels %2; PI models on "
                         "channels %3")
                          .arg(settingsReadReason_,
                               designs.isEmpty() ? tr("none") : designs.join(QStringLiteral(", ")),
                               inverses.isEmpty() ? tr("none")
                                                  : inverses.join(QStringLiteral(", "))));
            Q_EMIT deviceSettingsRead();
        });
    }
}

// --- coarse axes ------------------------------------------------------------------------

void AppSession::coarseStep(int channel, qint64 steps, device::Controller::Done done) {
    if (!connected()) {
        const QString why = tr("not connected: the run of %1 steps on %2 was not sent")
                                .arg(steps)
                                .arg(coarseAxisName(channel));
        log(why, Event::Level::Warning);
        if (done) {
            device::Reply r;
            r.error = why;
            QTimer::singleShot(0, this, [done, r] { done(r); });
        }
        return;
    }
    device_.coarseStepAt(
        channel, steps,
        [this, channel, steps, done](std::optional<qint64> start, const QString& why) {
            device::Reply r;
            r.ok = start.has_value();
            r.error = why;
            if (!start) {
                log(tr("%1: the run of %2 steps was refused: %3")
                        .arg(coarseAxisName(channel))
                        .arg(steps)
                        .arg(why),
                    Event::Level::Error);
            } else {
                // A run that was going on is replaced: its steps end where this one starts.
                if (const auto old = coarseRuns_.find(channel); old != coarseRuns_.end()) {
                    const CoarseRun previous = old->second;
                    coarseRuns_.erase(old);
                    const qint64 made = previous.countKnown ? *start - previous.startCount : -1;
                    log(previous.countKnown
                            ? tr("%1: the run of %2 steps was replaced after %3 steps by a new one")
                                  .arg(coarseAxisName(channel))
                                  .arg(previous.steps)
                                  .arg(made)
                            : tr("%1: the run of %2 steps was replaced by a new one")
                                  .arg(coarseAxisName(channel))
                                  .arg(previous.steps));
                    Q_EMIT coarseRunEnded(channel, made == previous.steps);
                }
                if (steps != 0) {
                    CoarseRun run;
                    run.id = nextCoarseRun_++;
                    run.steps = steps;
                    run.startCount = *start;
                    coarseRuns_[channel] = run;
                    log(tr("%1: run of %2 steps started from count %3")
                            .arg(coarseAxisName(channel))
                            .arg(steps)
                            .arg(*start));
                    Q_EMIT coarseRunStarted(channel, steps);
                    coarseTimer_.start();
                }
            }
            if (done)
                done(r);
        });
}

void AppSession::coarseStop(int channel, device::Controller::Done done) {
    if (const auto it = coarseRuns_.find(channel); it != coarseRuns_.end())
        it->second.stop = CoarseRun::Stop::Operator;
    device_.coarseStop(channel, [this, channel, done](const device::Reply& r) {
        if (!r.ok)
            log(tr("%1: stop refused: %2").arg(coarseAxisName(channel)).arg(r.error),
                Event::Level::Error);
        else if (!coarseRunning(channel))
            log(tr("%1 stopped").arg(coarseAxisName(channel)));
        // A followed run's end is logged by pollCoarse, with its steps.
        if (done)
            done(r);
    });
}

void AppSession::coarseZero(int channel, device::Controller::Done done) {
    device_.coarseZero(
        channel,
        loggedReply({}, tr("%1: zeroing the count refused: %2").arg(coarseAxisName(channel)),
                    std::move(done), [this, channel] {
                        if (const auto it = coarseRuns_.find(channel); it != coarseRuns_.end())
                            it->second.countKnown = false;
                        log(tr("%1: step count zeroed").arg(coarseAxisName(channel)));
                    }));
}

void AppSession::setCoarseFrequency(int channel, double hz, device::Controller::Done done) {
    device_.setCoarseFrequency(channel, hz,
                               coarseDriveReply(channel, tr("%1 Hz").arg(hz), std::move(done)));
}

void AppSession::setCoarseAmplitude(int channel, double volts, device::Controller::Done done) {
    device_.setCoarseAmplitude(channel, volts,
                               coarseDriveReply(channel, tr("%1 V").arg(volts), std::move(done)));
}

device::Controller::Done AppSession::coarseDriveReply(int channel, const QString& drive,
                                                      device::Controller::Done done) {
    const QString axis = coarseAxisName(channel);
    return loggedReply(tr("%1 steps at %2").arg(axis, drive),
                       tr("%1: %2 refused: %3").arg(axis, drive), std::move(done));
}

device::Controller::Done AppSession::loggedReply(const QString& carried, const QString& refused,
                                                 device::Controller::Done done,
                                                 std::function<void()> onOk) {
    return [this, carried, refused, done = std::move(done),
            onOk = std::move(onOk)](const device::Reply& r) {
        if (r.ok) {
            if (!carried.isEmpty())
                log(carried);
            if (onOk)
                onOk();
        } else {
            log(refused.arg(r.error), Event::Level::Error);
        }
        if (done)
            done(r);
    };
}

void AppSession::coarseState(int channel, device::Controller::Value<device::CoarseState> done) {
    device_.coarseState(channel, std::move(done));
}

void AppSession::coarseCount(int channel, device::Controller::Value<qint64> done) {
    device_.coarseCount(channel, std::move(done));
}

void AppSession::coarseSettings(int channel,
                                device::Controller::Value<device::CoarseSettings> done) {
    device_.coarseSettings(channel, std::move(done));
}

void AppSession::simulatedCoarseTruePosition(int channel, device::Controller::Value<double> done) {
    device_.simulatedCoarseTruePosition(channel, std::move(done));
}

void AppSession::pollCoarse() {
    if (coarseRuns_.empty()) {
        coarseTimer_.stop();
        return;
    }
    for (auto& [channel, run] : coarseRuns_) {
        if (run.inFlight)
            continue;
        run.inFlight = true;
        const int ch = channel;
        const quint64 id = run.id;
        auto current = [this, ch, id]() -> CoarseRun* {
            const auto it = coarseRuns_.find(ch);
            return it != coarseRuns_.end() && it->second.id == id ? &it->second : nullptr;
        };
        device_.coarseState(
            ch, [this, ch, id, current](std::optional<device::CoarseState> st, const QString&) {
                CoarseRun* r = current();
                if (!r)
                    return;  // replaced, or the link went away meanwhile
                if (!st || st->moving) {
                    r->inFlight = false;  // a failed poll is tried again next time
                    return;
                }
                device_.coarseCount(
                    ch, [this, ch, id, current](std::optional<qint64> count, const QString&) {
                        CoarseRun* again = current();
                        if (!again)
                            return;
                        if (!count) {
                            again->inFlight = false;
                            return;
                        }
                        endCoarseRun(ch, id, *count);
                    });
            });
    }
}

void AppSession::endCoarseRun(int channel, quint64 id, qint64 count) {
    const auto it = coarseRuns_.find(channel);
    if (it == coarseRuns_.end() || it->second.id != id)
        return;
    const CoarseRun run = it->second;
    coarseRuns_.erase(it);
    if (coarseRuns_.empty())
        coarseTimer_.stop();
    const QString axis = coarseAxisName(channel);
    const qint64 made = run.countKnown ? count - run.startCount : -1;
    const bool complete = run.countKnown && made == run.steps;
    if (complete) {
        log(tr("%1: run of %2 steps done, count %3").arg(axis).arg(run.steps).arg(count));
    } else {
        QString why;
        switch (run.stop) {
            case CoarseRun::Stop::Operator:
                why = tr("stopped by the operator");
                break;
            case CoarseRun::Stop::EmergencyStop:
                why = tr("emergency stop");
                break;
            case CoarseRun::Stop::None:
                why = tr("stopped by the controller: E-stop, watchdog, *RST or another host");
                break;
        }
        if (run.countKnown)
            log(tr("%1: run of %2 steps stopped after %3 (%4), count %5")
                    .arg(axis)
                    .arg(run.steps)
                    .arg(made)
                    .arg(why)
                    .arg(count),
                run.stop == CoarseRun::Stop::Operator ? Event::Level::Info : Event::Level::Warning);
        else
            log(tr("%1: run of %2 steps stopped (%3), count %4")
                    .arg(axis)
                    .arg(run.steps)
                    .arg(why)
                    .arg(count),
                run.stop == CoarseRun::Stop::Operator ? Event::Level::Info : Event::Level::Warning);
    }
    Q_EMIT coarseRunEnded(channel, complete);
}

// --- event log --------------------------------------------------------------------------

void AppSession::log(const QString& text, Event::Level level) {
    Event e{QDateTime::currentDateTime(), text, level};
    events_.push_back(e);
    if (events_.size() > 5000)
        events_.erase(events_.begin(), events_.begin() + 1000);
    Q_EMIT eventLogged(e);
}

}  // namespace piezo::session
