#include "ui/ImportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

ImportDialog::ImportDialog(Kind kind, const QString& fileName, const QList<storage::MachineProfile>& profiles, qint64 currentProfileId,
                           const QList<qint64>& duplicates, QWidget* parent)
    : QDialog(parent), m_duplicates(duplicates)
{
    const bool session = kind == Kind::Session;
    setWindowTitle(session ? tr("Import measurement session") : tr("Import circular-test trace"));
    auto* intro = new QLabel(session ? tr("Store the session “%1”.").arg(fileName.toHtmlEscaped())
                                     : tr("Store the circular test “%1”.").arg(fileName.toHtmlEscaped()),
                             this);
    intro->setWordWrap(true);
    m_profile = new QComboBox(this);
    m_profile->setObjectName(u"importProfile"_s);
    for (const auto& p : profiles)
        m_profile->addItem(p.name, p.id);
    if (const int index = m_profile->findData(currentProfileId); index >= 0)
        m_profile->setCurrentIndex(index);
    auto* form = new QFormLayout;
    form->addRow(tr("Measured on the &machine:"), m_profile);
    if (session) {
        m_operator = new QLineEdit(this);
        m_operator->setObjectName(u"importOperator"_s);
        m_operator->setPlaceholderText(tr("as the file says"));
        form->addRow(tr("&Operator:"), m_operator);
    }
    m_duplicate = new QLabel(this);
    m_duplicate->setObjectName(u"importDuplicate"_s);
    m_duplicate->setWordWrap(true);
    QStringList ids;
    for (qint64 id : duplicates)
        ids << QString::number(id);
    if (!duplicates.isEmpty())
        m_duplicate->setText(
            (session ? tr("<b>This file is already stored</b> (the same SHA-256) as session %1. Open the stored session, or import it "
                          "once more?")
                     : tr("<b>This file is already stored</b> (the same SHA-256) as circular test %1. Open the stored test, or import "
                          "it once more?"))
                .arg(ids.join(u", "_s)));
    m_duplicate->setVisible(!duplicates.isEmpty());

    auto* buttons = new QDialogButtonBox(this);
    m_import = buttons->addButton(duplicates.isEmpty() ? tr("&Import") : tr("&Import again"), QDialogButtonBox::AcceptRole);
    m_import->setObjectName(u"importButton"_s);
    m_import->setEnabled(m_profile->count() > 0);
    if (!duplicates.isEmpty()) {
        m_openExisting = buttons->addButton(session ? tr("&Open the stored session") : tr("&Open the stored test"), QDialogButtonBox::ActionRole);
        m_openExisting->setObjectName(u"openExistingButton"_s);
        m_openExisting->setDefault(true);
        connect(m_openExisting, &QPushButton::clicked, this, [this]() { done(OpenExisting); });
    }
    buttons->addButton(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(m_duplicate);
    layout->addWidget(buttons);
}

qint64 ImportDialog::profileId() const
{
    return m_profile->currentData().toLongLong();
}

QString ImportDialog::operatorName() const
{
    return m_operator ? m_operator->text().trimmed() : QString();
}

} // namespace hc::ui
