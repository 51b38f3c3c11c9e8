#include "models/model_table_model.h"

#include "ident/table_io.h"

#include <QBrush>
#include <QColor>
#include <QFont>

#include <cmath>
#include <iterator>

namespace piezo::ui {

namespace {
QString number(double v, int digits = 4) {
    if (!std::isfinite(v))
        return QStringLiteral("—");
    return QString::number(v, 'g', digits);
}

}  // namespace

void ModelTableModel::setTable(const ident::ModelTable& table) {
    beginResetModel();
    table_ = table;
    endResetModel();
}

void ModelTableModel::clear() {
    beginResetModel();
    table_ = {};
    endResetModel();
}

int ModelTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(table_.models.size());
}

int ModelTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ModelTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const auto row = static_cast<std::size_t>(index.row());
    const ident::IdentifiedModel& m = table_.models[row];
    const bool recommended = index.row() == table_.recommended;
    const bool validated = row < table_.validation.size();
    if (role == ModelIndexRole)
        return index.row();
    if (role == RecommendedRole)
        return recommended;
    if (role == HtmlRole && index.column() == Model)
        return QString::fromStdString(m.model.toHtml(3));
    if (role == Qt::FontRole && recommended) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::BackgroundRole && recommended)
        return QBrush(QColor(0xe4, 0xf2, 0xe4));
    if (role == Qt::ForegroundRole && ((index.column() == Stable && !m.stable) ||
                                       (index.column() == DcGain && m.startBeyondRecord)))
        return QBrush(QColor(0xc6, 0x28, 0x28));
    if (role == Qt::TextAlignmentRole)
        return index.column() == Model || index.column() == Structure
                   ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                   : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole) {
        if (index.column() == Model)
            return QString::fromStdString(m.model.toString());
        if (index.column() == DcGain && m.startBeyondRecord)
            return tr(
                "The estimated initial state's free response leaves twice the span of the "
                "record: it cancels the level, so this gain says nothing about the stack "
                "and the model is never recommended (identified with the initial "
                "condition 'estimate'; 'auto' does not keep such a state).");
        if (recommended)
            return QString::fromStdString(table_.reason);
        return {};
    }
    const ident::FitFigures& f = m.figures;
    if (role == SortRole) {
        switch (index.column()) {
            case Index:
                return index.row() + 1;
            case Structure:
                return m.structure.poles * 100 + m.structure.zeros * 10 + m.structure.delay;
            case Model:
                return QString::fromStdString(m.model.toString());
            case Delay:
                return m.model.delay;
            case Fit:
                return f.fitPercent;
            case R2:
                return f.r2Percent;
            case ValidationFit:
                return validated ? table_.validation[row].fitPercent : -1e300;
            case ValidationR2:
                return validated ? table_.validation[row].r2Percent : -1e300;
            case Mse:
                return f.mse;
            case Fpe:
                return f.fpe;
            case Aic:
                return f.aic;
            case Bic:
                return f.bic;
            case Stable:
                return m.stable ? 1 : 0;
            case DcGain:
                return m.model.dcGain();
        }
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
        case Index:
            return index.row() + 1;
        case Structure:
            return recommended ? tr("%1 ★").arg(QString::fromStdString(m.structure.label()))
                               : QString::fromStdString(m.structure.label());
        case Model:
            return QString::fromStdString(m.model.toString());
        case Delay:
            return m.structure.delay ? tr("%1 s").arg(number(m.model.delay, 3)) : tr("no");
        case Fit:
            return ident::percentQText(f.fitPercent);
        case R2:
            return ident::percentQText(f.r2Percent);
        case ValidationFit:
            return validated ? ident::percentQText(table_.validation[row].fitPercent)
                             : QStringLiteral("—");
        case ValidationR2:
            return validated ? ident::percentQText(table_.validation[row].r2Percent)
                             : QStringLiteral("—");
        case Mse:
            return number(f.mse);
        case Fpe:
            return number(f.fpe);
        case Aic:
            return QString::number(f.aic, 'f', 1);
        case Bic:
            return QString::number(f.bic, 'f', 1);
        case Stable:
            return m.stable ? tr("yes") : tr("no");
        case DcGain:
            return number(m.model.dcGain());
    }
    return {};
}

QVariant ModelTableModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
            case Fit:
                return tr(
                    "100 (1 - |y - ŷ| / |y - mean y|) on the estimation record (NRMSE, "
                    "as MATLAB's compare); the recommendation uses it");
            case R2:
                return tr(
                    "Coefficient of determination R² = 100 (1 - |y - ŷ|² / |y - mean y|²) "
                    "on the estimation record: the paper's fitting rate, as far as its "
                    "numbers show. 1 - R² = (1 - fit)²");
            case ValidationFit:
                return tr("The fit on the second (validation) record");
            case ValidationR2:
                return tr("R² on the second (validation) record");
            case Mse:
                return tr("Mean squared simulation error, counts²");
            case Fpe:
                return tr("Akaike's final prediction error");
            case DcGain:
                return tr("Steady-state gain, counts per DAC code");
            default:
                return {};
        }
    }
    // In the order of Column.
    static const char* const kTitles[] = {QT_TR_NOOP("#"),
                                          QT_TR_NOOP("Structure"),
                                          QT_TR_NOOP("G(s)"),
                                          QT_TR_NOOP("Delay"),
                                          QT_TR_NOOP("Fit %"),
                                          QT_TR_NOOP("R² %"),
                                          QT_TR_NOOP("Valid. fit %"),
                                          QT_TR_NOOP("Valid. R² %"),
                                          QT_TR_NOOP("MSE"),
                                          QT_TR_NOOP("FPE"),
                                          QT_TR_NOOP("AIC"),
                                          QT_TR_NOOP("BIC"),
                                          QT_TR_NOOP("Stable"),
                                          QT_TR_NOOP("DC gain")};
    static_assert(std::size(kTitles) == ColumnCount);
    if (role != Qt::DisplayRole || section < 0 || section >= ColumnCount)
        return {};
    return tr(kTitles[section]);
}

}  // namespace piezo::ui
