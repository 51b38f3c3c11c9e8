// Closed-loop test (paper section IV-C): the device's servo loop runs the gains and the
// reference; core/control simulates the same loop on a model; both are measured alike.
#include "control/tuning.h"

#include "data/json_number.h"
#include "experiment/kinds.h"
#include "experiment/number_text.h"
#include "experiment/procedures.h"
#include "store/session_store.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace piezo::experiment {

using detail::finite;
using detail::numberText;

namespace {
// The one table of a step's figures in JSON: the key, the field, and whether it is a
// position (counts in StepMetrics, nm in JSON). The operator's units: nm for positions,
// counts x s for the integrals (the PID's own units), DAC codes for the input.
struct StepFigure {
    const char* key;
    double control::StepMetrics::*field;
    bool position;
};
constexpr StepFigure kStepFigures[] = {
    {"rise_time_s", &control::StepMetrics::riseTime, false},
    {"overshoot_percent", &control::StepMetrics::overshootPercent, false},
    {"undershoot_percent", &control::StepMetrics::undershootPercent, false},
    {"settling_time_s", &control::StepMetrics::settlingTime, false},
    {"steady_state_error_nm", &control::StepMetrics::steadyStateError, true},
    {"iae", &control::StepMetrics::iae, false},
    {"ise", &control::StepMetrics::ise, false},
    {"itae", &control::StepMetrics::itae, false},
    {"peak_u", &control::StepMetrics::peakU, false},
    {"time_in_saturation_s", &control::StepMetrics::timeInSaturation, false},
    {"time_at_upper_limit_s", &control::StepMetrics::timeAtUpperLimit, false},
    {"time_at_lower_limit_s", &control::StepMetrics::timeAtLowerLimit, false},
    {"saturation_start_s", &control::StepMetrics::saturationStart, false},
    {"saturation_end_s", &control::StepMetrics::saturationEnd, false},
};
}  // namespace

QJsonObject stepMetricsJson(const control::StepMetrics& m, double nmPerCount) {
    QJsonObject o;
    for (const StepFigure& f : kStepFigures)
        o.insert(QLatin1String(f.key),
                 piezo::data::jsonNumber(m.*f.field * (f.position ? nmPerCount : 1.0)));
    return o;
}

control::StepMetrics stepMetricsFromJson(const QJsonObject& o, double nmPerCount) {
    control::StepMetrics m;
    for (const StepFigure& f : kStepFigures) {
        const QJsonValue v = o[QLatin1String(f.key)];
        m.*f.field = v.isDouble() ? v.toDouble() / (f.position ? nmPerCount : 1.0)
                                  : std::numeric_limits<double>::quiet_NaN();
    }
    // Durations a result does not give (null, or a run stored before they were kept) are
    // none: no saturation.
    for (double* d : {&m.timeInSaturation, &m.timeAtUpperLimit, &m.timeAtLowerLimit})
        *d = std::isfinite(*d) ? std::max(0.0, *d) : 0.0;
    return m;
}

ident::TransferFunction paperClosedLoopModel() {
    ident::TransferFunction g = control::paperModel();
    const double k = 1.3 / g.dcGain();  // eq. (1)'s 1.32267 -> eq. (2)'s 1.3
    for (double& b : g.num)
        b *= k;
    return g;
}

QJsonObject referencePathJson(const control::ReferenceFilter& f) {
    if (f.empty())
        return {};
    QJsonArray impulses;
    for (const control::ShaperImpulse& i : f.impulses)
        impulses.append(QJsonArray{i.time, i.amplitude});
    return {
        {"setpoint_filter", QString::fromStdString(control::referenceFilterText(f.setpoint))},
        {"feedforward_filter", QString::fromStdString(control::referenceFilterText(f.feedforward))},
        {"impulses", impulses}};
}

