#include "ident/table_io.h"
#include "data/json_number.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <limits>

namespace piezo::ident {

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

std::optional<TransferFunction> modelFromJson(const QJsonObject& root, const std::string& where,
                                              std::string* error) {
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
    TransferFunction g;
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
        text += (i ? "," : "") + formatNumber(g.num[i], 17);
    text += "/";
    for (std::size_t i = 0; i < g.den.size(); ++i)
        text += (i ? "," : "") + formatNumber(g.den[i], 17);
    text += ":" + formatNumber(g.delay, 17);
    std::string why;
    auto parsed = parseTransferFunction(text, &why);
    if (!parsed)
        *error = where + ": " + why;
    return parsed;
}

QJsonArray complexes(const std::vector<std::complex<double>>& v) {
    QJsonArray a;
    for (const auto& z : v)
        a.append(QJsonArray{z.real(), z.imag()});
    return a;
}

// Pads to w characters (UTF-8 code points, so that "R² %" lines up with ASCII headers).
std::string padRight(std::string s, std::size_t w) {
    const auto chars = static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
    if (chars < w)
        s.append(w - chars, ' ');
    return s;
}

std::string sci(double v) {
    return formatNumber(v, 5);
}

std::string joinSpace(const std::vector<double>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? " " : "") + formatNumber(v[i], 12);
    return s;
}

}  // namespace

QJsonObject polynomialFitToJson(const PolynomialFit& f) {
    return {{"coefficients", data::jsonArray(f.coefficients)},
            {"r_squared", f.rSquared},
            {"rmse", f.rmse},
            {"samples", f.samples},
            {"u_min", f.uMin},
            {"u_max", f.uMax}};
}

QJsonObject residualsToJson(const ResidualAnalysis& r) {
    QJsonObject o;
    QJsonArray lags;
    for (int k = 0; k <= r.maxLag; ++k)
        lags.append(k);
    o.insert(QStringLiteral("lags"), lags);
    o.insert(QStringLiteral("autocorrelation"), data::jsonArray(r.autocorrelation));
    o.insert(QStringLiteral("cross_correlation"), data::jsonArray(r.crossCorrelation));
    o.insert(QStringLiteral("auto_bound"), r.autoBound);
    o.insert(QStringLiteral("cross_bound"), r.crossBound);
    o.insert(QStringLiteral("auto_outside"), r.autoOutside);
    o.insert(QStringLiteral("cross_outside"), r.crossOutside);
    o.insert(QStringLiteral("white"), r.white);
    o.insert(QStringLiteral("white_statistic"), r.whiteStatistic);
    o.insert(QStringLiteral("white_limit"), r.whiteLimit);
    o.insert(QStringLiteral("independent"), r.independent);
    o.insert(QStringLiteral("independence_statistic"), r.independenceStatistic);
    o.insert(QStringLiteral("independence_limit"), r.independenceLimit);
    o.insert(QStringLiteral("independence_dof"), r.independenceDof);
    return o;
}

ResidualAnalysis residualsFromJson(const QJsonObject& o) {
    ResidualAnalysis r;
    for (const auto& v : o.value(QStringLiteral("autocorrelation")).toArray())
        r.autocorrelation.push_back(v.toDouble());
    for (const auto& v : o.value(QStringLiteral("cross_correlation")).toArray())
        r.crossCorrelation.push_back(v.toDouble());
    if (r.autocorrelation.empty() || r.crossCorrelation.size() != r.autocorrelation.size())
        return {};
    r.maxLag = static_cast<int>(r.autocorrelation.size()) - 1;
    r.autoBound = o.value(QStringLiteral("auto_bound")).toDouble();
    r.crossBound = o.value(QStringLiteral("cross_bound")).toDouble();
    r.autoOutside = o.value(QStringLiteral("auto_outside")).toInt();
    r.crossOutside = o.value(QStringLiteral("cross_outside")).toInt();
    r.white = o.value(QStringLiteral("white")).toBool();
    r.whiteStatistic = o.value(QStringLiteral("white_statistic")).toDouble();
    r.whiteLimit = o.value(QStringLiteral("white_limit")).toDouble();
    r.independent = o.value(QStringLiteral("independent")).toBool();
    r.independenceStatistic = o.value(QStringLiteral("independence_statistic")).toDouble();
    r.independenceLimit = o.value(QStringLiteral("independence_limit")).toDouble();
    r.independenceDof = o.value(QStringLiteral("independence_dof")).toInt();
    return r;
}

