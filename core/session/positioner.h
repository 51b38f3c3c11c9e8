#pragma once
// Positioning from the window (the Position page, the self-test, the tests): moves, jogs,
// the loop's mode, a manipulator's named positions and the safe sequence that goes to one,
// over AppSession and device::Controller's typed calls (no SCPI here). Every target is
// checked on the host first against what the controller reported (loop state, soft
// limits), so a refused target sends nothing and the reason names the axis and the limit.
//
// Jogs move an axis's *target* by a step from where the axis is going (the last target
// sent while its move runs, else its setpoint), through the controller's velocity limit.
// A jog that comes from a key's auto-repeat is dropped while the trajectory is more than
// one step behind the target, so holding a key moves the axis at its velocity limit and
// releasing it stops the axis within one step: no backlog builds up past the release.
//
// Go to a stored position runs in a safe order, each stage started when the previous has
// arrived: Z retracts by retractNm() (towards its lower limit: Z grows towards the
// sample), X and Y move (Z held retracted), then Z goes to the target. STOP, the
// emergency stop, a lost link, an open loop or a refused move end it, saying where.
#include "device/controller.h"
#include "store/records.h"

#include <QObject>
#include <QTimer>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace piezo::store {
class SessionStore;
}  // namespace piezo::store

namespace piezo::session {

class AppSession;

/// How an axis is driven: open loop (volts), closed loop with the design the controller
/// runs, or open loop through the PI model's inverse (SOUR:POS).
enum class LoopMode { Open, Closed, Inverse };

/// One stage of a go-to sequence: the targets it moves (nullopt: that axis stays).
struct GoToStage {
    QString text;  ///< "retract Z to 1000.0 nm"
    std::array<std::optional<double>, 3> targets;
    /// The axes whose arrival ends the stage (X/Y's stage holds Z, and does not wait on it).
    std::array<bool, 3> judged{true, true, true};
    /// A retract has arrived at its target, or where the output reaches 0 V (the stack's
    /// shortest: retracted as far as it goes).
    bool retract = false;
};

class Positioner : public QObject {
    Q_OBJECT
public:
    static constexpr int kManipulators = 4;

    explicit Positioner(AppSession& session, QObject* parent = nullptr);
    ~Positioner() override;
    AppSession& session() const { return session_; }

    // --- checks and moves
    /// Why a closed-loop move of the channel to `nm` would be refused (empty: it would
    /// not): not connected, an experiment runs, the loop is open, beyond the soft limits.
    QString checkMove(int channel, double nm) const;
    /// A closed-loop move of one axis; false and *why when refused before sending.
    bool moveAxis(int channel, double nm, QString* why = nullptr);
    /// The straight-line move of a manipulator's three axes, checked on each axis first.
    bool moveManipulator(int manipulator, const std::array<double, 3>& nm, QString* why = nullptr,
                         device::Controller::Done done = {});
    /// Open loop to a displacement through the channel's PI inverse (LoopMode::Inverse).
    bool positionOpenLoop(int channel, double nm, QString* why = nullptr);
    /// Moves the axis's target by `deltaNm` (see the header comment); true when sent or
    /// (auto-repeat) dropped while the axis catches up, false and *why when refused.
    bool jog(int channel, double deltaNm, bool autoRepeat = false, QString* why = nullptr);
    /// Where the axis is going: the last target sent from here while it moves, else the
    /// setpoint the controller last reported.
    double target(int channel) const;
    /// The last target sent from here (a move, a jog, a go-to, the controller's move
    /// state read back), while the axis's loop stays closed; none otherwise.
    std::optional<double> commandedTarget(int channel) const;
    /// Stops the manipulator's three axes (decelerating) and its go-to sequence.
    void stop(int manipulator);

    // --- the loop
    LoopMode loopMode(int channel) const;
    /// Why the channel cannot be put in `mode` (empty: it can): Closed needs a design on
    /// the controller, Inverse a PI model.
    QString checkLoopMode(int channel, LoopMode mode) const;
    /// Closed: the loop closes on the present position (bumpless); Open: loop and inverse
    /// off, the output holds; Inverse: loop off, inverse on.
    bool setLoopMode(int channel, LoopMode mode, QString* why = nullptr);

    // --- soft limits (sent to the controller, which refuses moves beyond them)
    /// The controller's limits of the channel as last read (nullopt until read).
    std::optional<std::pair<double, double>> limits(int channel) const;
    bool setLimits(int channel, double minNm, double maxNm, QString* why = nullptr);

    // --- named positions (the session database)
    /// The manipulator's positions; Park and Work (named in the window's language, at the
    /// places session/positioner.cpp gives) are stored first when it has none.
    std::vector<store::PositionRecord> positions(int manipulator);
    /// Stores the manipulator's present setpoints (where its loops hold it) under `name`.
    bool saveCurrentAs(int manipulator, const QString& name, QString* why = nullptr);
    bool savePosition(const store::PositionRecord& p, QString* why = nullptr);
    bool renamePosition(qint64 id, const QString& name, QString* why = nullptr);
    bool deletePosition(qint64 id, QString* why = nullptr);

    // --- go to, in the safe order
    double retractNm() const { return retractNm_; }
    void setRetractNm(double nm) { retractNm_ = nm; }
    /// The stages a go-to from where the manipulator is now would run (shown before it runs).
    std::vector<GoToStage> goToPlan(int manipulator, const std::array<double, 3>& target) const;
    /// Starts the sequence; false and *why when a stage would be refused (nothing sent).
    bool goTo(int manipulator, const std::array<double, 3>& target, QString* why = nullptr);
    bool goToRunning(int manipulator) const;

    /// Manipulator m's channels: 3m-2, 3m-1, 3m.
    static int channelOf(int manipulator, int axis) { return 3 * (manipulator - 1) + axis + 1; }

Q_SIGNALS:
    /// A go-to stage started (1-based).
    void goToStageStarted(int manipulator, int stage, int stages, const QString& text);
    /// The go-to ended: arrived, or not and why (where each axis stopped is in the text).
    void goToEnded(int manipulator, bool arrived, const QString& text);
    void positionsChanged(int manipulator);
    /// The loop mode of a channel was changed from here.
    void loopModeChanged(int channel);

private:
    struct GoTo {
        std::vector<GoToStage> stages;
        std::size_t stage = 0;
        bool moveInFlight = false;
        bool queryInFlight = false;
        int railPolls = 0;  ///< consecutive polls with an axis off target at 0 V or 150 V
        quint64 id = 0;
    };
    void startStage(int manipulator);
    void pollGoTo();
    void endGoTo(int manipulator, bool arrived, const QString& text);
    void forgetTargets(int channel);
    /// Runs `change` on the store and signals the list of the position's manipulator.
    bool changePosition(qint64 id, const std::function<bool(store::SessionStore&)>& change,
                        QString* why);
    QString whereText(int manipulator) const;

    AppSession& session_;
    std::map<int, double> targets_;  // by channel: the last target sent from here
    std::map<int, bool> inverseOn_;  // by channel: the PI inverse's state (HYST:STAT)
    std::map<int, GoTo> goTos_;      // by manipulator
    quint64 nextGoTo_ = 1;
    double retractNm_ = 2000.0;
    QTimer goToTimer_;
};

QString loopModeName(LoopMode mode);

}  // namespace piezo::session
