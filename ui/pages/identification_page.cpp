#include "pages/identification_page.h"

#include "data/background.h"
#include "data/stall_monitor.h"
#include "experiment/catalog.h"
#include "experiment/stored_runs.h"
#include "ident/lti.h"
#include "ident/record_csv.h"
#include "ident/table_io.h"
#include "models/model_table_model.h"
#include "plots/plot_tools.h"
#include "session/app_session.h"
#include "store/session_store.h"
#include "widgets/page_parts.h"
#include "widgets/rich_text_delegate.h"

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

#include <qwt_legend.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>

#include <algorithm>
#include <cmath>

namespace piezo::ui {

namespace {

QVector<QPointF> points(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    QVector<QPointF> p;
    const Eigen::Index n = std::min(x.size(), y.size());
    p.reserve(static_cast<int>(n));
    for (Eigen::Index k = 0; k < n; ++k)
        p.append({x(k), y(k)});
    return p;
}

Eigen::VectorXd timeAxis(Eigen::Index n, double ts, double start) {
    return Eigen::VectorXd::LinSpaced(n, start, start + ts * double(n - 1));
}

void clearCurves(QwtPlot* plot) {
    plot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
}

QwtPlot* makePlot(const QString& x, const QString& y, const QString& xu, const QString& yu) {
    auto* p = new QwtPlot;
    setupPlot(p, x, y, xu, yu);
    p->setMinimumHeight(80);
    return p;
}

}  // namespace

IdentificationPage::IdentificationPage(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session), stall_(std::make_unique<data::StallMonitor>(5)) {
    setAcceptDrops(true);
    buildUi();
    connect(&session_, &session::AppSession::runsChanged, this, &IdentificationPage::reloadSources);
    connect(&session_, &session::AppSession::sessionChanged, this, [this] {
        newestRun_ = -1;  // another file: its own numbering
        reloadSources();
    });
    reloadSources();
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

    // Data: the source, CSV columns, the range.
    auto* dataBox = new QGroupBox(tr("Data"));
    auto* df = new QFormLayout(dataBox);
    df->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    source_ = new QComboBox;
    source_->setObjectName(QStringLiteral("identSource"));
    source_->setToolTip(
        tr("A step test or identification run of this session, or an imported "
           "CSV file (u in DAC codes, y in sensor counts)"));
    source_->setAccessibleName(tr("Identification data"));
    df->addRow(tr("&Source"), source_);
    auto* importButton = new QPushButton(tr("&Import CSV…"));
    importButton->setToolTip(tr("Read t, u, y columns from a CSV file (or drop the file here)"));
    auto* cols = new QHBoxLayout;
    tCol_ = new QLineEdit(QStringLiteral("t"));
    uCol_ = new QLineEdit(QStringLiteral("u"));
    yCol_ = new QLineEdit(QStringLiteral("y"));
    for (QLineEdit* e : {tCol_, uCol_, yCol_}) {
        e->setMaximumWidth(44);
        cols->addWidget(e);
    }
    tCol_->setToolTip(tr("Time column (s)"));
    uCol_->setToolTip(tr("Input column (DAC codes)"));
    yCol_->setToolTip(tr("Output column (sensor counts)"));
    df->addRow(tr("CSV t, u, y"), cols);
    df->addRow(importButton);
    csvTs_ = new QDoubleSpinBox;
    csvTs_->setRange(0, 10);
    csvTs_->setDecimals(4);
    csvTs_->setSuffix(tr(" s"));
    csvTs_->setSpecialValueText(tr("from t"));
    csvTs_->setToolTip(tr("Sample time of a CSV without a time column"));
    df->addRow(tr("CSV ts"), csvTs_);
    auto* range = new QHBoxLayout;
    from_ = new QDoubleSpinBox;
    to_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* s : {from_, to_}) {
        s->setDecimals(2);
        s->setRange(0, 1e5);
        s->setSuffix(tr(" s"));
        s->setKeyboardTracking(false);
        range->addWidget(s);
    }
    from_->setAccessibleName(tr("Range start"));
    to_->setAccessibleName(tr("Range end"));
    auto* allRange = new QToolButton;
    allRange->setText(tr("All"));
    allRange->setToolTip(tr("Fit the whole record"));
    range->addWidget(allRange);
    df->addRow(tr("Range"), range);
    validation_ = new QComboBox;
    validation_->setObjectName(QStringLiteral("identValidation"));
    validation_->setToolTip(tr("Score every model on a second record and recommend by that fit"));
    df->addRow(tr("&Validate on"), validation_);
    ll->addWidget(dataBox);

