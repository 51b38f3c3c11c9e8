#pragma once
// Link to the embedded virtual PC/104: the same Firmware and ServoLoop that piezosim
// serves over TCP, run in-process. Responses are delivered through the event loop,
// never from inside write(), so the client sees the same ordering as on a real link.
#include "link/device_address.h"
#include "link/link.h"
#include "protocol/line_assembler.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace piezo::firmware {
class Firmware;
class ServoLoop;
}  // namespace piezo::firmware

namespace piezo::link {

class SimLink : public Link {
    Q_OBJECT
public:
    SimLink(const SimOptions& options, double speed, bool sensorFault, QObject* parent = nullptr);
    ~SimLink() override;
    void open() override;
    void close() override;
    void write(const QByteArray& bytes) override;
    QString description() const override;
    /// The firmware lives as long as the link: a reopen finds it where it was.
    bool keepsDevice() const override { return true; }

    /// Before open(): run the servo thread real-time (firmware::ServoLoop::setRealtime);
    /// what the system granted is logged, and realtimeStatus() says it.
    void setRealtime(bool on) { realtime_ = on; }
    QString realtimeStatus() const { return realtimeStatus_; }

    /// The firmware behind the link (null until opened), for tests and fault injection.
    firmware::Firmware* firmware() const { return firmware_.get(); }
    /// Fault injection for tests: sees every command line before the firmware does; a
    /// reply it returns (the line's answer, LF included) is sent instead of the firmware's,
    /// which then never sees the line. Empty: every line goes to the firmware.
    using ReplyOverride = std::function<std::optional<std::string>(const std::string& line)>;
    void setReplyOverride(ReplyOverride f) { replyOverride_ = std::move(f); }
    /// The embedded controller's clock (ticks / servo rate), s; -1 before it is opened.
    /// Lets the GUI measure how old a sample is when it is drawn.
    double deviceSeconds() const;

private:
    SimOptions options_;
    double speed_;
    bool sensorFault_;
    std::unique_ptr<firmware::Firmware> firmware_;
    std::unique_ptr<firmware::ServoLoop> loop_;
    protocol::LineAssembler assembler_;
    int session_ = 0;
    bool realtime_ = false;
    QString realtimeStatus_;
    ReplyOverride replyOverride_;
};

}  // namespace piezo::link
