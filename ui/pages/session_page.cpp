#include "pages/session_page.h"

#include "experiment/catalog.h"
#include "experiment/kinds.h"
#include "models/runs_model.h"
#include "pages/result_view.h"
#include "session/app_session.h"
#include "session/run_figures.h"
#include "store/session_export.h"
#include "store/session_store.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

namespace piezo::ui {

SessionPage::SessionPage(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName(QStringLiteral("page_session"));
    model_ = new RunsModel(this);
    filter_ = new RunsFilter(this);
    filter_->setSourceModel(model_);
    filter_->setSortRole(Qt::DisplayRole);

    auto* layout = new QVBoxLayout(this);
    header_ = new QLabel;
    header_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(header_);
    auto* tools = new QHBoxLayout;
    tools->addWidget(new QLabel(tr("Kind")));
    auto* kindFilter = new QComboBox;
    kindFilter->addItem(tr("all"), QString());
    for (const auto& e : experiment::catalog())
        kindFilter->addItem(e.title, e.kind);
    tools->addWidget(kindFilter);
    tools->addWidget(new QLabel(tr("Channel")));
    auto* channelFilter = new QComboBox;
    channelFilter->addItem(tr("all"), 0);
    for (int c = 1; c <= protocol::kChannelCount; ++c)
        channelFilter->addItem(QStringLiteral("%1 (%2)").arg(c).arg(session::channelName(c)), c);
    tools->addWidget(channelFilter);
    tools->addStretch(1);
    useForVerify_ =
        pushButton(tr("Use for Verify"), {}, tr("Invert this sweep's fit on the Verify page"));
    exportRun_ =
        pushButton(tr("Export run…"), {},
                   tr("The run's samples as CSV (with a .meta.json sidecar) and the run as JSON"));
    tools->addWidget(useForVerify_);
    tools->addWidget(exportRun_);
    layout->addLayout(tools);

    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("runsTable"));
    table_->setModel(filter_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setSortingEnabled(false);
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);
    auto* details = new QSplitter(Qt::Horizontal);
    parameters_ = new QPlainTextEdit;
    parameters_->setReadOnly(true);
    parameters_->setObjectName(QStringLiteral("runParameters"));
    QFont mono(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::Monospace);
    mono.setPointSizeF(parameters_->font().pointSizeF() * 0.9);
    parameters_->setFont(mono);
    result_ = new ResultView;
    details->addWidget(parameters_);
    details->addWidget(result_);
    details->setStretchFactor(1, 3);
    auto* split = splitPair(Qt::Vertical, table_, details, 2, 3);
    table_->setMinimumHeight(140);
    layout->addWidget(split, 1);

    connect(kindFilter, &QComboBox::currentIndexChanged, this,
            [this, kindFilter] { filter_->setKind(kindFilter->currentData().toString()); });
    connect(channelFilter, &QComboBox::currentIndexChanged, this,
            [this, channelFilter] { filter_->setChannel(channelFilter->currentData().toInt()); });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &SessionPage::showSelected);
    connect(&session_, &session::AppSession::runsChanged, this, &SessionPage::reload);
    connect(useForVerify_, &QPushButton::clicked, this, [this] {
        if (selectedRun() >= 0)
            Q_EMIT useSweepForVerify(selectedRun());
    });
    connect(exportRun_, &QPushButton::clicked, this, [this] {
        if (selectedRun() >= 0)
            exportRunWithDialog(selectedRun());
    });
    reload();
}

void SessionPage::reload() {
    const qint64 keep = selectedRun();
    model_->reload(session_.store());
    header_->setText(session_.store()
                         ? tr("Session <b>%1</b> — %2 runs")
                               .arg(QFileInfo(session_.sessionPath()).fileName().toHtmlEscaped())
                               .arg(model_->rowCount())
                         : tr("No session open"));
    table_->resizeColumnsToContents();
    if (keep >= 0)
        selectRun(keep);
    else
        showSelected();
}

qint64 SessionPage::selectedRun() const {
    const QModelIndex i = table_->currentIndex();
    return i.isValid() ? i.data(RunsModel::RunIdRole).toLongLong() : -1;
}

void SessionPage::selectRun(qint64 runId) {
    const int row = model_->rowOf(runId);
    if (row < 0)
        return;
    const QModelIndex i = filter_->mapFromSource(model_->index(row, 0));
    if (i.isValid())
        table_->setCurrentIndex(i);
    showSelected();
}

void SessionPage::showSelected() {
    const QModelIndex i = table_->currentIndex();
    const store::RunInfo* run = i.isValid() ? model_->run(filter_->mapToSource(i).row()) : nullptr;
    useForVerify_->setEnabled(run && experiment::isKind(run->type, experiment::Kind::Sweep) &&
                              run->status == store::RunStatus::Completed);
    exportRun_->setEnabled(run != nullptr);
    if (!run) {
        parameters_->clear();
        result_->clear(tr("Select a run to see it."));
        return;
    }
    QString text = tr("run %1: %2, %3\nstarted %4\ndevice %5\nsoftware %6\n")
                       .arg(run->id)
                       .arg(RunsModel::kindText(run->type), RunsModel::statusText(run->status))
                       .arg(run->startedAt.toLocalTime().toString(Qt::ISODate), run->deviceIdn,
                            run->softwareVersion);
    if (!run->message.isEmpty())
        text += tr("message: %1\n").arg(run->message);
    if (run->status == store::RunStatus::Interrupted)
        text +=
            tr("INTERRUPTED: the program or the machine stopped during this run; its data up to "
               "then is kept.\n");
    text += tr("\nparameters\n") +
            QString::fromUtf8(QJsonDocument(run->parameters).toJson(QJsonDocument::Indented));
    parameters_->setPlainText(text);
    if (run->result.isEmpty())
        result_->clear(tr("No result stored (%1); %2 samples.")
                           .arg(RunsModel::statusText(run->status))
                           .arg(session_.store()->samples(run->id).size()));
    else
        result_->show(session::RunFigures::ofStoredRun(*session_.store(), *run));
}

void SessionPage::exportRunWithDialog(qint64 id) {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export run %1").arg(id),
        QFileInfo(session_.sessionPath()).absolutePath() + QStringLiteral("/run-%1.csv").arg(id),
        tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    QStringList written;
    QString error;
    Q_EMIT message(exportRun(id, path, &written, &error)
                       ? tr("exported %1").arg(written.join(QStringLiteral(", ")))
                       : error);
}

bool SessionPage::exportRun(qint64 runId, const QString& csvPath, QStringList* written,
                            QString* error) {
    auto* store = session_.store();
    if (!store) {
        if (error)
            *error = tr("no session is open");
        return false;
    }
    if (!store::exportRunCsv(*store, runId, csvPath, 0, written, error))
        return false;
    const QString json = QFileInfo(csvPath).path() + QLatin1Char('/') +
                         QFileInfo(csvPath).completeBaseName() + QStringLiteral(".json");
    if (!store::exportRunJson(*store, runId, json, error))
        return false;
    if (written)
        written->append(json);
    return true;
}

}  // namespace piezo::ui
