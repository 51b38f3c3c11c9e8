#include "session/positioner.h"

#include "protocol/contract.h"
#include "session/app_session.h"
#include "store/session_store.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace piezo::session {

namespace {
// How often a running go-to asks the controller whether its stage has arrived.
constexpr int kGoToPollMs = 100;
// An intermediate stage (the retract, X/Y) may go on when its trajectory has ended and
// the axis is this close: the next stage need not wait out the last nanometres' creep.
constexpr double kStageToleranceNm = 20.0;
// Polls (of kGoToPollMs) with an axis off target, its move over, its output at a rail:
// the target is out of reach (the controller's event 205 says the same after 1 s).
constexpr int kRailPolls = 15;
constexpr double kRailVolts = 0.05;
// Park with Z low (retracted from the sample) and X/Y mid-stroke; Work mid-stroke: the
// paper's stacks travel about 17 um over 0-150 V and rest near 0.8 um at 0 V.
constexpr std::array<double, 3> kParkNm{8000.0, 8000.0, 2000.0};
constexpr std::array<double, 3> kWorkNm{8000.0, 8000.0, 8000.0};

const char* const kAxes[3] = {"X", "Y", "Z"};

// "1 (M1 X)": how the messages name a channel.
QString axisName(int channel) {
    return QStringLiteral("%1 (%2)").arg(channel).arg(channelName(channel));
}

QString nmText(double nm) {
    return QString::number(nm, 'f', 1);
}
}  // namespace

QString loopModeName(LoopMode mode) {
    switch (mode) {
        case LoopMode::Closed:
            return QObject::tr("closed");
        case LoopMode::Inverse:
            return QObject::tr("open, PI inverse");
        case LoopMode::Open:
            break;
    }
    return QObject::tr("open");
}

Positioner::Positioner(AppSession& session, QObject* parent) : QObject(parent), session_(session) {
    goToTimer_.setInterval(kGoToPollMs);
    connect(&goToTimer_, &QTimer::timeout, this, &Positioner::pollGoTo);
    connect(&session_, &AppSession::stateChanged, this, [this] {
        if (session_.connected())
            return;
        targets_.clear();
        for (int m = 1; m <= kManipulators; ++m)
            if (goToRunning(m))
                endGoTo(m, false, tr("the link to the controller was lost"));
    });
    connect(&session_, &AppSession::emergencyStopRequested, this, [this] {
        targets_.clear();
        for (int m = 1; m <= kManipulators; ++m)
            if (goToRunning(m))
                endGoTo(m, false, tr("emergency stop: every output ramps to 0 V"));
    });
    connect(&session_, &AppSession::deviceSettingsRead, this, [this] {
        // At connection, after a restart or a recall: what the controller runs now.
        targets_.clear();
        for (int ch = 1; ch <= AppSession::kChannels; ++ch)
            if (const auto& s = session_.deviceSettings(ch))
                inverseOn_[ch] = s->hysteresisOn;
    });
    connect(&session_, &AppSession::statusUpdated, this, [this] {
        // A target sent from here means nothing once the loop is open or an experiment
        // moves the setpoint.
        for (auto it = targets_.begin(); it != targets_.end();) {
            const auto& s = session_.status(it->first);
            if (!s.closedLoop || session_.runningExperiment(it->first))
                it = targets_.erase(it);
            else
                ++it;
        }
    });
}

Positioner::~Positioner() = default;

// --- checks and moves -------------------------------------------------------------------

