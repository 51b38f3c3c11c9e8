#include "control/cli_support.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace piezo::control {

namespace {

bool numbers(const QJsonValue& v, std::vector<double>* out) {
    if (!v.isArray() || v.toArray().isEmpty())
        return false;
    out->clear();
    for (const QJsonValue& x : v.toArray()) {
        if (!x.isDouble())
            return false;
        out->push_back(x.toDouble());
    }
    return true;
}

std::optional<ident::TransferFunction> modelFromJson(const QJsonObject& root,
                                                     const std::string& where, std::string* error) {
    QJsonObject m = root;
    if (root.contains(QLatin1String("models"))) {
        const QJsonArray models = root.value(QLatin1String("models")).toArray();
        const QJsonValue rec = root.value(QLatin1String("recommended"));
        int index = models.size() == 1 ? 0 : -1;
        if (rec.isDouble())
            index = rec.toInt(-1);
        if (index < 0 || index >= models.size() || !models.at(index).isObject()) {
            *error = where + ": \"recommended\" does not name one of the " +
                     std::to_string(models.size()) + " models";
            return std::nullopt;
        }
        m = models.at(index).toObject();
    }
    ident::TransferFunction g;
    if (!numbers(m.value(QLatin1String("num")), &g.num) ||
        !numbers(m.value(QLatin1String("den")), &g.den)) {
        *error = where + ": a model needs numeric arrays \"num\" and \"den\"";
        return std::nullopt;
    }
    const QJsonValue d = m.contains(QLatin1String("delay_s")) ? m.value(QLatin1String("delay_s"))
                                                              : m.value(QLatin1String("delay"));
    g.delay = d.isDouble() ? d.toDouble() : 0.0;
    // Round-trip through the text form so that the file gets the parser's checks.
    std::string text;
    for (std::size_t i = 0; i < g.num.size(); ++i)
        text += (i ? "," : "") + ident::formatNumber(g.num[i], 17);
    text += "/";
    for (std::size_t i = 0; i < g.den.size(); ++i)
        text += (i ? "," : "") + ident::formatNumber(g.den[i], 17);
    text += ":" + ident::formatNumber(g.delay, 17);
    std::string why;
    auto parsed = ident::parseTransferFunction(text, &why);
    if (!parsed)
        *error = where + ": " + why;
    return parsed;
}

}  // namespace

std::optional<ident::TransferFunction> modelFromArgument(const std::string& argument,
                                                         std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    std::optional<ident::TransferFunction> g;
    const QString path = QString::fromStdString(argument);
    const bool looksLikeFile = path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
    if (QFileInfo(path).isFile()) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err = argument + ": cannot be read";
            return std::nullopt;
        }
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
        if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
            err = argument + ": not a JSON object (" + pe.errorString().toStdString() +
                  " at offset " + std::to_string(pe.offset) + ")";
            return std::nullopt;
        }
        g = modelFromJson(doc.object(), argument, &err);
    } else if (looksLikeFile) {
        err = argument + ": no such file";
        return std::nullopt;
    } else {
        g = ident::parseTransferFunction(argument, &err);
    }
    if (!g)
        return std::nullopt;
    if (g->poles() < 1 || g->zeros() >= g->poles()) {
        err = "the model " + g->toString() +
              " is not strictly proper: it needs more poles than zeros";
        return std::nullopt;
    }
    return g;
}

std::vector<std::pair<std::string, double>> loopFigures(const StepMetrics& s,
                                                        const LoopMargins& m) {
    return {{"rise_time_s", s.riseTime},
            {"overshoot_percent", s.overshootPercent},
            {"undershoot_percent", s.undershootPercent},
            {"settling_time_s", s.settlingTime},
            {"steady_state_error", s.steadyStateError},
            {"iae", s.iae},
            {"ise", s.ise},
            {"itae", s.itae},
            {"peak_u", s.peakU},
            {"gain_margin_db", m.gainMarginDb},
            {"phase_margin_deg", m.phaseMarginDeg},
            {"crossover_rad_s", m.crossoverRadS},
            {"ms", m.ms}};
}

}  // namespace piezo::control
