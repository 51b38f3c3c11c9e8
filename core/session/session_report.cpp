#include "session/session_report.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "session/app_session.h"
#include "store/session_store.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <map>

namespace piezo::session {

namespace {

QString valueText(const QJsonValue& v) {
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', 10);
    if (v.isBool())
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isString())
        return v.toString();
    if (v.isObject())
        return QString::fromUtf8(QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact));
    if (v.isArray())
        return QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact));
    return QString();
}

}  // namespace

SessionReport SessionReport::build(store::SessionStore& store) {
    SessionReport report;
    report.sessionFile = QFileInfo(store.path()).fileName();
    report.written = QDateTime::currentDateTime();
    report.softwareVersion = QStringLiteral(PIEZODESK_VERSION);
    report.runs = store.runs();
    std::map<int, std::vector<const store::RunInfo*>> byChannel;
    for (const auto& r : report.runs) {
        if (!r.deviceIdn.isEmpty())
            report.deviceIdentity = r.deviceIdn;
        if (r.status == store::RunStatus::Completed)
            byChannel[r.parameters[QLatin1String("channel")].toInt(1)].push_back(&r);
    }
    // The order of the day: what identification needs, then what uses its model.
    using experiment::Kind;
    const Kind order[] = {Kind::Init,     Kind::Sweep,  Kind::Step,
                          Kind::Identify, Kind::Verify, Kind::ClosedLoop};
    for (const auto& [channel, list] : byChannel)
        for (Kind kind : order)
            for (const store::RunInfo* r : list) {
                if (!experiment::isKind(r->type, kind))
                    continue;
                ReportSection s;
                s.run = *r;
                s.channel = channel;
                s.title = tr("%1 — channel %2 (%3), run %4")
                              .arg(experiment::kindTitle(r->type))
                              .arg(channel)
                              .arg(channelName(channel))
                              .arg(r->id);
                for (auto it = r->parameters.begin(); it != r->parameters.end(); ++it)
                    if (it.key() != QLatin1String("channel"))
                        s.parameters.emplace_back(it.key(), valueText(it.value()));
                s.figures = RunFigures::ofStoredRun(store, *r);
                report.sections.push_back(std::move(s));
            }
    return report;
}

}  // namespace piezo::session
