#pragma once
// Loads the window's translation for a locale from the resources (":/i18n/"), and Qt's
// own (qtbase: the standard dialogs' buttons, context menus) from Qt's translations
// folder when the distribution installed them (Debian: qt6-translations-l10n).
#include <QLocale>

class QCoreApplication;

namespace piezo::ui {

/// Installs the translation for `locale` if one is shipped (piezodesk_de, piezodesk_zh_CN),
/// and then Qt's own for that locale if it is installed; returns whether PiezoDesk's was.
/// English is the source language and needs none (nor Qt's).
bool installTranslation(QCoreApplication& app, const QLocale& locale);

}  // namespace piezo::ui
