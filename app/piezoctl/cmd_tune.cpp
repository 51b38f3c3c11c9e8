// piezoctl tune: PID gains for a model by the paper's preset, a phase-margin design, an
// ITAE optimization, SIMC or the two-degree-of-freedom design, with the metrics they
// predict and the limit the model's right-half-plane zero sets.
#include "cli_options.h"
#include "cli_range.h"
#include "command.h"
#include "control/loop_analysis.h"
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "data/json_number.h"
#include "experiment/procedures.h"
#include "experiment/stored_runs.h"
#include "ident/table_io.h"
#include "protocol/contract.h"
#include "store/session_store.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace piezo;

const char* const kUsage =
    "usage: piezoctl tune --model MODEL --method paper|pm|itae|simc|2dof [--phase-margin DEG]\n"
    "         [--max-overshoot PCT] [--max-ms X] [--max-undershoot PCT|none] [--ts S]\n"
    "         [--max-input-ratio X] [--rest-output V [--step NM]]\n"
    "         [--inverse pi [--db FILE] [--channel N]] [--format text|json|csv]\n"
    "MODEL as for simulate-pid. Defaults: phase margin 60 deg (pm), overshoot <= 5 % and\n"
    "undershoot <= 10.2 % (itae; the paper's dip on eq. (1), 'none' lifts it), Ms <= 1.8 (pm)\n"
    "or 1.6 (itae, 2dof), ts 0.01 s. Gains are for C(s) = kp + ki/s + kd s/(1+s/n) on the\n"
    "error (simulate-pid's default form), so its metrics reproduce these. 2dof adds a\n"
    "reference path (setpoint_filter, feedforward_filter, impulses; simulate-pid takes them\n"
    "as --setpoint-filter, --feedforward-filter, --impulses) whose feedforward input stays\n"
    "within --max-input-ratio (3) times its final value. --rest-output V (0-150) and --step\n"
    "NM (default 10000) put the design in the DAC's range: every prediction is that step\n"
    "with the output clamped to 0..65535 codes from the rest output (back-calculation\n"
    "anti-windup, as the device), itae searches within it, and 2dof's feedforward stays\n"
    "inside the headroom (then --max-input-ratio only caps it further); the headroom and\n"
    "whether the design saturates are printed. --inverse pi (with --rest-output) designs for\n"
    "the loop through the device's PI inverse, as the Tune PID page's 'Run through the PI\n"
    "inverse': MODEL identified through it (step --inverse pi), the PI model of the\n"
    "session's last up-down sweep of the channel (default 1) in --db (default the session\n"
    "piezoctl run uses) gives the range and the targets the stack cannot come back to once\n"
    "it has risen (return_limit_codes), which 2dof's feedforward keeps above (the\n"
    "feedforward form the host's designs run in). limit_settling_time_s: no\n"
    "controller settles the model earlier with the predicted undershoot (its smallest\n"
    "right-half-plane zero; null: none). csv: the predicted unit step as t,r,y,u.\n";
const piezoctl::OptionSpec kOptions{{"model", "method", "phase-margin", "max-overshoot", "max-ms",
                                     "max-undershoot", "ts", "max-input-ratio", "format",
                                     "rest-output", "step", "inverse", "db", "channel"}};

