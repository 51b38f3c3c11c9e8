// piezoctl simulate-pid: the closed-loop step (or ramp, triangle, sine) response of a
// model under the PID, with its metrics and margins, as JSON or CSV.
#include "cli_options.h"
#include "cli_range.h"
#include "command.h"
#include "control/closed_loop.h"
#include "control/loop_analysis.h"
#include "control/tuning.h"
#include "data/json_number.h"
#include "ident/table_io.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace piezo;

const char* const kUsage =
    "usage: piezoctl simulate-pid --model MODEL [--delay S] --kp KP --ki KI --kd KD [--n N]\n"
    "         [--b B] [--c C] [--ts S] [--setpoint R] [--duration S]\n"
    "         [--reference step|ramp|triangle|sine] [--period S]\n"
    "         [--u-min U] [--u-max U] [--slew U_PER_S] [--rest-output V [--step NM]]\n"
    "         [--format json|csv]\n"
    "         [--setpoint-filter NUM/DEN[:DELAY] --feedforward-filter NUM/DEN\n"
    "          [--impulses T:A,T:A,...]]\n"
    "MODEL: NUM/DEN[:DELAY] (comma-separated, highest power of s first, time in s), or a\n"
    "JSON file from `piezoctl identify --format json` (its recommended model).\n"
    "Defaults: n 100 rad/s, b = c = 1 (C(s) = kp + ki/s + kd s/(1+s/n) on the error, the\n"
    "form of the paper's gains), ts 0.01 s, setpoint 1, duration long enough to settle,\n"
    "output unlimited. The filters and impulses are a reference path as tune --method 2dof\n"
    "reports it (setpoint_filter, feedforward_filter, impulses). --rest-output V (0-150)\n"
    "and --step NM (default 10000; counts at 0.25 nm per count) simulate that step with\n"
    "the output clamped to the DAC's 0..65535 codes from the rest output, as the device\n"
    "runs it (instead of --setpoint, --u-min, --u-max), and print the headroom and whether\n"
    "the input saturates.\n";
const piezoctl::OptionSpec kOptions{{"model",
                                     "delay",
                                     "kp",
                                     "ki",
                                     "kd",
                                     "n",
                                     "b",
                                     "c",
                                     "ts",
                                     "setpoint",
                                     "duration",
                                     "reference",
                                     "period",
                                     "u-min",
                                     "u-max",
                                     "slew",
                                     "format",
                                     "setpoint-filter",
                                     "feedforward-filter",
                                     "impulses",
                                     "rest-output",
                                     "step"}};

