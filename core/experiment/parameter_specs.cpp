// The parameter table of every experiment kind: the paper's defaults, units, ranges and
// help text, one function per kind (the registry in kinds.cpp gives each its kind). An entry
// that fills a field of the kind's parameter struct names the field: its default is the
// struct's, and readFields() reads every such entry, so that a parameter is added in two
// places (the struct and its row here), not four.
#include "experiment/catalog_detail.h"

#include <utility>
#include <variant>

namespace piezo::experiment {

namespace {

using Type = ParameterSpec::Type;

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

// A transfer function as text or the path of a file that holds one.
ParameterSpec file(const char* key, const char* label, const char* help) {
    ParameterSpec p = text(key, label, help);
    p.type = Type::File;
    return p;
}

ParameterSpec choice(const char* key, const char* label, QStringList choices, const char* help) {
    ParameterSpec p = number(key, label, "", 0, 0, 0, 0, help);
    p.type = Type::Choice;
    p.defaultValue = choices.value(0);
    p.choices = std::move(choices);
    return p;
}

// One row of a kind's table: the spec, and the field of the parameter struct P its value
// fills (none: the kind's factory reads it, as an inverse or a model).
template <class P>
struct Field {
    using Member = std::variant<std::monostate, double P::*, int P::*, std::optional<double> P::*,
                                std::vector<double> P::*, QString P::*>;
    Field(ParameterSpec s, Member m = {}) : spec(std::move(s)), member(m) {}
    ParameterSpec spec;
    Member member;
};

template <class P>
using Table = std::vector<Field<P>>;

// The rows that fill a field, their default the struct's.
template <class P>
Field<P> number(double P::*m, const char* key, const char* label, const char* unit, double lo,
                double hi, int decimals, const char* help) {
    return {number(key, label, unit, P{}.*m, lo, hi, decimals, help), m};
}

template <class P>
Field<P> optionalNumber(std::optional<double> P::*m, const char* key, const char* label,
                        const char* unit, double lo, double hi, int decimals, const char* help) {
    return {optionalNumber(key, label, unit, lo, hi, decimals, help), m};
}

template <class P>
Field<P> integer(int P::*m, const char* key, const char* label, int lo, int hi, const char* help) {
    return {integer(key, label, P{}.*m, lo, hi, help), m};
}

// Comma-separated numbers; the default is the struct's list.
template <class P>
Field<P> numberList(std::vector<double> P::*m, const char* key, const char* label, const char* unit,
                    const char* help) {
    const P defaults;
    QStringList def;
    for (double v : defaults.*m)
        def << QString::number(v, 'g', 10);
    ParameterSpec p = number(key, label, unit, 0, 0, 0, 0, help);
    p.type = Type::NumberList;
    p.defaultValue = def.join(QLatin1Char(','));
    return {std::move(p), m};
}

// The first choice is the default; the struct's default is that choice.
template <class P>
Field<P> choice(QString P::*m, const char* key, const char* label, QStringList choices,
                const char* help) {
    Q_ASSERT(P{}.*m == choices.value(0));
    return {choice(key, label, std::move(choices), help), m};
}

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// Reads every row that fills a field, in the table's order; the first value that is not of
// its type stops it with the reader's sentence.
template <class P>
bool readTable(Reader& r, const Table<P>& table, P* p) {
    for (const Field<P>& f : table) {
        const QString& key = f.spec.key;
        const bool ok = std::visit(
            Overloaded{[](std::monostate) { return true; },
                       [&](double P::*m) { return r.number(key, &(p->*m)); },
                       [&](int P::*m) { return r.integer(key, &(p->*m)); },
                       [&](std::optional<double> P::*m) { return r.optionalNumber(key, &(p->*m)); },
                       [&](std::vector<double> P::*m) { return r.list(key, &(p->*m)); },
                       [&](QString P::*m) {
                           p->*m = r.text(key);
                           return true;
                       }},
            f.member);
        if (!ok)
            return false;
    }
    return true;
}

template <class P>
std::vector<ParameterSpec> specsOf(const Table<P>& table) {
    std::vector<ParameterSpec> out;
    out.reserve(table.size());
    for (const Field<P>& f : table)
        out.push_back(f.spec);
    return out;
}

// Initialization and step parameters are shared by init, step and identify.
Table<InitParams> initTable() {
    using P = InitParams;
    return {
        integer(&P::samples, "samples", QT_TR_NOOP("Samples"), 2, 100000,
                QT_TR_NOOP("Readings averaged into the zero position (paper, section II: 100).")),
        number(&P::periodS, "period", QT_TR_NOOP("Period"), "s", 0.001, 60, 3,
               QT_TR_NOOP("Time between readings (paper, section II: every 50 ms).")),
        number(&P::driftWarnNm, "drift-warn", QT_TR_NOOP("Drift warning"), "nm", 0, 1e6, 1,
               QT_TR_NOOP("Warn when the position drifts by more than this during initialization "
                          "(the paper gives no figure).")),
        number(&P::restWatchS, "rest-watch", QT_TR_NOOP("Watch for rest"), "s", 0, 3600, 0,
               QT_TR_NOOP("When the readings drift, keep reading up to this long to measure when "
                          "the stack came to rest (the wait it needed); 0: stop at the warning.")),
    };
}

Table<StepParams> stepTable() {
    using P = StepParams;
    return {
        number(&P::u0, "from", QT_TR_NOOP("From"), "V", 0, 150, 3,
               QT_TR_NOOP("Output before the step (0-150 V).")),
        number(&P::u1, "to", QT_TR_NOOP("To"), "V", 0, 150, 3,
               QT_TR_NOOP("Output after the step; the paper gives no level: half the range.")),
        number(&P::maxDurationS, "max-duration", QT_TR_NOOP("Max duration"), "s", 1, 1e5, 0,
               QT_TR_NOOP("The record ends when the response settles or after this time (eq. (1) "
                          "settles in about 322 s).")),
        number(&P::sampleS, "sample", QT_TR_NOOP("Sample time"), "s", 0.001, 10, 3,
               QT_TR_NOOP("One record every sample time (paper, section II: 10 ms).")),
        number(&P::preStepS, "pre-step", QT_TR_NOOP("Before the step"), "s", 0, 1000, 1,
               QT_TR_NOOP("Time at the first level before the step, for the offset.")),
        number(&P::windowS, "window", QT_TR_NOOP("Settling window"), "s", 0.001, 1e4, 1,
               QT_TR_NOOP("Moving-average window of the settling detector.")),
        number(&P::holdS, "hold", QT_TR_NOOP("Settling hold"), "s", 0, 1e4, 1,
               QT_TR_NOOP("The average must stay in the band this long to count as settled.")),
        number(&P::band, "band", QT_TR_NOOP("Settling band"), "", 0.001, 0.5, 3,
               QT_TR_NOOP("Settling band as a fraction of the step (0.02 = 2%).")),
        choice("inverse", QT_TR_NOOP("Inverse"), {QStringLiteral("none"), QStringLiteral("pi")},
               QT_TR_NOOP("pi: through the PI model of the session's last up-down sweep, run on "
                          "the device: from the displacement the sweep's line gives at From to "
                          "the one at To; the record's input is the line's codes, the plant a "
                          "compensated loop controls.")),
        number(&P::settleS, "settle", QT_TR_NOOP("Settle"), "s", 0, 1e4, 0,
               QT_TR_NOOP("pi: the stack moves from rest to From's displacement "
                          "first; the record starts this long after."))};
}

Table<SweepParams> sweepTable() {
    using P = SweepParams;
    return {
        number(&P::fromV, "from", QT_TR_NOOP("From"), "V", 0, 150, 3,
               QT_TR_NOOP("First level (0-150 V).")),
        number(&P::toV, "to", QT_TR_NOOP("To"), "V", 0, 150, 3,
               QT_TR_NOOP("Last level (0-150 V).")),
        number(&P::incrementV, "increment", QT_TR_NOOP("Increment"), "V", 0.0023, 150, 4,
               QT_TR_NOOP("Step between levels; the paper's 2.3 mV is one DAC code (a full sweep "
                          "then has 65536 levels per branch). Use a few volts for a quick look.")),
        number(&P::dwellS, "dwell", QT_TR_NOOP("Dwell"), "s", 0.001, 1e4, 3,
               QT_TR_NOOP("Time per level; its last half is averaged (the paper gives none).")),
        choice(&P::direction, "direction", QT_TR_NOOP("Direction"),
               {QStringLiteral("updown"), QStringLiteral("up"), QStringLiteral("down")},
               QT_TR_NOOP("updown sweeps up then down, which shows the hysteresis loop."))};
}

// sweep-run, inverse and approach decide the inverse: the kind's factory reads them.
Table<VerifyParams> verifyTable() {
    using P = VerifyParams;
    return {
        numberList(&P::targetsCounts, "targets", QT_TR_NOOP("Targets"), "counts",
                   QT_TR_NOOP("Target outputs in sensor counts, comma separated (the paper's "
                              "17779 and 57220).")),
        integer("sweep-run", QT_TR_NOOP("Sweep run"), 0, 0, 1 << 30,
                QT_TR_NOOP("The stored sweep whose fit is inverted; 0: the session's last "
                           "completed sweep of the channel, else eq. (2).")),
        // Optional: given, they replace the sweep's fit; the struct keeps eq. (2) otherwise.
        {optionalNumber("slope", QT_TR_NOOP("Slope"), "counts/code", 1e-6, 1e6, 5,
                        QT_TR_NOOP("Eq. (2)'s slope (1.3); given, it replaces the sweep's fit.")),
         &P::slope},
        {optionalNumber("intercept", QT_TR_NOOP("Intercept"), "counts", -1e9, 1e9, 1,
                        QT_TR_NOOP("Eq. (2)'s intercept (-2634.6); given, it replaces the "
                                   "sweep's fit.")),
         &P::intercept},
        number(&P::settleS, "settle", QT_TR_NOOP("Settle"), "s", 0, 1e4, 0,
               QT_TR_NOOP("Wait after applying each input (eq. (1) settles in about 322 s).")),
        number(&P::averageS, "average", QT_TR_NOOP("Average"), "s", 0.05, 1e4, 1,
               QT_TR_NOOP("Then average the output this long.")),
        choice("inverse", QT_TR_NOOP("Inverse"), {QStringLiteral("poly"), QStringLiteral("pi")},
               QT_TR_NOOP("poly: the sweep's polynomial (eq. (7)), applied as DAC codes; pi: "
                          "the Prandtl-Ishlinskii model of an up-down sweep, run on the "
                          "device as its exact inverse.")),
        choice("approach", QT_TR_NOOP("Approach"),
               {QStringLiteral("ascending"), QStringLiteral("alternate")},
               QT_TR_NOOP("ascending: each target from the one below it (the paper's); "
                          "alternate: from 0 V and from 150 V in turn.")),
        number(&P::approachS, "approach-hold", QT_TR_NOOP("Approach hold"), "s", 0, 1e4, 1,
               QT_TR_NOOP("alternate: how long 0 V or 150 V is held before a target."))};
}

// The model, the reference path and the inverse the kind's factory reads and checks.
Table<ClosedLoopParams> closedLoopTable() {
    using P = ClosedLoopParams;
    return {
        number(&P::kp, "kp", QT_TR_NOOP("Kp"), "codes/count", 0, 1e6, 5,
               QT_TR_NOOP("Proportional gain (the paper's 0.25).")),
        number(&P::ki, "ki", QT_TR_NOOP("Ki"), "codes/(count s)", 0, 1e6, 6,
               QT_TR_NOOP("Integral gain (the paper's 0.005).")),
        number(&P::kd, "kd", QT_TR_NOOP("Kd"), "codes s/count", 0, 1e6, 5,
               QT_TR_NOOP("Derivative gain (the paper's 1).")),
        number(&P::n, "n", QT_TR_NOOP("N"), "rad/s", 0.001, 1e6, 3,
               QT_TR_NOOP("Derivative filter (the paper: any small filter).")),
        number(&P::b, "b", QT_TR_NOOP("b"), "", 0, 1, 2,
               QT_TR_NOOP("Setpoint weight of the P term, 0..1 (1: the error).")),
        number(&P::c, "c", QT_TR_NOOP("c"), "", 0, 1, 2,
               QT_TR_NOOP("Setpoint weight of the D term, 0..1 (0: derivative on the measurement, "
                          "the device's default; the tuning methods design for 1).")),
        choice(&P::shape, "reference", QT_TR_NOOP("Reference"),
               {QStringLiteral("step"), QStringLiteral("triangle"), QStringLiteral("sine")},
               QT_TR_NOOP("The reference the device's sequence generator runs.")),
        optionalNumber(&P::setpointNm, "setpoint", QT_TR_NOOP("Setpoint"), "nm", -1e6, 1e6, 1,
                       QT_TR_NOOP("Step target; empty: the present position plus the step size.")),
        number(&P::stepNm, "step-size", QT_TR_NOOP("Step size"), "nm", -1e6, 1e6, 1,
               QT_TR_NOOP("The step above the present position when no setpoint is given.")),
        number(&P::amplitudeNm, "amplitude", QT_TR_NOOP("Amplitude"), "nm", 0, 1e6, 1,
               QT_TR_NOOP("Triangle: peak to peak; sine: peak.")),
        optionalNumber(&P::offsetNm, "offset", QT_TR_NOOP("Offset"), "nm", -1e6, 1e6, 1,
                       QT_TR_NOOP("Triangle: its minimum; sine: its centre; empty: the present "
                                  "position.")),
        number(&P::periodS, "period", QT_TR_NOOP("Period"), "s", 0.01, 1e5, 1,
               QT_TR_NOOP("Triangle and sine period.")),
        integer(&P::cycles, "cycles", QT_TR_NOOP("Cycles"), 1, 1000,
                QT_TR_NOOP("Triangle and sine cycles.")),
        number(&P::fromV, "from", QT_TR_NOOP("From"), "V", 0, 150, 3,
               QT_TR_NOOP("The loop closes at rest here (0: at 0 V): an undershoot needs "
                          "room below the start.")),
        number(&P::settleS, "settle", QT_TR_NOOP("Settle"), "s", 0, 1e4, 0,
               QT_TR_NOOP("From above 0 V: held this long in open loop first.")),
        number(&P::preStepS, "pre-step", QT_TR_NOOP("Before the step"), "s", 0, 1e4, 1,
               QT_TR_NOOP("The loop holds the present position this long first.")),
        number(&P::durationS, "duration", QT_TR_NOOP("Duration"), "s", 0.1, 1e5, 0,
               QT_TR_NOOP("Record after the step (the paper's loop settles in about 517 s).")),
        number(&P::sampleS, "sample", QT_TR_NOOP("Sample time"), "s", 0.001, 10, 3,
               QT_TR_NOOP("One record every sample time.")),
        file("model", QT_TR_NOOP("Model"),
             QT_TR_NOOP("The model the prediction simulates: NUM/DEN[:DELAY] or a file from "
                        "piezoctl identify --format json (its recommended model); empty: eq. (1) "
                        "at eq. (2)'s gain.")),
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
        choice("inverse", QT_TR_NOOP("Inverse"), {QStringLiteral("none"), QStringLiteral("pi")},
               QT_TR_NOOP("pi: the PI model of the session's last up-down sweep runs on the "
                          "device as feedforward (PID + PI inverse); the model should then "
                          "be identified through it (a step test with inverse pi)."))};
}

}  // namespace

bool readFields(Reader& r, InitParams* p) {
    return readTable(r, initTable(), p);
}

bool readFields(Reader& r, StepParams* p) {
    return readTable(r, stepTable(), p);
}

bool readFields(Reader& r, SweepParams* p) {
    return readTable(r, sweepTable(), p);
}

bool readFields(Reader& r, VerifyParams* p) {
    return readTable(r, verifyTable(), p);
}

bool readFields(Reader& r, ClosedLoopParams* p) {
    return readTable(r, closedLoopTable(), p);
}

ExperimentSpec initSpec() {
    return {QString(), tr("Initialization"),
            tr("0 V, read the displacement every 50 ms 100 times and average: the zero "
               "position (paper, section II)."),
            specsOf(initTable())};
}

ExperimentSpec sweepSpec() {
    return {QString(), tr("Steady-state sweep"),
            tr("A staircase over the voltage range run by the device, each level averaged: "
               "the static curve of eq. (2) and the hysteresis loop of Fig. 5."),
            specsOf(sweepTable())};
}

ExperimentSpec stepSpec() {
    return {QString(), tr("Step test"),
            tr("A voltage step run by the device, recorded every 10 ms until the response "
               "settles: the data TABLE I is identified from (paper, section III)."),
            specsOf(stepTable())};
}

ExperimentSpec verifySpec() {
    return {QString(), tr("Open-loop verification"),
            tr("Each target displacement is turned into a voltage by the inverse of the static "
               "curve (eq. (7)), applied, and compared with what the stack reaches (eqs. "
               "(8)-(9))."),
            specsOf(verifyTable())};
}

ExperimentSpec closedLoopSpec() {
    return {QString(), tr("Closed-loop test"),
            tr("The PID runs on the device against a reference; the measured response is "
               "compared with the simulation of the identified model (section IV-C, Fig. 6)."),
            specsOf(closedLoopTable())};
}

ExperimentSpec identifySpec() {
    std::vector<ParameterSpec> p = specsOf(initTable());
    p.resize(2);  // samples, period
    for (auto& s : specsOf(stepTable()))
        if (s.key == QLatin1String("from") || s.key == QLatin1String("to") ||
            s.key == QLatin1String("max-duration") || s.key == QLatin1String("sample"))
            p.push_back(s);
    p.push_back(number("margin", QT_TR_NOOP("Margin"), "points", 4, 0, 100, 1,
                       QT_TR_NOOP("A structure with more parameters is recommended only if its fit "
                                  "is this many points better.")));
    return {QString(), tr("Identification run"),
            tr("Initialization, then a step test, then TABLE I and the recommended "
               "model (paper, section III)."),
            std::move(p)};
}

}  // namespace piezo::experiment
