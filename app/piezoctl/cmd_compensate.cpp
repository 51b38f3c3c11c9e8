// piezoctl compensate: the hysteresis-compensation figures on the virtual controller's
// own plant (core/plant): open loop with the linear inverse, open loop with the PI
// inverse, PID, PID + PI inverse, each tracking a triangle over 80 % of the range. Every
// model is identified from the plant by stepping it, nothing is read from its parameters.
#include "cli_options.h"
#include "command.h"
#include "control/hysteresis_compensation.h"
#include "control/tuning.h"
#include "data/json_number.h"
#include "plant/plant_loop_adapter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace piezo;

const char* const kUsage =
    "usage: piezoctl compensate --profile stack|paper [--method pm|itae|simc|paper]\n"
    "         [--noise COUNTS] [--seed N] [--format text|json]\n"
    "Identifies the steady-state line and a 10-operator Prandtl-Ishlinskii model from an\n"
    "up-down sweep at the triangle's rate, a linear model from a 10 % step, tunes the PID on\n"
    "that model (default pm), and prints the RMS tracking error over the last period of a\n"
    "triangle over 80 % of the swept range, in % of it, for the four schemes.\n"
    "  stack: 10 kHz servo, 1 Hz triangle, 100 sweep cycles and 100 tracked periods\n"
    "  paper: 100 Hz servo, 6440 s triangle (20 x eq. (1)'s settling), free-running\n"
    "Defaults: noise 12 counts RMS (piezosim's), seed 1.\n";
const piezoctl::OptionSpec kOptions{{"profile", "method", "noise", "seed", "format"}};

const char* schemeKey(control::CompensationScheme s) {
    switch (s) {
        case control::CompensationScheme::LinearInverse:
            return "linear_inverse";
        case control::CompensationScheme::HysteresisInverse:
            return "pi_inverse";
        case control::CompensationScheme::Pid:
            return "pid";
        case control::CompensationScheme::PidWithHysteresisInverse:
            return "pid_pi_inverse";
    }
    return "?";
}

int runCompensate(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    std::map<std::string, std::string>& opt = options.values;
    std::string err;
    auto fail = [&](const std::string& why) { return piezoctl::badInput(io, why); };
    if (!opt.count("profile"))
        return fail("--profile is required");
    control::CompensationStudyOptions o;
    if (!plant::compensationStudyPreset(opt["profile"], &o))
        return fail("--profile must be stack or paper");
    // The study's schemes run the Pid alone: a 2dof design's reference path has no place
    // in them, so its feedback alone would be reported as if it were the design.
    if (opt.count("method") && (!control::parseTuningMethod(opt["method"], &o.method) ||
                                o.method == control::TuningMethod::TwoDof))
        return fail("--method must be paper, pm, itae or simc");
    double noise = 0, seed = 0;
    if (!piezoctl::numberOption(opt, "noise", 12.0, &noise, &err) ||
        !piezoctl::numberOption(opt, "seed", 1.0, &seed, &err))
        return fail(err);
    if (!(noise >= 0))
        return fail("--noise must be >= 0 counts");
    if (!(seed >= 0) || seed != std::floor(seed) || seed > 9.0e15)
        return fail("--seed must be a non-negative integer");
    const std::string format = opt.count("format") ? opt["format"] : "text";
    if (format != "json" && format != "text")
        return fail("--format must be text or json");

    const control::CompensationStudy st = plant::runProfileCompensationStudy(
        opt["profile"], noise, static_cast<std::uint64_t>(seed), o);
    if (!st.error.empty()) {
        return io.fail(QString::fromStdString(st.error), 1);
    }
    const control::CompensationScheme schemes[] = {
        control::CompensationScheme::LinearInverse, control::CompensationScheme::HysteresisInverse,
        control::CompensationScheme::Pid, control::CompensationScheme::PidWithHysteresisInverse};
    if (format == "json") {
        QJsonObject figures;
        for (auto s : schemes) {
            const auto i = static_cast<std::size_t>(s);
            figures.insert(
                QLatin1String(schemeKey(s)),
                QJsonObject{{"rms_percent", piezo::data::jsonNumber(st.errors[i].rmsPercent)},
                            {"max_percent", piezo::data::jsonNumber(st.errors[i].maxPercent)},
                            {"drift_percent", piezo::data::jsonNumber(st.driftPercent[i])}});
        }
        QJsonObject out{
            {"profile", QString::fromStdString(opt["profile"])},
            {"ts_s", o.ts},
            {"period_s", o.period},
            {"noise_counts", noise},
            {"output_range_counts", st.outputRange},
            {"line", QJsonObject{{"slope", st.slope}, {"intercept", st.intercept}}},
            {"pi_fit_rms_percent", piezo::data::jsonNumber(st.fit.rmsErrorPercentOfRange)},
            {"model", QString::fromStdString(st.model.model.toString())},
            {"model_fit_percent", piezo::data::jsonNumber(st.model.figures.fitPercent)},
            {"model_r2_percent", piezo::data::jsonNumber(st.model.figures.r2Percent)},
            {"method", QLatin1String(control::tuningMethodName(o.method))},
            {"gains", QJsonObject{{"kp", st.tuning.gains.kp},
                                  {"ki", st.tuning.gains.ki},
                                  {"kd", st.tuning.gains.kd},
                                  {"n", st.tuning.gains.n}}},
            {"figures", figures}};
        io.out << QJsonDocument(out).toJson(QJsonDocument::Indented);
        return 0;
    }
    auto num = [](double v, int digits = 4) {
        return QString::fromStdString(ident::formatNumber(v, digits));
    };
    io.out << "profile " << QString::fromStdString(opt["profile"]) << ": servo " << num(1.0 / o.ts)
           << " Hz, triangle period " << num(o.period) << " s, noise " << num(noise)
           << " counts RMS, output range " << num(st.outputRange, 6) << " counts\n";
    io.out << "line       y = " << num(st.slope, 6) << " u + " << num(st.intercept, 6) << "\n";
    io.out << "PI model   " << st.fit.model.operators() << " operators, fit "
           << num(st.fit.rmsErrorPercentOfRange, 3) << " % RMS of range\n";
    io.out << "step model " << QString::fromStdString(st.model.model.toString()) << ", fit "
           << num(st.model.figures.fitPercent, 4) << " %, R² " << num(st.model.figures.r2Percent, 4)
           << " %\n";
    io.out << "PID        " << control::tuningMethodName(o.method) << ": kp "
           << num(st.tuning.gains.kp) << ", ki " << num(st.tuning.gains.ki) << ", kd "
           << num(st.tuning.gains.kd) << ", n " << num(st.tuning.gains.n) << "\n";
    io.out << "scheme                       RMS %     max %     drift %\n";
    for (auto s : schemes) {
        const auto i = static_cast<std::size_t>(s);
        io.out << QString::fromLatin1(control::compensationSchemeName(s)).leftJustified(29)
               << num(st.errors[i].rmsPercent, 3).leftJustified(10)
               << num(st.errors[i].maxPercent, 3).leftJustified(10) << num(st.driftPercent[i], 2)
               << "\n";
    }
    return 0;
}

const piezoctl::CommandRegistrar reg{"compensate",
                                     "hysteresis-compensation figures on the virtual plant", kUsage,
                                     kOptions, runCompensate};

}  // namespace
