#pragma once
// The four manipulators' tips from above, as the SEM sees them: X/Y of each in one plot
// (in the image frame of its rotation, when one is set) and their Z as sticks beside it,
// the selected manipulator drawn larger. Updated from the session's status (4 Hz).
#include <QWidget>

#include <array>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace piezo::ui {

class TopView : public QWidget {
    Q_OBJECT
public:
    static constexpr int kManipulators = 4;
    explicit TopView(QWidget* parent = nullptr);
    /// Manipulator m's tip (nm), its rotation (degrees) and whether it is known.
    void setTip(int manipulator, double xNm, double yNm, double zNm, double rotationDeg,
                bool known);
    void setSelected(int manipulator);
    /// Redraws after setTip calls (once per status update).
    void replot();
    /// Where the tip is drawn in the image frame, um.
    QPointF imagePoint(int manipulator) const;

private:
    struct Tip {
        double x = 0, y = 0, z = 0, rotation = 0;
        bool known = false;
    };
    QwtPlot* xy_ = nullptr;
    QwtPlot* z_ = nullptr;
    std::array<QwtPlotMarker*, kManipulators> tips_{};
    std::array<QwtPlotCurve*, kManipulators> sticks_{};
    std::array<Tip, kManipulators> state_{};
    int selected_ = 1;
};

}  // namespace piezo::ui
