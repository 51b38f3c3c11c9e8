#include "plots/plot_tools.h"

#include <QCursor>
#include <QEvent>
#include <QFileInfo>
#include <QPen>
#include <QTimer>
#include <QtMath>

#include <qwt_legend.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <algorithm>

namespace piezo::ui {

namespace {

// The property of an axis widget that keeps the title setAxisTitle was given, of which
// the axis shows what fits.
constexpr char kFullTitle[] = "piezoFullTitle";

// The unit of an axis: the one its plot was set up with, else the bracketed end of its
// title ("displacement [nm]" gives "nm").
QString axisUnit(const QwtPlot* plot, QwtAxisId axis, const QString& given) {
    if (!given.isEmpty())
        return given;
    const QString title = plot->axisWidget(axis)->property(kFullTitle).toString();
    const qsizetype open = title.lastIndexOf(QLatin1Char('['));
    return open >= 0 && title.endsWith(QLatin1Char(']'))
               ? title.mid(open + 1, title.size() - open - 2)
               : QString();
}

// The picker's read-out: "12.34 s, 1234.5 nm".
class ReadoutPicker : public QwtPlotPicker {
public:
    ReadoutPicker(QWidget* canvas, QString xUnit, QString yUnit)
        : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::CrossRubberBand,
                        QwtPicker::AlwaysOn, canvas),
          xUnit_(std::move(xUnit)),
          yUnit_(std::move(yUnit)) {
        setStateMachine(new QwtPickerTrackerMachine);
        setTrackerPen(QPen(QColor(0x33, 0x33, 0x33)));
        // The read-out is the value under the cursor now: a live plot scrolls under a
        // cursor held still, and a plot rescales to new data.
        for (QwtAxisId axis : {QwtAxisId(QwtAxis::XBottom), QwtAxisId(QwtAxis::YLeft)})
            connect(plot()->axisWidget(axis), &QwtScaleWidget::scaleDivChanged, this, [this] {
                forgetCursorOutside();
                updateDisplay();
            });
    }

    bool eventFilter(QObject* object, QEvent* event) override {
        const bool eaten = QwtPlotPicker::eventFilter(object, event);
        if (object == parentWidget() && event->type() == QEvent::Resize)
            forgetCursorOutside();
        return eaten;
    }

protected:
    QwtText trackerTextF(const QPointF& p) const override {
        QwtText t(QStringLiteral("%1 %2, %3 %4")
                      .arg(p.x(), 0, 'g', 6)
                      .arg(axisUnit(plot(), QwtAxis::XBottom, xUnit_))
                      .arg(p.y(), 0, 'g', 6)
                      .arg(axisUnit(plot(), QwtAxis::YLeft, yUnit_))
                      .simplified()
                      .replace(QStringLiteral(" ,"), QStringLiteral(",")));
        t.setBackgroundBrush(QColor(255, 255, 255, 220));
        return t;
    }

private:
    // A canvas that shrinks or moves away from under a still cursor gets no leave event:
    // without this its read-out would go on naming a point outside the plot.
    void forgetCursorOutside() {
        const QWidget* canvas = parentWidget();
        if (canvas && !canvas->rect().contains(canvas->mapFromGlobal(QCursor::pos()))) {
            QEvent leave(QEvent::Leave);
            widgetLeaveEvent(&leave);
        }
    }
    QString xUnit_, yUnit_;
};

// The title, or as much of it as `room` pixels hold: the name shortened with "…" before
// its unit ("position ab… [counts]"), else the unit alone ("[codes]"), so that a short
// plot still says what its axis counts.
QString fittedTitle(const QString& full, const QFontMetrics& fm, int room) {
    if (fm.horizontalAdvance(full) <= room)
        return full;
    const qsizetype open = full.lastIndexOf(QStringLiteral(" ["));
    if (open <= 0)
        return fm.elidedText(full, Qt::ElideRight, room);
    const QString unit = full.mid(open);
    const QString name =
        fm.elidedText(full.left(open), Qt::ElideRight, room - fm.horizontalAdvance(unit));
    return name.size() >= 3 ? name + unit : fm.elidedText(unit.trimmed(), Qt::ElideRight, room);
}

// Keeps a plot's axes readable at any size: when the canvas is resized or an axis's scale
// changes, each axis gets at most length / (widest label + a gap) major ticks (between 2
// and its default), so labels never run into each other ("100120140160") on a narrow or
// short plot, and each axis title shows what fits along the canvas (fittedTitle).
class TickFitter : public QObject {
public:
    explicit TickFitter(QwtPlot* plot) : QObject(plot), plot_(plot) {
        plot->canvas()->installEventFilter(this);
        for (QwtAxisId axis : kAxes)
            connect(plot->axisWidget(axis), &QwtScaleWidget::scaleDivChanged, this,
                    [this] { fit(); });
    }
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Resize)
            fit();
        return false;
    }

