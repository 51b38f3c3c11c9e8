#pragma once
// The virtual PC/104 controller's firmware: per-channel output state and plant, the
// servo tick, and the SCPI command engine. It knows nothing of sockets or threads:
// transports call execute(), a ServoLoop calls tick(); both are thread-safe.
#include "control/motion_profile.h"
#include "control/pid.h"
#include "control/reference_shaper.h"
#include "firmware/coarse_axis.h"
#include "firmware/recorder.h"
#include "firmware/sequence.h"
#include "plant/piezo_plant.h"
#include "protocol/scpi_error.h"
#include "protocol/scpi_parser.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace piezo::firmware {

/// Wake-up lateness of the real-time loop against its deadlines (microseconds).
struct JitterStats {
    double meanUs = 0, p99Us = 0, maxUs = 0;
    std::uint64_t wakeups = 0;
};

struct FirmwareConfig {
    int channels = 12;
    double servoRateHz = 1000.0;
    std::string profile = "paper";
    double noiseRmsCounts = 12.0;  ///< 3 nm RMS at 0.25 nm per count
    std::uint64_t seed = 1;
    std::string serialNumber = "SIM0001";
    double watchdogS = 2.0;                   ///< host watchdog, wall-clock seconds; 0 = off
    double slewVoltsPerS = 1000.0;            ///< output slew limit of every channel
    std::string token;                        ///< access token; empty = none required
    std::size_t recorderCapacity = 1u << 17;  ///< records per channel (131 s at 1 kHz)
    /// Where *SAV keeps its registers (written atomically); empty = in memory only.
    /// Register 0 is recalled from it at start.
    std::string stateFile;
};

/// Positioning defaults of every channel (docs/control.md, "Positioning"): a full-stroke
/// move of the `paper` stack under its tuned design stays inside the DAC's range.
inline constexpr double kDefaultVelocityNmPerS = 40.0;
inline constexpr double kDefaultAccelerationNmPerS2 = 4.0;
inline constexpr double kDefaultOnTargetWindowNm = 5.0;
inline constexpr double kDefaultOnTargetTimeS = 0.1;
/// SERV<n>:HYST:MODE at power-on. Feedforward: the form every design the host makes is for
/// (the Pid's gains in codes per count). docs/control.md, "The targets the stack cannot
/// come back to", has the measurement that chose it: with designs that keep off those
/// targets both forms settle the 10 um step within 1 % of each other and of the prediction.
inline constexpr control::HysteresisMode kDefaultHysteresisMode =
    control::HysteresisMode::Feedforward;
/// The on-target test filters the servo error with a first-order low-pass of this time
/// constant, so that sensor noise (3 nm RMS on the paper stack) does not hide arrival.
inline constexpr double kOnTargetFilterS = 0.02;
/// A move whose output has sat at 0 V or 150 V (see kRailBandCodes) this long, off target
/// and pushing beyond it, gets an event: the target lies beyond what the range reaches
/// from here (hysteresis and creep included).
inline constexpr double kRailEventS = 1.0;
/// "At the rail": the output, low-passed with this time constant, within kRailBandCodes of
/// 0 or 65535 while the error points beyond it. A loop with derivative action lifts its
/// output off code 0 in the sensor noise (the paper's gains, Kd = 1: codes 0..1324), so a
/// test for the exact code never fired there.
inline constexpr double kRailFilterS = 0.2;
inline constexpr double kRailBandCodes = 0.02 * 65535;  // 3 V
inline constexpr double kPositionBoundNm = 1e6;         ///< setpoints and limits within +-1 mm
inline constexpr int kStateRegisters = 10;              ///< *SAV / *RCL 0..9

class Firmware {
public:
    /// Throws std::invalid_argument with a clear message for a bad configuration.
    explicit Firmware(const FirmwareConfig& config);

    /// A connection's handle: its own error queue (and, later, lock and auth state).
    int openSession();
    void closeSession(int session);

    /// Executes one program line for `session`. Returns the response, LF-terminated,
    /// or an empty string when the line held no query.
    std::string execute(int session, std::string_view line);
    /// Queues -363 for a line that exceeded the transport's cap.
    void reportInputOverrun(int session);

