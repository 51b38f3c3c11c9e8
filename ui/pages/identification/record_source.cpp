#include "pages/identification/record_source.h"

#include "experiment/kinds.h"
#include "experiment/stored_runs.h"
#include "ident/record_csv.h"
#include "session/app_session.h"
#include "store/session_store.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QToolButton>

#include <algorithm>

namespace piezo::ui {

RecordSource::RecordSource(session::AppSession& session, QWidget* parent)
    : QGroupBox(tr("Data"), parent), session_(session) {
    auto* df = new QFormLayout(this);
    df->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    source_ = new QComboBox;
    source_->setObjectName(QStringLiteral("identSource"));
    source_->setToolTip(
        tr("A step test or identification run of this session, or an imported "
           "CSV file (u in DAC codes, y in sensor counts)"));
    source_->setAccessibleName(tr("Identification data"));
    df->addRow(tr("&Source"), source_);
    auto* importButton = pushButton(
        tr("&Import CSV…"), {}, tr("Read t, u, y columns from a CSV file (or drop the file here)"));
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
    // The range to fit, one row for each end (a record may last 1e5 s: side by side the two
    // fields did not fit the column).
    from_ = new QDoubleSpinBox;
    to_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* s : {from_, to_}) {
        s->setDecimals(2);
        s->setRange(0, 1e5);
        s->setSuffix(tr(" s"));
        s->setKeyboardTracking(false);
    }
    from_->setAccessibleName(tr("Range start"));
    to_->setAccessibleName(tr("Range end"));
    auto* allRange = new QToolButton;
    allRange->setText(tr("All"));
    allRange->setToolTip(tr("Fit the whole record"));
    auto* toRow = new QHBoxLayout;
    toRow->addWidget(to_, 1);
    toRow->addWidget(allRange);
    df->addRow(tr("Range from"), from_);
    df->addRow(tr("to"), toRow);
    validation_ = new QComboBox;
    validation_->setObjectName(QStringLiteral("identValidation"));
    validation_->setToolTip(tr("Score every model on a second record and recommend by that fit"));
    df->addRow(tr("&Validate on"), validation_);
    for (QComboBox* c : {source_, validation_}) {
        c->setMinimumContentsLength(12);
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    }

    connect(source_, &QComboBox::currentIndexChanged, this, &RecordSource::onSourceChanged);
    connect(importButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Import a step record"), QString(), tr("CSV files (*.csv);;All files (*)"));
        if (!path.isEmpty())
            importCsv(path);
    });
    connect(from_, &QDoubleSpinBox::valueChanged, this, &RecordSource::updateSelection);
    connect(to_, &QDoubleSpinBox::valueChanged, this, &RecordSource::updateSelection);
    connect(allRange, &QToolButton::clicked, this, [this] { selectRange(0, 1e12); });
    connect(&session_, &session::AppSession::runsChanged, this, &RecordSource::reloadSources);
    connect(&session_, &session::AppSession::sessionChanged, this, [this] {
        newestRun_ = -1;  // another file: its own numbering
        reloadSources();
    });
}

void RecordSource::reload() {
    reloadSources();
}

void RecordSource::setBusy(bool busy) {
    source_->setEnabled(!busy);
}

void RecordSource::reloadSources() {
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
            const QString kind = !experiment::isKind(r.type, experiment::Kind::Step)
                                     ? tr("Identification")
                                 : r.result[QLatin1String("imported")].toBool()
                                     ? tr("Imported step")  // piezoctl import
                                     : tr("Step test");
            const QString label =
                tr("%1 run %2 · %3 · %4")
                    .arg(kind)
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

void RecordSource::onSourceChanged() {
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
        Q_EMIT message(error, true);
        return setRecord(std::nullopt);
    }
    Record r;
    r.data = rec->data;
    r.t = rec->t.array() - rec->t(0);
    r.label = rec->label;
    r.runId = id;
    r.channel = rec->channel;
    setRecord(std::move(r));
    Q_EMIT message(
        tr("%1: %2 samples every %3 s").arg(rec->label).arg(rec->data.u.size()).arg(rec->data.ts),
        false);
}

std::optional<RecordSource::Record> RecordSource::readCsv(const QString& path,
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
    r.t = Eigen::VectorXd::LinSpaced(d->u.size(), 0.0, d->ts * double(d->u.size() - 1));
    r.label = QFileInfo(path).fileName();
    r.channel = session_.channel();
    return r;
}

bool RecordSource::importCsv(const QString& path) {
    QString error;
    auto r = readCsv(path, &error);
    if (!r) {
        Q_EMIT message(error, true);
        return false;
    }
    imported_.push_back(std::move(*r));
    reloadSources();
    source_->setCurrentIndex(source_->findData(-static_cast<qlonglong>(imported_.size())));
    Q_EMIT message(tr("%1: %2 samples every %3 s")
                       .arg(imported_.back().label)
                       .arg(imported_.back().data.u.size())
                       .arg(imported_.back().data.ts),
                   false);
    return true;
}

std::optional<ident::IdentData> RecordSource::validationData(QString* error) const {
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

void RecordSource::setRecord(std::optional<Record> r) {
    record_ = std::move(r);
    const double end = record_ && record_->t.size() ? record_->t(record_->t.size() - 1) : 0.0;
    {
        QSignalBlocker b1(from_), b2(to_);
        from_->setRange(0, end);
        to_->setRange(0, end);
        from_->setValue(0);
        to_->setValue(end);
    }
    Q_EMIT recordChanged();
    updateSelection();
}

void RecordSource::selectRange(double from, double to) {
    if (from > to)
        std::swap(from, to);
    QSignalBlocker b1(from_), b2(to_);
    from_->setValue(from);
    to_->setValue(to);
    b1.unblock();
    b2.unblock();
    updateSelection();
}

void RecordSource::updateSelection() {
    selection_ = {};
    selectionStart_ = selectionEnd_ = 0;
    partial_ = false;
    if (!record_ || record_->t.size() < 2)
        return Q_EMIT selectionChanged();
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
    selectionEnd_ = t(last);
    partial_ = first > 0 || last < t.size() - 1;
    Q_EMIT selectionChanged();
}

}  // namespace piezo::ui
