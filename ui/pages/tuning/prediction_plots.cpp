#include "pages/tuning/prediction_plots.h"

#include "control/performance_limits.h"
#include "pages/tuning/metrics_table.h"
#include "plots/plot_tools.h"
#include "plots/trace_item.h"

#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace piezo::ui {

namespace {

QVector<QPointF> points(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double shift = 0.0) {
    const Eigen::Index n = std::min(x.size(), y.size());
    // From the step on: what comes before it (a shifted measurement's pre-step second)
    // would stretch the time axis to the left.
    Eigen::Index first = 0;
    while (first < n && x(first) + shift < 0)
        ++first;
    // A plot of ~1000 px needs no more than a few thousand points: the curve is drawn from
    // the min/max columns of data::MinMaxTrace, so kicks and peaks stay visible.
    const Eigen::VectorXd t = x.segment(first, n - first).array() + shift;
    std::vector<data::MinMaxTrace::Column> columns;
    data::MinMaxTrace::recordColumns(t.data(), y.data() + first,
                                     static_cast<std::size_t>(n - first), 0, 2000, columns);
    QPolygonF p;
    const auto same = [](double v) { return v; };
    for (const auto& c : columns)
        appendColumnPoints(p, c, same, same);
    return p;
}

/// The layout of a tab: its plots one over the other, edge to edge.
QVBoxLayout* plotColumn(QWidget* tab) {
    auto* layout = new QVBoxLayout(tab);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    return layout;
}

}  // namespace