    // Structures and the recommendation's settings.
    auto* sBox = new QGroupBox(tr("Structures"));
    auto* sl = new QVBoxLayout(sBox);
    structureSet_ = new QComboBox;
    structureSet_->setObjectName(QStringLiteral("structureSet"));
    structureSet_->addItem(tr("The paper's nine (TABLE I)"), QStringLiteral("paper"));
    structureSet_->addItem(tr("All up to 4 poles (20)"), QStringLiteral("all"));
    structureSet_->addItem(tr("Custom (tick below)"), QStringLiteral("custom"));
    structureSet_->setAccessibleName(tr("Structures to fit"));
    sl->addWidget(structureSet_);
    customGrid_ = new QWidget;
    auto* grid = new QGridLayout(customGrid_);
    grid->setContentsMargins(16, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(0);
    for (int z = 0; z < 4; ++z)
        grid->addWidget(new QLabel(tr("%1z").arg(z)), 0, 1 + z, Qt::AlignCenter);
    for (int p = 1; p <= 4; ++p) {
        grid->addWidget(new QLabel(tr("%1p").arg(p)), p, 0);
        for (int z = 0; z < p; ++z) {
            auto* cell = new QWidget;
            auto* h = new QHBoxLayout(cell);
            h->setContentsMargins(0, 0, 0, 0);
            h->setSpacing(0);
            for (bool d : {false, true}) {
                const ident::Structure s{p, z, d};
                auto* box = new QCheckBox(d ? tr("d") : QString());
                const QString label = QString::fromStdString(s.label());
                box->setObjectName(QStringLiteral("structure_") + label);
                box->setToolTip(d ? tr("%1 poles, %2 zeros, with a delay").arg(p).arg(z)
                                  : tr("%1 poles, %2 zeros").arg(p).arg(z));
                box->setAccessibleName(label);
                structureBoxes_[label] = box;
                h->addWidget(box);
            }
            grid->addWidget(cell, p, 1 + z);
        }
    }
    for (const ident::Structure& s : ident::paperStructures())
        structureBoxes_[QString::fromStdString(s.label())]->setChecked(true);
    customGrid_->setVisible(false);
    sl->addWidget(customGrid_);
    connect(structureSet_, &QComboBox::currentIndexChanged, this, [this] {
        customGrid_->setVisible(structureSet_->currentData() == QStringLiteral("custom"));
    });
    auto* rf = new QHBoxLayout;
    margin_ = new QDoubleSpinBox;
    margin_->setRange(0, 100);
    margin_->setDecimals(1);
    margin_->setValue(4.0);
    margin_->setSuffix(tr(" pt"));
    margin_->setToolTip(
        tr("The simplest stable model whose fit is within this many points of "
           "the best is recommended (the paper took 2p1z at 90.35% over 3p2z)"));
    auto* marginLabel = new QLabel(tr("&Margin"));
    marginLabel->setBuddy(margin_);
    rf->addWidget(marginLabel);
    rf->addWidget(margin_, 1);
    criterion_ = new QComboBox;
    criterion_->addItem(tr("AICc"), int(ident::Criterion::Aicc));
    criterion_->addItem(tr("AIC"), int(ident::Criterion::Aic));
    criterion_->addItem(tr("BIC"), int(ident::Criterion::Bic));
    criterion_->addItem(tr("FPE"), int(ident::Criterion::Fpe));
    criterion_->setToolTip(tr("The information criterion the table is also ranked by"));
    rf->addWidget(criterion_);
    sl->addLayout(rf);
    ll->addWidget(sBox);

    auto* buttons = new QHBoxLayout;
    identify_ = new QPushButton(tr("I&dentify"));
    identify_->setObjectName(QStringLiteral("identifyButton"));
    identify_->setToolTip(tr("Fit every structure to the selected range (Ctrl+R)"));
    identify_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName(QStringLiteral("identifyCancel"));
    cancel_->setToolTip(tr("Stop the fit; the table shown stays (Ctrl+.)"));
    cancel_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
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
    auto* leftScroll = controlColumn(left, 316);
    source_->setMinimumContentsLength(12);
    source_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    validation_->setMinimumContentsLength(12);
    validation_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);