    /// Advances every channel by one servo period.
    void tick();
    void tick(int count);

    std::uint64_t ticks() const;
    double servoRateHz() const { return config_.servoRateHz; }
    int channelCount() const { return config_.channels; }
    const FirmwareConfig& config() const { return config_; }
    std::string identity() const;

    /// Fault injection for self-tests: a failed sensor reads a constant 0.
    void setSensorFault(bool failed);

    /// Snapshot of one channel for tests and tools that run the firmware in-process.
    struct ChannelStatus {
        std::int32_t targetCode = 0;  ///< what the host asked for (open loop)
        std::int32_t dacCode = 0;     ///< what the DAC outputs now (after the slew limit)
        std::int32_t counts = 0;
        bool closedLoop = false;
        bool onTarget = false;
        bool moving = false;  ///< a move's trajectory has not reached its target
    };
    ChannelStatus channelStatus(int channel) const;  ///< 0-based
    /// What the firmware said at start (the register it recalled, a state file it set
    /// aside); every session gets these as events when it opens.
    std::vector<std::string> startupNotices() const;
    bool watchdogTripped() const;
    /// The session holding the control lock (SYST:LOCK), 0 when nobody does. Transports
    /// serve its lines first, so an observer's traffic never delays the controlling host.
    int lockHolder() const;

    /// The loop that drives tick() reports its jitter through this (SYST:JITT?).
    void setLoopStatsSource(std::function<JitterStats()> source);

private:
    struct Channel {
        Channel(plant::PiezoPlant p, control::Pid servo, Recorder r)
            : plant(std::move(p)), pid(servo), recorder(std::move(r)) {}
        plant::PiezoPlant plant;
        control::Pid pid;
        /// The reference path beside the Pid (SERV:REF): runs while referenceOn.
        control::ReferenceShaper shaper;
        control::ReferenceFilter referenceFilter;
        bool referenceOn = false;
        /// The hysteresis feedforward (HYST:MOD, HYST:STAT): its model follows every
        /// output; while on it is engaged under the Pid and in open-loop positioning.
        control::HysteresisFeedforward hysteresis;
        bool hysteresisOn = false;
        /// SERV:HYST:MODE: how the inverse joins the Pid under the servo (reference_shaper.h).
        control::HysteresisMode hysteresisMode = kDefaultHysteresisMode;
        /// The form the Pid ran last tick (cascade: its limits are targets, its output counts).
        bool cascadeActive = false;
        bool positionMode = false;  ///< open loop to positionCounts through the inverse
        double positionCounts = 0;
        Recorder recorder;
        std::int32_t targetCode = 0;  ///< open-loop request
        double dacCode = 0;           ///< DAC output, slew-limited (fractional between codes)
        std::int32_t counts = 0;      ///< latest sensor reading
        bool closedLoop = false;
        double setpointCounts = 0;
        double slewCodesPerTick = 0;
        enum class SeqState { Idle, Running, Done, Aborted };
        std::optional<Sequence> sequence;
        std::uint64_t sequenceStart = 0;
        SeqState sequenceState = SeqState::Idle;
        bool sequenceInNm = false;  ///< values are positions (closed loop, SOUR:POS), else volts
        // Positioning (motion_commands.cpp): the move's trajectory in nm, its limits, the
        // soft limits and the on-target test.
        control::MotionProfile motion;
        control::MotionLimits motionLimits{kDefaultVelocityNmPerS, kDefaultAccelerationNmPerS2};
        double limitMinNm = -kPositionBoundNm, limitMaxNm = kPositionBoundNm;
        double onTargetWindowNm = kDefaultOnTargetWindowNm;
        double onTargetTimeS = kDefaultOnTargetTimeS;
        double errorFilteredNm = 0;
        std::uint64_t inWindowTicks = 0;
        bool onTarget = false;
        bool arrivalPending = false;    ///< queue an event when the move is on target
        double outputFilteredCode = 0;  ///< the output through the rail filter
        std::uint64_t railTicks = 0;    ///< the output has sat at a rail (kRailBandCodes) this long
        bool railReported = false;      ///< this move's "beyond the range" event went out
        std::uint64_t moveStartTick = 0;
        std::uint64_t trajectoryEndTick = 0;
    };
    /// A manipulator's straight-line move of its three fine axes (MAN:MOVE): one profile
    /// on the path length, scaled onto the axes so that they arrive together.
    struct ManipulatorMove {
        bool active = false;
        std::array<double, 3> startNm{}, deltaNm{};
        double lengthNm = 0;
        control::MotionProfile path;
        control::MotionLimits limits;
        bool arrivalPending = false;
        std::uint64_t startTick = 0, trajectoryEndTick = 0;
    };
    struct Session {
        std::deque<protocol::ScpiErrorEntry> errors;
        bool authenticated = false;
        std::vector<std::uint64_t> recorderRead;  ///< per channel: next record to send
    };
    struct Context {
        Session& session;
        const protocol::ScpiCommand& cmd;
        int channel;  ///< 0-based
        std::string& response;
    };
    using Handler = std::function<void(Firmware&, Context&)>;
    struct Entry {
        std::vector<std::string> pattern;  ///< e.g. {"SOURce#", "VOLTage"}; '#' takes the channel
        Handler query;
        Handler set;
        bool protectedSet = true;       ///< the set form moves or reconfigures: needs control
        bool queryTakesParams = false;  ///< the query form checks its own parameters
    };