QString Positioner::checkMove(int channel, double nm) const {
    const QString axis = axisName(channel);
    if (channel < 1 || channel > AppSession::kChannels)
        return tr("there is no channel %1").arg(channel);
    if (!session_.connected())
        return tr("not connected: channel %1 was not moved").arg(axis);
    if (!std::isfinite(nm))
        return tr("channel %1: the target is not a number").arg(axis);
    if (session_.runningExperiment(channel))
        return tr("channel %1 is running an experiment: cancel it first").arg(axis);
    if (session_.statusKnown() && !session_.status(channel).closedLoop) {
        const auto& s = session_.deviceSettings(channel);
        QString offer;
        if (s && s->hasDesign())
            offer = tr("close it (Loop: closed) to move with the design the controller runs");
        else if (s && s->hysteresisOperators > 0)
            offer =
                tr("no design is applied (Tune PID); the PI model's inverse can position "
                   "it open loop (Loop: open, PI inverse)");
        else
            offer =
                tr("no design is applied (Tune PID) and no PI model is on the controller "
                   "(Verify)");
        return tr("channel %1: the loop is open: %2").arg(axis, offer);
    }
    if (const auto lim = limits(channel)) {
        if (nm < lim->first)
            return tr("channel %1: %2 nm is below the soft limit %3 nm")
                .arg(axis, nmText(nm), nmText(lim->first));
        if (nm > lim->second)
            return tr("channel %1: %2 nm is above the soft limit %3 nm")
                .arg(axis, nmText(nm), nmText(lim->second));
    }
    return {};
}

bool Positioner::moveAxis(int channel, double nm, QString* why) {
    if (QString refusal = checkMove(channel, nm); !refusal.isEmpty()) {
        if (why)
            *why = refusal;
        return false;
    }
    targets_[channel] = nm;
    session_.moveTo(channel, nm, [this, channel](const device::Reply& r) {
        if (!r.ok)
            forgetTargets(channel);
    });
    return true;
}

bool Positioner::moveManipulator(int manipulator, const std::array<double, 3>& nm, QString* why,
                                 device::Controller::Done done) {
    if (manipulator < 1 || manipulator > kManipulators) {
        if (why)
            *why = tr("there is no manipulator %1").arg(manipulator);
        return false;
    }
    for (int a = 0; a < 3; ++a)
        if (QString refusal = checkMove(channelOf(manipulator, a), nm[a]); !refusal.isEmpty()) {
            if (why)
                *why = refusal;
            return false;
        }
    for (int a = 0; a < 3; ++a)
        targets_[channelOf(manipulator, a)] = nm[a];
    session_.moveManipulator(manipulator, nm, [this, manipulator, done](const device::Reply& r) {
        if (!r.ok)
            for (int a = 0; a < 3; ++a)
                forgetTargets(channelOf(manipulator, a));
        if (done)
            done(r);
    });
    return true;
}

bool Positioner::positionOpenLoop(int channel, double nm, QString* why) {
    const QString axis = axisName(channel);
    QString refusal;
    if (!session_.connected())
        refusal = tr("not connected: channel %1 was not moved").arg(axis);
    else if (!std::isfinite(nm))
        refusal = tr("channel %1: the target is not a number").arg(axis);
    else if (session_.runningExperiment(channel))
        refusal = tr("channel %1 is running an experiment: cancel it first").arg(axis);
    else if (loopMode(channel) != LoopMode::Inverse)
        refusal = tr("channel %1 is not in open loop through the PI inverse").arg(axis);
    else if (const auto lim = limits(channel); lim && (nm < lim->first || nm > lim->second))
        refusal = tr("channel %1: %2 nm is beyond the soft limits %3 .. %4 nm")
                      .arg(axis, nmText(nm), nmText(lim->first), nmText(lim->second));
    if (!refusal.isEmpty()) {
        if (why)
            *why = refusal;
        return false;
    }
    session_.controller().setPositionNm(channel, nm, [this, axis, nm](const device::Reply& r) {
        if (r.ok)
            session_.log(
                tr("channel %1: open loop through the PI inverse to %2 nm").arg(axis, nmText(nm)));
        else
            session_.log(tr("channel %1: open-loop position %2 nm refused: %3")
                             .arg(axis, nmText(nm), r.error),
                         Event::Level::Error);
    });
    return true;
}

double Positioner::target(int channel) const {
    return commandedTarget(channel).value_or(session_.status(channel).setpointNm);
}

std::optional<double> Positioner::commandedTarget(int channel) const {
    if (const auto it = targets_.find(channel); it != targets_.end())
        return it->second;
    return std::nullopt;
}

