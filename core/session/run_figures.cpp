#include "session/run_figures.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "experiment/stored_runs.h"
#include "ident/model_table.h"
#include "ident/table_io.h"
#include "store/session_store.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace piezo::session {

namespace {

QString fmt(const QJsonValue& v, int prec = 3, const QString& unit = {}) {
    if (!v.isDouble())
        return QStringLiteral("—");
    return QString::number(v.toDouble(), 'f', prec) +
           (unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
}

QString fixed(double v, int prec) {
    return std::isfinite(v) ? QString::number(v, 'f', prec) : QStringLiteral("—");
}

QString percent(double v) {
    return std::isfinite(v) ? ident::percentQText(v) : QStringLiteral("—");
}

// "1.30068 u − 2634.6": a polynomial, highest power first, in the variable `x`.
QString polynomialText(const QJsonArray& c, const QString& x) {
    QString out;
    const int n = static_cast<int>(c.size());
    for (int i = 0; i < n; ++i) {
        const double a = c[i].toDouble();
        const int power = n - 1 - i;
        QString term = QString::number(std::abs(a), 'g', 6);
        if (power >= 1)
            term += QStringLiteral(" ") + x;
        if (power >= 2)
            term += QStringLiteral("<sup>%1</sup>").arg(power);
        if (out.isEmpty())
            out = (a < 0 ? QStringLiteral("−") : QString()) + term;
        else
            out += (a < 0 ? QStringLiteral(" − ") : QStringLiteral(" + ")) + term;
    }
    return out;
}

double polyval(const QJsonArray& c, double x) {
    double y = 0;
    for (const auto& v : c)
        y = y * x + v.toDouble();
    return y;
}

FigureSeries series(const QString& name, Tone tone,
                    FigureSeries::Style style = FigureSeries::Style::Line, double width = 1.5) {
    FigureSeries s;
    s.name = name;
    s.tone = tone;
    s.style = style;
    s.width = width;
    return s;
}

void push(FigureSeries& s, double x, double y) {
    s.x.push_back(x);
    s.y.push_back(y);
}

FigureMarker vline(double x, const QString& label, Tone tone) {
    return {true, x, label, tone};
}

FigureMarker hline(double y, Tone tone) {
    return {false, y, QString(), tone};
}

// Time from the run's first sample, for each sample with the field.
template <typename Get>
FigureSeries sampled(const std::vector<store::SampleRecord>& samples, FigureSeries s, Get get) {
    const double t0 = samples.empty() ? 0 : samples.front().t;
    for (const auto& r : samples)
        if (const auto v = get(r))
            push(s, r.t - t0, static_cast<double>(*v));
    return s;
}

Figure figure(const QString& title, const QString& xTitle, const QString& yTitle) {
    Figure g;
    g.title = title;
    g.xTitle = xTitle;
    g.yTitle = yTitle;
    return g;
}

// A figure of residuals or errors: zero is marked.
Figure residualFigure(const QString& title, const QString& xTitle, const QString& yTitle) {
    Figure f = figure(title, xTitle, yTitle);
    f.markers.push_back(hline(0.0, Tone::Reference));
    return f;
}

// A kind's two figures, the main one first.
void addFigures(RunFigures& f, Figure main, Figure second) {
    f.figures.push_back(std::move(main));
    f.figures.push_back(std::move(second));
}

// The output of the run against time.
Figure outputFigure(const std::vector<store::SampleRecord>& samples, FigureSeries::Style style) {
    Figure g = figure(RunFigures::tr("The output"), RunFigures::tr("time from the start [s]"),
                      RunFigures::tr("output [V]"));
    g.series.push_back(sampled(samples, series(RunFigures::tr("output"), Tone::Output, style, 1.2),
                               [](const store::SampleRecord& s) { return s.volts; }));
    return g;
}

AxisRange widened(double lo, double hi, double share) {
    if (!(lo <= hi))
        return {0, 1};
    if (hi - lo <= 0)
        return {lo - 0.5, hi + 0.5};
    const double m = (hi - lo) * share;
    return {lo - m, hi + m};
}

}  // namespace

bool Figure::hasData() const {
    return std::any_of(series.begin(), series.end(),
                       [](const FigureSeries& s) { return !s.x.empty(); });
}

AxisRange Figure::xRange() const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : series)
        for (double v : s.x)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    for (const auto& m : markers)
        if (m.vertical && std::isfinite(m.value)) {
            lo = std::min(lo, m.value);
            hi = std::max(hi, m.value);
        }
    const bool symbols = std::any_of(series.begin(), series.end(), [](const FigureSeries& s) {
        return s.style == FigureSeries::Style::Dots || s.style == FigureSeries::Style::Sticks;
    });
    return widened(lo, hi, symbols ? 0.06 : 0.02);
}

