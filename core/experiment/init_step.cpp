// Initialization and step test (paper section II): both read the device recorder.
#include "experiment/procedures.h"

#include "experiment/kinds.h"
#include "experiment/number_text.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace piezo::experiment {

using detail::finite;
using detail::numberText;

// --- Initialization ---------------------------------------------------------------------

QJsonObject InitExperiment::parameters() const {
    return {{"channel", channel_},
            {"samples", p_.samples},
            {"period_s", p_.periodS},
            {"drift_warn_nm", p_.driftWarnNm},
            {"rest_watch_s", p_.restWatchS}};
}

QString InitExperiment::validateParameters() const {
    if (p_.samples < 2 || p_.samples > 100000)
        return tr("samples must be 2..100000, not %1").arg(p_.samples);
    if (!finite(p_.periodS) || p_.periodS < 0.001 || p_.periodS > 60)
        return tr("period must be 0.001..60 s, not %1").arg(p_.periodS);
    if (!finite(p_.driftWarnNm) || p_.driftWarnNm < 0)
        return tr("drift-warn must be >= 0 nm, not %1").arg(p_.driftWarnNm);
    if (!finite(p_.restWatchS) || p_.restWatchS < 0 || p_.restWatchS > 3600)
        return tr("rest-watch must be 0..3600 s, not %1").arg(p_.restWatchS);
    return {};
}

void InitExperiment::begin() {
    data_.clear();
    // The recorder samples on device ticks, so "every 50 ms" holds at any simulation
    // speed and over any link latency, which host-side polling could not promise.
    const int decimation = std::max(1, static_cast<int>(std::lround(p_.periodS * servoRateHz_)));
    // The decimation first, then the tick: every record from that tick on is at this
    // period (the recorder's decimation is shared; a live view may have set another).
    device_.startRecorder(
        decimation, step(tr("configuring the recorder"), [this, decimation] {
            device_.deviceTick(value<quint64>(tr("reading the device time"), [this, decimation](
                                                                                 quint64 from) {
                startRecorder(decimation, from, [this](const std::vector<device::Record>& batch) {
                    for (const auto& r : batch)
                        if (active())
                            onRecord(r);
                });
            }));
        }));
}

InitExperiment::Window InitExperiment::window(std::vector<device::Record>::const_iterator first,
                                              std::vector<device::Record>::const_iterator last) {
    Window w;
    const double n = static_cast<double>(last - first);
    double meanT = 0;
    for (auto it = first; it != last; ++it) {
        w.meanNm += it->positionNm;
        w.meanCounts += it->counts;
        meanT += it->t;
    }
    w.meanNm /= n;
    w.meanCounts /= n;
    meanT /= n;
    double var = 0, sxy = 0, sxx = 0;
    for (auto it = first; it != last; ++it) {
        var += (it->positionNm - w.meanNm) * (it->positionNm - w.meanNm);
        sxy += (it->t - meanT) * (it->positionNm - w.meanNm);
        sxx += (it->t - meanT) * (it->t - meanT);
    }
    w.stdNm = std::sqrt(var / (n - 1));
    w.driftNmPerS = sxx > 0 ? sxy / sxx : 0.0;  // least-squares slope
    w.durationS = (last - 1)->t - first->t;
    return w;
}

