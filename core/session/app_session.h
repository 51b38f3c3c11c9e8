#pragma once
// The application session: everything the operator's window works with that is not a
// widget. It owns the device client and its typed controller, the live recorder stream
// and one sample buffer per channel, the session database and its writer, the current
// channel, and the experiments that run. Pages observe it through signals and call it;
// none of them knows SCPI, links or SQL (after PulseView's pv::Session). Everything runs
// on the thread that created it (the GUI thread): every call returns at once, outcomes
// arrive as signals.
//
// Live data: the recorder stream pulls the live channels at the live rate. While an
// experiment runs on a channel, that channel's buffer is fed by the experiment's own
// records instead (the device's recorder has one cursor per connection and one
// decimation for all channels), and the other live channels keep streaming at whatever
// rate the experiment set. A controller that restarts (its clock goes back) clears the
// channel's buffer; a gap (lost records, a reconnect) starts a new trace segment. Both
// are said in the event log.
#include "data/sample_buffer.h"
#include "device/controller.h"
#include "device/device_client.h"
#include "device/recorder_stream.h"
#include "experiment/catalog.h"
#include "session/servo_design.h"

#include <QDateTime>
#include <QJsonObject>
#include <QObject>
#include <QTimer>

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>

namespace piezo::store {
class SessionStore;
class SessionWriter;
}  // namespace piezo::store

namespace piezo::session {

/// One line of the event log.
struct Event {
    QDateTime when;
    QString text;
    enum class Level { Info, Warning, Error } level = Level::Info;
};

/// The model the session controls with, per channel: chosen on the identification page
/// ("Use for control") or typed on the tuning page, stored in the session file (a
/// calibration of kind "model") so that reopening the session restores the choice.
struct ActiveModel {
    ident::TransferFunction model;  ///< DAC codes -> sensor counts about the rest point, s
    QString label;                  ///< "2p1z", "eq. (1)", "typed"
    QString source;                 ///< "step run 3, channel 1", "step.csv"
    std::optional<qint64> runId;
    double fitPercent = std::numeric_limits<double>::quiet_NaN();
    /// R² % on the same record (NaN when unknown); a session stored before R² was kept
    /// gives it from fitPercent (ident::r2PercentFromFit, exact on the same record).
    double r2Percent = std::numeric_limits<double>::quiet_NaN();
};

/// The active model kept in a calibration of kind "model" (AppSession::setActiveModel
/// writes it); none when the record holds no model.
std::optional<ActiveModel> activeModelFrom(const store::CalibrationRecord& c);

class AppSession : public QObject {
    Q_OBJECT
public:
    using State = device::DeviceClient::State;
    static constexpr int kChannels = protocol::kChannelCount;

    explicit AppSession(QObject* parent = nullptr);
    ~AppSession() override;

    // --- device
    /// Parses and connects; a bad address is an error event and returns false (and the
    /// sentence in *error).
    bool connectTo(const QString& address, QString* error = nullptr);
    void disconnectDevice();
    State state() const { return client_.state(); }
    bool connected() const { return client_.state() == State::Connected; }
    QString identity() const { return client_.identity(); }
    QString addressText() const { return client_.addressText(); }
    /// True while this window holds the controller's control lock.
    bool hasControl() const { return hasControl_; }
    device::DeviceClient& client() { return client_; }
    device::Controller& controller() { return device_; }

    // --- outputs of the current channel (host-side range checks in device::Controller)
    void setVoltage(double volts);
    /// The output the channel was last asked for (SOUR:VOLT?), for the window's field.
    void requestedVoltage(int channel, device::Controller::Value<double> done);
    void emergencyStop();  ///< every channel to open loop and 0 V; cancels experiments

    // --- channels
    int channel() const { return channel_; }
    void setChannel(int channel);
    const device::ChannelStatus& status(int channel) const;
    bool statusKnown() const { return statusKnown_; }