bool Positioner::jog(int channel, double deltaNm, bool autoRepeat, QString* why) {
    const double base = target(channel);
    // The trajectory's lag behind the target, as last reported: an auto-repeated key
    // waits until the axis has nearly caught up (a stale report only makes it wait more).
    if (autoRepeat && targets_.count(channel) &&
        std::abs(base - session_.status(channel).setpointNm) > std::abs(deltaNm) + 1e-9)
        return true;
    return moveAxis(channel, base + deltaNm, why);
}

void Positioner::stop(int manipulator) {
    if (goToRunning(manipulator))
        endGoTo(manipulator, false, tr("stopped by the operator"));
    if (!session_.connected())
        return;
    session_.controller().stopManipulator(manipulator, [this, manipulator](const device::Reply& r) {
        if (!r.ok) {
            session_.log(tr("manipulator %1: stop refused: %2").arg(manipulator).arg(r.error),
                         Event::Level::Error);
            return;
        }
        session_.log(tr("manipulator %1 stopped").arg(manipulator));
        // Each axis decelerates to a stop point: that is its target now.
        for (int a = 0; a < 3; ++a) {
            const int ch = channelOf(manipulator, a);
            forgetTargets(ch);
            session_.controller().moveState(
                ch, [this, ch](std::optional<device::MoveState> st, const QString&) {
                    if (st && session_.status(ch).closedLoop)
                        targets_[ch] = st->targetNm;
                });
        }
    });
}

void Positioner::forgetTargets(int channel) {
    targets_.erase(channel);
}

// --- the loop ---------------------------------------------------------------------------

LoopMode Positioner::loopMode(int channel) const {
    if (session_.status(channel).closedLoop)
        return LoopMode::Closed;
    const auto it = inverseOn_.find(channel);
    return it != inverseOn_.end() && it->second ? LoopMode::Inverse : LoopMode::Open;
}

QString Positioner::checkLoopMode(int channel, LoopMode mode) const {
    const QString axis = axisName(channel);
    if (!session_.connected())
        return tr("not connected");
    if (session_.runningExperiment(channel))
        return tr("channel %1 is running an experiment: cancel it first").arg(axis);
    const auto& s = session_.deviceSettings(channel);
    if (mode == LoopMode::Closed && !(s && s->hasDesign()))
        return tr("channel %1 runs no design: apply one on Tune PID before closing its loop")
            .arg(axis);
    if (mode == LoopMode::Inverse && !(s && s->hysteresisOperators > 0))
        return tr("channel %1 holds no PI model: fit one on Verify before positioning through "
                  "its inverse")
            .arg(axis);
    return {};
}

bool Positioner::setLoopMode(int channel, LoopMode mode, QString* why) {
    if (QString refusal = checkLoopMode(channel, mode); !refusal.isEmpty()) {
        if (why)
            *why = refusal;
        return false;
    }
    forgetTargets(channel);
    auto& ctl = session_.controller();
    const QString axis = axisName(channel);
    auto logged = [this, channel, axis, mode](const device::Reply& r) {
        if (r.ok)
            session_.log(tr("channel %1: loop %2").arg(axis, loopModeName(mode)));
        else
            session_.log(
                tr("channel %1: loop %2 refused: %3").arg(axis, loopModeName(mode), r.error),
                Event::Level::Error);
        Q_EMIT loopModeChanged(channel);
    };
    if (mode == LoopMode::Closed) {
        ctl.setServo(channel, true, logged);
        return true;
    }
    const bool inverse = mode == LoopMode::Inverse;
    ctl.setServo(channel, false, [this, channel, inverse, logged](const device::Reply& r) {
        if (!r.ok)
            return logged(r);
        session_.controller().setHysteresisState(
            channel, inverse, [this, channel, inverse, logged](const device::Reply& h) {
                if (h.ok)
                    inverseOn_[channel] = inverse;
                logged(h);
            });
    });
    return true;
}

// --- soft limits ------------------------------------------------------------------------

std::optional<std::pair<double, double>> Positioner::limits(int channel) const {
    const auto& s = session_.deviceSettings(channel);
    if (!s)
        return std::nullopt;
    return std::make_pair(s->positioning.limitMinNm, s->positioning.limitMaxNm);
}

