#pragma once
// The paper's procedures (section II, last paragraph) as cancellable, non-blocking state
// machines on the Qt event loop. Each one validates its parameters before anything moves,
// drives the device through DeviceClient callbacks only (no waits), reads its data back
// through the device recorder, and leaves the channel safe - sequence aborted, open loop,
// 0 V - however it ends. Results are JSON objects, stored as a run when a session store
// is attached. See docs/experiments.md.
#include "device/controller.h"
#include "device/device_client.h"
#include "device/recorder_stream.h"
#include "protocol/contract.h"

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <vector>

namespace piezo::store {
class SessionStore;
class SessionWriter;
}  // namespace piezo::store

namespace piezo::experiment {

using protocol::kChannelCount;
using protocol::kDacMax;
using protocol::kVoltsPerCode;
inline constexpr double kFullScaleVolts = protocol::kVoltMax;

/// Every kind of experiment, in the order of the operator's day; each registers in kinds.h.
enum class Kind { Init, Sweep, Step, Verify, ClosedLoop, Identify };
/// The run type of a kind ("closed-loop" for Kind::ClosedLoop), from its registry entry.
QString kindName(Kind id);

// Where an experiment stands; Cancelled and Failed both leave the device safe.
enum class Status { Idle, Running, Completed, Cancelled, Failed };
const char* statusName(Status s);

// Base of every experiment: the life cycle, the device helpers and the store hand-off.
class Experiment : public QObject {
    Q_OBJECT
public:
    Experiment(device::DeviceClient& client, int channel, QObject* parent = nullptr);
    ~Experiment() override;

    virtual QString kind() const = 0;            // "init", "sweep", ... (the run type)
    virtual QJsonObject parameters() const = 0;  // as validated, for the run record
    // Empty when the parameters are usable, else one sentence naming the parameter and
    // its limit. start() refuses to move anything unless this is empty.
    QString validate() const;

    // Validates, then starts; false (and failed()) when the parameters are refused.
    bool start();
    // Stops what is running and makes the channel safe; failed("cancelled") follows.
    void cancel();

    Status status() const { return status_; }
    int channel() const { return channel_; }
    const QJsonObject& result() const { return result_; }
    const QString& failureReason() const { return failure_; }
    QStringList warnings() const { return warnings_; }

    // Optional: stores the run (parameters, status, result) and every recorded sample.
    // The store is used from this thread only; the writer from any.
    void attachStore(store::SessionStore* store, store::SessionWriter* writer);
    qint64 runId() const { return runId_; }

Q_SIGNALS:
    void progress(double fraction, double etaSeconds, const QString& message);
    void finished(const QJsonObject& result);
    void failed(const QString& reason);
    // Every record the experiment read from the device (to plots and the store).
    void recorded(int channel, const std::vector<piezo::device::Record>& batch);

protected:
    virtual QString validateParameters() const = 0;
    virtual void begin() = 0;    // first step after validation and the safe start
    virtual void onStopped() {}  // release sub-objects (recorder, timers) on any end
    // What a run that did not complete had measured (stored with its failed status, so
    // an interrupted run still says how far it got); empty: nothing.
    virtual QJsonObject partialResult() const { return {}; }
    store::SessionStore* sessionStore() const { return store_; }

    // A callback for a device write: on the device's refusal the experiment fails with
    // "<what> failed: <reason>", else `next` runs (both only while this run is alive).
    device::Controller::Done step(const QString& what, std::function<void()> next);
    // The same for a typed query through device::Controller.
    template <typename T>
    device::Controller::Value<T> value(const QString& what, std::function<void(const T&)> next) {
        const int gen = generation_;
        return [this, gen, what, next = std::move(next)](std::optional<T> v, const QString& error) {
            if (gen != generation_ || !active())
                return;
            if (!v)
                return failFromDevice(
                    tr("%1 failed: %2").arg(what, error.isEmpty() ? tr("no answer") : error));
            next(*v);
        };
    }
    // Starts the recorder for this channel with one record every `decimation` ticks;
    // records older than `fromTick` are dropped (another run's leftovers).
    void startRecorder(int decimation, quint64 fromTick,
                       std::function<void(const std::vector<device::Record>&)> onRecords);
    void stopRecorder();

    void reportProgress(double fraction, const QString& message);
    void addWarning(const QString& w) { warnings_ << w; }
    void complete(QJsonObject result);  // makes the channel safe, then finished()
    void fail(const QString& reason);   // makes the channel safe, then failed()
    bool active() const { return status_ == Status::Running; }
    device::DeviceClient& client_;
    device::Controller device_{client_};  // every command goes through the typed API
    const int channel_;
    double servoRateHz_ = 1000.0;  // read from the device before begin()

private:
    void end(Status status, const QString& reason);
    void onLinkState(device::DeviceClient::State state);
    // A refused or unanswered command: reported one event-loop turn later, so that a
    // lost link (whose replies fail before the client changes state) is named as such.
    void failFromDevice(const QString& reason);
    void finishRunInStore();

    Status status_ = Status::Idle;
    QJsonObject result_;
    QString failure_;
    QStringList warnings_;
    int generation_ = 0;  // callbacks from an earlier life are ignored
    std::unique_ptr<device::RecorderStream> recorder_;
    QElapsedTimer wall_;
    store::SessionStore* store_ = nullptr;
    store::SessionWriter* writer_ = nullptr;
    qint64 runId_ = -1;
    bool storeConnected_ = false;  // one sample hand-off however often start() runs
};

}  // namespace piezo::experiment
