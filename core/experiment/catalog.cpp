#include "experiment/catalog.h"

#include "control/cli_support.h"
#include "ident/record_csv.h"
#include "ident/table_io.h"
#include "store/session_store.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

namespace piezo::experiment {

namespace {

using Type = ParameterSpec::Type;

// The context lupdate gives the tr() and QT_TR_NOOP() of this namespace (the Reader's
// messages have their own, below).
QString tr(const char* text) {
    return QCoreApplication::translate("piezo::experiment", text);
}

ParameterSpec number(const char* key, const char* label, const char* unit, double def, double lo,
                     double hi, int decimals, const char* help) {
    return {QString::fromLatin1(key),
            tr(label),
            QString::fromUtf8(unit),
            Type::Number,
            def,
            lo,
            hi,
            decimals,
            {},
            tr(help)};
}

ParameterSpec optionalNumber(const char* key, const char* label, const char* unit, double lo,
                             double hi, int decimals, const char* help) {
    ParameterSpec p = number(key, label, unit, 0, lo, hi, decimals, help);
    p.defaultValue = QVariant();
    return p;
}

ParameterSpec integer(const char* key, const char* label, int def, int lo, int hi,
                      const char* help) {
    ParameterSpec p = number(key, label, "", def, lo, hi, 0, help);
    p.type = Type::Integer;
    return p;
}

// A line of text the experiment's reader parses (a transfer function, a list of pairs).
ParameterSpec text(const char* key, const char* label, const char* help) {
    ParameterSpec p = number(key, label, "", 0, 0, 0, 0, help);
    p.type = Type::Text;
    p.defaultValue = QVariant();
    return p;
}

ParameterSpec choice(const char* key, const char* label, QStringList choices, const char* help) {
    ParameterSpec p = number(key, label, "", 0, 0, 0, 0, help);
    p.type = Type::Choice;
    p.defaultValue = choices.value(0);
    p.choices = std::move(choices);
    return p;
}

// Initialization and step parameters are shared by init, step and identify.
std::vector<ParameterSpec> initParameters() {
    const InitParams d;
    return {
        integer("samples", QT_TR_NOOP("Samples"), d.samples, 2, 100000,
                QT_TR_NOOP("Readings averaged into the zero position (paper, section II: 100).")),
        number("period", QT_TR_NOOP("Period"), "s", d.periodS, 0.001, 60, 3,
               QT_TR_NOOP("Time between readings (paper, section II: every 50 ms).")),
        number("drift-warn", QT_TR_NOOP("Drift warning"), "nm", d.driftWarnNm, 0, 1e6, 1,
               QT_TR_NOOP("Warn when the position drifts by more than this during initialization "
                          "(the paper gives no figure).")),
        number("rest-watch", QT_TR_NOOP("Watch for rest"), "s", d.restWatchS, 0, 3600, 0,
               QT_TR_NOOP("When the readings drift, keep reading up to this long to measure when "
                          "the stack came to rest (the wait it needed); 0: stop at the warning.")),
    };
}

std::vector<ParameterSpec> stepParameters() {
    const StepParams d;
    return {
        number("from", QT_TR_NOOP("From"), "V", d.u0, 0, 150, 3,
               QT_TR_NOOP("Output before the step (0-150 V).")),
        number("to", QT_TR_NOOP("To"), "V", d.u1, 0, 150, 3,
               QT_TR_NOOP("Output after the step; the paper gives no level: half the range.")),
        number("max-duration", QT_TR_NOOP("Max duration"), "s", d.maxDurationS, 1, 1e5, 0,
               QT_TR_NOOP("The record ends when the response settles or after this time (eq. (1) "
                          "settles in about 322 s).")),
        number("sample", QT_TR_NOOP("Sample time"), "s", d.sampleS, 0.001, 10, 3,
               QT_TR_NOOP("One record every sample time (paper, section II: 10 ms).")),
        number("pre-step", QT_TR_NOOP("Before the step"), "s", d.preStepS, 0, 1000, 1,
               QT_TR_NOOP("Time at the first level before the step, for the offset.")),
        number("window", QT_TR_NOOP("Settling window"), "s", d.windowS, 0.001, 1e4, 1,
               QT_TR_NOOP("Moving-average window of the settling detector.")),
        number("hold", QT_TR_NOOP("Settling hold"), "s", d.holdS, 0, 1e4, 1,
               QT_TR_NOOP("The average must stay in the band this long to count as settled.")),
        number("band", QT_TR_NOOP("Settling band"), "", d.band, 0.001, 0.5, 3,
               QT_TR_NOOP("Settling band as a fraction of the step (0.02 = 2%)."))};
}

std::vector<ExperimentSpec> buildCatalog() {
    std::vector<ExperimentSpec> c;
    c.push_back({QStringLiteral("init"), tr("Initialization"),
                 tr("0 V, read the displacement every 50 ms 100 times and average: the zero "
                    "position (paper, section II)."),
                 initParameters()});
    {
        const SweepParams d;
        c.push_back(
            {QStringLiteral("sweep"),
             tr("Steady-state sweep"),
             tr("A staircase over the voltage range run by the device, each level averaged: "
                "the static curve of eq. (2) and the hysteresis loop of Fig. 5."),
             {number("from", QT_TR_NOOP("From"), "V", d.fromV, 0, 150, 3,
                     QT_TR_NOOP("First level (0-150 V).")),
              number("to", QT_TR_NOOP("To"), "V", d.toV, 0, 150, 3,
                     QT_TR_NOOP("Last level (0-150 V).")),
              number("increment", QT_TR_NOOP("Increment"), "V", d.incrementV, 0.0023, 150, 4,
                     QT_TR_NOOP(
                         "Step between levels; the paper's 2.3 mV is one DAC code (a full sweep "
                         "then has 65,536 levels per branch). Use a few volts for a quick look.")),
              number(
                  "dwell", QT_TR_NOOP("Dwell"), "s", d.dwellS, 0.001, 1e4, 3,
                  QT_TR_NOOP("Time per level; its last half is averaged (the paper gives none).")),
              choice("direction", QT_TR_NOOP("Direction"),
                     {QStringLiteral("updown"), QStringLiteral("up"), QStringLiteral("down")},
                     QT_TR_NOOP("updown sweeps up then down, which shows the hysteresis loop."))}});
    }
    {
        std::vector<ParameterSpec> p = stepParameters();
        p.push_back(choice(
            "inverse", QT_TR_NOOP("Inverse"), {QStringLiteral("none"), QStringLiteral("pi")},
            QT_TR_NOOP("pi: through the PI model of the session's last up-down sweep, run on the "
                       "device: from the displacement the sweep's line gives at From to the one "
                       "at To; the record's input is the line's codes, the plant a "
                       "compensated loop controls.")));
        p.push_back(number("settle", QT_TR_NOOP("Settle"), "s", StepParams{}.settleS, 0, 1e4, 0,
                           QT_TR_NOOP("pi: the stack moves from rest to From's displacement "
                                      "first; the record starts this long after.")));
        c.push_back({QStringLiteral("step"), tr("Step test"),
                     tr("A voltage step run by the device, recorded every 10 ms until the response "
                        "settles: the data TABLE I is identified from (paper, section III)."),
                     std::move(p)});
    }
    {
        const VerifyParams d;
        c.push_back(
            {QStringLiteral("verify"),
             tr("Open-loop verification"),
             tr("Each target displacement is turned into a voltage by the inverse of the static "
                "curve (eq. (7)), applied, and compared with what the stack reaches (eqs. "
                "(8)-(9))."),
             {{QStringLiteral("targets"),
               tr("Targets"),
               QStringLiteral("counts"),
               Type::NumberList,
               QStringLiteral("17779,57220"),
               0,
               0,
               0,
               {},
               tr("Target outputs in sensor counts, comma separated (the paper's 17779 and "
                  "57220).")},
              integer("sweep-run", QT_TR_NOOP("Sweep run"), 0, 0, 1 << 30,
                      QT_TR_NOOP("The stored sweep whose fit is inverted; 0: the session's last "
                                 "completed sweep of the channel, else eq. (2).")),
              optionalNumber(
                  "slope", QT_TR_NOOP("Slope"), "counts/code", 1e-6, 1e6, 5,
                  QT_TR_NOOP("Eq. (2)'s slope (1.3); given, it replaces the sweep's fit.")),
              optionalNumber(
                  "intercept", QT_TR_NOOP("Intercept"), "counts", -1e9, 1e9, 1,
                  QT_TR_NOOP("Eq. (2)'s intercept (-2634.6); given, it replaces the sweep's "
                             "fit.")),
              number(
                  "settle", QT_TR_NOOP("Settle"), "s", d.settleS, 0, 1e4, 0,
                  QT_TR_NOOP("Wait after applying each input (eq. (1) settles in about 322 s).")),
              number("average", QT_TR_NOOP("Average"), "s", d.averageS, 0.05, 1e4, 1,
                     QT_TR_NOOP("Then average the output this long.")),
              choice("inverse", QT_TR_NOOP("Inverse"),
                     {QStringLiteral("poly"), QStringLiteral("pi")},
                     QT_TR_NOOP("poly: the sweep's polynomial (eq. (7)), applied as DAC codes; pi: "
                                "the Prandtl-Ishlinskii model of an up-down sweep, run on the "
                                "device as its exact inverse.")),
              choice("approach", QT_TR_NOOP("Approach"),
                     {QStringLiteral("ascending"), QStringLiteral("alternate")},
                     QT_TR_NOOP("ascending: each target from the one below it (the paper's); "
                                "alternate: from 0 V and from 150 V in turn.")),
              number("approach-hold", QT_TR_NOOP("Approach hold"), "s", d.approachS, 0, 1e4, 1,
                     QT_TR_NOOP("alternate: how long 0 V or 150 V is held before a target."))}});
    }
    {
        const ClosedLoopParams d;
        c.push_back(
            {QStringLiteral("closed-loop"),
             tr("Closed-loop test"),
             tr("The PID runs on the device against a reference; the measured response is "
                "compared with the simulation of the identified model (section IV-C, Fig. 6)."),
             {number("kp", QT_TR_NOOP("Kp"), "codes/count", d.kp, 0, 1e6, 5,
                     QT_TR_NOOP("Proportional gain (the paper's 0.25).")),
              number("ki", QT_TR_NOOP("Ki"), "codes/(count s)", d.ki, 0, 1e6, 6,
                     QT_TR_NOOP("Integral gain (the paper's 0.005).")),
              number("kd", QT_TR_NOOP("Kd"), "codes s/count", d.kd, 0, 1e6, 5,
                     QT_TR_NOOP("Derivative gain (the paper's 1).")),
              number("n", QT_TR_NOOP("N"), "rad/s", d.n, 0.001, 1e6, 3,
                     QT_TR_NOOP("Derivative filter (the paper: any small filter).")),
              number("b", QT_TR_NOOP("b"), "", d.b, 0, 1, 2,
                     QT_TR_NOOP("Setpoint weight of the P term, 0..1 (1: the error).")),
              number("c", QT_TR_NOOP("c"), "", d.c, 0, 1, 2,
                     QT_TR_NOOP(
                         "Setpoint weight of the D term, 0..1 (0: derivative on the measurement, "
                         "the device's default; the tuning methods design for 1).")),
              choice("reference", QT_TR_NOOP("Reference"),
                     {QStringLiteral("step"), QStringLiteral("triangle"), QStringLiteral("sine")},
                     QT_TR_NOOP("The reference the device's sequence generator runs.")),
              optionalNumber(
                  "setpoint", QT_TR_NOOP("Setpoint"), "nm", -1e6, 1e6, 1,
                  QT_TR_NOOP("Step target; empty: the present position plus the step size.")),
              number("step-size", QT_TR_NOOP("Step size"), "nm", d.stepNm, -1e6, 1e6, 1,
                     QT_TR_NOOP("The step above the present position when no setpoint is given.")),
              number("amplitude", QT_TR_NOOP("Amplitude"), "nm", d.amplitudeNm, 0, 1e6, 1,
                     QT_TR_NOOP("Triangle: peak to peak; sine: peak.")),
              optionalNumber(
                  "offset", QT_TR_NOOP("Offset"), "nm", -1e6, 1e6, 1,
                  QT_TR_NOOP("Triangle: its minimum; sine: its centre; empty: the present "
                             "position.")),
              number("period", QT_TR_NOOP("Period"), "s", d.periodS, 0.01, 1e5, 1,
                     QT_TR_NOOP("Triangle and sine period.")),
              integer("cycles", QT_TR_NOOP("Cycles"), d.cycles, 1, 1000,
                      QT_TR_NOOP("Triangle and sine cycles.")),
              number("from", QT_TR_NOOP("From"), "V", d.fromV, 0, 150, 3,
                     QT_TR_NOOP("The loop closes at rest here (0: at 0 V): an undershoot needs "
                                "room below the start.")),
              number("settle", QT_TR_NOOP("Settle"), "s", d.settleS, 0, 1e4, 0,
                     QT_TR_NOOP("From above 0 V: held this long in open loop first.")),
              number("pre-step", QT_TR_NOOP("Before the step"), "s", d.preStepS, 0, 1e4, 1,
                     QT_TR_NOOP("The loop holds the present position this long first.")),
              number(
                  "duration", QT_TR_NOOP("Duration"), "s", d.durationS, 0.1, 1e5, 0,
                  QT_TR_NOOP("Record after the step (the paper's loop settles in about 517 s).")),
              number("sample", QT_TR_NOOP("Sample time"), "s", d.sampleS, 0.001, 10, 3,
                     QT_TR_NOOP("One record every sample time.")),
              {QStringLiteral("model"),
               tr("Model"),
               QString(),
               Type::File,
               QVariant(),
               0,
               0,
               0,
               {},
               tr("The model the prediction simulates: NUM/DEN[:DELAY] or a file from piezoctl "
                  "identify --format json (its recommended model); empty: eq. (1) at eq. "
                  "(2)'s gain.")},
              text("setpoint-filter", QT_TR_NOOP("Setpoint filter"),
                   QT_TR_NOOP("Reference path of a 2dof design, as piezoctl tune --method 2dof "
                              "writes it: the setpoint filter Fr(s) as NUM/DEN[:DELAY], DC gain 1 "
                              "(piezoctl simulate-pid --setpoint-filter). The device runs it for "
                              "the step, and the prediction too. Empty: the PID alone.")),
              text("feedforward-filter", QT_TR_NOOP("Feedforward filter"),
                   QT_TR_NOOP("The 2dof design's feedforward Fu(s) as NUM/DEN or a constant "
                              "A/B, DAC codes per count, added to the PID's output (piezoctl "
                              "simulate-pid --feedforward-filter).")),
              text("impulses", QT_TR_NOOP("Impulses"),
                   QT_TR_NOOP("The 2dof design's impulse shaper as T:A,T:A,... (seconds and "
                              "amplitudes summing to 1); empty: the setpoint unshaped.")),
              choice("inverse", QT_TR_NOOP("Inverse"),
                     {QStringLiteral("none"), QStringLiteral("pi")},
                     QT_TR_NOOP("pi: the PI model of the session's last up-down sweep runs on the "
                                "device as feedforward (PID + PI inverse); the model should then "
                                "be identified through it (a step test with inverse pi)."))}});
    }
    {
        std::vector<ParameterSpec> p = initParameters();
        p.resize(2);  // samples, period
        for (auto& s : stepParameters())
            if (s.key == QLatin1String("from") || s.key == QLatin1String("to") ||
                s.key == QLatin1String("max-duration") || s.key == QLatin1String("sample"))
                p.push_back(s);
        p.push_back(
            number("margin", QT_TR_NOOP("Margin"), "points", 4, 0, 100, 1,
                   QT_TR_NOOP("A structure with more parameters is recommended only if its fit "
                              "is this many points better.")));
        c.push_back({QStringLiteral("identify"), tr("Identification run"),
                     tr("Initialization, then a step test, then TABLE I and the recommended "
                        "model (paper, section III)."),
                     std::move(p)});
    }
    return c;
}

// Reads values into typed fields, naming the first one that is not usable.
class Reader {
public:
    static QString tr(const char* text) {
        return QCoreApplication::translate("piezo::experiment::Reader", text);
    }
    Reader(const ExperimentSpec& spec, const ParameterValues& values, QString* error)
        : spec_(spec), values_(values), error_(error) {}