bool Positioner::setLimits(int channel, double minNm, double maxNm, QString* why) {
    const QString axis = axisName(channel);
    QString refusal;
    const auto& s = session_.deviceSettings(channel);
    if (!session_.connected())
        refusal = tr("not connected: the limits of channel %1 were not sent").arg(axis);
    else if (!std::isfinite(minNm) || !std::isfinite(maxNm) || !(minNm < maxNm))
        refusal = tr("channel %1: the lower limit (%2 nm) must be below the upper (%3 nm)")
                      .arg(axis, nmText(minNm), nmText(maxNm));
    else if (!s)
        refusal = tr("channel %1: the controller's settings are not read yet").arg(axis);
    if (!refusal.isEmpty()) {
        if (why)
            *why = refusal;
        return false;
    }
    device::PositioningSettings p = s->positioning;
    p.limitMinNm = minNm;
    p.limitMaxNm = maxNm;
    session_.setPositioning(channel, p, [this, axis, minNm, maxNm](const device::Reply& r) {
        if (r.ok)
            session_.log(
                tr("channel %1: soft limits %2 .. %3 nm").arg(axis, nmText(minNm), nmText(maxNm)));
    });
    return true;
}

// --- named positions --------------------------------------------------------------------

std::vector<store::PositionRecord> Positioner::positions(int manipulator) {
    store::SessionStore* st = session_.store();
    if (!st)
        return {};
    std::vector<store::PositionRecord> list = st->positions(manipulator);
    if (list.empty() && st->isOwner()) {
        // Named in the window's language when they are first stored.
        for (const auto& [name, nm] :
             {std::pair{tr("Park"), kParkNm}, std::pair{tr("Work"), kWorkNm}}) {
            store::PositionRecord p;
            p.manipulator = manipulator;
            p.name = name;
            p.xNm = nm[0];
            p.yNm = nm[1];
            p.zNm = nm[2];
            st->savePosition(p);
        }
        list = st->positions(manipulator);
    }
    return list;
}

bool Positioner::savePosition(const store::PositionRecord& p, QString* why) {
    store::SessionStore* st = session_.store();
    if (!st || !st->savePosition(p)) {
        if (why)
            *why = st ? st->lastError() : tr("no session is open");
        return false;
    }
    session_.log(tr("manipulator %1: position '%2' stored at (%3, %4, %5) nm")
                     .arg(p.manipulator)
                     .arg(p.name, nmText(p.xNm), nmText(p.yNm), nmText(p.zNm)));
    Q_EMIT positionsChanged(p.manipulator);
    return true;
}

bool Positioner::saveCurrentAs(int manipulator, const QString& name, QString* why) {
    if (!session_.connected() || !session_.statusKnown()) {
        if (why)
            *why = tr("not connected: there is no present position to store");
        return false;
    }
    store::PositionRecord p;
    p.manipulator = manipulator;
    p.name = name.trimmed();
    double* xyz[3] = {&p.xNm, &p.yNm, &p.zNm};
    for (int a = 0; a < 3; ++a) {
        // Where the loop holds the axis (noise-free), else where it was measured.
        const auto& s = session_.status(channelOf(manipulator, a));
        *xyz[a] = s.closedLoop ? target(channelOf(manipulator, a)) : s.positionNm;
    }
    return savePosition(p, why);
}

bool Positioner::changePosition(qint64 id, const std::function<bool(store::SessionStore&)>& change,
                                QString* why) {
    store::SessionStore* st = session_.store();
    int manipulator = 0;  // whose list changes (read before the row goes)
    if (st)
        for (const auto& p : st->positions())
            if (p.id == id)
                manipulator = p.manipulator;
    if (!st || !change(*st)) {
        if (why)
            *why = st ? st->lastError() : tr("no session is open");
        return false;
    }
    Q_EMIT positionsChanged(manipulator);
    return true;
}

bool Positioner::renamePosition(qint64 id, const QString& name, QString* why) {
    return changePosition(
        id, [id, &name](store::SessionStore& st) { return st.renamePosition(id, name); }, why);
}

bool Positioner::deletePosition(qint64 id, QString* why) {
    return changePosition(
        id, [id](store::SessionStore& st) { return st.deletePosition(id); }, why);
}

// --- go to ------------------------------------------------------------------------------