void InitExperiment::onRecord(const device::Record& r) {
    if (!watching_) {
        data_.push_back(r);
        reportProgress(static_cast<double>(data_.size()) / p_.samples,
                       tr("initialization: %1/%2 samples").arg(data_.size()).arg(p_.samples));
        if (static_cast<int>(data_.size()) >= p_.samples)
            finish();
        return;
    }
    // Watching for rest: the same window slides on until its drift is within the
    // threshold, or the watch is over.
    watch_.push_back(r);
    if (static_cast<int>(watch_.size()) > p_.samples)
        watch_.erase(watch_.begin());
    const double since = r.t - data_.front().t;
    const double watched = r.t - data_.back().t;
    reportProgress(std::min(1.0, watched / p_.restWatchS),
                   tr("initialization: not at rest; watching the drift (%1 s of %2 s)")
                       .arg(watched, 0, 'f', 0)
                       .arg(p_.restWatchS, 0, 'f', 0));
    if (static_cast<int>(watch_.size()) < p_.samples)
        return;
    const Window w = window(watch_.begin(), watch_.end());
    QJsonObject result = zero_;
    if (std::abs(w.driftNmPerS * w.durationS) <= p_.driftWarnNm) {
        // At rest from this window's first reading on: the wait the zero needed.
        const double wait = watch_.front().t - data_.front().t;
        result.insert(QStringLiteral("rest_after_s"), wait);
        result.insert(QStringLiteral("rest_zero_nm"), w.meanNm);
        addWarning(tr("the stack came to rest %1 s after the readings began (zero then %2 nm): "
                      "wait that long after a move before initializing")
                       .arg(wait, 0, 'f', 1)
                       .arg(w.meanNm, 0, 'f', 2));
        return complete(result);
    }
    if (watched >= p_.restWatchS) {
        result.insert(QStringLiteral("still_drifting_nm_per_s"), w.driftNmPerS);
        addWarning(tr("still drifting %1 nm/s %2 s after the readings began: wait longer "
                      "than that before initializing")
                       .arg(w.driftNmPerS, 0, 'f', 2)
                       .arg(since, 0, 'f', 0));
        return complete(result);
    }
}

void InitExperiment::finish() {
    const Window w = window(data_.begin(), data_.end());
    const bool warn = std::abs(w.driftNmPerS * w.durationS) > p_.driftWarnNm;
    if (warn)
        addWarning(tr("drift of %1 nm over %2 s exceeds %3 nm: the stack was not at rest")
                       .arg(w.driftNmPerS * w.durationS, 0, 'f', 2)
                       .arg(w.durationS, 0, 'f', 2)
                       .arg(p_.driftWarnNm));
    zero_ = {{"zero_nm", w.meanNm},
             {"zero_counts", w.meanCounts},
             {"std_nm", w.stdNm},
             {"drift_nm_per_s", w.driftNmPerS},
             {"drift_nm", w.driftNmPerS * w.durationS},
             {"drift_warning", warn},
             {"samples", static_cast<int>(data_.size())},
             {"duration_s", w.durationS}};
    if (!warn || p_.restWatchS <= 0)
        return complete(zero_);
    watching_ = true;
    watch_.assign(data_.begin() + 1, data_.end());
}

// --- Step test --------------------------------------------------------------------------

QJsonObject StepExperiment::parameters() const {
    QJsonObject o{{"channel", channel_},
                  {"from_v", p_.u0},
                  {"to_v", p_.u1},
                  {"sample_s", p_.sampleS},
                  {"pre_step_s", p_.preStepS},
                  {"max_duration_s", p_.maxDurationS},
                  {"window_s", p_.windowS},
                  {"hold_s", p_.holdS},
                  {"band", p_.band},
                  {"inverse", throughInverse() ? "pi" : "none"}};
    if (throughInverse()) {
        o.insert(QStringLiteral("settle_s"), p_.settleS);
        o.insert(QStringLiteral("hysteresis"), hysteresisJson(p_.hysteresis));
        o.insert(QStringLiteral("line_slope"), p_.slope);
        o.insert(QStringLiteral("line_intercept"), p_.intercept);
        o.insert(QStringLiteral("inverse_source"), p_.inverseSource);
    }
    return o;
}

QString StepExperiment::validateParameters() const {
    for (auto [name, v] : {std::pair{"from", p_.u0}, std::pair{"to", p_.u1}})
        if (!finite(v) || v < 0 || v > kFullScaleVolts)
            return tr("%1 must be 0..150 V, not %2").arg(QLatin1String(name), numberText(v));
    if (std::abs(p_.u1 - p_.u0) < kVoltsPerCode)
        return tr("the step from %1 V to %2 V is smaller than one DAC code (2.29 mV)")
            .arg(numberText(p_.u0), numberText(p_.u1));
    if (!finite(p_.sampleS) || p_.sampleS < 0.001 || p_.sampleS > 10)
        return tr("sample must be 0.001..10 s, not %1").arg(p_.sampleS);
    if (!finite(p_.preStepS) || p_.preStepS < 0 || p_.preStepS > 1000)
        return tr("pre-step must be 0..1000 s, not %1").arg(p_.preStepS);
    if (!finite(p_.maxDurationS) || p_.maxDurationS <= p_.preStepS || p_.maxDurationS > 1e5)
        return tr("max-duration must be more than the pre-step time (%1 s) and at most 1e5 s, "
                  "not %2")
            .arg(p_.preStepS)
            .arg(p_.maxDurationS);
    if (!finite(p_.windowS) || p_.windowS < p_.sampleS)
        return tr("window (the settling window) must be at least one sample");
    if (!finite(p_.holdS) || p_.holdS < 0)
        return tr("hold (the settling hold) must be >= 0 s");
    if (!finite(p_.band) || p_.band <= 0 || p_.band >= 1)
        return tr("band (the settling band) must be in (0, 1)");
    if (throughInverse()) {
        if (const QString why = hysteresisRefusal(p_.hysteresis); !why.isEmpty())
            return why;
        if (!finite(p_.slope) || p_.slope <= 0 || !finite(p_.intercept))
            return tr("the sweep's line must rise (slope > 0 counts per code)");
        if (!finite(p_.settleS) || p_.settleS < 0 || p_.settleS > 1e4)
            return tr("settle must be 0..1e4 s, not %1").arg(p_.settleS);
    }
    return {};
}

