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
    model_ = new QStandardItemModel(0, 7, this);
    model_->setHorizontalHeaderLabels({tr("Trial"), tr("Kind"), tr("Kp"), tr("Ki"), tr("Kd"),
                                       tr("Settling pred."), tr("Settling meas.")});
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
    auto number = [](const QJsonObject& o, const char* key) {
        const QJsonValue v = o[QLatin1String(key)];
        return v.isDouble() ? QString::number(v.toDouble(), 'f', 1) : QStringLiteral("—");
    };
    for (const store::PidTrialRecord& t : store->pidTrials()) {
        if (t.channel && *t.channel != channel)
            continue;
        const session::ServoDesign design = session::trialDesign(t);
        const bool run = t.runId.has_value();
        QList<QStandardItem*> row{
            new QStandardItem(QString::number(t.id)),
            new QStandardItem(run ? tr("step run %1").arg(*t.runId) : tr("applied")),
            new QStandardItem(QString::number(t.kp, 'g', 5)),
            new QStandardItem(QString::number(t.ki, 'g', 5)),
            new QStandardItem(QString::number(t.kd, 'g', 5)),
            new QStandardItem(number(t.predicted, "settling_time_s")),
            new QStandardItem(run ? number(t.measured, "settling_time_s") : QString())};
        row.front()->setData(QVariant::fromValue(design.gains), Qt::UserRole + 1);
        row.front()->setData(QVariant::fromValue(design.reference), Qt::UserRole + 2);
        model_->insertRow(0, row);  // newest first
    }
    table_->resizeColumnsToContents();
}

}  // namespace piezo::ui
