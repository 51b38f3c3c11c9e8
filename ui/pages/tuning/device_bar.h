#pragma once
// The tuning page's bar above the plots, always in view: what the prediction is compared
// with (the paper's gains or the applied ones), Apply, Revert, Run closed-loop step, and
// one line that says how the page's design stands to what the device runs. The page
// decides what the buttons may do and what stands; this shows it.
#include <QString>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace piezo::ui {

class DeviceBar : public QWidget {
    Q_OBJECT
public:
    enum class Baseline { Paper, Applied };
    /// How the page's design stands to the device's.
    struct Standing {
        bool predicted = false;  ///< a prediction exists (else predictionError says why)
        QString predictionError;
        bool stable = false;       ///< the predicted loop is stable
        bool known = false;        ///< the device's design is known
        bool gainsEdited = false;  ///< the gains differ from the device's
        bool pathEdited = false;   ///< the reference path differs from the device's
        bool withPath = false;     ///< the page's design has a reference path
    };

    explicit DeviceBar(QWidget* parent = nullptr);

    Baseline baseline() const;
    void showStanding(const Standing& s);

    QComboBox* baselineCombo() const { return baseline_; }
    QPushButton* applyButton() const { return apply_; }
    QPushButton* revertButton() const { return revert_; }
    QPushButton* runButton() const { return run_; }

private:
    QComboBox* baseline_ = nullptr;
    QPushButton* apply_ = nullptr;
    QPushButton* revert_ = nullptr;
    QPushButton* run_ = nullptr;
    QLabel* standing_ = nullptr;
};

}  // namespace piezo::ui