    // Right: the table over the plots.
    auto* tablePane = new QWidget;
    auto* tl = new QVBoxLayout(tablePane);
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
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 8);
    view_->horizontalHeader()->setStretchLastSection(false);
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
    export_ = new QPushButton(tr("E&xport…"));
    export_->setToolTip(tr("The table as CSV or as JSON in piezoctl identify's schema"));
    use_ = new QPushButton(tr("&Use for control"));
    use_->setObjectName(QStringLiteral("useForControl"));
    use_->setToolTip(
        tr("Make the selected (else the recommended) model the channel's active "
           "model and open the tuning page"));
    under->addWidget(copy_);
    under->addWidget(export_);
    under->addWidget(use_);
    tl->addLayout(under);

    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("identTabs"));
    dataPlot_ =
        makePlot(tr("time from the record's start [s]"), tr("y [counts]"), tr("s"), tr("counts"));
    dataPlot_->setAccessibleName(tr("Record: input and output"));
    dataPlot_->setAxisVisible(QwtAxis::YRight, true);
    setAxisTitle(dataPlot_, QwtAxis::YRight, tr("u [codes]"));
    dataY_ = addCurve(dataPlot_, tr("y"), colors::measured);
    dataU_ = addCurve(dataPlot_, tr("u"), colors::voltage);
    dataU_->setYAxis(QwtAxis::YRight);
    zone_ = new QwtPlotZoneItem;
    zone_->setOrientation(Qt::Vertical);
    zone_->setBrush(QColor(0x1f, 0x5f, 0xbf, 40));
    zone_->attach(dataPlot_);
    // Left drag on the record selects the range the fit uses (instead of zooming).
    delete plotZoomer(dataPlot_);
    auto* picker = new QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::RectRubberBand,
                                     QwtPicker::AlwaysOff, dataPlot_->canvas());
    picker->setStateMachine(new QwtPickerDragRectMachine);
    connect(picker, qOverload<const QRectF&>(&QwtPlotPicker::selected), this,
            [this](const QRectF& r) { selectRange(r.left(), r.right()); });
    tabs_->addTab(dataPlot_, tr("Data (drag to select)"));
    outputPlot_ =
        makePlot(tr("time from the record's start [s]"), tr("y [counts]"), tr("s"), tr("counts"));
    outputPlot_->setAccessibleName(tr("Measured and model output"));
    tabs_->addTab(outputPlot_, tr("Model output"));
    residualPlot_ = makePlot(tr("time from the record's start [s]"), tr("y - ŷ [counts]"), tr("s"),
                             tr("counts"));
    residualPlot_->setAccessibleName(tr("Residuals"));
    tabs_->addTab(residualPlot_, tr("Residuals"));
    pzPlot_ = makePlot(tr("real [1/s]"), tr("imaginary [1/s]"), tr("1/s"), tr("1/s"));
    pzPlot_->setAccessibleName(tr("Poles and zeros"));
    tabs_->addTab(pzPlot_, tr("Pole-zero"));
    stepPlot_ = makePlot(tr("time [s]"), tr("counts per code"), tr("s"), tr("counts/code"));
    stepPlot_->setAccessibleName(tr("Step responses of the models"));
    tabs_->addTab(stepPlot_, tr("Step"));
    auto* bode = new QWidget;
    auto* bl = new QVBoxLayout(bode);
    bl->setContentsMargins(0, 0, 0, 0);
    magPlot_ = makePlot(QString(), tr("|G| [dB]"), tr("rad/s"), tr("dB"));
    phasePlot_ = makePlot(tr("frequency [rad/s]"), tr("phase [°]"), tr("rad/s"), tr("°"));
    for (QwtPlot* p : {magPlot_, phasePlot_}) {
        p->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
        p->setMinimumHeight(60);
        bl->addWidget(p);
    }
    magPlot_->setAccessibleName(tr("Bode magnitude"));
    phasePlot_->setAccessibleName(tr("Bode phase"));
    tabs_->addTab(bode, tr("Bode"));
    for (QwtPlot* p : {dataPlot_, outputPlot_})
        p->insertLegend(new QwtLegend, QwtPlot::TopLegend);

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(tablePane);
    right->addWidget(tabs_);
    right->setStretchFactor(0, 1);
    right->setStretchFactor(1, 1);
    right->setSizes({300, 240});
    right->setChildrenCollapsible(false);
    auto* hl = new QHBoxLayout(this);
    hl->setContentsMargins(4, 4, 4, 4);
    hl->addWidget(leftScroll);
    hl->addWidget(right, 1);

    connect(source_, &QComboBox::currentIndexChanged, this, &IdentificationPage::onSourceChanged);
    connect(importButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Import a step record"), QString(), tr("CSV files (*.csv);;All files (*)"));
        if (!path.isEmpty())
            importCsv(path);
    });
    connect(from_, &QDoubleSpinBox::valueChanged, this, &IdentificationPage::updateSelection);
    connect(to_, &QDoubleSpinBox::valueChanged, this, &IdentificationPage::updateSelection);
    connect(allRange, &QToolButton::clicked, this, [this] { selectRange(0, 1e12); });
    connect(identify_, &QPushButton::clicked, this, &IdentificationPage::identify);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (running_) {
            *running_ = true;
            setMessage(tr("cancelling…"), false);
        }
    });
    connect(use_, &QPushButton::clicked, this, &IdentificationPage::useForControlClicked);
    connect(export_, &QPushButton::clicked, this, &IdentificationPage::exportTable);
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &IdentificationPage::updateOverlays);
    updateButtons();
}

