#pragma once
// The virtual PC/104 controller's firmware: per-channel output state and plant, the
// servo tick, and the SCPI command engine. It knows nothing of sockets or threads:
// transports call execute(), a ServoLoop calls tick(); both are thread-safe.
#include "plant/piezo_plant.h"
#include "protocol/scpi_error.h"
#include "protocol/scpi_parser.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace piezo::firmware {

struct FirmwareConfig {
    int channels = 12;
    double servoRateHz = 1000.0;
    std::string profile = "paper";
    double noiseRmsCounts = 12.0;  ///< 3 nm RMS at 0.25 nm per count
    std::uint64_t seed = 1;
    std::string serialNumber = "SIM0001";
};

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

private:
    struct Channel {
        plant::PiezoPlant plant;
        std::int32_t dacCode = 0;  ///< the commanded code the DAC outputs
        std::int32_t counts = 0;   ///< latest sensor reading
    };
    struct Session {
        std::deque<protocol::ScpiErrorEntry> errors;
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
    };

    void buildCommandTable();
    void dispatch(Session& s, const protocol::ScpiCommand& cmd, std::string& response);
    void pushError(Session& s, protocol::ScpiError code, std::string detail = {});
    bool requireParams(Context& c, std::size_t n);
    bool numberParam(Context& c, std::size_t index, double& value);
    void setDacCode(int channel, std::int32_t code);
    double positionNm(int channel) const;

    FirmwareConfig config_;
    mutable std::mutex mutex_;
    std::vector<Channel> channels_;
    std::map<int, Session> sessions_;
    int nextSession_ = 1;
    std::uint64_t ticks_ = 0;
    bool sensorFault_ = false;
    std::vector<Entry> table_;
    static constexpr std::size_t kErrorQueueSize = 32;
};

}  // namespace piezo::firmware
