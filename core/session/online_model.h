#pragma once
// Online modeling (the paper's title; issue 12's "Online model"): the active model's
// structure re-identified on a sliding window of one channel's live record while the stack
// is excited, so that drift of the stack (creep, temperature) shows as drift of the fit,
// the DC gain and the dominant pole. No widgets: the live view's panel observes it.
//
// Every `periodS` of device time (the samples' time stamps, not the wall clock), once the
// channel's buffer holds `windowS` of data, the last `windowS` is copied, opened at the end
// of a held input level (windowRecord), checked (one trace segment, evenly sampled, enough
// samples, a moving input) and fitted by
// ident::estimate off the event-loop thread (data::runInBackground). One fit at a time: a
// period that comes while the previous fit still runs is skipped, and said so. Every
// attempt ends in fitted() or skipped(reason).
//
// Units of the fitted models: u in DAC codes (protocol::voltsToCode of the recorded
// volts), y in sensor counts, time in seconds; the DC gain is in counts per code.
//
// After a controller restart the buffer is reset and the device clock starts again, so the
// history's deviceTime can go back (the panel may clearHistory()).
#include "data/sample_buffer.h"
#include "ident/estimator.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <complex>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace piezo::session {

class AppSession;

struct OnlineModelOptions {
    ident::Structure structure{2, 1, false};  ///< the active model's structure
    double windowS = 60.0;                    ///< device time of data per fit
    double periodS = 10.0;                    ///< device time between fits
};

struct OnlineFit {
    double deviceTime = 0;         ///< s, end of the window
    double startTime = 0;          ///< s, first sample fitted (see windowRecord)
    ident::IdentifiedModel model;  ///< u in DAC codes, y in sensor counts, time in s
    double fitPercent = 0;
    double r2Percent = 0;               ///< R², the coefficient of determination, same window
    double dcGain = 0;                  ///< counts per code
    std::complex<double> dominantPole;  ///< the pole of least |Re| (slowest), 1/s
    int samples = 0;
    /// The window's length in the slowest time constant (timeConstantsIn).
    double windowTimeConstants = 0;
    /// A window shorter than this many of the fit's slowest time constants does not pin
    /// the DC gain: it is extrapolated past the record (a pole near 0 makes it anything).
    static constexpr double kPinnedTimeConstants = 3.0;
    bool dcGainPinned() const { return windowTimeConstants >= kPinnedTimeConstants; }
    /// A fit whose estimated initial state leaves twice the window's span (the window opened
    /// mid-motion and the start traded against the level, ident's startBeyondRecord): its
    /// DC gain is no measurement either.
    bool startWithinWindow() const { return !model.startBeyondRecord; }
    /// What the panel may hand to control: a pinned gain from a start inside the window.
    bool usableForControl() const { return dcGainPinned() && startWithinWindow(); }
};

/// How many of the slowest pole's time constants (-1 / Re p) a window of `windowS` holds:
/// infinite without a pole (p = 0 + 0i from dominantPole of a static gain is read as
/// none), 0 when that pole is on or right of the imaginary axis.
double timeConstantsIn(double windowS, std::complex<double> slowestPole, bool hasPoles = true);

enum class Excitation { Staircase, Sine };

class OnlineModel : public QObject {
    Q_OBJECT
public:
    /// Fits kept in history() (the oldest go first).
    static constexpr std::size_t kMaxHistory = 500;
    /// A window needs at least this many samples.
    static constexpr int kMinSamples = 20;
    /// Levels of one staircase cycle: 4 increments up from lowV to highV and back down.
    static constexpr int kStairIncrements = 4;

    /// `session` must outlive the model.
    explicit OnlineModel(AppSession& session, QObject* parent = nullptr);
    ~OnlineModel() override;  ///< raises the cancel flag of a fit still running

    /// Validated: refused options (see validate) keep the previous ones and the reason goes
    /// to the session's event log. Applies from the next period on.
    void setOptions(const OnlineModelOptions& o);
    const OnlineModelOptions& options() const { return options_; }
    /// Empty, or one sentence naming the bad field (structure, window, period). The window
    /// must hold at least kMinSamples at the session's live rate.
    QString validate(const OnlineModelOptions& o) const;

    /// Follows session.buffer(channel) from now on (what the buffer already holds counts
    /// towards the first window) and makes sure the live stream records the channel.
    /// Refused (false, *error) for a channel outside 1..12 or invalid options. Works
    /// while disconnected: the fits start when data comes.
    bool start(int channel, QString* error = nullptr);
    /// Stops following (a fit still running is cancelled and its result dropped) and stops
    /// an excitation this model started.
    void stop();
    bool running() const { return running_; }
    /// The channel followed (or last followed); before the first start, the session's
    /// current channel. excite() moves this channel.
    int channel() const;
    /// True while a fit runs on its worker.
    bool fitting() const { return fitInFlight_; }

