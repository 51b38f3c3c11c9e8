// Stored-run readers: a sweep's inverse and PI model, the step record of a step test or
// an identification run, and the one decision of where Verify's inverse comes from.
#include "experiment/stored_runs.h"

#include "experiment/catalog_detail.h"
#include "experiment/kinds.h"
#include "ident/record_csv.h"
#include "protocol/contract.h"
#include "store/session_store.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace piezo::experiment {

namespace {

std::optional<InverseSource> inverseOf(const store::RunInfo& run) {
    if (!isKind(run.type, Kind::Sweep) || run.status != store::RunStatus::Completed)
        return std::nullopt;
    const QJsonArray c =
        run.result[QLatin1String("fit")].toObject()[QLatin1String("coefficients")].toArray();
    if (c.isEmpty())
        return std::nullopt;
    InverseSource s;
    for (const auto& x : c)
        s.coefficients.push_back(x.toDouble());
    s.source = QStringLiteral("sweep run %1").arg(run.id);
    s.runId = run.id;
    // The loop of an up-down sweep, fitted over its levels in the order they were run.
    const QJsonArray points = run.result[QLatin1String("points")].toArray();
    if (!run.result[QLatin1String("has_branches")].toBool()) {
        s.hysteresisError =
            tr("sweep run %1 ran one way; a hysteresis model needs direction updown").arg(run.id);
    } else if (points.isEmpty()) {
        s.hysteresisError =
            tr("sweep run %1 has more than 2000 levels and stored no points").arg(run.id);
    } else if (const int needed = 2 * kSweepHysteresisOperators + 2; points.size() < needed) {
        // What the operator must change: the levels per branch, through the increment.
        const double from = run.parameters[QLatin1String("from")].toDouble(0);
        const double to = run.parameters[QLatin1String("to")].toDouble(150);
        const double range = std::abs(to - from);
        // ops + 1 levels per branch: the increment at most range / ops, in 0.5 V steps.
        const double increment =
            std::max(0.5, std::floor(range / kSweepHysteresisOperators / 0.5) * 0.5);
        s.hysteresisError =
            tr("sweep run %1 has %2 levels (both branches); a %3-operator hysteresis model "
               "needs at least %4: run the sweep again with a smaller increment, for example "
               "%5 V over %6..%7 V")
                .arg(run.id)
                .arg(points.size())
                .arg(kSweepHysteresisOperators)
                .arg(needed)
                .arg(increment, 0, 'g', 4)
                .arg(from, 0, 'g', 4)
                .arg(to, 0, 'g', 4);
    } else {
        Eigen::VectorXd x(points.size()), y(points.size());
        for (qsizetype i = 0; i < points.size(); ++i) {
            const QJsonArray p = points[i].toArray();
            x(i) = p[0].toDouble();
            y(i) = p[2].toDouble();
        }
        const control::PrandtlIshlinskiiFit fit =
            control::fitPrandtlIshlinskii(x, y, kSweepHysteresisOperators);
        if (fit.error.empty()) {
            s.hysteresis = fit.model;
            s.hysteresisRmsCounts = fit.rmsError;
        } else {
            s.hysteresisError = tr("sweep run %1: hysteresis fit: %2")
                                    .arg(run.id)
                                    .arg(QString::fromStdString(fit.error));
        }
    }
    return s;
}

}  // namespace

std::optional<InverseSource> lastSweepInverse(store::SessionStore& store, int channel) {
    const auto runs = store.runs();
    for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
        if (it->parameters[QLatin1String("channel")].toInt() != channel)
            continue;
        if (auto s = inverseOf(*it))
            return s;
    }
    return std::nullopt;
}

std::optional<InverseSource> sweepInverse(store::SessionStore& store, qint64 runId,
                                          QString* error) {
    const auto run = store.run(runId);
    if (!run) {
        *error = tr("sweep-run: there is no run %1 in the session").arg(runId);
        return std::nullopt;
    }
    auto s = inverseOf(*run);
    if (!s)
        *error = tr("sweep-run: run %1 is not a completed sweep with a fit").arg(runId);
    return s;
}