AxisRange Figure::yRange() const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : series)
        for (double v : s.y)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    for (const auto& m : markers)
        if (!m.vertical && std::isfinite(m.value)) {
            lo = std::min(lo, m.value);
            hi = std::max(hi, m.value);
        }
    return widened(lo, hi, 0.05);
}

Qt::Alignment Figure::emptiestCorner() const {
    // A legend of a few entries covers about a third of the width and a quarter of the
    // height of a report's plot.
    constexpr double kWidth = 0.35, kHeight = 0.28;
    constexpr int kSteps = 16;  // points sampled along a segment or a stem
    const AxisRange x = xRange(), y = yRange();
    const Qt::Alignment corners[] = {Qt::AlignTop | Qt::AlignRight, Qt::AlignTop | Qt::AlignLeft,
                                     Qt::AlignBottom | Qt::AlignRight,
                                     Qt::AlignBottom | Qt::AlignLeft};
    std::size_t hidden[4] = {0, 0, 0, 0};
    auto count = [&](double px, double py) {
        const double u = (px - x.lo) / (x.hi - x.lo), v = (py - y.lo) / (y.hi - y.lo);
        const bool right = u >= 1 - kWidth, left = u <= kWidth;
        const bool top = v >= 1 - kHeight, bottom = v <= kHeight;
        hidden[0] += top && right;
        hidden[1] += top && left;
        hidden[2] += bottom && right;
        hidden[3] += bottom && left;
    };
    for (const FigureSeries& s : series) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
                continue;
            count(s.x[i], s.y[i]);
            const bool line =
                s.style == FigureSeries::Style::Line || s.style == FigureSeries::Style::Steps;
            for (int k = 1; k < kSteps; ++k) {
                const double f = double(k) / kSteps;
                if (s.style == FigureSeries::Style::Sticks)
                    count(s.x[i], s.y[i] * f);
                else if (line && i + 1 < n && std::isfinite(s.x[i + 1]) &&
                         std::isfinite(s.y[i + 1]))
                    count(s.x[i] + (s.x[i + 1] - s.x[i]) * f, s.y[i] + (s.y[i + 1] - s.y[i]) * f);
            }
        }
    }
    const std::size_t best = std::min_element(std::begin(hidden), std::end(hidden)) - hidden;
    return corners[best];
}

