#include "report.h"

#include "models/runs_model.h"
#include "pages/result_view.h"
#include "session/app_session.h"
#include "store/session_store.h"

#include <QDateTime>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

#include <map>

namespace piezo::ui {

namespace {

QImage renderPlot(QwtPlot* plot) {
    QImage image(QSize(1400, 700), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    QPainter p(&image);
    renderer.render(plot, &p, QRectF(0, 0, image.width(), image.height()));
    return image;
}

QString sectionTitle(const QString& kind) {
    static const std::map<QString, const char*> titles{
        {QStringLiteral("init"), QT_TRANSLATE_NOOP("QObject", "Initialization")},
        {QStringLiteral("sweep"), QT_TRANSLATE_NOOP("QObject", "Steady-state sweep")},
        {QStringLiteral("step"), QT_TRANSLATE_NOOP("QObject", "Step test")},
        {QStringLiteral("verify"), QT_TRANSLATE_NOOP("QObject", "Open-loop verification")},
        {QStringLiteral("closed-loop"), QT_TRANSLATE_NOOP("QObject", "Closed-loop test")},
        {QStringLiteral("identify"), QT_TRANSLATE_NOOP("QObject", "Identification")}};
    const auto it = titles.find(kind);
    return it == titles.end() ? kind : QObject::tr(it->second);
}

}  // namespace

bool writeSessionReport(store::SessionStore& store, const QString& pdfPath, QString* error,
                        int* pages) {
    const auto runs = store.runs();
    QString identity;
    for (const auto& r : runs)
        if (!r.deviceIdn.isEmpty())
            identity = r.deviceIdn;
    QTextDocument doc;
    doc.setDefaultStyleSheet(QStringLiteral(
        "h1 { font-size: 20pt; } h2 { font-size: 15pt; color:#1f3f7f; } p, td { font-size: 10pt; }"
        " table { border-collapse: collapse; } td, th { border: 1px solid #aaa; padding: 3px; }"));
    QString html = QObject::tr(
                       "<h1>PiezoDesk session report</h1>"
                       "<p>Session <b>%1</b><br>Written %2<br>Device: %3<br>%4 runs</p>")
                       .arg(QFileInfo(store.path()).fileName().toHtmlEscaped(),
                            QDateTime::currentDateTime().toString(Qt::ISODate),
                            identity.isEmpty() ? QObject::tr("(no run reached a device)")
                                               : identity.toHtmlEscaped())
                       .arg(runs.size());
    // The run list first, then per channel each completed run in the order of the day.
    html += QObject::tr(
        "<h2>Runs</h2><table><tr><th>run</th><th>kind</th><th>channel</th><th>status</th>"
        "<th>started</th><th>result</th></tr>");
    for (const auto& r : runs)
        html += QStringLiteral(
                    "<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td></tr>")
                    .arg(r.id)
                    .arg(RunsModel::kindText(r.type),
                         QString::number(r.parameters[QLatin1String("channel")].toInt()),
                         RunsModel::statusText(r.status),
                         r.startedAt.toLocalTime().toString(Qt::ISODate),
                         RunsModel::keyResult(r).toHtmlEscaped());
    html += QStringLiteral("</table>");
    ResultView view;
    view.resize(1000, 900);
    int figure = 0;
    std::map<int, std::vector<const store::RunInfo*>> byChannel;
    for (const auto& r : runs)
        if (r.status == store::RunStatus::Completed)
            byChannel[r.parameters[QLatin1String("channel")].toInt()].push_back(&r);
    const QStringList order{QStringLiteral("init"),   QStringLiteral("sweep"),
                            QStringLiteral("step"),   QStringLiteral("identify"),
                            QStringLiteral("verify"), QStringLiteral("closed-loop")};
    for (const auto& [channel, list] : byChannel) {
        for (const QString& kind : order) {
            for (const store::RunInfo* r : list) {
                if (r->type != kind)
                    continue;
                const auto samples = store.samples(r->id);
                view.show(r->type, r->result, samples, nullptr);
                html +=
                    QObject::tr(
                        "<h2 style='page-break-before: always'>%1 — channel %2 (%3), run %4</h2>")
                        .arg(sectionTitle(kind))
                        .arg(channel)
                        .arg(session::channelName(channel))
                        .arg(r->id);
                html += QStringLiteral("<p>%1</p>").arg(view.summary()->text());
                for (QwtPlot* plot : {view.mainPlot(), view.secondPlot()}) {
                    if (plot->isHidden() && plot != view.mainPlot())
                        continue;
                    const QString name = QStringLiteral("figure%1.png").arg(++figure);
                    doc.addResource(QTextDocument::ImageResource, QUrl(name), renderPlot(plot));
                    html += QStringLiteral("<p><img src='%1' width='640'></p>").arg(name);
                }
            }
        }
    }
    doc.setHtml(html);
    QPdfWriter writer(pdfPath);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(150);
    writer.setTitle(QObject::tr("PiezoDesk session report"));
    writer.setCreator(QStringLiteral("PiezoDesk " PIEZODESK_VERSION));
    doc.setPageSize(QSizeF(writer.width(), writer.height()));
    doc.print(&writer);
    if (!QFileInfo(pdfPath).exists() || QFileInfo(pdfPath).size() == 0) {
        if (error)
            *error = QObject::tr("%1: the report could not be written").arg(pdfPath);
        return false;
    }
    if (pages)
        *pages = doc.pageCount();
    return true;
}

}  // namespace piezo::ui
