#pragma once
// The identification page's structures: the paper's nine (TABLE I), all up to four poles
// or a ticked set of them, and the recommendation's margin and information criterion.
#include "ident/model_table.h"

#include <QGroupBox>

#include <map>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace piezo::ui {

class StructureBox : public QGroupBox {
    Q_OBJECT
public:
    explicit StructureBox(QWidget* parent = nullptr);

    /// The structures to fit; empty with the reason in *error.
    std::vector<ident::Structure> structures(QString* error) const;
    /// The recommendation's margin (points) and criterion.
    double marginPercent() const;
    ident::Criterion criterion() const;

private:
    QComboBox* structureSet_ = nullptr;
    QWidget* customGrid_ = nullptr;
    std::map<QString, QCheckBox*> structureBoxes_;  // by label
    QDoubleSpinBox* margin_ = nullptr;
    QComboBox* criterion_ = nullptr;
};

}  // namespace piezo::ui
