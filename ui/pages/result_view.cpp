#include "pages/result_view.h"

#include "experiment/kinds.h"
#include "experiment/procedures.h"
#include "ident/model_table.h"
#include "ident/table_io.h"
#include "plots/plot_tools.h"

#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace piezo::ui {

namespace {

QString fmt(const QJsonValue& v, int prec = 3, const QString& unit = {}) {
    if (!v.isDouble())
        return QStringLiteral("—");
    return QString::number(v.toDouble(), 'f', prec) +
           (unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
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

void vline(QwtPlot* plot, double x, const QString& label, const QColor& color) {
    auto* m = new QwtPlotMarker(label);
    m->setLineStyle(QwtPlotMarker::VLine);
    m->setLinePen(color, 1.0, Qt::DashLine);
    m->setXValue(x);
    QwtText t(label);
    t.setColor(color);
    m->setLabel(t);
    m->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    m->attach(plot);
}

void hline(QwtPlot* plot, double y, const QColor& color) {
    auto* m = new QwtPlotMarker;
    m->setLineStyle(QwtPlotMarker::HLine);
    m->setLinePen(color, 1.0, Qt::DotLine);
    m->setYValue(y);
    m->attach(plot);
}

QwtPlotCurve* dots(QwtPlot* plot, const QString& title, const QColor& color) {
    auto* c = addCurve(plot, title, color, 1.0, QwtPlotCurve::NoCurve);
    c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(color), QPen(color), QSize(5, 5)));
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    return c;
}

void fillTable(QTableWidget* t, const QStringList& header, const std::vector<QStringList>& rows) {
    t->clear();
    t->setColumnCount(static_cast<int>(header.size()));
    t->setHorizontalHeaderLabels(header);
    t->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r)
        for (int c = 0; c < rows[static_cast<std::size_t>(r)].size(); ++c) {
            auto* item = new QTableWidgetItem(rows[static_cast<std::size_t>(r)][c]);
            item->setTextAlignment(c == 0 ? Qt::AlignLeft | Qt::AlignVCenter
                                          : Qt::AlignRight | Qt::AlignVCenter);
            t->setItem(r, c, item);
        }
    t->resizeColumnsToContents();
    t->setVisible(!rows.empty());
    // Every row visible without scrolling: the figures are the point of the table.
    const int h =
        t->horizontalHeader()->height() + t->verticalHeader()->length() + 2 * t->frameWidth() + 2;
    t->setMinimumHeight(std::min(h, 140));
}

}  // namespace

