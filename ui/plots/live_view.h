#pragma once
// The live view: displacement (left axis, nm) and output voltage (right axis, V) of the
// live channels against device time. The operator picks the channels drawn (the selected
// one and any others, M1's X, Y and Z together for example) and the record rate; the
// link's budget says what it made of them, and the choice is kept in the settings. New
// samples only mark the view dirty; it repaints when the newest data have moved about a
// pixel (4-30 times a second) from min/max traces (data::MinMaxTrace), so a 10-minute
// history of three 1 kHz channels costs what the pixels cost.
// Pause freezes the view (the data keep arriving); zooming with the mouse pauses too, Resume
// returns to following the newest data. The vertical axis grows at once and shrinks only when the
// data use less than half of it, so it does not jump.
#include "data/minmax_trace.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <map>
#include <memory>

class QComboBox;
class QLabel;
class QPushButton;
class QToolButton;
class QwtPlot;

namespace piezo::session {
class AppSession;
}

namespace piezo::ui {

class TraceItem;

class LiveView : public QWidget {
    Q_OBJECT
public:
    /// `compact`: no tool row (the dock's small view).
    explicit LiveView(session::AppSession& session, bool compact = false,
                      QWidget* parent = nullptr);
    ~LiveView() override;

    void setHistorySeconds(double s);
    double historySeconds() const { return historyS_; }
    void setPaused(bool paused);
    /// The left axis in sensor counts instead of nm.
    void setShowCounts(bool counts);
    bool paused() const { return paused_; }
    QwtPlot* plot() const { return plot_; }
    /// The tool row's channel menu (one checkable action per channel), the record rate and
    /// what the link's budget made of it; null in the compact view.
    QToolButton* channelsButton() const { return channelsButton_; }
    QComboBox* rateCombo() const { return rateCombo_; }
    QLabel* planLabel() const { return planLabel_; }
    /// Draws these channels (the selected one always) at `hz` records per second and keeps
    /// the choice in the settings.
    void setLiveChoice(const QList<int>& channels, double hz);

    // Figures for the self-test and the docs.
    struct Figures {
        std::size_t repaints = 0;
        double meanPaintMs = 0, maxPaintMs = 0;
        double latencyMeanMs = 0, latencyP95Ms = 0;  ///< device time, newest sample -> drawn
        std::size_t points = 0;                      ///< points held across traces
    };
    Figures figures() const;
    void resetFigures();
    /// Newest value of a channel on the left axis (nm, or counts with setShowCounts), NaN
    /// when none.
    double latestPositionNm(int channel) const;
    double latestVolts(int channel) const;
    std::size_t pointCount(int channel) const;

private:
    struct Traces {
        data::MinMaxTrace position, volts;
        TraceItem* positionItem = nullptr;
        TraceItem* voltsItem = nullptr;
        std::uint64_t next = 0;  // next sequence to read from the session's buffer
    };
    void syncChannels();
    void updateChoiceWidgets();
    Traces& traces(int channel);
    void pull(int channel);
    void repaint();
    void followScales();

    session::AppSession& session_;
    QwtPlot* plot_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QComboBox* historyCombo_ = nullptr;
    QLabel* readout_ = nullptr;
    std::map<int, std::unique_ptr<Traces>> traces_;
    double historyS_ = 120.0;
    bool paused_ = false;
    bool compact_ = false;
    bool showCounts_ = false;
    QComboBox* unitCombo_ = nullptr;
    QToolButton* channelsButton_ = nullptr;
    QComboBox* rateCombo_ = nullptr;
    QLabel* planLabel_ = nullptr;
    bool dirty_ = false;
    double yLo_ = 0, yHi_ = 0;
    QTimer frameTimer_;
    // Figures.
    std::size_t repaints_ = 0;
    double paintMsSum_ = 0, paintMsMax_ = 0;
    std::vector<float> latencyMs_;
};

}  // namespace piezo::ui