void StepExperiment::begin() {
    u_.clear();
    y_.clear();
    t0_ = -1;
    settled_ = finishing_ = false;
    if (!throughInverse())
        return startSequence();
    // Through the inverse: the model (read back), the inverse on, the calibration, and the
    // channel to its first displacement, so that the step's sequence runs in nm.
    device_.setHysteresisModel(
        channel_, p_.hysteresis, step(tr("sending the hysteresis model"), [this] {
            hysteresisOn_ = true;
            device_.setHysteresisState(
                channel_, true, step(tr("switching the hysteresis inverse on"), [this] {
                    device_.calibration(
                        channel_,
                        value<device::Calibration>(
                            tr("reading the calibration"), [this](const device::Calibration& c) {
                                calibration_ = c;
                                const double nm0 = positionNm(p_.u0);
                                device_.setPositionNm(
                                    channel_, nm0,
                                    step(tr("positioning at %1 nm").arg(nm0, 0, 'f', 1),
                                         [this] { startSequence(); }));
                            }));
                }));
        }));
}

double StepExperiment::lineCode(double volts) const {
    return std::round(volts / kVoltsPerCode);
}

double StepExperiment::positionNm(double volts) const {
    const double counts = p_.slope * lineCode(volts) + p_.intercept;
    return (counts - calibration_.offsetCounts) * calibration_.nmPerCount;
}

void StepExperiment::onStopped() {
    // However the run ends, the inverse goes off again (the model stays on the device).
    if (hysteresisOn_ && client_.state() == device::DeviceClient::State::Connected)
        device_.setHysteresisState(channel_, false, [this](const device::Reply& r) {
            if (!r.ok)
                addWarning(tr("switching the hysteresis inverse off failed: %1").arg(r.error));
        });
    hysteresisOn_ = false;
}

void StepExperiment::startSequence() {
    const int decimation = std::max(1, static_cast<int>(std::lround(p_.sampleS * servoRateHz_)));
    // The recorder's decimation is set before the sequence starts, and the sequence's first
    // tick is read in the same line that starts it: the record begins exactly at u0.
    device_.startRecorder(
        decimation, step(tr("configuring the recorder"), [this, decimation] {
            const bool nm = throughInverse();
            const double settle = nm ? p_.settleS : 0.0;
            device_.startStepAt(
                channel_, nm ? positionNm(p_.u0) : p_.u0, nm ? positionNm(p_.u1) : p_.u1,
                settle + p_.preStepS, p_.maxDurationS - p_.preStepS,
                value<quint64>(tr("starting the step sequence"), [this, decimation,
                                                                  settle](quint64 start) {
                    const quint64 tick =
                        start + static_cast<quint64>(std::llround(settle * servoRateHz_));
                    t0_ = static_cast<double>(tick) / servoRateHz_;
                    stepTime_ = t0_ + p_.preStepS;
                    startRecorder(decimation, tick,
                                  [this](const std::vector<device::Record>& b) { onRecords(b); });
                }));
        }));
}

