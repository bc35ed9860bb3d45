#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace hc::ui {

/// The languages the workstation is translated into ("en" is the source language).
QStringList availableLanguages();
/// The language chosen in Settings ("de", "en"), or empty for the system's locale.
QString languageSetting();
void setLanguageSetting(const QString& language);
/// Install the workstation's and Qt's own translations for the chosen language (Settings, else
/// the system locale, e.g. LANG=de_DE.UTF-8) and return the language in use ("en" when there
/// is no translation for it; English brings the plural forms of its %n strings).
/// `language` ("en", "de") overrides Settings and the system. Call before any window is
/// created; a later call replaces the translations the earlier one installed.
QString installTranslations(QCoreApplication& app, const QString& language = {});
/// The language installTranslations chose ("en" before it was called).
QString currentLanguage();

} // namespace hc::ui
