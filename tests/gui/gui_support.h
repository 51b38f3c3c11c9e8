#pragma once
// What the GUI suites share: waiting for the window's connection and control, and the
// paper's step test (0 -> 60 V) run from its page as an operator would.
#include "main_window.h"
#include "pages/experiment_page.h"
#include "support/wait.h"
#include "widgets/parameter_form.h"

#include <QLineEdit>
#include <QPushButton>
#include <QTest>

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

}  // namespace piezo::test
