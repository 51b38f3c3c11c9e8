#include "report.h"

#include "models/runs_model.h"
#include "plots/figure_plot.h"
#include "plots/plot_tools.h"
#include "session/session_report.h"
#include "store/session_store.h"

#include <QAbstractTextDocumentLayout>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextFrame>
#include <QUrl>

#include <qwt_plot.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

#include <cmath>
#include <map>
#include <set>

namespace piezo::ui {

namespace {

// A4 at 150 dpi: 1240 x 1754 device pixels; the text block and the footer inside margins.
constexpr int kDpi = 150;
constexpr int kMargin = 90;  // 15 mm
constexpr int kFooter = 50;  // the page number's line
// A plot's logical size (fonts in proportion to it as on screen: on the page its 9-point
// labels print at ~8 points) and the pixels per logical pixel it is rendered at.
constexpr QSize kPlotSize(760, 300);
constexpr double kPlotScale = 2.5;

QString esc(const QString& s) {
    return s.toHtmlEscaped();
}

// `percents`: the columns' widths, in per cent of the text's (empty: as their text asks).
QString tableHtml(const session::FigureTable& t, const QList<int>& percents = {}) {
    QString html = QStringLiteral(
        "<table width='100%' cellspacing='0' cellpadding='3' border='1' "
        "style='border-collapse: collapse; border-color: #999'><tr>");
    for (int c = 0; c < t.header.size(); ++c)
        html += QStringLiteral("<th bgcolor='#e4e8f0'%1>%2</th>")
                    .arg(c < percents.size() ? QStringLiteral(" width='%1%'").arg(percents[c])
                                             : QString(),
                         esc(t.header[c]));
    html += QStringLiteral("</tr>");
    for (int r = 0; r < static_cast<int>(t.rows.size()); ++r) {
        const bool mark = r == t.highlighted;
        html += mark ? QStringLiteral("<tr bgcolor='#fff1c4'>") : QStringLiteral("<tr>");
        const QStringList& row = t.rows[static_cast<std::size_t>(r)];
        for (int c = 0; c < row.size(); ++c) {
            bool number = false;
            row[c].toDouble(&number);
            html += QStringLiteral("<td%1>%2%3%4</td>")
                        .arg(number ? QStringLiteral(" align='right'") : QString(),
                             mark ? QStringLiteral("<b>") : QString(), esc(row[c]),
                             mark ? QStringLiteral("</b>") : QString());
        }
        html += QStringLiteral("</tr>");
    }
    html += QStringLiteral("</table>");
    if (!t.note.isEmpty())
        html += QStringLiteral("<p class='note'>%1</p>").arg(esc(t.note));
    return html;
}

// Two name/value pairs a row, read down the left pair and then the right: a run's dozen
// parameters take half the height and leave the page to its figures.
session::FigureTable parameterTable(const std::vector<std::pair<QString, QString>>& parameters) {
    session::FigureTable t;
    t.header = {QObject::tr("parameter"), QObject::tr("value"), QObject::tr("parameter"),
                QObject::tr("value")};
    const std::size_t rows = (parameters.size() + 1) / 2;
    for (std::size_t r = 0; r < rows; ++r) {
        QStringList row{parameters[r].first, parameters[r].second};
        if (r + rows < parameters.size())
            row << parameters[r + rows].first << parameters[r + rows].second;
        else
            row << QString() << QString();
        t.rows.push_back(row);
    }
    return t;
}

QImage renderPlot(const session::Figure& figure, const QString& caption) {
    auto plot = reportPlot(figure, caption);
    // At kPlotScale times the screen's 96 dpi: QwtPlotRenderer lays the plot out at its
    // logical size and scales it onto the pixels (a device pixel ratio it does not know).
    QImage image(kPlotSize * kPlotScale, QImage::Format_ARGB32);
    const int dotsPerMeter = static_cast<int>(std::lround(96.0 * kPlotScale / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(Qt::white);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    QPainter p(&image);
    renderer.render(plot.get(), &p, QRectF(QPointF(0, 0), QSizeF(image.size())));
    return image;
}

}  // namespace

std::unique_ptr<QwtPlot> reportPlot(const session::Figure& figure, const QString& caption) {
    auto plot = std::make_unique<QwtPlot>();
    setupPlot(plot.get(), {}, {}, {}, {});
    plot->resize(kPlotSize);
    // The caption is the plot's title, drawn into the same image: a caption of its own
    // could land on the next page.
    if (!caption.isEmpty()) {
        QwtText title(caption);
        QFont font = plot->font();
        font.setPointSizeF(9);
        font.setBold(true);
        title.setFont(font);
        plot->setTitle(title);
    }
    // Plots on paper are wide: Qwt's default tick count, not the narrow panel's.
    session::Figure wide = figure;
    wide.maxXTicks = 8;
    drawFigure(plot.get(), wide);
    // The legend inside the canvas, in the corner where it hides the least data: a legend
    // widget beside the canvas is laid out only once shown, and a plot on paper never is.
    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(figure.emptiestCorner());
    legend->setMaxColumns(4);
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 220));
    legend->setBorderPen(QPen(QColor(0xbb, 0xbb, 0xbb)));
    QFont font = legend->font();
    font.setPointSizeF(8);
    legend->setFont(font);
    legend->attach(plot.get());
    plot->updateLegend();
    plot->updateLayout();
    plot->replot();
    return plot;
}

bool writeSessionReport(store::SessionStore& store, const QString& pdfPath, QString* error,
                        int* pages) {
    const session::SessionReport report = session::SessionReport::build(store);
    QPdfWriter writer(pdfPath);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(kDpi);
    writer.setTitle(QObject::tr("PiezoDesk session report"));
    writer.setCreator(QStringLiteral("PiezoDesk " PIEZODESK_VERSION));
    const QSizeF body(writer.width() - 2 * kMargin, writer.height() - 2 * kMargin - kFooter);

    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&writer);
    doc.setPageSize(body);
    doc.setDocumentMargin(0);
    doc.setDefaultStyleSheet(QStringLiteral(
        "h1 { font-size: 20pt; } h2 { font-size: 14pt; color: #1f3f7f; } "
        "h3 { font-size: 11pt; } p, td, th { font-size: 9pt; } p.note { font-size: 8pt; "
        "color: #444; }"));
    QFont base = doc.defaultFont();
    base.setPointSizeF(9);
    doc.setDefaultFont(base);