// --- data

void IdentificationPage::reloadSources() {
    const QVariant current = source_->currentData();
    const QVariant currentValidation = validation_->currentData();
    QSignalBlocker block(source_);
    QSignalBlocker blockV(validation_);
    source_->clear();
    validation_->clear();
    validation_->addItem(tr("none"), QVariant());
    qint64 newest = -1;
    if (auto* store = session_.store()) {
        for (const store::RunInfo& r : experiment::stepRuns(*store)) {
            newest = std::max(newest, r.id);
            const int ch = r.parameters[QLatin1String("channel")].toInt(1);
            const QString label =
                tr("%1 run %2 · %3 · %4")
                    .arg(r.type == QLatin1String("step") ? tr("Step test") : tr("Identification"))
                    .arg(r.id)
                    .arg(session::channelName(ch))
                    .arg(r.startedAt.toLocalTime().toString(QStringLiteral("HH:mm")));
            source_->addItem(label, r.id);
            validation_->addItem(label, r.id);
        }
    }
    for (std::size_t i = 0; i < imported_.size(); ++i) {
        const QString label = tr("CSV %1").arg(imported_[i].label);
        source_->addItem(label, -1 - static_cast<qlonglong>(i));
        validation_->addItem(label, -1 - static_cast<qlonglong>(i));
    }
    // A step test that was just stored becomes the source: it is what the operator ran
    // this for. Otherwise the choice stays.
    int index = current.isValid() ? source_->findData(current) : -1;
    if (index < 0 || newest > newestRun_)
        index = newest >= 0 ? source_->findData(newest) : source_->count() - 1;
    newestRun_ = std::max(newestRun_, newest);
    source_->setCurrentIndex(index);
    const int vi = validation_->findData(currentValidation);
    validation_->setCurrentIndex(vi < 0 ? 0 : vi);
    block.unblock();
    const bool changed = !current.isValid() || source_->currentData() != current || !record_;
    if (changed)
        onSourceChanged();
}

