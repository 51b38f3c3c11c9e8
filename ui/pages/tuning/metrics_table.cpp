#include "pages/tuning/metrics_table.h"

#include <QHeaderView>

#include <cmath>

namespace piezo::ui {

namespace {

enum Row { Rise, Overshoot, Undershoot, Settling, Iae, PeakU, Gm, Pm, Ms, Stable, RowCount };

QString fixed(double v, int decimals, const QString& unit = {}) {
    if (!std::isfinite(v))
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("—");
    return unit.isEmpty() ? QString::number(v, 'f', decimals)
                          : QStringLiteral("%1 %2").arg(QString::number(v, 'f', decimals), unit);
}

QString general(double v, int digits) {
    if (!std::isfinite(v))
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("—");
    return QString::number(v, 'g', digits);
}

}  // namespace

MetricsTable::MetricsTable(QWidget* parent) : QTableWidget(RowCount, ColumnCount, parent) {
    setObjectName(QStringLiteral("metricsTable"));
    setAccessibleName(tr("Predicted and measured figures"));
    setHorizontalHeaderLabels({tr("Predicted"), tr("Baseline"), tr("Measured")});
    setVerticalHeaderLabels({tr("Rise 10-90%"), tr("Overshoot"), tr("Undershoot"),
                             tr("Settling 2%"), tr("IAE"), tr("Peak u"), tr("Gain margin"),
                             tr("Phase margin"), tr("Ms"), tr("Stable")});
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 2);
    verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    setMinimumHeight(80);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    for (int r = 0; r < RowCount; ++r)
        for (int c = 0; c < ColumnCount; ++c) {
            auto* cell = new QTableWidgetItem;
            cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(r, c, cell);
        }
}

void MetricsTable::showColumn(Column col, const control::StepMetrics* s,
                              const control::LoopMargins* m) {
    auto set = [this, col](int row, const QString& text) { item(row, col)->setText(text); };
    if (!s) {
        for (int r = 0; r < RowCount; ++r)
            set(r, QString());
        item(PeakU, col)->setBackground(QBrush());
        return;
    }
    set(Rise, fixed(s->riseTime, 1, tr("s")));
    set(Overshoot, fixed(s->overshootPercent, 2, tr("%")));
    set(Undershoot, fixed(s->undershootPercent, 2, tr("%")));
    set(Settling, fixed(s->settlingTime, 1, tr("s")));
    set(Iae, general(s->iae, 3));
    // A predicted or measured input at a limit of the range says so, not a plain 65535: short
    // enough for the column ("sat.", how long), marked, and the whole of it on the tool tip.
    const bool saturates = s->timeInSaturation > 0;
    set(PeakU,
        saturates ? tr("sat. %1 s").arg(s->timeInSaturation, 0, 'g', 3) : general(s->peakU, 5));
    item(PeakU, col)->setBackground(saturates ? QBrush(QColor(0xff, 0xe8, 0xb0)) : QBrush());
    item(PeakU, col)
        ->setToolTip(saturates && std::isfinite(s->saturationStart) ? saturationSummary(*s)
                                                                    : QString());
    set(Gm, m ? fixed(m->gainMarginDb, 1, tr("dB")) : QString());
    set(Pm, m ? fixed(m->phaseMarginDeg, 1, tr("°")) : QString());
    set(Ms, m ? fixed(m->ms, 2) : QString());
    set(Stable, m ? (m->stable ? tr("yes") : tr("NO")) : QString());
}

void MetricsTable::setMeasuredTrial(qint64 trial) {
    horizontalHeaderItem(Measured)->setText(trial >= 0 ? tr("Trial %1").arg(trial)
                                                       : tr("Measured"));
}

void MetricsTable::markPredictedUnstable(bool unstable) {
    // Called after showColumn: stable, the Peak u cell keeps its saturation mark.
    for (int r = 0; r < RowCount; ++r)
        if (unstable || r != PeakU)
            item(r, Predicted)
                ->setBackground(unstable ? QBrush(QColor(0xfd, 0xe0, 0xe0)) : QBrush());
}

QString MetricsTable::saturationSummary(const control::StepMetrics& m) {
    const bool upper = m.timeAtUpperLimit > 0, lower = m.timeAtLowerLimit > 0;
    const QString where = upper && lower ? tr("at 0 and at 65535 codes")
                          : upper        ? tr("at 65535 codes")
                          : lower        ? tr("at 0 codes")
                                         : tr("in the slew limit");
    return tr("saturates %1 from %2 s to %3 s (%4 s in all)")
        .arg(where)
        .arg(m.saturationStart, 0, 'g', 4)
        .arg(m.saturationEnd, 0, 'g', 4)
        .arg(m.timeInSaturation, 0, 'g', 3);
}

}  // namespace piezo::ui