QJsonObject tableToJson(const ModelTable& t) {
    QJsonObject root;
    root.insert(QStringLiteral("samples"), t.samples);
    root.insert(QStringLiteral("ts"), t.ts);
    root.insert(QStringLiteral("recommended"), t.recommended);
    root.insert(QStringLiteral("reason"), QString::fromStdString(t.reason));
    root.insert(QStringLiteral("criterion"), QLatin1String(criterionName(t.criterion)));
    QJsonArray byFit, byCriterion;
    for (int i : t.byFit)
        byFit.append(i);
    for (int i : t.byCriterion)
        byCriterion.append(i);
    root.insert(QStringLiteral("by_fit"), byFit);
    root.insert(QStringLiteral("by_criterion"), byCriterion);
    QJsonArray models;
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        const IdentifiedModel& m = t.models[i];
        QJsonObject o;
        o.insert(QStringLiteral("poles"), m.structure.poles);
        o.insert(QStringLiteral("zeros"), m.structure.zeros);
        o.insert(QStringLiteral("delay"), m.structure.delay);
        o.insert(QStringLiteral("num"), data::jsonArray(m.model.num));
        o.insert(QStringLiteral("den"), data::jsonArray(m.model.den));
        o.insert(QStringLiteral("delay_s"), m.model.delay);
        o.insert(QStringLiteral("offset"), m.offset);
        o.insert(QStringLiteral("input_rest"), m.inputRest);
        o.insert(QStringLiteral("fit_percent"), m.figures.fitPercent);
        o.insert(QStringLiteral("r2_percent"), m.figures.r2Percent);
        o.insert(QStringLiteral("mse"), m.figures.mse);
        o.insert(QStringLiteral("fpe"), piezo::data::jsonNumber(m.figures.fpe));
        o.insert(QStringLiteral("aic"), m.figures.aic);
        o.insert(QStringLiteral("bic"), m.figures.bic);
        o.insert(QStringLiteral("stable"), m.stable);
        o.insert(QStringLiteral("dc_gain"), piezo::data::jsonNumber(m.model.dcGain()));
        o.insert(QStringLiteral("pole_values"), complexes(m.model.poleValues()));
        o.insert(QStringLiteral("zero_values"), complexes(m.model.zeroValues()));
        QJsonArray sd;
        for (double v : m.paramStd)
            sd.append(piezo::data::jsonNumber(v));
        o.insert(QStringLiteral("param_std"), sd);
        o.insert(QStringLiteral("ms"), m.wallMs);
        o.insert(QStringLiteral("parameters"), m.figures.parameters);
        o.insert(QStringLiteral("initial"), QLatin1String(initialConditionName(m.initial)));
        if (m.initial == InitialCondition::Estimate)
            o.insert(QStringLiteral("initial_state"), data::jsonArray(m.initialState));
        if (m.startBeyondRecord)
            o.insert(QStringLiteral("start_beyond_record"), true);
        o.insert(QStringLiteral("starts"), m.starts);
        o.insert(QStringLiteral("starts_converged"), m.startsConverged);
        o.insert(QStringLiteral("starts_at_best"), m.startsAtBest);
        if (m.residuals.computed())
            o.insert(QStringLiteral("residuals"), residualsToJson(m.residuals));
        if (t.validation.size() == t.models.size()) {
            o.insert(QStringLiteral("validation_fit_percent"), t.validation[i].fitPercent);
            o.insert(QStringLiteral("validation_r2_percent"), t.validation[i].r2Percent);
        }
        models.append(o);
    }
    root.insert(QStringLiteral("models"), models);
    return root;
}