PredictionPlots::PredictionPlots(QWidget* parent) : QTabWidget(parent) {
    setObjectName(QStringLiteral("tuningTabs"));
    auto* stepTab = new QWidget;
    auto* sl = plotColumn(stepTab);
    yPlot_ = namedPlot(tr("Predicted closed-loop step response"), QString(), tr("y [counts]"),
                       tr("s"), tr("counts"));
    yPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    uPlot_ = namedPlot(tr("Predicted controller output"), tr("time from the step [s]"),
                       tr("u [codes]"), tr("s"), tr("codes"));
    yPlot_->setMinimumHeight(100);
    uPlot_->setMinimumHeight(100);
    sl->addWidget(yPlot_, 3);
    sl->addWidget(uPlot_, 2);
    yReference_ = addCurve(yPlot_, tr("setpoint"), colors::reference, 1.0);
    yReference_->setPen(colors::reference, 1.0, Qt::DashLine);
    yBaseline_ = addCurve(yPlot_, tr("baseline"), colors::band, 1.5);
    yCurrent_ = addCurve(yPlot_, tr("predicted"), colors::predicted, 2.0);
    yMeasured_ = addCurve(yPlot_, tr("measured"), colors::measured, 1.5);
    uBaseline_ = addCurve(uPlot_, tr("baseline"), colors::band, 1.5);
    uCurrent_ = addCurve(uPlot_, tr("predicted"), colors::predicted, 2.0);
    uMeasured_ = addCurve(uPlot_, tr("measured"), colors::measured, 1.5);
    yCurrent_->setZ(30);
    yMeasured_->setZ(31);
    // What the model's RHP zero allows at the prediction's undershoot (performance_limits.h).
    boundMarker_ = new QwtPlotMarker;
    boundMarker_->setLineStyle(QwtPlotMarker::VLine);
    boundMarker_->setLinePen(colors::descending, 1.5, Qt::DashLine);
    boundMarker_->setZ(40);
    boundMarker_->setVisible(false);
    boundMarker_->attach(yPlot_);
    // Where the predicted input sits at a limit of the DAC's range (0..65535 codes).
    saturationZone_ = new QwtPlotZoneItem;
    saturationZone_->setOrientation(Qt::Vertical);
    QColor zone = colors::descending;
    zone.setAlpha(40);
    saturationZone_->setBrush(zone);
    saturationZone_->setZ(5);
    saturationZone_->setVisible(false);
    saturationZone_->attach(uPlot_);
    saturationMarker_ = new QwtPlotMarker;
    saturationMarker_->setLineStyle(QwtPlotMarker::VLine);
    saturationMarker_->setLinePen(colors::descending, 1.0, Qt::DotLine);
    saturationMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    saturationMarker_->setZ(40);
    saturationMarker_->setVisible(false);
    saturationMarker_->attach(uPlot_);
    addTab(stepTab, tr("Closed-loop step"));

    auto* bodeTab = new QWidget;
    auto* bl = plotColumn(bodeTab);
    magPlot_ = namedPlot(tr("Loop gain"), QString(), tr("|L| [dB]"), tr("rad/s"), tr("dB"));
    phasePlot_ =
        namedPlot(tr("Loop phase"), tr("frequency [rad/s]"), tr("arg L [°]"), tr("rad/s"), tr("°"));
    for (QwtPlot* p : {magPlot_, phasePlot_}) {
        p->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
        p->setMinimumHeight(70);
        bl->addWidget(p);
    }
    mag_ = addCurve(magPlot_, tr("|L|"), colors::measured, 1.5);
    phase_ = addCurve(phasePlot_, tr("arg L"), colors::measured, 1.5);
    auto zeroLine = [](QwtPlot* p, double y) {
        auto* m = new QwtPlotMarker;
        m->setLineStyle(QwtPlotMarker::HLine);
        m->setYValue(y);
        m->setLinePen(QColor(0x88, 0x88, 0x88), 0, Qt::DashLine);
        m->attach(p);
    };
    zeroLine(magPlot_, 0);
    zeroLine(phasePlot_, -180);
    gmMarker_ = new QwtPlotMarker;
    gmMarker_->setLineStyle(QwtPlotMarker::VLine);
    gmMarker_->setLinePen(colors::descending, 1.0, Qt::DotLine);
    gmMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    gmMarker_->attach(magPlot_);
    pmMarker_ = new QwtPlotMarker;
    pmMarker_->setLineStyle(QwtPlotMarker::VLine);
    pmMarker_->setLinePen(colors::predicted, 1.0, Qt::DotLine);
    pmMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    pmMarker_->attach(phasePlot_);
    addTab(bodeTab, tr("Loop Bode (GM, PM)"));

    sPlot_ = namedPlot(tr("Sensitivity"), tr("frequency [rad/s]"), tr("|S| [dB]"), tr("rad/s"),
                       tr("dB"));
    sPlot_->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
    sPlot_->setMinimumHeight(100);
    sens_ = addCurve(sPlot_, tr("|S|"), colors::voltage, 1.5);
    msMarker_ = new QwtPlotMarker;
    msMarker_->setSymbol(
        new QwtSymbol(QwtSymbol::Diamond, QBrush(colors::voltage), QPen(Qt::black), QSize(9, 9)));
    msMarker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    msMarker_->attach(sPlot_);
    addTab(sPlot_, tr("Sensitivity |S| (Ms)"));
}

void PredictionPlots::showPrediction(const control::LoopPrediction* current,
                                     const control::LoopPrediction* baseline, bool appliedBaseline,
                                     const ident::TransferFunction& model, double ts) {
    if (!current || !baseline) {
        for (QwtPlotCurve* c :
             {yCurrent_, yBaseline_, yReference_, uCurrent_, uBaseline_, mag_, phase_, sens_})
            c->setSamples(QVector<QPointF>{});
    } else {
        const auto& p = current->step;
        const auto& b = baseline->step;
        yCurrent_->setSamples(points(p.t, p.y));
        yReference_->setSamples(points(p.t, p.r));
        yBaseline_->setSamples(points(b.t, b.y));
        uCurrent_->setSamples(points(p.t, p.u));
        uBaseline_->setSamples(points(b.t, b.u));
        yBaseline_->setTitle(appliedBaseline ? tr("baseline (applied)") : tr("baseline (paper)"));
        QVector<QPointF> mag, phase, sens;
        for (const auto& q : current->bode) {
            mag.append({q.omega, q.magnitudeDb});
            phase.append({q.omega, q.phaseDeg});
            sens.append({q.omega, q.sensitivityDb});
        }
        mag_->setSamples(mag);
        phase_->setSamples(phase);
        sens_->setSamples(sens);
        const auto& m = current->margins;
        gmMarker_->setVisible(std::isfinite(m.phaseCrossoverRadS));
        gmMarker_->setXValue(m.phaseCrossoverRadS);
        gmMarker_->setLabel(QwtText(tr("GM %1 dB").arg(m.gainMarginDb, 0, 'f', 1)));
        pmMarker_->setVisible(std::isfinite(m.crossoverRadS));
        pmMarker_->setXValue(m.crossoverRadS);
        pmMarker_->setLabel(QwtText(tr("PM %1°").arg(m.phaseMarginDeg, 0, 'f', 1)));
        msMarker_->setVisible(std::isfinite(m.msRadS));
        msMarker_->setValue(m.msRadS, 20 * std::log10(m.ms));
        msMarker_->setLabel(QwtText(tr("Ms %1").arg(m.ms, 0, 'f', 2)));
    }
    drawBound(current, model);
    drawSaturation(current, ts);
    for (QwtPlot* p : {yPlot_, uPlot_, magPlot_, phasePlot_, sPlot_})
        rescaleToData(p);
}

