#include "pages/tuning/trials_view.h"

#include "session/servo_design.h"
#include "store/session_store.h"
#include "widgets/page_parts.h"

#include <QHeaderView>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

namespace piezo::ui {

TrialsView::TrialsView(QWidget* parent) : QWidget(parent) {
    const QStringList columns = session::trialColumns();
    model_ = new QStandardItemModel(0, static_cast<int>(columns.size()), this);
    model_->setHorizontalHeaderLabels(columns);
    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("trialsTable"));
    table_->setAccessibleName(tr("PID trials of the channel"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 2);
    table_->setMinimumHeight(60);
    table_->horizontalHeader()->setStretchLastSection(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_, 1);
    auto* back = pushButton(tr("&Back to this trial"), {},
                            tr("Put the selected trial's gains in the fields"));
    layout->addWidget(back);
    connect(back, &QPushButton::clicked, this, [this] {
        const auto rows = table_->selectionModel()->selectedRows();
        if (rows.isEmpty())
            return;
        const QStandardItem* item = model_->item(rows.front().row(), 0);
        Q_EMIT designChosen(item->data(Qt::UserRole + 1).value<control::PidGains>(),
                            item->data(Qt::UserRole + 2).value<control::ReferenceFilter>());
    });
}

void TrialsView::reload(store::SessionStore* store, int channel) {
    model_->removeRows(0, model_->rowCount());
    if (!store)
        return;
    for (const store::PidTrialRecord& t : session::channelTrials(store->pidTrials(), channel)) {
        const session::ServoDesign design = session::trialDesign(t);
        QList<QStandardItem*> row;
        for (const QString& cell : session::trialRow(t))
            row << new QStandardItem(cell);
        row.front()->setData(QVariant::fromValue(design.gains), Qt::UserRole + 1);
        row.front()->setData(QVariant::fromValue(design.reference), Qt::UserRole + 2);
        model_->appendRow(row);
    }
    table_->resizeColumnsToContents();
}

}  // namespace piezo::ui
