// piezoctl tune: PID gains for a model by the paper's preset, a phase-margin design, an
// ITAE optimization or SIMC, with the metrics they predict.
#include "cli_options.h"
#include "command.h"
#include "control/cli_support.h"
#include "control/tuning.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace piezo;

const char* const kUsage =
    "usage: piezoctl tune --model MODEL --method paper|pm|itae|simc [--phase-margin DEG]\n"
    "         [--max-overshoot PCT] [--max-ms X] [--max-undershoot PCT|none] [--ts S]\n"
    "         [--format text|json]\n"
    "MODEL as for simulate-pid. Defaults: phase margin 60 deg (pm), overshoot <= 5 % and\n"
    "undershoot <= 10.2 % (itae; the paper's dip on eq. (1), 'none' lifts it), Ms <= 1.8 (pm)\n"
    "or 1.6 (itae), ts 0.01 s. Gains are for C(s) = kp + ki/s + kd s/(1+s/n) on the error\n"
    "(simulate-pid's default form), so its metrics reproduce these.\n";

QJsonValue number(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

int runTune(const QStringList& qargs, piezoctl::CommandIo& io) {
    if (qargs.contains(QLatin1String("--help"))) {
        io.out << kUsage;
        return 0;
    }
    std::vector<std::string> args;
    for (const QString& a : qargs)
        args.push_back(a.toStdString());
    std::map<std::string, std::string> opt;
    std::string err;
    auto fail = [&](const std::string& why) {
        io.err << "piezoctl tune: " << QString::fromStdString(why) << "\n";
        return 2;
    };
    if (!piezoctl::parseLongOptions(args,
                                   {"model", "method", "phase-margin", "max-overshoot", "max-ms",
                                    "max-undershoot", "ts", "format"},
                                   &opt, &err))
        return fail(err);
    for (const char* required : {"model", "method"})
        if (!opt.count(required))
            return fail(std::string("--") + required + " is required");
    auto g = control::modelFromArgument(opt["model"], &err);
    if (!g)
        return fail("bad model: " + err);
    control::TuningMethod method{};
    if (!control::parseTuningMethod(opt["method"], &method))
        return fail("--method must be paper, pm, itae or simc");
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
        !piezoctl::numberOption(opt, "ts", to.ts, &to.ts, &err))
        return fail(err);
    if (!(to.phaseMarginDeg > 0 && to.phaseMarginDeg < 90))
        return fail("--phase-margin must lie between 0 and 90 deg");
    if (!(to.maxOvershootPercent >= 0) || !(to.maxUndershootPercent >= 0))
        return fail("--max-overshoot and --max-undershoot must be >= 0 %");
    if (opt.count("max-ms") && !(to.maxMs > 1))
        return fail("--max-ms must be > 1");
    if (!(to.ts > 0))
        return fail("--ts must be > 0 s");
    const std::string format = opt.count("format") ? opt["format"] : "text";
    if (format != "json" && format != "text")
        return fail("--format must be text or json");

    const control::TuningResult r = control::tunePid(*g, method, to);
    if (!r.ok) {
        io.err << "piezoctl tune: " << QString::fromStdString(r.error) << "\n";
        return 1;
    }
    const auto figures = control::loopFigures(r.step, r.margins);
    if (format == "json") {
        QJsonObject o;
        o.insert(QStringLiteral("kp"), r.gains.kp);
        o.insert(QStringLiteral("ki"), r.gains.ki);
        o.insert(QStringLiteral("kd"), r.gains.kd);
        o.insert(QStringLiteral("n"), r.gains.n);
        for (const auto& [key, value] : figures)
            o.insert(QString::fromStdString(key), number(value));
        o.insert(QStringLiteral("stable"), r.margins.stable);
        io.out << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return 0;
    }
    auto line = [&](const std::string& k, double v) {
        io.out << QString::fromStdString(k).leftJustified(20)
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
    io.out << QStringLiteral("stable").leftJustified(20) << (r.margins.stable ? "yes" : "no")
           << "\n";
    return 0;
}

const piezoctl::CommandRegistrar reg{"tune", "PID gains from a model (paper, pm, itae, simc)",
                                     runTune};

}  // namespace