int runTune(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    std::map<std::string, std::string>& opt = options.values;
    std::string err;
    auto fail = [&](const std::string& why) { return piezoctl::badInput(io, why); };
    for (const char* required : {"model", "method"})
        if (!opt.count(required))
            return fail(std::string("--") + required + " is required");
    auto g = ident::modelFromArgument(opt["model"], &err);
    if (!g)
        return fail("bad model: " + err);
    control::TuningMethod method{};
    if (!control::parseTuningMethod(opt["method"], &method))
        return fail("--method must be paper, pm, itae, simc or 2dof");
    control::TuningOptions to;
    // "none" lifts the undershoot bound: ITAE's fastest designs dip by half the step first.
    if (opt.count("max-undershoot") && opt["max-undershoot"] == "none") {
        to.maxUndershootPercent = std::numeric_limits<double>::infinity();
        opt.erase("max-undershoot");
    }
    if (!piezoctl::numberOption(opt, "phase-margin", to.phaseMarginDeg, &to.phaseMarginDeg, &err) ||
        !piezoctl::numberOption(opt, "max-overshoot", to.maxOvershootPercent,
                                &to.maxOvershootPercent, &err) ||
        !piezoctl::numberOption(opt, "max-ms", to.maxMs, &to.maxMs, &err) ||
        !piezoctl::numberOption(opt, "max-undershoot", to.maxUndershootPercent,
                                &to.maxUndershootPercent, &err) ||
        !piezoctl::numberOption(opt, "ts", to.ts, &to.ts, &err) ||
        !piezoctl::numberOption(opt, "max-input-ratio", to.maxInputRatio, &to.maxInputRatio, &err))
        return fail(err);
    if (opt.count("max-input-ratio") && !(to.maxInputRatio >= 1 && to.maxInputRatio <= 100))
        return fail("--max-input-ratio must lie between 1 and 100");
    bool ranged = false;
    if (!piezoctl::rangeOptions(opt, &to, &ranged, &err))
        return fail(err);
    // Through the session's PI inverse (the Tune PID page's "Run through the PI inverse").
    QString inverseSource;
    if (opt.count("inverse") && opt["inverse"] != "none") {
        if (opt["inverse"] != "pi")
            return fail("--inverse must be pi or none");
        if (!ranged)
            return fail("--inverse pi needs --rest-output (where the loop rests in the range)");
        double channel = 1;
        if (!piezoctl::numberOption(opt, "channel", 1.0, &channel, &err))
            return fail(err);
        if (!(channel >= 1 && channel <= protocol::kChannelCount && channel == std::floor(channel)))
            return fail("--channel must be 1.." + std::to_string(protocol::kChannelCount));
        const QString dbPath = opt.count("db") ? QString::fromStdString(opt["db"])
                                               : store::SessionStore::defaultPath();
        store::SessionStore store;
        if (!QFile::exists(dbPath))
            return fail("--db " + dbPath.toStdString() + ": no such session");
        if (!store.open(dbPath))
            return fail("--db " + dbPath.toStdString() + ": " + store.lastError().toStdString());
        QString why;
        const auto d = experiment::sessionInverseDesign(&store, static_cast<int>(channel), *g,
                                                        to.restOutput, to, &why);
        if (!d)
            return fail(why.toStdString());
        g = d->design.model;
        to = d->design.options;
        inverseSource = d->source;
    } else if (opt.count("db") || opt.count("channel")) {
        return fail("--db and --channel belong to --inverse pi");
    }
    if (!(to.phaseMarginDeg > 0 && to.phaseMarginDeg < 90))
        return fail("--phase-margin must lie between 0 and 90 deg");
    if (!(to.maxOvershootPercent >= 0) || !(to.maxUndershootPercent >= 0))
        return fail("--max-overshoot and --max-undershoot must be >= 0 %");
    if (opt.count("max-ms") && !(to.maxMs > 1))
        return fail("--max-ms must be > 1");
    if (!(to.ts > 0))
        return fail("--ts must be > 0 s");
    const std::string format = opt.count("format") ? opt["format"] : "text";
    if (format != "json" && format != "text" && format != "csv")
        return fail("--format must be text, json or csv");

    const control::TuningResult r = control::tunePid(*g, method, to);
    if (!r.ok) {
        return io.fail(QString::fromStdString(r.error), 1);
    }
    const auto figures = control::loopFigures(r.step, r.margins);
    // The predicted unit step, as simulate-pid --format csv writes it (within the range's
    // limits per unit step when --rest-output is given, as the prediction).
    control::LoopOptions lo;
    lo.ts = to.ts;
    lo.duration = r.duration;
    lo.referenceFilter = r.reference;
    lo.limits = r.headroom.unitLimits();
    const control::LoopResponse p = control::simulateClosedLoop(*g, r.gains, lo);
    // The simulated input of the step asked, codes about the rest output.
    const double uLow = ranged ? std::min(p.u.minCoeff() * to.step, p.u.maxCoeff() * to.step) : 0;
    const double uHigh = ranged ? std::max(p.u.minCoeff() * to.step, p.u.maxCoeff() * to.step) : 0;
    if (format == "csv") {
        io.out << QString::fromStdString(control::loopResponseCsv(p));
        return 0;
    }
    const std::vector<std::pair<std::string, double>> extra{
        {"rhp_zero_rad_s", r.limit.zeroRadS},
        {"limit_settling_time_s", r.limit.zeroRadS > 0 ? r.limit.settlingTime : std::nan("")},
        {"undershoot_bound_percent", r.undershootBoundPercent},
        {"disturbance_peak_percent", r.disturbance.peakPercent},
        {"disturbance_recovery_s", r.disturbance.recoveryTime},
        {"disturbance_iae", r.disturbance.iae}};
    if (format == "json") {
        QJsonObject o;
        o.insert(QStringLiteral("method"), QString::fromLatin1(control::tuningMethodName(method)));
        o.insert(QStringLiteral("kp"), r.gains.kp);
        o.insert(QStringLiteral("ki"), r.gains.ki);
        o.insert(QStringLiteral("kd"), r.gains.kd);
        o.insert(QStringLiteral("n"), r.gains.n);
        o.insert(QStringLiteral("b"), r.gains.b);
        o.insert(QStringLiteral("c"), r.gains.c);
        for (const auto& [key, value] : figures)
            o.insert(QString::fromStdString(key), piezo::data::jsonNumber(value));
        for (const auto& [key, value] : extra)
            o.insert(QString::fromStdString(key), piezo::data::jsonNumber(value));
        o.insert(QStringLiteral("stable"), r.margins.stable);
        if (ranged) {
            for (const auto& [key, value] : piezoctl::rangeFigures(r.headroom, r.step, uLow, uHigh))
                o.insert(QString::fromStdString(key), piezo::data::jsonNumber(value));
            o.insert(QStringLiteral("saturates"), r.step.saturates());
            if (!inverseSource.isEmpty()) {
                o.insert(QStringLiteral("inverse_source"), inverseSource);
                o.insert(QStringLiteral("return_limit_codes"), to.returnMin);
            }
            o.insert(QStringLiteral("range_limited"), QString::fromStdString(r.rangeLimited));
        }
        // The keys the closed-loop experiment's results use for the same path.
        const QJsonObject path = piezo::experiment::referencePathJson(r.reference);
        for (auto it = path.begin(); it != path.end(); ++it)
            o.insert(it.key(), it.value());
        io.out << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return 0;
    }
    auto line = [&](const std::string& k, double v) {
        io.out << QString::fromStdString(k).leftJustified(20) << (k.size() >= 20 ? " " : "")
               << (std::isfinite(v) ? QString::fromStdString(ident::formatNumber(v, 6))
                                    : QStringLiteral("-"))
               << "\n";
    };
    io.out << "model  " << QString::fromStdString(g->toString()) << "\n";
    io.out << "method " << control::tuningMethodName(method) << ": "
           << QString::fromStdString(r.note) << "\n";
    line("kp", r.gains.kp);
    line("ki", r.gains.ki);
    line("kd", r.gains.kd);
    line("n", r.gains.n);
    for (const auto& [key, value] : figures)
        line(key, value);
    for (const auto& [key, value] : extra)
        line(key, value);
    if (!r.reference.empty()) {
        io.out << QStringLiteral("setpoint_filter").leftJustified(20)
               << QString::fromStdString(control::referenceFilterText(r.reference.setpoint))
               << "\n";
        io.out << QStringLiteral("feedforward_filter").leftJustified(20)
               << QString::fromStdString(control::referenceFilterText(r.reference.feedforward))
               << "\n";
        io.out << QStringLiteral("impulses").leftJustified(20);
        for (const auto& i : r.reference.impulses)
            io.out << QString::fromStdString(ident::formatNumber(i.time, 6) + ":" +
                                             ident::formatNumber(i.amplitude, 6))
                   << ' ';
        io.out << "\n";
    }
    if (r.limit.zeroRadS > 0)
        io.out << "no controller settles this model before "
               << QString::fromStdString(ident::formatNumber(r.limit.settlingTime, 4))
               << " s with an undershoot of "
               << QString::fromStdString(ident::formatNumber(r.step.undershootPercent, 3))
               << " % (RHP zero at "
               << QString::fromStdString(ident::formatNumber(r.limit.zeroRadS, 4)) << " rad/s)\n";
    io.out << QStringLiteral("stable").leftJustified(20) << (r.margins.stable ? "yes" : "no")
           << "\n";
    if (ranged)
        piezoctl::printRange(io.out, r.headroom, r.step, uLow, uHigh);
    if (!inverseSource.isEmpty())
        io.out << "inverse             " << inverseSource
               << "; once risen the stack comes back no lower than "
               << QString::fromStdString(ident::formatNumber(to.returnMin, 6)) << " codes\n";
    if (!r.rangeLimited.empty())
        io.out << "range               " << QString::fromStdString(r.rangeLimited) << "\n";
    return 0;
}

const piezoctl::CommandRegistrar reg{"tune", "PID gains from a model (paper, pm, itae, simc, 2dof)",
                                     kUsage, kOptions, runTune};

}  // namespace
