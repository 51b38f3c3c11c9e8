// Steady-state sweep (section IV-A) and open-loop verification (section IV-B, eqs. 7-9).
#include "control/open_loop_inverse.h"

#include "data/json_number.h"
#include "experiment/kinds.h"
#include "experiment/number_text.h"
#include "experiment/procedures.h"
#include "ident/table_io.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace piezo::experiment {

using detail::finite;
using detail::numberText;

QString hysteresisRefusal(const control::PrandtlIshlinskii& m) {
    const std::string why =
        control::validateHysteresisModel(m.thresholds(), m.weights(), m.offset(), kDacMax);
    return why.empty() ? QString()
                       : Experiment::tr("the hysteresis model cannot run on the device: %1")
                             .arg(QString::fromStdString(why));
}

QJsonObject hysteresisJson(const control::PrandtlIshlinskii& m) {
    return {{"offset_counts", m.offset()},
            {"thresholds_codes", data::jsonArray(m.thresholds())},
            {"weights_counts_per_code", data::jsonArray(m.weights())}};
}

// --- Steady-state sweep -----------------------------------------------------------------

QJsonObject SweepExperiment::parameters() const {
    return {{"channel", channel_},
            {"from_v", p_.fromV},
            {"to_v", p_.toV},
            {"increment_v", p_.incrementV},
            {"dwell_s", p_.dwellS},
            {"average_fraction", p_.averageFraction},
            {"direction", p_.direction},
            {"degree", p_.degree}};
}

int SweepExperiment::levelCount() const {
    const int up = static_cast<int>(std::floor((p_.toV - p_.fromV) / p_.incrementV + 1e-9)) + 1;
    return p_.direction == QLatin1String("updown") ? 2 * up - 1 : up;
}

QString SweepExperiment::validateParameters() const {
    if (!finite(p_.fromV) || p_.fromV < 0 || p_.fromV > kFullScaleVolts)
        return tr("from must be 0..150 V, not %1").arg(numberText(p_.fromV));
    if (!finite(p_.toV) || p_.toV < 0 || p_.toV > kFullScaleVolts)
        return tr("to must be 0..150 V, not %1").arg(numberText(p_.toV));
    if (p_.toV <= p_.fromV)
        return tr("to (%1 V) must be above from (%2 V)")
            .arg(numberText(p_.toV), numberText(p_.fromV));
    // Half a code of tolerance: 0.0023 V (the paper's rounded figure) is one code.
    if (!finite(p_.incrementV) || p_.incrementV < 0.5 * kVoltsPerCode)
        return tr("increment must be at least one DAC code (0.0023 V), not %1")
            .arg(numberText(p_.incrementV));
    if (p_.incrementV > p_.toV - p_.fromV)
        return tr("increment (%1 V) must not exceed the range (%2 V)")
            .arg(numberText(p_.incrementV), numberText(p_.toV - p_.fromV));
    if (!finite(p_.dwellS) || p_.dwellS <= 0 || p_.dwellS > 1e4)
        return tr("dwell must be more than 0 and at most 1e4 s, not %1").arg(numberText(p_.dwellS));
    if (!finite(p_.averageFraction) || p_.averageFraction <= 0 || p_.averageFraction > 1)
        return tr("averaging fraction must be in (0, 1], not %1")
            .arg(numberText(p_.averageFraction));
    if (p_.direction != QLatin1String("up") && p_.direction != QLatin1String("down") &&
        p_.direction != QLatin1String("updown"))
        return tr("direction must be up, down or updown, not '%1'").arg(p_.direction);
    if (p_.degree < 1 || p_.degree > 5)
        return tr("fit degree must be 1..5, not %1").arg(p_.degree);
    return {};
}

void SweepExperiment::begin() {
    points_.clear();
    run_.clear();
    fit_.reset();
    sequenceDone_ = false;
    endTick_ = 0;
    const double dwellTicks = std::max(1.0, std::round(p_.dwellS * servoRateHz_));
    // About 20 records per level bound the data rate of a coarse sweep; a one-tick dwell
    // records every tick.
    const int decimation = std::max(1, static_cast<int>(dwellTicks / 20));
    const auto direction = p_.direction == QLatin1String("up") ? device::Controller::Direction::Up
                           : p_.direction == QLatin1String("down")
                               ? device::Controller::Direction::Down
                               : device::Controller::Direction::UpDown;
    device_.startRecorder(
        decimation, step(tr("configuring the recorder"), [this, decimation, direction] {
            device_.startStaircaseAt(
                channel_, p_.fromV, p_.toV, p_.incrementV, p_.dwellS, direction,
                value<quint64>(tr("starting the staircase"), [this, decimation](quint64 tick) {
                    startRecorder(decimation, tick,
                                  [this](const std::vector<device::Record>& b) { onRecords(b); });
                    poll_.setInterval(100);
                    connect(&poll_, &QTimer::timeout, this, &SweepExperiment::pollSequence,
                            Qt::UniqueConnection);
                    poll_.start();
                }));
        }));
}

