#pragma once
// One manipulator on the Position page: its three fine axes (position, target, Go, loop
// mode, on-target lamp, output/travel bar, jog -/+, coarse estimate), the manipulator's Go
// and Stop, the jog step, and three tabs: stored positions (Go to in the safe order),
// the coarse stick-slip axes, the soft limits. Widgets and wiring only: what it does goes
// through session::Positioner and session::AppSession.
#include "session/positioner.h"

#include <QWidget>

#include <array>
#include <optional>

class QAbstractButton;
class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTabWidget;

namespace piezo::ui {

class AxisBar;

class ManipulatorPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kJogSteps[] = {1, 10, 100, 1000};

    ManipulatorPanel(session::Positioner& positioner, int manipulator, QWidget* parent = nullptr);
    int manipulator() const { return manipulator_; }

    /// Refreshes every readout from the session's status (the page calls it at 4 Hz).
    void refresh();
    /// The jog step (nm) chosen (shared by the four panels through the page).
    double jogStepNm() const;
    void setJogStepNm(double nm);
    /// A jog in the SEM image's frame (arrow keys): du, dv in steps, turned by the rotation.
    void jogImage(double du, double dv, bool autoRepeat);
    void jogZ(double steps, bool autoRepeat);
    void loadPositions();
    /// Says what happened (or, as an error, what was refused) in the page's message line.
    void say(const QString& text, bool error);

    // For tests and the self-test: the widgets an operator uses.
    QLabel* positionLabel(int axis) const { return axes_[axis].position; }
    QLineEdit* targetEdit(int axis) const { return axes_[axis].target; }
    QPushButton* goButton(int axis) const { return axes_[axis].go; }
    QComboBox* loopCombo(int axis) const { return axes_[axis].loop; }
    QLabel* onTargetLamp(int axis) const { return axes_[axis].lamp; }
    AxisBar* axisBar(int axis) const { return axes_[axis].bar; }
    QPushButton* jogMinus(int axis) const { return axes_[axis].minus; }
    QPushButton* jogPlus(int axis) const { return axes_[axis].plus; }
    QLabel* coarseLabel(int axis) const { return axes_[axis].coarse; }
    QPushButton* goAllButton() const { return goAll_; }
    QPushButton* stopButton() const { return stop_; }
    QButtonGroup* jogStepGroup() const { return jogGroup_; }
    QDoubleSpinBox* rotationSpin() const { return rotation_; }
    /// Stored positions, coarse axes, limits and image: placed by the page below its tabs.
    QTabWidget* tabs() const { return tabs_; }
    QListWidget* positionList() const { return positions_; }
    QLineEdit* positionNameEdit() const { return positionName_; }
    QPushButton* saveCurrentButton() const { return saveCurrent_; }
    QPushButton* goToButton() const { return goTo_; }
    QLabel* planLabel() const { return plan_; }
    QSpinBox* coarseStepsSpin(int axis) const { return coarseAxes_[axis].steps; }
    QPushButton* coarseMinus(int axis) const { return coarseAxes_[axis].minus; }
    QPushButton* coarsePlus(int axis) const { return coarseAxes_[axis].plus; }
    QDoubleSpinBox* limitMin(int axis) const { return limitAxes_[axis].min; }
    QDoubleSpinBox* limitMax(int axis) const { return limitAxes_[axis].max; }
    QPushButton* applyLimitsButton() const { return applyLimits_; }

Q_SIGNALS:
    void message(const QString& text, bool error);
    void jogStepChanged(double nm);

private:
    struct Axis {
        QLabel* position = nullptr;
        QLineEdit* target = nullptr;
        std::optional<double> shownTarget;  // the commanded target the field last took
        QPushButton* go = nullptr;
        QComboBox* loop = nullptr;
        QLabel* lamp = nullptr;
        AxisBar* bar = nullptr;
        QPushButton* minus = nullptr;
        QPushButton* plus = nullptr;
        QLabel* coarse = nullptr;
    };
    struct CoarseAxis {
        QSpinBox* steps = nullptr;
        QPushButton* minus = nullptr;
        QPushButton* plus = nullptr;
        QPushButton* stop = nullptr;
        QDoubleSpinBox* frequency = nullptr;
        QDoubleSpinBox* amplitude = nullptr;
        QDoubleSpinBox* stepNm = nullptr;
        qint64 count = 0;
        bool countKnown = false;
    };
    struct LimitAxis {
        QDoubleSpinBox* min = nullptr;
        QDoubleSpinBox* max = nullptr;
    };
    QWidget* buildFine();
    QWidget* buildPositions();
    QWidget* buildCoarse();
    QWidget* buildLimits();
    int channel(int axis) const { return session::Positioner::channelOf(manipulator_, axis); }
    void goAxis(int axis);
    void goAll();
    void jog(int axis, double steps, bool autoRepeat = false);
    void showPlan();
    void goToSelected();
    void coarseRun(int axis, int sign);
    void readCoarse();
    void readLimits();
    void updateCoarseLabels();

    session::Positioner& positioner_;
    session::AppSession& session_;
    int manipulator_;
    std::array<Axis, 3> axes_{};
    std::array<CoarseAxis, 3> coarseAxes_{};
    std::array<LimitAxis, 3> limitAxes_{};
    QPushButton* goAll_ = nullptr;
    QPushButton* stop_ = nullptr;
    QButtonGroup* jogGroup_ = nullptr;
    QDoubleSpinBox* rotation_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QListWidget* positions_ = nullptr;
    QLineEdit* positionName_ = nullptr;
    QPushButton* saveCurrent_ = nullptr;
    QPushButton* goTo_ = nullptr;
    QPushButton* rename_ = nullptr;
    QPushButton* delete_ = nullptr;
    QLabel* plan_ = nullptr;
    QDoubleSpinBox* retract_ = nullptr;
    QPushButton* applyLimits_ = nullptr;
};

}  // namespace piezo::ui