QByteArray tableToJsonText(const ModelTable& t) {
    return QJsonDocument(tableToJson(t)).toJson(QJsonDocument::Indented);
}

IdentifiedModel identifiedModelFromJson(const QJsonObject& o) {
    IdentifiedModel m;
    m.structure.poles = o.value(QStringLiteral("poles")).toInt();
    m.structure.zeros = o.value(QStringLiteral("zeros")).toInt();
    m.structure.delay = o.value(QStringLiteral("delay")).toBool();
    m.model.num = data::doubles(o.value(QStringLiteral("num")));
    m.model.den = data::doubles(o.value(QStringLiteral("den")));
    m.model.delay = o.value(QStringLiteral("delay_s")).toDouble();
    // y at rest and u at rest, for simulate(); 0 in files written before they were kept.
    m.offset = o.value(QStringLiteral("offset")).toDouble(0.0);
    m.inputRest = o.value(QStringLiteral("input_rest")).toDouble(0.0);
    return m;
}

std::optional<ModelTable> tableFromJson(const QJsonObject& root, std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    auto fail = [&](const std::string& what) {
        err = what;
        return std::nullopt;
    };
    ModelTable t;
    if (!root.value(QStringLiteral("samples")).isDouble() ||
        !root.value(QStringLiteral("ts")).isDouble() ||
        !root.value(QStringLiteral("models")).isArray())
        return fail("The table needs numeric \"samples\" and \"ts\" and a \"models\" array.");
    t.samples = root.value(QStringLiteral("samples")).toInt();
    t.ts = root.value(QStringLiteral("ts")).toDouble();
    t.recommended = root.value(QStringLiteral("recommended")).toInt(-1);
    const QJsonArray models = root.value(QStringLiteral("models")).toArray();
    bool validated = !models.isEmpty();
    for (int i = 0; i < models.size(); ++i) {
        const QJsonObject o = models[i].toObject();
        const std::string at = "Model " + std::to_string(i) + ": ";
        for (const char* key : {"poles", "zeros", "delay_s", "fit_percent", "mse", "aic", "bic"})
            if (!o.value(QLatin1String(key)).isDouble())
                return fail(at + "\"" + key + "\" is missing or not a number.");
        for (const char* key : {"num", "den"})
            if (!o.value(QLatin1String(key)).isArray())
                return fail(at + "\"" + key + "\" is missing or not an array.");
        IdentifiedModel m = identifiedModelFromJson(o);
        if (static_cast<int>(m.model.den.size()) != m.structure.poles + 1 ||
            static_cast<int>(m.model.num.size()) != m.structure.zeros + 1)
            return fail(at + "\"num\" and \"den\" do not match \"poles\" and \"zeros\".");
        for (const auto& v : o.value(QStringLiteral("param_std")).toArray())
            m.paramStd.push_back(v.isDouble() ? v.toDouble()
                                              : std::numeric_limits<double>::infinity());
        m.figures.samples = t.samples;
        m.figures.fitPercent = o.value(QStringLiteral("fit_percent")).toDouble();
        m.figures.r2Percent = r2PercentOf(o, "r2_percent", "fit_percent");
        m.figures.mse = o.value(QStringLiteral("mse")).toDouble();
        m.figures.aic = o.value(QStringLiteral("aic")).toDouble();
        m.figures.bic = o.value(QStringLiteral("bic")).toDouble();
        // "parameters" (d) is written since issue 13; older files give it through AIC =
        // N ln(mse) + 2 d + N (ln 2 pi + 1), inverted with the one formula.
        const QJsonValue dv = o.value(QStringLiteral("parameters"));
        if (dv.isDouble()) {
            m.figures.parameters = dv.toInt();
        } else {
            FitFigures none;
            none.samples = t.samples;
            none.mse = m.figures.mse;
            setInformationCriteria(&none);
            const double d = std::round((m.figures.aic - none.aic) / 2.0);
            m.figures.parameters =
                std::isfinite(d) ? static_cast<int>(d) : m.structure.parameterCount();
        }
        setInformationCriteria(&m.figures);
        m.figures.aic = o.value(QStringLiteral("aic")).toDouble();
        m.figures.bic = o.value(QStringLiteral("bic")).toDouble();
        if (o.value(QStringLiteral("fpe")).isDouble())
            m.figures.fpe = o.value(QStringLiteral("fpe")).toDouble();
        // Older files were all fitted at rest in steady state.
        const auto ic = parseInitialCondition(
            o.value(QStringLiteral("initial")).toString(QStringLiteral("steady")).toStdString());
        if (!ic || *ic == InitialCondition::Auto)
            return fail(at + "\"initial\" is not zero, steady or estimate.");
        m.initial = *ic;
        for (const auto& v : o.value(QStringLiteral("initial_state")).toArray())
            m.initialState.push_back(v.toDouble());
        if (m.initial == InitialCondition::Estimate &&
            static_cast<int>(m.initialState.size()) != m.structure.poles)
            return fail(at + "\"initial_state\" needs one value per pole.");
        m.startBeyondRecord = m.initial == InitialCondition::Estimate &&
                              o.value(QStringLiteral("start_beyond_record")).toBool(false);
        m.starts = o.value(QStringLiteral("starts")).toInt(1);
        m.startsConverged = o.value(QStringLiteral("starts_converged")).toInt(0);
        m.startsAtBest = o.value(QStringLiteral("starts_at_best")).toInt(0);
        m.residuals = residualsFromJson(o.value(QStringLiteral("residuals")).toObject());
        m.stable = o.value(QStringLiteral("stable")).toBool(m.model.isStable());
        m.minimumPhase = m.model.isMinimumPhase();
        m.wallMs = o.value(QStringLiteral("ms")).toDouble();
        validated = validated && o.value(QStringLiteral("validation_fit_percent")).isDouble();
        t.models.push_back(m);
    }
    if (validated)
        for (const auto& v : models) {
            const QJsonObject o = v.toObject();
            FitFigures f;
            f.fitPercent = o.value(QStringLiteral("validation_fit_percent")).toDouble();
            f.r2Percent = r2PercentOf(o, "validation_r2_percent", "validation_fit_percent");
            t.validation.push_back(f);
        }
    if (t.recommended < -1 || t.recommended >= static_cast<int>(t.models.size()))
        return fail("\"recommended\" is not the index of a model.");
    // The rankings as written, else (older files) from the figures; no "criterion": AICc.
    const QString criterion = root.value(QStringLiteral("criterion")).toString();
    if (const auto c = parseCriterion(criterion.toStdString()))
        t.criterion = *c;
    t.reason = root.value(QStringLiteral("reason")).toString().toStdString();
    orderTable(&t);
    for (auto [key, order] :
         {std::pair{"by_fit", &t.byFit}, std::pair{"by_criterion", &t.byCriterion}}) {
        const QJsonArray written = root.value(QLatin1String(key)).toArray();
        std::vector<int> read;
        for (const auto& v : written)
            if (v.isDouble() && v.toInt() >= 0 && v.toInt() < static_cast<int>(t.models.size()))
                read.push_back(v.toInt());
        if (read.size() == t.models.size())
            *order = read;
    }
    return t;
}

