#pragma once
// Loads the window's translation for a locale from the resources (":/i18n/").
#include <QLocale>

class QCoreApplication;

namespace piezo::ui {

/// Installs the translation for `locale` if one is shipped; returns whether it was.
/// English is the source language and needs none.
bool installTranslation(QCoreApplication& app, const QLocale& locale);

}  // namespace piezo::ui