private:
    static constexpr QwtAxisId kAxes[] = {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight};
    static int defaultMajor(QwtAxisId axis) { return axis == QwtAxis::XBottom ? 5 : 6; }
    void fit() {
        bool changed = false;
        for (QwtAxisId axis : kAxes) {
            if (!plot_->isAxisVisible(axis))
                continue;
            const QFont font = plot_->axisFont(axis);
            const QFontMetrics fm(font);
            const bool horizontal = axis == QwtAxis::XBottom;
            const int length = horizontal ? plot_->canvas()->width() : plot_->canvas()->height();
            fitTitle(axis, length);
            int widest = 0;
            for (double v : plot_->axisScaleDiv(axis).ticks(QwtScaleDiv::MajorTick)) {
                const QSizeF size = plot_->axisScaleDraw(axis)->label(v).textSize(font);
                widest = std::max(widest, qCeil(horizontal ? size.width() : size.height()));
            }
            if (widest == 0)
                continue;
            const int room = widest + (horizontal ? fm.horizontalAdvance(QStringLiteral("00"))
                                                  : fm.height() / 2);
            const int n = std::clamp(length / room, 2, defaultMajor(axis));
            if (n != plot_->axisMaxMajor(axis)) {
                plot_->setAxisMaxMajor(axis, n);
                changed = true;
            }
        }
        if (changed && !pending_) {
            pending_ = true;  // once per event-loop turn, outside the replot that called us
            QTimer::singleShot(0, this, [this] {
                pending_ = false;
                plot_->replot();
            });
        }
    }
    void fitTitle(QwtAxisId axis, int length) {
        QwtScaleWidget* w = plot_->axisWidget(axis);
        const QString full = w->property(kFullTitle).toString();
        QwtText title = w->title();
        if (full.isEmpty() || length <= 0)
            return;
        const QString shown = fittedTitle(full, QFontMetrics(title.font()), length - 4);
        if (shown != title.text()) {
            title.setText(shown);
            w->setTitle(title);
        }
    }
    QwtPlot* plot_;
    bool pending_ = false;
};

}  // namespace

QColor colors::series(int i) {
    static const QColor c[] = {{0x1f, 0x5f, 0xbf}, {0xd0, 0x6a, 0x10}, {0x2c, 0xa0, 0x2c},
                               {0x94, 0x67, 0xbd}, {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2},
                               {0x7f, 0x7f, 0x7f}, {0xbc, 0xbd, 0x22}, {0x17, 0xbe, 0xcf}};
    return c[static_cast<unsigned>(i) % (sizeof c / sizeof c[0])];
}