std::optional<control::ReferenceFilter> referencePathFromJson(const QJsonObject& o,
                                                              QString* error) {
    auto refuse = [error](const QString& why) {
        if (error)
            *error = why;
        return std::nullopt;
    };
    control::ReferenceFilter f;
    if (!o.contains(QLatin1String("setpoint_filter")))
        return f;
    std::string why;
    const auto sp = control::parseReferenceFilterPart(
        o[QLatin1String("setpoint_filter")].toString().toStdString(), &why);
    if (!sp)
        return refuse(QStringLiteral("setpoint_filter: %1").arg(QString::fromStdString(why)));
    const auto ff = control::parseReferenceFilterPart(
        o[QLatin1String("feedforward_filter")].toString().toStdString(), &why);
    if (!ff)
        return refuse(QStringLiteral("feedforward_filter: %1").arg(QString::fromStdString(why)));
    f.setpoint = *sp;
    f.feedforward = *ff;
    for (const QJsonValue& v : o[QLatin1String("impulses")].toArray()) {
        const QJsonArray pair = v.toArray();
        if (pair.size() != 2 || !pair[0].isDouble() || !pair[1].isDouble())
            return refuse(QStringLiteral("impulses: not [[t, a], ...]"));
        f.impulses.push_back({pair[0].toDouble(), pair[1].toDouble()});
    }
    return f;
}

control::PidGains ClosedLoopParams::gains() const {
    return {kp, ki, kd, n, b, c};
}

ClosedLoopExperiment::ClosedLoopExperiment(device::DeviceClient& client, int channel,
                                           ClosedLoopParams p, QObject* parent)
    : Procedure(client, channel, std::move(p), parent),
      model_(p_.model ? *p_.model : paperClosedLoopModel()) {}

double ClosedLoopExperiment::totalS() const {
    return p_.shape == QLatin1String("step") ? p_.preStepS + p_.durationS : p_.periodS * p_.cycles;
}

QJsonObject ClosedLoopExperiment::parameters() const {
    QJsonObject o{{"channel", channel_},
                  {"kp", p_.kp},
                  {"ki", p_.ki},
                  {"kd", p_.kd},
                  {"n", p_.n},
                  {"b", p_.b},
                  {"c", p_.c},
                  {"reference", p_.shape},
                  {"step_nm", p_.stepNm},
                  {"amplitude_nm", p_.amplitudeNm},
                  {"period_s", p_.periodS},
                  {"cycles", p_.cycles},
                  {"pre_step_s", p_.preStepS},
                  {"duration_s", p_.durationS},
                  {"sample_s", p_.sampleS},
                  {"model_num", data::jsonArray(model_.num)},
                  {"model_den", data::jsonArray(model_.den)},
                  {"model_delay_s", model_.delay},
                  {"model_source", p_.modelSource},
                  {"from_v", p_.fromV}};
    if (p_.fromV > 0)
        o.insert(QStringLiteral("settle_s"), p_.settleS);
    if (p_.setpointNm)
        o.insert(QStringLiteral("setpoint_nm"), *p_.setpointNm);
    if (p_.offsetNm)
        o.insert(QStringLiteral("offset_nm"), *p_.offsetNm);
    const QJsonObject path = referencePathJson(p_.reference);
    for (auto it = path.begin(); it != path.end(); ++it)
        o.insert(it.key(), it.value());
    o.insert(QStringLiteral("inverse"), p_.hysteresis.operators() > 0 ? "pi" : "none");
    if (p_.hysteresis.operators() > 0) {
        o.insert(QStringLiteral("hysteresis"), hysteresisJson(p_.hysteresis));
        o.insert(QStringLiteral("inverse_source"), p_.hysteresisSource);
    }
    return o;
}

