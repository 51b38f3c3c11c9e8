#include "store/session_store.h"

#include "math/enum_names.h"
#include "store/schema.h"
#include "store/store_sql.h"

#include <QDir>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>

#include <atomic>
#include <cmath>

namespace piezo::store {

namespace {

QString nextConnectionName() {
    static std::atomic<int> counter{0};
    return QStringLiteral("piezo-store-%1").arg(++counter);
}

const char* const kSelectRuns =
    "SELECT id, type, parameters_json, status, started_at, ended_at, software_version, "
    "device_idn, result_json, message, resume_count, last_write_at FROM runs";

RunInfo runFrom(const QSqlQuery& q) {
    RunInfo r;
    r.id = q.value(0).toLongLong();
    r.type = q.value(1).toString();
    r.parameters = sql::jsonFrom(q.value(2));
    // The CHECK constraint keeps the column to the five names.
    r.status = runStatusFromName(q.value(3).toString()).value_or(RunStatus::Failed);
    r.startedAt = sql::timeFrom(q.value(4));
    r.endedAt = sql::timeFrom(q.value(5));
    r.softwareVersion = q.value(6).toString();
    r.deviceIdn = q.value(7).toString();
    r.result = sql::jsonFrom(q.value(8));
    r.message = q.value(9).toString();
    r.resumeCount = q.value(10).toInt();
    r.lastWriteAt = sql::timeFrom(q.value(11));
    return r;
}

ChannelInfo channelFrom(const QSqlQuery& q) {
    ChannelInfo c;
    c.channel = q.value(0).toInt();
    c.label = q.value(1).toString();
    c.nmPerCount = sql::optionalFrom<double>(q.value(2));
    c.voltsPerCode = sql::optionalFrom<double>(q.value(3));
    c.updatedAt = sql::timeFrom(q.value(4));
    return c;
}

CalibrationRecord calibrationFrom(const QSqlQuery& q) {
    CalibrationRecord c;
    c.id = q.value(0).toLongLong();
    c.channel = q.value(1).toInt();
    c.runId = sql::optionalFrom<qint64>(q.value(2));
    c.kind = q.value(3).toString();
    c.values = sql::jsonFrom(q.value(4));
    c.createdAt = sql::timeFrom(q.value(5));
    return c;
}

PositionRecord positionFrom(const QSqlQuery& q) {
    PositionRecord p;
    p.id = q.value(0).toLongLong();
    p.manipulator = q.value(1).toInt();
    p.name = q.value(2).toString();
    p.xNm = q.value(3).toDouble();
    p.yNm = q.value(4).toDouble();
    p.zNm = q.value(5).toDouble();
    p.updatedAt = sql::timeFrom(q.value(6));
    return p;
}

QString nowText() {
    return sql::timeText(QDateTime::currentDateTimeUtc());
}

// Prepares `sql` on q's connection with `binds` bound in order and runs it.
bool execBound(QSqlQuery& q, const QString& sql, const QVariantList& binds) {
    q.prepare(sql);
    for (const QVariant& v : binds)
        q.addBindValue(v);
    return q.exec();
}

QString appendLine(const QString& text, const QString& line) {
    return text.isEmpty() ? line : text + QLatin1Char('\n') + line;
}

constexpr math::EnumName<RunStatus> kRunStatusNames[] = {
    {RunStatus::Running, "running"},         {RunStatus::Completed, "completed"},
    {RunStatus::Cancelled, "cancelled"},     {RunStatus::Failed, "failed"},
    {RunStatus::Interrupted, "interrupted"},
};
}  // namespace

QString runStatusName(RunStatus status) {
    return QString::fromLatin1(math::nameOf(kRunStatusNames, status, ""));
}

std::optional<RunStatus> runStatusFromName(const QString& name) {
    return math::valueOf(kRunStatusNames, name.toStdString());
}

SampleRecord SampleRecord::fromLive(int channel, const data::Sample& s) {
    SampleRecord r;
    r.channel = channel;
    r.t = s.t;
    r.volts = s.volts;
    r.positionNm = s.positionNm;
    return r;
}

SessionStore::SessionStore() : connectionName_(nextConnectionName()) {}

SessionStore::~SessionStore() {
    close();
}

QString SessionStore::defaultPath() {
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return base + QStringLiteral("/sessions/session-") +
           QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")) +
           QStringLiteral(".sqlite");
}

bool SessionStore::fail(const QString& what, const QString& why) {
    lastError_ = path_ + QStringLiteral(": ") + what;
    if (!why.isEmpty())
        lastError_ += QStringLiteral(": ") + why;
    return false;
}

bool SessionStore::requireOpen(const QString& what) {
    if (!open_)
        return fail(what, QStringLiteral("the session is not open"));
    return true;
}

bool SessionStore::requireWritable(const char* what) {
    if (!requireOpen(QString::fromUtf8(what)))
        return false;
    if (!owner_)
        return fail(QString::fromUtf8(what),
                    QStringLiteral("opened as a reader while another process owns the session"));
    return true;
}

bool SessionStore::open(const QString& path, const StoreOpenOptions& options) {
    close();
    lastError_.clear();
    recovered_.clear();
    path_ = path;
    if (path.isEmpty())
        return fail(QStringLiteral("no session database given"), {});
    const QFileInfo info(path);
    if (info.isDir())
        return fail(QStringLiteral("is a folder, not a session database"), {});
    if (!info.exists()) {
        if (!options.create)
            return fail(QStringLiteral("no such session database"), {});
        if (!QDir().mkpath(info.absolutePath()))
            return fail(QStringLiteral("cannot create the folder %1").arg(info.absolutePath()), {});
    }

    // One owner process per file: recovery must not mark a live process's run interrupted.
    // Staleness is judged only by whether the holder is still running, never by age.
    lock_ = std::make_unique<QLockFile>(info.absoluteFilePath() + QStringLiteral(".lock"));
    lock_->setStaleLockTime(0);
    owner_ = lock_->tryLock(0);
    if (!owner_) {
        qint64 pid = 0;
        QString host, app;
        const QLockFile::LockError why = lock_->error();
        const bool held =
            why == QLockFile::LockFailedError && lock_->getLockInfo(&pid, &host, &app);
        lock_.reset();
        if (!options.allowShared) {
            if (held)
                return fail(QStringLiteral("in use by process %1 (%2 on %3)")
                                .arg(pid)
                                .arg(app.isEmpty() ? QStringLiteral("?") : app, host),
                            {});
            return fail(QStringLiteral("cannot create the lock file %1.lock").arg(path),
                        why == QLockFile::PermissionError ? QStringLiteral("permission denied")
                                                          : QString());
        }
    }

    QString err;
    if (!openConnection(path, connectionName_, !owner_, &err)) {
        lock_.reset();
        owner_ = false;
        return fail(err, {});
    }
    open_ = true;
    if (!prepareSchema()) {
        // close() removes the connection; prepareSchema's handles are gone by now.
        const QString why = lastError_;
        close();
        lastError_ = why;
        return false;
    }
    return true;
}

bool SessionStore::prepareSchema() {
    QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
    QString err;
    int version = schemaVersionOf(db, &err);
    if (version < 0)
        return fail(err, {});
    if (version > currentSchemaVersion())
        return fail(QStringLiteral("written by a newer PiezoDesk (schema version %1; this "
                                   "build knows up to %2)")
                        .arg(version)
                        .arg(currentSchemaVersion()),
                    {});
    if (!owner_) {
        if (version != currentSchemaVersion())
            return fail(QStringLiteral("schema version %1 needs migrating, but another process "
                                       "owns the session")
                            .arg(version),
                        {});
        schemaVersion_ = version;
        return true;
    }
    if (version < currentSchemaVersion()) {
        if (!migrate(db, currentSchemaVersion(), &err))
            return fail(err, {});
        version = currentSchemaVersion();
    }
    schemaVersion_ = version;
    if (!execSql(db, QStringLiteral("PRAGMA foreign_keys = ON"), "cannot enable foreign keys",
                 &err))
        return fail(err, {});
    return recoverInterruptedRuns();
}

void SessionStore::close() {
    if (open_) {
        {
            QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(connectionName_);
    }
    open_ = false;
    owner_ = false;
    schemaVersion_ = 0;
    lock_.reset();
}

bool SessionStore::recoverInterruptedRuns() {
    const std::vector<qint64> ids = selectRows<qint64>(
        QStringLiteral("cannot read"), QStringLiteral("cannot read the runs"),
        QStringLiteral("SELECT id FROM runs WHERE status = 'running' ORDER BY id"), {},
        [](const QSqlQuery& q) { return q.value(0).toLongLong(); });
    if (!lastError_.isEmpty())
        return false;
    const QString note = QStringLiteral(
                             "interrupted: still running when the session was reopened at %1; the "
                             "process writing it had stopped, data up to its last commit are kept")
                             .arg(nowText());
    for (qint64 id : ids) {
        QSqlQuery u = query();
        // ended_at is the last moment the run's data are known to have been saved.
        if (!execute(u,
                     QStringLiteral("UPDATE runs SET status = 'interrupted', ended_at = "
                                    "COALESCE(last_write_at, started_at), message = CASE WHEN "
                                    "message = '' THEN ? ELSE message || char(10) || ? END WHERE "
                                    "id = ? AND status = 'running'"),
                     {note, note, id}, QStringLiteral("cannot mark run %1 interrupted").arg(id)))
            return false;
        recovered_.push_back(id);
    }
    return true;
}

QSqlQuery SessionStore::query() const {
    return QSqlQuery(QSqlDatabase::database(connectionName_, false));
}

bool SessionStore::execute(QSqlQuery& q, const QString& sql, const QVariantList& binds,
                           const QString& what) {
    if (!execBound(q, sql, binds))
        return fail(what, q.lastError().text());
    return true;
}

std::optional<qint64> SessionStore::insert(const QString& sql, const QVariantList& binds,
                                           const QString& what) {
    QSqlQuery q = query();
    if (!execute(q, sql, binds, what))
        return std::nullopt;
    return q.lastInsertId().toLongLong();
}

std::optional<qint64> SessionStore::insertOfRun(const char* what, std::optional<qint64> runId,
                                                const QString& sql, const QVariantList& binds) {
    if (!requireWritable(what))
        return std::nullopt;
    if (runId && !run(*runId))
        return std::nullopt;
    return insert(sql, binds, QString::fromUtf8(what));
}

template <typename Row>
std::vector<Row> SessionStore::selectRows(const QString& notOpen, const QString& what,
                                          const QString& select, const QVariantList& binds,
                                          const std::function<Row(const QSqlQuery&)>& row) {
    std::vector<Row> out;
    lastError_.clear();
    if (!requireOpen(notOpen))
        return out;
    QSqlQuery q = query();
    if (!execute(q, select, binds, what))
        return out;
    while (q.next())
        out.push_back(row(q));
    return out;
}

template <typename Row>
std::vector<Row> SessionStore::selectByRun(const char* what, const QString& select,
                                           std::optional<qint64> runId,
                                           const std::function<Row(const QSqlQuery&)>& row) {
    // `select` ends in "WHERE (? OR run_id = ?)": every row, or only those of runId.
    return selectRows<Row>(QStringLiteral("cannot read"),
                           QStringLiteral("cannot read the %1").arg(QLatin1String(what)), select,
                           {runId ? 0 : 1, runId.value_or(0)}, row);
}

std::unique_ptr<SessionWriter> SessionStore::createWriter(const SessionWriterOptions& options) {
    if (!requireWritable("cannot start a writer"))
        return nullptr;
    auto writer = std::make_unique<SessionWriter>(path_, options);
    QString err;
    if (!writer->start(&err)) {
        lastError_ = err;
        return nullptr;
    }
    return writer;
}

// --- channels and calibration

bool SessionStore::setChannel(const ChannelInfo& channel) {
    if (!requireWritable("cannot store the channel"))
        return false;
    const QString what = QStringLiteral("cannot store channel %1").arg(channel.channel);
    if (channel.channel < 1)
        return fail(what, QStringLiteral("channels are numbered from 1"));
    QSqlQuery q = query();
    return execute(q,
                   QStringLiteral("INSERT OR REPLACE INTO channels (channel, label, nm_per_count, "
                                  "volts_per_code, updated_at) VALUES (?, ?, ?, ?, ?)"),
                   {channel.channel, sql::text(channel.label), sql::optional(channel.nmPerCount),
                    sql::optional(channel.voltsPerCode), nowText()},
                   what);
}

std::vector<ChannelInfo> SessionStore::channels() {
    return selectRows<ChannelInfo>(
        QStringLiteral("cannot read"), QStringLiteral("cannot read the channels"),
        QStringLiteral("SELECT channel, label, nm_per_count, volts_per_code, updated_at FROM "
                       "channels ORDER BY channel"),
        {}, channelFrom);
}

std::optional<ChannelInfo> SessionStore::channel(int channel) {
    for (const ChannelInfo& c : channels())
        if (c.channel == channel)
            return c;
    return std::nullopt;
}

std::optional<qint64> SessionStore::addCalibration(const CalibrationRecord& c) {
    if (!requireWritable("cannot store the calibration"))
        return std::nullopt;
    if (c.channel < 1 || c.kind.isEmpty()) {
        fail(QStringLiteral("cannot store the calibration"),
             QStringLiteral("it needs a channel (from 1) and a kind"));
        return std::nullopt;
    }
    return insert(
        QStringLiteral("INSERT INTO calibrations (channel, run_id, kind, values_json, "
                       "created_at) VALUES (?, ?, ?, ?, ?)"),
        {c.channel, sql::optional(c.runId), sql::text(c.kind), sql::jsonText(c.values),
         sql::timeOrNow(c.createdAt)},
        QStringLiteral("cannot store the %1 calibration of channel %2").arg(c.kind).arg(c.channel));
}

std::vector<CalibrationRecord> SessionStore::calibrations(int channel) {
    return selectRows<CalibrationRecord>(
        QStringLiteral("cannot read"), QStringLiteral("cannot read the calibrations"),
        QStringLiteral("SELECT id, channel, run_id, kind, values_json, created_at FROM "
                       "calibrations WHERE (? = 0 OR channel = ?) ORDER BY created_at, id"),
        {channel, channel}, calibrationFrom);
}

std::optional<CalibrationRecord> SessionStore::latestCalibration(int channel, const QString& kind) {
    std::optional<CalibrationRecord> latest;
    for (CalibrationRecord& c : calibrations(channel))
        if (c.kind == kind)
            latest = std::move(c);
    return latest;
}

// --- runs

std::optional<qint64> SessionStore::beginRun(const NewRun& run) {
    if (!requireWritable("cannot start a run"))
        return std::nullopt;
    if (run.type.isEmpty()) {
        fail(QStringLiteral("cannot start a run"), QStringLiteral("the run has no type"));
        return std::nullopt;
    }
    return insert(
        QStringLiteral("INSERT INTO runs (type, parameters_json, status, started_at, "
                       "software_version, device_idn) VALUES (?, ?, 'running', ?, ?, ?)"),
        {sql::text(run.type), sql::jsonText(run.parameters), sql::timeOrNow(run.startedAt),
         sql::text(run.softwareVersion), sql::text(run.deviceIdn)},
        QStringLiteral("cannot start a %1 run").arg(run.type));
}

bool SessionStore::finishRun(qint64 id, RunStatus status, const QString& message) {
    const QString what =
        QStringLiteral("cannot end run %1 as %2").arg(id).arg(runStatusName(status));
    if (!requireWritable("cannot end the run"))
        return false;
    if (status == RunStatus::Running || status == RunStatus::Interrupted)
        return fail(what, QStringLiteral("a run ends completed, cancelled or failed"));
    const auto current = run(id);
    if (!current)
        return false;
    if (current->status != RunStatus::Running)
        return fail(what,
                    QStringLiteral("it is %1, not running").arg(runStatusName(current->status)));
    QSqlQuery q = query();
    return execute(
        q,
        QStringLiteral("UPDATE runs SET status = ?, ended_at = ?, message = ? WHERE id = ? AND "
                       "status = 'running'"),
        {runStatusName(status), nowText(),
         sql::text(message.isEmpty() ? current->message : appendLine(current->message, message)),
         id},
        what);
}

bool SessionStore::setRunResult(qint64 id, const QJsonObject& result) {
    if (!requireWritable("cannot store the run's result"))
        return false;
    QSqlQuery q = query();
    if (!execute(q, QStringLiteral("UPDATE runs SET result_json = ? WHERE id = ?"),
                 {sql::jsonText(result), id},
                 QStringLiteral("cannot store the result of run %1").arg(id)))
        return false;
    if (q.numRowsAffected() != 1)
        return fail(QStringLiteral("no run %1 in the session").arg(id), {});
    return true;
}

bool SessionStore::resumeRun(qint64 id) {
    if (!requireWritable("cannot resume the run"))
        return false;
    const auto current = run(id);
    if (!current)
        return false;
    const QString what = QStringLiteral("cannot resume run %1").arg(id);
    if (current->status != RunStatus::Interrupted)
        return fail(what, QStringLiteral("it is %1; only an interrupted run can be resumed")
                              .arg(runStatusName(current->status)));
    QSqlQuery q = query();
    return execute(
        q,
        QStringLiteral("UPDATE runs SET status = 'running', ended_at = NULL, "
                       "resume_count = resume_count + 1, message = ? WHERE id = ? AND "
                       "status = 'interrupted'"),
        {appendLine(current->message, QStringLiteral("resumed at %1").arg(nowText())), id}, what);
}

std::optional<RunInfo> SessionStore::run(qint64 id) {
    const QString what = QStringLiteral("cannot read run %1").arg(id);
    if (!requireOpen(what))
        return std::nullopt;
    QSqlQuery q = query();
    if (!execute(q, QLatin1String(kSelectRuns) + QStringLiteral(" WHERE id = ?"), {id}, what))
        return std::nullopt;
    if (!q.next()) {
        fail(QStringLiteral("no run %1 in the session").arg(id), {});
        return std::nullopt;
    }
    return runFrom(q);
}

std::vector<RunInfo> SessionStore::runs() {
    return selectRows<RunInfo>(
        QStringLiteral("cannot read"), QStringLiteral("cannot read the runs"),
        QLatin1String(kSelectRuns) + QStringLiteral(" ORDER BY id"), {}, runFrom);
}

// --- samples

bool SessionStore::appendSamples(qint64 runId, const std::vector<SampleRecord>& samples) {
    if (!requireWritable("cannot store samples"))
        return false;
    if (!run(runId))
        return false;
    QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
    QString err;
    if (!execSql(db, QStringLiteral("BEGIN IMMEDIATE"), "cannot start a transaction", &err))
        return fail(QStringLiteral("cannot store samples of run %1").arg(runId), err);
    bool ok = true;
    {
        QSqlQuery q(db);
        ok = q.prepare(QLatin1String(sql::kInsertSample));
        for (std::size_t i = 0; ok && i < samples.size(); ++i) {
            sql::bindSample(q, runId, samples[i]);
            ok = q.exec();
        }
        if (ok) {
            QSqlQuery touch(db);
            ok = execBound(touch, QStringLiteral("UPDATE runs SET last_write_at = ? WHERE id = ?"),
                           {nowText(), runId});
            if (!ok)
                err = touch.lastError().text();
        } else {
            err = q.lastError().text();
        }
    }
    if (ok)
        ok = execSql(db, QStringLiteral("COMMIT"), "cannot commit", &err);
    if (!ok) {
        QString ignored;
        execSql(db, QStringLiteral("ROLLBACK"), "rollback", &ignored);
        return fail(QStringLiteral("cannot store samples of run %1").arg(runId), err);
    }
    return true;
}

qint64 SessionStore::sampleCount(qint64 runId, int channel) {
    if (!requireOpen(QStringLiteral("cannot count samples")))
        return -1;
    QSqlQuery q = query();
    if (!execBound(q,
                   QStringLiteral(
                       "SELECT COUNT(*) FROM samples WHERE run_id = ? AND (? = 0 OR channel = ?)"),
                   {runId, channel, channel}) ||
        !q.next()) {
        fail(QStringLiteral("cannot count the samples of run %1").arg(runId), q.lastError().text());
        return -1;
    }
    return q.value(0).toLongLong();
}

std::vector<ChannelSampleCount> SessionStore::sampleCounts(qint64 runId) {
    return selectRows<ChannelSampleCount>(
        QStringLiteral("cannot count samples"),
        QStringLiteral("cannot count the samples of run %1").arg(runId),
        QStringLiteral("SELECT channel, COUNT(*) FROM samples WHERE run_id = ? GROUP BY channel "
                       "ORDER BY channel"),
        {runId}, [](const QSqlQuery& q) {
            return ChannelSampleCount{q.value(0).toInt(), q.value(1).toLongLong()};
        });
}

bool SessionStore::forEachSample(qint64 runId, int channel,
                                 const std::function<bool(const SampleRecord&)>& visit) {
    if (!requireOpen(QStringLiteral("cannot read samples")))
        return false;
    const QString what = QStringLiteral("cannot read the samples of run %1").arg(runId);
    QSqlQuery q = query();
    q.setForwardOnly(true);  // streams rows instead of caching the whole result
    if (!execute(q,
                 QLatin1String(sql::kSelectSamples) +
                     QStringLiteral(" WHERE run_id = ? AND (? = 0 OR channel = ?) ORDER BY rowid"),
                 {runId, channel, channel}, what))
        return false;
    while (q.next())
        if (!visit(sql::sampleFrom(q)))
            break;
    if (q.lastError().isValid())
        return fail(what, q.lastError().text());
    return true;
}

std::vector<SampleRecord> SessionStore::samples(qint64 runId, int channel) {
    std::vector<SampleRecord> out;
    forEachSample(runId, channel, [&](const SampleRecord& s) {
        out.push_back(s);
        return true;
    });
    return out;
}

// --- models, PID trials, events

std::optional<qint64> SessionStore::addModel(const ModelRecord& m) {
    return insertOfRun(
        "cannot store the model", m.runId,
        QStringLiteral("INSERT INTO models (run_id, channel, label, recommended, "
                       "model_json, created_at) VALUES (?, ?, ?, ?, ?, ?)"),
        {sql::optional(m.runId), sql::optional(m.channel), sql::text(m.label),
         m.recommended ? 1 : 0, sql::jsonText(m.model), sql::timeOrNow(m.createdAt)});
}

std::vector<ModelRecord> SessionStore::models(std::optional<qint64> runId) {
    return selectByRun<ModelRecord>(
        "models",
        QStringLiteral("SELECT id, run_id, channel, label, recommended, model_json, "
                       "created_at FROM models WHERE (? OR run_id = ?) ORDER BY id"),
        runId, [](const QSqlQuery& q) {
            ModelRecord m;
            m.id = q.value(0).toLongLong();
            m.runId = sql::optionalFrom<qint64>(q.value(1));
            m.channel = sql::optionalFrom<int>(q.value(2));
            m.label = q.value(3).toString();
            m.recommended = q.value(4).toInt() != 0;
            m.model = sql::jsonFrom(q.value(5));
            m.createdAt = sql::timeFrom(q.value(6));
            return m;
        });
}

std::optional<qint64> SessionStore::addPidTrial(const PidTrialRecord& t) {
    return insertOfRun("cannot store the PID trial", t.runId,
                       QStringLiteral("INSERT INTO pid_trials (run_id, channel, kp, ki, kd, "
                                      "reference_json, predicted_json, measured_json, "
                                      "created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                       {sql::optional(t.runId), sql::optional(t.channel), t.kp, t.ki, t.kd,
                        sql::jsonText(t.reference), sql::jsonText(t.predicted),
                        sql::jsonText(t.measured), sql::timeOrNow(t.createdAt)});
}

std::vector<PidTrialRecord> SessionStore::pidTrials(std::optional<qint64> runId) {
    return selectByRun<PidTrialRecord>(
        "PID trials",
        QStringLiteral("SELECT id, run_id, channel, kp, ki, kd, reference_json, "
                       "predicted_json, measured_json, created_at FROM pid_trials WHERE "
                       "(? OR run_id = ?) ORDER BY id"),
        runId, [](const QSqlQuery& q) {
            PidTrialRecord t;
            t.id = q.value(0).toLongLong();
            t.runId = sql::optionalFrom<qint64>(q.value(1));
            t.channel = sql::optionalFrom<int>(q.value(2));
            t.kp = q.value(3).toDouble();
            t.ki = q.value(4).toDouble();
            t.kd = q.value(5).toDouble();
            t.reference = sql::jsonFrom(q.value(6));
            t.predicted = sql::jsonFrom(q.value(7));
            t.measured = sql::jsonFrom(q.value(8));
            t.createdAt = sql::timeFrom(q.value(9));
            return t;
        });
}

// --- named positions

std::optional<qint64> SessionStore::savePosition(const PositionRecord& p) {
    const QString what = QStringLiteral("cannot store the position '%1' of manipulator %2")
                             .arg(p.name)
                             .arg(p.manipulator);
    if (!requireWritable("cannot store the position"))
        return std::nullopt;
    if (p.manipulator < 1 || p.manipulator > 4 || p.name.trimmed().isEmpty()) {
        fail(what, QStringLiteral("it needs a manipulator (1..4) and a name"));
        return std::nullopt;
    }
    if (!std::isfinite(p.xNm) || !std::isfinite(p.yNm) || !std::isfinite(p.zNm)) {
        fail(what, QStringLiteral("a coordinate is not a number"));
        return std::nullopt;
    }
    QSqlQuery q = query();
    // An upsert keeps the row's id (and so its place in the list) when a name is saved again.
    if (!execute(
            q,
            QStringLiteral("INSERT INTO positions (manipulator, name, x_nm, y_nm, z_nm, "
                           "updated_at) VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (manipulator, "
                           "name) DO UPDATE SET x_nm = excluded.x_nm, y_nm = excluded.y_nm, "
                           "z_nm = excluded.z_nm, updated_at = excluded.updated_at"),
            {p.manipulator, p.name.trimmed(), p.xNm, p.yNm, p.zNm, sql::timeOrNow(p.updatedAt)},
            what))
        return std::nullopt;
    QSqlQuery id = query();
    if (!execBound(id,
                   QStringLiteral("SELECT id FROM positions WHERE manipulator = ? AND name = ?"),
                   {p.manipulator, p.name.trimmed()}) ||
        !id.next()) {
        fail(what, id.lastError().text());
        return std::nullopt;
    }
    return id.value(0).toLongLong();
}

std::vector<PositionRecord> SessionStore::positions(int manipulator) {
    return selectRows<PositionRecord>(
        QStringLiteral("cannot read the positions"), QStringLiteral("cannot read the positions"),
        QStringLiteral("SELECT id, manipulator, name, x_nm, y_nm, z_nm, updated_at FROM positions "
                       "WHERE (? = 0 OR manipulator = ?) ORDER BY manipulator, id"),
        {manipulator, manipulator}, positionFrom);
}

bool SessionStore::renamePosition(qint64 id, const QString& name) {
    const QString what = QStringLiteral("cannot rename position %1 to '%2'").arg(id).arg(name);
    if (!requireWritable("cannot rename the position"))
        return false;
    if (name.trimmed().isEmpty())
        return fail(what, QStringLiteral("the name is empty"));
    QSqlQuery q = query();
    if (!execBound(q, QStringLiteral("UPDATE positions SET name = ?, updated_at = ? WHERE id = ?"),
                   {name.trimmed(), nowText(), id}))
        return fail(what, q.lastError().text().contains(QLatin1String("UNIQUE"))
                              ? QStringLiteral("the manipulator has a position of that name")
                              : q.lastError().text());
    if (q.numRowsAffected() != 1)
        return fail(what, QStringLiteral("no such position"));
    return true;
}

bool SessionStore::deletePosition(qint64 id) {
    if (!requireWritable("cannot delete the position"))
        return false;
    const QString what = QStringLiteral("cannot delete position %1").arg(id);
    QSqlQuery q = query();
    if (!execute(q, QStringLiteral("DELETE FROM positions WHERE id = ?"), {id}, what))
        return false;
    if (q.numRowsAffected() != 1)
        return fail(what, QStringLiteral("no such position"));
    return true;
}

std::optional<qint64> SessionStore::logEvent(const EventRecord& e) {
    if (!requireWritable("cannot log the event"))
        return std::nullopt;
    if (e.who.isEmpty() || e.what.isEmpty()) {
        fail(QStringLiteral("cannot log the event"), QStringLiteral("an event needs who and what"));
        return std::nullopt;
    }
    return insertOfRun("cannot log the event", e.runId, QLatin1String(sql::kInsertEvent),
                       sql::eventValues(e));
}

std::vector<EventRecord> SessionStore::events(std::optional<qint64> runId) {
    return selectByRun<EventRecord>("events",
                                    QLatin1String(sql::kSelectEvents) +
                                        QStringLiteral(" WHERE (? OR run_id = ?) ORDER BY at, id"),
                                    runId, [](const QSqlQuery& q) { return sql::eventFrom(q); });
}

}  // namespace piezo::store
