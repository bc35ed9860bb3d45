#include "ui/HelpBrowser.h"

#include "ui/Icons.h"
#include "ui/Language.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QPushButton>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

QUrl helpPageUrl(const QString& page)
{
    (void)iconResourcePath(IconKind::Application); // the help pages share the ui resources
    // "workflow.html#plan": the file decides the language, the anchor is kept.
    const qsizetype hash = page.indexOf(u'#');
    const QString file = hash < 0 ? page : page.left(hash);
    const QString anchor = hash < 0 ? QString() : page.mid(hash);
    const QString localised = u":/help/%1/%2"_s.arg(currentLanguage(), file);
    return QUrl(u"qrc"_s + (QFile::exists(localised) ? localised : u":/help/en/%1"_s.arg(file)) + anchor);
}

HelpBrowser::HelpBrowser(const QString& page, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("HybridCal help"));
    setWindowIcon(workstationIcon(IconKind::Application));
    m_browser = new QTextBrowser(this);
    m_browser->setObjectName(u"helpText"_s);
    m_browser->setOpenLinks(true);
    m_browser->setOpenExternalLinks(false);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* back = buttons->addButton(tr("&Back"), QDialogButtonBox::ActionRole);
    auto* contents = buttons->addButton(tr("&Contents"), QDialogButtonBox::ActionRole);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(back, &QPushButton::clicked, m_browser, &QTextBrowser::backward);
    connect(m_browser, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
    back->setEnabled(false);
    connect(contents, &QPushButton::clicked, this, [this]() { showPage(u"index.html"_s); });
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_browser);
    layout->addWidget(buttons);
    resize(640, 560);
    showPage(page);
}

void HelpBrowser::showPage(const QString& page)
{
    m_browser->setSource(helpPageUrl(page));
}

} // namespace hc::ui