void SweepExperiment::pollSequence() {
    if (sequenceDone_)
        return;
    device_.sequenceState(
        channel_, value<device::SequenceState>(
                      tr("reading the staircase's state"), [this](const device::SequenceState& st) {
                          reportProgress(
                              st.progress,
                              tr("sweep: %1 levels of %2").arg(points_.size()).arg(levelCount()));
                          if (st.status == QLatin1String("ABORTED"))
                              return fail(tr("the staircase was aborted on the device"));
                          if (st.status == QLatin1String("DONE")) {
                              sequenceDone_ = true;
                              poll_.stop();
                              endTick_ = st.tick;
                              if (lastTick_ >= endTick_)
                                  finish();
                          }
                      }));
}

void SweepExperiment::onRecords(const std::vector<device::Record>& batch) {
    for (const auto& r : batch) {
        if (!run_.empty() && r.dacCode != run_.back().dacCode)
            closeRun();
        run_.push_back(r);
        lastTick_ = r.tick;
    }
    if (sequenceDone_ && lastTick_ >= endTick_)
        finish();
}

// A level is a run of records at one DAC code held for at least half the dwell; the
// slewed transitions between levels are shorter and are skipped.
void SweepExperiment::closeRun() {
    if (run_.empty())
        return;
    const double held = (run_.back().tick - run_.front().tick + 1) / servoRateHz_;
    if (held + 1.0 / servoRateHz_ >= 0.5 * p_.dwellS) {
        const auto n = run_.size();
        const auto k =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p_.averageFraction * n)));
        SweepPoint pt;
        pt.code = run_.front().dacCode;
        for (std::size_t i = n - k; i < n; ++i) {
            pt.volts += run_[i].volts;
            pt.counts += run_[i].counts;
            pt.positionNm += run_[i].positionNm;
        }
        pt.volts /= k;
        pt.counts /= k;
        pt.positionNm /= k;
        if (p_.direction == QLatin1String("up"))
            pt.ascending = true;
        else if (p_.direction == QLatin1String("down"))
            pt.ascending = false;
        else
            pt.ascending =
                points_.empty() || (points_.back().ascending && pt.code > points_.back().code);
        points_.push_back(pt);
    }
    run_.clear();
}

void SweepExperiment::finish() {
    closeRun();
    const auto n = static_cast<Eigen::Index>(points_.size());
    if (n < p_.degree + 1)
        return fail(tr("only %1 levels were recorded, too few for the fit").arg(n));
    Eigen::VectorXd u(n), y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        u(i) = points_[static_cast<std::size_t>(i)].code;
        y(i) = points_[static_cast<std::size_t>(i)].counts;
    }
    try {
        fit_ = ident::fitSteadyState(u, y, p_.degree);
    } catch (const std::exception& e) {
        return fail(tr("steady-state fit: %1").arg(QString::fromUtf8(e.what())));
    }
    QJsonObject result{{"levels", static_cast<int>(n)},
                       {"expected_levels", levelCount()},
                       {"fit", ident::polynomialFitToJson(fit_->all)},
                       {"has_branches", fit_->hasBranches},
                       {"hysteresis_percent", fit_->hysteresisPercent},
                       {"hysteresis_at_code", fit_->hysteresisAtU}};
    if (p_.degree == 1) {
        result.insert(QStringLiteral("slope"), fit_->all.coefficients[0]);
        result.insert(QStringLiteral("intercept"), fit_->all.coefficients[1]);
    }
    if (fit_->hasBranches) {
        result.insert(QStringLiteral("ascending"), ident::polynomialFitToJson(fit_->ascending));
        result.insert(QStringLiteral("descending"), ident::polynomialFitToJson(fit_->descending));
    }
    // Small sweeps carry their points; a full 65,536-level sweep is in the samples.
    if (n <= 2000) {
        QJsonArray pts;
        for (const auto& p : points_)
            pts.append(QJsonArray{p.code, p.volts, p.counts, p.positionNm, p.ascending ? 1 : -1});
        result.insert(QStringLiteral("points"), pts);
        result.insert(QStringLiteral("points_columns"),
                      QJsonArray{"code", "volts", "counts", "position_nm", "dir"});
    }
    if (n != levelCount())
        addWarning(tr("%1 levels recorded of %2 expected").arg(n).arg(levelCount()));
    complete(result);
}

// --- Open-loop verification -------------------------------------------------------------

