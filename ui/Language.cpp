#include "ui/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QList>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
QString g_current = u"en"_s;
QList<QTranslator*> g_installed; // by installTranslations, removed again by its next call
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
    // A second call replaces what the first installed.
    for (QTranslator* t : std::exchange(g_installed, {})) {
        app.removeTranslator(t);
        delete t;
    }
    const auto install = [&app](QTranslator* t) {
        app.installTranslator(t);
        g_installed << t;
    };
    const QString chosen = language.isEmpty() ? languageSetting() : language;
    const QLocale locale = chosen.isEmpty() ? QLocale::system() : QLocale(chosen);
    g_current = u"en"_s;
    // The workstation's own strings (resources/translations, compiled into :/i18n) ...
    auto* own = new QTranslator(&app);
    if (locale.language() == QLocale::English || locale.language() == QLocale::C || !own->load(locale, u"hybridcal"_s, u"_"_s, u":/i18n"_s)) {
        // English: the source strings, with the plural forms of their %n ("1 pose", "2 poses").
        if (own->load(u"hybridcal_en"_s, u":/i18n"_s))
            install(own);
        else
            delete own;
        return g_current;
    }
    install(own);
    // ... and Qt's (the wizard's Next/Back, the dialogs' buttons), where the system has them.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, u"qtbase"_s, u"_"_s, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        install(qt);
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
