#include "ui/records/ProfilesPage.h"

#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"
#include "ui/records/RecordFormat.h"

#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QSet>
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
    m_unsavedChoice = [this](const QString& question) {
        switch (QMessageBox::question(this, tr("HybridCal"), question, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                      QMessageBox::Save)) {
        case QMessageBox::Save: return UnsavedChoice::Save;
        case QMessageBox::Discard: return UnsavedChoice::Discard;
        default: return UnsavedChoice::Cancel;
        }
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
        if (auto r = removeAfterAsking(p.id); !r)
            warn(r.error());
    });
    connect(m_editor, &ProfileEditor::newRequested, this, &ProfilesPage::newProfile);
    connect(m_editor, &ProfileEditor::cancelNewRequested, this, [this]() {
        m_editor->setModified(false);
        const int row = m_browser->currentSourceRow();
        if (row >= 0)
            m_editor->setProfile(m_model->record(row));
        else if (m_model->rowCount() > 0)
            m_browser->selectSourceRow(0);
        else
            m_editor->setProfile(storage::MachineProfile{});
    });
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
    const storage::MachineProfile chosen = m_model->record(row); // a copy: saving reloads the model
    if (m_editor->isModified()) {
        // The same profile again (a reload): keep the edits as they are.
        if (chosen.id != 0 && chosen.id == m_editor->profile().id)
            return;
        if (!discardEdits()) {
            selectProfile(m_editor->profile().id);
            return;
        }
        selectProfile(chosen.id); // saving selected the saved profile
        for (const auto& p : m_model->records())
            if (p.id == chosen.id) {
                m_editor->setProfile(p);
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
    auto removed = removeAfterAsking(id);
    if (!removed)
        return std::unexpected(removed.error());
    if (!*removed)
        return std::unexpected(tr("The machine profile was kept."));
    return {};
}

std::expected<bool, QString> ProfilesPage::removeAfterAsking(qint64 id)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    storage::ProfileRepository repo(*m_db);
    auto profile = repo.get(id);
    if (!profile)
        return std::unexpected(profile.error().toString());
    // One question, naming everything that goes with the profile.
    auto sessions = storage::SessionRepository(*m_db).list(id);
    auto calibrations = storage::CalibrationRepository(*m_db).list();
    auto tests = storage::CircularTestRepository(*m_db).list(id);
    if (!sessions || !calibrations || !tests)
        return std::unexpected(!sessions ? sessions.error().toString() : !calibrations ? calibrations.error().toString() : tests.error().toString());
    QSet<qint64> sessionIds;
    for (const auto& s : *sessions)
        sessionIds.insert(s.id);
    int calibrationCount = 0;
    for (const auto& c : *calibrations)
        calibrationCount += sessionIds.contains(c.sessionId) ? 1 : 0;
    QString question;
    if (sessions->isEmpty() && tests->isEmpty()) {
        question = tr("Delete the machine profile “%1”? This cannot be undone.").arg(profile->name);
    } else {
        // English has no .qm for its plurals: the singular is its own text, the %n form carries
        // the plural (and the German numerus forms).
        const int n = int(sessions->size()), t = int(tests->size());
        const QString sessionText = n == 1 ? tr("1 session") : tr("%n sessions", nullptr, n);
        const QString calibrationText = calibrationCount == 1 ? tr("1 calibration") : tr("%n calibrations", nullptr, calibrationCount);
        const QString testText = t == 1 ? tr("1 circular test") : tr("%n circular tests", nullptr, t);
        question = tr("Delete the machine profile “%1” and everything measured with it: %2, %3 and %4? This cannot be undone.")
                       .arg(profile->name, sessionText, calibrationText, testText);
    }
    if (!m_confirm(question)) {
        emit statusMessage(tr("Kept the machine profile “%1”.").arg(profile->name));
        return false;
    }
    auto removed = repo.remove(id, sessions->isEmpty() && tests->isEmpty() ? storage::ProfileRepository::Removal::RefuseWhileUsed
                                                                            : storage::ProfileRepository::Removal::Cascade);
    if (!removed)
        return std::unexpected(removed.error().toString());
    if (auto r = reload(); !r)
        emit statusMessage(r.error());
    emit profilesChanged();
    emit statusMessage(tr("Profile deleted"));
    return true;
}

bool ProfilesPage::discardEdits()
{
    if (!m_editor->isModified())
        return true;
    const storage::MachineProfile edited = m_editor->profile();
    switch (m_unsavedChoice(tr("The machine profile “%1” has changes that are not saved. Save them?").arg(edited.name))) {
    case UnsavedChoice::Cancel: return false;
    case UnsavedChoice::Discard: m_editor->setModified(false); return true;
    case UnsavedChoice::Save: break;
    }
    if (!m_editor->isValid()) {
        warn(tr("The profile cannot be saved as it is: correct the fields marked in red, or discard the changes."));
        return false;
    }
    if (auto saved = saveProfile(edited); !saved) {
        warn(saved.error());
        return false;
    }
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
