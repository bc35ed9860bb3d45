#include "ui/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
QString g_current = u"en"_s;
const QString kSettingKey = u"ui/language"_s;
} // namespace

QStringList availableLanguages()
{
    return {u"en"_s, u"de"_s};
}

QString languageSetting()
{
    const QString value = QSettings().value(kSettingKey).toString();
    return availableLanguages().contains(value) ? value : QString();
}

void setLanguageSetting(const QString& language)
{
    QSettings settings;
    if (language.isEmpty())
        settings.remove(kSettingKey);
    else
        settings.setValue(kSettingKey, language);
}

QString installTranslations(QCoreApplication& app, const QString& language)
{
    const QString chosen = language.isEmpty() ? languageSetting() : language;
    const QLocale locale = chosen.isEmpty() ? QLocale::system() : QLocale(chosen);
    g_current = u"en"_s;
    if (locale.language() == QLocale::English || locale.language() == QLocale::C)
        return g_current;
    // The workstation's own strings (resources/translations, compiled into :/i18n) ...
    auto* own = new QTranslator(&app);
    if (!own->load(locale, u"hybridcal"_s, u"_"_s, u":/i18n"_s)) {
        delete own;
        return g_current;
    }
    app.installTranslator(own);
    // ... and Qt's (the wizard's Next/Back, the dialogs' buttons), where the system has them.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, u"qtbase"_s, u"_"_s, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    g_current = QLocale::languageToCode(locale.language());
    return g_current;
}

QString currentLanguage()
{
    return g_current;
}

} // namespace hc::ui
