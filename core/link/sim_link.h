#pragma once
// Link to the embedded virtual PC/104: the same Firmware and ServoLoop that piezosim
// serves over TCP, run in-process. Responses are delivered through the event loop,
// never from inside write(), so the client sees the same ordering as on a real link.
#include "firmware/firmware.h"
#include "link/link.h"
#include "protocol/line_assembler.h"

#include <memory>

namespace piezo::firmware {
class ServoLoop;
}

namespace piezo::link {

class SimLink : public Link {
    Q_OBJECT
public:
    SimLink(const firmware::FirmwareConfig& config, double speed, bool sensorFault,
            QObject* parent = nullptr);
    ~SimLink() override;
    void open() override;
    void close() override;
    void write(const QByteArray& bytes) override;
    QString description() const override;

    /// Before open(): run the servo thread real-time (firmware::ServoLoop::setRealtime);
    /// what the system granted is logged, and realtimeStatus() says it.
    void setRealtime(bool on) { realtime_ = on; }
    QString realtimeStatus() const { return realtimeStatus_; }

    /// The firmware behind the link (null until opened), for tests and fault injection.
    firmware::Firmware* firmware() const { return firmware_.get(); }

private:
    firmware::FirmwareConfig config_;
    double speed_;
    bool sensorFault_;
    std::unique_ptr<firmware::Firmware> firmware_;
    std::unique_ptr<firmware::ServoLoop> loop_;
    protocol::LineAssembler assembler_;
    int session_ = 0;
    bool realtime_ = false;
    QString realtimeStatus_;
};

}  // namespace piezo::link
