#include "models/runs_model.h"

#include "experiment/catalog.h"
#include "ident/estimator.h"
#include "store/session_store.h"

#include <QBrush>
#include <QColor>
#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>

namespace piezo::ui {

void RunsModel::reload(store::SessionStore* store) {
    beginResetModel();
    runs_ = store && store->isOpen() ? store->runs() : std::vector<store::RunInfo>{};
    std::reverse(runs_.begin(), runs_.end());  // newest first
    endResetModel();
}

const store::RunInfo* RunsModel::run(int row) const {
    return row >= 0 && row < static_cast<int>(runs_.size()) ? &runs_[static_cast<std::size_t>(row)]
                                                            : nullptr;
}

int RunsModel::rowOf(qint64 runId) const {
    for (int i = 0; i < static_cast<int>(runs_.size()); ++i)
        if (runs_[static_cast<std::size_t>(i)].id == runId)
            return i;
    return -1;
}

int RunsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(runs_.size());
}

int RunsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString RunsModel::keyResult(const store::RunInfo& run) {
    const QJsonObject& r = run.result;
    if (r.isEmpty())
        return {};
    auto num = [&](const char* key, int prec) {
        return QString::number(r[QLatin1String(key)].toDouble(), 'f', prec);
    };
    if (r[QLatin1String("partial")].toBool())
        return tr("partial: %1 samples").arg(r[QLatin1String("samples")].toInt());
    if (run.type == QLatin1String("init")) {
        const QString zero = tr("zero %1 nm, std %2 nm").arg(num("zero_nm", 2), num("std_nm", 2));
        // A zero taken while the stack still moved (creeping back after a move) is not one.
        if (!r[QLatin1String("drift_warning")].toBool())
            return zero;
        const QString drifting =
            tr("%1; NOT AT REST: drifting %2 nm/s (%3 nm over %4 s)")
                .arg(zero, num("drift_nm_per_s", 2), num("drift_nm", 1), num("duration_s", 1));
        if (r[QLatin1String("rest_after_s")].isDouble())
            return tr("%1: at rest %2 s after the readings began; initialize again after "
                      "that wait")
                .arg(drifting, num("rest_after_s", 1));
        if (r[QLatin1String("still_drifting_nm_per_s")].isDouble())
            return tr("%1: still %2 nm/s at the end of the watch; wait longer and initialize "
                      "again")
                .arg(drifting, num("still_drifting_nm_per_s", 2));
        return tr("%1: initialize again when the stack has settled").arg(drifting);
    }
    if (run.type == QLatin1String("sweep"))
        return tr("slope %1, hysteresis %2%")
            .arg(r[QLatin1String("fit")]
                     .toObject()[QLatin1String("coefficients")]
                     .toArray()
                     .first()
                     .toDouble(),
                 0, 'g', 6)
            .arg(num("hysteresis_percent", 2));
    if (run.type == QLatin1String("step"))
        return tr("gain %1 counts/code, settling %2 s")
            .arg(num("static_gain", 4), num("settling_time_s", 1));
    if (run.type == QLatin1String("verify"))
        return tr("worst error %1% of range").arg(num("max_error_percent_of_range", 3));
    if (run.type == QLatin1String("closed-loop")) {
        const QJsonObject m = r[QLatin1String("measured")].toObject();
        if (m.contains(QLatin1String("settling_time_s")) &&
            !m[QLatin1String("settling_time_s")].isDouble())
            return tr("not settled within the run");
        if (m.contains(QLatin1String("settling_time_s")))
            return tr("settling %1 s (predicted %2 s)")
                .arg(m[QLatin1String("settling_time_s")].toDouble(), 0, 'f', 1)
                .arg(r[QLatin1String("predicted")]
                         .toObject()[QLatin1String("settling_time_s")]
                         .toDouble(),
                     0, 'f', 1);
        return tr("tracking RMS %1%")
            .arg(m[QLatin1String("tracking_rms_percent")].toDouble(), 0, 'f', 2);
    }
    if (run.type == QLatin1String("identify")) {
        const QJsonObject table = r[QLatin1String("table")].toObject();
        const int rec = table[QLatin1String("recommended")].toInt(-1);
        const QJsonObject m = table[QLatin1String("models")].toArray().at(rec).toObject();
        const double fit = m[QLatin1String("fit_percent")].toDouble();
        // Runs stored before R² was kept: from the fit on the same record (exact).
        const QJsonValue r2 = m[QLatin1String("r2_percent")];
        return rec < 0
                   ? tr("no stable model")
                   : tr("recommends %1p%2z%3, fit %4%, R² %5%")
                         .arg(m[QLatin1String("poles")].toInt())
                         .arg(m[QLatin1String("zeros")].toInt())
                         .arg(m[QLatin1String("delay")].toBool() ? QStringLiteral("+d") : QString())
                         .arg(fit, 0, 'f', 2)
                         .arg(r2.isDouble() ? r2.toDouble() : ident::r2PercentFromFit(fit), 0, 'f',
                              2);
    }
    return {};
}