    // --- live data
    const data::SampleBuffer& buffer(int channel) const;
    /// Channels the live stream records (the current one is always among them).
    void setLiveChannels(QList<int> channels);
    QList<int> liveChannels() const;
    /// Records per second of device time asked from the recorder (1..1000 Hz).
    void setLiveRateHz(double hz);
    double liveRateHz() const { return liveRateHz_; }
    /// What the live stream's recorder plan chose for this link, one sentence (empty
    /// before the stream starts): over a serial line the rate and channels that fit.
    QString liveRecorderPlan() const { return liveRecorderPlan_; }
    /// The plan gave less than asked (a lower rate or fewer channels).
    bool liveRecorderLimited() const { return liveRecorderLimited_; }
    /// The device's servo rate (read at connection; 1 kHz until then).
    double servoRateHz() const { return servoRateHz_; }
    /// The embedded controller's clock, s (-1 for other links): for latency figures.
    double deviceSeconds() const;

    // --- session database
    /// Opens (or creates) a session file; on failure the previous one stays open.
    bool openSession(const QString& path, QString* error = nullptr);
    /// A new session file in the data folder.
    bool newSession(QString* error = nullptr);
    store::SessionStore* store() const { return store_.get(); }
    QString sessionPath() const;

    // --- experiments
    /// Builds an experiment from the catalog, stores its run and starts it. Null (and
    /// *error) when the values are refused, the channel is busy or nothing is connected.
    experiment::Experiment* startExperiment(const QString& kind, int channel,
                                            const experiment::ParameterValues& values,
                                            QString* error = nullptr);
    experiment::Experiment* runningExperiment(int channel) const;
    bool anyExperimentRunning() const;
    void cancelAll();

    // --- identified model and PID of a channel
    /// Makes `m` the channel's active model and stores it; false (and *error) when no
    /// session is open or the store refuses.
    bool setActiveModel(int channel, const ActiveModel& m, QString* error = nullptr);
    std::optional<ActiveModel> activeModel(int channel) const;
    /// Sends a design to the channel's servo as one act: the gains (kp, ki, kd, n, b, c),
    /// the reference path (sent and switched on) or, when `reference` is empty, the path
    /// switched off, and the PI inverse's state when the design has one; every step bumpless
    /// on the device. Then reads all of it back. Only when every part was accepted and reads
    /// back as sent is the change logged and stored as a PID trial with what the model
    /// predicted for it; when any part is refused or reads back otherwise, the design the
    /// channel ran before (read first) is sent back and `why` names the part that failed
    /// and whether the previous design was restored; no trial is stored. A path the host
    /// refuses (control::validateReferenceFilter) is refused before anything is sent.
    /// `done(ok, why, trialId)` arrives when the device has answered (trialId -1 when the
    /// session could not store it; why then says so).
    using Applied = std::function<void(bool ok, const QString& why, qint64 trialId)>;
    void applyServoDesign(int channel, const ServoDesign& design, const QJsonObject& predicted,
                          Applied done);
    /// The same for a design without an inverse state (left as the channel has it).
    void applyPidGains(int channel, const control::PidGains& gains,
                       const control::ReferenceFilter& reference, const QJsonObject& predicted,
                       Applied done);
    /// The last design this session applied to the channel (its PID trials of shape
    /// "applied"), for re-applying after the controller lost it; nullopt when none.
    std::optional<ServoDesign> lastAppliedDesign(int channel) const;
    /// Reads what the channel's servo runs (gains, the path when it is on, and the PI
    /// inverse's state).
    using DesignRead = std::function<void(std::optional<ServoDesign> design, const QString& why)>;
    void readServoDesign(int channel, DesignRead done);
    /// What the channel's servo runs as this session last knew it, the one source the
    /// pages take it from: read back (readServoDesign), applied from this window, or left
    /// by a closed-loop run that completed (its gains, the reference path switched off);
    /// none before any of these. servoDesignChanged() follows every change.
    const std::optional<ServoDesign>& servoDesign(int channel) const;

