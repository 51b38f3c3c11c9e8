#pragma once
// Automatic tuning's choices: the method (the paper's gains, pm, itae, simc, 2dof of
// core/control's tunePid) with its constraints (phase margin, overshoot, Ms, undershoot)
// and the Tune button. The page runs the tuning on its model; this holds what to ask.
#include "control/tuning.h"

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace piezo::ui {

class TunePresets : public QGroupBox {
    Q_OBJECT
public:
    explicit TunePresets(QWidget* parent = nullptr);

    /// The chosen method; false for none.
    bool method(control::TuningMethod* method) const;
    /// Its title as the combo shows it ("Least ITAE (itae)").
    QString methodTitle() const;
    /// The constraints in the fields (the rest of the options at their defaults).
    control::TuningOptions options() const;

    QComboBox* methodCombo() const { return method_; }
    QPushButton* tuneButton() const { return tune_; }

private:
    QComboBox* method_ = nullptr;
    QDoubleSpinBox* pm_ = nullptr;
    QDoubleSpinBox* maxOvershoot_ = nullptr;
    QDoubleSpinBox* maxMs_ = nullptr;
    QDoubleSpinBox* maxUndershoot_ = nullptr;
    QPushButton* tune_ = nullptr;
};

}  // namespace piezo::ui
