#include "scripted_day.h"

#include "experiment/kinds.h"
#include "main_window.h"
#include "pages/experiment_page.h"
#include "pages/identification/model_table_pane.h"
#include "pages/identification/record_source.h"
#include "pages/identification_page.h"
#include "pages/position_page.h"
#include "pages/tuning_page.h"
#include "widgets/manipulator_panel.h"
#include "widgets/parameter_form.h"

#include <QAbstractButton>
#include <QButtonGroup>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace piezodesk {

using piezo::experiment::Kind;
using piezo::experiment::kindName;

std::vector<Stage> quickDay() {
    return {
        {kindName(Kind::Init), {{QStringLiteral("samples"), QStringLiteral("100")}}},
        {kindName(Kind::Sweep),
         {{QStringLiteral("increment"), QStringLiteral("15")},
          {QStringLiteral("dwell"), QStringLiteral("400")}}},
        {kindName(Kind::Step),
         {{QStringLiteral("to"), QStringLiteral("60")},
          {QStringLiteral("max-duration"), QStringLiteral("600")}}},
        {QStringLiteral("identification"), {}, Stage::Kind::Identification},
        {kindName(Kind::Verify), {{QStringLiteral("settle"), QStringLiteral("400")}}},
        {QStringLiteral("tuning"),
         {{QStringLiteral("method"), QStringLiteral("itae")}},
         Stage::Kind::Tuning},
        {kindName(Kind::ClosedLoop), {{QStringLiteral("duration"), QStringLiteral("700")}}},
        {QStringLiteral("position"), {}, Stage::Kind::Position},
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
    if (stage.kind == Stage::Kind::Position)
        return position();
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
    if (page->recordSource()->sourceCombo()->count() == 0)
        return Q_EMIT done(false, QStringLiteral("identification: no step test to identify"));
    page->recordSource()->sourceCombo()->setCurrentIndex(
        page->recordSource()->sourceCombo()->count() - 1);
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
    if (!ident->modelTable()->useButton()->isEnabled())
        return Q_EMIT done(false, QStringLiteral("tuning: no identified model to use"));
    ident->modelTable()->useButton()->click();  // opens the tuning page with the model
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

void ScriptedDay::runSteps(std::shared_ptr<std::vector<Step>> steps, std::size_t i) {
    if (i >= steps->size())
        return finishStage(true, {});
    Step& step = (*steps)[i];
    if (const QString why = step.start ? step.start() : QString(); !why.isEmpty())
        return finishStage(false, QStringLiteral("%1: %2").arg(step.what, why));
    auto* poll = new QTimer(this);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    poll->start(50);
    connect(poll, &QTimer::timeout, this, [this, poll, clock, steps, i] {
        const Step& step = (*steps)[i];
        if (const QString why = step.failure ? step.failure() : QString(); !why.isEmpty()) {
            poll->deleteLater();
            return finishStage(false, QStringLiteral("%1: %2").arg(step.what, why));
        }
        const bool done = step.done();
        if (!done && clock->elapsed() < step.timeoutMs)
            return;
        poll->deleteLater();
        if (!done)
            return finishStage(false, QStringLiteral("%1: not done after %2 s")
                                          .arg(step.what)
                                          .arg(step.timeoutMs / 1000));
        runSteps(steps, i + 1);
    });
}

// The operator's positioning through the Position page's own widgets: the design the
// tuning stage applied on every axis, the loops closed, the four manipulators moved apart,
// ten jogs, a position stored, Park and back in the safe order, a coarse run.
void ScriptedDay::position() {
    using piezo::session::LoopMode;
    using piezo::session::Positioner;
    auto& session = window_.session();
    auto* page = window_.positionPage();
    window_.showPage(QStringLiteral("position"));
    positionFigures_.clear();
    auto steps = std::make_shared<std::vector<Step>>();
    auto applied = std::make_shared<int>(0);
    auto failed = std::make_shared<QString>();
    auto clock = std::make_shared<QElapsedTimer>();
    constexpr std::array<std::array<double, 3>, 4> kTargets{
        {{6000, 7000, 5000}, {9000, 5000, 7000}, {4000, 9000, 6000}, {7000, 4000, 8000}}};
    auto allArrived = [&session] {
        for (int ch = 1; ch <= piezo::session::AppSession::kChannels; ++ch)
            if (!session.status(ch).onTarget || session.status(ch).moving)
                return false;
        return true;
    };
    steps->push_back(
        {QStringLiteral("the design on every axis"),
         [&session, applied, failed] {
             const int from = session.channel();
             const auto design = session.lastAppliedDesign(from);
             if (!design)
                 return QStringLiteral("no design was applied on channel %1").arg(from);
             *applied = 1;
             for (int ch = 1; ch <= piezo::session::AppSession::kChannels; ++ch)
                 if (ch != from)
                     session.applyServoDesign(
                         ch, *design, {}, [applied, failed](bool ok, const QString& why, qint64) {
                             ++*applied;
                             if (!ok)
                                 *failed = why;
                         });
             return QString();
         },
         [applied, failed] {
             return !failed->isEmpty() || *applied == piezo::session::AppSession::kChannels;
         }});
    // Every loop to one mode through its combo, as the operator picks it.
    auto setLoops = [page](LoopMode mode) {
        for (int m = 1; m <= 4; ++m)
            for (int a = 0; a < 3; ++a) {
                QComboBox* loop = page->panel(m)->loopCombo(a);
                const int i = loop->findData(static_cast<int>(mode));
                loop->setCurrentIndex(i);
                Q_EMIT loop->activated(i);
            }
    };
    auto loopsAre = [&session](bool closed) {
        return [&session, closed] {
            for (int ch = 1; ch <= piezo::session::AppSession::kChannels; ++ch)
                if (session.status(ch).closedLoop != closed)
                    return false;
            return true;
        };
    };
    steps->push_back({QStringLiteral("closing the twelve loops"),
                      [setLoops, failed] {
                          if (!failed->isEmpty())
                              return *failed;
                          setLoops(LoopMode::Closed);
                          return QString();
                      },
                      loopsAre(true)});
    steps->push_back(
        {QStringLiteral("moving the four manipulators apart"),
         [page, clock, kTargets] {
             for (int m = 1; m <= 4; ++m) {
                 for (int a = 0; a < 3; ++a)
                     page->panel(m)->targetEdit(a)->setText(QString::number(
                         kTargets[static_cast<std::size_t>(m - 1)][static_cast<std::size_t>(a)]));
                 page->panel(m)->goAllButton()->click();
             }
             clock->start();
             return QString();
         },
         [this, &session, clock, allArrived, kTargets] {
             if (clock->elapsed() < 500 || !allArrived())
                 return false;
             double worst = 0;
             for (int m = 1; m <= 4; ++m)
                 for (int a = 0; a < 3; ++a)
                     worst = std::max(
                         worst, std::abs(session.status(Positioner::channelOf(m, a)).positionNm -
                                         kTargets[static_cast<std::size_t>(m - 1)]
                                                 [static_cast<std::size_t>(a)]));
             positionFigures_ << QStringLiteral(
                                     "12 axes on target in %1 s (wall), worst "
                                     "reading %2 nm off")
                                     .arg(clock->elapsed() / 1000.0, 0, 'f', 1)
                                     .arg(worst, 0, 'f', 1);
             return true;
         },
         90000});
    auto jogFrom = std::make_shared<double>(0);
    steps->push_back({QStringLiteral("ten jogs of +10 nm on M1 X"),
                      [page, jogFrom] {
                          page->selectManipulator(1);
                          page->panel(1)->jogStepGroup()->button(10)->click();
                          *jogFrom = page->positioner().target(1);
                          for (int i = 0; i < 10; ++i)
                              page->panel(1)->jogPlus(0)->click();
                          return QString();
                      },
                      [this, &session, page, jogFrom] {
                          const auto& s = session.status(1);
                          if (std::abs(s.setpointNm - (*jogFrom + 100)) > 1e-6 || !s.onTarget ||
                              s.moving)
                              return false;
                          positionFigures_ << QStringLiteral("10 jogs: setpoint %1 -> %2 nm")
                                                  .arg(*jogFrom, 0, 'f', 1)
                                                  .arg(s.setpointNm, 0, 'f', 1);
                          return page->positioner().target(1) == s.setpointNm;
                      },
                      60000});
    auto goToDone = std::make_shared<int>(0);
    auto goToText = std::make_shared<QString>();
    connect(&page->positioner(), &Positioner::goToEnded, this,
            [goToDone, goToText](int, bool arrived, const QString& text) {
                *goToDone = arrived ? 1 : -1;
                *goToText = text;
            });
    steps->push_back({QStringLiteral("storing M1's position as 'Sample'"),
                      [page] {
                          page->panel(1)->tabs()->setCurrentIndex(0);
                          page->panel(1)->positionNameEdit()->setText(QStringLiteral("Sample"));
                          page->panel(1)->saveCurrentButton()->click();
                          return QString();
                      },
                      [page] {
                          for (int i = 0; i < page->panel(1)->positionList()->count(); ++i)
                              if (page->panel(1)->positionList()->item(i)->text().startsWith(
                                      QStringLiteral("Sample")))
                                  return true;
                          return false;
                      }});
    // By name, or (an empty name) the first stored position: Park, in the window's language.
    auto goTo = [page, goToDone, clock](const QString& name) {
        return [page, goToDone, clock, name] {
            auto* list = page->panel(1)->positionList();
            for (int i = 0; i < list->count(); ++i)
                if (name.isEmpty() ? i == 0
                                   : list->item(i)->data(Qt::UserRole + 1).toString() == name)
                    list->setCurrentRow(i);
            *goToDone = 0;
            clock->start();
            page->panel(1)->goToButton()->click();
            return page->positioner().goToRunning(1) ? QString() : page->messageLabel()->text();
        };
    };
    auto goToEnded = [this, goToDone, goToText, clock](const QString& name) {
        return [this, goToDone, goToText, clock, name] {
            if (*goToDone <= 0)
                return false;
            positionFigures_ << QStringLiteral("go to %1 in %2 s (wall): %3")
                                    .arg(name)
                                    .arg(clock->elapsed() / 1000.0, 0, 'f', 1)
                                    .arg(*goToText);
            return true;
        };
    };
    auto goToFailed = [goToDone, goToText] { return *goToDone < 0 ? *goToText : QString(); };
    steps->push_back({QStringLiteral("M1 to Park"), goTo(QString()),
                      goToEnded(QStringLiteral("Park")), 90000, goToFailed});
    steps->push_back({QStringLiteral("M1 back to Sample"), goTo(QStringLiteral("Sample")),
                      goToEnded(QStringLiteral("Sample")), 90000, goToFailed});
    auto coarseEnded = std::make_shared<bool>(false);
    connect(&session, &piezo::session::AppSession::coarseRunEnded, this,
            [coarseEnded](int ch, bool) {
                if (ch == 1)
                    *coarseEnded = true;
            });
    steps->push_back(
        {QStringLiteral("500 coarse steps on M1 X"),
         [page, coarseEnded] {
             page->panel(1)->tabs()->setCurrentIndex(1);
             page->panel(1)->coarseStepsSpin(0)->setValue(500);
             page->panel(1)->coarsePlus(0)->click();
             return QString();
         },
         [this, page, coarseEnded] {
             if (!*coarseEnded || page->panel(1)->coarseLabel(0)->text() == QStringLiteral("—"))
                 return false;
             positionFigures_
                 << QStringLiteral("coarse M1 X: %1").arg(page->panel(1)->coarseLabel(0)->text());
             page->panel(1)->tabs()->setCurrentIndex(0);
             return true;
         },
         30000});
    runSteps(steps, 0);
}

}  // namespace piezodesk
