#pragma once

#include "storage/ForeignTrace.h"

#include <QByteArray>
#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace hc::ui {

/// The column mapping of another instrument's trace file, remembered per machine profile
/// (QSettings group "foreignTrace/<profile name>").
storage::ForeignTraceMapping loadForeignMapping(const QString& profileName);
void saveForeignMapping(const QString& profileName, const storage::ForeignTraceMapping& mapping);

/// The mapping fields and a preview of the file's first rows with the parsed angle and
/// deviation (or the row's error with line:column). OK only while the mapping is usable and
/// the previewed rows parse.
class ForeignTraceDialog final : public QDialog {
    Q_OBJECT
public:
    ForeignTraceDialog(const QString& fileName, QByteArray bytes, const storage::ForeignTraceMapping& initial, QWidget* parent = nullptr);

    storage::ForeignTraceMapping mapping() const;
    /// With the direction given by the file: the file of the other direction (same layout), or
    /// empty for one file. Always empty while a column gives the direction.
    QString secondFile() const;
    void setSecondFile(const QString& path);
    QLineEdit* secondFileEdit() const { return m_secondFile; }
    QTableWidget* preview() const { return m_preview; }
    /// The line below the preview: the mapping's problem, the first row error, or the rows read.
    QString status() const;

    static constexpr int kPreviewRows = 20;

private:
    void setMapping(const storage::ForeignTraceMapping& m);
    void refresh();

    QString m_fileName;
    QByteArray m_bytes;
    QComboBox* m_delimiter = nullptr;
    QCheckBox* m_decimalComma = nullptr;
    QSpinBox* m_skip = nullptr;
    QComboBox* m_position = nullptr; ///< angle or time
    QSpinBox* m_positionColumn = nullptr;
    QDoubleSpinBox* m_feed = nullptr;
    QDoubleSpinBox* m_startAngle = nullptr;
    QSpinBox* m_deviationColumn = nullptr;
    QComboBox* m_unit = nullptr;
    QSpinBox* m_directionColumn = nullptr;
    QLineEdit* m_ccw = nullptr;
    QLineEdit* m_cw = nullptr;
    QComboBox* m_fileDirection = nullptr;
    QLineEdit* m_secondFile = nullptr;
    QPushButton* m_browseSecond = nullptr;
    QDoubleSpinBox* m_radius = nullptr;
    QComboBox* m_plane = nullptr;
    QTableWidget* m_preview = nullptr;
    QLabel* m_status = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
};

} // namespace hc::ui
