#pragma once
// What the GUI suites share: waiting for the window's connection and control, the paper's
// step test (0 -> 60 V) run from its page as an operator would, and any experiment run
// through the session.
#include "experiment/catalog.h"
#include "main_window.h"
#include "pages/experiment_page.h"
#include "store/session_store.h"
#include "support/wait.h"
#include "widgets/parameter_form.h"

#include <QLineEdit>
#include <QPushButton>
#include <QTest>

#include <gtest/gtest.h>

#include <map>

namespace piezo::test {

inline bool waitConnected(ui::MainWindow& w, int timeoutMs = 8000) {
    return waitUntil([&] { return w.session().connected() && w.session().hasControl(); },
                     timeoutMs);
}

/// Types 0 -> 60 V (at most 600 s) into the Step test page and clicks Start; true when the
/// run completed within `timeoutMs`.
inline bool runStepTest(ui::MainWindow& w, int timeoutMs = 60000) {
    auto* page = w.experimentPage(QStringLiteral("step"));
    w.showPage(QStringLiteral("step"));
    for (auto [key, value] : {std::pair{"to", "60"}, std::pair{"max-duration", "600"}}) {
        auto* edit = qobject_cast<QLineEdit*>(page->form()->field(QString::fromLatin1(key)));
        if (!edit)
            return false;
        edit->selectAll();
        QTest::keyClicks(edit, QString::fromLatin1(value));
    }
    QTest::mouseClick(page->startButton(), Qt::LeftButton);
    auto* e = page->experiment();
    return e && waitUntil([&] { return e->status() != experiment::Status::Running; }, timeoutMs) &&
           e->status() == experiment::Status::Completed;
}

/// Runs `kind` on channel 1 through the session with its default values and `values`;
/// true when the store says it ended (the experiment object goes before its last write).
inline bool runExperiment(session::AppSession& session, const QString& kind,
                          const std::map<QString, QString>& values = {}, int timeoutMs = 120000) {
    auto v = experiment::defaultValues(kind);
    for (const auto& [k, value] : values)
        v.insert(k, value);
    QString error;
    auto* e = session.startExperiment(kind, 1, v, &error);
    if (!e) {
        ADD_FAILURE() << kind.toStdString() << ": " << error.toStdString();
        return false;
    }
    const qint64 id = e->runId();
    const bool ended = waitUntil(
        [&] {
            const auto r = session.store()->run(id);
            return !session.runningExperiment(1) && r && r->status != store::RunStatus::Running;
        },
        timeoutMs);
    if (!ended)
        ADD_FAILURE() << kind.toStdString() << " did not end";
    return ended;
}

}  // namespace piezo::test
