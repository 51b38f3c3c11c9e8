#include "session/servo_design.h"

#include "control/loop_analysis.h"
#include "data/json_number.h"
#include "experiment/procedures.h"

#include <QCoreApplication>

#include <algorithm>

namespace piezo::session {

namespace {

QString tr(const char* text) {  // the context lupdate gives this namespace's tr()
    return QCoreApplication::translate("piezo::session", text);
}

}  // namespace

QJsonObject servoDesignJson(const ServoDesign& design) {
    const control::PidGains& g = design.gains;
    QJsonObject o{{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}, {"n", g.n}, {"b", g.b}, {"c", g.c}};
    const QJsonObject path = experiment::referencePathJson(design.reference);
    if (!path.isEmpty())
        o.insert(QStringLiteral("path"), path);
    if (design.inverseOn)
        o.insert(QStringLiteral("inverse"),
                 *design.inverseOn ? QStringLiteral("pi") : QStringLiteral("none"));
    return o;
}

store::PidTrialRecord appliedTrial(int channel, const ServoDesign& design,
                                   const QJsonObject& predicted) {
    store::PidTrialRecord t;
    t.channel = channel;
    t.kp = design.gains.kp;
    t.ki = design.gains.ki;
    t.kd = design.gains.kd;
    // Applied, not yet run: the reference is the unit step the prediction is for.
    t.reference = servoDesignJson(design);
    t.reference.insert(QStringLiteral("shape"), QStringLiteral("applied"));
    t.predicted = predicted;
    return t;
}

QJsonObject predictedFigures(const control::LoopPrediction& prediction,
                             const control::PredictionOptions& options) {
    QJsonObject o;
    for (const auto& [key, value] : control::loopFigures(prediction.metrics, prediction.margins))
        o.insert(QString::fromStdString(key), data::jsonNumber(value));
    o.insert(QStringLiteral("stable"), prediction.margins.stable);
    o.insert(QStringLiteral("ts"), options.ts);
    o.insert(QStringLiteral("amplitude_counts"), options.amplitude);
    return o;
}

bool isAppliedTrial(const store::PidTrialRecord& trial) {
    return trial.reference.value(QStringLiteral("shape")).toString() == QLatin1String("applied");
}

ServoDesign trialDesign(const store::PidTrialRecord& trial, bool* pathRead) {
    ServoDesign d;
    const QJsonObject& r = trial.reference;
    d.gains.kp = trial.kp;
    d.gains.ki = trial.ki;
    d.gains.kd = trial.kd;
    d.gains.n = r.value(QStringLiteral("n")).toDouble(d.gains.n);
    d.gains.b = r.value(QStringLiteral("b")).toDouble(d.gains.b);
    d.gains.c = r.value(QStringLiteral("c")).toDouble(d.gains.c);
    bool read = true;
    if (r.contains(QStringLiteral("path"))) {
        const auto path =
            experiment::referencePathFromJson(r.value(QStringLiteral("path")).toObject());
        read = path.has_value();
        if (path)
            d.reference = *path;
    }
    if (r.contains(QStringLiteral("inverse")))
        d.inverseOn = r.value(QStringLiteral("inverse")).toString() == QLatin1String("pi");
    if (pathRead)
        *pathRead = read;
    return d;
}

std::vector<store::PidTrialRecord> channelTrials(const std::vector<store::PidTrialRecord>& all,
                                                 int channel) {
    std::vector<store::PidTrialRecord> out;
    for (const store::PidTrialRecord& t : all)
        if (!t.channel || *t.channel == channel)
            out.push_back(t);
    std::reverse(out.begin(), out.end());
    return out;
}

QStringList trialColumns() {
    return {tr("Trial"),          tr("Kind"),          tr("Kp"), tr("Ki"), tr("Kd"),
            tr("Settling pred."), tr("Settling meas.")};
}

QStringList trialRow(const store::PidTrialRecord& t) {
    auto seconds = [](const QJsonObject& o, const char* key) {
        const QJsonValue v = o[QLatin1String(key)];
        return v.isDouble() ? tr("%1 s").arg(v.toDouble(), 0, 'f', 1) : QStringLiteral("—");
    };
    const bool run = t.runId.has_value();
    return {QString::number(t.id),
            run ? tr("step run %1").arg(*t.runId) : tr("applied"),
            QString::number(t.kp, 'g', 5),
            QString::number(t.ki, 'g', 5),
            QString::number(t.kd, 'g', 5),
            seconds(t.predicted, "settling_time_s"),
            run ? seconds(t.measured, "settling_time_s") : QString()};
}

}  // namespace piezo::session
