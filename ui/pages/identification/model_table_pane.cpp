#include "pages/identification/model_table_pane.h"

#include "ident/table_io.h"
#include "models/model_table_model.h"
#include "widgets/page_parts.h"
#include "widgets/rich_text_delegate.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSaveFile>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <iterator>

namespace piezo::ui {

ModelTablePane::ModelTablePane(QWidget* parent) : QWidget(parent) {
    auto* tl = new QVBoxLayout(this);
    tl->setContentsMargins(0, 0, 0, 0);
    model_ = new ModelTableModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(ModelTableModel::SortRole);
    view_ = new QTableView;
    view_->setObjectName(QStringLiteral("modelTable"));
    view_->setAccessibleName(tr("Identified models"));
    view_->setModel(proxy_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(ModelTableModel::Index, Qt::AscendingOrder);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setItemDelegateForColumn(ModelTableModel::Model,
                                    new RichTextDelegate(ModelTableModel::HtmlRole, view_));
    // The validation columns appear with a table that has a validation record.
    view_->setColumnHidden(ModelTableModel::ValidationFit, true);
    view_->setColumnHidden(ModelTableModel::ValidationR2, true);
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 8);
    view_->horizontalHeader()->setStretchLastSection(false);
    // The figures an operator compares (fit, R², the gain) before the formula, which is
    // long and keeps its whole text in the tooltip, so that they stay in view on a laptop's
    // screen; the criteria last. The copy and the export keep TABLE I's order.
    using C = ModelTableModel::Column;
    static constexpr C kOrder[] = {
        C::Index,  C::Structure, C::Fit,   C::R2,  C::ValidationFit, C::ValidationR2, C::DcGain,
        C::Stable, C::Delay,     C::Model, C::Mse, C::Fpe,           C::Aic,          C::Bic};
    static_assert(std::size(kOrder) == ModelTableModel::ColumnCount);
    for (int visual = 0; visual < ModelTableModel::ColumnCount; ++visual)
        view_->horizontalHeader()->moveSection(
            view_->horizontalHeader()->visualIndex(kOrder[visual]), visual);
    view_->setWordWrap(false);
    tl->addWidget(view_, 1);
    auto* under = new QHBoxLayout;
    recommendation_ = new QLabel;
    recommendation_->setObjectName(QStringLiteral("recommendation"));
    recommendation_->setWordWrap(true);
    recommendation_->setMaximumHeight(recommendation_->fontMetrics().height() * 3 + 4);
    tl->addWidget(recommendation_);
    under->addStretch(1);
    copy_ = new QPushButton(tr("Cop&y"));
    auto* copyMenu = new QMenu(copy_);
    copyMenu->addAction(tr("As text (TABLE I layout)"), this, [this] { copyTable(false); });
    copyMenu->addAction(tr("As CSV"), this, [this] { copyTable(true); });
    copy_->setMenu(copyMenu);
    export_ = pushButton(tr("E&xport…"), {},
                         tr("The table as CSV or as JSON in piezoctl identify's schema"));
    use_ = pushButton(tr("&Use for control"), QStringLiteral("useForControl"),
                      tr("Make the selected (else the recommended) model the channel's active "
                         "model and open the tuning page"));
    under->addWidget(copy_);
    under->addWidget(export_);
    under->addWidget(use_);
    tl->addLayout(under);
    connect(use_, &QPushButton::clicked, this, &ModelTablePane::useClicked);
    connect(export_, &QPushButton::clicked, this, &ModelTablePane::exportTable);
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &ModelTablePane::selectionChanged);
}

void ModelTablePane::setTable(const ident::ModelTable& table) {
    model_->setTable(table);
    view_->resizeColumnsToContents();
    view_->setColumnHidden(ModelTableModel::ValidationFit, table.validation.empty());
    view_->setColumnHidden(ModelTableModel::ValidationR2, table.validation.empty());
    view_->setColumnWidth(ModelTableModel::Model,
                          std::min(view_->columnWidth(ModelTableModel::Model), 280));
    if (table.recommended >= 0) {
        const auto& m = table.models[static_cast<std::size_t>(table.recommended)];
        recommendation_->setText(tr("<b>Recommended: %1</b> (fit %2%, R² %3%) — %4")
                                     .arg(QString::fromStdString(m.structure.label()))
                                     .arg(ident::percentQText(m.figures.fitPercent),
                                          ident::percentQText(m.figures.r2Percent))
                                     .arg(QString::fromStdString(table.reason).toHtmlEscaped()));
        recommendation_->setToolTip(QString::fromStdString(table.reason));
        const QModelIndex src = model_->index(table.recommended, 0);
        view_->selectRow(proxy_->mapFromSource(src).row());
    } else {
        recommendation_->setText(
            tr("<b>No recommendation</b>: %1").arg(QString::fromStdString(table.reason)));
    }
}

void ModelTablePane::clear() {
    model_->clear();
    view_->setColumnHidden(ModelTableModel::ValidationFit, true);
    view_->setColumnHidden(ModelTableModel::ValidationR2, true);
    recommendation_->clear();
}

const ident::ModelTable& ModelTablePane::table() const {
    return model_->table();
}

bool ModelTablePane::empty() const {
    return model_->empty();
}

std::vector<int> ModelTablePane::selectedModels() const {
    std::vector<int> rows;
    for (const QModelIndex& i : view_->selectionModel()->selectedRows())
        rows.push_back(proxy_->mapToSource(i).row());
    std::sort(rows.begin(), rows.end());
    return rows;
}

int ModelTablePane::chosenModel() const {
    const auto rows = view_->selectionModel()->selectedRows();
    if (!rows.isEmpty())
        return proxy_->mapToSource(rows.front()).row();
    return model_->table().recommended;
}

void ModelTablePane::updateButtons(bool busy) {
    const bool table = !model_->empty();
    use_->setEnabled(!busy && table && chosenModel() >= 0);
    copy_->setEnabled(table);
    export_->setEnabled(table);
}

void ModelTablePane::copyTable(bool csv) {
    if (model_->empty())
        return;
    const std::string text =
        csv ? ident::tableToCsv(model_->table()) : ident::tableToText(model_->table());
    QApplication::clipboard()->setText(QString::fromStdString(text));
    Q_EMIT message(csv ? tr("The table is on the clipboard as CSV")
                       : tr("The table is on the clipboard as text"));
}

void ModelTablePane::exportTable() {
    if (model_->empty())
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the identification table"), QStringLiteral("table-i.json"),
        tr("JSON (piezoctl identify schema) (*.json);;CSV (*.csv)"));
    if (path.isEmpty())
        return;
    const bool csv = path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive);
    const QByteArray bytes = csv ? QByteArray::fromStdString(ident::tableToCsv(model_->table()))
                                 : ident::tableToJsonText(model_->table());
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return Q_EMIT failed(tr("%1: %2").arg(path, f.errorString()));
    Q_EMIT message(tr("The table was written to %1").arg(path));
}

}  // namespace piezo::ui