    const QString none = QObject::tr("(no run reached a device)");
    QString html = QObject::tr("<h1>PiezoDesk session report</h1>");
    html += QStringLiteral(
                "<table cellspacing='0' cellpadding='3'>"
                "<tr><td><b>%1</b></td><td>%2</td></tr><tr><td><b>%3</b></td><td>%4</td></tr>"
                "<tr><td><b>%5</b></td><td>%6</td></tr><tr><td><b>%7</b></td><td>%8</td></tr>"
                "<tr><td><b>%9</b></td><td>%10</td></tr></table>")
                .arg(QObject::tr("Session"), esc(report.sessionFile), QObject::tr("Device"),
                     report.deviceIdentity.isEmpty() ? none : esc(report.deviceIdentity),
                     QObject::tr("Written"), report.written.toString(Qt::ISODate),
                     QObject::tr("Software"), QStringLiteral("PiezoDesk ") + report.softwareVersion)
                .arg(QObject::tr("Runs"), QString::number(report.runs.size()));
    // The run list first, then the sections in the order of the day.
    html += QObject::tr("<h2>Runs</h2>");
    session::FigureTable list;
    list.header = {QObject::tr("run"),    QObject::tr("kind"),    QObject::tr("channel"),
                   QObject::tr("status"), QObject::tr("started"), QObject::tr("result")};
    for (const auto& r : report.runs)
        list.rows.push_back(
            {QString::number(r.id), RunsModel::kindText(r.type),
             QString::number(r.parameters[QLatin1String("channel")].toInt(1)),
             RunsModel::statusText(r.status),
             r.startedAt.toLocalTime().toString(QStringLiteral("yyyy-MM-dd hh:mm:ss")),
             RunsModel::keyResult(r)});
    html += tableHtml(list);