    bool checkKeys() {
        for (auto it = values_.begin(); it != values_.end(); ++it) {
            if (spec_.find(it.key()))
                continue;
            QStringList keys;
            for (const auto& p : spec_.parameters)
                keys << p.key;
            return fail(tr("'%1' is not a parameter of %2 (%3)")
                            .arg(it.key(), spec_.kind, keys.join(QStringLiteral(", "))));
        }
        return true;
    }
    bool has(const QString& key) const {
        return values_.contains(key) && !values_.value(key).toString().trimmed().isEmpty();
    }
    QString text(const QString& key) const {
        if (has(key))
            return values_.value(key).toString().trimmed();
        return spec_.find(key) ? spec_.find(key)->defaultValue.toString() : QString();
    }
    bool number(const QString& key, double* out) {
        if (!has(key))
            return true;
        bool ok = false;
        const double v = values_.value(key).toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return fail(
                tr("%1 must be a number, not '%2'").arg(key, values_.value(key).toString()));
        *out = v;
        return true;
    }
    bool optionalNumber(const QString& key, std::optional<double>* out) {
        if (!has(key))
            return true;
        double v = 0;
        if (!number(key, &v))
            return false;
        *out = v;
        return true;
    }
    bool integer(const QString& key, int* out) {
        double v = *out;
        if (!number(key, &v))
            return false;
        if (v != std::floor(v) || std::abs(v) > 2e9)
            return fail(
                tr("%1 must be a whole number, not '%2'").arg(key, values_.value(key).toString()));
        *out = static_cast<int>(v);
        return true;
    }
    bool list(const QString& key, std::vector<double>* out) {
        if (!has(key))
            return true;
        out->clear();
        for (const auto& part : text(key).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double v = part.trimmed().toDouble(&ok);
            if (!ok || !std::isfinite(v))
                return fail(tr("%1: '%2' is not a number").arg(key, part.trimmed()));
            out->push_back(v);
        }
        return true;
    }
    bool fail(const QString& why) {
        if (error_)
            *error_ = why;
        return false;
    }

private:
    const ExperimentSpec& spec_;
    const ParameterValues& values_;
    QString* error_;
};

bool readInit(Reader& r, InitParams* p) {
    return r.integer(QStringLiteral("samples"), &p->samples) &&
           r.number(QStringLiteral("period"), &p->periodS) &&
           r.number(QStringLiteral("drift-warn"), &p->driftWarnNm) &&
           r.number(QStringLiteral("rest-watch"), &p->restWatchS);
}

bool readStep(Reader& r, StepParams* p) {
    return r.number(QStringLiteral("from"), &p->u0) && r.number(QStringLiteral("to"), &p->u1) &&
           r.number(QStringLiteral("max-duration"), &p->maxDurationS) &&
           r.number(QStringLiteral("sample"), &p->sampleS) &&
           r.number(QStringLiteral("pre-step"), &p->preStepS) &&
           r.number(QStringLiteral("window"), &p->windowS) &&
           r.number(QStringLiteral("hold"), &p->holdS) &&
           r.number(QStringLiteral("band"), &p->band);
}

// The reference path of a 2dof design: both filters or neither, the impulses only with
// them; each parsed by the reader piezoctl simulate-pid uses. Whether the path can run is
// the experiment's validate() (control::validateReferenceFilter).
bool readReferencePath(Reader& r, control::ReferenceFilter* f) {
    const QString sp = QStringLiteral("setpoint-filter"), ff = QStringLiteral("feedforward-filter"),
                  im = QStringLiteral("impulses");
    if (!r.has(sp) && !r.has(ff) && !r.has(im))
        return true;
    if (!r.has(sp) || !r.has(ff))
        return r.fail(tr("%1: a reference path needs both %2 and %3 (as piezoctl tune --method "
                         "2dof writes them)")
                          .arg(r.has(sp) ? ff : sp, sp, ff));
    std::string why;
    for (auto [key, part] : {std::pair{sp, &f->setpoint}, std::pair{ff, &f->feedforward}}) {
        const auto g = control::parseReferenceFilterPart(r.text(key).toStdString(), &why);
        if (!g)
            return r.fail(tr("%1: %2").arg(key, QString::fromStdString(why)));
        *part = *g;
    }
    const auto impulses = control::parseShaperImpulses(r.text(im).toStdString(), &why);
    if (!impulses)
        return r.fail(tr("%1: %2").arg(im, QString::fromStdString(why)));
    f->impulses = *impulses;
    return true;
}

// NUM/DEN[:DELAY] or a file from `piezoctl identify --format json` (its recommended
// model), read by the one reader piezoctl tune and simulate-pid use.
bool readModel(const QString& argument, ClosedLoopParams* p, QString* error) {
    std::string why;
    const auto g = control::modelFromArgument(argument.toStdString(), &why);
    if (!g) {
        *error = tr("model: %1").arg(QString::fromStdString(why));
        return false;
    }
    p->model = *g;
    const ident::Structure s{g->poles(), g->zeros(), g->delay > 0};
    p->modelSource =
        QFileInfo(argument).isFile()
            ? QStringLiteral("%1 (%2)").arg(argument, QString::fromStdString(s.label()))
            : tr("G(s) = %1").arg(QString::fromStdString(g->toString()));
    return true;
}

std::optional<InverseSource> inverseOf(const store::RunInfo& run) {
    if (run.type != QLatin1String("sweep") || run.status != store::RunStatus::Completed)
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

const ParameterSpec* ExperimentSpec::find(const QString& key) const {
    for (const auto& p : parameters)
        if (p.key == key)
            return &p;
    return nullptr;
}

const std::vector<ExperimentSpec>& catalog() {
    static const std::vector<ExperimentSpec> c = buildCatalog();
    return c;
}

const ExperimentSpec* findExperiment(const QString& kind) {
    for (const auto& e : catalog())
        if (e.kind == kind)
            return &e;
    return nullptr;
}

QString kindTitle(const QString& kind) {
    const ExperimentSpec* spec = findExperiment(kind);
    return spec ? spec->title : kind;
}

QStringList allParameterKeys() {
    QStringList keys;
    for (const auto& e : catalog())
        for (const auto& p : e.parameters)
            if (!keys.contains(p.key))
                keys << p.key;
    return keys;
}

ParameterValues defaultValues(const QString& kind) {
    ParameterValues v;
    if (const auto* spec = findExperiment(kind))
        for (const auto& p : spec->parameters)
            if (!p.optional())
                v.insert(p.key, p.defaultValue);
    return v;
}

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

std::vector<store::RunInfo> stepRuns(store::SessionStore& store) {
    std::vector<store::RunInfo> out;
    for (store::RunInfo& r : store.runs())
        if (r.status == store::RunStatus::Completed &&
            (r.type == QLatin1String("step") || r.type == QLatin1String("identify")))
            out.push_back(std::move(r));
    return out;
}

std::optional<StepRecord> stepRecord(store::SessionStore& store, qint64 runId, QString* error) {
    const auto run = store.run(runId);
    if (!run) {
        *error = tr("there is no run %1 in the session").arg(runId);
        return std::nullopt;
    }
    const bool identify = run->type == QLatin1String("identify");
    if ((run->type != QLatin1String("step") && !identify) ||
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

std::unique_ptr<Experiment> createExperiment(const QString& kind, device::DeviceClient& client,
                                             int channel, const ParameterValues& values,
                                             store::SessionStore* store, QString* error) {
    const ExperimentSpec* spec = findExperiment(kind);
    if (!spec) {
        QStringList kinds;
        for (const auto& e : catalog())
            kinds << e.kind;
        if (error)
            *error = tr("unknown experiment '%1' (%2)").arg(kind, kinds.join(QStringLiteral(", ")));
        return nullptr;
    }
    Reader r(*spec, values, error);
    if (!r.checkKeys())
        return nullptr;
    // `inverse pi`'s model, or the refusal that names it.
    auto piModel = [&](qint64 sweepRun) {
        QString why;
        auto s = sessionHysteresis(store, channel, sweepRun, &why);
        if (!s)
            r.fail(why);
        return s;
    };
    if (kind == QLatin1String("init")) {
        InitParams p;
        if (!readInit(r, &p))
            return nullptr;
        return std::make_unique<InitExperiment>(client, channel, p);
    }
    if (kind == QLatin1String("step")) {
        StepParams p;
        if (!readStep(r, &p))
            return nullptr;
        if (r.text(QStringLiteral("inverse")) == QLatin1String("pi")) {
            const auto s = piModel(0);
            if (!s)
                return nullptr;
            if (s->coefficients.size() != 2) {
                r.fail(tr("inverse: pi: %1 fitted a degree-%2 polynomial; the step needs its "
                          "line")
                           .arg(s->source)
                           .arg(s->coefficients.size() - 1));
                return nullptr;
            }
            if (!r.number(QStringLiteral("settle"), &p.settleS))
                return nullptr;
            p.hysteresis = s->hysteresis;
            p.slope = s->coefficients[0];
            p.intercept = s->coefficients[1];
            p.inverseSource = s->source;
        }
        return std::make_unique<StepExperiment>(client, channel, p);
    }
    if (kind == QLatin1String("sweep")) {
        SweepParams p;
        if (!(r.number(QStringLiteral("from"), &p.fromV) &&
              r.number(QStringLiteral("to"), &p.toV) &&
              r.number(QStringLiteral("increment"), &p.incrementV) &&
              r.number(QStringLiteral("dwell"), &p.dwellS)))
            return nullptr;
        p.direction = r.text(QStringLiteral("direction"));
        return std::make_unique<SweepExperiment>(client, channel, p);
    }
    if (kind == QLatin1String("verify")) {
        VerifyParams p;
        int sweepRun = 0;
        if (!(r.list(QStringLiteral("targets"), &p.targetsCounts) &&
              r.integer(QStringLiteral("sweep-run"), &sweepRun) &&
              r.number(QStringLiteral("slope"), &p.slope) &&
              r.number(QStringLiteral("intercept"), &p.intercept) &&
              r.number(QStringLiteral("settle"), &p.settleS) &&
              r.number(QStringLiteral("average"), &p.averageS) &&
              r.number(QStringLiteral("approach-hold"), &p.approachS)))
            return nullptr;
        p.alternate = r.text(QStringLiteral("approach")) == QLatin1String("alternate");
        const bool lineGiven = r.has(QStringLiteral("slope")) || r.has(QStringLiteral("intercept"));
        if (r.text(QStringLiteral("inverse")) == QLatin1String("pi")) {
            // The PI inverse comes from a stored up-down sweep, never from a line.
            if (lineGiven) {
                r.fail(
                    tr("inverse: pi takes its model from a sweep; slope and intercept are "
                       "for poly"));
                return nullptr;
            }
            const auto s = piModel(sweepRun);
            if (!s)
                return nullptr;
            p.hysteresis = s->hysteresis;
            p.inverseSource = s->source;
            return std::make_unique<VerifyExperiment>(client, channel, p);
        }
        // Verify inverts the static curve this session measured last, as an operator who
        // has just swept the channel expects; a slope or intercept given explicitly wins,
        // and eq. (2) (their defaults) is the fall-back for a session without a sweep.
        if (lineGiven) {
            p.inverseSource = QStringLiteral("slope/intercept");
        } else if (store && sweepRun > 0) {
            QString why;
            const auto s = sweepInverse(*store, sweepRun, &why);
            if (!s) {
                r.fail(why);
                return nullptr;
            }
            p.coefficients = s->coefficients;
            p.inverseSource = s->source;
        } else if (store) {
            if (const auto s = lastSweepInverse(*store, channel)) {
                p.coefficients = s->coefficients;
                p.inverseSource = s->source;
            }
        }
        return std::make_unique<VerifyExperiment>(client, channel, p);
    }
    if (kind == QLatin1String("closed-loop")) {
        ClosedLoopParams p;
        if (!(r.number(QStringLiteral("kp"), &p.kp) && r.number(QStringLiteral("ki"), &p.ki) &&
              r.number(QStringLiteral("kd"), &p.kd) && r.number(QStringLiteral("n"), &p.n) &&
              r.number(QStringLiteral("b"), &p.b) && r.number(QStringLiteral("c"), &p.c) &&
              r.optionalNumber(QStringLiteral("setpoint"), &p.setpointNm) &&
              r.number(QStringLiteral("step-size"), &p.stepNm) &&
              r.number(QStringLiteral("amplitude"), &p.amplitudeNm) &&
              r.optionalNumber(QStringLiteral("offset"), &p.offsetNm) &&
              r.number(QStringLiteral("period"), &p.periodS) &&
              r.integer(QStringLiteral("cycles"), &p.cycles) &&
              r.number(QStringLiteral("pre-step"), &p.preStepS) &&
              r.number(QStringLiteral("from"), &p.fromV) &&
              r.number(QStringLiteral("settle"), &p.settleS) &&
              r.number(QStringLiteral("duration"), &p.durationS) &&
              r.number(QStringLiteral("sample"), &p.sampleS)))
            return nullptr;
        p.shape = r.text(QStringLiteral("reference"));
        if (r.has(QStringLiteral("model")) &&
            !readModel(r.text(QStringLiteral("model")), &p, error))
            return nullptr;
        if (!readReferencePath(r, &p.reference))
            return nullptr;
        if (r.text(QStringLiteral("inverse")) == QLatin1String("pi")) {
            const auto s = piModel(0);
            if (!s)
                return nullptr;
            p.hysteresis = s->hysteresis;
            p.hysteresisSource = s->source;
        }
        return std::make_unique<ClosedLoopExperiment>(client, channel, p);
    }
    IdentifyParams p;
    if (!(readInit(r, &p.init) && readStep(r, &p.step) &&
          r.number(QStringLiteral("margin"), &p.table.marginPercent)))
        return nullptr;
    return std::make_unique<IdentifyExperiment>(client, channel, p);
}

QString checkParameters(const QString& kind, int channel, const ParameterValues& values,
                        store::SessionStore* store) {
    device::DeviceClient unconnected;
    QString error;
    const auto e = createExperiment(kind, unconnected, channel, values, store, &error);
    return e ? e->validate() : error;
}

}  // namespace piezo::experiment
