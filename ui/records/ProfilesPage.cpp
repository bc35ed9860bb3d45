#include "ui/records/ProfilesPage.h"

#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"
#include "ui/records/RecordFormat.h"

#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QTableView>
#include <QVBoxLayout>

namespace hc::ui {

ProfilesPage::ProfilesPage(QWidget* parent) : QWidget(parent)
{
    using M = storage::MachineProfile;
    const Qt::Alignment left = Qt::AlignLeft | Qt::AlignVCenter;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    m_model = new ProfileTableModel(
        {
            {tr("Name"), [](const M& p) { return p.name; }, {}, left},
            {tr("r_a"), [](const M& p) { return formatMillimetres(p.geometry.ra); }, [](const M& p) { return p.geometry.ra; }, right},
            {tr("r_b"), [](const M& p) { return formatMillimetres(p.geometry.rb); }, [](const M& p) { return p.geometry.rb; }, right},
            {tr("Stroke"), [](const M& p) { return formatMillimetres(p.geometry.stroke); }, [](const M& p) { return p.geometry.stroke; }, right},
            {tr("Ball-bar"), [](const M& p) { return p.ballbar.model; }, {}, left},
            {tr("Updated"), [](const M& p) { return formatWhen(p.updated); }, [](const M& p) { return p.updated; }, left},
        },
        this);
    m_editor = new ProfileEditor;
    m_browser = new RecordBrowser(m_model, m_editor, this);
    m_browser->setCountCaption(tr("Machine profiles"));
    m_browser->setEmptyText(tr("<p><b>No machine profile yet.</b></p><p>A profile holds the machine's nominal geometry, its ball-bar "
                               "and tolerances. Press <b>New</b> in the editor on the right to create one, or open another database "
                               "(File → Open database…).</p>"));
    m_firstStart = new QLabel(tr("<b>First steps:</b> check the machine profile on the right (geometry, ball-bar, measurement programs) and "
                                 "save it; then start Calibration → Guided calibration… to plan the poses, measure or import a "
                                 "session and identify the machine. F1 opens the manual."),
                              this);
    m_firstStart->setObjectName(QStringLiteral("firstStartHint"));
    m_firstStart->setWordWrap(true);
    m_firstStart->setMargin(6);
    m_firstStart->setStyleSheet(QStringLiteral("background:#fff8dc; border:1px solid #e0c060"));
    m_firstStart->hide();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // A wrapped label asks for the height of its narrowest layout: cap it at four lines.
    m_firstStart->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    m_firstStart->setMaximumHeight(4 * m_firstStart->fontMetrics().lineSpacing() + 14);
    layout->addWidget(m_firstStart);
    layout->addWidget(m_browser, 1);

    m_confirm = [this](const QString& question) {
        return QMessageBox::question(this, tr("HybridCal"), question, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    };

    connect(m_browser, &RecordBrowser::currentRowChanged, this, &ProfilesPage::showRow);
    connect(m_editor, &ProfileEditor::saveRequested, this, [this](const storage::MachineProfile& p) {
        if (auto r = saveProfile(p); !r)
            warn(r.error());
    });
    connect(m_editor, &ProfileEditor::duplicateRequested, this, [this](const storage::MachineProfile& p) {
        if (auto r = duplicateProfile(p.id); !r)
            warn(r.error());
    });
    connect(m_editor, &ProfileEditor::deleteRequested, this, [this](const storage::MachineProfile& p) {
        if (!m_confirm(tr("Delete the machine profile “%1”? This cannot be undone.").arg(p.name)))
            return;
        if (auto r = deleteProfile(p.id); !r)
            warn(r.error());
    });
    connect(m_editor, &ProfileEditor::newRequested, this, &ProfilesPage::newProfile);
}

std::expected<void, QString> ProfilesPage::reload()
{
    if (!m_db)
        return {};
    auto profiles = storage::ProfileRepository(*m_db).list();
    if (!profiles)
        return std::unexpected(profiles.error().toString());
    m_model->setRecords(*profiles);
    if (m_model->rowCount() > 0 && m_browser->currentSourceRow() < 0)
        m_browser->selectSourceRow(0);
    // First start: profiles (the default one) but nothing measured yet.
    const auto sessions = storage::SessionRepository(*m_db).list();
    m_firstStart->setVisible(m_model->rowCount() > 0 && sessions && sessions->isEmpty());
    return {};
}

qint64 ProfilesPage::currentProfileId() const
{
    const int row = m_browser->currentSourceRow();
    if (row >= 0)
        return m_model->record(row).id;
    return m_model->rowCount() > 0 ? m_model->record(0).id : 0;
}

QString ProfilesPage::profileName(qint64 id) const
{
    for (const auto& p : m_model->records())
        if (p.id == id)
            return p.name;
    return {};
}

std::optional<storage::MachineProfile> ProfilesPage::profile(qint64 id) const
{
    for (const auto& p : m_model->records())
        if (p.id == id)
            return p;
    return std::nullopt;
}

void ProfilesPage::showRow(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return;
    const storage::MachineProfile& chosen = m_model->record(row);
    if (m_editor->isModified()) {
        // The same profile again (a reload): keep the edits as they are.
        if (chosen.id != 0 && chosen.id == m_editor->profile().id)
            return;
        if (!discardEdits()) {
            selectProfile(m_editor->profile().id);
            return;
        }
    }
    m_editor->setProfile(chosen);
}

void ProfilesPage::newProfile()
{
    if (!discardEdits())
        return;
    storage::MachineProfile fresh;
    fresh.name = tr("New machine");
    m_browser->table()->clearSelection();
    m_editor->setProfile(fresh);
    m_editor->nameEdit()->setFocus();
    m_editor->nameEdit()->selectAll();
}

std::expected<qint64, QString> ProfilesPage::saveProfile(const storage::MachineProfile& profile)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    const auto errors = validateProfile(profile);
    if (!errors.isEmpty())
        return std::unexpected(tr("The profile was not saved: %1").arg(errors.first()));
    storage::ProfileRepository repo(*m_db);
    qint64 id = profile.id;
    if (id == 0) {
        auto added = repo.add(profile);
        if (!added)
            return std::unexpected(added.error().toString());
        id = *added;
    } else if (auto updated = repo.update(profile); !updated) {
        return std::unexpected(updated.error().toString());
    }
    // Stored: the editor holds nothing unsaved any more.
    m_editor->setModified(false);
    selectStored(id);
    emit statusMessage(tr("Saved profile “%1”").arg(profile.name));
    return id;
}

std::expected<qint64, QString> ProfilesPage::duplicateProfile(qint64 id)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    storage::ProfileRepository repo(*m_db);
    auto original = repo.get(id);
    if (!original)
        return std::unexpected(original.error().toString());
    QString name = tr("%1 (copy)").arg(original->name);
    for (int n = 2; repo.findByName(name).has_value(); ++n)
        name = tr("%1 (copy %2)").arg(original->name).arg(n);
    auto copy = repo.duplicate(id, name);
    if (!copy)
        return std::unexpected(copy.error().toString());
    selectStored(*copy);
    emit statusMessage(tr("Duplicated as “%1”").arg(name));
    return *copy;
}