int runSimulatePid(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    std::map<std::string, std::string>& opt = options.values;
    std::string err;
    auto fail = [&](const std::string& why) { return piezoctl::badInput(io, why); };
    for (const char* required : {"model", "kp", "ki", "kd"})
        if (!opt.count(required))
            return fail(std::string("--") + required + " is required");

    auto g = ident::modelFromArgument(opt["model"], &err);
    if (!g)
        return fail("bad model: " + err);
    double delay = 0, ts = 0, setpoint = 0, duration = 0, period = 0, uMin = 0, uMax = 0, slew = 0;
    control::PidGains gains;
    const double inf = control::LoopOptions::inf;
    if (!piezoctl::numberOption(opt, "delay", g->delay, &delay, &err) ||
        !piezoctl::numberOption(opt, "kp", 0, &gains.kp, &err) ||
        !piezoctl::numberOption(opt, "ki", 0, &gains.ki, &err) ||
        !piezoctl::numberOption(opt, "kd", 0, &gains.kd, &err) ||
        !piezoctl::numberOption(opt, "n", 100, &gains.n, &err) ||
        !piezoctl::numberOption(opt, "b", 1, &gains.b, &err) ||
        !piezoctl::numberOption(opt, "c", 1, &gains.c, &err) ||
        !piezoctl::numberOption(opt, "ts", 0.01, &ts, &err) ||
        !piezoctl::numberOption(opt, "setpoint", 1, &setpoint, &err) ||
        !piezoctl::numberOption(opt, "duration", 0, &duration, &err) ||
        !piezoctl::numberOption(opt, "period", 0, &period, &err) ||
        !piezoctl::numberOption(opt, "u-min", -inf, &uMin, &err) ||
        !piezoctl::numberOption(opt, "u-max", inf, &uMax, &err) ||
        !piezoctl::numberOption(opt, "slew", 0, &slew, &err))
        return fail(err);
    if (opt.count("u-min") && !std::isfinite(uMin))
        return fail("--u-min must be finite");
    if (!(delay >= 0))
        return fail("--delay must be >= 0 s");
    g->delay = delay;
    if (const std::string why = control::validatePidGains(gains); !why.empty())
        return fail("bad gains: " + why);
    if (!(ts > 0))
        return fail("--ts must be > 0 s");
    control::TuningOptions range;
    bool ranged = false;
    if (!piezoctl::rangeOptions(opt, &range, &ranged, &err))
        return fail(err);
    control::InputHeadroom headroom;
    if (ranged) {
        for (const char* other : {"setpoint", "u-min", "u-max"})
            if (opt.count(other))
                return fail(std::string("--") + other +
                            " and --rest-output exclude each other (the range sets the limits "
                            "and --step the setpoint)");
        headroom = control::inputHeadroom(*g, range, &err);
        if (!err.empty())
            return fail(err);
        setpoint = range.step;
        uMin = -headroom.below;
        uMax = headroom.above;
    }
    const control::PidLimits limits{uMin, uMax, slew};
    if (const std::string why = control::validatePidLimits(limits); !why.empty())
        return fail(why);
    const std::string format = opt.count("format") ? opt["format"] : "json";
    if (format != "json" && format != "csv")
        return fail("--format must be json or csv");

    control::ReferenceFilter path;
    if (opt.count("setpoint-filter") || opt.count("feedforward-filter") || opt.count("impulses")) {
        if (!opt.count("setpoint-filter") || !opt.count("feedforward-filter"))
            return fail("a reference path needs --setpoint-filter and --feedforward-filter");
        const auto sp = control::parseReferenceFilterPart(opt["setpoint-filter"], &err);
        if (!sp)
            return fail("--setpoint-filter: " + err);
        const auto ff = control::parseReferenceFilterPart(opt["feedforward-filter"], &err);
        if (!ff)
            return fail("--feedforward-filter: " + err);
        path.setpoint = *sp;
        path.feedforward = *ff;
        if (opt.count("impulses")) {
            const auto impulses = control::parseShaperImpulses(opt["impulses"], &err);
            if (!impulses)
                return fail("--impulses: " + err);
            path.impulses = *impulses;
        }
        if (const std::string why = control::validateReferenceFilter(path); !why.empty())
            return fail("bad reference path: " + why);
    }
    control::LoopOptions lo;
    lo.referenceFilter = path;
    lo.ts = ts;
    lo.limits = limits;
    lo.reference.amplitude = setpoint;
    const std::string shape = opt.count("reference") ? opt["reference"] : "step";
    if (shape == "step") {
        lo.reference.shape = control::ReferenceShape::Step;
    } else if (shape == "ramp") {
        lo.reference.shape = control::ReferenceShape::Ramp;
    } else if (shape == "triangle" || shape == "sine") {
        lo.reference.shape =
            shape == "sine" ? control::ReferenceShape::Sine : control::ReferenceShape::Triangle;
        if (!(period > 0))
            return fail("--reference " + shape + " needs --period > 0 s");
        lo.reference.period = period;
    } else {
        return fail("--reference must be step, ramp, triangle or sine");
    }
    if (opt.count("duration") && !(duration > 0))
        return fail("--duration must be > 0 s");
    lo.duration = duration > 0 ? duration : control::suggestedStepDuration(*g, gains, path);
    const double maxSamples = 5e6;
    if (lo.duration / ts > maxSamples)
        return fail("--duration / --ts gives more than 5e6 samples; choose a larger --ts");

    const control::LoopResponse r = control::simulateClosedLoop(*g, gains, lo);
    if (format == "csv") {
        io.out << QString::fromStdString(control::loopResponseCsv(r));
        return 0;
    }
    const control::StepMetrics m = control::stepMetrics(r);
    const control::LoopMargins margins =
        control::loopMargins(control::sampledLoopModel(*g, ts), gains);
    QJsonObject o;
    for (const auto& [key, value] : control::loopFigures(m, margins))
        o.insert(QString::fromStdString(key), piezo::data::jsonNumber(value));
    o.insert(QStringLiteral("stable"), margins.stable);
    if (ranged) {
        for (const auto& [key, value] :
             piezoctl::rangeFigures(headroom, m, r.u.minCoeff(), r.u.maxCoeff()))
            o.insert(QString::fromStdString(key), piezo::data::jsonNumber(value));
        o.insert(QStringLiteral("saturates"), m.saturates());
        o.insert(QStringLiteral("saturation"), QString::fromStdString(control::saturationText(m)));
    }
    io.out << QJsonDocument(o).toJson(QJsonDocument::Indented);
    return 0;
}

const piezoctl::CommandRegistrar reg{"simulate-pid", "closed-loop response of a model under a PID",
                                     kUsage, kOptions, runSimulatePid};

}  // namespace
