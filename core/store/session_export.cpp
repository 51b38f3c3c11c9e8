#include "store/session_export.h"
#include "data/json_number.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <charconv>
#include <cmath>
#include <map>

namespace piezo::store {

namespace {

QString timeOrNull(const QDateTime& t) {
    return t.isValid() ? t.toUTC().toString(Qt::ISODateWithMs) : QString();
}

QJsonValue jsonTime(const QDateTime& t) {
    return t.isValid() ? QJsonValue(timeOrNull(t)) : QJsonValue(QJsonValue::Null);
}

template <typename T>
QJsonValue jsonOptional(const std::optional<T>& v) {
    if (!v)
        return QJsonValue(QJsonValue::Null);
    if constexpr (std::is_floating_point_v<T>)
        return data::jsonNumber(*v);
    else
        return QJsonValue(static_cast<qint64>(*v));
}

QJsonObject exporterStamp(QJsonObject o) {
    o.insert(QStringLiteral("exported_at"),
             QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    o.insert(QStringLiteral("exported_by"), QStringLiteral("PiezoDesk " PIEZODESK_VERSION));
    return o;
}

// Every failure of an export: *error = why, false.
bool failWith(QString* error, const QString& why) {
    if (error)
        *error = why;
    return false;
}

bool notWritten(const QSaveFile& f, QString* error) {
    return failWith(error,
                    f.fileName() + QStringLiteral(": cannot be written (%1)").arg(f.errorString()));
}

// The store's last error passed on.
bool storeFailed(const SessionStore& store, QString* error) {
    return failWith(error, store.lastError());
}

// QSaveFile writes to a temporary file and renames it on commit, so a failure (or a
// crash) never leaves a truncated export under the final name.
bool writeWhole(const QString& path, const QByteArray& bytes, QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return notWritten(f, error);
    f.write(bytes);
    if (!f.commit())
        return notWritten(f, error);
    return true;
}

bool writeJson(const QString& path, const QJsonObject& o, QString* error) {
    return writeWhole(path, QJsonDocument(o).toJson(QJsonDocument::Indented), error);
}

QString stemOf(const QString& path) {
    return path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive) ? path.chopped(4) : path;
}

QJsonArray csvColumns() {
    const char* const columns[][3] = {
        {"t_s", "s", "device time"},
        {"volts_V", "V", "commanded output voltage"},
        {"dac_code", "", "16-bit DAC code output (0-65535 over 0-150 V)"},
        {"counts", "", "raw sensor reading"},
        {"position_nm", "nm", "calibrated displacement"},
        {"setpoint_nm", "nm", "closed-loop setpoint; empty in open loop"},
        {"mode", "", "servo mode: open or closed"},
    };
    QJsonArray a;
    for (const auto& c : columns)
        a.append(QJsonObject{{QStringLiteral("name"), QString::fromLatin1(c[0])},
                             {QStringLiteral("unit"), QString::fromLatin1(c[1])},
                             {QStringLiteral("description"), QString::fromLatin1(c[2])}});
    return a;
}

QJsonValue channelCalibration(SessionStore& store, int channel) {
    QJsonObject o;
    if (const auto info = store.channel(channel))
        o = channelToJson(*info);
    else
        o.insert(QStringLiteral("channel"), channel);
    // The newest calibration of each kind is the one in force.
    std::map<QString, CalibrationRecord> latest;
    for (const CalibrationRecord& c : store.calibrations(channel))
        latest[c.kind] = c;
    QJsonObject kinds;
    for (const auto& [kind, c] : latest)
        kinds.insert(kind, calibrationToJson(c));
    o.insert(QStringLiteral("calibrations"), kinds);
    return o;
}

bool writeChannelCsv(SessionStore& store, const RunInfo& run, int channel, const QString& csvPath,
                     QStringList* written, QString* error) {
    QSaveFile f(csvPath);
    if (!f.open(QIODevice::WriteOnly))
        return notWritten(f, error);
    QByteArray chunk = QByteArray(kSampleCsvHeader) + "\r\n";
    qint64 rows = 0;
    const bool read = store.forEachSample(run.id, channel, [&](const SampleRecord& s) {
        chunk += sampleCsvRow(s);
        chunk += "\r\n";
        ++rows;
        if (chunk.size() > (1 << 20)) {
            f.write(chunk);
            chunk.clear();
        }
        return true;
    });
    if (!read) {
        f.cancelWriting();
        return storeFailed(store, error);
    }
    f.write(chunk);
    if (!f.commit())
        return notWritten(f, error);
    if (written)
        *written << csvPath;

    QJsonObject meta{
        {QStringLiteral("format"), QStringLiteral("piezodesk-samples-csv")},
        {QStringLiteral("format_version"), 1},
        {QStringLiteral("csv"), QFileInfo(csvPath).fileName()},
        {QStringLiteral("channel"), channel},
        {QStringLiteral("samples"), rows},
        {QStringLiteral("columns"), csvColumns()},
        {QStringLiteral("run"), runToJson(run)},
        {QStringLiteral("channel_calibration"), channelCalibration(store, channel)},
        {QStringLiteral("source"), QFileInfo(store.path()).absoluteFilePath()},
    };
    const QString metaPath = stemOf(csvPath) + QStringLiteral(".meta.json");
    if (!writeJson(metaPath, exporterStamp(meta), error))
        return false;
    if (written)
        *written << metaPath;
    return true;
}

// The list readers return empty both for "none" and on a failure; lastError() tells them
// apart, and an export must not silently leave rows out.
bool readOk(const SessionStore& store, QString* error) {
    return store.lastError().isEmpty() || storeFailed(store, error);
}

// The rows a list reader returned, those `keep` takes, appended to *out as `toJson` makes
// them; false with *error when the reader failed.
template <typename Record, typename ToJson, typename Keep>
bool appendJson(const SessionStore& store, const std::vector<Record>& rows, ToJson toJson,
                QJsonArray* out, QString* error, Keep keep) {
    if (!readOk(store, error))
        return false;
    for (const Record& r : rows)
        if (keep(r))
            out->append(toJson(r));
    return true;
}

template <typename Record, typename ToJson>
bool appendJson(const SessionStore& store, const std::vector<Record>& rows, ToJson toJson,
                QJsonArray* out, QString* error) {
    return appendJson(store, rows, toJson, out, error, [](const Record&) { return true; });
}

QJsonObject positionToJson(const PositionRecord& p) {
    return QJsonObject{{QStringLiteral("manipulator"), p.manipulator},
                       {QStringLiteral("name"), p.name},
                       {QStringLiteral("x_nm"), p.xNm},
                       {QStringLiteral("y_nm"), p.yNm},
                       {QStringLiteral("z_nm"), p.zNm},
                       {QStringLiteral("updated_at"), jsonTime(p.updatedAt)}};
}

}  // namespace

QByteArray formatDouble(double v) {
    if (!std::isfinite(v))
        return {};
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return QByteArray(buf, static_cast<int>(res.ptr - buf));
}

QByteArray sampleCsvRow(const SampleRecord& s) {
    QByteArray row;
    row.reserve(96);
    auto number = [&](const std::optional<double>& v) {
        if (v)
            row += formatDouble(*v);
    };
    auto integer = [&](const std::optional<std::int32_t>& v) {
        if (v)
            row += QByteArray::number(*v);
    };
    row += formatDouble(s.t);
    row += ',';
    number(s.volts);
    row += ',';
    integer(s.dacCode);
    row += ',';
    integer(s.counts);
    row += ',';
    number(s.positionNm);
    row += ',';
    number(s.setpointNm);
    row += ',';
    row += s.mode == SampleMode::ClosedLoop ? "closed" : "open";
    return row;
}

QJsonObject runToJson(const RunInfo& r) {
    return QJsonObject{
        {QStringLiteral("id"), r.id},
        {QStringLiteral("type"), r.type},
        {QStringLiteral("status"), runStatusName(r.status)},
        {QStringLiteral("parameters"), r.parameters},
        {QStringLiteral("result"), r.result},
        {QStringLiteral("started_at"), jsonTime(r.startedAt)},
        {QStringLiteral("ended_at"), jsonTime(r.endedAt)},
        {QStringLiteral("last_write_at"), jsonTime(r.lastWriteAt)},
        {QStringLiteral("software_version"), r.softwareVersion},
        {QStringLiteral("device_idn"), r.deviceIdn},
        {QStringLiteral("message"), r.message},
        {QStringLiteral("resume_count"), r.resumeCount},
    };
}

QJsonObject channelToJson(const ChannelInfo& c) {
    return QJsonObject{
        {QStringLiteral("channel"), c.channel},
        {QStringLiteral("label"), c.label},
        {QStringLiteral("nm_per_count"), jsonOptional(c.nmPerCount)},
        {QStringLiteral("volts_per_code"), jsonOptional(c.voltsPerCode)},
        {QStringLiteral("updated_at"), jsonTime(c.updatedAt)},
    };
}

QJsonObject calibrationToJson(const CalibrationRecord& c) {
    return QJsonObject{
        {QStringLiteral("id"), c.id},
        {QStringLiteral("channel"), c.channel},
        {QStringLiteral("run_id"), jsonOptional(c.runId)},
        {QStringLiteral("kind"), c.kind},
        {QStringLiteral("values"), c.values},
        {QStringLiteral("created_at"), jsonTime(c.createdAt)},
    };
}

QJsonObject modelToJson(const ModelRecord& m) {
    return QJsonObject{
        {QStringLiteral("id"), m.id},
        {QStringLiteral("run_id"), jsonOptional(m.runId)},
        {QStringLiteral("channel"), jsonOptional(m.channel)},
        {QStringLiteral("label"), m.label},
        {QStringLiteral("recommended"), m.recommended},
        {QStringLiteral("model"), m.model},
        {QStringLiteral("created_at"), jsonTime(m.createdAt)},
    };
}

QJsonObject pidTrialToJson(const PidTrialRecord& t) {
    return QJsonObject{
        {QStringLiteral("id"), t.id},
        {QStringLiteral("run_id"), jsonOptional(t.runId)},
        {QStringLiteral("channel"), jsonOptional(t.channel)},
        {QStringLiteral("gains"), QJsonObject{{QStringLiteral("kp"), t.kp},
                                              {QStringLiteral("ki"), t.ki},
                                              {QStringLiteral("kd"), t.kd}}},
        {QStringLiteral("reference"), t.reference},
        {QStringLiteral("predicted"), t.predicted},
        {QStringLiteral("measured"), t.measured},
        {QStringLiteral("created_at"), jsonTime(t.createdAt)},
    };
}

QJsonObject eventToJson(const EventRecord& e) {
    return QJsonObject{
        {QStringLiteral("id"), e.id},
        {QStringLiteral("at"), jsonTime(e.at)},
        {QStringLiteral("run_id"), jsonOptional(e.runId)},
        {QStringLiteral("channel"), jsonOptional(e.channel)},
        {QStringLiteral("who"), e.who},
        {QStringLiteral("what"), e.what},
        {QStringLiteral("value"), jsonOptional(e.value)},
        {QStringLiteral("detail"), e.detail},
    };
}

bool exportRunCsv(SessionStore& store, qint64 runId, const QString& csvPath, int channel,
                  QStringList* written, QString* error) {
    const auto run = store.run(runId);
    if (!run)
        return storeFailed(store, error);
    const std::vector<ChannelSampleCount> counts = store.sampleCounts(runId);
    if (!readOk(store, error))
        return false;
    std::vector<ChannelSampleCount> chosen;
    for (const ChannelSampleCount& c : counts)
        if (channel == 0 || c.channel == channel)
            chosen.push_back(c);
    if (channel != 0 && chosen.empty()) {
        QStringList have;
        for (const ChannelSampleCount& c : counts)
            have << QString::number(c.channel);
        return failWith(error, QStringLiteral("run %1 has no samples of channel %2 (%3)")
                                   .arg(runId)
                                   .arg(channel)
                                   .arg(have.isEmpty() ? QStringLiteral("it has no samples at all")
                                                       : QStringLiteral("channels: ") +
                                                             have.join(QStringLiteral(", "))));
    }
    if (chosen.empty())  // a run without samples still exports its header and metadata
        return writeChannelCsv(store, *run, 0, csvPath, written, error);
    if (chosen.size() == 1)
        return writeChannelCsv(store, *run, chosen.front().channel, csvPath, written, error);
    for (const ChannelSampleCount& c : chosen) {
        const QString path = stemOf(csvPath) + QStringLiteral("-ch%1.csv").arg(c.channel);
        if (!writeChannelCsv(store, *run, c.channel, path, written, error))
            return false;
    }
    return true;
}

std::optional<QJsonObject> runDocument(SessionStore& store, qint64 runId, QString* error) {
    const auto run = store.run(runId);
    if (!run) {
        storeFailed(store, error);
        return std::nullopt;
    }
    QJsonArray samples, calibrations, models, trials, events;
    const auto sampleCount = [](const ChannelSampleCount& c) {
        return QJsonObject{{QStringLiteral("channel"), c.channel},
                           {QStringLiteral("count"), c.samples}};
    };
    if (!appendJson(store, store.sampleCounts(runId), sampleCount, &samples, error) ||
        !appendJson(store, store.calibrations(), calibrationToJson, &calibrations, error,
                    [&](const CalibrationRecord& c) { return c.runId == runId; }) ||
        !appendJson(store, store.models(runId), modelToJson, &models, error) ||
        !appendJson(store, store.pidTrials(runId), pidTrialToJson, &trials, error) ||
        !appendJson(store, store.events(runId), eventToJson, &events, error))
        return std::nullopt;
    return exporterStamp(QJsonObject{
        {QStringLiteral("format"), QStringLiteral("piezodesk-run")},
        {QStringLiteral("format_version"), 1},
        {QStringLiteral("run"), runToJson(*run)},
        {QStringLiteral("samples"), samples},
        {QStringLiteral("calibrations"), calibrations},
        {QStringLiteral("models"), models},
        {QStringLiteral("pid_trials"), trials},
        {QStringLiteral("events"), events},
        {QStringLiteral("source"), QFileInfo(store.path()).absoluteFilePath()},
    });
}

bool exportRunJson(SessionStore& store, qint64 runId, const QString& jsonPath, QString* error) {
    const auto doc = runDocument(store, runId, error);
    return doc && writeJson(jsonPath, *doc, error);
}

bool exportSession(SessionStore& store, const QString& folder, QStringList* written,
                   QString* error) {
    if (!QDir().mkpath(folder))
        return failWith(error, folder + QStringLiteral(": cannot create the folder"));
    const QDir dir(folder);
    QJsonArray runs, channels, events, models, trials;
    const std::vector<RunInfo> runList = store.runs();
    if (!readOk(store, error))
        return false;
    for (const RunInfo& run : runList) {
        QJsonArray files;
        QStringList runFiles;
        const QString jsonPath = dir.filePath(QStringLiteral("run-%1.json").arg(run.id));
        if (!exportRunJson(store, run.id, jsonPath, error))
            return false;
        runFiles << jsonPath;
        const std::vector<ChannelSampleCount> counts = store.sampleCounts(run.id);
        if (!readOk(store, error))
            return false;
        for (const ChannelSampleCount& c : counts) {
            const QString csv =
                dir.filePath(QStringLiteral("run-%1-ch%2.csv").arg(run.id).arg(c.channel));
            if (!writeChannelCsv(store, run, c.channel, csv, &runFiles, error))
                return false;
        }
        for (const QString& f : runFiles)
            files.append(QFileInfo(f).fileName());
        if (written)
            *written << runFiles;
        QJsonObject summary = runToJson(run);
        summary.insert(QStringLiteral("files"), files);
        runs.append(summary);
    }
    QJsonArray positions;
    const auto calibration = [&](const ChannelInfo& c) {
        return channelCalibration(store, c.channel);
    };
    // Models and trials of a run are in its run-ID.json; these belong to no run.
    const auto ofNoRun = [](const auto& record) { return !record.runId; };
    if (!appendJson(store, store.channels(), calibration, &channels, error) ||
        !appendJson(store, store.events(), eventToJson, &events, error) ||
        !appendJson(store, store.models(), modelToJson, &models, error, ofNoRun) ||
        !appendJson(store, store.pidTrials(), pidTrialToJson, &trials, error, ofNoRun) ||
        !appendJson(store, store.positions(), positionToJson, &positions, error))
        return false;
    const QJsonObject session{
        {QStringLiteral("format"), QStringLiteral("piezodesk-session")},
        {QStringLiteral("format_version"), 1},
        {QStringLiteral("source"), QFileInfo(store.path()).absoluteFilePath()},
        {QStringLiteral("schema_version"), store.schemaVersion()},
        {QStringLiteral("channels"), channels},
        {QStringLiteral("runs"), runs},
        {QStringLiteral("events"), events},
        {QStringLiteral("models"), models},
        {QStringLiteral("pid_trials"), trials},
        {QStringLiteral("positions"), positions},
    };
    const QString sessionPath = dir.filePath(QStringLiteral("session.json"));
    if (!writeJson(sessionPath, exporterStamp(session), error))
        return false;
    if (written)
        *written << sessionPath;
    return true;
}

}  // namespace piezo::store