std::string tableToText(const ModelTable& t) {
    const bool validated = t.validation.size() == t.models.size() && !t.models.empty();
    std::size_t gWidth = 4, dWidth = 5;
    auto delayText = [](const IdentifiedModel& m) {
        return m.structure.delay ? formatNumber(m.model.delay, 4) + " s" : std::string("no");
    };
    for (const auto& m : t.models) {
        gWidth = std::max(gWidth, m.model.toString().size());
        dWidth = std::max(dWidth, delayText(m).size());
    }
    std::string out;
    out += padRight("#", 4) + padRight("Poles", 7) + padRight("Zeros", 7) +
           padRight("Delay", dWidth + 2) + padRight("G(s)", gWidth + 2) + padRight("Fit %", 9) +
           padRight("R² %", 9) +
           (validated ? padRight("Val. fit %", 12) + padRight("Val. R² %", 11) : "") +
           padRight("MSE", 13) + padRight(criterionName(t.criterion), 14) + padRight("Init", 10) +
           padRight("Starts", 8) + "Flags\n";
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        const IdentifiedModel& m = t.models[i];
        std::string flags;
        if (static_cast<int>(i) == t.recommended)
            flags += "recommended ";
        if (!m.stable)
            flags += "unstable ";
        if (!m.minimumPhase)
            flags += "non-minimum-phase ";
        if (m.startBeyondRecord)
            flags += "start-beyond-record ";
        if (!flags.empty())
            flags.pop_back();
        out += padRight(std::to_string(i + 1), 4) + padRight(std::to_string(m.structure.poles), 7) +
               padRight(std::to_string(m.structure.zeros), 7) + padRight(delayText(m), dWidth + 2) +
               padRight(m.model.toString(), gWidth + 2) +
               padRight(percentText(m.figures.fitPercent), 9) +
               padRight(percentText(m.figures.r2Percent), 9) +
               (validated ? padRight(percentText(t.validation[i].fitPercent), 12) +
                                padRight(percentText(t.validation[i].r2Percent), 11)
                          : "") +
               padRight(sci(m.figures.mse), 13) +
               padRight(formatFixed(criterionValue(m.figures, t.criterion), 1), 14) +
               padRight(initialConditionName(m.initial), 10) +
               padRight(std::to_string(m.startsConverged) + "/" + std::to_string(m.starts), 8) +
               flags + "\n";
    }
    auto ranking = [&](const std::vector<int>& order) {
        std::string s;
        for (std::size_t k = 0; k < order.size(); ++k)
            s += (k ? " > " : "") + t.models[static_cast<std::size_t>(order[k])].structure.label();
        return s;
    };
    out +=
        "\nFit %: 100 (1 - |y - yhat| / |y - mean y|), NRMSE as MATLAB's compare; it ranks "
        "and recommends.\n"
        "R² %:  100 (1 - |y - yhat|^2 / |y - mean y|^2), the coefficient of determination: "
        "the paper's fitting rate, as far as its numbers show.\n";
    if (std::any_of(t.models.begin(), t.models.end(),
                    [](const IdentifiedModel& m) { return m.startBeyondRecord; }))
        out +=
            "start-beyond-record: the estimated initial state's free response leaves twice "
            "the span of the record's output (it cancels the level); never recommended.\n";
    out += "Ranked by fit" + std::string(validated ? " (validation)" : "") + ": " +
           ranking(t.byFit) + "\n";
    out += "Ranked by " + std::string(criterionName(t.criterion)) + ": " + ranking(t.byCriterion) +
           "\n";
    if (t.recommended >= 0)
        out += "Recommended: #" + std::to_string(t.recommended + 1) + " " +
               t.models[static_cast<std::size_t>(t.recommended)].structure.label() + ". " +
               t.reason + "\n";
    else
        out += "Recommended: none. " + t.reason + "\n";
    out += std::to_string(t.samples) + " samples at " + formatNumber(t.ts) + " s, " +
           formatFixed(t.wallMs, 0) + " ms" + (t.cancelled ? " (cancelled)" : "") + "\n";
    return out;
}

