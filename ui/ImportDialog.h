#pragma once

#include "storage/Records.h"

#include <QDialog>
#include <QList>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace hc::ui {

/// Before a session or trace file is imported: which machine profile it was measured on (and,
/// for a session, who measured it), and whether the same file (same SHA-256) is already stored,
/// offering to open the stored record instead of storing the file a second time.
class ImportDialog final : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Session, Trace };
    /// What the user chose: import (result() Accepted), open the stored record (OpenExisting),
    /// or nothing (Rejected).
    enum Outcome { OpenExisting = 2 };

    /// `duplicates`: ids of the stored sessions or tests with the file's SHA-256, oldest first.
    ImportDialog(Kind kind, const QString& fileName, const QList<storage::MachineProfile>& profiles, qint64 currentProfileId,
                 const QList<qint64>& duplicates, QWidget* parent = nullptr);

    qint64 profileId() const;
    /// Sessions: the operator to store (empty: the file's own `# operator:`).
    QString operatorName() const;
    /// The stored record "Open existing" opens: the newest duplicate, 0 when none.
    qint64 existingId() const { return m_duplicates.isEmpty() ? 0 : m_duplicates.last(); }

    QComboBox* profileBox() const { return m_profile; }
    QLineEdit* operatorEdit() const { return m_operator; }
    QLabel* duplicateLabel() const { return m_duplicate; }
    QPushButton* openExistingButton() const { return m_openExisting; }
    QPushButton* importButton() const { return m_import; }

private:
    QList<qint64> m_duplicates;
    QComboBox* m_profile = nullptr;
    QLineEdit* m_operator = nullptr;
    QLabel* m_duplicate = nullptr;
    QPushButton* m_openExisting = nullptr;
    QPushButton* m_import = nullptr;
};

} // namespace hc::ui
