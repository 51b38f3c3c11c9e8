#pragma once
// The PC/104 protocol as typed calls: voltage, DAC code, position, servo and PID gains,
// sequences, recorder, lock, watchdog, emergency stop. Every call is asynchronous over a
// DeviceClient (writes are checked with SYST:ERR?, so the callback learns the device's
// verdict); values the host can check against the device's fixed limits (0-150 V, the
// 16-bit DAC, non-negative gains) are refused before anything is sent, with the same
// kind of Reply, delivered through the event loop like every other outcome.
#include "control/pid.h"
#include "control/prandtl_ishlinskii.h"
#include "control/reference_shaper.h"
#include "device/device_client.h"

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace piezo::device {

/// A channel's sensor calibration: position_nm = (counts - offsetCounts) * nmPerCount.
struct Calibration {
    double offsetCounts = 0;
    double nmPerCount = 1;
};

/// One channel's state read in a single line: where it is and how it is driven.
struct ChannelSnapshot {
    double counts = 0;
    Calibration calibration;
    double slewVoltsPerS = 0;
    double dacCode = 0;
};

/// What the channel overview shows of one channel.
struct ChannelStatus {
    double positionNm = 0;
    double volts = 0;  ///< output after the slew limit
    bool closedLoop = false;
    bool sequenceRunning = false;
    double setpointNm = 0;  ///< what the loop follows now (the move's trajectory point)
    bool moving = false;    ///< a move's trajectory has not reached its target
    bool onTarget = false;  ///< SERV:ONT?
};

/// How a channel positions (docs/protocol.md, "Positioning"): the move's trajectory
/// limits, the on-target test and the soft limits.
struct PositioningSettings {
    double velocityNmPerS = 0;       ///< 0: a move is a step
    double accelerationNmPerS2 = 0;  ///< 0: unlimited
    double onTargetWindowNm = 0;
    double onTargetTimeS = 0;
    double limitMinNm = 0, limitMaxNm = 0;
};

/// What a channel runs, read in one line: its design, its inverse and how it positions
/// (what *RCL or a restart left on it).
struct ChannelSettings {
    control::PidGains gains;
    bool referenceOn = false;
    int hysteresisOperators = 0;  ///< of the PI model it holds (0: none)
    bool hysteresisOn = false;
    /// How the inverse joins the servo (SERV:HYST:MODE).
    control::HysteresisMode hysteresisMode = control::HysteresisMode::Feedforward;
    PositioningSettings positioning;
    /// Gains other than the controller's power-on zeros.
    bool hasDesign() const { return gains.kp > 0 || gains.ki > 0 || gains.kd > 0; }
};

/// A move as the controller runs it.
struct MoveState {
    double targetNm = 0;
    double setpointNm = 0;
    double positionNm = 0;
    bool moving = false;
    bool onTarget = false;
};

/// A coarse stick-slip axis's run as the device reports it (COAR:STAT?).
struct CoarseState {
    bool moving = false;
    long stepsLeft = 0;  ///< signed: negative while the run steps backward
};

/// A coarse axis's drive: sawtooth periods per second and amplitude (COAR:FREQ?, AMPL?).
struct CoarseSettings {
    double frequencyHz = 0;
    double amplitudeVolts = 0;
};

/// A sequence's state with the device tick it was read at.
struct SequenceState {
    QString status;  ///< IDLE, RUNNING, DONE or ABORTED
    double progress = 0;
    quint64 tick = 0;
};

class Controller {
public:
    using Done = DeviceClient::Callback;
    template <typename T>
    using Value = std::function<void(std::optional<T> value, const QString& error)>;
    enum class Direction { Up, Down, UpDown };
    enum class Wave { Sine, Triangle };

    explicit Controller(DeviceClient& client) : client_(client) {}
    DeviceClient& client() const { return client_; }

    // Outputs and measurements (channels are 1-based).
    void setVoltage(int channel, double volts, Done done = {});
    void setDacCode(int channel, int code, Done done = {});
    void setSlew(int channel, double voltsPerSecond, Done done = {});
    void requestedVoltage(int channel, Value<double> done);  ///< SOUR:VOLT?
    void outputVoltage(int channel, Value<double> done);     ///< MEAS:VOLT?, after the slew limit
    void position(int channel, Value<double> done);          ///< nm
    void counts(int channel, Value<int> done);
    void calibration(int channel, Value<Calibration> done);
    void servoRate(Value<double> done);
    void deviceTick(Value<quint64> done);  ///< SYST:TICK?, servo ticks since power-on
    void channelSnapshot(int channel, Value<ChannelSnapshot> done);
    /// Channels 1..count in one line: position, output, loop state, sequence state.
    void overview(int count, Value<std::vector<ChannelStatus>> done);
    /// Abort the channel's sequence, open the loop, 0 V (in this order, in one line).
    void makeSafe(int channel, Done done = {});

    // Closed loop on the device, with the shared control::Pid.
    /// SERV:PID kp,ki,kd,n and SERV:PID:WEIG b,c in one line (bumpless on the device).
    void setPidGains(int channel, const control::PidGains& gains, Done done = {});
    /// The gains the channel's servo runs (kp, ki, kd, n, b, c), read back from the device.
    void pidGains(int channel, Value<control::PidGains> done);
    /// The reference path of a two-degree-of-freedom design (SERV:REF:FILT: setpoint
    /// filter, feedforward, impulse shaper), refused on the host when
    /// control::validateReferenceFilter refuses it or its line would pass the device's
    /// 4096 bytes; an empty filter clears the path (and switches it off). The write is
    /// checked by reading the filter back: `done` fails when the device runs another one.
    /// Bumpless on the device, also while the path is on.
    void setReferenceFilter(int channel, const control::ReferenceFilter& filter, Done done = {});
    /// The filter the channel holds (SERV:REF:FILT?; empty: none), whether or not it is on.
    void referenceFilter(int channel, Value<control::ReferenceFilter> done);
    /// Runs the reference path or not (SERV:REF:STAT; the device refuses ON without a
    /// filter). Bumpless on a running loop.
    void setReferenceState(int channel, bool on, Done done = {});
    void referenceState(int channel, Value<bool> done);
    void setServo(int channel, bool closed, Done done = {});
    void setSetpointNm(int channel, double nm, Done done = {});

    // Positioning in closed loop (docs/protocol.md, "Positioning").
    /// SERV:POS: a move along the channel's trajectory to `nm` (the loop must be on;
    /// the device refuses a target beyond the soft limits, -222 naming the limit).
    void moveTo(int channel, double nm, Done done = {});
    /// SERV:STOP: a running move decelerates and holds where it stops.
    void stopMove(int channel, Done done = {});
    void moveState(int channel, Value<MoveState> done);
    /// SERV:VEL, SERV:ACC, SERV:ONT:WIND, SERV:ONT:TIME and SERV:LIM in one line.
    void setPositioning(int channel, const PositioningSettings& s, Done done = {});
    void positioning(int channel, Value<PositioningSettings> done);
    void setLimits(int channel, double minNm, double maxNm, Done done = {});
    /// MAN:MOVE: manipulator m's three fine axes (channels 3m-2..3m) along one straight
    /// line, arriving together; every loop of the three must be on.
    void moveManipulator(int manipulator, const std::array<double, 3>& nm, Done done = {});
    void stopManipulator(int manipulator, Done done = {});
    void manipulatorPosition(int manipulator, Value<std::array<double, 3>> done);
    void manipulatorOnTarget(int manipulator, Value<bool> done);

    void channelSettings(int channel, Value<ChannelSettings> done);

    // Settings the controller keeps (IEEE 488.2 *SAV / *RCL, registers 0-9).
    void saveSettings(int reg, Done done = {});
    void recallSettings(int reg, Done done = {});
    /// SYST:REG:CAT?: the registers that hold settings.
    void savedRegisters(Value<std::vector<int>> done);
    /// *LRN?: the program of commands that restores the running settings.
    void learn(Value<QString> done);
    /// SYST:REG? r: the program a register holds.
    void registerProgram(int reg, Value<QString> done);

    // Hysteresis compensation on the device (docs/protocol.md, HYSTeresis).
    /// HYST:MOD with the model (thresholds in DAC codes, weights in counts per code, offset
    /// in counts), then HYST:MOD? read back and compared number for number: the callback's
    /// reply fails when the device holds anything but the model sent. Refused before
    /// sending when control::validateHysteresisModel refuses it; an empty model clears.
    void setHysteresisModel(int channel, const control::PrandtlIshlinskii& model, Done done = {});
    /// HYST:STAT: the model's inverse as feedforward under the servo and for setPositionNm.
    void setHysteresisState(int channel, bool on, Done done = {});
    /// SERV:HYST:MODE: how the inverse joins the servo. Every design the host makes is for
    /// the feedforward form (the Pid's output in codes), so the host names it with every
    /// design it runs through the inverse (docs/control.md, "Cascade or feedforward").
    void setHysteresisMode(int channel, control::HysteresisMode mode, Done done = {});
    /// SOUR:POS: open loop to a displacement through the inverse (needs the state on).
    void setPositionNm(int channel, double nm, Done done = {});

    // Sequences run by the device (volts in open loop, nm in closed loop; times in s).
    void startStep(int channel, double u0, double u1, double delayS, double holdS, Done done = {});
    void startStaircase(int channel, double start, double stop, double increment, double dwellS,
                        Direction direction, Done done = {});
    void startWave(int channel, Wave shape, double offset, double amplitude, double periodS,
                   int cycles, Done done = {});
    void abortSequence(int channel, Done done = {});
    void sequenceProgress(int channel, Value<double> done);
    void sequenceState(int channel, Value<SequenceState> done);
    /// The same sequences, started in the line that reads the device tick, so the caller
    /// knows the tick of the sequence's first sample; the value is that tick, or nullopt
    /// with the device's refusal.
    using Started = Value<quint64>;
    void startStepAt(int channel, double u0, double u1, double delayS, double holdS,
                     Started started);
    void startStaircaseAt(int channel, double start, double stop, double increment, double dwellS,
                          Direction direction, Started started);
    void startWaveAt(int channel, Wave shape, double offset, double amplitude, double periodS,
                     int cycles, Started started);

    // Coarse stick-slip axes (COARse<n>, numbered like the channels: the coarse positioner
    // of channel n's manipulator axis, M1 X = 1 ... M4 Z = 12). Open loop: the device times
    // the steps and counts them; nothing measures where the slider is. Channels outside
    // 1..12, more than 1e6 steps, a frequency below 1 Hz and an amplitude outside 0..150 V
    // are refused on the host; the device refuses a frequency above half its servo rate.
    /// A run of `steps` (signed: negative steps backward) at the axis's frequency and
    /// amplitude; it replaces a run in progress. 0 steps: nothing moves.
    void coarseStep(int channel, qint64 steps, Done done = {});
    /// The same, started in the line that reads the axis's step count, so the caller
    /// knows the count the run starts from; the value is that count, or nullopt with the
    /// device's refusal.
    void coarseStepAt(int channel, qint64 steps, Value<qint64> started);
    void coarseStop(int channel, Done done = {});
    /// Zeroes the step count (COAR:COUN?), the operator's open-loop estimate; moves nothing.
    void coarseZero(int channel, Done done = {});
    void setCoarseFrequency(int channel, double hz, Done done = {});
    void setCoarseAmplitude(int channel, double volts, Done done = {});
    void coarseState(int channel, Value<CoarseState> done);
    /// Signed steps made since the count was zeroed.
    void coarseCount(int channel, Value<qint64> done);
    void coarseSettings(int channel, Value<CoarseSettings> done);
    /// Simulator only (SIM:COAR:TRUE?, which a real controller does not have): where the
    /// virtual slider really is, nm from the middle of its travel, for judging the
    /// open-loop estimate. On a real controller the value fails, saying so.
    void simulatedCoarseTruePosition(int channel, Value<double> done);

    // Recorder.
    void startRecorder(int decimation, Done done = {});
    void stopRecorder(Done done = {});
    /// One REC<n>:DATA? block (decode with decodeRecorderBlock in recorder_stream.h).
    void recorderData(int channel, Done done);
    /// The same, at most `maxRecords` (1..20000) records: a slow line's pull cap.
    void recorderData(int channel, int maxRecords, Done done);

    // Safety and access.
    void setLock(bool take, Done done = {});
    void setWatchdog(double seconds, Done done = {});
    void emergencyStop(Done done = {});

private:
    void refuse(const Done& done, const QString& why);
    template <typename T>
    void refuseValue(const Value<T>& done, const QString& why);
    void startAt(const QString& sequence, Started started);
    static QString stepCommand(int ch, double u0, double u1, double delayS, double holdS);
    static QString staircaseCommand(int ch, double start, double stop, double inc, double dwellS,
                                    Direction d);
    static QString waveCommand(int ch, Wave shape, double offset, double amplitude, double periodS,
                               int cycles);
    /// Refuses a coarse axis outside 1..12 (true when refused).
    bool refuseCoarseAxis(int channel, const Done& done);
    template <typename T>
    bool refuseCoarseAxisValue(int channel, const Value<T>& done);
    template <typename T>
    void queryValue(const QString& command, Value<T> done,
                    std::function<std::optional<T>(const QString&)> parse);
    /// Writes `command`; when the device carried it out, `check` reads back what it now
    /// holds and answers `done` (the write's reply, or why the read-back differs).
    using Check = std::function<void(DeviceClient& client, const Reply& written, Done done)>;
    void writeAndCheck(const QString& command, Done done, Check check);
    /// A query of several joined answers: parse sees them split at ';', and only when there
    /// are exactly `fields`.
    template <typename T>
    void queryFields(const QString& command, int fields, Value<T> done,
                     std::function<std::optional<T>(const QStringList&)> parse);

    DeviceClient& client_;
};

}  // namespace piezo::device
