#include "models/runs_model.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "ident/estimator.h"
#include "store/session_store.h"

#include <QBrush>
#include <QColor>
#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <iterator>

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
    return experiment::runSummary(run);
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
    // In the order of Column.
    static const char* const kTitles[] = {QT_TR_NOOP("Run"),     QT_TR_NOOP("Kind"),
                                          QT_TR_NOOP("Channel"), QT_TR_NOOP("Status"),
                                          QT_TR_NOOP("Started"), QT_TR_NOOP("Duration (wall)"),
                                          QT_TR_NOOP("Result")};
    static_assert(std::size(kTitles) == ColumnCount);
    if (o != Qt::Horizontal || role != Qt::DisplayRole || section < 0 || section >= ColumnCount)
        return {};
    return tr(kTitles[section]);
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