std::optional<InverseSource> sessionHysteresis(store::SessionStore* store, int channel,
                                               qint64 sweepRun, QString* error) {
    std::optional<InverseSource> s;
    QString why;
    if (store && sweepRun > 0)
        s = sweepInverse(*store, sweepRun, &why);
    else if (store)
        s = lastSweepInverse(*store, channel);
    if (!s) {
        *error = why.isEmpty() ? tr("inverse: pi needs an up-down sweep of channel %1 in the "
                                    "session (run sweep with direction updown)")
                                     .arg(channel)
                               : why;
        return std::nullopt;
    }
    if (s->hysteresis.operators() == 0) {
        *error = tr("inverse: pi: %1").arg(s->hysteresisError);
        return std::nullopt;
    }
    s->source = tr("%1, PI model (%2 operators, fit %3 counts RMS)")
                    .arg(s->source)
                    .arg(s->hysteresis.operators())
                    .arg(s->hysteresisRmsCounts, 0, 'f', 1);
    return s;
}

std::optional<SessionInverseDesign> sessionInverseDesign(store::SessionStore* store, int channel,
                                                         const ident::TransferFunction& lineModel,
                                                         double restCode,
                                                         const control::TuningOptions& options,
                                                         QString* error) {
    const std::optional<InverseSource> s = sessionHysteresis(store, channel, 0, error);
    if (!s)
        return std::nullopt;
    if (s->coefficients.size() != 2 || !(s->coefficients[0] > 0)) {
        *error = tr("inverse: pi: %1 fitted no rising line; a design through the inverse "
                    "needs its slope")
                     .arg(s->source);
        return std::nullopt;
    }
    // The loop rises at most 3 x the step (2dof's classic limit): the return limit of that
    // rise, not of one to the top, which would refuse a small step from 0 V.
    const control::HysteresisTargetRange range = control::hysteresisTargetRange(
        s->hysteresis, restCode, 0, protocol::kDacMax, 3.0 * std::abs(options.step));
    return SessionInverseDesign{
        control::designThroughInverse(lineModel, s->coefficients[0], range, restCode,
                                      control::HysteresisMode::Feedforward, options),
        s->source};
}

std::vector<store::RunInfo> stepRuns(store::SessionStore& store) {
    std::vector<store::RunInfo> out;
    for (store::RunInfo& r : store.runs())
        if (r.status == store::RunStatus::Completed &&
            (isKind(r.type, Kind::Step) || isKind(r.type, Kind::Identify)))
            out.push_back(std::move(r));
    return out;
}

