#pragma once
// A form generated from an experiment's catalog entry (experiment/catalog.h): one field
// per parameter with its default, unit, range and help as tooltip, after PyMeasure's
// ManagedWindow. Numbers are typed as text, so whatever the operator types reaches the
// experiment's own validate(), whose sentence the page shows; nothing is clamped silently.
#include "experiment/catalog.h"

#include <QWidget>

#include <map>

class QFormLayout;
class QLabel;

namespace piezo::ui {

class ParameterForm : public QWidget {
    Q_OBJECT
public:
    explicit ParameterForm(const experiment::ExperimentSpec& spec, QWidget* parent = nullptr);

    /// What the fields hold now (empty optional fields are left out).
    experiment::ParameterValues values() const;
    void setValues(const experiment::ParameterValues& values);
    void resetToDefaults();
    /// The field of a parameter (for tests and keyboard focus).
    QWidget* field(const QString& key) const;
    /// Marks the field whose key the message names (or none).
    void markInvalid(const QString& message);
    void setFieldsEnabled(bool enabled);

Q_SIGNALS:
    void edited();

private:
    const experiment::ExperimentSpec& spec_;
    std::map<QString, QWidget*> fields_;
};

}  // namespace piezo::ui