QString RunsModel::kindText(const QString& kind) {
    const experiment::ExperimentSpec* spec = experiment::findExperiment(kind);
    return spec ? spec->title : kind;
}

QString RunsModel::statusText(store::RunStatus status) {
    switch (status) {
        case store::RunStatus::Running:
            return tr("running");
        case store::RunStatus::Completed:
            return tr("completed");
        case store::RunStatus::Cancelled:
            return tr("cancelled");
        case store::RunStatus::Failed:
            return tr("failed");
        case store::RunStatus::Interrupted:
            return tr("interrupted");
    }
    return store::runStatusName(status);
}

QVariant RunsModel::data(const QModelIndex& index, int role) const {
    const store::RunInfo* r = run(index.row());
    if (!r)
        return {};
    if (role == RunIdRole)
        return r->id;
    if (role == KindRole)
        return r->type;
    if (role == ChannelRole)
        return r->parameters[QLatin1String("channel")].toInt();
    if (role == Qt::ForegroundRole && index.column() == Status) {
        switch (r->status) {
            case store::RunStatus::Completed:
                return QBrush(QColor(0x2c, 0x7a, 0x2c));
            case store::RunStatus::Failed:
            case store::RunStatus::Interrupted:
                return QBrush(QColor(0xb7, 0x1c, 0x1c));
            default:
                return QBrush(QColor(0x80, 0x60, 0x00));
        }
    }
    if (role == Qt::ToolTipRole && !r->message.isEmpty())
        return r->message;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
        case Id:
            return r->id;
        case Kind:
            return kindText(r->type);
        case Channel:
            return r->parameters[QLatin1String("channel")].toInt();
        case Status:
            return statusText(r->status) +
                   (r->status == store::RunStatus::Interrupted ? tr(" (crash)") : QString());
        case Started:
            return r->startedAt.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
        case Duration: {
            const QDateTime end = r->endedAt.isValid() ? r->endedAt : r->lastWriteAt;
            if (!end.isValid())
                return QString();
            return tr("%1 s").arg(r->startedAt.msecsTo(end) / 1000.0, 0, 'f', 1);
        }
        case KeyResult:
            return keyResult(*r);
    }
    return {};
}

QVariant RunsModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
        case Id:
            return tr("Run");
        case Kind:
            return tr("Kind");
        case Channel:
            return tr("Channel");
        case Status:
            return tr("Status");
        case Started:
            return tr("Started");
        case Duration:
            return tr("Duration (wall)");
        case KeyResult:
            return tr("Result");
    }
    return {};
}

void RunsFilter::setKind(const QString& kind) {
    kind_ = kind;
    invalidateFilter();
}

void RunsFilter::setChannel(int channel) {
    channel_ = channel;
    invalidateFilter();
}

bool RunsFilter::filterAcceptsRow(int row, const QModelIndex& parent) const {
    const QModelIndex i = sourceModel()->index(row, 0, parent);
    if (!kind_.isEmpty() && i.data(RunsModel::KindRole).toString() != kind_)
        return false;
    return channel_ == 0 || i.data(RunsModel::ChannelRole).toInt() == channel_;
}

}  // namespace piezo::ui
