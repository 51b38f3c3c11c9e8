#pragma once
// The reference path of a two-degree-of-freedom design, read-only: a sentence saying what
// it does (or that there is none), the setpoint filter Fr, the feedforward Fu and the
// impulse shaper as the device gets them, and "Remove path". Tune fills it; the page owns
// the path and asks the box to show it.
#include "control/reference_shaper.h"

#include <QGroupBox>

class QLabel;
class QLineEdit;
class QPushButton;

namespace piezo::ui {

class ReferencePathBox : public QGroupBox {
    Q_OBJECT
public:
    explicit ReferencePathBox(QWidget* parent = nullptr);

    void showPath(const control::ReferenceFilter& path);
    /// Tints the fields as edited (the path differs from the applied one).
    void markEdited(bool edited);

    QLineEdit* setpointEdit() const { return setpoint_; }
    QLineEdit* feedforwardEdit() const { return feedforward_; }
    QLineEdit* impulsesEdit() const { return impulses_; }
    QPushButton* removeButton() const { return remove_; }

Q_SIGNALS:
    /// "Remove path": the PID alone.
    void removeRequested();

private:
    QLabel* summary_ = nullptr;
    QWidget* fields_ = nullptr;
    QLineEdit* setpoint_ = nullptr;
    QLineEdit* feedforward_ = nullptr;
    QLineEdit* impulses_ = nullptr;
    QPushButton* remove_ = nullptr;
};

}  // namespace piezo::ui
