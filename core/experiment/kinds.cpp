// The registry of experiment kinds: per kind its factory, run summary, piezoctl text and
// inverse note, and at the end the one table that registers them (experimentKinds()).
#include "experiment/kinds.h"

#include "experiment/catalog_detail.h"
#include "experiment/stored_runs.h"
#include "ident/estimator.h"
#include "ident/table_io.h"
#include "store/records.h"

#include <QJsonArray>

#include <cmath>
#include <utility>

namespace piezo::experiment {

namespace {

QString fixed(const QJsonObject& r, const char* key, int prec) {
    return QString::number(r[QLatin1String(key)].toDouble(), 'f', prec);
}

// `inverse pi`'s model, or the refusal that names it.
std::optional<InverseSource> piModel(Reader& r, const FactoryContext& c, qint64 sweepRun) {
    QString why;
    auto s = sessionHysteresis(c.store, c.channel, sweepRun, &why);
    if (!s)
        r.fail(why);
    return s;
}

// The factory of a kind whose experiment takes its table's fields as they are read.
template <class Params, class E>
std::unique_ptr<Experiment> createFromFields(Reader& r, const FactoryContext& c) {
    Params p;
    if (!readFields(r, &p))
        return nullptr;
    return std::make_unique<E>(c.client, c.channel, p);
}

// ---- init

QString initSummary(const QJsonObject& r) {
    const QString zero =
        tr("zero %1 nm, std %2 nm").arg(fixed(r, "zero_nm", 2), fixed(r, "std_nm", 2));
    // A zero taken while the stack still moved (creeping back after a move) is not one.
    if (!r[QLatin1String("drift_warning")].toBool())
        return zero;
    const QString drifting = tr("%1; NOT AT REST: drifting %2 nm/s (%3 nm over %4 s)")
                                 .arg(zero, fixed(r, "drift_nm_per_s", 2), fixed(r, "drift_nm", 1),
                                      fixed(r, "duration_s", 1));
    if (r[QLatin1String("rest_after_s")].isDouble())
        return tr("%1: at rest %2 s after the readings began; initialize again after that wait")
            .arg(drifting, fixed(r, "rest_after_s", 1));
    if (r[QLatin1String("still_drifting_nm_per_s")].isDouble())
        return tr("%1: still %2 nm/s at the end of the watch; wait longer and initialize again")
            .arg(drifting, fixed(r, "still_drifting_nm_per_s", 2));
    return tr("%1: initialize again when the stack has settled").arg(drifting);
}

QString initText(const Experiment& e) {
    const QJsonObject& r = e.result();
    return QStringLiteral("zero position %1 nm (%2 counts), std %3 nm, drift %4 nm/s (%5 nm)%6\n")
        .arg(r["zero_nm"].toDouble(), 0, 'f', 3)
        .arg(r["zero_counts"].toDouble(), 0, 'f', 2)
        .arg(r["std_nm"].toDouble(), 0, 'f', 3)
        .arg(r["drift_nm_per_s"].toDouble(), 0, 'f', 4)
        .arg(r["drift_nm"].toDouble(), 0, 'f', 2)
        .arg(r["drift_warning"].toBool() ? QStringLiteral("  WARNING: drift") : QString());
}

// ---- sweep

QString sweepSummary(const QJsonObject& r) {
    return tr("slope %1, hysteresis %2%")
        .arg(r[QLatin1String("fit")]
                 .toObject()[QLatin1String("coefficients")]
                 .toArray()
                 .first()
                 .toDouble(),
             0, 'g', 6)
        .arg(fixed(r, "hysteresis_percent", 2));
}

QString sweepText(const Experiment& e) {
    const QJsonObject& r = e.result();
    return QStringLiteral(
               "%1 levels; y = %2 u %3 %4 (counts vs DAC code), R^2 %5; hysteresis %6% of "
               "range\n")
        .arg(r["levels"].toInt())
        .arg(r["slope"].toDouble(), 0, 'g', 6)
        .arg(r["intercept"].toDouble() < 0 ? "-" : "+")
        .arg(std::abs(r["intercept"].toDouble()), 0, 'f', 1)
        .arg(r["fit"].toObject()["r_squared"].toDouble(), 0, 'f', 6)
        .arg(r["hysteresis_percent"].toDouble(), 0, 'f', 2);
}

// ---- step

std::unique_ptr<Experiment> createStep(Reader& r, const FactoryContext& c) {
    StepParams p;
    if (!readFields(r, &p))
        return nullptr;
    if (r.text(QStringLiteral("inverse")) == QLatin1String("pi")) {
        const auto s = piModel(r, c, 0);
        if (!s)
            return nullptr;
        if (s->coefficients.size() != 2) {
            r.fail(tr("inverse: pi: %1 fitted a degree-%2 polynomial; the step needs its "
                      "line")
                       .arg(s->source)
                       .arg(s->coefficients.size() - 1));
            return nullptr;
        }
        p.hysteresis = s->hysteresis;
        p.slope = s->coefficients[0];
        p.intercept = s->coefficients[1];
        p.inverseSource = s->source;
    }
    return std::make_unique<StepExperiment>(c.client, c.channel, p);
}

QString stepSummary(const QJsonObject& r) {
    // A step recorded elsewhere (piezoctl import) has its record, not the test's figures.
    if (r[QLatin1String("imported")].toBool())
        return tr("imported, %1 samples").arg(r[QLatin1String("samples")].toInteger());
    return tr("gain %1 counts/code, settling %2 s")
        .arg(fixed(r, "static_gain", 4), fixed(r, "settling_time_s", 1));
}

QString stepText(const Experiment& e) {
    const QJsonObject& r = e.result();
    return QStringLiteral("%1 samples at %2 s, %3; %4 -> %5 counts, static gain %6 counts/code\n")
        .arg(r["samples"].toInt())
        .arg(r["ts"].toDouble())
        .arg(r["settled"].toBool() ? QStringLiteral("settled") : QStringLiteral("NOT settled"))
        .arg(r["y0_counts"].toDouble(), 0, 'f', 1)
        .arg(r["y1_counts"].toDouble(), 0, 'f', 1)
        .arg(r["static_gain"].toDouble(), 0, 'f', 4);
}

// ---- verify

bool verifyLineGiven(const Reader& r) {
    return r.has(QStringLiteral("slope")) || r.has(QStringLiteral("intercept"));
}

std::unique_ptr<Experiment> createVerify(Reader& r, const FactoryContext& c) {
    VerifyParams p;
    int sweepRun = 0;
    if (!(readFields(r, &p) && r.integer(QStringLiteral("sweep-run"), &sweepRun)))
        return nullptr;
    p.alternate = r.text(QStringLiteral("approach")) == QLatin1String("alternate");
    const VerifyInverse v = verifyInverse(r.text(QStringLiteral("inverse")) == QLatin1String("pi"),
                                          verifyLineGiven(r), sweepRun, c.store, c.channel);
    if (!v.error.isEmpty()) {
        r.fail(v.error);
        return nullptr;
    }
    switch (v.from) {
        case VerifyInverse::From::PiModel:
            p.hysteresis = v.inverse->hysteresis;
            p.inverseSource = v.inverse->source;
            break;
        case VerifyInverse::From::Line:
            p.inverseSource = QStringLiteral("slope/intercept");
            break;
        case VerifyInverse::From::SweepRun:
        case VerifyInverse::From::LastSweep:
            p.coefficients = v.inverse->coefficients;
            p.inverseSource = v.inverse->source;
            break;
        case VerifyInverse::From::Equation2:
            break;
    }
    return std::make_unique<VerifyExperiment>(c.client, c.channel, p);
}

QString verifySummary(const QJsonObject& r) {
    return tr("worst error %1% of range").arg(fixed(r, "max_error_percent_of_range", 3));
}

QString verifyText(const Experiment& e) {
    QString out;
    for (const auto& v : e.result()["points"].toArray()) {
        const auto o = v.toObject();
        out += QStringLiteral("target %1 counts  input %2  measured %3  error %4 (%5% of range)\n")
                   .arg(o["target_counts"].toDouble(), 0, 'f', 1)
                   .arg(o["input_code"].toDouble(), 0, 'f', 1)
                   .arg(o["measured_counts"].toDouble(), 0, 'f', 1)
                   .arg(o["error_counts"].toDouble(), 0, 'f', 1)
                   .arg(o["error_percent_of_range"].toDouble(), 0, 'f', 3);
    }
    return out;
}

QString verifyNote(const ParameterValues& values, store::SessionStore* store, int channel) {
    const bool pi = values.value(QStringLiteral("inverse")).toString() == QLatin1String("pi");
    const bool lineGiven =
        values.contains(QStringLiteral("slope")) || values.contains(QStringLiteral("intercept"));
    const int sweepRun = values.value(QStringLiteral("sweep-run")).toInt();
    if (!pi && !lineGiven && sweepRun > 0)  // the validation message says a missing run
        return tr("Inverse: the fit of sweep run %1.").arg(sweepRun);
    if (!pi && !lineGiven && !store)  // nothing to look in
        return {};
    // A line given with pi is refused; the validation message above says so.
    const VerifyInverse v = verifyInverse(pi, pi ? false : lineGiven, sweepRun, store, channel);
    switch (v.from) {
        case VerifyInverse::From::PiModel:
            // Any refusal the validation message above already says.
            return v.inverse ? tr("Inverse: the Prandtl-Ishlinskii model of %1, run on the "
                                  "device as its exact inverse; targets become positions.")
                                   .arg(v.inverse->source)
                             : tr("Inverse: the PI model needs an up-down sweep of this channel.");
        case VerifyInverse::From::Line:
            return tr("Inverse: the line of slope and intercept given here.");
        case VerifyInverse::From::LastSweep:
            return tr("Inverse: the fit of %1, the session's last sweep of this channel.")
                .arg(v.inverse->source);
        case VerifyInverse::From::SweepRun:  // said above, before any look-up
        case VerifyInverse::From::Equation2:
            break;
    }
    return tr("Inverse: eq. (2) (no completed sweep of this channel in the session).");
}

// ---- closed-loop

std::unique_ptr<Experiment> createClosedLoop(Reader& r, const FactoryContext& c) {
    ClosedLoopParams p;
    if (!readFields(r, &p))
        return nullptr;
    if (r.has(QStringLiteral("model"))) {
        QString why;
        if (!readModel(r.text(QStringLiteral("model")), &p, &why)) {
            r.fail(why);
            return nullptr;
        }
    }
    if (!readReferencePath(r, &p.reference))
        return nullptr;
    if (r.text(QStringLiteral("inverse")) == QLatin1String("pi")) {
        const auto s = piModel(r, c, 0);
        if (!s)
            return nullptr;
        p.hysteresis = s->hysteresis;
        p.hysteresisSource = s->source;
    }
    return std::make_unique<ClosedLoopExperiment>(c.client, c.channel, p);
}

QString closedLoopSummary(const QJsonObject& r) {
    const QJsonObject m = r[QLatin1String("measured")].toObject();
    if (m.contains(QLatin1String("settling_time_s")) &&
        !m[QLatin1String("settling_time_s")].isDouble())
        return tr("not settled within the run");
    if (m.contains(QLatin1String("settling_time_s")))
        return tr("settling %1 s (predicted %2 s)")
            .arg(m[QLatin1String("settling_time_s")].toDouble(), 0, 'f', 1)
            .arg(r[QLatin1String("predicted")]
                     .toObject()[QLatin1String("settling_time_s")]
                     .toDouble(),
                 0, 'f', 1);
    return tr("tracking RMS %1%")
        .arg(m[QLatin1String("tracking_rms_percent")].toDouble(), 0, 'f', 2);
}

QString closedLoopText(const Experiment& e) {
    const QJsonObject& r = e.result();
    const auto m = r["measured"].toObject(), p = r["predicted"].toObject();
    auto cell = [](const QJsonValue& v, int prec) {
        return v.isDouble() ? QString::number(v.toDouble(), 'f', prec) : QStringLiteral("-");
    };
    QString out = QStringLiteral("%1 from %2 nm to %3 nm; gains kp %4 ki %5 kd %6 n %7\n")
                      .arg(r["reference"].toObject()["shape"].toString())
                      .arg(r["reference"].toObject()["start_nm"].toDouble(), 0, 'f', 1)
                      .arg(r["reference"].toObject()["hi_nm"].toDouble(), 0, 'f', 1)
                      .arg(r["gains"].toObject()["kp"].toDouble())
                      .arg(r["gains"].toObject()["ki"].toDouble())
                      .arg(r["gains"].toObject()["kd"].toDouble())
                      .arg(r["gains"].toObject()["n"].toDouble());
    out += QStringLiteral("%1 %2 %3\n").arg("", -24).arg("measured", 12).arg("predicted", 12);
    const std::pair<const char*, int> rows[] = {
        {"rise_time_s", 2},           {"overshoot_percent", 2},
        {"undershoot_percent", 2},    {"settling_time_s", 1},
        {"steady_state_error_nm", 2}, {"tracking_rms_percent", 3},
        {"tracking_max_percent", 3},  {"peak_code", 0}};
    for (const auto& [key, prec] : rows)
        if (m.contains(QLatin1String(key)))
            out += QStringLiteral("%1 %2 %3\n")
                       .arg(QLatin1String(key), -24)
                       .arg(cell(m[QLatin1String(key)], prec), 12)
                       .arg(cell(p[QLatin1String(key)], prec), 12);
    out += QStringLiteral(
               "final %1 nm, output %2..%3 V; prediction off by %4 nm RMS (model: "
               "%5)\n")
               .arg(m["final_nm"].toDouble(), 0, 'f', 1)
               .arg(m["min_volts"].toDouble(), 0, 'f', 2)
               .arg(m["max_volts"].toDouble(), 0, 'f', 2)
               .arg(r["prediction_rms_nm"].toDouble(), 0, 'f', 2)
               .arg(r["model"].toObject()["source"].toString());
    return out;
}

// ---- identify

std::unique_ptr<Experiment> createIdentify(Reader& r, const FactoryContext& c) {
    IdentifyParams p;
    if (!(readFields(r, &p.init) && readFields(r, &p.step) &&
          r.number(QStringLiteral("margin"), &p.table.marginPercent)))
        return nullptr;
    return std::make_unique<IdentifyExperiment>(c.client, c.channel, p);
}

QString identifySummary(const QJsonObject& r) {
    const QJsonObject table = r[QLatin1String("table")].toObject();
    const int rec = table[QLatin1String("recommended")].toInt(-1);
    const QJsonObject m = table[QLatin1String("models")].toArray().at(rec).toObject();
    const double fit = m[QLatin1String("fit_percent")].toDouble();
    return rec < 0 ? tr("no stable model")
                   : tr("recommends %1p%2z%3, fit %4%, R² %5%")
                         .arg(m[QLatin1String("poles")].toInt())
                         .arg(m[QLatin1String("zeros")].toInt())
                         .arg(m[QLatin1String("delay")].toBool() ? QStringLiteral("+d") : QString())
                         .arg(ident::percentQText(fit), ident::percentQText(ident::r2PercentOf(m)));
}

QString identifyText(const Experiment& e) {
    const auto* identify = dynamic_cast<const IdentifyExperiment*>(&e);
    return identify && identify->table()
               ? QString::fromStdString(ident::tableToText(*identify->table()))
               : QString();
}

std::vector<ExperimentKind> registerKinds() {
    // The one place a kind's name meets its parts, in the order of Kind.
    std::vector<ExperimentKind> kinds{
        {Kind::Init, QStringLiteral("init"), initSpec(),
         createFromFields<InitParams, InitExperiment>, initSummary, initText, ResultLayout::Init},
        {Kind::Sweep, QStringLiteral("sweep"), sweepSpec(),
         createFromFields<SweepParams, SweepExperiment>, sweepSummary, sweepText,
         ResultLayout::Sweep},
        {Kind::Step, QStringLiteral("step"), stepSpec(), createStep, stepSummary, stepText,
         ResultLayout::Step},
        {Kind::Verify, QStringLiteral("verify"), verifySpec(), createVerify, verifySummary,
         verifyText, ResultLayout::Verify, true, verifyNote},
        {Kind::ClosedLoop, QStringLiteral("closed-loop"), closedLoopSpec(), createClosedLoop,
         closedLoopSummary, closedLoopText, ResultLayout::ClosedLoop},
        {Kind::Identify, QStringLiteral("identify"), identifySpec(), createIdentify,
         identifySummary, identifyText, ResultLayout::Identify},
    };
    for (ExperimentKind& k : kinds)
        k.spec.kind = k.name;
    return kinds;
}

}  // namespace

const std::vector<ExperimentKind>& experimentKinds() {
    static const std::vector<ExperimentKind> kinds = registerKinds();
    return kinds;
}

const ExperimentKind* findKind(const QString& name) {
    for (const auto& k : experimentKinds())
        if (k.name == name)
            return &k;
    return nullptr;
}

const ExperimentKind& kindEntry(Kind id) {
    return experimentKinds()[static_cast<std::size_t>(id)];
}

QString kindName(Kind id) {
    return kindEntry(id).name;
}

bool isKind(const QString& name, Kind id) {
    return kindEntry(id).name == name;
}

QString runSummary(const store::RunInfo& run) {
    const QJsonObject& r = run.result;
    if (r.isEmpty())
        return {};
    if (r[QLatin1String("partial")].toBool())
        return tr("partial: %1 samples").arg(r[QLatin1String("samples")].toInt());
    const ExperimentKind* kind = findKind(run.type);
    return kind ? kind->summary(r) : QString();
}

}  // namespace piezo::experiment