ResultView::ResultView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("resultSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setTextFormat(Qt::RichText);
    summary_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // A long summary (TABLE I) scrolls instead of pushing the figures away.
    summaryScroll_ = new QScrollArea;
    summaryScroll_->setWidget(summary_);
    summaryScroll_->setWidgetResizable(true);
    summaryScroll_->setFrameShape(QFrame::NoFrame);
    summaryScroll_->setMaximumHeight(240);
    layout->addWidget(summaryScroll_);
    // The main figure on the left; the secondary figure and the table of figures on the
    // right, so the panel fits a 1280 x 800 window beside the run plot.
    auto* split = new QSplitter(Qt::Horizontal);
    auto* side = new QSplitter(Qt::Vertical);
    main_ = new QwtPlot;
    main_->setObjectName(QStringLiteral("resultPlot"));
    setupPlot(main_, {}, {}, {}, {});
    main_->setAccessibleName(tr("The run's result"));
    main_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    second_ = new QwtPlot;
    second_->setObjectName(QStringLiteral("resultPlot2"));
    setupPlot(second_, {}, {}, {}, {});
    second_->setAccessibleName(tr("The run's result, second plot"));
    table_ = new QTableWidget;
    table_->setObjectName(QStringLiteral("resultTable"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    split->addWidget(main_);
    side->addWidget(second_);
    side->addWidget(table_);
    split->addWidget(side);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    side->setMinimumWidth(300);
    for (QwtPlot* p : {main_, second_})
        p->setMinimumSize(220, 120);
    layout->addWidget(split, 1);
    clear();
}

void ResultView::resetPlot(QwtPlot* plot, const QString& x, const QString& y, const QString& xu,
                           const QString& yu) {
    plot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    setAxisTitle(plot, QwtAxis::XBottom, x);
    setAxisTitle(plot, QwtAxis::YLeft, y);
    plot->setAxisMaxMajor(QwtAxis::XBottom, 8);  // Qwt's default; a narrow plot asks for fewer
    plot->enableAxis(QwtAxis::YRight, false);
    plot->setVisible(true);
    Q_UNUSED(xu);
    Q_UNUSED(yu);
}

void ResultView::clear(const QString& message) {
    summaryScroll_->setMinimumHeight(summary_->fontMetrics().height() * 3);
    summary_->setText(message.isEmpty() ? tr("No result yet.") : message);
    resetPlot(main_, {}, {}, {}, {});
    resetPlot(second_, {}, {}, {}, {});
    main_->replot();
    second_->setVisible(false);
    table_->clear();
    table_->setRowCount(0);
    table_->setVisible(false);
}

void ResultView::show(const QString& kind, const QJsonObject& result,
                      const std::vector<store::SampleRecord>& samples,
                      const experiment::Experiment* experiment) {
    clear();
    if (const experiment::ExperimentKind* k = experiment::findKind(kind)) {
        switch (k->layout) {
            case experiment::ResultLayout::Init:
                showInit(result, samples);
                break;
            case experiment::ResultLayout::Sweep:
                showSweep(result, experiment);
                break;
            case experiment::ResultLayout::Step:
                showStep(result, samples);
                break;
            case experiment::ResultLayout::Verify:
                showVerify(result);
                break;
            case experiment::ResultLayout::ClosedLoop:
                showClosedLoop(result, samples, experiment);
                break;
            case experiment::ResultLayout::Identify:
                showIdentify(result, samples);
                break;
        }
    }
    const QJsonArray warnings = result[QLatin1String("warnings")].toArray();
    if (!warnings.isEmpty()) {
        QStringList w;
        for (const auto& v : warnings)
            w << v.toString().toHtmlEscaped();
        summary_->setText(summary_->text() + QStringLiteral("<br><span style='color:#b06000'>") +
                          tr("Warnings: %1").arg(w.join(QStringLiteral("; "))) +
                          QStringLiteral("</span>"));
    }
    for (QwtPlot* p : {main_, second_})
        if (p->isVisible())
            rescaleToData(p);
}

void ResultView::showInit(const QJsonObject& r, const std::vector<store::SampleRecord>& samples) {
    summary_->setText(tr("<b>Zero position %1</b> (%2 counts), std %3, drift %4 (%5 over the "
                         "run)%6 — %7 samples in %8")
                          .arg(fmt(r[QLatin1String("zero_nm")], 2, tr("nm")))
                          .arg(fmt(r[QLatin1String("zero_counts")], 1))
                          .arg(fmt(r[QLatin1String("std_nm")], 2, tr("nm")))
                          .arg(fmt(r[QLatin1String("drift_nm_per_s")], 3, tr("nm/s")))
                          .arg(fmt(r[QLatin1String("drift_nm")], 2, tr("nm")))
                          .arg(r[QLatin1String("drift_warning")].toBool()
                                   ? tr(" <span style='color:#b06000'>drift warning</span>")
                                   : QString())
                          .arg(r[QLatin1String("samples")].toInt())
                          .arg(fmt(r[QLatin1String("duration_s")], 2, tr("s"))));
    resetPlot(main_, tr("time from the start [s]"), tr("displacement [nm]"), tr("s"), tr("nm"));
    QVector<QPointF> pts;
    const double t0 = samples.empty() ? 0 : samples.front().t;
    for (const auto& s : samples)
        if (s.positionNm)
            pts << QPointF(s.t - t0, *s.positionNm);
    setCurvePoints(dots(main_, tr("readings"), colors::measured), pts);
    if (r[QLatin1String("zero_nm")].isDouble())
        hline(main_, r[QLatin1String("zero_nm")].toDouble(), colors::predicted);
    second_->setVisible(false);
}

void ResultView::showSweep(const QJsonObject& r, const experiment::Experiment* e) {
    const QJsonObject fit = r[QLatin1String("fit")].toObject();
    const QJsonArray coeff = fit[QLatin1String("coefficients")].toArray();
    summary_->setText(tr("<b>y = %1</b> (counts against DAC code u, eq. (2)), R² %2, RMSE %3 "
                         "counts; hysteresis <b>%4% of range</b>; %5 levels of %6")
                          .arg(polynomialText(coeff, QStringLiteral("u")))
                          .arg(fmt(fit[QLatin1String("r_squared")], 6))
                          .arg(fmt(fit[QLatin1String("rmse")], 1))
                          .arg(fmt(r[QLatin1String("hysteresis_percent")], 2))
                          .arg(r[QLatin1String("levels")].toInt())
                          .arg(r[QLatin1String("expected_levels")].toInt()));
    // The points: from the experiment while it exists, else from the stored result.
    struct P {
        double volts, counts, code;
        bool up;
    };
    std::vector<P> points;
    if (auto* sweep = dynamic_cast<const experiment::SweepExperiment*>(e)) {
        for (const auto& p : sweep->points())
            points.push_back({p.volts, p.counts, static_cast<double>(p.code), p.ascending});
    } else {
        for (const auto& v : r[QLatin1String("points")].toArray()) {
            const QJsonArray a = v.toArray();
            points.push_back({a[1].toDouble(), a[2].toDouble(), a[0].toDouble(), a[4].toInt() > 0});
        }
    }
    resetPlot(main_, tr("output [V]"), tr("sensor [counts]"), tr("V"), tr("counts"));
    QVector<QPointF> up, down, line, resUp, resDown;
    for (const auto& p : points) {
        (p.up ? up : down) << QPointF(p.volts, p.counts);
        (p.up ? resUp : resDown) << QPointF(p.volts, p.counts - polyval(coeff, p.code));
    }
    const int sparse = static_cast<int>(points.size()) > 400 ? 0 : 1;
    auto* a = sparse ? dots(main_, tr("ascending"), colors::measured)
                     : addCurve(main_, tr("ascending"), colors::measured);
    auto* d = sparse ? dots(main_, tr("descending"), colors::descending)
                     : addCurve(main_, tr("descending"), colors::descending);
    setCurvePoints(a, up);
    setCurvePoints(d, down);
    if (!coeff.isEmpty()) {
        for (int i = 0; i <= 50; ++i) {
            const double code = 65535.0 * i / 50.0;
            line << QPointF(code * 150.0 / 65536.0, polyval(coeff, code));
        }
        setCurvePoints(addCurve(main_, tr("fit (eq. 2)"), colors::reference, 1.0), line);
    }
    resetPlot(second_, tr("output [V]"), tr("residual [counts]"), tr("V"), tr("counts"));
    setCurvePoints(dots(second_, tr("ascending"), colors::measured), resUp);
    setCurvePoints(dots(second_, tr("descending"), colors::descending), resDown);
    hline(second_, 0.0, colors::reference);
}

void ResultView::showStep(const QJsonObject& r, const std::vector<store::SampleRecord>& samples) {
    const double y0 = r[QLatin1String("y0_counts")].toDouble();
    const double y1 = r[QLatin1String("y1_counts")].toDouble();
    const double band = r[QLatin1String("band")].toDouble(0.02);
    const double stepAt = r[QLatin1String("step_time_s")].toDouble();
    const bool settled = r[QLatin1String("settled")].toBool();
    summary_->setText(
        tr("Step %1 → %2 DAC codes: %3 → %4 counts, static gain <b>%5 counts/code</b>; "
           "settling (%6% band) <b>%7</b>%8; %9 samples at %10")
            .arg(fmt(r[QLatin1String("u0_code")], 0))
            .arg(fmt(r[QLatin1String("u1_code")], 0))
            .arg(fmt(r[QLatin1String("y0_counts")], 1))
            .arg(fmt(r[QLatin1String("y1_counts")], 1))
            .arg(fmt(r[QLatin1String("static_gain")], 4))
            .arg(band * 100, 0, 'g', 3)
            .arg(fmt(r[QLatin1String("settling_time_s")], 1, tr("s")))
            .arg(settled ? QString() : tr(" (not settled before the end of the record)"))
            .arg(r[QLatin1String("samples")].toInt())
            .arg(fmt(r[QLatin1String("ts")], 3, tr("s"))));
    resetPlot(main_, tr("time from the start [s]"), tr("sensor [counts]"), tr("s"), tr("counts"));
    QVector<QPointF> y, u;
    const double t0 = samples.empty() ? 0 : samples.front().t;
    for (const auto& s : samples) {
        if (s.counts)
            y << QPointF(s.t - t0, *s.counts);
        if (s.volts)
            u << QPointF(s.t - t0, *s.volts);
    }
    setCurvePoints(addCurve(main_, tr("response"), colors::measured), y);
    if (r.contains(QLatin1String("y1_counts"))) {
        const double b = band * std::abs(y1 - y0);
        hline(main_, y1 + b, colors::band);
        hline(main_, y1 - b, colors::band);
        vline(main_, stepAt, tr("step"), colors::reference);
        if (r[QLatin1String("settling_time_s")].isDouble())
            vline(main_, stepAt + r[QLatin1String("settling_time_s")].toDouble(), tr("settled"),
                  colors::predicted);
    }
    resetPlot(second_, tr("time from the start [s]"), tr("output [V]"), tr("s"), tr("V"));
    setCurvePoints(addCurve(second_, tr("output"), colors::voltage, 1.2, QwtPlotCurve::Steps), u);
}

void ResultView::showVerify(const QJsonObject& r) {
    summary_->setText(tr("Worst error <b>%1% of range</b> (eqs. (8)-(9)) over %2 targets")
                          .arg(fmt(r[QLatin1String("max_error_percent_of_range")], 3))
                          .arg(r[QLatin1String("points")].toArray().size()));
    std::vector<QStringList> rows;
    QVector<QPointF> err, target, measured;
    for (const auto& v : r[QLatin1String("points")].toArray()) {
        const QJsonObject o = v.toObject();
        rows.push_back(
            {fmt(o[QLatin1String("target_counts")], 1), fmt(o[QLatin1String("input_code")], 0),
             fmt(o[QLatin1String("measured_counts")], 1), fmt(o[QLatin1String("error_counts")], 1),
             fmt(o[QLatin1String("error_percent_of_range")], 3)});
        err << QPointF(o[QLatin1String("target_counts")].toDouble(),
                       o[QLatin1String("error_percent_of_range")].toDouble());
        target << QPointF(o[QLatin1String("target_counts")].toDouble(),
                          o[QLatin1String("target_counts")].toDouble());
        measured << QPointF(o[QLatin1String("target_counts")].toDouble(),
                            o[QLatin1String("measured_counts")].toDouble());
    }
    fillTable(table_,
              {tr("target [counts]"), tr("input [code]"), tr("measured [counts]"),
               tr("error [counts]"), tr("error [% of range]")},
              rows);
    resetPlot(main_, tr("target [counts]"), tr("output [counts]"), tr("counts"), tr("counts"));
    main_->setAxisMaxMajor(QwtAxis::XBottom, 3);  // five-digit counts on a narrow plot
    setCurvePoints(addCurve(main_, tr("target"), colors::reference, 1.0), target);
    setCurvePoints(dots(main_, tr("measured"), colors::measured), measured);
    resetPlot(second_, tr("target [counts]"), tr("error [% of range]"), tr("counts"), tr("%"));
    second_->setAxisMaxMajor(QwtAxis::XBottom, 4);
    auto* e = addCurve(second_, tr("error"), colors::descending, 3.0, QwtPlotCurve::Sticks);
    e->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colors::descending),
                               QPen(colors::descending), QSize(7, 7)));
    setCurvePoints(e, err);
    hline(second_, 0.0, colors::reference);
}

