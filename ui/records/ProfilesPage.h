#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QWidget>

class QLabel;

#include <expected>
#include <functional>

namespace hc::storage {
class Database;
}

namespace hc::ui {

class ProfileEditor;
class RecordBrowser;

using ProfileTableModel = RecordTableModel<storage::MachineProfile>;

/// The machine profiles: their table and, beside it, the editor of the selected one with its
/// save, duplicate, delete and new buttons. Unsaved edits are never dropped without asking.
class ProfilesPage final : public QWidget {
    Q_OBJECT
public:
    explicit ProfilesPage(QWidget* parent = nullptr);

    /// The database the page reads and writes (not owned; null: none open).
    void setDatabase(storage::Database* database) { m_db = database; }
    /// Read the profiles again; the selection (or the first profile) stays shown.
    std::expected<void, QString> reload();
    /// Asked before destructive actions (default: a message box).
    void setConfirmation(std::function<bool(const QString&)> confirm) { m_confirm = std::move(confirm); }
    /// What to do with unsaved edits before they would be lost.
    enum class UnsavedChoice { Save, Discard, Cancel };
    /// Asked when unsaved edits would be lost (default: a message box with Save, Discard, Cancel).
    void setUnsavedChoice(std::function<UnsavedChoice(const QString&)> choose) { m_unsavedChoice = std::move(choose); }

    ProfileTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    ProfileEditor* editor() const { return m_editor; }
    /// The selected profile, or the first one; 0 when there is none.
    qint64 currentProfileId() const;
    /// Name of the profile `id`, empty when it is not listed.
    QString profileName(qint64 id) const;
    /// The listed profile with this id, if any.
    std::optional<storage::MachineProfile> profile(qint64 id) const;

    std::expected<qint64, QString> saveProfile(const storage::MachineProfile& profile);
    std::expected<qint64, QString> duplicateProfile(qint64 id);
    /// Asks once, in plain words naming what goes with it (its sessions, calibrations and circular
    /// tests), and deletes only when confirmed.
    std::expected<void, QString> deleteProfile(qint64 id);
    /// Before unsaved profile edits would be lost: Save, Discard or Cancel; true when there are
    /// none left to lose (saved or discarded).
    bool discardEdits();

signals:
    void statusMessage(const QString& text);
    /// Profiles were stored or removed (a cascade also removes the records of other pages).
    void profilesChanged();

private:
    /// deleteProfile(): false when the user said no.
    std::expected<bool, QString> removeAfterAsking(qint64 id);
    void showRow(int row);
    void newProfile();
    void selectProfile(qint64 id);
    void selectStored(qint64 id);
    void warn(const QString& text);

    storage::Database* m_db = nullptr;
    ProfileTableModel* m_model = nullptr;
    ProfileEditor* m_editor = nullptr;
    QLabel* m_firstStart = nullptr; ///< the first-start hint: shown while the database holds no session
    RecordBrowser* m_browser = nullptr;
    std::function<bool(const QString&)> m_confirm;
    std::function<UnsavedChoice(const QString&)> m_unsavedChoice;
};

} // namespace hc::ui
