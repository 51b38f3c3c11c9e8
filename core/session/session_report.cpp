#include "session/session_report.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "ident/table_io.h"
#include "session/app_session.h"
#include "session/servo_design.h"
#include "store/session_store.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <map>

namespace piezo::session {

namespace {

// As a person reads a value on paper: six significant digits (the G(s) lines' precision;
// the stored run keeps every digit), lists and objects spelled out with a space after
// each comma, not JSON's 17-digit doubles.
QString valueText(const QJsonValue& v) {
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', 6);
    if (v.isBool())
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isString())
        return v.toString();
    QStringList parts;
    if (v.isArray()) {
        for (const QJsonValue& e : v.toArray())
            parts << valueText(e);
        return QStringLiteral("[%1]").arg(parts.join(QStringLiteral(", ")));
    }
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            parts << it.key() + QStringLiteral(": ") + valueText(it.value());
        return QStringLiteral("{%1}").arg(parts.join(QStringLiteral(", ")));
    }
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
    // What the runs were controlled and predicted with: the identification and the tuning.
    const auto trials = store.pidTrials();
    for (int channel = 1; channel <= AppSession::kChannels; ++channel) {
        ChannelDesigns d;
        d.channel = channel;
        if (const auto c = store.latestCalibration(channel, QStringLiteral("model")))
            if (const auto m = activeModelFrom(*c))
                d.model =
                    tr("%1 (%2): G(s) = %3, fit %4 %, R² %5 %")
                        .arg(m->label, m->source, QString::fromStdString(m->model.toString()))
                        .arg(ident::percentQText(m->fitPercent), ident::percentQText(m->r2Percent));
        d.trials.header = trialColumns();
        for (const store::PidTrialRecord& t : channelTrials(trials, channel))
            if (t.channel)  // a trial stored without a channel is not this channel's
                d.trials.rows.push_back(trialRow(t));
        if (d.model.isEmpty() && d.trials.rows.empty())
            continue;
        d.title =
            tr("Model and PID trials — channel %1 (%2)").arg(channel).arg(channelName(channel));
        report.designs.push_back(std::move(d));
    }
    return report;
}

}  // namespace piezo::session