namespace {

using Style = FigureSeries::Style;

void describeInit(RunFigures& f, const QJsonObject& r,
                  const std::vector<store::SampleRecord>& samples) {
    f.headline = RunFigures::tr(
                     "<b>Zero position %1</b> (%2 counts), std %3, drift %4 (%5 over the "
                     "run)%6 — %7 samples in %8")
                     .arg(fmt(r[QLatin1String("zero_nm")], 2, RunFigures::tr("nm")))
                     .arg(fmt(r[QLatin1String("zero_counts")], 1))
                     .arg(fmt(r[QLatin1String("std_nm")], 2, RunFigures::tr("nm")))
                     .arg(fmt(r[QLatin1String("drift_nm_per_s")], 3, RunFigures::tr("nm/s")))
                     .arg(fmt(r[QLatin1String("drift_nm")], 2, RunFigures::tr("nm")))
                     .arg(r[QLatin1String("drift_warning")].toBool()
                              ? RunFigures::tr(" <span style='color:#b06000'>drift warning</span>")
                              : QString())
                     .arg(r[QLatin1String("samples")].toInt())
                     .arg(fmt(r[QLatin1String("duration_s")], 2, RunFigures::tr("s")));
    Figure fig =
        figure(RunFigures::tr("The readings at rest and their mean"),
               RunFigures::tr("time from the start [s]"), RunFigures::tr("displacement [nm]"));
    fig.series.push_back(sampled(samples,
                                 series(RunFigures::tr("readings"), Tone::Measured, Style::Dots),
                                 [](const store::SampleRecord& s) { return s.positionNm; }));
    if (r[QLatin1String("zero_nm")].isDouble())
        fig.markers.push_back(hline(r[QLatin1String("zero_nm")].toDouble(), Tone::Predicted));
    f.figures.push_back(std::move(fig));
}

void describeSweep(RunFigures& f, const QJsonObject& r) {
    const QJsonObject fit = r[QLatin1String("fit")].toObject();
    const QJsonArray coeff = fit[QLatin1String("coefficients")].toArray();
    f.headline = RunFigures::tr(
                     "<b>y = %1</b> (counts against DAC code u, eq. (2)), R² %2, RMSE %3 "
                     "counts; hysteresis <b>%4% of range</b>; %5 levels of %6")
                     .arg(polynomialText(coeff, QStringLiteral("u")))
                     .arg(fmt(fit[QLatin1String("r_squared")], 6))
                     .arg(fmt(fit[QLatin1String("rmse")], 1))
                     .arg(fmt(r[QLatin1String("hysteresis_percent")], 2))
                     .arg(r[QLatin1String("levels")].toInt())
                     .arg(r[QLatin1String("expected_levels")].toInt());
    // Each point: [code, volts, counts, ..., ascending].
    const QJsonArray points = r[QLatin1String("points")].toArray();
    const Style style = points.size() > 400 ? Style::Line : Style::Dots;
    Figure main = figure(RunFigures::tr("The sweep's branches and eq. (2)'s line (Fig. 5)"),
                         RunFigures::tr("output [V]"), RunFigures::tr("sensor [counts]"));
    FigureSeries up = series(RunFigures::tr("ascending"), Tone::Measured, style);
    FigureSeries down = series(RunFigures::tr("descending"), Tone::Descending, style);
    Figure second =
        residualFigure(RunFigures::tr("The residuals of eq. (2)'s line"),
                       RunFigures::tr("output [V]"), RunFigures::tr("residual [counts]"));
    FigureSeries resUp = series(RunFigures::tr("ascending"), Tone::Measured, Style::Dots);
    FigureSeries resDown = series(RunFigures::tr("descending"), Tone::Descending, Style::Dots);
    for (const auto& v : points) {
        const QJsonArray a = v.toArray();
        const bool ascending = a[4].toInt() > 0;
        const double volts = a[1].toDouble(), counts = a[2].toDouble(), code = a[0].toDouble();
        push(ascending ? up : down, volts, counts);
        push(ascending ? resUp : resDown, volts, counts - polyval(coeff, code));
    }
    main.series.push_back(std::move(up));
    main.series.push_back(std::move(down));
    if (!coeff.isEmpty()) {
        FigureSeries line =
            series(RunFigures::tr("fit (eq. 2)"), Tone::Reference, Style::Line, 1.0);
        for (int i = 0; i <= 50; ++i) {
            const double code = 65535.0 * i / 50.0;
            push(line, code * 150.0 / 65536.0, polyval(coeff, code));
        }
        main.series.push_back(std::move(line));
    }
    second.series.push_back(std::move(resUp));
    second.series.push_back(std::move(resDown));
    addFigures(f, std::move(main), std::move(second));
}

void describeStep(RunFigures& f, const QJsonObject& r,
                  const std::vector<store::SampleRecord>& samples) {
    const double y0 = r[QLatin1String("y0_counts")].toDouble();
    const double y1 = r[QLatin1String("y1_counts")].toDouble();
    const double band = r[QLatin1String("band")].toDouble(0.02);
    const double stepAt = r[QLatin1String("step_time_s")].toDouble();
    const bool settled = r[QLatin1String("settled")].toBool();
    if (r[QLatin1String("imported")].toBool())
        f.headline = RunFigures::tr(
                         "A step test recorded elsewhere and imported (piezoctl import): "
                         "%1 samples; its record as the file gave it, without the "
                         "figures a recorded test computes")
                         .arg(r[QLatin1String("samples")].toInteger());
    else
        f.headline =
            RunFigures::tr(
                "Step %1 → %2 DAC codes: %3 → %4 counts, static gain <b>%5 counts/code</b>; "
                "settling (%6% band) <b>%7</b>%8; %9 samples at %10")
                .arg(fmt(r[QLatin1String("u0_code")], 0))
                .arg(fmt(r[QLatin1String("u1_code")], 0))
                .arg(fmt(r[QLatin1String("y0_counts")], 1))
                .arg(fmt(r[QLatin1String("y1_counts")], 1))
                .arg(fmt(r[QLatin1String("static_gain")], 4))
                .arg(band * 100, 0, 'g', 3)
                .arg(fmt(r[QLatin1String("settling_time_s")], 1, RunFigures::tr("s")))
                .arg(settled ? QString()
                             : RunFigures::tr(" (not settled before the end of the record)"))
                .arg(r[QLatin1String("samples")].toInt())
                .arg(fmt(r[QLatin1String("ts")], 3, RunFigures::tr("s")));
    // A record imported in nanometres has no counts: its response is drawn in nm.
    const bool counts = samples.empty() || samples.front().counts;
    const bool imported = r[QLatin1String("imported")].toBool();  // no y1_counts, no band
    Figure main =
        figure(imported ? RunFigures::tr("The step response")
                        : RunFigures::tr("The step response with its settling band"),
               RunFigures::tr("time from the start [s]"),
               counts ? RunFigures::tr("sensor [counts]") : RunFigures::tr("position [nm]"));
    if (counts)
        main.series.push_back(sampled(samples, series(RunFigures::tr("response"), Tone::Measured),
                                      [](const store::SampleRecord& s) { return s.counts; }));
    else
        main.series.push_back(sampled(samples, series(RunFigures::tr("response"), Tone::Measured),
                                      [](const store::SampleRecord& s) { return s.positionNm; }));
    if (r.contains(QLatin1String("y1_counts"))) {
        const double b = band * std::abs(y1 - y0);
        main.markers.push_back(hline(y1 + b, Tone::Band));
        main.markers.push_back(hline(y1 - b, Tone::Band));
        main.markers.push_back(vline(stepAt, RunFigures::tr("step"), Tone::Reference));
        if (r[QLatin1String("settling_time_s")].isDouble())
            main.markers.push_back(vline(stepAt + r[QLatin1String("settling_time_s")].toDouble(),
                                         RunFigures::tr("settled"), Tone::Predicted));
    }
    addFigures(f, std::move(main), outputFigure(samples, Style::Steps));
}

void describeVerify(RunFigures& f, const QJsonObject& r) {
    const QJsonArray points = r[QLatin1String("points")].toArray();
    f.headline = RunFigures::tr("Worst error <b>%1% of range</b> (eqs. (8)-(9)) over %2 targets")
                     .arg(fmt(r[QLatin1String("max_error_percent_of_range")], 3))
                     .arg(points.size());
    FigureTable table;
    table.header = {RunFigures::tr("target [counts]"), RunFigures::tr("input [code]"),
                    RunFigures::tr("measured [counts]"), RunFigures::tr("error [counts]"),
                    RunFigures::tr("error [% of range]")};
    Figure main = figure(RunFigures::tr("Target against measured (eqs. (8)-(9))"),
                         RunFigures::tr("target [counts]"), RunFigures::tr("output [counts]"));
    main.maxXTicks = 3;  // five-digit counts on a narrow plot
    FigureSeries target = series(RunFigures::tr("target"), Tone::Reference, Style::Line, 1.0);
    FigureSeries measured = series(RunFigures::tr("measured"), Tone::Measured, Style::Dots);
    Figure second =
        residualFigure(RunFigures::tr("The error at each target"),
                       RunFigures::tr("target [counts]"), RunFigures::tr("error [% of range]"));
    second.maxXTicks = 4;
    FigureSeries err = series(RunFigures::tr("error"), Tone::Descending, Style::Sticks, 3.0);
    for (const auto& v : points) {
        const QJsonObject o = v.toObject();
        table.rows.push_back(
            {fmt(o[QLatin1String("target_counts")], 1), fmt(o[QLatin1String("input_code")], 0),
             fmt(o[QLatin1String("measured_counts")], 1), fmt(o[QLatin1String("error_counts")], 1),
             fmt(o[QLatin1String("error_percent_of_range")], 3)});
        const double t = o[QLatin1String("target_counts")].toDouble();
        push(err, t, o[QLatin1String("error_percent_of_range")].toDouble());
        push(target, t, t);
        push(measured, t, o[QLatin1String("measured_counts")].toDouble());
    }
    main.series.push_back(std::move(target));
    main.series.push_back(std::move(measured));
    second.series.push_back(std::move(err));
    f.tables.push_back(std::move(table));
    addFigures(f, std::move(main), std::move(second));
}

void describeClosedLoop(RunFigures& f, const QJsonObject& r,
                        const std::vector<store::SampleRecord>& samples) {
    const QJsonObject m = r[QLatin1String("measured")].toObject();
    const QJsonObject p = r[QLatin1String("predicted")].toObject();
    const QJsonObject g = r[QLatin1String("gains")].toObject();
    f.headline = RunFigures::tr(
                     "PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by <b>%5 nm "
                     "RMS</b> (max %6 nm); model: %7")
                     .arg(fmt(g[QLatin1String("kp")], 5))
                     .arg(fmt(g[QLatin1String("ki")], 6))
                     .arg(fmt(g[QLatin1String("kd")], 5))
                     .arg(fmt(g[QLatin1String("n")], 2))
                     .arg(fmt(r[QLatin1String("prediction_rms_nm")], 2))
                     .arg(fmt(r[QLatin1String("prediction_max_nm")], 2))
                     .arg(r[QLatin1String("model")]
                              .toObject()[QLatin1String("source")]
                              .toString()
                              .toHtmlEscaped());
    const std::vector<std::pair<const char*, const char*>> keys{
        {"rise_time_s", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "rise time [s]")},
        {"overshoot_percent", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "overshoot [%]")},
        {"undershoot_percent", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "undershoot [%]")},
        {"settling_time_s", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "settling 2% [s]")},
        {"steady_state_error_nm",
         QT_TRANSLATE_NOOP("piezo::session::RunFigures", "steady-state error [nm]")},
        {"iae", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "IAE")},
        {"tracking_rms_percent",
         QT_TRANSLATE_NOOP("piezo::session::RunFigures", "tracking RMS [% of span]")},
        {"tracking_max_percent",
         QT_TRANSLATE_NOOP("piezo::session::RunFigures", "tracking max [% of span]")},
        {"max_volts", QT_TRANSLATE_NOOP("piezo::session::RunFigures", "max output [V]")}};
    FigureTable table;
    table.header = {RunFigures::tr("figure"), RunFigures::tr("measured"),
                    RunFigures::tr("predicted")};
    for (const auto& [key, label] : keys) {
        const QLatin1String k(key);
        if (!m.contains(k) && !p.contains(k))
            continue;
        table.rows.push_back({RunFigures::tr(label), fmt(m[k], 2), fmt(p[k], 2)});
    }
    f.tables.push_back(std::move(table));

    Figure main;
    main.maxXTicks = 4;  // beside the table: a narrow plot
    const QJsonObject response = r[QLatin1String("response")].toObject();
    const QJsonArray t = response[QLatin1String("t_s")].toArray();
    if (!t.isEmpty()) {
        main.title = RunFigures::tr("Measured over predicted, about the rest position");
        main.xTitle = RunFigures::tr("time [s]");
        main.yTitle = RunFigures::tr("position about rest [counts]");
        auto column = [&t, &response](FigureSeries s, const char* key) {
            const QJsonArray v = response[QLatin1String(key)].toArray();
            for (qsizetype i = 0; i < std::min(t.size(), v.size()); ++i)
                if (v[i].isDouble())
                    push(s, t[i].toDouble(), v[i].toDouble());
            return s;
        };
        main.series.push_back(
            column(series(RunFigures::tr("reference"), Tone::Reference, Style::Line, 1.0),
                   "reference_counts"));
        main.series.push_back(
            column(series(RunFigures::tr("measured"), Tone::Measured, Style::Line, 1.6),
                   "measured_counts"));
        FigureSeries pred = series(RunFigures::tr("predicted"), Tone::Predicted, Style::Line, 1.4);
        pred.dashed = true;
        main.series.push_back(column(std::move(pred), "predicted_counts"));
    } else {
        // Runs stored before the response was kept: what the samples hold.
        main.title = RunFigures::tr("Measured and setpoint");
        main.xTitle = RunFigures::tr("time from the start [s]");
        main.yTitle = RunFigures::tr("displacement [nm]");
        FigureSeries sp =
            sampled(samples, series(RunFigures::tr("setpoint"), Tone::Reference, Style::Line, 1.0),
                    [](const store::SampleRecord& s) { return s.setpointNm; });
        if (!sp.x.empty())  // a setpoint only where the device reported one
            main.series.push_back(std::move(sp));
        main.series.push_back(
            sampled(samples, series(RunFigures::tr("measured"), Tone::Measured, Style::Line, 1.6),
                    [](const store::SampleRecord& s) { return s.positionNm; }));
    }
    addFigures(f, std::move(main), outputFigure(samples, Style::Line));
}

