// Identification run: initialization -> step test -> the paper's TABLE I -> the
// recommended model. The table is computed on a worker thread so the event loop (the
// GUI, the recorder, Ctrl-C) keeps running during the fit.
#include "data/background.h"

#include "experiment/kinds.h"
#include "experiment/procedures.h"
#include "ident/table_io.h"

namespace piezo::experiment {

IdentifyExperiment::IdentifyExperiment(device::DeviceClient& client, int channel, IdentifyParams p,
                                       QObject* parent)
    : Procedure(client, channel, std::move(p), parent) {}

IdentifyExperiment::~IdentifyExperiment() {
    *cancelTable_ = true;
}

QJsonObject IdentifyExperiment::parameters() const {
    InitExperiment i(client_, channel_, p_.init);
    StepExperiment s(client_, channel_, p_.step);
    return {{"channel", channel_},
            {"init", i.parameters()},
            {"step", s.parameters()},
            {"margin_percent", p_.table.marginPercent}};
}

QString IdentifyExperiment::validateParameters() const {
    InitExperiment i(client_, channel_, p_.init);
    if (QString e = i.validate(); !e.isEmpty())
        return e;
    StepExperiment s(client_, channel_, p_.step);
    return s.validate();
}

// A child's progress maps into [from, to] of the whole; its samples become this run's, its
// failure this run's; when it finishes, its result goes to *result, its warnings join this
// run's, and `next` runs.
void IdentifyExperiment::runChild(Experiment* child, double from, double to, QJsonObject* result,
                                  void (IdentifyExperiment::*next)()) {
    connect(child, &Experiment::progress, this,
            [this, from, to](double f, double, const QString& m) {
                reportProgress(from + f * (to - from), m);
            });
    connect(child, &Experiment::recorded, this, &Experiment::recorded);
    connect(child, &Experiment::failed, this, [this](const QString& reason) { fail(reason); });
    connect(child, &Experiment::finished, this, [this, child, result, next](const QJsonObject& r) {
        *result = r;
        for (const auto& w : child->warnings())
            addWarning(w);
        (this->*next)();
    });
    child->start();
}

void IdentifyExperiment::begin() {
    init_ = std::make_unique<InitExperiment>(client_, channel_, p_.init);
    runChild(init_.get(), 0.0, 0.05, &initResult_, &IdentifyExperiment::runStep);
}

void IdentifyExperiment::runStep() {
    step_ = std::make_unique<StepExperiment>(client_, channel_, p_.step);
    runChild(step_.get(), 0.05, 0.9, &stepResult_, &IdentifyExperiment::runTable);
}

void IdentifyExperiment::runTable() {
    reportProgress(
        0.9, tr("identification: fitting %1 structures").arg(ident::paperStructures().size()));
    ident::TableOptions options = p_.table;
    // A fresh flag per table: a worker still finishing a cancelled table keeps its own.
    cancelTable_ = std::make_shared<std::atomic<bool>>(false);
    options.estimation.cancel = cancelTable_.get();
    const ident::IdentData data = step_->data();
    // The worker only touches copies and the cancel flag, which the destructor raises.
    data::runInBackground(
        this,
        [data, options, flag = cancelTable_] {
            (void)flag;  // keeps the flag alive while the worker reads it
            return ident::identifyTable(data, ident::paperStructures(), options);
        },
        [this](ident::ModelTable table) {
            if (!active() || table.cancelled)
                return;
            table_ = std::move(table);
            complete({{"init", initResult_},
                      {"step", stepResult_},
                      {"table", ident::tableToJson(*table_)}});
        },
        [this](const QString& error) {
            if (active())
                fail(tr("identification: %1").arg(error));
        });
}

void IdentifyExperiment::onStopped() {
    *cancelTable_ = true;
    if (init_)
        init_->cancel();
    if (step_)
        step_->cancel();
}

}  // namespace piezo::experiment