std::expected<void, QString> ProfilesPage::deleteProfile(qint64 id)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    storage::ProfileRepository repo(*m_db);
    auto removed = repo.remove(id);
    if (!removed && removed.error().code == storage::StorageError::Code::InUse) {
        if (!m_confirm(tr("%1\nDelete the profile together with its sessions, calibrations and circular tests?").arg(removed.error().message)))
            return std::unexpected(tr("Kept the profile: %1").arg(removed.error().message));
        removed = repo.remove(id, storage::ProfileRepository::Removal::Cascade);
    }
    if (!removed)
        return std::unexpected(removed.error().toString());
    if (auto r = reload(); !r)
        emit statusMessage(r.error());
    emit profilesChanged();
    emit statusMessage(tr("Profile deleted"));
    return {};
}

bool ProfilesPage::discardEdits()
{
    if (!m_editor->isModified())
        return true;
    if (!m_confirm(tr("The machine profile “%1” has unsaved changes. Discard them?").arg(m_editor->profile().name)))
        return false;
    m_editor->setModified(false);
    return true;
}

void ProfilesPage::selectStored(qint64 id)
{
    // Read back what was stored, let the other pages follow, then show the stored profile.
    if (auto r = reload(); !r)
        emit statusMessage(r.error());
    emit profilesChanged();
    for (int row = 0; row < m_model->rowCount(); ++row)
        if (m_model->record(row).id == id)
            m_browser->selectSourceRow(row);
}

void ProfilesPage::selectProfile(qint64 id)
{
    const QSignalBlocker block(m_browser);
    for (int row = 0; row < m_model->rowCount(); ++row)
        if (m_model->record(row).id == id) {
            m_browser->selectSourceRow(row);
            return;
        }
    m_browser->table()->clearSelection();
}

void ProfilesPage::warn(const QString& text)
{
    emit statusMessage(text);
    QMessageBox::warning(this, tr("HybridCal"), text);
}

} // namespace hc::ui