    /// Excitation of channel() through device::Controller (a device sequence, NOT an
    /// experiment, so the live stream keeps recording the channel):
    ///  - Staircase: levels lowV, ..., highV (kStairIncrements equal increments) up and
    ///    back down (SEQ:STAIR ...,UPDOWN), 2 kStairIncrements + 1 levels each held
    ///    periodS / (2 kStairIncrements + 1), i.e. one cycle lasts periodS; the next cycle is
    ///    started when the device reports the previous one DONE.
    ///  - Sine: (lowV + highV)/2 + (highV - lowV)/2 sin(2 pi t / periodS), `cycles` periods
    ///    (SEQ:SINE). One frequency fixes the response at that frequency only: the DC gain
    ///    and poles of the fits are then not determined; the staircase is the excitation for
    ///    tracking them.
    /// Refused (false, *error) when not connected, without the control lock, while an
    /// experiment runs on the channel, volts outside 0..150 (or lowV >= highV), periodS <= 0
    /// or cycles < 1. The device's own verdict arrives later: a refusal or the end of the
    /// excitation goes to the session's event log and excitationChanged(false).
    bool excite(Excitation kind, double lowV, double highV, double periodS, int cycles,
                QString* error = nullptr);
    /// Aborts the excitation this model started (the output holds its last value).
    void stopExcitation();
    bool exciting() const { return exciting_; }

    const std::vector<OnlineFit>& history() const { return history_; }
    void clearHistory();

Q_SIGNALS:
    void fitted(const piezo::session::OnlineFit& fit);
    /// The window was not usable (gap/segment change, buffer reset, uneven sampling,
    /// constant input, too few samples, the previous fit still running, the estimation
    /// threw); one sentence.
    void skipped(const QString& reason);
    void excitationChanged(bool exciting);

private:
    void onSamples(int channel);
    void onBufferReset(int channel);
    void ensureLive();
    void refill();
    void ingest();
    void maybeAttempt();
    void attempt();
    void finishFit(std::uint64_t generation, double startTime, double deviceTime, int samples,
                   ident::IdentifiedModel model);
    void cancelFit();
    void startStairCycle();
    void pollExcitation();
    void endExcitation(const QString& why);

    AppSession& session_;
    OnlineModelOptions options_;
    bool running_ = false;
    int channel_ = 0;  // 0: never started
    // The mirror of the channel's buffer: the samples of the last windowS.
    std::deque<data::Sample> window_;
    std::uint64_t cursor_ = 0;  // next sequence number of the buffer to read
    double firstT_ = 0;         // first sample followed since start/reset/loss
    bool haveFirst_ = false;
    std::optional<double> nextDue_;  // device time of the next attempt
    // Fits: one in flight at a time; results of an older generation are dropped.
    std::uint64_t generation_ = 0;
    bool fitInFlight_ = false;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::vector<OnlineFit> history_;
    // Excitation.
    bool exciting_ = false;
    std::uint64_t exciteGeneration_ = 0;  // replies to an older excitation are ignored
    Excitation exciteKind_ = Excitation::Staircase;
    int exciteChannel_ = 0;
    int cyclesLeft_ = 0;  // staircase cycles still to start
    double stairLow_ = 0, stairHigh_ = 0, stairDwell_ = 0;
    bool pollInFlight_ = false;
    QTimer excitePoll_;
};

/// The identification record of a window of samples (oldest first): u =
/// protocol::voltsToCode(volts), y = counts, ts the sample time. It opens at the last sample
/// before the first input change when at least a quarter of the window follows it (at the
/// end of a held level: see the .cpp for why), else at the first sample;
/// *first (if given) receives that index. What it holds must be one trace segment, evenly
/// sampled (every step within ident::kMaxSampleJitter of the median), at least
/// OnlineModel::kMinSamples samples, with a moving input; nullopt and *why (one sentence)
/// otherwise.
std::optional<ident::IdentData> windowRecord(const std::vector<data::Sample>& window, QString* why,
                                             std::size_t* first = nullptr);
/// The estimation options of every online fit (the caller sets the cancel flag).
ident::EstimationOptions onlineEstimationOptions();
/// The pole of least |Re| (the slowest); 0 for a model without poles.
std::complex<double> dominantPole(const ident::TransferFunction& g);

}  // namespace piezo::session

Q_DECLARE_METATYPE(piezo::session::OnlineFit)