void setupPlot(QwtPlot* plot, const QString& xTitle, const QString& yTitle, const QString& xUnit,
               const QString& yUnit) {
    auto* canvas = new QwtPlotCanvas(plot);
    canvas->setFrameStyle(QFrame::NoFrame);
    canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, true);
    plot->setCanvas(canvas);
    // A light canvas on light and dark desktops alike (like a figure on paper): the curve
    // colours below are chosen against it; axes and legends follow the desktop's palette.
    plot->setCanvasBackground(QColor(0xfb, 0xfb, 0xfd));
    QFont small = plot->font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    for (QwtAxisId axis :
         {QwtAxisId(QwtAxis::XBottom), QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)}) {
        plot->setAxisFont(axis, small);
        plot->axisScaleDraw(axis)->setMinimumExtent(
            plot->fontMetrics().horizontalAdvance(QStringLiteral("-000000")));
    }
    // Few, readable ticks: the plots are often narrow.
    plot->setAxisMaxMajor(QwtAxis::XBottom, 5);
    plot->setAxisMaxMinor(QwtAxis::XBottom, 4);
    plot->setAxisMaxMajor(QwtAxis::YLeft, 6);
    plot->setAxisMaxMajor(QwtAxis::YRight, 6);
    new TickFitter(plot);  // and fewer when their labels have no room
    setAxisTitle(plot, QwtAxis::XBottom, xTitle);
    setAxisTitle(plot, QwtAxis::YLeft, yTitle);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0xdd, 0xdd, 0xe3), 0.0, Qt::DotLine);
    grid->attach(plot);
    auto* zoomer = new QwtPlotZoomer(canvas);
    zoomer->setObjectName(QStringLiteral("zoomer"));
    zoomer->setRubberBandPen(QPen(QColor(0x1f, 0x5f, 0xbf), 1, Qt::DashLine));
    zoomer->setTrackerMode(QwtPicker::AlwaysOff);
    auto* panner = new QwtPlotPanner(canvas);
    panner->setMouseButton(Qt::MiddleButton);
    new QwtPlotMagnifier(canvas);
    new ReadoutPicker(canvas, xUnit, yUnit);
    plot->setAutoReplot(false);
    // Screen readers name a plot by what it shows; pages may give a more specific name.
    if (plot->accessibleName().isEmpty())
        plot->setAccessibleName(
            xTitle.isEmpty() ? yTitle : QObject::tr("%1 against %2").arg(yTitle, xTitle));
}

QwtPlot* namedPlot(const QString& accessibleName, const QString& xTitle, const QString& yTitle,
                   const QString& xUnit, const QString& yUnit) {
    auto* plot = new QwtPlot;
    setupPlot(plot, xTitle, yTitle, xUnit, yUnit);
    plot->setAccessibleName(accessibleName);
    return plot;
}

void setAxisTitle(QwtPlot* plot, QwtAxisId axis, const QString& title) {
    QwtText t(title);
    QFont f = plot->font();
    f.setPointSizeF(f.pointSizeF() * 0.9);
    f.setBold(false);
    t.setFont(f);
    plot->axisWidget(axis)->setProperty(kFullTitle, title);
    // What fits now; the plot's fitter shortens or restores it as the canvas resizes.
    const int length =
        axis == QwtAxis::XBottom ? plot->canvas()->width() : plot->canvas()->height();
    if (length > 0)
        t.setText(fittedTitle(title, QFontMetrics(f), length - 4));
    plot->setAxisTitle(axis, t);
}

QwtPlotZoomer* plotZoomer(QwtPlot* plot) {
    return plot->canvas()->findChild<QwtPlotZoomer*>(QStringLiteral("zoomer"));
}

void rescaleToData(QwtPlot* plot) {
    for (QwtAxisId axis :
         {QwtAxisId(QwtAxis::XBottom), QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)})
        plot->setAxisAutoScale(axis, true);
    plot->replot();
    if (auto* z = plotZoomer(plot))
        z->setZoomBase(true);
}

QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QColor& color, double width,
                       QwtPlotCurve::CurveStyle style) {
    auto* c = new QwtPlotCurve(title);
    c->setPen(color, width);
    c->setStyle(style);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    c->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
    c->attach(plot);
    return c;
}

void setCurvePoints(QwtPlotCurve* curve, const QVector<QPointF>& points) {
    curve->setSamples(points);
}

bool exportPlot(QwtPlot* plot, const QString& path, double widthMm, double heightMm,
                QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") &&
        suffix != QLatin1String("pdf")) {
        if (error)
            *error = QObject::tr("%1: the file name must end in .png, .svg or .pdf").arg(path);
        return false;
    }
    if (!(widthMm > 10 && heightMm > 10 && widthMm < 2000 && heightMm < 2000)) {
        if (error)
            *error = QObject::tr("plot size %1 x %2 mm: each side must be 10..2000 mm")
                         .arg(widthMm)
                         .arg(heightMm);
        return false;
    }
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.renderDocument(plot, path, suffix, QSizeF(widthMm, heightMm), 96);
    if (!QFileInfo::exists(path)) {
        if (error)
            *error = QObject::tr("%1 could not be written").arg(path);
        return false;
    }
    return true;
}

}  // namespace piezo::ui
