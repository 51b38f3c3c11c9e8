#include "experiment/catalog.h"

#include "experiment/catalog_detail.h"
#include "experiment/kinds.h"

#include <algorithm>
#include <cmath>

namespace piezo::experiment {

const ParameterSpec* ExperimentSpec::find(const QString& key) const {
    for (const auto& p : parameters)
        if (p.key == key)
            return &p;
    return nullptr;
}

const ParameterSpec* ExperimentSpec::named(const QString& message) const {
    for (const auto& p : parameters)
        if (message.startsWith(p.key + QLatin1Char(' ')) ||
            message.startsWith(p.key + QLatin1Char(':')) ||
            message.startsWith(p.key + QChar(0xFF1A)) ||
            message.startsWith(QLatin1Char('\'') + p.key + QLatin1Char('\'')))
            return &p;
    return nullptr;
}

const std::vector<ExperimentSpec>& catalog() {
    static const std::vector<ExperimentSpec> c = [] {
        std::vector<ExperimentSpec> specs;
        for (const ExperimentKind& k : experimentKinds())
            specs.push_back(k.spec);
        return specs;
    }();
    return c;
}

const ExperimentSpec* findExperiment(const QString& kind) {
    const ExperimentKind* k = findKind(kind);
    return k ? &k->spec : nullptr;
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

std::unique_ptr<Experiment> createExperiment(const QString& kind, device::DeviceClient& client,
                                             int channel, const ParameterValues& values,
                                             store::SessionStore* store, QString* error) {
    const ExperimentKind* entry = findKind(kind);
    if (!entry) {
        QStringList kinds;
        for (const auto& e : catalog())
            kinds << e.kind;
        if (error)
            *error = tr("unknown experiment '%1' (%2)").arg(kind, kinds.join(QStringLiteral(", ")));
        return nullptr;
    }
    Reader r(entry->spec, values, error);
    if (!r.checkKeys())
        return nullptr;
    return entry->create(r, {client, channel, store});
}

double closedLoopStepDuration(double predictedSettlingS, double predictionS) {
    return std::isfinite(predictedSettlingS) ? std::clamp(1.6 * predictedSettlingS, 20.0, 5000.0)
                                             : predictionS;
}

ParameterValues closedLoopStepValues(const ClosedLoopStep& step) {
    const control::PidGains& g = step.gains;
    ParameterValues v;
    v[QStringLiteral("kp")] = g.kp;
    v[QStringLiteral("ki")] = g.ki;
    v[QStringLiteral("kd")] = g.kd;
    v[QStringLiteral("n")] = g.n;
    v[QStringLiteral("b")] = g.b;
    v[QStringLiteral("c")] = g.c;
    v[QStringLiteral("reference")] = QStringLiteral("step");
    v[QStringLiteral("step-size")] = step.stepNm;
    v[QStringLiteral("from")] = step.fromV;
    if (step.throughInverse)
        v[QStringLiteral("inverse")] = QStringLiteral("pi");
    v[QStringLiteral("duration")] =
        std::ceil(closedLoopStepDuration(step.predictedSettlingS, step.predictionS));
    v[QStringLiteral("model")] = step.model;
    // The same reference path as the prediction (none: the run switches the device's off).
    if (!step.reference.empty()) {
        v[QStringLiteral("setpoint-filter")] =
            QString::fromStdString(control::referenceFilterText(step.reference.setpoint));
        v[QStringLiteral("feedforward-filter")] =
            QString::fromStdString(control::referenceFilterText(step.reference.feedforward));
        v[QStringLiteral("impulses")] =
            QString::fromStdString(control::shaperImpulsesText(step.reference.impulses));
    }
    return v;
}

QString checkParameters(const QString& kind, int channel, const ParameterValues& values,
                        store::SessionStore* store) {
    device::DeviceClient unconnected;
    QString error;
    const auto e = createExperiment(kind, unconnected, channel, values, store, &error);
    return e ? e->validate() : error;
}

}  // namespace piezo::experiment
