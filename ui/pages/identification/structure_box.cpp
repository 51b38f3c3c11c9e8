#include "pages/identification/structure_box.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace piezo::ui {

StructureBox::StructureBox(QWidget* parent) : QGroupBox(tr("Structures"), parent) {
    auto* sl = new QVBoxLayout(this);
    structureSet_ = new QComboBox;
    structureSet_->setObjectName(QStringLiteral("structureSet"));
    structureSet_->addItem(tr("The paper's nine (TABLE I)"), QStringLiteral("paper"));
    structureSet_->addItem(tr("All up to 4 poles (20)"), QStringLiteral("all"));
    structureSet_->addItem(tr("Custom (tick below)"), QStringLiteral("custom"));
    structureSet_->setAccessibleName(tr("Structures to fit"));
    sl->addWidget(structureSet_);
    customGrid_ = new QWidget;
    auto* grid = new QGridLayout(customGrid_);
    grid->setContentsMargins(16, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(0);
    for (int z = 0; z < 4; ++z)
        grid->addWidget(new QLabel(tr("%1z").arg(z)), 0, 1 + z, Qt::AlignCenter);
    for (int p = 1; p <= 4; ++p) {
        grid->addWidget(new QLabel(tr("%1p").arg(p)), p, 0);
        for (int z = 0; z < p; ++z) {
            auto* cell = new QWidget;
            auto* h = new QHBoxLayout(cell);
            h->setContentsMargins(0, 0, 0, 0);
            h->setSpacing(0);
            for (bool d : {false, true}) {
                const ident::Structure s{p, z, d};
                auto* box = new QCheckBox(d ? tr("d") : QString());
                const QString label = QString::fromStdString(s.label());
                box->setObjectName(QStringLiteral("structure_") + label);
                box->setToolTip(d ? tr("%1 poles, %2 zeros, with a delay").arg(p).arg(z)
                                  : tr("%1 poles, %2 zeros").arg(p).arg(z));
                box->setAccessibleName(label);
                structureBoxes_[label] = box;
                h->addWidget(box);
            }
            grid->addWidget(cell, p, 1 + z);
        }
    }
    for (const ident::Structure& s : ident::paperStructures())
        structureBoxes_[QString::fromStdString(s.label())]->setChecked(true);
    customGrid_->setVisible(false);
    sl->addWidget(customGrid_);
    connect(structureSet_, &QComboBox::currentIndexChanged, this, [this] {
        customGrid_->setVisible(structureSet_->currentData() == QStringLiteral("custom"));
    });
    auto* rf = new QHBoxLayout;
    margin_ = new QDoubleSpinBox;
    margin_->setRange(0, 100);
    margin_->setDecimals(1);
    margin_->setValue(4.0);
    margin_->setSuffix(tr(" pt"));
    margin_->setToolTip(
        tr("The simplest stable model whose fit is within this many points of "
           "the best is recommended (the paper took 2p1z at 90.35% over 3p2z)"));
    auto* marginLabel = new QLabel(tr("&Margin"));
    marginLabel->setBuddy(margin_);
    rf->addWidget(marginLabel);
    rf->addWidget(margin_, 1);
    criterion_ = new QComboBox;
    criterion_->addItem(tr("AICc"), int(ident::Criterion::Aicc));
    criterion_->addItem(tr("AIC"), int(ident::Criterion::Aic));
    criterion_->addItem(tr("BIC"), int(ident::Criterion::Bic));
    criterion_->addItem(tr("FPE"), int(ident::Criterion::Fpe));
    criterion_->setToolTip(tr("The information criterion the table is also ranked by"));
    rf->addWidget(criterion_);
    sl->addLayout(rf);
}

std::vector<ident::Structure> StructureBox::structures(QString* error) const {
    const QString set = structureSet_->currentData().toString();
    if (set == QLatin1String("paper"))
        return ident::paperStructures();
    if (set == QLatin1String("all"))
        return ident::allStructures(4);
    std::vector<ident::Structure> out;
    for (const ident::Structure& s : ident::allStructures(4))
        if (structureBoxes_.at(QString::fromStdString(s.label()))->isChecked())
            out.push_back(s);
    if (out.empty())
        *error = tr("custom structures: tick at least one");
    return out;
}

double StructureBox::marginPercent() const {
    return margin_->value();
}

ident::Criterion StructureBox::criterion() const {
    return static_cast<ident::Criterion>(criterion_->currentData().toInt());
}

}  // namespace piezo::ui
