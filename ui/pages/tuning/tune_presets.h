#pragma once
// Automatic tuning's choices: the method (the paper's gains, pm, itae, simc, 2dof of
// core/control's tunePid) with its constraints (phase margin, overshoot, Ms, undershoot)
// and the Tune button, and the tuning itself (control::tunePid in the background, one at a
// time) on the model and conditions the page gives.
#include "control/tuning.h"
#include "ident/transfer_function.h"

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

    /// Runs the chosen method on g with `options` (the constraints of options() and the
    /// loop's conditions) in the background: finished() or failed() follows. False when
    /// no method is chosen or a tuning runs.
    bool start(const ident::TransferFunction& g, const control::TuningOptions& options);
    bool running() const { return running_; }

    QComboBox* methodCombo() const { return method_; }
    QPushButton* tuneButton() const { return tune_; }

Q_SIGNALS:
    void finished(const piezo::control::TuningResult& result);
    void failed(const QString& why);

private:
    void setRunning(bool running);

    bool running_ = false;
    QComboBox* method_ = nullptr;
    QDoubleSpinBox* pm_ = nullptr;
    QDoubleSpinBox* maxOvershoot_ = nullptr;
    QDoubleSpinBox* maxMs_ = nullptr;
    QDoubleSpinBox* maxUndershoot_ = nullptr;
    QPushButton* tune_ = nullptr;
};

}  // namespace piezo::ui