void IdentificationPage::onSourceChanged() {
    const QVariant v = source_->currentData();
    if (!v.isValid())
        return setRecord(std::nullopt);
    const qint64 id = v.toLongLong();
    if (id < 0) {
        setRecord(imported_[static_cast<std::size_t>(-1 - id)]);
        return;
    }
    auto* store = session_.store();
    if (!store)
        return setRecord(std::nullopt);
    QString error;
    const auto rec = experiment::stepRecord(*store, id, &error);
    if (!rec) {
        setMessage(error, true);
        return setRecord(std::nullopt);
    }
    Record r;
    r.data = rec->data;
    r.t = rec->t.array() - rec->t(0);
    r.label = rec->label;
    r.runId = id;
    r.channel = rec->channel;
    setRecord(std::move(r));
    setMessage(
        tr("%1: %2 samples every %3 s").arg(rec->label).arg(rec->data.u.size()).arg(rec->data.ts),
        false);
}

std::optional<IdentificationPage::Record> IdentificationPage::readCsv(const QString& path,
                                                                      QString* error) const {
    ident::RecordColumns c;
    c.t = tCol_->text().trimmed().toStdString();
    c.u = uCol_->text().trimmed().toStdString();
    c.y = yCol_->text().trimmed().toStdString();
    if (csvTs_->value() > 0)
        c.ts = csvTs_->value();
    std::string why;
    const auto d = ident::loadRecordCsv(path.toStdString(), c, &why);
    if (!d) {
        *error = QString::fromStdString(why);
        return std::nullopt;
    }
    Record r;
    r.data = *d;
    r.t = timeAxis(d->u.size(), d->ts, 0.0);
    r.label = QFileInfo(path).fileName();
    r.channel = session_.channel();
    return r;
}

bool IdentificationPage::importCsv(const QString& path) {
    QString error;
    auto r = readCsv(path, &error);
    if (!r) {
        setMessage(error, true);
        return false;
    }
    imported_.push_back(std::move(*r));
    reloadSources();
    source_->setCurrentIndex(source_->findData(-static_cast<qlonglong>(imported_.size())));
    setMessage(tr("%1: %2 samples every %3 s")
                   .arg(imported_.back().label)
                   .arg(imported_.back().data.u.size())
                   .arg(imported_.back().data.ts),
               false);
    return true;
}