    // The figures, rendered once for both layouts below.
    std::vector<std::vector<QString>> images(report.sections.size());
    int figure = 0;
    for (std::size_t i = 0; i < report.sections.size(); ++i)
        for (const session::Figure& f : report.sections[i].figures.figures) {
            if (!f.hasData())
                continue;
            const QString name = QStringLiteral("figure%1.png").arg(++figure);
            doc.addResource(QTextDocument::ImageResource, QUrl(name),
                            renderPlot(f, QObject::tr("Figure %1: %2").arg(figure).arg(f.title)));
            images[i].push_back(name);
        }
    // In the document's units: QTextDocument scales an image's width from 96 dpi to the
    // writer's.
    const double imageWidth = body.width() * 96.0 / kDpi;
    auto parametersHeading = [](const session::ReportSection& s) {
        return QObject::tr("Parameters of run %1").arg(s.run.id);
    };
    // `newPage`: the sections whose parameter table starts a page of its own.
    auto sectionsHtml = [&](const std::set<std::size_t>& newPage) {
        QString html;
        for (std::size_t i = 0; i < report.sections.size(); ++i) {
            const session::ReportSection& s = report.sections[i];
            html +=
                QStringLiteral("<h2 style='page-break-before: always'>%1</h2>").arg(esc(s.title));
            html += QStringLiteral("<p>%1</p>").arg(s.figures.headline);
            if (!s.figures.warnings.isEmpty()) {
                QStringList w;
                for (const QString& v : s.figures.warnings)
                    w << esc(v);
                html += QStringLiteral("<p style='color:#b06000'>%1</p>")
                            .arg(QObject::tr("Warnings: %1").arg(w.join(QStringLiteral("; "))));
            }
            for (const session::FigureTable& t : s.figures.tables)
                html += tableHtml(t);
            for (const QString& name : images[i])
                html +=
                    QStringLiteral("<p><img src='%1' width='%2' height='%3'></p>")
                        .arg(name)
                        .arg(static_cast<int>(imageWidth))
                        .arg(static_cast<int>(imageWidth * kPlotSize.height() / kPlotSize.width()));
            if (!s.parameters.empty()) {
                html += QStringLiteral("<h3%1>%2</h3>")
                            .arg(newPage.count(i) ? QStringLiteral(" style='page-break-before: "
                                                                   "always'")
                                                  : QString(),
                                 esc(parametersHeading(s)));
                html += tableHtml(parameterTable(s.parameters), {18, 32, 18, 32});
            }
        }
        // The channels' models and trials one after another on as few pages as they fill (a
        // day that closed twelve loops has twelve short lists).
        for (const session::ChannelDesigns& d : report.designs) {
            html += &d == &report.designs.front()
                        ? QStringLiteral("<h2 style='page-break-before: always'>%1</h2>")
                              .arg(esc(d.title))
                        : QStringLiteral("<h2>%1</h2>").arg(esc(d.title));
            html +=
                QStringLiteral("<p><b>%1</b> %2</p>")
                    .arg(QObject::tr("Model for control:"),
                         d.model.isEmpty() ? QObject::tr("none chosen (eq. (1) at eq. (2)'s gain)")
                                           : esc(d.model));
            if (!d.trials.rows.empty()) {
                html += QObject::tr("<h3>PID trials, newest first</h3>");
                html += tableHtml(d.trials);
            }
        }
        return html;
    };
    doc.setHtml(html + sectionsHtml({}));
    // A parameter table that the page's end would cut starts the next page instead, with
    // its heading: each section starts a page, so moving one moves nothing else.
    std::set<std::size_t> cut;
    std::map<QString, std::size_t> sectionOf;
    for (std::size_t i = 0; i < report.sections.size(); ++i)
        sectionOf[parametersHeading(report.sections[i])] = i;
    for (QTextFrame* frame : doc.rootFrame()->childFrames()) {
        const QTextBlock heading = doc.findBlock(frame->firstPosition() - 1);
        const auto it = sectionOf.find(heading.text());
        if (it == sectionOf.end())
            continue;
        const double top = doc.documentLayout()->blockBoundingRect(heading).top();
        const double bottom = doc.documentLayout()->frameBoundingRect(frame).bottom();
        if (std::floor(top / body.height()) != std::floor((bottom - 1) / body.height()))
            cut.insert(it->second);
    }
    if (!cut.empty())
        doc.setHtml(html + sectionsHtml(cut));

    // Page by page, so that each carries its number.
    QPainter painter;
    if (!painter.begin(&writer)) {
        if (error)
            *error = QObject::tr("%1: the report could not be written").arg(pdfPath);
        return false;
    }
    const int count = doc.pageCount();
    QFont footer = base;
    footer.setPointSizeF(8);
    for (int i = 0; i < count; ++i) {
        if (i > 0)
            writer.newPage();
        painter.save();
        painter.translate(kMargin, kMargin - i * body.height());
        const QRectF clip(0, i * body.height(), body.width(), body.height());
        QAbstractTextDocumentLayout::PaintContext ctx;
        ctx.clip = clip;
        ctx.palette.setColor(QPalette::Text, Qt::black);
        painter.setClipRect(clip);
        doc.documentLayout()->draw(&painter, ctx);
        painter.restore();
        painter.setFont(footer);
        painter.setPen(QColor(0x55, 0x55, 0x55));
        painter.drawText(
            QRectF(kMargin, writer.height() - kMargin - kFooter / 2.0, body.width(), kFooter),
            Qt::AlignLeft | Qt::AlignVCenter,
            QObject::tr("PiezoDesk session report — %1").arg(report.sessionFile));
        painter.drawText(
            QRectF(kMargin, writer.height() - kMargin - kFooter / 2.0, body.width(), kFooter),
            Qt::AlignRight | Qt::AlignVCenter, QObject::tr("page %1 of %2").arg(i + 1).arg(count));
    }
    painter.end();
    if (!QFileInfo(pdfPath).exists() || QFileInfo(pdfPath).size() == 0) {
        if (error)
            *error = QObject::tr("%1: the report could not be written").arg(pdfPath);
        return false;
    }
    if (pages)
        *pages = count;
    return true;
}

}  // namespace piezo::ui
