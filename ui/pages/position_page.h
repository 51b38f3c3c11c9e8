#pragma once
// The Position page (issue 21): the operator's day in the SEM after tuning. The four
// manipulators as tabs (ui/widgets/manipulator_panel.h), the top view of their tips
// (ui/plots/top_view.h), the settings the controller keeps (Save to controller, and after
// a restart that lost the session's designs, the offer to re-apply them), and a keyboard
// jog that must be switched on: arrows = X/Y in the image frame, Page Up/Down = Z, Shift
// = x10, on the selected manipulator. Widgets and wiring only: session::Positioner does
// the work, through AppSession.
#include "session/positioner.h"

#include <QElapsedTimer>
#include <QWidget>

#include <array>

class QLabel;
class QPushButton;
class QStackedWidget;
class QTabWidget;

namespace piezo::ui {

class ManipulatorPanel;
class TopView;

class PositionPage : public QWidget {
    Q_OBJECT
public:
    explicit PositionPage(session::AppSession& session, QWidget* parent = nullptr);
    ~PositionPage() override;

    session::Positioner& positioner() { return positioner_; }
    ManipulatorPanel* panel(int manipulator) const { return panels_[manipulator - 1]; }
    int selectedManipulator() const;
    void selectManipulator(int manipulator);
    QTabWidget* manipulatorTabs() const { return tabs_; }
    QPushButton* keyboardJogButton() const { return keyboardJog_; }
    QPushButton* reapplyButton() const { return reapplyButton_; }
    QLabel* restartBanner() const { return banner_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* keepLabel() const { return keepLabel_; }
    /// Wall-clock milliseconds spent in refresh() (while shown: hidden, it does nothing)
    /// since the page was built, and how many.
    double refreshMs() const { return refreshNs_ / 1e6; }
    int refreshCount() const { return refreshCount_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void refresh();
    void checkLostDesigns();

    session::AppSession& session_;
    session::Positioner positioner_;
    QTabWidget* tabs_ = nullptr;
    QStackedWidget* details_ = nullptr;
    std::array<ManipulatorPanel*, 4> panels_{};
    TopView* topView_ = nullptr;
    QPushButton* keyboardJog_ = nullptr;
    QPushButton* saveButton_ = nullptr;
    QPushButton* reapplyButton_ = nullptr;
    QLabel* banner_ = nullptr;
    QWidget* bannerBox_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* keepLabel_ = nullptr;
    QList<int> lostChannels_;
    qint64 refreshNs_ = 0;
    int refreshCount_ = 0;
};

}  // namespace piezo::ui