bool IdentificationPage::selectRun(qint64 runId) {
    const int i = source_->findData(runId);
    if (i < 0)
        return false;
    source_->setCurrentIndex(i);
    return true;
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

void IdentificationPage::setRecord(std::optional<Record> r) {
    record_ = std::move(r);
    model_->clear();
    overlays_.clear();
    for (QwtPlot* p : {outputPlot_, residualPlot_, pzPlot_, stepPlot_, magPlot_, phasePlot_}) {
        clearCurves(p);
        p->replot();
    }
    measured_ = nullptr;
    recommendation_->clear();
    const double end = record_ && record_->t.size() ? record_->t(record_->t.size() - 1) : 0.0;
    {
        QSignalBlocker b1(from_), b2(to_);
        from_->setRange(0, end);
        to_->setRange(0, end);
        from_->setValue(0);
        to_->setValue(end);
    }
    drawData();
    updateSelection();
}

void IdentificationPage::selectRange(double from, double to) {
    if (from > to)
        std::swap(from, to);
    QSignalBlocker b1(from_), b2(to_);
    from_->setValue(from);
    to_->setValue(to);
    b1.unblock();
    b2.unblock();
    updateSelection();
}

void IdentificationPage::updateSelection() {
    selection_ = {};
    if (!record_ || record_->t.size() < 2) {
        zone_->setVisible(false);
        dataPlot_->replot();
        return updateButtons();
    }
    const Eigen::VectorXd& t = record_->t;
    const double lo = from_->value(), hi = to_->value();
    Eigen::Index first = 0, last = t.size() - 1;
    while (first < last && t(first) < lo - 1e-9)
        ++first;
    while (last > first && t(last) > hi + 1e-9)
        --last;
    const Eigen::Index n = last - first + 1;
    selection_.u = record_->data.u.segment(first, n);
    selection_.y = record_->data.y.segment(first, n);
    selection_.ts = record_->data.ts;
    selectionStart_ = t(first);
    zone_->setInterval(t(first), t(last));
    zone_->setVisible(first > 0 || last < t.size() - 1);
    dataPlot_->replot();
    updateButtons();
}

void IdentificationPage::drawData() {
    if (!record_) {
        dataY_->setSamples(QVector<QPointF>{});
        dataU_->setSamples(QVector<QPointF>{});
    } else {
        dataY_->setSamples(points(record_->t, record_->data.y));
        dataU_->setSamples(points(record_->t, record_->data.u));
    }
    rescaleToData(dataPlot_);
}

// --- the table

std::vector<ident::Structure> IdentificationPage::structures(QString* error) const {
    const QString set = structureSet_->currentData().toString();
    if (set == QLatin1String("paper"))
        return ident::paperStructures();
    if (set == QLatin1String("all"))
        return ident::allStructures(4);
    std::vector<ident::Structure> out;
    for (const ident::Structure& s : ident::allStructures(4))
        if (structureBoxes_.at(QString::fromStdString(s.label()))->isChecked())
            out.push_back(s);
    if (out.empty())
        *error = tr("custom structures: tick at least one");
    return out;
}

std::optional<ident::IdentData> IdentificationPage::validationData(QString* error) const {
    const QVariant v = validation_->currentData();
    if (!v.isValid())
        return std::nullopt;
    const qint64 id = v.toLongLong();
    if (id < 0)
        return imported_[static_cast<std::size_t>(-1 - id)].data;
    auto* store = session_.store();
    if (!store)
        return std::nullopt;
    const auto rec = experiment::stepRecord(*store, id, error);
    if (!rec)
        return std::nullopt;
    return rec->data;
}

bool IdentificationPage::identify() {
    if (running_)
        return false;
    if (selection_.u.size() < 10) {
        setMessage(tr("select a record with at least 10 samples first"), true);
        return false;
    }
    QString error;
    const auto list = structures(&error);
    if (list.empty()) {
        setMessage(error, true);
        return false;
    }
    std::optional<ident::IdentData> validation = validationData(&error);
    if (!error.isEmpty()) {
        setMessage(tr("validation record: %1").arg(error), true);
        return false;
    }
    ident::TableOptions options;
    options.marginPercent = margin_->value();
    options.criterion = static_cast<ident::Criterion>(criterion_->currentData().toInt());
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
    setMessage(tr("fitting %1 structures to %2 samples…").arg(total).arg(selection_.u.size()),
               false);
    tableData_ = selection_;
    tableStart_ = selectionStart_;
    stall_->start();
    updateButtons();
    const double margin = options.marginPercent;
    data::runInBackground(
        this,
        [data = selection_, list, options, validation, margin, flag = running_] {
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
    model_->setTable(table);
    progress_->setValue(progress_->maximum());
    view_->resizeColumnsToContents();
    view_->setColumnHidden(ModelTableModel::ValidationFit, table.validation.empty());
    view_->setColumnHidden(ModelTableModel::ValidationR2, table.validation.empty());
    view_->setColumnWidth(ModelTableModel::Model,
                          std::min(view_->columnWidth(ModelTableModel::Model), 280));
    if (table.recommended >= 0) {
        const auto& m = table.models[static_cast<std::size_t>(table.recommended)];
        recommendation_->setText(tr("<b>Recommended: %1</b> (fit %2%, R² %3%) — %4")
                                     .arg(QString::fromStdString(m.structure.label()))
                                     .arg(m.figures.fitPercent, 0, 'f', 2)
                                     .arg(m.figures.r2Percent, 0, 'f', 2)
                                     .arg(QString::fromStdString(table.reason).toHtmlEscaped()));
        recommendation_->setToolTip(QString::fromStdString(table.reason));
        const QModelIndex src = model_->index(table.recommended, 0);
        view_->selectRow(proxy_->mapFromSource(src).row());
    } else {
        recommendation_->setText(
            tr("<b>No recommendation</b>: %1").arg(QString::fromStdString(table.reason)));
    }
    setMessage(tr("%1 structures fitted in %2 s; the event loop stalled at most %3 ms")
                   .arg(table.models.size())
                   .arg(table.wallMs / 1000.0, 0, 'f', 1)
                   .arg(lastStallMs_, 0, 'f', 0),
               false);
    tabs_->setCurrentWidget(outputPlot_);
    updateButtons();
    Q_EMIT identified(true);
}

QwtPlotCurve* IdentificationPage::overlayCurve(int modelIndex) const {
    const auto it = overlays_.find(modelIndex);
    return it == overlays_.end() ? nullptr : it->second;
}

void IdentificationPage::updateOverlays() {
    for (QwtPlot* p : {outputPlot_, residualPlot_, pzPlot_, stepPlot_, magPlot_, phasePlot_})
        clearCurves(p);
    overlays_.clear();
    measured_ = nullptr;
    const ident::ModelTable& table = model_->table();
    if (!table.models.empty()) {
        const Eigen::Index n = tableData_.y.size();
        const Eigen::VectorXd t = timeAxis(n, tableData_.ts, tableStart_);
        measured_ = addCurve(outputPlot_, tr("measured"), QColor(0x22, 0x22, 0x22), 1.2);
        measured_->setSamples(points(t, tableData_.y));
        std::vector<int> rows;
        for (const QModelIndex& i : view_->selectionModel()->selectedRows())
            rows.push_back(proxy_->mapToSource(i).row());
        std::sort(rows.begin(), rows.end());
        // One frequency grid for every selected model: a decade beyond their poles.
        double wLo = 1e300, wHi = 0;
        for (int row : rows)
            for (const auto& p : table.models[static_cast<std::size_t>(row)].model.poleValues()) {
                const double w = std::abs(p);
                if (w > 0) {
                    wLo = std::min(wLo, w);
                    wHi = std::max(wHi, w);
                }
            }
        const auto omegas =
            ident::logFrequencies(wHi > 0 ? wLo / 100 : 1e-4, wHi > 0 ? wHi * 100 : 10.0, 300);
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const auto& m = table.models[static_cast<std::size_t>(rows[k])];
            const QColor c = colors::series(static_cast<int>(k) + 1);
            const QString name = QString::fromStdString(m.structure.label());
            const Eigen::VectorXd yhat = m.simulate(tableData_.u, tableData_.ts);
            auto* out = addCurve(outputPlot_, name, c, 1.5);
            out->setSamples(points(t, yhat));
            overlays_[rows[k]] = out;
            addCurve(residualPlot_, name, c, 1.0)->setSamples(points(t, tableData_.y - yhat));
            // Poles x, zeros o.
            QVector<QPointF> poles, zeros;
            for (const auto& p : m.model.poleValues())
                poles.append({p.real(), p.imag()});
            for (const auto& z : m.model.zeroValues())
                zeros.append({z.real(), z.imag()});
            auto* pc = addCurve(pzPlot_, tr("%1 poles").arg(name), c, 1.0, QwtPlotCurve::NoCurve);
            pc->setSymbol(new QwtSymbol(QwtSymbol::XCross, QBrush(), QPen(c, 2), QSize(11, 11)));
            pc->setSamples(poles);
            auto* zc = addCurve(pzPlot_, tr("%1 zeros").arg(name), c, 1.0, QwtPlotCurve::NoCurve);
            zc->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(), QPen(c, 2), QSize(9, 9)));
            zc->setSamples(zeros);
            // Unit step of G over ten of its slowest time constants (plus the delay).
            double slow = 1e300;
            for (const auto& p : m.model.poleValues())
                if (p.real() < 0)
                    slow = std::min(slow, -p.real());
            const double horizon = (slow < 1e300 ? 10.0 / slow : 100.0) + m.model.delay;
            const int steps = 1000;
            const Eigen::VectorXd sr = ident::stepResponse(m.model, horizon / steps, steps + 1);
            addCurve(stepPlot_, name, c, 1.5)
                ->setSamples(points(timeAxis(sr.size(), horizon / steps, 0.0), sr));
            QVector<QPointF> mag, phase;
            for (const auto& b : ident::bode(m.model, omegas)) {
                mag.append({b.omega, b.magnitudeDb});
                phase.append({b.omega, b.phaseDeg});
            }
            addCurve(magPlot_, name, c, 1.5)->setSamples(mag);
            addCurve(phasePlot_, name, c, 1.5)->setSamples(phase);
        }
        auto* axisX = new QwtPlotMarker;
        axisX->setLineStyle(QwtPlotMarker::HLine);
        axisX->setLinePen(QColor(0x99, 0x99, 0x99), 0, Qt::DashLine);
        axisX->attach(pzPlot_);
        auto* axisY = new QwtPlotMarker;
        axisY->setLineStyle(QwtPlotMarker::VLine);
        axisY->setLinePen(QColor(0x99, 0x99, 0x99), 0, Qt::DashLine);
        axisY->attach(pzPlot_);
    }
    for (QwtPlot* p : {outputPlot_, residualPlot_, pzPlot_, stepPlot_, magPlot_, phasePlot_})
        rescaleToData(p);
    updateButtons();
}

