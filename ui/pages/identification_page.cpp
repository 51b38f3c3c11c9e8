#include "pages/identification_page.h"

#include "data/background.h"
#include "data/stall_monitor.h"
#include "models/model_table_model.h"
#include "pages/identification/model_plots.h"
#include "pages/identification/model_table_pane.h"
#include "pages/identification/record_source.h"
#include "pages/identification/structure_box.h"
#include "session/app_session.h"
#include "widgets/page_parts.h"

#include <QApplication>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>

namespace piezo::ui {

IdentificationPage::IdentificationPage(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session), stall_(std::make_unique<data::StallMonitor>(5)) {
    setAcceptDrops(true);
    buildUi();
    source_->reload();
}

IdentificationPage::~IdentificationPage() {
    if (running_)
        *running_ = true;
}

void IdentificationPage::buildUi() {
    auto* left = new QWidget;
    auto* ll = new QVBoxLayout(left);
    ll->setContentsMargins(0, 0, 0, 0);
    auto* title = new QLabel(tr("<b>Identification</b> — TABLE I of the paper (section III-B)"));
    title->setWordWrap(true);
    ll->addWidget(title);
    source_ = new RecordSource(session_);
    ll->addWidget(source_);
    structures_ = new StructureBox;
    ll->addWidget(structures_);
    auto* buttons = new QHBoxLayout;
    identify_ = pushButton(tr("I&dentify"), QStringLiteral("identifyButton"),
                           tr("Fit every structure to the selected range (Ctrl+R)"),
                           QKeySequence(Qt::CTRL | Qt::Key_R));
    cancel_ = pushButton(tr("Cancel"), QStringLiteral("identifyCancel"),
                         tr("Stop the fit; the table shown stays (Ctrl+.)"),
                         QKeySequence(Qt::CTRL | Qt::Key_Period));
    buttons->addWidget(identify_);
    buttons->addWidget(cancel_);
    ll->addLayout(buttons);
    progress_ = new QProgressBar;
    progress_->setObjectName(QStringLiteral("identProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("nothing fitted yet"));  // not "0 / 1 structures"
    ll->addWidget(progress_);
    message_ = piezo::ui::messageLabel(QStringLiteral("identMessage"));
    ll->addWidget(message_);
    ll->addStretch(1);

    // Right: the table over the plots.
    table_ = new ModelTablePane;
    plots_ = new ModelPlots;
    auto* right = splitPair(Qt::Vertical, table_, plots_, 1, 1);
    right->setSizes({300, 240});
    right->setChildrenCollapsible(false);
    auto* hl = new QHBoxLayout(this);
    hl->setContentsMargins(4, 4, 4, 4);
    hl->addWidget(controlColumn(left, 316));
    hl->addWidget(right, 1);

    connect(source_, &RecordSource::message, this, &IdentificationPage::setMessage);
    connect(source_, &RecordSource::recordChanged, this, &IdentificationPage::onRecordChanged);
    connect(source_, &RecordSource::selectionChanged, this, [this] {
        plots_->showRange(source_->selectionStart(), source_->selectionEnd(), source_->partial());
        updateButtons();
    });
    connect(plots_, &ModelPlots::rangePicked, source_, &RecordSource::selectRange);
    connect(identify_, &QPushButton::clicked, this, &IdentificationPage::identify);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (running_) {
            *running_ = true;
            setMessage(tr("cancelling…"), false);
        }
    });
    connect(table_, &ModelTablePane::useClicked, this, &IdentificationPage::useForControlClicked);
    connect(table_, &ModelTablePane::selectionChanged, this, &IdentificationPage::updateOverlays);
    connect(table_, &ModelTablePane::message, this, &IdentificationPage::message);
    connect(table_, &ModelTablePane::failed, this,
            [this](const QString& t) { setMessage(t, true); });
    updateButtons();
}

QwtPlotCurve* IdentificationPage::overlayCurve(int modelIndex) const {
    return plots_->overlayCurve(modelIndex);
}

const ident::IdentData& IdentificationPage::selection() const {
    return source_->selection();
}

bool IdentificationPage::importCsv(const QString& path) {
    return source_->importCsv(path);
}

void IdentificationPage::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls())
        e->acceptProposedAction();
}

void IdentificationPage::dropEvent(QDropEvent* e) {
    for (const QUrl& url : e->mimeData()->urls())
        if (url.isLocalFile())
            importCsv(url.toLocalFile());
}

void IdentificationPage::onRecordChanged() {
    table_->clear();
    plots_->clearModels();
    if (const auto& r = source_->record())
        plots_->showRecord(r->t, r->data.u, r->data.y);
    else
        plots_->showRecord({}, {}, {});
}