void StepExperiment::onRecords(const std::vector<device::Record>& batch) {
    if (finishing_)
        return;
    // Through the inverse the input is the line's code the device positions to: u0's
    // before the step, u1's from it (the records start at the sequence's first tick).
    const auto pre = static_cast<std::size_t>(std::lround(p_.preStepS / p_.sampleS));
    for (const auto& r : batch) {
        u_.push_back(!throughInverse() ? r.dacCode
                     : u_.size() < pre ? lineCode(p_.u0)
                                       : lineCode(p_.u1));
        y_.push_back(r.counts);
    }
    const double t = batch.back().t - t0_;
    reportProgress(t / p_.maxDurationS,
                   tr("step test: %1 s of at most %2 s").arg(t, 0, 'f', 1).arg(p_.maxDurationS));
    if (steady()) {
        settled_ = true;
        finish();
    } else if (t >= p_.maxDurationS - p_.sampleS) {
        addWarning(tr("no steady state within %1 s; the record ends there").arg(p_.maxDurationS));
        finish();
    }
}

// Moving averages over `window` ending at every sample of the last `hold` seconds must
// all lie within band x step of each other. A single-window test would declare the
// overshoot peak of eq. (1) (zero slope) steady; the hold requires the band to last.
bool StepExperiment::steady() const {
    const int n = static_cast<int>(y_.size());
    const int w = std::max(1, static_cast<int>(std::lround(p_.windowS / p_.sampleS)));
    const int h = static_cast<int>(std::lround(p_.holdS / p_.sampleS));
    const int pre = static_cast<int>(std::lround(p_.preStepS / p_.sampleS));
    if (n < pre + w + h + 1 || pre < 1)
        return false;
    std::vector<double> prefix(n + 1, 0.0);
    for (int i = 0; i < n; ++i)
        prefix[i + 1] = prefix[i] + y_[i];
    const double before = prefix[pre] / pre;
    const double now = (prefix[n] - prefix[n - w]) / w;
    const double step = std::abs(now - before);
    if (step <= 0)
        return false;
    double lo = now, hi = now;
    for (int end = n - h; end <= n; ++end) {
        const double m = (prefix[end] - prefix[end - w]) / w;
        lo = std::min(lo, m);
        hi = std::max(hi, m);
    }
    return hi - lo <= p_.band * step;
}

QJsonObject StepExperiment::partialResult() const {
    if (y_.empty())
        return {};
    return {{"samples", static_cast<int>(y_.size())},
            {"ts", p_.sampleS},
            {"duration_s", static_cast<double>(y_.size()) * p_.sampleS}};
}

void StepExperiment::finish() {
    finishing_ = true;
    const auto n = static_cast<Eigen::Index>(y_.size());
    data_.u = Eigen::Map<const Eigen::VectorXd>(u_.data(), n);
    data_.y = Eigen::Map<const Eigen::VectorXd>(y_.data(), n);
    data_.ts = p_.sampleS;
    const int pre = std::max(1, static_cast<int>(std::lround(p_.preStepS / p_.sampleS)));
    const int w = std::min<int>(
        static_cast<int>(n), std::max(1, static_cast<int>(std::lround(p_.windowS / p_.sampleS))));
    const double before = data_.y.head(std::min<Eigen::Index>(pre, n)).mean();
    const double after = data_.y.tail(w).mean();
    const double du = data_.u(n - 1) - data_.u(0);
    // Settling time (band of the step around the final value), from the step instant:
    // the last sample outside the band, for the plot and the record.
    const double bandCounts = p_.band * std::abs(after - before);
    Eigen::Index lastOutside = -1;
    for (Eigen::Index i = n - 1; i >= pre; --i)
        if (std::abs(data_.y(i) - after) > bandCounts) {
            lastOutside = i;
            break;
        }
    const double settling =
        lastOutside < 0 ? 0.0 : static_cast<double>(lastOutside + 1 - pre) * p_.sampleS;
    complete({{"samples", static_cast<int>(n)},
              {"step_time_s", static_cast<double>(pre) * p_.sampleS},
              {"settling_time_s", settling},
              {"band", p_.band},
              {"ts", p_.sampleS},
              {"duration_s", static_cast<double>(n) * p_.sampleS},
              {"settled", settled_},
              {"u0_code", data_.u(0)},
              {"u1_code", data_.u(n - 1)},
              {"y0_counts", before},
              {"y1_counts", after},
              {"static_gain", du != 0 ? (after - before) / du : 0.0}});
}

}  // namespace piezo::experiment
