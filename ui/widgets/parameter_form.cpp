#include "widgets/parameter_form.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>

namespace piezo::ui {

using experiment::ParameterSpec;

namespace {
QString defaultText(const ParameterSpec& p) {
    if (p.optional())
        return {};
    if (p.type == ParameterSpec::Type::Number)
        return QString::number(p.defaultValue.toDouble(), 'g', 10);
    return p.defaultValue.toString();
}

// A choice's value and a unit are the catalog's keywords (piezoctl's too); the form shows
// them in the window's language.
[[maybe_unused]] const char* const kCatalogWords[] = {
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "updown"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "up"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "down"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "step"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "triangle"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "sine"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "poly"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "none"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "pi"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "ascending"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "alternate"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "counts"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "counts/code"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "codes/count"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "codes/(count s)"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "codes s/count"),
    QT_TRANSLATE_NOOP("piezo::ui::ParameterForm", "points")};

QString shown(const QString& word) {
    return word.isEmpty()
               ? word
               : QCoreApplication::translate("piezo::ui::ParameterForm", word.toUtf8().constData());
}

void setChoice(QComboBox* combo, const QString& value) {
    const int i = combo->findData(value);
    if (i >= 0)
        combo->setCurrentIndex(i);
}
}  // namespace

ParameterForm::ParameterForm(const experiment::ExperimentSpec& spec, QWidget* parent)
    : QWidget(parent), spec_(spec) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    for (const ParameterSpec& p : spec.parameters) {
        const QString unitText = shown(p.unit);
        QString tip = p.help;
        if (p.type == ParameterSpec::Type::Number || p.type == ParameterSpec::Type::Integer)
            tip += tr("\nRange %1 .. %2 %3")
                       .arg(p.minimum, 0, 'g', 6)
                       .arg(p.maximum, 0, 'g', 6)
                       .arg(unitText);
        if (!p.optional())
            tip += tr("\nDefault %1 %2")
                       .arg(p.type == ParameterSpec::Type::Choice ? shown(defaultText(p))
                                                                  : defaultText(p),
                            unitText);
        QWidget* field = nullptr;
        if (p.type == ParameterSpec::Type::Choice) {
            auto* combo = new QComboBox;
            for (const QString& c : p.choices)
                combo->addItem(shown(c), c);
            connect(combo, &QComboBox::currentIndexChanged, this, &ParameterForm::edited);
            field = combo;
        } else {
            auto* edit = new QLineEdit(defaultText(p));
            edit->setPlaceholderText(p.optional() ? tr("(none)") : QString());
            // Numbers line up on the right; a text (a transfer function) reads from its start.
            edit->setAlignment(p.type == ParameterSpec::Type::Text ? Qt::AlignLeft
                                                                   : Qt::AlignRight);
            connect(edit, &QLineEdit::textChanged, this, &ParameterForm::edited);
            field = edit;
        }
        field->setObjectName(QStringLiteral("param_") + p.key);
        field->setToolTip(tip);
        fields_[p.key] = field;
        auto* row = new QHBoxLayout;
        row->addWidget(field, 1);
        if (p.type == ParameterSpec::Type::File) {
            auto* browse = new QToolButton;
            browse->setText(QStringLiteral("…"));
            browse->setToolTip(tr("Choose a file"));
            auto* edit = static_cast<QLineEdit*>(field);
            connect(browse, &QToolButton::clicked, this, [this, edit] {
                const QString f =
                    QFileDialog::getOpenFileName(this, tr("Model file"), {}, tr("JSON (*.json)"));
                if (!f.isEmpty())
                    edit->setText(f);
            });
            row->addWidget(browse);
        }
        auto* unit = new QLabel(unitText);
        unit->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("codes s/count")));
        row->addWidget(unit);
        auto* label = new QLabel(p.label);
        label->setToolTip(tip);
        label->setBuddy(field);
        form->addRow(label, row);
    }
}

experiment::ParameterValues ParameterForm::values() const {
    experiment::ParameterValues v;
    for (const auto& [key, w] : fields_) {
        if (auto* combo = qobject_cast<QComboBox*>(w))
            v.insert(key, combo->currentData().toString());
        else if (auto* edit = qobject_cast<QLineEdit*>(w);
                 edit && !edit->text().trimmed().isEmpty())
            v.insert(key, edit->text().trimmed());
    }
    return v;
}

void ParameterForm::setValues(const experiment::ParameterValues& values) {
    for (auto it = values.begin(); it != values.end(); ++it) {
        QWidget* w = field(it.key());
        if (auto* combo = qobject_cast<QComboBox*>(w))
            setChoice(combo, it.value().toString());
        else if (auto* edit = qobject_cast<QLineEdit*>(w))
            edit->setText(it.value().toString());
    }
}

void ParameterForm::resetToDefaults() {
    for (const ParameterSpec& p : spec_.parameters) {
        QWidget* w = field(p.key);
        if (auto* combo = qobject_cast<QComboBox*>(w))
            setChoice(combo, p.defaultValue.toString());
        else if (auto* edit = qobject_cast<QLineEdit*>(w))
            edit->setText(defaultText(p));
    }
}

QWidget* ParameterForm::field(const QString& key) const {
    const auto it = fields_.find(key);
    return it == fields_.end() ? nullptr : it->second;
}

void ParameterForm::markInvalid(const QString& message) {
    const experiment::ParameterSpec* named = spec_.named(message);
    for (const auto& [key, w] : fields_) {
        const bool bad = named && named->key == key;
        w->setStyleSheet(bad ? QStringLiteral("background:#fde7e7; color:#222;") : QString());
    }
}

void ParameterForm::setFieldsEnabled(bool enabled) {
    for (const auto& [key, w] : fields_)
        w->setEnabled(enabled);
}

}  // namespace piezo::ui