int IdentificationPage::chosenModel() const {
    const auto rows = view_->selectionModel()->selectedRows();
    if (!rows.isEmpty())
        return proxy_->mapToSource(rows.front()).row();
    return model_->table().recommended;
}

void IdentificationPage::useForControlClicked() {
    const int i = chosenModel();
    if (i < 0 || !record_)
        return;
    const auto& m = model_->table().models[static_cast<std::size_t>(i)];
    session::ActiveModel a;
    a.model = m.model;
    a.label = QString::fromStdString(m.structure.label());
    a.source = record_->label;
    a.runId = record_->runId;
    a.fitPercent = m.figures.fitPercent;
    a.r2Percent = m.figures.r2Percent;
    const int channel = record_->runId ? record_->channel : session_.channel();
    QString error;
    if (!session_.setActiveModel(channel, a, &error))
        return setMessage(error, true);
    setMessage(tr("%1 is the active model of channel %2").arg(a.label).arg(channel), false);
    Q_EMIT useForControl(channel);
}

void IdentificationPage::copyTable(bool csv) {
    if (model_->empty())
        return;
    const std::string text =
        csv ? ident::tableToCsv(model_->table()) : ident::tableToText(model_->table());
    QApplication::clipboard()->setText(QString::fromStdString(text));
    Q_EMIT message(csv ? tr("The table is on the clipboard as CSV")
                       : tr("The table is on the clipboard as text"));
}

void IdentificationPage::exportTable() {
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
        return setMessage(tr("%1: %2").arg(path, f.errorString()), true);
    Q_EMIT message(tr("The table was written to %1").arg(path));
}

// --- state

void IdentificationPage::setMessage(const QString& text, bool error) {
    showMessage(message_, text, error);
}

void IdentificationPage::updateButtons() {
    const bool busy = running_ != nullptr;
    identify_->setEnabled(!busy && selection_.u.size() >= 10);
    cancel_->setEnabled(busy);
    const bool table = !model_->empty();
    use_->setEnabled(!busy && table && chosenModel() >= 0);
    copy_->setEnabled(table);
    export_->setEnabled(table);
    source_->setEnabled(!busy);
}

}  // namespace piezo::ui