ClosedLoopExperiment::Range ClosedLoopExperiment::referenceRange(double presentNm) const {
    if (p_.shape == QLatin1String("step")) {
        const double target = p_.setpointNm ? *p_.setpointNm : presentNm + p_.stepNm;
        return {target, target};
    }
    if (p_.shape == QLatin1String("triangle")) {
        const double lo = p_.offsetNm ? *p_.offsetNm : presentNm;
        return {lo, lo + p_.amplitudeNm};
    }
    // A sine about present + amplitude swings down to the present position, not below it.
    const double centre = p_.offsetNm ? *p_.offsetNm : presentNm + p_.amplitudeNm;
    return {centre - p_.amplitudeNm, centre + p_.amplitudeNm};
}

// The stroke is what the model's steady state reaches between 0 and 150 V. Positions a
// little below 0 nm are allowed: the rest position at 0 V is 0 nm only within the noise.
QString ClosedLoopExperiment::checkStroke(double presentNm, double nmPerCount) const {
    const double stroke = model_.dcGain() * double(kDacMax) * nmPerCount;
    const double slack = 0.005 * stroke;
    const Range r = referenceRange(presentNm);
    if (!finite(r.lo) || !finite(r.hi) || r.lo < -slack || r.hi > stroke)
        return tr("the reference spans %1..%2 nm, beyond the stroke 0..%3 nm (0..150 V at %4 "
                  "counts per code, %5 nm per count)")
            .arg(r.lo, 0, 'f', 1)
            .arg(r.hi, 0, 'f', 1)
            .arg(stroke, 0, 'f', 1)
            .arg(model_.dcGain(), 0, 'g', 5)
            .arg(nmPerCount, 0, 'g', 5);
    return {};
}

QString ClosedLoopExperiment::validateParameters() const {
    if (!std::isfinite(p_.fromV) || p_.fromV < 0 || p_.fromV > kFullScaleVolts)
        return tr("from must be 0..150 V, not %1").arg(p_.fromV);
    if (!std::isfinite(p_.settleS) || p_.settleS < 0 || p_.settleS > 1e4)
        return tr("settle must be 0..1e4 s, not %1").arg(p_.settleS);
    if (p_.hysteresis.operators() > 0)
        if (const QString why = hysteresisRefusal(p_.hysteresis); !why.isEmpty())
            return why;
    const control::PidGains g = p_.gains();
    const std::string why = control::validatePidGains(g);
    if (!why.empty())
        return tr("PID gains refused: %1").arg(QString::fromStdString(why));
    if (!(g.b >= 0 && g.b <= 1) || !(g.c >= 0 && g.c <= 1))
        return tr("b and c (the setpoint weights) must lie in 0..1, not %1 and %2")
            .arg(numberText(g.b), numberText(g.c));
    const QString s = p_.shape;
    if (s != QLatin1String("step") && s != QLatin1String("triangle") && s != QLatin1String("sine"))
        return tr("reference must be step, triangle or sine, not '%1'").arg(s);
    if (!finite(p_.sampleS) || p_.sampleS < 0.001 || p_.sampleS > 10)
        return tr("sample must be 0.001..10 s, not %1").arg(numberText(p_.sampleS));
    if (s == QLatin1String("step")) {
        if (!finite(p_.preStepS) || p_.preStepS < 0 || p_.preStepS > 1e4)
            return tr("pre-step must be 0..1e4 s, not %1").arg(numberText(p_.preStepS));
        if (!finite(p_.durationS) || p_.durationS < 10 * p_.sampleS || p_.durationS > 1e5)
            return tr("duration must be 10 samples to 1e5 s, not %1").arg(numberText(p_.durationS));
        if (p_.setpointNm && !finite(*p_.setpointNm))
            return tr("setpoint must be a number of nm");
        if (!p_.setpointNm && (!finite(p_.stepNm) || p_.stepNm == 0))
            return tr("step-size must be a non-zero number of nm, not %1")
                .arg(numberText(p_.stepNm));
    } else {
        if (!finite(p_.amplitudeNm) || p_.amplitudeNm <= 0)
            return tr("amplitude must be > 0 nm, not %1").arg(numberText(p_.amplitudeNm));
        if (!finite(p_.periodS) || p_.periodS < 10 * p_.sampleS || p_.periodS > 1e5)
            return tr("period must be 10 samples to 1e5 s, not %1").arg(numberText(p_.periodS));
        if (p_.cycles < 1 || p_.cycles > 1000)
            return tr("cycles must be 1..1000, not %1").arg(p_.cycles);
        if (p_.offsetNm && !finite(*p_.offsetNm))
            return tr("offset must be a number of nm");
    }
    if (model_.den.empty() || model_.num.empty() || !model_.isStable())
        return tr("the prediction model (%1) is not a stable transfer function")
            .arg(p_.modelSource);
    if (!(model_.dcGain() > 0) || !finite(model_.dcGain()))
        return tr("the prediction model's DC gain must be > 0 counts per code, not %1")
            .arg(model_.dcGain());
    if (!finite(p_.nominalNmPerCount) || p_.nominalNmPerCount <= 0)
        return tr("the nominal calibration must be > 0 nm per count");
    if (const QString why = checkReferencePath(); !why.isEmpty())
        return why;
    // The safe start puts the channel at 0 V first, where it rests at 0 nm: a relative
    // reference is checked from there, and again from the measured position at begin().
    return checkStroke(0.0, p_.nominalNmPerCount);
}

