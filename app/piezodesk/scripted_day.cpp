#include "scripted_day.h"

#include "main_window.h"
#include "pages/experiment_page.h"
#include "widgets/parameter_form.h"

#include <QElapsedTimer>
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
        {QStringLiteral("verify"), {{QStringLiteral("settle"), QStringLiteral("400")}}},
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
        const Stage stage = stages_[index_];
        // One event-loop turn for the result panel to paint.
        QTimer::singleShot(
            200, this, [this, stage, ok, reason = e ? e->failureReason() : QString()] {
                if (afterStage_)
                    afterStage_(stage, ok, reason);
                if (!ok)
                    return Q_EMIT done(false,
                                       QStringLiteral("%1 failed: %2").arg(stage.page, reason));
                ++index_;
                next();
            });
    });
}

}  // namespace piezodesk
