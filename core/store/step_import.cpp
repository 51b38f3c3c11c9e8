#include "store/step_import.h"

#include "data/csv.h"
#include "protocol/contract.h"

#include <QFileInfo>
#include <QJsonObject>
#include <QLocale>

#include <cmath>
#include <limits>

namespace piezo::store {

namespace {

// The shortest text that is exactly the value read, so the message quotes the file.
QString number(double v) {
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

bool isWhole(double v, double lo, double hi) {
    return v == std::floor(v) && v >= lo && v <= hi;
}

}  // namespace

std::optional<qint64> importStepCsv(SessionStore& store, const QString& csvPath,
                                    const StepImportOptions& given, QString* error) {
    StepImportOptions options = given;  // the columns and units as found
    QString dummy;
    QString& err = error ? *error : dummy;
    const bool timeColumn = !options.ts;
    if (options.ts && !(*options.ts > 0.0 && std::isfinite(*options.ts))) {
        err = csvPath + QStringLiteral(": the sample time %1 s is not a positive number")
                            .arg(number(*options.ts));
        return std::nullopt;
    }
    auto exported = [&](const char* name) {
        return options.readExport ? std::vector<std::string>{name} : std::vector<std::string>{};
    };
    std::vector<data::ColumnRequest> request{
        {options.tColumn.toStdString(), timeColumn, exported(data::kExportTimeColumn)},
        {options.uColumn.toStdString(), true, exported(data::kExportCodeColumn)},
        {options.yColumn.toStdString(), true, exported(data::kExportCountsColumn)}};
    std::string csvError;
    const auto csv = data::readCsvColumns(csvPath.toStdString(), request, &csvError);
    if (!csv) {
        err = QString::fromStdString(csvError);
        return std::nullopt;
    }
    // A PiezoDesk export read under the default names: its columns, in codes and counts.
    if (timeColumn)
        options.tColumn = QString::fromStdString(csv->names[0]);
    if (csv->names[1] != options.uColumn.toStdString()) {
        options.uColumn = QString::fromStdString(csv->names[1]);
        options.input = StepImportOptions::Input::DacCode;
    }
    if (csv->names[2] != options.yColumn.toStdString()) {
        options.yColumn = QString::fromStdString(csv->names[2]);
        options.output = StepImportOptions::Output::Counts;
    }
    const std::vector<double>& u = csv->values[1];
    const std::vector<double>& y = csv->values[2];
    const std::size_t n = u.size();
    if (n < 2) {
        err = csvPath + QStringLiteral(": %1 data rows; a step test needs at least 2").arg(n);
        return std::nullopt;
    }
    auto where = [&](std::size_t row, const QString& column) {
        return QStringLiteral("%1:%2: column '%3'").arg(csvPath).arg(csv->lines[row]).arg(column);
    };
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) {
        t[k] = timeColumn ? csv->values[0][k] : static_cast<double>(k) * *options.ts;
        if (timeColumn && k > 0 && !(t[k] > t[k - 1])) {
            err = where(k, options.tColumn) +
                  QStringLiteral(
                      ": time %1 is not after the previous row's %2 (time must "
                      "increase)")
                      .arg(number(t[k]), number(t[k - 1]));
            return std::nullopt;
        }
    }

    std::optional<double> nmPerCount;
    if (const auto channel = store.channel(options.channel))
        nmPerCount = channel->nmPerCount;
    constexpr double kInt32Max = std::numeric_limits<std::int32_t>::max();
    std::vector<SampleRecord> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        SampleRecord& s = samples[k];
        s.channel = options.channel;
        s.t = t[k];
        if (options.input == StepImportOptions::Input::DacCode) {
            if (!isWhole(u[k], 0, protocol::kDacMax)) {
                err = where(k, options.uColumn) +
                      QStringLiteral(": %1 is not a DAC code (a whole number 0 to %2)")
                          .arg(number(u[k]))
                          .arg(protocol::kDacMax);
                return std::nullopt;
            }
            s.dacCode = static_cast<std::int32_t>(u[k]);
            s.volts = protocol::codeToVolts(*s.dacCode);
        } else {
            s.volts = u[k];
        }
        if (options.output == StepImportOptions::Output::Counts) {
            if (!isWhole(y[k], -kInt32Max, kInt32Max)) {
                err = where(k, options.yColumn) +
                      QStringLiteral(": %1 is not a sensor reading (a whole number of counts)")
                          .arg(number(y[k]));
                return std::nullopt;
            }
            s.counts = static_cast<std::int32_t>(y[k]);
            if (nmPerCount)
                s.positionNm = *s.counts * *nmPerCount;
        } else {
            s.positionNm = y[k];
        }
    }

    QJsonObject columns{{QStringLiteral("u"), options.uColumn},
                        {QStringLiteral("y"), options.yColumn}};
    if (timeColumn)
        columns.insert(QStringLiteral("t"), options.tColumn);
    QJsonObject parameters{
        {QStringLiteral("source"), QFileInfo(csvPath).absoluteFilePath()},
        {QStringLiteral("columns"), columns},
        {QStringLiteral("channel"), options.channel},
        {QStringLiteral("rows"), static_cast<qint64>(n)},
        {QStringLiteral("input_unit"), options.input == StepImportOptions::Input::DacCode
                                           ? QStringLiteral("dac_code")
                                           : QStringLiteral("V")},
        {QStringLiteral("output_unit"), options.output == StepImportOptions::Output::Counts
                                            ? QStringLiteral("counts")
                                            : QStringLiteral("nm")},
    };
    if (options.ts)
        parameters.insert(QStringLiteral("ts"), *options.ts);
    NewRun run;
    run.type = options.type;
    run.parameters = parameters;
    run.deviceIdn = options.deviceIdn;
    // What a recorded step's result says of its record, so that the run reads as one
    // (experiment::stepRecord takes the last `samples`; the Identify page lists it).
    const QJsonObject result{{QStringLiteral("samples"), static_cast<qint64>(n)},
                             {QStringLiteral("imported"), true}};
    const auto id = store.beginRun(run);
    if (!id || !store.appendSamples(*id, samples) || !store.setRunResult(*id, result) ||
        !store.finishRun(*id, RunStatus::Completed,
                         QStringLiteral("imported from %1").arg(QFileInfo(csvPath).fileName()))) {
        err = store.lastError();
        // A half-imported run must not look like data: mark it failed if it was created.
        if (id)
            store.finishRun(*id, RunStatus::Failed, QStringLiteral("import failed: ") + err);
        return std::nullopt;
    }
    return id;
}

}  // namespace piezo::store
