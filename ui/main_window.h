#pragma once
// PiezoDesk's main window: a shell over the application session (session/app_session.h).
// The connection bar; a step list and one page per step of the operator's day (Live,
// Position, Initialize, Sweep, Step test, Identify, Verify, Tune PID, Closed loop, Session);
// docks for the
// channel overview, the output panel with STOP, the event log and a small live view,
// whose layout is saved and restored. Device errors and link changes go to the status
// bar and the event log: nothing here opens a modal dialog, except the question before
// closing the window while an experiment runs.
#include "session/app_session.h"

#include <QMainWindow>

#include <map>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QMenu;
class QPlainTextEdit;
class QPushButton;
class QStackedWidget;
class QwtPlot;

namespace piezo::ui {

class ExperimentPage;
class IdentificationPage;
class LiveView;
class OnlineModelPanel;
class OutputPanel;
class PositionPage;
class SessionPage;
class TuningPage;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `sessionPath` empty: the last session of the settings, else a new one.
    explicit MainWindow(const QString& initialAddress, const QString& sessionPath = {},
                        QWidget* parent = nullptr);
    ~MainWindow() override;

    session::AppSession& session() { return session_; }
    device::DeviceClient& client() { return session_.client(); }
    LiveView* liveView() const { return liveView_; }
    OnlineModelPanel* onlinePanel() const { return onlinePanel_; }
    /// Shows or hides the online model under the live view.
    QPushButton* onlineToggle() const { return onlineToggle_; }
    SessionPage* sessionPage() const { return sessionPage_; }
    IdentificationPage* identificationPage() const { return identificationPage_; }
    TuningPage* tuningPage() const { return tuningPage_; }
    PositionPage* positionPage() const { return positionPage_; }
    ExperimentPage* experimentPage(const QString& kind) const;
    /// The output box: the voltage, Apply, Zero and the emergency stop.
    OutputPanel* outputPanel() const { return outputPanel_; }
    QLineEdit* addressEdit() const { return addressEdit_; }
    QListWidget* stepList() const { return steps_; }
    QPlainTextEdit* eventLog() const { return eventLog_; }

    /// The pages in the order of the step list, by object name ("live", "init", ...).
    QStringList pageNames() const;
    /// Shows a page by name; false for an unknown one.
    bool showPage(const QString& name);
    QWidget* page(const QString& name) const;

    /// Connects to the address in the connection bar.
    void connectToDevice();
    /// The tuning page with the channel's active model (after "Use for control").
    void openTuning(int channel);

protected:
    void closeEvent(QCloseEvent* event) override;
    /// Esc that no widget used (a popup, an editor) is the emergency stop.
    void keyPressEvent(QKeyEvent* event) override;

private:
    void buildUi();
    void buildMenus();
    void onStateChanged(device::DeviceClient::State s);
    void onEvent(const session::Event& e);
    void updateTitle();
    void updateRecentMenu();
    void openSessionFile(const QString& path);
    void exportCurrentPlot();
    void exportPlotAs(QwtPlot* plot);
    void writeReport();
    void exportSessionFolder();

    session::AppSession session_;
    QLineEdit* addressEdit_ = nullptr;
    QPushButton* connectButton_ = nullptr;
    QLabel* linkLamp_ = nullptr;
    QLabel* linkText_ = nullptr;
    QLabel* controlText_ = nullptr;
    QLabel* sessionLabel_ = nullptr;
    QListWidget* steps_ = nullptr;
    QStackedWidget* pages_ = nullptr;
    std::map<QString, QWidget*> pageByName_;
    QStringList pageOrder_;
    LiveView* liveView_ = nullptr;
    LiveView* dockLive_ = nullptr;
    OnlineModelPanel* onlinePanel_ = nullptr;
    QPushButton* onlineToggle_ = nullptr;
    SessionPage* sessionPage_ = nullptr;
    IdentificationPage* identificationPage_ = nullptr;
    TuningPage* tuningPage_ = nullptr;
    PositionPage* positionPage_ = nullptr;
    OutputPanel* outputPanel_ = nullptr;
    QPlainTextEdit* eventLog_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    bool liveDockHidden_ = false;  ///< hidden by the Live page, shown again when it is left
    bool closing_ = false;
    bool closeConfirmed_ = false;
};

}  // namespace piezo::ui