QJsonObject VerifyExperiment::parameters() const {
    QJsonObject o{{"channel", channel_},
                  {"targets_counts", data::jsonArray(p_.targetsCounts)},
                  {"settle_s", p_.settleS},
                  {"average_s", p_.averageS},
                  {"range_counts", p_.rangeCounts},
                  {"inverse", usesHysteresis() ? "pi" : "poly"},
                  {"inverse_source", p_.inverseSource},
                  {"approach", p_.alternate ? "alternate" : "ascending"}};
    if (p_.alternate)
        o.insert(QStringLiteral("approach_s"), p_.approachS);
    // Only the inverse that ran: the PI model, the sweep's polynomial, or the line.
    if (usesHysteresis()) {
        o.insert(QStringLiteral("hysteresis"), hysteresisJson(p_.hysteresis));
    } else if (!p_.coefficients.empty()) {
        o.insert(QStringLiteral("coefficients"), data::jsonArray(p_.coefficients));
    } else {
        o.insert(QStringLiteral("slope"), p_.slope);
        o.insert(QStringLiteral("intercept"), p_.intercept);
    }
    return o;
}

QString VerifyExperiment::validateParameters() const {
    if (p_.targetsCounts.empty())
        return tr("targets: at least one is needed");
    if (!finite(p_.settleS) || p_.settleS < 0 || p_.settleS > 1e4)
        return tr("settle must be 0..1e4 s");
    if (!finite(p_.averageS) || p_.averageS <= 0 || p_.averageS > 1e4)
        return tr("average must be in (0, 1e4] s");
    if (!finite(p_.rangeCounts) || p_.rangeCounts <= 0)
        return tr("the output range must be > 0 counts");
    if (p_.alternate && (!finite(p_.approachS) || p_.approachS < 0 || p_.approachS > 1e4))
        return tr("approach-hold must be 0..1e4 s");
    if (usesHysteresis()) {
        if (const QString why = hysteresisRefusal(p_.hysteresis); !why.isEmpty())
            return why;
        for (double t : p_.targetsCounts)
            if (!finite(t))
                return tr("targets: %1 is not a number").arg(numberText(t));
        return {};
    }
    if (!finite(p_.slope) || p_.slope <= 0)
        return tr("slope must be > 0 counts per code");
    if (!finite(p_.intercept))
        return tr("intercept must be finite");
    const auto inv = inverse();
    if (!inv.valid())
        return tr("the static map cannot be inverted: %1").arg(QString::fromStdString(inv.error()));
    for (double t : p_.targetsCounts)
        if (!finite(t) || !inv.inputFor(t))
            return tr("targets: %1 counts is outside the reachable range %2..%3 counts")
                .arg(numberText(t), numberText(inv.outputFor(0)),
                     numberText(inv.outputFor(kDacMax)));
    return {};
}

control::OpenLoopInverse VerifyExperiment::inverse() const {
    if (!p_.coefficients.empty())
        return control::OpenLoopInverse::fromPolynomial(p_.coefficients, 0, kDacMax);
    return control::OpenLoopInverse::fromLine(p_.slope, p_.intercept, 0, kDacMax);
}

void VerifyExperiment::begin() {
    targets_ = p_.targetsCounts;
    std::sort(targets_.begin(), targets_.end());
    inputs_.clear();
    if (!usesHysteresis()) {
        const auto inv = inverse();
        for (double t : targets_)
            inputs_.push_back(std::round(*inv.inputFor(t)));
    }
    measured_.clear();
    index_ = 0;
    if (!usesHysteresis())
        return startRecording();
    // The model first, read back; then the feedforward on and the calibration that turns
    // the targets (counts) into the positions SOUR:POS takes (nm).
    device_.setHysteresisModel(
        channel_, p_.hysteresis, step(tr("sending the hysteresis model"), [this] {
            device_.setHysteresisState(
                channel_, true, step(tr("switching the hysteresis inverse on"), [this] {
                    device_.calibration(
                        channel_, value<device::Calibration>(tr("reading the calibration"),
                                                             [this](const device::Calibration& c) {
                                                                 calibration_ = c;
                                                                 startRecording();
                                                             }));
                }));
        }));
}

void VerifyExperiment::startRecording() {
    const int decimation = std::max(1, static_cast<int>(std::lround(0.05 * servoRateHz_)));
    // The decimation first, then the tick (see InitExperiment::begin).
    device_.startRecorder(
        decimation, step(tr("configuring the recorder"), [this, decimation] {
            device_.deviceTick(
                value<quint64>(tr("reading the device time"), [this, decimation](quint64 from) {
                    startRecorder(decimation, from,
                                  [this](const std::vector<device::Record>& b) { onRecords(b); });
                    applyNext();
                }));
        }));
}