void ResultView::showClosedLoop(const QJsonObject& r,
                                const std::vector<store::SampleRecord>& samples,
                                const experiment::Experiment* e) {
    const QJsonObject m = r[QLatin1String("measured")].toObject();
    const QJsonObject p = r[QLatin1String("predicted")].toObject();
    const QJsonObject g = r[QLatin1String("gains")].toObject();
    summary_->setText(tr("PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by <b>%5 nm "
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
                                   .toHtmlEscaped()));
    const std::vector<std::pair<const char*, const char*>> keys{
        {"rise_time_s", QT_TR_NOOP("rise time [s]")},
        {"overshoot_percent", QT_TR_NOOP("overshoot [%]")},
        {"undershoot_percent", QT_TR_NOOP("undershoot [%]")},
        {"settling_time_s", QT_TR_NOOP("settling 2% [s]")},
        {"steady_state_error_nm", QT_TR_NOOP("steady-state error [nm]")},
        {"iae", QT_TR_NOOP("IAE")},
        {"tracking_rms_percent", QT_TR_NOOP("tracking RMS [% of span]")},
        {"tracking_max_percent", QT_TR_NOOP("tracking max [% of span]")},
        {"max_volts", QT_TR_NOOP("max output [V]")}};
    std::vector<QStringList> rows;
    for (const auto& [key, label] : keys) {
        const QLatin1String k(key);
        if (!m.contains(k) && !p.contains(k))
            continue;
        rows.push_back({tr(label), fmt(m[k], 2), fmt(p[k], 2)});
    }
    fillTable(table_, {tr("figure"), tr("measured"), tr("predicted")}, rows);
    if (auto* cl = dynamic_cast<const experiment::ClosedLoopExperiment*>(e);
        cl && cl->measured().t.size() > 0) {
        resetPlot(main_, tr("time [s]"), tr("position about rest [counts]"), tr("s"), tr("counts"));
        main_->setAxisMaxMajor(QwtAxis::XBottom, 4);  // beside the table: a narrow plot
        auto series = [](const control::LoopResponse& resp, const Eigen::VectorXd& v) {
            QVector<QPointF> pts;
            for (Eigen::Index i = 0; i < std::min(resp.t.size(), v.size()); ++i)
                pts << QPointF(resp.t(i), v(i));
            return pts;
        };
        setCurvePoints(addCurve(main_, tr("reference"), colors::reference, 1.0),
                       series(cl->measured(), cl->measured().r));
        setCurvePoints(addCurve(main_, tr("measured"), colors::measured, 1.6),
                       series(cl->measured(), cl->measured().y));
        auto* pred = addCurve(main_, tr("predicted"), colors::predicted, 1.4);
        pred->setPen(colors::predicted, 1.4, Qt::DashLine);
        setCurvePoints(pred, series(cl->predicted(), cl->predicted().y));
    } else {
        resetPlot(main_, tr("time from the start [s]"), tr("displacement [nm]"), tr("s"), tr("nm"));
        main_->setAxisMaxMajor(QwtAxis::XBottom, 4);
        QVector<QPointF> y, sp;
        const double t0 = samples.empty() ? 0 : samples.front().t;
        for (const auto& s : samples) {
            if (s.positionNm)
                y << QPointF(s.t - t0, *s.positionNm);
            if (s.setpointNm)
                sp << QPointF(s.t - t0, *s.setpointNm);
        }
        if (!sp.isEmpty())  // stored runs carry a setpoint only where the device reported one
            setCurvePoints(addCurve(main_, tr("setpoint"), colors::reference, 1.0), sp);
        setCurvePoints(addCurve(main_, tr("measured"), colors::measured, 1.6), y);
    }
    resetPlot(second_, tr("time from the start [s]"), tr("output [V]"), tr("s"), tr("V"));
    QVector<QPointF> u;
    const double tu = samples.empty() ? 0 : samples.front().t;
    for (const auto& s : samples)
        if (s.volts)
            u << QPointF(s.t - tu, *s.volts);
    setCurvePoints(addCurve(second_, tr("output"), colors::voltage, 1.2), u);
}

void ResultView::showIdentify(const QJsonObject& r,
                              const std::vector<store::SampleRecord>& samples) {
    std::string why;
    const auto table = ident::tableFromJson(r[QLatin1String("table")].toObject(), &why);
    if (table) {
        QString text = QString::fromStdString(ident::tableToText(*table)).toHtmlEscaped();
        summary_->setText(QStringLiteral("<pre style='font-size:small'>%1</pre>").arg(text));
        summaryScroll_->setMinimumHeight(150);  // the table is the result here
    } else {
        summary_->setText(
            tr("The stored table cannot be read: %1").arg(QString::fromStdString(why)));
    }
    resetPlot(main_, tr("time from the start [s]"), tr("sensor [counts]"), tr("s"), tr("counts"));
    QVector<QPointF> y;
    const double t0 = samples.empty() ? 0 : samples.front().t;
    for (const auto& s : samples)
        if (s.counts)
            y << QPointF(s.t - t0, *s.counts);
    setCurvePoints(addCurve(main_, tr("recorded"), colors::measured), y);
    second_->setVisible(false);
}

}  // namespace piezo::ui