std::optional<StepRecord> stepRecord(store::SessionStore& store, qint64 runId, QString* error) {
    const auto run = store.run(runId);
    if (!run) {
        *error = tr("there is no run %1 in the session").arg(runId);
        return std::nullopt;
    }
    const bool identify = isKind(run->type, Kind::Identify);
    if ((!isKind(run->type, Kind::Step) && !identify) ||
        run->status != store::RunStatus::Completed) {
        *error = tr("run %1 is a %2 run (%3), not a completed step test or identification run")
                     .arg(runId)
                     .arg(run->type, store::runStatusName(run->status));
        return std::nullopt;
    }
    StepRecord rec;
    rec.runId = runId;
    rec.channel = run->parameters[QLatin1String("channel")].toInt(1);
    // An identification run records its initialization first: its step test is the last
    // `samples` records (the step's own result says how many).
    const QJsonObject step = identify ? run->result[QLatin1String("step")].toObject() : run->result;
    const qint64 stepSamples = step[QLatin1String("samples")].toInteger(0);
    const auto samples = store.samples(runId, rec.channel);
    if (samples.size() < 10 || stepSamples < 10) {
        *error = tr("run %1 has %2 samples on channel %3; a step test needs at least 10")
                     .arg(runId)
                     .arg(samples.size())
                     .arg(rec.channel);
        return std::nullopt;
    }
    const std::size_t n = std::min<std::size_t>(samples.size(), std::size_t(stepSamples));
    const std::size_t first = samples.size() - n;
    rec.t.resize(Eigen::Index(n));
    rec.data.u.resize(Eigen::Index(n));
    rec.data.y.resize(Eigen::Index(n));
    for (std::size_t k = 0; k < n; ++k) {
        const store::SampleRecord& s = samples[first + k];
        if (!s.dacCode || !s.counts) {
            *error = tr("run %1, sample %2 (t = %3 s): no %4; identification works in DAC codes "
                        "and sensor counts")
                         .arg(runId)
                         .arg(first + k + 1)
                         .arg(s.t, 0, 'f', 3)
                         .arg(!s.dacCode ? tr("DAC code") : tr("sensor counts"));
            return std::nullopt;
        }
        const auto i = Eigen::Index(k);
        rec.t(i) = s.t;
        rec.data.u(i) = *s.dacCode;
        rec.data.y(i) = *s.counts;
    }
    // A step through the device's PI inverse: its input is the line's code it positioned
    // to, u0's before the step and u1's from it, not the DAC codes the inverse chose.
    if (!identify && run->parameters[QLatin1String("inverse")].toString() == QLatin1String("pi")) {
        const double ts = run->parameters[QLatin1String("sample_s")].toDouble(0.01);
        const auto pre =
            Eigen::Index(std::lround(run->parameters[QLatin1String("pre_step_s")].toDouble() / ts));
        const double u0 = step[QLatin1String("u0_code")].toDouble();
        const double u1 = step[QLatin1String("u1_code")].toDouble();
        for (Eigen::Index i = 0; i < rec.data.u.size(); ++i)
            rec.data.u(i) = i < pre ? u0 : u1;
    }
    const std::vector<double> t(rec.t.data(), rec.t.data() + n);
    for (std::size_t k = 1; k < n; ++k)
        if (!(t[k] > t[k - 1])) {
            *error = tr("run %1, sample %2: time %3 s is not after the previous sample's")
                         .arg(runId)
                         .arg(first + k + 1)
                         .arg(t[k], 0, 'f', 4);
            return std::nullopt;
        }
    const ident::SamplingCheck sampling = ident::checkSampling(t);
    if (!sampling.even()) {
        const std::size_t k = sampling.firstUneven;
        *error = tr("run %1, sample %2: step %3 s differs from the sample time %4 s by more "
                    "than 1% (uneven sampling)")
                     .arg(runId)
                     .arg(first + k + 1)
                     .arg(t[k] - t[k - 1], 0, 'g', 6)
                     .arg(sampling.medianStep, 0, 'g', 6);
        return std::nullopt;
    }
    rec.data.ts = sampling.ts;
    rec.label = tr("%1 run %2, channel %3").arg(run->type).arg(runId).arg(rec.channel);
    return rec;
}

VerifyInverse verifyInverse(bool pi, bool lineGiven, int sweepRun, store::SessionStore* store,
                            int channel) {
    VerifyInverse v;
    v.sweepRun = sweepRun;
    if (pi) {
        // The PI inverse comes from a stored up-down sweep, never from a line.
        v.from = VerifyInverse::From::PiModel;
        if (lineGiven)
            v.error =
                tr("inverse: pi takes its model from a sweep; slope and intercept are "
                   "for poly");
        else
            v.inverse = sessionHysteresis(store, channel, sweepRun, &v.error);
        return v;
    }
    // Verify inverts the static curve this session measured last, as an operator who
    // has just swept the channel expects; a slope or intercept given explicitly wins,
    // and eq. (2) (their defaults) is the fall-back for a session without a sweep.
    if (lineGiven) {
        v.from = VerifyInverse::From::Line;
    } else if (store && sweepRun > 0) {
        v.from = VerifyInverse::From::SweepRun;
        v.inverse = sweepInverse(*store, sweepRun, &v.error);
    } else if (store) {
        v.inverse = lastSweepInverse(*store, channel);
        if (v.inverse)
            v.from = VerifyInverse::From::LastSweep;
    }
    return v;
}

}  // namespace piezo::experiment