// The reference path: control::validateReferenceFilter decides; the refusal names the
// parameter (setpoint-filter, feedforward-filter, impulses) whose part is refused alone.
QString ClosedLoopExperiment::checkReferencePath() const {
    const control::ReferenceFilter& f = p_.reference;
    const QString setpointKey = QStringLiteral("setpoint-filter");
    if (f.empty()) {
        if (!f.feedforward.den.empty() || !f.impulses.empty())
            return tr("%1: a feedforward filter or impulses need a setpoint filter (the "
                      "reference path of piezoctl tune --method 2dof has all three)")
                .arg(setpointKey);
        return {};
    }
    if (p_.shape != QLatin1String("step"))
        return tr("%1: the reference path runs with the step reference, not %2")
            .arg(setpointKey, p_.shape);
    const std::string why = control::validateReferenceFilter(f);
    if (why.empty())
        return {};
    ident::TransferFunction unit, zero;
    unit.num = {1.0};
    unit.den = {1.0};
    zero.num = {0.0};
    zero.den = {1.0};
    QString key = setpointKey;
    if (!control::validateReferenceFilter({unit, zero, f.impulses}).empty())
        key = QStringLiteral("impulses");
    else if (!control::validateReferenceFilter({unit, f.feedforward, {}}).empty())
        key = QStringLiteral("feedforward-filter");
    return tr("%1: %2").arg(key, QString::fromStdString(why));
}

void ClosedLoopExperiment::begin() {
    data_.clear();
    finishing_ = false;
    trialId_ = -1;
    measured_ = {};
    predicted_ = {};
    // The hysteresis model first: the device's copy of it then follows the move to the
    // start level, and its inverse engages with that memory when the loop closes.
    if (p_.hysteresis.operators() > 0 && !modelSent_)
        return device_.setHysteresisModel(channel_, p_.hysteresis,
                                          step(tr("sending the hysteresis model"), [this] {
                                              modelSent_ = true;
                                              begin();
                                          }));
    modelSent_ = false;
    if (p_.fromV <= 0)
        return readStart();
    // A constant "step" from and to the start level: the device holds it for the settle
    // time in its own time, whatever the simulation speed or the link.
    device_.startStepAt(
        channel_, p_.fromV, p_.fromV, 0.0, std::max(p_.settleS, 2.0 / servoRateHz_),
        value<quint64>(tr("moving to %1 V").arg(p_.fromV), [this](quint64) { waitForRest(); }));
}

