#include "experiment/experiment.h"

#include "math/enum_names.h"

#include "store/session_store.h"
#include "store/session_writer.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace piezo::experiment {

constexpr math::EnumName<Status> kStatusNames[] = {
    {Status::Idle, "idle"},           {Status::Running, "running"},
    {Status::Completed, "completed"}, {Status::Cancelled, "cancelled"},
    {Status::Failed, "failed"},
};

const char* statusName(Status s) {
    return math::nameOf(kStatusNames, s);
}

Experiment::Experiment(device::DeviceClient& client, int channel, QObject* parent)
    : QObject(parent), client_(client), channel_(channel) {
    connect(&client_, &device::DeviceClient::stateChanged, this, &Experiment::onLinkState);
}

void Experiment::onLinkState(device::DeviceClient::State state) {
    if (!active() || state == device::DeviceClient::State::Connected)
        return;
    // The client reconnects by itself, but the run cannot continue: the device's watchdog
    // (or the lost lock holder) has already ramped the outputs to 0 V, so the data after
    // the gap would not belong to this run.
    fail(tr("lost the link to %1 during the run (the device ramps its outputs to 0 V)")
             .arg(client_.addressText()));
}

void Experiment::failFromDevice(const QString& reason) {
    const int gen = generation_;
    QTimer::singleShot(0, this, [this, gen, reason] {
        if (gen == generation_)
            fail(reason);
    });
}

Experiment::~Experiment() {
    // Destroyed while running (the owner quits): the device must not keep moving.
    if (status_ == Status::Running && client_.state() == device::DeviceClient::State::Connected)
        device_.makeSafe(channel_);
}

QString Experiment::validate() const {
    if (channel_ < 1 || channel_ > kChannelCount)
        return tr("channel must be 1..%1, not %2").arg(kChannelCount).arg(channel_);
    return validateParameters();
}

void Experiment::attachStore(store::SessionStore* store, store::SessionWriter* writer) {
    store_ = store;
    writer_ = writer;
}

bool Experiment::start() {
    if (status_ == Status::Running)
        return false;
    const QString invalid = validate();
    if (!invalid.isEmpty()) {
        status_ = Status::Failed;
        failure_ = invalid;
        Q_EMIT failed(invalid);
        return false;
    }
    if (client_.state() != device::DeviceClient::State::Connected) {
        status_ = Status::Failed;
        failure_ = tr("not connected to a device");
        Q_EMIT failed(failure_);
        return false;
    }
    status_ = Status::Running;
    ++generation_;
    result_ = {};
    failure_.clear();
    warnings_.clear();
    wall_.start();
    if (store_) {
        const auto id = store_->beginRun({kind(), parameters(), client_.identity()});
        runId_ = id ? *id : -1;
        if (!id)
            addWarning(tr("the run is not stored: %1").arg(store_->lastError()));
    }
    if (writer_ && runId_ >= 0 && !storeConnected_) {
        storeConnected_ = true;
        connect(this, &Experiment::recorded, this,
                [this](int ch, const std::vector<device::Record>& batch) {
                    std::vector<store::SampleRecord> rows;
                    rows.reserve(batch.size());
                    for (const auto& r : batch) {
                        store::SampleRecord s;
                        s.channel = ch;
                        s.t = r.t;
                        s.volts = r.volts;
                        s.dacCode = r.dacCode;
                        s.counts = r.counts;
                        s.positionNm = r.positionNm;
                        s.mode =
                            r.mode ? store::SampleMode::ClosedLoop : store::SampleMode::OpenLoop;
                        rows.push_back(s);
                    }
                    writer_->append(runId_, rows);
                });
    }
    // Control of the outputs for the whole run (another host's writes would corrupt the
    // data), then a safe start: whatever ran before is stopped.
    device_.setLock(true, step(tr("taking control of the device"), [this] {
                        device_.makeSafe(
                            channel_, step(tr("bringing channel %1 to 0 V").arg(channel_), [this] {
                                device_.servoRate(value<double>(tr("reading the servo rate"),
                                                                [this](double rate) {
                                                                    servoRateHz_ = rate;
                                                                    begin();
                                                                }));
                            }));
                    }));
    return true;
}