bool IdentificationPage::identify() {
    if (running_)
        return false;
    if (source_->selection().u.size() < 10) {
        setMessage(tr("select a record with at least 10 samples first"), true);
        return false;
    }
    QString error;
    const auto list = structures_->structures(&error);
    if (list.empty()) {
        setMessage(error, true);
        return false;
    }
    std::optional<ident::IdentData> validation = source_->validationData(&error);
    if (!error.isEmpty()) {
        setMessage(tr("validation record: %1").arg(error), true);
        return false;
    }
    ident::TableOptions options;
    options.marginPercent = structures_->marginPercent();
    options.criterion = structures_->criterion();
    options.estimation.criterion = options.criterion;
    // One core stays with the event loop: with every core fitting, the scheduler kept the
    // GUI thread waiting ~50 ms at a time on 2 cores (measured on 30,000 samples).
    options.threads = std::max(1, QThread::idealThreadCount() - 1);
    running_ = std::make_shared<std::atomic<bool>>(false);
    options.estimation.cancel = running_.get();
    QPointer<IdentificationPage> self(this);
    const auto total = static_cast<int>(list.size());
    options.progress = [self](int done, int all, const ident::Structure& s) {
        const QString label = QString::fromStdString(s.label());
        QMetaObject::invokeMethod(
            qApp,
            [self, done, all, label] {
                if (!self || !self->running_)
                    return;
                self->progress_->setRange(0, all);
                self->progress_->setValue(done);
                self->setMessage(tr("%1 fitted (%2 of %3)").arg(label).arg(done).arg(all), false);
            },
            Qt::QueuedConnection);
    };
    progress_->setRange(0, total);
    progress_->setValue(0);
    progress_->setFormat(tr("%v / %m structures"));
    setMessage(
        tr("fitting %1 structures to %2 samples…").arg(total).arg(source_->selection().u.size()),
        false);
    tableData_ = source_->selection();
    tableStart_ = source_->selectionStart();
    stall_->start();
    updateButtons();
    const double margin = options.marginPercent;
    data::runInBackground(
        this,
        [data = tableData_, list, options, validation, margin, flag = running_] {
            (void)flag;  // alive while the worker reads it
            ident::ModelTable t = ident::identifyTable(data, list, options);
            if (validation && !t.cancelled)
                ident::validateTable(&t, *validation, margin);
            return t;
        },
        [this](ident::ModelTable t) { onTable(std::move(t)); },
        [this](const QString& why) {
            stall_->stop();
            running_.reset();
            setMessage(tr("identification failed: %1").arg(why), true);
            updateButtons();
            Q_EMIT identified(false);
        });
    return true;
}

void IdentificationPage::onTable(ident::ModelTable table) {
    stall_->stop();
    lastStallMs_ = stall_->maxStallMs();
    running_.reset();
    if (table.cancelled) {
        setMessage(tr("cancelled: %1 of the structures were fitted; nothing changed")
                       .arg(table.models.size()),
                   false);
        updateButtons();
        Q_EMIT identified(false);
        return;
    }
    progress_->setValue(progress_->maximum());
    table_->setTable(table);
    setMessage(tr("%1 structures fitted in %2 s; the window never paused longer than %3 ms")
                   .arg(table.models.size())
                   .arg(table.wallMs / 1000.0, 0, 'f', 1)
                   .arg(lastStallMs_, 0, 'f', 0),
               false);
    plots_->showOutput();
    updateButtons();
    Q_EMIT identified(true);
}

void IdentificationPage::updateOverlays() {
    plots_->showModels(table_->table(), table_->selectedModels(), tableData_, tableStart_);
    updateButtons();
}

void IdentificationPage::useForControlClicked() {
    const int i = table_->chosenModel();
    const auto& record = source_->record();
    if (i < 0 || !record)
        return;
    const auto& m = table_->table().models[static_cast<std::size_t>(i)];
    session::ActiveModel a;
    a.model = m.model;
    a.label = QString::fromStdString(m.structure.label());
    a.source = record->label;
    a.runId = record->runId;
    a.fitPercent = m.figures.fitPercent;
    a.r2Percent = m.figures.r2Percent;
    const int channel = record->runId ? record->channel : session_.channel();
    QString error;
    if (!session_.setActiveModel(channel, a, &error))
        return setMessage(error, true);
    setMessage(tr("%1 is the active model of channel %2").arg(a.label).arg(channel), false);
    Q_EMIT useForControl(channel);
}

void IdentificationPage::setMessage(const QString& text, bool error) {
    showMessage(message_, text, error);
}

void IdentificationPage::updateButtons() {
    const bool busy = running_ != nullptr;
    identify_->setEnabled(!busy && source_->selection().u.size() >= 10);
    cancel_->setEnabled(busy);
    table_->updateButtons(busy);
    source_->setBusy(busy);
}

}  // namespace piezo::ui