void ClosedLoopExperiment::waitForRest() {
    poll_.setInterval(100);
    poll_.disconnect(this);
    connect(&poll_, &QTimer::timeout, this, [this] {
        device_.sequenceState(
            channel_,
            value<device::SequenceState>(
                tr("reading the sequence's state"), [this](const device::SequenceState& st) {
                    if (!poll_.isActive())
                        return;
                    reportProgress(0.0, tr("at rest at %1 V: %2 %")
                                            .arg(p_.fromV)
                                            .arg(100.0 * st.progress, 0, 'f', 0));
                    if (st.status == QLatin1String("ABORTED"))
                        return fail(tr("the move to %1 V was aborted on the device").arg(p_.fromV));
                    if (st.status == QLatin1String("DONE")) {
                        poll_.stop();
                        readStart();
                    }
                }));
    });
    poll_.start();
}

void ClosedLoopExperiment::readStart() {
    device_.channelSnapshot(channel_,
                            value<device::ChannelSnapshot>(
                                tr("reading the channel's position and calibration"),
                                [this](const device::ChannelSnapshot& snap) {
                                    y0Counts_ = snap.counts;
                                    offsetCounts_ = snap.calibration.offsetCounts;
                                    nmPerCount_ = snap.calibration.nmPerCount;
                                    slewCodesPerS_ = snap.slewVoltsPerS / kVoltsPerCode;
                                    u0Code_ = snap.dacCode;
                                    presentNm_ = (y0Counts_ - offsetCounts_) * nmPerCount_;
                                    // Still before the loop closes: a reference the device's
                                    // calibration puts beyond the stroke is refused here, with the
                                    // channel at rest at 0 V.
                                    const QString beyond = checkStroke(presentNm_, nmPerCount_);
                                    if (!beyond.isEmpty())
                                        return fail(beyond);
                                    engage();
                                }));
}

void ClosedLoopExperiment::engage() {
    const int decimation = std::max(1, static_cast<int>(std::lround(p_.sampleS * servoRateHz_)));
    const Range r = referenceRange(presentNm_);
    auto onStarted = [this, decimation](quint64 tick) {
        seqStart_ = static_cast<double>(tick) / servoRateHz_;
        seqEndTick_ = tick + static_cast<quint64>(std::llround(totalS() * servoRateHz_));
        endTick_ = seqEndTick_ - static_cast<quint64>(decimation);
        startRecorder(decimation, tick,
                      [this](const std::vector<device::Record>& b) { onRecords(b); });
    };
    auto startReference = [this, r, onStarted] {
        const auto started = value<quint64>(tr("starting the reference"), onStarted);
        if (p_.shape == QLatin1String("step"))
            return device_.startStepAt(channel_, presentNm_, r.hi, p_.preStepS, p_.durationS,
                                       started);
        const auto wave = p_.shape == QLatin1String("sine") ? device::Controller::Wave::Sine
                                                            : device::Controller::Wave::Triangle;
        device_.startWaveAt(channel_, wave, 0.5 * (r.lo + r.hi), 0.5 * (r.hi - r.lo), p_.periodS,
                            p_.cycles, started);
    };
    auto closeLoop = [this, decimation, startReference] {
        device_.startRecorder(
            decimation, step(tr("configuring the recorder"), [this, startReference] {
                // Bumpless: the loop takes over from the present output and position (and
                // the reference path starts at rest there), so the only move is the one the
                // reference asks for.
                device_.setServo(channel_, true, step(tr("closing the loop"), startReference));
            }));
    };
    // The hysteresis inverse next, the run's own or none, for the same reason; it engages
    // when the loop closes, from the memory the outputs so far left.
    auto hysteresis = [this, closeLoop] {
        if (p_.hysteresis.operators() == 0)
            return device_.setHysteresisState(
                channel_, false, step(tr("switching the hysteresis inverse off"), closeLoop));
        hysteresisOn_ = true;
        // In the feedforward form, the one the run's gains and prediction are made for.
        device_.setHysteresisMode(
            channel_, control::HysteresisMode::Feedforward,
            step(tr("setting the inverse's feedforward form"), [this, closeLoop] {
                device_.setHysteresisState(
                    channel_, true, step(tr("switching the hysteresis inverse on"), closeLoop));
            }));
    };
    // The reference path before the loop closes: the run's own, or none (a path another
    // run or the tuning page left on would make the prediction wrong).
    auto reference = [this, hysteresis] {
        if (p_.reference.empty())
            return device_.setReferenceState(
                channel_, false, step(tr("switching the reference path off"), hysteresis));
        device_.setReferenceFilter(
            channel_, p_.reference, step(tr("sending the reference path"), [this, hysteresis] {
                referenceOn_ = true;
                device_.setReferenceState(channel_, true,
                                          step(tr("switching the reference path on"), hysteresis));
            }));
    };
    device_.setPidGains(channel_, p_.gains(), step(tr("setting the PID gains"), reference));
}

