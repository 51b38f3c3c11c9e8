#include "scripted_day.h"

#include "main_window.h"
#include "pages/experiment_page.h"
#include "pages/identification_page.h"
#include "pages/tuning_page.h"
#include "widgets/parameter_form.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

namespace piezodesk {

std::vector<Stage> quickDay() {
    return {
        {QStringLiteral("init"), {{QStringLiteral("samples"), QStringLiteral("100")}}},
        {QStringLiteral("sweep"),
         {{QStringLiteral("increment"), QStringLiteral("15")},
          {QStringLiteral("dwell"), QStringLiteral("400")}}},
        {QStringLiteral("step"),
         {{QStringLiteral("to"), QStringLiteral("60")},
          {QStringLiteral("max-duration"), QStringLiteral("600")}}},
        {QStringLiteral("identification"), {}, Stage::Kind::Identification},
        {QStringLiteral("verify"), {{QStringLiteral("settle"), QStringLiteral("400")}}},
        {QStringLiteral("tuning"),
         {{QStringLiteral("method"), QStringLiteral("itae")}},
         Stage::Kind::Tuning},
        {QStringLiteral("closed-loop"), {{QStringLiteral("duration"), QStringLiteral("700")}}},
    };
}

ScriptedDay::ScriptedDay(piezo::ui::MainWindow& window, std::vector<Stage> stages, QObject* parent)
    : QObject(parent), window_(window), stages_(std::move(stages)) {}

void ScriptedDay::start(std::function<void(const Stage&, bool, const QString&)> afterStage) {
    afterStage_ = std::move(afterStage);
    auto* wait = new QTimer(this);
    wait->start(100);
    connect(wait, &QTimer::timeout, this, [this, wait] {
        if (!window_.session().connected() || !window_.session().hasControl())
            return;
        wait->deleteLater();
        next();
    });
}

void ScriptedDay::next() {
    if (index_ >= stages_.size())
        return Q_EMIT done(true, {});
    const Stage& stage = stages_[index_];
    if (stage.kind == Stage::Kind::Identification)
        return identification();
    if (stage.kind == Stage::Kind::Tuning)
        return tuning();
    auto* page = window_.experimentPage(stage.page);
    if (!page)
        return Q_EMIT done(false, QStringLiteral("no page '%1'").arg(stage.page));
    window_.showPage(stage.page);
    for (const auto& [key, value] : stage.fields)
        if (auto* edit = qobject_cast<QLineEdit*>(page->form()->field(key)))
            edit->setText(value);
    // Start may be disabled for a moment after the previous run (the window takes the
    // control lock back); wait for it, up to 5 s.
    auto* wait = new QTimer(this);
    auto* waited = new QElapsedTimer;
    waited->start();
    wait->start(50);
    connect(wait, &QTimer::timeout, this, [this, page, wait, waited, stage] {
        if (!page->startButton()->isEnabled() && waited->elapsed() < 5000)
            return;
        wait->deleteLater();
        delete waited;
        if (!page->startButton()->isEnabled())
            return Q_EMIT done(false, QStringLiteral("%1: Start is disabled: %2")
                                          .arg(stage.page, page->validationMessage().isEmpty()
                                                               ? page->startButton()->toolTip()
                                                               : page->validationMessage()));
        click(page);
    });
}

void ScriptedDay::click(piezo::ui::ExperimentPage* page) {
    const Stage& stage = stages_[index_];
    page->startButton()->click();
    auto* e = page->experiment();
    if (!e || e->status() != piezo::experiment::Status::Running)
        return Q_EMIT done(false,
                           QStringLiteral("%1 did not start: %2")
                               .arg(stage.page, window_.session().events().empty()
                                                    ? QString()
                                                    : window_.session().events().back().text));
    connect(page, &piezo::ui::ExperimentPage::runEnded, this, [this, page] {
        disconnect(page, &piezo::ui::ExperimentPage::runEnded, this, nullptr);
        auto* e = page->experiment();
        const bool ok = e && e->status() == piezo::experiment::Status::Completed;
        finishStage(ok, e ? e->failureReason() : QString());
    });
}

void ScriptedDay::finishStage(bool ok, const QString& why) {
    const Stage stage = stages_[index_];
    // A little time for the page to paint its result.
    QTimer::singleShot(200, this, [this, stage, ok, why] {
        if (afterStage_)
            afterStage_(stage, ok, why);
        if (!ok)
            return Q_EMIT done(false, QStringLiteral("%1 failed: %2").arg(stage.page, why));
        ++index_;
        next();
    });
}

void ScriptedDay::identification() {
    auto* page = window_.identificationPage();
    window_.showPage(QStringLiteral("identification"));
    // The newest step test of the session is the page's default source.
    if (page->sourceCombo()->count() == 0)
        return Q_EMIT done(false, QStringLiteral("identification: no step test to identify"));
    page->sourceCombo()->setCurrentIndex(page->sourceCombo()->count() - 1);
    connect(page, &piezo::ui::IdentificationPage::identified, this, [this, page](bool ok) {
        disconnect(page, &piezo::ui::IdentificationPage::identified, this, nullptr);
        finishStage(ok, page->messageLabel()->text());
    });
    if (!page->identifyButton()->isEnabled())
        return Q_EMIT done(false, QStringLiteral("identification: Identify is disabled: %1")
                                      .arg(page->messageLabel()->text()));
    page->identifyButton()->click();
}

void ScriptedDay::tuning() {
    const Stage& stage = stages_[index_];
    auto* ident = window_.identificationPage();
    auto* page = window_.tuningPage();
    if (!ident->useButton()->isEnabled())
        return Q_EMIT done(false, QStringLiteral("tuning: no identified model to use"));
    ident->useButton()->click();  // opens the tuning page with the model
    for (const auto& [key, value] : stage.fields)
        if (key == QLatin1String("method")) {
            const int i = page->presetCombo()->findData(value);
            if (i < 0)
                return Q_EMIT done(false, QStringLiteral("tuning: no method '%1'").arg(value));
            page->presetCombo()->setCurrentIndex(i);
        }
    auto fail = [this, page](const QString& what) {
        finishStage(false, QStringLiteral("%1: %2").arg(what, page->messageLabel()->text()));
    };
    connect(page, &piezo::ui::TuningPage::tuned, this, [this, page, fail](bool ok) {
        disconnect(page, &piezo::ui::TuningPage::tuned, this, nullptr);
        if (!ok)
            return fail(QStringLiteral("tuning"));
        page->predictNow();
        if (!page->applyButton()->isEnabled())
            return fail(QStringLiteral("Apply is disabled"));
        page->applyButton()->click();
    });
    connect(page, &piezo::ui::TuningPage::applied, this, [this, page, fail](bool ok) {
        disconnect(page, &piezo::ui::TuningPage::applied, this, nullptr);
        if (!ok)
            return fail(QStringLiteral("apply"));
        if (!page->runButton()->isEnabled())
            return fail(QStringLiteral("Run closed-loop step is disabled"));
        page->runButton()->click();
        if (!page->closedLoopRunning())
            return fail(QStringLiteral("the closed-loop step did not start"));
    });
    connect(page, &piezo::ui::TuningPage::closedLoopEnded, this, [this, page](bool ok) {
        disconnect(page, &piezo::ui::TuningPage::closedLoopEnded, this, nullptr);
        finishStage(ok, page->messageLabel()->text());
    });
    page->tuneButton()->click();
}

}  // namespace piezodesk
