#include "session/servo_design.h"

#include "control/loop_analysis.h"
#include "data/json_number.h"
#include "experiment/procedures.h"

namespace piezo::session {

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

}  // namespace piezo::session