void ClosedLoopExperiment::onStopped() {
    poll_.stop();
    // However the run ends: the servo leaves the path bumplessly before the channel is made
    // safe (Experiment::end sends that next); the filter stays on the device, off.
    if (referenceOn_ && client_.state() == device::DeviceClient::State::Connected)
        device_.setReferenceState(channel_, false, [this](const device::Reply& r) {
            if (!r.ok)
                addWarning(tr("switching the reference path off failed: %1").arg(r.error));
        });
    referenceOn_ = false;
    if (hysteresisOn_ && client_.state() == device::DeviceClient::State::Connected)
        device_.setHysteresisState(channel_, false, [this](const device::Reply& r) {
            if (!r.ok)
                addWarning(tr("switching the hysteresis inverse off failed: %1").arg(r.error));
        });
    hysteresisOn_ = false;
}

void ClosedLoopExperiment::onRecords(const std::vector<device::Record>& batch) {
    if (finishing_)
        return;
    for (const auto& r : batch) {
        // The loop was closed before the sequence began; an open-loop record means the
        // device dropped it (emergency stop, watchdog, another host).
        if (r.mode != 1)
            return fail(tr("the device opened the loop at t = %1 s (emergency stop or watchdog)")
                            .arg(r.t - seqStart_, 0, 'f', 3));
        // The setpoint holds after the sequence; those records are not the reference's.
        if (r.tick < seqEndTick_)
            data_.push_back(r);
    }
    const double t = batch.back().t - seqStart_;
    reportProgress(t / totalS(),
                   tr("closed loop: %1 s of %2 s").arg(t, 0, 'f', 1).arg(totalS(), 0, 'f', 1));
    if (batch.back().tick >= endTick_)
        finish();
}

QJsonObject ClosedLoopExperiment::partialResult() const {
    if (data_.empty())
        return {};
    return {{"samples", static_cast<int>(data_.size())},
            {"duration_s", data_.back().t - seqStart_}};
}