std::string tableToCsv(const ModelTable& t) {
    const bool validated = t.validation.size() == t.models.size() && !t.models.empty();
    std::string out =
        "index,poles,zeros,delay,num,den,delay_s,fit_percent,r2_percent,mse,fpe,aic,aicc,bic,"
        "stable,minimum_phase,dc_gain,param_std,ms,recommended";
    out += validated ? ",validation_fit_percent,validation_r2_percent\n" : "\n";
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        const IdentifiedModel& m = t.models[i];
        const FitFigures& f = m.figures;
        out += std::to_string(i) + "," + std::to_string(m.structure.poles) + "," +
               std::to_string(m.structure.zeros) + "," + (m.structure.delay ? "true" : "false") +
               "," + joinSpace(m.model.num) + "," + joinSpace(m.model.den) + "," +
               formatNumber(m.model.delay, 12) + "," + formatNumber(f.fitPercent, 10) + "," +
               formatNumber(f.r2Percent, 10) + "," + formatNumber(f.mse, 10) + "," +
               formatNumber(f.fpe, 10) + "," + formatNumber(f.aic, 10) + "," +
               formatNumber(f.aicc, 10) + "," + formatNumber(f.bic, 10) + "," +
               (m.stable ? "true" : "false") + "," + (m.minimumPhase ? "true" : "false") + "," +
               formatNumber(m.model.dcGain(), 10) + "," + joinSpace(m.paramStd) + "," +
               formatFixed(m.wallMs, 1) + "," +
               (static_cast<int>(i) == t.recommended ? "true" : "false");
        out += validated ? "," + formatNumber(t.validation[i].fitPercent, 10) + "," +
                               formatNumber(t.validation[i].r2Percent, 10) + "\n"
                         : "\n";
    }
    return out;
}