// The bound of performance_limits.h for the model's smallest RHP zero at the prediction's
// undershoot: a dashed line with its sentence, on the side of the line with more room.
void PredictionPlots::drawBound(const control::LoopPrediction* current,
                                const ident::TransferFunction& model) {
    const control::SettlingLimit limit =
        current ? control::settlingLimit(model, current->metrics.undershootPercent)
                : control::SettlingLimit{};
    const bool show =
        limit.zeroRadS > 0 && std::isfinite(limit.settlingTime) && limit.settlingTime > 0;
    boundMarker_->setVisible(show);
    if (show) {
        boundMarker_->setXValue(limit.settlingTime);
        QwtText label(tr("no controller settles before this at this undershoot") +
                      QLatin1Char('\n') +
                      tr("%1 s at %2 % undershoot (RHP zero %3 rad/s)")
                          .arg(limit.settlingTime, 0, 'f', 1)
                          .arg(limit.undershootPercent, 0, 'f', 1)
                          .arg(limit.zeroRadS, 0, 'g', 3));
        label.setColor(colors::descending);
        QColor back = yPlot_->canvasBackground().color();
        back.setAlpha(215);
        label.setBackgroundBrush(back);
        label.setRenderFlags(Qt::AlignLeft);
        boundMarker_->setLabel(label);
        // The time axis spans the prediction (0 .. its duration, rounded out to ticks): the
        // label goes right of the line where it fits, else left of it.
        const double width = yPlot_->canvas()->width();
        const double at = width * limit.settlingTime / std::max(current->duration, 1e-9);
        const double needed = label.textSize(yPlot_->canvas()->font()).width() + 8;
        const bool left = at + needed > width && at - needed >= 0;
        boundMarker_->setLabelAlignment((left ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignBottom);
    }
}

// The prediction's saturation (StepMetrics: first and last saturated sample, time at each
// limit) as a band on the u plot and a labelled line at its start.
void PredictionPlots::drawSaturation(const control::LoopPrediction* current, double ts) {
    const bool show =
        current && current->metrics.saturates() && std::isfinite(current->metrics.saturationStart);
    saturationZone_->setVisible(show);
    saturationMarker_->setVisible(show);
    if (!show)
        return;
    const control::StepMetrics& m = current->metrics;
    const double end = std::max(m.saturationEnd, m.saturationStart + ts);
    saturationZone_->setInterval(m.saturationStart, end);
    saturationMarker_->setXValue(m.saturationStart);
    QwtText label(MetricsTable::saturationSummary(m));
    label.setColor(colors::descending);
    QColor back = uPlot_->canvasBackground().color();
    back.setAlpha(215);
    label.setBackgroundBrush(back);
    saturationMarker_->setLabel(label);
}

void PredictionPlots::showMeasured(const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                                   const Eigen::VectorXd& u, double shift) {
    yMeasured_->setSamples(points(t, y, shift));
    uMeasured_->setSamples(points(t, u, shift));
    for (QwtPlot* p : {yPlot_, uPlot_})
        rescaleToData(p);
}

void PredictionPlots::clearMeasured() {
    yMeasured_->setSamples(QVector<QPointF>{});
    uMeasured_->setSamples(QVector<QPointF>{});
}

}  // namespace piezo::ui