void ClosedLoopExperiment::finish() {
    finishing_ = true;
    const auto n = static_cast<Eigen::Index>(data_.size());
    if (n < 10)
        return fail(tr("only %1 records arrived").arg(n));
    // Both responses about the rest point (counts - y0, code - u0): the model is a
    // deviation model, y = offset + G(s) (u - u_rest).
    auto& m = measured_;
    m.t.resize(n);
    m.r.resize(n);
    m.y.resize(n);
    m.u.resize(n);
    m.ts = p_.sampleS;
    m.clearSaturation();
    double minV = kFullScaleVolts, maxV = 0;
    int peakCode = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
        const auto& r = data_[static_cast<std::size_t>(k)];
        // A record holds the counts after its tick's plant step, i.e. what the servo
        // measures on the next tick: that is the time of y in the simulation's timing.
        m.t(k) = r.t + 1.0 / servoRateHz_ - seqStart_;
        m.r(k) = r.setpointCounts - y0Counts_;
        m.y(k) = r.counts - y0Counts_;
        m.u(k) = r.dacCode - u0Code_;
        // From the step on, an output at 0 or 65535 codes is the loop at a limit of the
        // range (before it, at rest at 0 V, the output sits at 0 by design).
        if (m.t(k) >= p_.preStepS && (r.dacCode >= kDacMax || r.dacCode <= 0))
            m.markSaturated(k, r.dacCode >= kDacMax, r.dacCode <= 0);
        minV = std::min(minV, r.volts);
        maxV = std::max(maxV, r.volts);
        peakCode = std::max(peakCode, r.dacCode);
    }
    m.ym = m.y;

    const Range range = referenceRange(presentNm_);
    control::LoopOptions o;
    o.ts = 1.0 / servoRateHz_;
    o.duration = totalS();
    o.limits = {-u0Code_, double(kDacMax) - u0Code_, slewCodesPerS_};
    o.antiWindup = control::AntiWindup::BackCalculation;  // the device's
    o.initialInput = 0.0;
    const double toCounts = 1.0 / nmPerCount_;
    if (p_.shape == QLatin1String("step")) {
        o.reference = {control::ReferenceShape::Step, (range.hi - presentNm_) * toCounts, 0.0, 1.0,
                       p_.preStepS};
    } else if (p_.shape == QLatin1String("triangle")) {
        o.reference = {control::ReferenceShape::Triangle, (range.hi - range.lo) * toCounts,
                       (range.lo - presentNm_) * toCounts, p_.periodS, 0.0};
    } else {
        o.reference = {control::ReferenceShape::Sine, 0.5 * (range.hi - range.lo) * toCounts,
                       (0.5 * (range.lo + range.hi) - presentNm_) * toCounts, p_.periodS, 0.0};
    }
    // A triangle or sine starts at its offset, while the device's loop rested at the
    // present position before it (bumpless SERV:STAT ON: integral 0 in these coordinates).
    // The simulation initializes its PID as resting at the offset; a feedforward of
    // -kp b x offset at rest only (t < 0) makes that initial integral 0, as on the device.
    const double rest = o.reference.value(-1.0);
    const double kp = p_.kp * p_.b;  // the P term at rest, kp (b r - y)
    const control::Feedforward ff = [rest, kp](double t, double) {
        return t < 0 ? -kp * rest : 0.0;
    };
    o.referenceFilter = p_.reference;  // the path the device ran, from rest at the present
    const control::PidGains g = p_.gains();
    try {
        predicted_ = control::simulateClosedLoop(model_, g, o, ff);
    } catch (const std::exception& e) {
        return fail(tr("the prediction failed: %1").arg(QString::fromUtf8(e.what())));
    }

    // The prediction at the measured instants: how far the device is from the model.
    double sq = 0, worst = 0;
    int compared = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
        const auto j = static_cast<Eigen::Index>(std::lround(m.t(k) / o.ts));
        if (j < 0 || j >= predicted_.y.size())
            continue;
        const double d = (m.y(k) - predicted_.y(j)) * nmPerCount_;
        sq += d * d;
        worst = std::max(worst, std::abs(d));
        ++compared;
    }
    const Eigen::Index tail = std::max<Eigen::Index>(1, n / 100);
    const double finalNm = (m.y.tail(tail).mean() + y0Counts_ - offsetCounts_) * nmPerCount_;

    QJsonObject measuredJson, predictedJson;
    if (p_.shape == QLatin1String("step")) {
        measuredJson = stepMetricsJson(control::stepMetrics(m, p_.preStepS), nmPerCount_);
        predictedJson = stepMetricsJson(control::stepMetrics(predicted_, p_.preStepS), nmPerCount_);
    } else {
        const double span = (range.hi - range.lo) * toCounts;
        for (auto [resp, out] :
             {std::pair{&m, &measuredJson}, std::pair{&predicted_, &predictedJson}}) {
            const auto e = control::trackingError(*resp, 0.0, totalS(), span);
            out->insert(QStringLiteral("tracking_rms_percent"),
                        piezo::data::jsonNumber(e.rmsPercent));
            out->insert(QStringLiteral("tracking_max_percent"),
                        piezo::data::jsonNumber(e.maxPercent));
        }
    }
    measuredJson.insert(QStringLiteral("peak_code"), peakCode);
    measuredJson.insert(QStringLiteral("min_volts"), minV);
    measuredJson.insert(QStringLiteral("max_volts"), maxV);
    measuredJson.insert(QStringLiteral("final_nm"), finalNm);
    predictedJson.insert(QStringLiteral("peak_code"), predicted_.u.maxCoeff() + u0Code_);

    QJsonObject reference{{"shape", p_.shape}, {"start_nm", presentNm_},
                          {"lo_nm", range.lo}, {"hi_nm", range.hi},
                          {"n", p_.n},         {"b", p_.b},
                          {"c", p_.c}};
    if (p_.shape == QLatin1String("step")) {
        reference.insert(QStringLiteral("setpoint_nm"), range.hi);
        reference.insert(QStringLiteral("amplitude_nm"), range.hi - presentNm_);
        reference.insert(QStringLiteral("pre_step_s"), p_.preStepS);
        reference.insert(QStringLiteral("duration_s"), p_.durationS);
    } else {
        reference.insert(QStringLiteral("period_s"), p_.periodS);
        reference.insert(QStringLiteral("cycles"), p_.cycles);
    }
    const QJsonObject path = referencePathJson(p_.reference);
    if (!path.isEmpty())
        reference.insert(QStringLiteral("path"), path);
    QJsonObject result{
        {"gains",
         QJsonObject{
             {"kp", p_.kp}, {"ki", p_.ki}, {"kd", p_.kd}, {"n", p_.n}, {"b", p_.b}, {"c", p_.c}}},
        {"reference", reference},
        {"model", QJsonObject{{"num", data::jsonArray(model_.num)},
                              {"den", data::jsonArray(model_.den)},
                              {"delay_s", model_.delay},
                              {"source", p_.modelSource}}},
        {"servo_rate_hz", servoRateHz_},
        {"samples", static_cast<int>(n)},
        {"sample_s", p_.sampleS},
        {"measured", measuredJson},
        {"predicted", predictedJson},
        {"prediction_rms_nm", compared ? std::sqrt(sq / compared) : 0.0},
        {"prediction_max_nm", worst}};
    // The response as the result panel and the report draw it (about the rest point, from
    // the sequence's start), at most 2000 instants: the prediction is not in the samples.
    {
        const Eigen::Index stride = std::max<Eigen::Index>(1, (n + 1999) / 2000);
        QJsonArray t, ref, meas, pred;
        for (Eigen::Index k = 0; k < n; k += stride) {
            const auto j = static_cast<Eigen::Index>(std::lround(m.t(k) / o.ts));
            t.append(m.t(k));
            ref.append(m.r(k));
            meas.append(m.y(k));
            pred.append(j >= 0 && j < predicted_.y.size() ? QJsonValue(predicted_.y(j))
                                                          : QJsonValue());
        }
        result.insert(QStringLiteral("response"), QJsonObject{{"t_s", t},
                                                              {"reference_counts", ref},
                                                              {"measured_counts", meas},
                                                              {"predicted_counts", pred}});
    }
    if (auto* store = sessionStore(); store && runId() >= 0) {
        store::PidTrialRecord trial;
        trial.runId = runId();
        trial.channel = channel_;
        trial.kp = p_.kp;
        trial.ki = p_.ki;
        trial.kd = p_.kd;
        trial.reference = reference;
        trial.predicted = predictedJson;
        trial.measured = measuredJson;
        const auto id = store->addPidTrial(trial);
        if (id) {
            trialId_ = *id;
            result.insert(QStringLiteral("trial_id"), static_cast<double>(*id));
        } else {
            addWarning(tr("the PID trial is not stored: %1").arg(store->lastError()));
        }
    }
    complete(result);
}

}  // namespace piezo::experiment
