#pragma once
// The model the tuning page predicts with and the loop's conditions: the model (what it
// is and where it came from, editable as NUM/DEN, the channel's active model or eq. (1)),
// the sample time, the rest output, whether the run goes through the PI inverse, and the
// step. It parses what is typed and says what the operator asked for; the page decides.
#include "control/tuning.h"
#include "ident/transfer_function.h"

#include <QGroupBox>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace piezo::ui {

class ModelBox : public QGroupBox {
    Q_OBJECT
public:
    explicit ModelBox(QWidget* parent = nullptr);

    /// Shows the model in the field and as "<b>label</b>: G(s), DC gain".
    void showModel(const ident::TransferFunction& g, const QString& label);

    double sampleTime() const;
    double restVolts() const;
    double stepNm() const;
    bool throughInverse() const;
    void setRestVolts(double volts);
    /// The loop's conditions as the prediction takes them: the sample time, the step in
    /// sensor counts (at the closed-loop run's nominal nm per count) and the DAC's range
    /// around the rest output.
    control::PredictionOptions predictionConditions() const;
    /// The same for the tuning methods: the step asked from the rest output, inside the
    /// DAC's range (every method's prediction simulates it, itae searches within it, 2dof's
    /// feedforward stays in its headroom).
    void setTuningConditions(control::TuningOptions* o) const;

    QLineEdit* modelEdit() const { return edit_; }
    QDoubleSpinBox* sampleTimeSpin() const { return ts_; }
    QDoubleSpinBox* restVoltsSpin() const { return restVolts_; }
    QDoubleSpinBox* stepSpin() const { return stepNm_; }

Q_SIGNALS:
    /// A model typed and Enter pressed, strictly proper.
    void modelTyped(const piezo::ident::TransferFunction& g);
    /// What was typed is not a usable model (the sentence says why).
    void modelRefused(const QString& why);
    void activeModelRequested();
    void paperModelRequested();
    /// The sample time, the rest output or the step changed.
    void conditionsChanged();

private:
    QLabel* label_ = nullptr;
    QLineEdit* edit_ = nullptr;
    QDoubleSpinBox* ts_ = nullptr;
    QDoubleSpinBox* restVolts_ = nullptr;
    QDoubleSpinBox* stepNm_ = nullptr;
    QCheckBox* throughInverse_ = nullptr;
};

}  // namespace piezo::ui