void Experiment::cancel() {
    if (status_ != Status::Running)
        return;
    end(Status::Cancelled, tr("cancelled"));
}

device::Controller::Done Experiment::step(const QString& what, std::function<void()> next) {
    const int gen = generation_;
    return [this, gen, what, next = std::move(next)](const device::Reply& r) {
        if (gen != generation_ || !active())
            return;
        if (!r.ok)
            return failFromDevice(
                tr("%1 failed: %2").arg(what, r.error.isEmpty() ? r.text : r.error));
        if (next)
            next();
    };
}

void Experiment::startRecorder(int decimation, quint64 fromTick,
                               std::function<void(const std::vector<device::Record>&)> onRecords) {
    stopRecorder();
    recorder_ = std::make_unique<device::RecorderStream>(client_, QList<int>{channel_}, decimation);
    connect(recorder_.get(), &device::RecorderStream::failed, this,
            [this](const QString& reason) { failFromDevice(tr("recorder: %1").arg(reason)); });
    connect(recorder_.get(), &device::RecorderStream::gap, this, [this](int, quint64 lost) {
        addWarning(tr("the device lost %1 records (the host read too slowly)").arg(lost));
    });
    connect(recorder_.get(), &device::RecorderStream::records, this,
            [this, fromTick, onRecords = std::move(onRecords)](
                int ch, const std::vector<device::Record>& batch) {
                if (!active())
                    return;
                std::vector<device::Record> fresh;
                fresh.reserve(batch.size());
                for (const auto& r : batch)
                    if (r.tick >= fromTick)
                        fresh.push_back(r);
                if (fresh.empty())
                    return;
                Q_EMIT recorded(ch, fresh);
                onRecords(fresh);
            });
    recorder_->start();
}

void Experiment::stopRecorder() {
    if (!recorder_)
        return;
    recorder_->stop();
    recorder_.release()->deleteLater();  // may be inside its own signal
}

void Experiment::reportProgress(double fraction, const QString& message) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    const double elapsed = wall_.elapsed() / 1000.0;
    const double eta = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : -1.0;
    Q_EMIT progress(fraction, eta, message);
}

void Experiment::complete(QJsonObject result) {
    if (!active())
        return;
    result_ = std::move(result);
    if (!warnings_.isEmpty())
        result_.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(warnings_));
    end(Status::Completed, {});
}

void Experiment::fail(const QString& reason) {
    if (!active())
        return;
    end(Status::Failed, reason);
}

void Experiment::end(Status status, const QString& reason) {
    ++generation_;
    // The verdict first, so a sub-experiment's failed() during onStopped() finds this one
    // no longer active.
    status_ = status;
    failure_ = reason;
    stopRecorder();
    onStopped();
    // Safe state first, then the verdict: a caller that quits on finished()/failed()
    // must find the channel at 0 V. A dead link cannot be made safe from here; the
    // device's watchdog does that.
    auto announce = [this, status, reason] {
        finishRunInStore();
        if (status == Status::Completed)
            Q_EMIT finished(result_);
        else
            Q_EMIT failed(reason);
    };
    if (client_.state() != device::DeviceClient::State::Connected) {
        announce();
        return;
    }
    device_.makeSafe(channel_, [this](const device::Reply& r) {
        if (!r.ok)
            addWarning(tr("making channel %1 safe failed: %2").arg(channel_).arg(r.error));
    });
    device_.setLock(false, [announce](const device::Reply&) { announce(); });
}

void Experiment::finishRunInStore() {
    if (!store_ || runId_ < 0)
        return;
    if (writer_)
        writer_->flush();
    if (status_ == Status::Completed) {
        store_->setRunResult(runId_, result_);
    } else {
        QJsonObject partial = partialResult();
        if (!partial.isEmpty()) {
            partial.insert(QStringLiteral("partial"), true);
            store_->setRunResult(runId_, partial);
        }
    }
    const auto st = status_ == Status::Completed   ? store::RunStatus::Completed
                    : status_ == Status::Cancelled ? store::RunStatus::Cancelled
                                                   : store::RunStatus::Failed;
    store_->finishRun(runId_, st, failure_);
}

}  // namespace piezo::experiment