void describeIdentify(RunFigures& f, const QJsonObject& r,
                      const std::vector<store::SampleRecord>& samples,
                      const experiment::StepRecord* record) {
    std::string why;
    const auto table = ident::tableFromJson(r[QLatin1String("table")].toObject(), &why);
    Figure main;
    main.xTitle = RunFigures::tr("time from the start [s]");
    main.yTitle = RunFigures::tr("sensor [counts]");
    if (!table) {
        f.headline =
            RunFigures::tr("The stored table cannot be read: %1").arg(QString::fromStdString(why));
        main.title = RunFigures::tr("The record");
        main.series.push_back(sampled(samples, series(RunFigures::tr("recorded"), Tone::Measured),
                                      [](const store::SampleRecord& s) { return s.counts; }));
        f.figures.push_back(std::move(main));
        return;
    }
    const bool validated = table->validation.size() == table->models.size();
    auto label = [&](int i) {
        return QString::fromStdString(table->models[static_cast<std::size_t>(i)].structure.label());
    };
    auto ranking = [&](const std::vector<int>& order) {
        QStringList names;
        for (int i : order)
            names << label(i);
        return names.join(QStringLiteral(" > "));
    };
    f.headline =
        table->recommended >= 0
            ? RunFigures::tr("Recommended <b>%1</b>: fit %2 %, R² %3 % on %4 samples at %5 s. %6")
                  .arg(label(table->recommended))
                  .arg(percent(table->models[static_cast<std::size_t>(table->recommended)]
                                   .figures.fitPercent))
                  .arg(percent(table->models[static_cast<std::size_t>(table->recommended)]
                                   .figures.r2Percent))
                  .arg(table->samples)
                  .arg(table->ts, 0, 'g', 4)
                  .arg(QString::fromStdString(table->reason).toHtmlEscaped())
            : RunFigures::tr("No stable model to recommend, %1 samples at %2 s.")
                  .arg(table->samples)
                  .arg(table->ts, 0, 'g', 4);
    FigureTable t;
    t.header = {RunFigures::tr("#"), RunFigures::tr("structure"), RunFigures::tr("G(s)"),
                RunFigures::tr("fit %"), RunFigures::tr("R² %")};
    if (validated)
        t.header << RunFigures::tr("validation fit %") << RunFigures::tr("validation R² %");
    t.header << QString::fromLatin1(ident::criterionName(table->criterion))
             << RunFigures::tr("remarks");
    for (std::size_t i = 0; i < table->models.size(); ++i) {
        const ident::IdentifiedModel& m = table->models[i];
        QStringList remarks;
        if (static_cast<int>(i) == table->recommended)
            remarks << RunFigures::tr("recommended");
        if (!m.stable)
            remarks << RunFigures::tr("unstable");
        if (!m.minimumPhase)
            remarks << RunFigures::tr("non-minimum-phase");
        QStringList row{QString::number(i + 1), label(static_cast<int>(i)),
                        QString::fromStdString(m.model.toString()), percent(m.figures.fitPercent),
                        percent(m.figures.r2Percent)};
        if (validated)
            row << percent(table->validation[i].fitPercent)
                << percent(table->validation[i].r2Percent);
        row << fixed(ident::criterionValue(m.figures, table->criterion), 1)
            << remarks.join(QStringLiteral(", "));
        t.rows.push_back(row);
    }
    t.highlighted = table->recommended;
    t.note = RunFigures::tr(
                 "Fit %: 100 (1 − |y − ŷ| / |y − mean y|), NRMSE as MATLAB's compare; it ranks "
                 "and recommends. R² %: 100 (1 − |y − ŷ|² / |y − mean y|²), the coefficient of "
                 "determination: the paper's fitting rate, as far as its numbers show. Ranked "
                 "by fit%1: %2. Ranked by %3: %4.")
                 .arg(validated ? RunFigures::tr(" (validation)") : QString())
                 .arg(ranking(table->byFit))
                 .arg(QString::fromLatin1(ident::criterionName(table->criterion)))
                 .arg(ranking(table->byCriterion));
    f.tables.push_back(std::move(t));

    if (record && record->data.y.size() == record->t.size() && record->t.size() > 0) {
        main.title = RunFigures::tr("The step record and the recommended model's output");
        const double t0 = samples.empty() ? record->t(0) : samples.front().t;
        FigureSeries measured =
            series(RunFigures::tr("measured"), Tone::Measured, Style::Line, 1.2);
        for (Eigen::Index k = 0; k < record->t.size(); ++k)
            push(measured, record->t(k) - t0, record->data.y(k));
        main.series.push_back(std::move(measured));
        if (table->recommended >= 0) {
            const auto& m = table->models[static_cast<std::size_t>(table->recommended)];
            Eigen::VectorXd yhat = m.simulate(record->data.u, record->data.ts);
            // Tables stored before the offset was kept: the one that fits the record best.
            const QJsonObject stored = r[QLatin1String("table")]
                                           .toObject()[QLatin1String("models")]
                                           .toArray()
                                           .at(table->recommended)
                                           .toObject();
            if (!stored.contains(QLatin1String("offset")) && yhat.size() == record->data.y.size())
                yhat.array() += (record->data.y - yhat).mean();
            FigureSeries model = series(label(table->recommended), Tone::Model, Style::Line, 1.5);
            model.dashed = true;
            for (Eigen::Index k = 0; k < std::min(yhat.size(), record->t.size()); ++k)
                push(model, record->t(k) - t0, yhat(k));
            main.series.push_back(std::move(model));
        }
    } else {
        main.title = RunFigures::tr("The record");
        main.series.push_back(sampled(samples, series(RunFigures::tr("recorded"), Tone::Measured),
                                      [](const store::SampleRecord& s) { return s.counts; }));
    }
    f.figures.push_back(std::move(main));
}

}  // namespace