void VerifyExperiment::applyNext() {
    levelStart_ = -1;
    sum_ = 0;
    n_ = 0;
    waiting_ = true;
    if (!p_.alternate) {
        approaching_ = false;
        return applyTarget();
    }
    // Even targets from below, odd ones from above: the approach wipes the loop's memory
    // down to one branch, which a target then meets as a sweep would.
    approaching_ = true;
    const double volts = index_ % 2 == 0 ? 0.0 : kFullScaleVolts;
    device_.setVoltage(channel_, volts,
                       step(tr("approaching from %1 V").arg(volts), [this] { waiting_ = false; }));
}

void VerifyExperiment::applyTarget() {
    levelStart_ = -1;
    sum_ = 0;
    n_ = 0;
    waiting_ = true;
    approaching_ = false;
    if (usesHysteresis()) {
        const double nm = (targets_[index_] - calibration_.offsetCounts) * calibration_.nmPerCount;
        device_.setPositionNm(
            channel_, nm,
            step(tr("positioning at %1 nm").arg(numberText(nm)), [this] { waiting_ = false; }));
        return;
    }
    const int code = static_cast<int>(inputs_[index_]);
    device_.setDacCode(channel_, code,
                       step(tr("applying DAC code %1").arg(code), [this] { waiting_ = false; }));
}

void VerifyExperiment::onRecords(const std::vector<device::Record>& batch) {
    for (const auto& r : batch) {
        if (waiting_ || index_ >= targets_.size())
            return;
        if (approaching_) {
            // The approach starts when the slewed output reaches its end of the range.
            const int end = index_ % 2 == 0 ? 0 : kDacMax;
            if (levelStart_ < 0) {
                if (r.dacCode != end || r.mode != 0)
                    continue;
                levelStart_ = r.t;
            }
            if (r.t - levelStart_ >= p_.approachS) {
                applyTarget();
                return;
            }
            continue;
        }
        // The level starts when the output reaches its code, or, through the hysteresis
        // inverse, when the device records the target as its open-loop position.
        if (levelStart_ < 0) {
            const bool arrived =
                usesHysteresis()
                    ? std::abs(r.setpointCounts - targets_[index_]) < 0.5 && r.mode == 0
                    : r.dacCode == static_cast<int>(inputs_[index_]);
            if (!arrived)
                continue;
            levelStart_ = r.t;
        }
        const double since = r.t - levelStart_;
        reportProgress(
            (index_ + std::min(1.0, since / (p_.settleS + p_.averageS))) / targets_.size(),
            tr("verification: target %1 of %2").arg(index_ + 1).arg(targets_.size()));
        if (since < p_.settleS)
            continue;
        sum_ += r.counts;
        ++n_;
        if (since >= p_.settleS + p_.averageS) {
            measured_.push_back(sum_ / n_);
            if (usesHysteresis())
                inputs_.push_back(r.dacCode);  // what the inverse chose, settled
            if (++index_ < targets_.size()) {
                applyNext();
                return;
            }
            return finish();
        }
    }
}

void VerifyExperiment::finish() {
    QJsonArray out;
    double worst = 0;
    auto row = [&](double target, double input, double measured, double errorPercent) {
        out.append(QJsonObject{{"target_counts", target},
                               {"input_code", input},
                               {"measured_counts", measured},
                               {"error_counts", measured - target},
                               {"error_percent_of_range", errorPercent},
                               {"approach", !p_.alternate         ? "previous"
                                            : out.size() % 2 == 0 ? "below"
                                                                  : "above"}});
        worst = std::max(worst, errorPercent);
    };
    if (usesHysteresis()) {
        for (std::size_t k = 0; k < targets_.size(); ++k)
            row(targets_[k], inputs_[k], measured_[k],
                100.0 * std::abs(measured_[k] - targets_[k]) / p_.rangeCounts);
    } else {
        std::size_t k = 0;
        // The device measured already; verifyOpenLoop computes the eqs. (8)-(9) errors.
        const auto rows = control::verifyOpenLoop(
            inverse(), targets_, [this, &k](double) { return measured_[k++]; }, p_.rangeCounts);
        for (const auto& r : rows)
            row(r.target, r.input, r.measured, r.errorPercentOfRange);
    }
    const QJsonObject result{{"points", out}, {"max_error_percent_of_range", worst}};
    if (!usesHysteresis())
        return complete(result);
    // The feedforward goes off again (the output holds the last target, the model stays on
    // the device): a loop closed later runs what its operator chose, not this leftover.
    device_.setHysteresisState(
        channel_, false,
        step(tr("switching the hysteresis inverse off"), [this, result] { complete(result); }));
}

}  // namespace piezo::experiment