    void buildCommandTable();
    void dispatch(Session& s, const protocol::ScpiCommand& cmd, std::string& response);
    /// One parsed unit of a line: its parse error queued, or the command dispatched.
    void runUnit(Session& s, const protocol::ScpiUnit& unit, std::string& response);
    void pushError(Session& s, protocol::ScpiError code, std::string detail = {});
    bool requireParams(Context& c, std::size_t n);
    bool requireOpenLoop(Context& c);
    int sessionId(const Session& s) const;
    void addSafetyCommands();
    void addServoCommands();
    void addRecorderCommands();
    void addSequenceCommands();
    void addHysteresisCommands();
    void addMotionCommands();
    void addStateCommands();
    // Positioning (motion_commands.cpp).
    void startMove(int channel, double targetNm);
    /// SERV:POS (along the trajectory), SERV:COUN (a step: the setpoint is set at once).
    void moveCommand(Context& c, double targetNm, bool step = false);
    void advanceMotion();
    void manipulatorArrivals();
    void updateOnTarget(Channel& ch, int channel);
    void endMoves(int channel);
    bool withinLimits(Context& c, int channel, double nm);
    /// Open loop with a PI model and limits: false (and -222 naming the voltage) when the
    /// model puts the stack beyond the channel's limits at any of `codes`, played in turn
    /// from the outputs' memory. `what` leads the message ("the sequence's ").
    bool openLoopWithinLimits(Context& c, const std::vector<std::int32_t>& codes,
                              const char* what = "");
    double setpointNm(const Channel& ch) const;
    /// Where the channel is held: the target of its move in closed loop; in open loop
    /// where closing the loop would hold it (the measured position), not a setpoint the
    /// last loop left behind (SERV:TARG?, SERV:POS?, MAN:MOVE?).
    double heldNm(int channel) const;
    /// A sensor reading in counts as a position in nm, and back, by the channel's calibration.
    double nmFromCounts(const Channel& ch, double counts) const;
    double countsFromNm(const Channel& ch, double nm) const;
    // *SAV / *RCL (state_commands.cpp).
    std::string channelSettings(int channel) const;
    std::string settingsProgram() const;
    std::string recallProgram(const std::string& program);
    void loadStateFile();
    void addCoarseCommands();  ///< also builds coarse_, one axis per channel
    void setHysteresisOn(Channel& ch, bool on);
    /// Called every tick before the servo: when the Pid's form changes (cascade on or off),
    /// its limits follow (targets or codes) and it hands over without a bump.
    void updateServoForm(Channel& ch);
    void startSequence(Context& c, Sequence seq);
    void applySequence(Channel& ch);
    void finishSequenceIfOver(Channel& ch);
    /// MIN..MAX parameters, or -109 (fewer) or -108 (more) with `expected`.
    bool paramsBetween(Context& c, std::size_t min, std::size_t max, const std::string& expected);
    /// Parameter `index` as parsed into value, or `refusal` "'PARAM" + why.
    template <typename T>
    bool parsedParam(Context& c, std::size_t index, const std::optional<T>& parsed,
                     protocol::ScpiError refusal, const char* why, T& value);
    bool numberParam(Context& c, std::size_t index, double& value);
    bool boolParam(Context& c, std::size_t index, bool& value);
    /// What a numeric setting takes: lo..hi (lo itself refused when loOpen), only whole
    /// numbers when `whole`.
    struct Accepts {
        double lo, hi;
        bool loOpen = false;
        bool whole = false;
    };
    /// True when `accepts` takes v; otherwise -222 with `refusal`, in which "{}" stands for
    /// the parameter as sent.
    bool accepted(Context& c, double v, const Accepts& accepts, const std::string& refusal);
    /// A set form's one parameter: a number `accepts` takes (requireParams, numberParam,
    /// accepted), or a bool.
    bool numberSetting(Context& c, const Accepts& accepts, const std::string& refusal,
                       double& value);
    bool boolSetting(Context& c, bool& value);
    /// The entry of a number every channel has: the query formats it with `decimals`, the
    /// set form stores what `accepts` takes (numberSetting).
    using ChannelNumber = double& (*)(Channel&);
    static Entry channelNumberEntry(std::vector<std::string> pattern, ChannelNumber number,
                                    int decimals, Accepts accepts, std::string refusal);
    /// The entry of a channel's on/off state: the query answers 1 or 0, the set form calls
    /// `change` with the value sent when it differs from the present one.
    using ChannelSwitch = void (*)(Firmware&, Context&, Channel&, bool on);
    static Entry channelSwitchEntry(std::vector<std::string> pattern, bool Channel::*state,
                                    ChannelSwitch change);
    /// The query of a channel's position kept in sensor counts (its setpoint, its open-loop
    /// target), answered in nm to 3 decimals.
    static Handler nmQuery(double Channel::*counts);
    void setTargetCode(int channel, std::int32_t code);
    double positionNm(int channel) const;
    void rampAllToZero();
    void queueEventToAll(protocol::ScpiError code, const std::string& text);
    bool mayControl(int session) const { return lockHolder_ == 0 || lockHolder_ == session; }
    std::int32_t outputCode(const Channel& ch) const;
    /// A copy of a member of this firmware's state, read under its lock (for the getters
    /// called from other threads).
    template <typename T>
    T locked(const T& member) const {
        std::lock_guard lock(mutex_);
        return member;
    }

