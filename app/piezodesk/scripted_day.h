#pragma once
// A scripted operator's day through the real widgets of the window: each stage opens its
// page, types into the form's fields, clicks Start and waits for the run to end. Used by
// `piezodesk --screenshot DIR` (one PNG per page, showing real data) and the GUI tests.
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace piezo::ui {
class ExperimentPage;
class MainWindow;
}  // namespace piezo::ui

namespace piezodesk {

struct Stage {
    QString page;                                     ///< "init", "sweep", ...
    std::vector<std::pair<QString, QString>> fields;  ///< typed into the form
    /// The identification page: the newest step test, Identify, then "Use for control".
    /// The tuning page: the preset (fields "method"), Tune, Apply, "Run closed-loop step".
    enum class Kind { Experiment, Identification, Tuning } kind = Kind::Experiment;
};

/// The paper's procedures with settings that finish in seconds on the embedded controller
/// at high speed: a coarse sweep, a step to 60 V, TABLE I of that step, verify, the ITAE
/// design of the recommended model applied and run as a closed-loop step, and the
/// closed-loop test page with the paper's gains.
std::vector<Stage> quickDay();

class ScriptedDay : public QObject {
    Q_OBJECT
public:
    ScriptedDay(piezo::ui::MainWindow& window, std::vector<Stage> stages,
                QObject* parent = nullptr);
    /// Waits for the connection, then runs every stage; `afterStage` sees each page when
    /// its run has ended.
    void start(std::function<void(const Stage&, bool ok, const QString& why)> afterStage);

Q_SIGNALS:
    void done(bool ok, const QString& why);

private:
    void next();
    void click(piezo::ui::ExperimentPage* page);
    void identification();
    void tuning();
    /// After a stage: the screenshot hook, then the next stage (or done(false)).
    void finishStage(bool ok, const QString& why);
    piezo::ui::MainWindow& window_;
    std::vector<Stage> stages_;
    std::size_t index_ = 0;
    std::function<void(const Stage&, bool, const QString&)> afterStage_;
};

}  // namespace piezodesk