    // --- positioning (the controller's moves, on-target, limits; docs/protocol.md)
    /// A closed-loop move of a channel along its trajectory; refused (and logged) when not
    /// connected or the channel runs an experiment; the controller refuses an open loop or
    /// a target beyond the limits, and `done` says so.
    void moveTo(int channel, double nm, device::Controller::Done done = {});
    /// The straight-line move of manipulator m's three fine axes (channels 3m-2..3m).
    void moveManipulator(int manipulator, const std::array<double, 3>& nm,
                         device::Controller::Done done = {});
    /// Stops the channel's move (decelerating; a manipulator move stops on all three).
    void stopMove(int channel, device::Controller::Done done = {});
    void setPositioning(int channel, const device::PositioningSettings& settings,
                        device::Controller::Done done = {});

    // --- settings the controller keeps (*SAV / *RCL)
    void saveToController(int reg, device::Controller::Done done = {});
    void recallFromController(int reg, device::Controller::Done done = {});
    /// What each channel ran when last read: at connection, after the controller
    /// restarted and after a recall (read back, never assumed). Empty until read.
    const std::optional<device::ChannelSettings>& deviceSettings(int channel) const;
    /// Reads every channel's settings again; deviceSettingsRead() follows.
    void readDeviceSettings();

    // --- coarse axes (the Position page; numbered like the channels, M1 X = 1 ... M4 Z = 12;
    // open loop: the device times and counts the steps, nothing measures the slider)
    /// Starts a run of `steps` (signed: negative backward) on the coarse axis of `channel`
    /// at its frequency and amplitude, and follows it: the event log says when it starts
    /// and when it ends (all its steps made, or stopped after how many and why), with the
    /// device's step count; coarseRunStarted and coarseRunEnded say the same. Refused on the
    /// host like device::Controller::coarseStep; `done` carries the device's verdict on
    /// the start. A run started while another goes on replaces it.
    void coarseStep(int channel, qint64 steps, device::Controller::Done done = {});
    /// Stops the axis; the run's end is logged when the device reports it idle.
    void coarseStop(int channel, device::Controller::Done done = {});
    void coarseZero(int channel, device::Controller::Done done = {});
    void setCoarseFrequency(int channel, double hz, device::Controller::Done done = {});
    void setCoarseAmplitude(int channel, double volts, device::Controller::Done done = {});
    void coarseState(int channel, device::Controller::Value<device::CoarseState> done);
    void coarseCount(int channel, device::Controller::Value<qint64> done);
    void coarseSettings(int channel, device::Controller::Value<device::CoarseSettings> done);
    /// Simulator only (a real controller has no such query, and the value fails saying so).
    void simulatedCoarseTruePosition(int channel, device::Controller::Value<double> done);
    /// True while a run started from this window goes on on the channel's coarse axis.
    bool coarseRunning(int channel) const { return coarseRuns_.count(channel) > 0; }

