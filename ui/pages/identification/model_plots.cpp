#include "pages/identification/model_plots.h"

#include "ident/lti.h"
#include "plots/plot_tools.h"

#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>

#include <algorithm>

namespace piezo::ui {

namespace {

QVector<QPointF> points(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    QVector<QPointF> p;
    const Eigen::Index n = std::min(x.size(), y.size());
    p.reserve(static_cast<int>(n));
    for (Eigen::Index k = 0; k < n; ++k)
        p.append({x(k), y(k)});
    return p;
}

Eigen::VectorXd timeAxis(Eigen::Index n, double ts, double start) {
    return Eigen::VectorXd::LinSpaced(n, start, start + ts * double(n - 1));
}

void clearCurves(QwtPlot* plot) {
    plot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
}

QwtPlot* makePlot(const QString& x, const QString& y, const QString& xu, const QString& yu) {
    auto* p = new QwtPlot;
    setupPlot(p, x, y, xu, yu);
    p->setMinimumHeight(80);
    return p;
}

}  // namespace

ModelPlots::ModelPlots(QWidget* parent) : QTabWidget(parent) {
    setObjectName(QStringLiteral("identTabs"));
    dataPlot_ =
        makePlot(tr("time from the record's start [s]"), tr("y [counts]"), tr("s"), tr("counts"));
    dataPlot_->setAccessibleName(tr("Record: input and output"));
    dataPlot_->setAxisVisible(QwtAxis::YRight, true);
    setAxisTitle(dataPlot_, QwtAxis::YRight, tr("u [codes]"));
    dataY_ = addCurve(dataPlot_, tr("y"), colors::measured);
    dataU_ = addCurve(dataPlot_, tr("u"), colors::voltage);
    dataU_->setYAxis(QwtAxis::YRight);
    zone_ = new QwtPlotZoneItem;
    zone_->setOrientation(Qt::Vertical);
    zone_->setBrush(QColor(0x1f, 0x5f, 0xbf, 40));
    zone_->attach(dataPlot_);
    // Left drag on the record selects the range the fit uses (instead of zooming).
    delete plotZoomer(dataPlot_);
    auto* picker = new QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::RectRubberBand,
                                     QwtPicker::AlwaysOff, dataPlot_->canvas());
    picker->setStateMachine(new QwtPickerDragRectMachine);
    connect(picker, qOverload<const QRectF&>(&QwtPlotPicker::selected), this,
            [this](const QRectF& r) { Q_EMIT rangePicked(r.left(), r.right()); });
    addTab(dataPlot_, tr("Data (drag to select)"));
    outputPlot_ =
        makePlot(tr("time from the record's start [s]"), tr("y [counts]"), tr("s"), tr("counts"));
    outputPlot_->setAccessibleName(tr("Measured and model output"));
    addTab(outputPlot_, tr("Model output"));
    residualPlot_ = makePlot(tr("time from the record's start [s]"), tr("y - ŷ [counts]"), tr("s"),
                             tr("counts"));
    residualPlot_->setAccessibleName(tr("Residuals"));
    addTab(residualPlot_, tr("Residuals"));
    pzPlot_ = makePlot(tr("real [1/s]"), tr("imaginary [1/s]"), tr("1/s"), tr("1/s"));
    pzPlot_->setAccessibleName(tr("Poles and zeros"));
    addTab(pzPlot_, tr("Pole-zero"));
    stepPlot_ = makePlot(tr("time [s]"), tr("counts per code"), tr("s"), tr("counts/code"));
    stepPlot_->setAccessibleName(tr("Step responses of the models"));
    addTab(stepPlot_, tr("Step"));
    auto* bode = new QWidget;
    auto* bl = new QVBoxLayout(bode);
    bl->setContentsMargins(0, 0, 0, 0);
    magPlot_ = makePlot(QString(), tr("|G| [dB]"), tr("rad/s"), tr("dB"));
    phasePlot_ = makePlot(tr("frequency [rad/s]"), tr("phase [°]"), tr("rad/s"), tr("°"));
    for (QwtPlot* p : {magPlot_, phasePlot_}) {
        p->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
        p->setMinimumHeight(60);
        bl->addWidget(p);
    }
    magPlot_->setAccessibleName(tr("Bode magnitude"));
    phasePlot_->setAccessibleName(tr("Bode phase"));
    addTab(bode, tr("Bode"));
    for (QwtPlot* p : {dataPlot_, outputPlot_})
        p->insertLegend(new QwtLegend, QwtPlot::TopLegend);
}

