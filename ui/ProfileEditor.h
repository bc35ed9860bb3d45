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
inline constexpr const char* ScrewPitch = "screwPitch";
// The circular test's acceptance limits: an empty field is no limit.
inline constexpr const char* LimitG = "limitG";
inline constexpr const char* LimitGb = "limitGb";
inline constexpr const char* LimitH = "limitH";
inline constexpr const char* LimitCyclic = "limitCyclic";
inline constexpr const char* LimitBacklash = "limitBacklash"; ///< five fields, d1 d2 d3 θ4 θ5
inline constexpr const char* LimitLag = "limitLag";           ///< five fields, d1 d2 d3 θ4 θ5
} // namespace ProfileField

/// Validation of a machine profile: field → message a technician can act on. Empty = valid.
/// Positive lengths, stroke > 0, and the reference pose (platform at L0, legs at d_i0) must be
/// reachable: |p0 + b_i − a_i| has to equal the retracted actuator length.
QMap<QString, QString> validateProfile(const storage::MachineProfile& profile);

/// Editor of the Table 3 geometry, strokes, wrist limit, ball-bar instrument, the fields of
/// the machine's measurement programs (axis letters, capture M code, dwell, feed), the screw
/// pitch and the circular test's tolerances (typed in the window's number notation; an empty
/// field is no limit), with a validation message next to each field.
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
    /// The text field of a limit (ProfileField::Limit…); `axis` 0…4 for backlash and lag.
    QLineEdit* limitEdit(const QString& name, int axis = 0) const { return m_limits.value(name).value(axis); }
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
    void addLimits(QFormLayout* form, const QString& key, const QString& label, const QString& tip, int count);

    storage::MachineProfile m_loaded;
    QLineEdit* m_name = nullptr;
    QMap<QString, QDoubleSpinBox*> m_fields;
    QMap<QString, QList<QLineEdit*>> m_limits;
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