RunFigures RunFigures::describe(const QString& kind, const QJsonObject& result,
                                const std::vector<store::SampleRecord>& samples,
                                const experiment::StepRecord* record) {
    RunFigures f;
    using experiment::ResultLayout;
    if (const experiment::ExperimentKind* k = experiment::findKind(kind)) {
        switch (k->layout) {
            case ResultLayout::Init:
                describeInit(f, result, samples);
                break;
            case ResultLayout::Sweep:
                describeSweep(f, result);
                break;
            case ResultLayout::Step:
                describeStep(f, result, samples);
                break;
            case ResultLayout::Verify:
                describeVerify(f, result);
                break;
            case ResultLayout::ClosedLoop:
                describeClosedLoop(f, result, samples);
                break;
            case ResultLayout::Identify:
                describeIdentify(f, result, samples, record);
                break;
        }
    }
    for (const auto& v : result[QLatin1String("warnings")].toArray())
        f.warnings << v.toString();
    return f;
}

RunFigures RunFigures::ofStoredRun(store::SessionStore& store, const store::RunInfo& run) {
    const auto samples = store.samples(run.id);
    std::optional<experiment::StepRecord> record;
    if (experiment::isKind(run.type, experiment::Kind::Identify) &&
        run.status == store::RunStatus::Completed) {
        QString why;  // without a usable record the figure shows the samples alone
        record = experiment::stepRecord(store, run.id, &why);
    }
    return describe(run.type, run.result, samples, record ? &*record : nullptr);
}

}  // namespace piezo::session
