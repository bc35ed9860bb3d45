#pragma once

#include "storage/Records.h"

#include <QMap>
#include <QWidget>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace hc::ui {

/// Field names used by validateProfile() and the editor's message labels.
namespace ProfileField {
inline constexpr const char* Name = "name";
inline constexpr const char* Ra = "ra";
inline constexpr const char* Rb = "rb";
inline constexpr const char* L0 = "L0";
inline constexpr const char* L1 = "L1";
inline constexpr const char* L2 = "L2";
inline constexpr const char* D0 = "d0";
inline constexpr const char* Stroke = "stroke";
inline constexpr const char* WristLimit = "wristLimit";
inline constexpr const char* Accuracy = "accuracy";
inline constexpr const char* BarLengths = "barLengths";
inline constexpr const char* AxisLetters = "axisLetters";
inline constexpr const char* CaptureCode = "captureCode";
inline constexpr const char* Dwell = "dwell";
inline constexpr const char* Feed = "feed";
} // namespace ProfileField

/// Validation of a machine profile: field → message a technician can act on. Empty = valid.
/// Positive lengths, stroke > 0, and the reference pose (platform at L0, legs at d_i0) must be
/// reachable: |p0 + b_i − a_i| has to equal the retracted actuator length.
QMap<QString, QString> validateProfile(const storage::MachineProfile& profile);

/// Editor of the Table 3 geometry, strokes, wrist limit, ball-bar instrument and the fields of
/// the machine's measurement programs (axis letters, capture M code, dwell, feed), with a
/// validation message next to each field.
class ProfileEditor final : public QWidget {
    Q_OBJECT
public:
    explicit ProfileEditor(QWidget* parent = nullptr);

    void setProfile(const storage::MachineProfile& profile);
    /// The profile as edited (id and timestamps of the loaded one).
    storage::MachineProfile profile() const;
    bool isValid() const { return m_errors.isEmpty(); }
    bool isModified() const { return m_modified; }
    void setModified(bool modified);
    QString message(const QString& field) const;

    QLineEdit* nameEdit() const { return m_name; }
    QLineEdit* axisLettersEdit() const { return m_axisLetters; }
    QLineEdit* captureCodeEdit() const { return m_captureCode; }
    QDoubleSpinBox* field(const QString& name) const { return m_fields.value(name); }
    QPushButton* saveButton() const { return m_save; }
    QPushButton* duplicateButton() const { return m_duplicate; }
    QPushButton* deleteButton() const { return m_delete; }
    QPushButton* newButton() const { return m_new; }
    /// "Revert" (a stored profile: back to what is stored) or "Cancel" (a new one: dropped).
    QPushButton* revertButton() const { return m_revert; }

signals:
    void saveRequested(const hc::storage::MachineProfile& profile);
    void duplicateRequested(const hc::storage::MachineProfile& profile);
    void deleteRequested(const hc::storage::MachineProfile& profile);
    void newRequested();
    /// Cancel on a new, unsaved profile: show the selected stored one instead.
    void cancelNewRequested();

private:
    void revalidate();
    QDoubleSpinBox* addLength(QFormLayout* form, const QString& key, const QString& label, const QString& tip, double max);
    QLineEdit* addText(QFormLayout* form, const QString& key, const QString& label, const QString& tip);

    storage::MachineProfile m_loaded;
    QLineEdit* m_name = nullptr;
    QMap<QString, QDoubleSpinBox*> m_fields;
    QMap<QString, QLabel*> m_messages;
    QLineEdit* m_instrument = nullptr;
    QLineEdit* m_barLengths = nullptr;
    QLineEdit* m_axisLetters = nullptr;
    QLineEdit* m_captureCode = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLabel* m_reference = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_duplicate = nullptr;
    QPushButton* m_delete = nullptr;
    QPushButton* m_new = nullptr;
    QPushButton* m_revert = nullptr;
    QMap<QString, QString> m_errors;
    bool m_modified = false;
    bool m_loading = false;
};

} // namespace hc::ui