std::vector<GoToStage> Positioner::goToPlan(int manipulator,
                                            const std::array<double, 3>& target) const {
    std::vector<GoToStage> stages;
    const int zChannel = channelOf(manipulator, 2);
    const double z = this->target(zChannel);
    double retracted = z - std::max(0.0, retractNm_);
    if (const auto lim = limits(zChannel))
        retracted = std::max(retracted, lim->first);
    // Never "retract" towards the sample: a target Z below the retracted height is
    // reached on the way.
    retracted = std::min(retracted, z);
    if (retracted < z - 1e-6) {
        GoToStage s;
        s.text = tr("retract Z to %1 nm").arg(nmText(retracted));
        s.targets = {std::nullopt, std::nullopt, retracted};
        s.retract = true;
        stages.push_back(s);
    }
    GoToStage xy;
    xy.text = tr("X, Y to (%1, %2) nm, Z held at %3 nm")
                  .arg(nmText(target[0]), nmText(target[1]), nmText(retracted));
    xy.targets = {target[0], target[1], retracted};
    xy.judged = {true, true, false};
    stages.push_back(xy);
    if (std::abs(target[2] - retracted) > 1e-6) {
        GoToStage s;
        s.text = tr("Z to %1 nm").arg(nmText(target[2]));
        s.targets = {std::nullopt, std::nullopt, target[2]};
        stages.push_back(s);
    }
    return stages;
}

bool Positioner::goTo(int manipulator, const std::array<double, 3>& target, QString* why) {
    auto refuse = [why](const QString& text) {
        if (why)
            *why = text;
        return false;
    };
    if (manipulator < 1 || manipulator > kManipulators)
        return refuse(tr("there is no manipulator %1").arg(manipulator));
    if (goToRunning(manipulator))
        return refuse(
            tr("manipulator %1 is already going to a position: stop it first").arg(manipulator));
    GoTo g;
    g.stages = goToPlan(manipulator, target);
    for (const GoToStage& s : g.stages)
        for (int a = 0; a < 3; ++a)
            if (s.targets[a])
                if (QString r = checkMove(channelOf(manipulator, a), *s.targets[a]); !r.isEmpty())
                    return refuse(r);
    g.id = nextGoTo_++;
    goTos_[manipulator] = g;
    QStringList plan;
    for (const GoToStage& s : g.stages)
        plan << s.text;
    session_.log(tr("manipulator %1: going to (%2, %3, %4) nm: %5")
                     .arg(manipulator)
                     .arg(nmText(target[0]), nmText(target[1]), nmText(target[2]),
                          plan.join(QStringLiteral(", then "))));
    startStage(manipulator);
    goToTimer_.start();
    return true;
}

bool Positioner::goToRunning(int manipulator) const {
    return goTos_.count(manipulator) > 0;
}

void Positioner::startStage(int manipulator) {
    GoTo& g = goTos_.at(manipulator);
    const GoToStage& s = g.stages[g.stage];
    const quint64 id = g.id;
    const int stageNumber = static_cast<int>(g.stage) + 1;
    Q_EMIT goToStageStarted(manipulator, stageNumber, static_cast<int>(g.stages.size()), s.text);
    g.moveInFlight = true;
    g.railPolls = 0;
    auto answered = [this, manipulator, id, stageNumber](const device::Reply& r) {
        const auto it = goTos_.find(manipulator);
        if (it == goTos_.end() || it->second.id != id)
            return;
        it->second.moveInFlight = false;
        if (!r.ok)
            endGoTo(manipulator, false,
                    tr("stage %1 was refused by the controller: %2").arg(stageNumber).arg(r.error));
    };
    QString why;
    bool sent = false;
    if (s.targets[0] && s.targets[1] && s.targets[2]) {
        sent = moveManipulator(manipulator, {*s.targets[0], *s.targets[1], *s.targets[2]}, &why,
                               answered);
    } else {
        for (int a = 0; a < 3; ++a) {
            if (!s.targets[a])
                continue;
            const int ch = channelOf(manipulator, a);
            if (QString r = checkMove(ch, *s.targets[a]); !r.isEmpty()) {
                why = r;
                break;
            }
            targets_[ch] = *s.targets[a];
            session_.moveTo(ch, *s.targets[a], [this, ch, answered](const device::Reply& r) {
                if (!r.ok)
                    forgetTargets(ch);
                answered(r);
            });
            sent = true;
        }
    }
    if (!sent)
        endGoTo(manipulator, false, tr("stage %1 was refused: %2").arg(stageNumber).arg(why));
}