std::vector<QwtPlot*> ModelPlots::modelPlots() const {
    return {outputPlot_, residualPlot_, pzPlot_, stepPlot_, magPlot_, phasePlot_};
}

void ModelPlots::showRecord(const Eigen::VectorXd& t, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& y) {
    dataY_->setSamples(points(t, y));
    dataU_->setSamples(points(t, u));
    rescaleToData(dataPlot_);
}

void ModelPlots::showRange(double from, double to, bool shown) {
    zone_->setInterval(from, to);
    zone_->setVisible(shown);
    dataPlot_->replot();
}

void ModelPlots::clearModels() {
    overlays_.clear();
    for (QwtPlot* p : modelPlots()) {
        clearCurves(p);
        p->replot();
    }
}

void ModelPlots::showOutput() {
    setCurrentWidget(outputPlot_);
}

QwtPlotCurve* ModelPlots::overlayCurve(int modelIndex) const {
    const auto it = overlays_.find(modelIndex);
    return it == overlays_.end() ? nullptr : it->second;
}

void ModelPlots::showModels(const ident::ModelTable& table, const std::vector<int>& rows,
                            const ident::IdentData& data, double start) {
    for (QwtPlot* p : modelPlots())
        clearCurves(p);
    overlays_.clear();
    if (!table.models.empty()) {
        const Eigen::VectorXd t = timeAxis(data.y.size(), data.ts, start);
        addCurve(outputPlot_, tr("measured"), QColor(0x22, 0x22, 0x22), 1.2)
            ->setSamples(points(t, data.y));
        std::vector<const ident::TransferFunction*> shown;
        for (int row : rows)
            shown.push_back(&table.models[static_cast<std::size_t>(row)].model);
        const auto omegas = ident::modelFrequencies(shown, 300);
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const auto& m = table.models[static_cast<std::size_t>(rows[k])];
            const QColor c = colors::series(static_cast<int>(k) + 1);
            const QString name = QString::fromStdString(m.structure.label());
            const Eigen::VectorXd yhat = m.simulate(data.u, data.ts);
            auto* out = addCurve(outputPlot_, name, c, 1.5);
            out->setSamples(points(t, yhat));
            overlays_[rows[k]] = out;
            addCurve(residualPlot_, name, c, 1.0)->setSamples(points(t, data.y - yhat));
            // Poles x, zeros o.
            QVector<QPointF> poles, zeros;
            for (const auto& p : m.model.poleValues())
                poles.append({p.real(), p.imag()});
            for (const auto& z : m.model.zeroValues())
                zeros.append({z.real(), z.imag()});
            auto* pc = addCurve(pzPlot_, tr("%1 poles").arg(name), c, 1.0, QwtPlotCurve::NoCurve);
            pc->setSymbol(new QwtSymbol(QwtSymbol::XCross, QBrush(), QPen(c, 2), QSize(11, 11)));
            pc->setSamples(poles);
            auto* zc = addCurve(pzPlot_, tr("%1 zeros").arg(name), c, 1.0, QwtPlotCurve::NoCurve);
            zc->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(), QPen(c, 2), QSize(9, 9)));
            zc->setSamples(zeros);
            const double horizon = ident::stepHorizon(m.model);
            const int steps = 1000;
            const Eigen::VectorXd sr = ident::stepResponse(m.model, horizon / steps, steps + 1);
            addCurve(stepPlot_, name, c, 1.5)
                ->setSamples(points(timeAxis(sr.size(), horizon / steps, 0.0), sr));
            QVector<QPointF> mag, phase;
            for (const auto& b : ident::bode(m.model, omegas)) {
                mag.append({b.omega, b.magnitudeDb});
                phase.append({b.omega, b.phaseDeg});
            }
            addCurve(magPlot_, name, c, 1.5)->setSamples(mag);
            addCurve(phasePlot_, name, c, 1.5)->setSamples(phase);
        }
        for (auto style : {QwtPlotMarker::HLine, QwtPlotMarker::VLine}) {
            auto* axis = new QwtPlotMarker;  // the real and imaginary axes
            axis->setLineStyle(style);
            axis->setLinePen(QColor(0x99, 0x99, 0x99), 0, Qt::DashLine);
            axis->attach(pzPlot_);
        }
    }
    for (QwtPlot* p : modelPlots())
        rescaleToData(p);
}

}  // namespace piezo::ui
