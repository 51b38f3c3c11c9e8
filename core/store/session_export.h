#pragma once
// Export of a session database to files other tools read (docs/data.md, "Export"):
//   - samples: CSV (RFC 4180: CRLF line ends, a header row with units, one file per channel)
//     whose numbers are the shortest text that reads back as exactly the stored double, with
//     a JSON sidecar FILE.meta.json (run parameters, device *IDN?, software version, the
//     channel's calibration);
//   - a run, its models and PID trials: one JSON document;
//   - a whole session: a folder of those files plus session.json.
// Every function that writes returns false and one line in *error ("PATH: cannot be
// written (reason)", "no run 7 in the session") and never leaves half a file behind.
#include "store/session_store.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace piezo::store {

// The CSV header: column names carry their units.
inline constexpr const char* kSampleCsvHeader =
    "t_s,volts_V,dac_code,counts,position_nm,setpoint_nm,mode";

// The shortest decimal text that parses back to exactly `v` (std::to_chars); empty for NaN
// and infinities, which the database holds as NULL.
QByteArray formatDouble(double v);
// One CSV row (without the line end) in kSampleCsvHeader's order; absent values are empty.
QByteArray sampleCsvRow(const SampleRecord& s);

// JSON objects of the records, with snake_case keys and ISO 8601 UTC times.
QJsonObject runToJson(const RunInfo& run);
QJsonObject channelToJson(const ChannelInfo& channel);
QJsonObject calibrationToJson(const CalibrationRecord& calibration);
QJsonObject modelToJson(const ModelRecord& model);
QJsonObject pidTrialToJson(const PidTrialRecord& trial);
QJsonObject eventToJson(const EventRecord& event);

// The CSV of one run. With one channel written (the run has samples of one channel only,
// or `channel` chooses one) the file is csvPath; with several, csvPath's stem gets
// "-chN" per channel (run.csv -> run-ch1.csv, run-ch2.csv). Each CSV has its sidecar
// STEM.meta.json. `channel` 0 means every channel with samples. *written receives every
// file written, in order.
bool exportRunCsv(SessionStore& store, qint64 runId, const QString& csvPath, int channel,
                  QStringList* written, QString* error);
// {"format": "piezodesk-run", "run", "samples": [{"channel", "count"}], "calibrations",
// "models", "pid_trials", "events", "exported_at", "exported_by"}.
std::optional<QJsonObject> runDocument(SessionStore& store, qint64 runId, QString* error);
bool exportRunJson(SessionStore& store, qint64 runId, const QString& jsonPath, QString* error);
// folder/session.json, and per run folder/run-ID.json and folder/run-ID-chN.csv with
// their .meta.json sidecars. The folder is created when missing.
bool exportSession(SessionStore& store, const QString& folder, QStringList* written,
                   QString* error);

}  // namespace piezo::store
