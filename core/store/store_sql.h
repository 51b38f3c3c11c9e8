#pragma once
// Internal to core/store: the SQL text and the row <-> record conversions shared by
// SessionStore (the owner's connection) and SessionWriter (its own thread's connection),
// so both write exactly the same columns.
#include "store/records.h"

#include <QJsonDocument>
#include <QSqlQuery>
#include <QVariant>

namespace piezo::store::sql {

inline constexpr const char* kInsertSample =
    "INSERT INTO samples (run_id, channel, t, volts, dac_code, counts, position_nm, "
    "setpoint_nm, mode) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)";
inline constexpr const char* kSelectSamples =
    "SELECT channel, t, volts, dac_code, counts, position_nm, setpoint_nm, mode FROM samples";
inline constexpr const char* kInsertEvent =
    "INSERT INTO events (at, run_id, channel, who, what, value, detail_json) VALUES (?, ?, ?, "
    "?, ?, ?, ?)";
inline constexpr const char* kSelectEvents =
    "SELECT id, at, run_id, channel, who, what, value, detail_json FROM events";

// Timestamps are ISO 8601 UTC with milliseconds: sortable as text, readable in sqlite3.
inline QString timeText(const QDateTime& t) {
    return t.toUTC().toString(Qt::ISODateWithMs);
}
// The time, or now when it is not set.
inline QString timeOrNow(const QDateTime& t) {
    return timeText(t.isValid() ? t : QDateTime::currentDateTimeUtc());
}
inline QDateTime timeFrom(const QVariant& v) {
    if (v.isNull())
        return {};
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    t.setTimeSpec(Qt::UTC);
    return t;
}
inline QString jsonText(const QJsonObject& o) {
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}
inline QJsonObject jsonFrom(const QVariant& v) {
    return QJsonDocument::fromJson(v.toString().toUtf8()).object();
}
// Text for a NOT NULL column: QtSql binds a null QString as NULL, '' is what is meant.
inline QString text(const QString& s) {
    return s.isNull() ? QStringLiteral("") : s;
}
// A typed NULL when absent, so the driver binds NULL rather than a default value.
template <typename T>
QVariant optional(const std::optional<T>& v) {
    return v ? QVariant::fromValue(*v) : QVariant(QMetaType::fromType<T>());
}
template <typename T>
std::optional<T> optionalFrom(const QVariant& v) {
    if (v.isNull())
        return std::nullopt;
    return v.value<T>();
}

inline void bindSample(QSqlQuery& q, qint64 runId, const SampleRecord& s) {
    q.bindValue(0, runId);
    q.bindValue(1, s.channel);
    q.bindValue(2, s.t);
    q.bindValue(3, optional(s.volts));
    q.bindValue(4, optional(s.dacCode));
    q.bindValue(5, optional(s.counts));
    q.bindValue(6, optional(s.positionNm));
    q.bindValue(7, optional(s.setpointNm));
    q.bindValue(8, static_cast<int>(s.mode));
}
// Reads a row of kSelectSamples.
inline SampleRecord sampleFrom(const QSqlQuery& q) {
    SampleRecord s;
    s.channel = q.value(0).toInt();
    s.t = q.value(1).toDouble();
    s.volts = optionalFrom<double>(q.value(2));
    s.dacCode = optionalFrom<std::int32_t>(q.value(3));
    s.counts = optionalFrom<std::int32_t>(q.value(4));
    s.positionNm = optionalFrom<double>(q.value(5));
    s.setpointNm = optionalFrom<double>(q.value(6));
    s.mode = q.value(7).toInt() == 1 ? SampleMode::ClosedLoop : SampleMode::OpenLoop;
    return s;
}

// The values of a row of kInsertEvent, in its column order.
inline QVariantList eventValues(const EventRecord& e) {
    return {timeOrNow(e.at), optional(e.runId), optional(e.channel), text(e.who),
            text(e.what),    optional(e.value), jsonText(e.detail)};
}
inline void bindEvent(QSqlQuery& q, const EventRecord& e) {
    const QVariantList values = eventValues(e);
    for (int i = 0; i < values.size(); ++i)
        q.bindValue(i, values[i]);
}
// Reads a row of kSelectEvents.
inline EventRecord eventFrom(const QSqlQuery& q) {
    EventRecord e;
    e.id = q.value(0).toLongLong();
    e.at = timeFrom(q.value(1));
    e.runId = optionalFrom<qint64>(q.value(2));
    e.channel = optionalFrom<int>(q.value(3));
    e.who = q.value(4).toString();
    e.what = q.value(5).toString();
    e.value = optionalFrom<double>(q.value(6));
    e.detail = jsonFrom(q.value(7));
    return e;
}

}  // namespace piezo::store::sql
