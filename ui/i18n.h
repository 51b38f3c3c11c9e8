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

/// Numbers read the same in every language, as the fields, labels, CSV files and piezoctl
/// write them: a decimal point and no group separator (80000, 1.30131). Sets the default
/// QLocale that the plots' axes and the spin boxes format with; otherwise a German system
/// shows "80.000" on an axis beside "1.30131" in a label, and an English one "80,000",
/// which a German reader takes for 80. Call before the first widget is made.
void useNumberLocale();

}  // namespace piezo::ui