    // --- event log
    void log(const QString& text, Event::Level level = Event::Level::Info);
    const std::vector<Event>& events() const { return events_; }

Q_SIGNALS:
    void stateChanged(piezo::device::DeviceClient::State state);
    void controlChanged(bool hasControl);
    void channelChanged(int channel);
    /// New samples in buffer(channel).
    void samplesArrived(int channel);
    /// buffer(channel) was cleared (restart, new connection).
    void bufferReset(int channel);
    void statusUpdated();
    void eventLogged(const piezo::session::Event& event);
    void sessionChanged(const QString& path);
    /// A run was added or finished in the store.
    void runsChanged();
    void experimentStarted(piezo::experiment::Experiment* experiment);
    /// After finished() or failed(); the experiment stays valid until the next one on
    /// its channel starts.
    void experimentEnded(piezo::experiment::Experiment* experiment);
    void activeModelChanged(int channel);
    /// A coarse run started from this window (coarseStep) runs on the channel's axis.
    void coarseRunStarted(int channel, qint64 steps);
    /// It ended: `complete` when all its steps were made (else it was stopped, replaced or
    /// the link was lost; the event log says which).
    void coarseRunEnded(int channel, bool complete);
    /// A new design runs on the channel (applied from this window).
    void pidApplied(int channel, const piezo::session::ServoDesign& design, qint64 trialId);
    /// The live stream started with this plan (liveRecorderPlan()).
    void liveRecorderPlanChanged(const QString& plan);
    /// servoDesign(channel) changed.
    void servoDesignChanged(int channel);
    /// deviceSettings() of every channel was read back.
    void deviceSettingsRead();
    /// emergencyStop() was called (before the controller has answered).
    void emergencyStopRequested();

private:
    /// Sends gains, path and inverse state in order; done(part, why): part empty when every
    /// command was accepted (the path's own read-back included), else the part refused.
    using SentDesign = std::function<void(const QString& part, const QString& why)>;
    void sendServoDesign(int channel, const ServoDesign& design, SentDesign done);
    void onStateChanged(State s);
    void takeControl();
    void restartStream();
    void append(int channel, const std::vector<device::Record>& batch);
    void markGap(int channel);
    void pollStatus();
    void onExperimentEnded(experiment::Experiment* e);
    bool attachStore(std::unique_ptr<store::SessionStore> s, QString* error);
    /// A coarse run this window follows until the device reports the axis idle.
    struct CoarseRun {
        quint64 id = 0;  ///< tells a late answer about an earlier run apart
        qint64 steps = 0;
        qint64 startCount = 0;
        bool countKnown = true;  ///< false once the count was zeroed during the run
        enum class Stop { None, Operator, EmergencyStop } stop = Stop::None;
        bool inFlight = false;
    };
    void pollCoarse();
    void endCoarseRun(int channel, quint64 id, qint64 count);
    /// The answer to a command, logged: `carried` (skipped when empty) and then `onOk` when
    /// it was carried out, else `refused` as an error, the controller's reason filling its
    /// last %-argument; then `done`.
    device::Controller::Done loggedReply(const QString& carried, const QString& refused,
                                         device::Controller::Done done,
                                         std::function<void()> onOk = {});
    /// loggedReply for a coarse axis's drive setting (`drive`: "500 Hz", "100 V").
    device::Controller::Done coarseDriveReply(int channel, const QString& drive,
                                              device::Controller::Done done);

    device::DeviceClient client_;
    device::Controller device_{client_};
    std::unique_ptr<device::RecorderStream> stream_;
    std::array<std::unique_ptr<data::SampleBuffer>, kChannels> buffers_;
    std::array<double, kChannels> lastT_{};
    std::array<std::uint32_t, kChannels> segment_{};
    std::array<bool, kChannels> gapPending_{};
    std::array<device::ChannelStatus, kChannels> status_{};
    bool statusKnown_ = false;
    bool statusInFlight_ = false;
    QTimer statusTimer_;
    QList<int> liveChannels_{1};
    double liveRateHz_ = 100.0;
    QString liveRecorderPlan_;
    bool liveRecorderLimited_ = false;
    double servoRateHz_ = 1000.0;
    int channel_ = 1;
    bool hasControl_ = false;
    std::unique_ptr<store::SessionStore> store_;
    std::unique_ptr<store::SessionWriter> writer_;
    std::map<int, std::unique_ptr<experiment::Experiment>> experiments_;  // by channel
    std::vector<Event> events_;
    mutable std::map<int, std::optional<ActiveModel>> activeModels_;  // cache of the store
    std::array<std::optional<device::ChannelSettings>, kChannels> deviceSettings_;
    std::array<std::optional<ServoDesign>, kChannels> servoDesigns_;
    void setServoDesign(int channel, const ServoDesign& design);
    /// readServoDesign without keeping what was read (the reads inside an apply, whose
    /// outcome decides what runs).
    void readDesign(int channel, DesignRead done);
    int settingsReadsPending_ = 0;
    quint64 settingsReadGeneration_ = 0;  ///< a newer read makes the older one's answers stale
    QString settingsReadReason_;

    std::map<int, CoarseRun> coarseRuns_;  // by channel
    quint64 nextCoarseRun_ = 1;
    QTimer coarseTimer_;
};

/// "M1 X" ... "M4 Z": the paper's four manipulators times three axes.
QString channelName(int channel);

}  // namespace piezo::session
