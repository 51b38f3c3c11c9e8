#pragma once
// The session's runs as a table, newest first: id, kind, channel, status, started,
// duration and the key figure of the result; with a proxy that filters by kind and channel.
#include "store/records.h"

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <vector>

namespace piezo::store {
class SessionStore;
}

namespace piezo::ui {

class RunsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Id, Kind, Channel, Status, Started, Duration, KeyResult, ColumnCount };
    enum Role { RunIdRole = Qt::UserRole + 1, KindRole, ChannelRole };

    explicit RunsModel(QObject* parent = nullptr) : QAbstractTableModel(parent) {}
    /// Reads every run of the store again (null: none).
    void reload(store::SessionStore* store);
    const store::RunInfo* run(int row) const;
    int rowOf(qint64 runId) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

    /// The one figure an operator looks for first in a run's result.
    static QString keyResult(const store::RunInfo& run);
    /// A run's kind and status in the window's language (the stored names are keys).
    static QString kindText(const QString& kind);
    static QString statusText(store::RunStatus status);

private:
    std::vector<store::RunInfo> runs_;
};

class RunsFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setKind(const QString& kind);  ///< empty: all
    void setChannel(int channel);       ///< 0: all

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override;

private:
    QString kind_;
    int channel_ = 0;
};

}  // namespace piezo::ui