void Positioner::pollGoTo() {
    if (goTos_.empty()) {
        goToTimer_.stop();
        return;
    }
    for (auto& [m, g] : goTos_) {
        if (g.moveInFlight || g.queryInFlight)
            continue;
        const GoToStage& stage = g.stages[g.stage];
        const bool last = g.stage + 1 == g.stages.size();
        const int manipulator = m;
        const quint64 id = g.id;
        // One answer per moving axis; the stage is judged when all are in.
        struct Tally {
            int pending = 0;
            bool arrived = true;
            bool atRail = false;
            QString open;
        };
        auto tally = std::make_shared<Tally>();
        g.queryInFlight = true;
        const bool retract = stage.retract;
        for (int a = 0; a < 3; ++a) {
            if (!stage.targets[a] || !stage.judged[a])
                continue;
            ++tally->pending;
            const int ch = channelOf(m, a);
            const double goal = *stage.targets[a];
            session_.controller().moveState(ch, [this, manipulator, id, ch, goal, last, retract,
                                                 tally](std::optional<device::MoveState> st,
                                                        const QString& error) {
                const auto it = goTos_.find(manipulator);
                if (it == goTos_.end() || it->second.id != id)
                    return;
                const auto& status = session_.status(ch);
                if (!st) {
                    tally->arrived = false;
                    tally->open = error;
                } else {
                    const bool atZeroVolts = status.volts <= kRailVolts;
                    const bool close =
                        st->onTarget ||
                        (!last && std::abs(st->positionNm - goal) <= kStageToleranceNm) ||
                        (retract && atZeroVolts);
                    if (st->moving || !close)
                        tally->arrived = false;
                    if (!st->moving && !close &&
                        (atZeroVolts || status.volts >= protocol::kVoltMax - kRailVolts))
                        tally->atRail = true;
                    if (!status.closedLoop && session_.statusKnown())
                        tally->open =
                            tr("the loop of channel %1 (%2) opened").arg(ch).arg(channelName(ch));
                }
                if (--tally->pending > 0)
                    return;
                GoTo& g = it->second;
                g.queryInFlight = false;
                if (!tally->open.isEmpty())
                    return endGoTo(manipulator, false, tally->open);
                g.railPolls = tally->atRail ? g.railPolls + 1 : 0;
                if (g.railPolls >= kRailPolls)
                    return endGoTo(manipulator, false,
                                   tr("stage %1 is out of reach: an output sits at 0 V or 150 V "
                                      "off target")
                                       .arg(g.stage + 1));
                if (!tally->arrived)
                    return;
                if (++g.stage < g.stages.size())
                    return startStage(manipulator);
                endGoTo(manipulator, true, tr("arrived"));
            });
        }
    }
}

void Positioner::endGoTo(int manipulator, bool arrived, const QString& text) {
    if (goTos_.erase(manipulator) == 0)
        return;
    const QString line = tr("manipulator %1: go-to %2: %3; where it is: %4")
                             .arg(manipulator)
                             .arg(arrived ? tr("done") : tr("ended"), text, whereText(manipulator));
    session_.log(line, arrived ? Event::Level::Info : Event::Level::Warning);
    Q_EMIT goToEnded(manipulator, arrived, line);
}

QString Positioner::whereText(int manipulator) const {
    QStringList parts;
    for (int a = 0; a < 3; ++a) {
        const auto& s = session_.status(channelOf(manipulator, a));
        parts << QStringLiteral("%1 %2 nm (%3 V)")
                     .arg(QString::fromLatin1(kAxes[a]), nmText(s.positionNm))
                     .arg(s.volts, 0, 'f', 2);
    }
    return parts.join(QStringLiteral(", "));
}

}  // namespace piezo::session