std::string residualsToText(const ModelTable& t) {
    std::string out;
    int lags = 0;
    double autoBound = 0.0;
    for (const auto& m : t.models)
        if (m.residuals.computed()) {
            lags = m.residuals.maxLag;
            autoBound = m.residuals.autoBound;
            break;
        }
    if (lags == 0)
        return "Residuals: not computed.\n";
    out += "Residuals on the estimation data, lags 0.." + std::to_string(lags) +
           ", 99% bounds (autocorrelation +/-" + formatNumber(autoBound, 3) +
           "); verdicts by joint chi-square tests at 1%:\n";
    out += padRight("#", 4) + padRight("Model", 9) + padRight("White", 7) +
           padRight("Q / limit", 18) + padRight("Lags out", 10) + padRight("Independent", 13) +
           padRight("S / limit (dof)", 22) + padRight("Bound", 9) + "Lags out\n";
    for (std::size_t i = 0; i < t.models.size(); ++i) {
        const IdentifiedModel& m = t.models[i];
        const ResidualAnalysis& r = m.residuals;
        if (!r.computed())
            continue;
        out += padRight(std::to_string(i + 1), 4) + padRight(m.structure.label(), 9) +
               padRight(r.white ? "yes" : "no", 7) +
               padRight(formatNumber(r.whiteStatistic, 4) + " / " + formatNumber(r.whiteLimit, 3),
                        18) +
               padRight(std::to_string(r.autoOutside) + "/" + std::to_string(r.maxLag), 10) +
               padRight(r.independent ? "yes" : "no", 13) +
               padRight(formatNumber(r.independenceStatistic, 4) + " / " +
                            formatNumber(r.independenceLimit, 3) + " (" +
                            std::to_string(r.independenceDof) + ")",
                        22) +
               padRight(formatNumber(r.crossBound, 3), 9) + std::to_string(r.crossOutside) + "/" +
               std::to_string(r.maxLag + 1) + "\n";
    }
    return out;
}

std::string modelArgument(const TransferFunction& g) {
    auto list = [](const std::vector<double>& c) {
        std::string s;
        for (std::size_t i = 0; i < c.size(); ++i)
            s += (i ? "," : "") + formatNumber(c[i], 12);
        return s;
    };
    std::string t = list(g.num) + "/" + list(g.den);
    if (g.delay > 0)
        t += ":" + formatNumber(g.delay, 12);
    return t;
}

std::optional<TransferFunction> modelFromArgument(const std::string& argument, std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    std::optional<TransferFunction> g;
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
        g = parseTransferFunction(argument, &err);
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

std::string percentText(double percent) {
    return formatFixed(percent, percentDecimals(percent));
}

QString percentQText(double percent) {
    return QString::fromStdString(percentText(percent));
}

double r2PercentOf(const QJsonObject& o, const char* r2Key, const char* fitKey) {
    const QJsonValue r2 = o.value(QLatin1String(r2Key));
    return r2.isDouble() ? r2.toDouble()
                         : r2PercentFromFit(o.value(QLatin1String(fitKey)).toDouble());
}

}  // namespace piezo::ident