    FirmwareConfig config_;
    mutable std::mutex mutex_;
    std::vector<Channel> channels_;
    std::vector<CoarseAxis> coarse_;  ///< the coarse stick-slip axes, numbered like channels_
    std::map<int, Session> sessions_;
    int nextSession_ = 1;
    std::uint64_t ticks_ = 0;
    bool sensorFault_ = false;
    std::vector<Entry> table_;
    int lockHolder_ = 0;  ///< session holding control, 0 = nobody
    std::chrono::steady_clock::time_point lastCommand_;
    bool watchdogTripped_ = false;
    std::function<JitterStats()> loopStats_;
    bool recording_ = false;
    std::uint64_t recordDecimation_ = 1;
    std::vector<ManipulatorMove> manipulators_;
    double onTargetAlpha_ = 1.0;  ///< the on-target filter's coefficient per servo tick
    double railAlpha_ = 1.0;      ///< the rail filter's
    std::array<std::optional<std::string>, kStateRegisters> registers_;
    std::vector<std::string> startupNotices_;
    bool recalling_ = false;  ///< *RCL runs its program: the lock check is the caller's
    /// The lock execute() holds for the line: *SAV releases it while the file is written
    /// so that the servo tick never waits for a disk.
    std::unique_lock<std::mutex>* lineLock_ = nullptr;
    static constexpr std::size_t kErrorQueueSize = 32;
    static constexpr std::size_t kMaxRecordsPerRead = 20000;
    static constexpr double kMaxDurationS = 1e6;  ///< longest sequence segment (11.6 days)
};

}  // namespace piezo::firmware
