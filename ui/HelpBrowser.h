#pragma once

#include <QDialog>

class QTextBrowser;

namespace hc::ui {

/// The help pages of resources/help in the workstation's language (Help → HybridCal help, F1).
class HelpBrowser final : public QDialog {
    Q_OBJECT
public:
    /// `page` is a file of resources/help/<language>/, e.g. "workflow.html", optionally with a
    /// section: "workflow.html#plan".
    explicit HelpBrowser(const QString& page = QStringLiteral("index.html"), QWidget* parent = nullptr);
    void showPage(const QString& page);
    QTextBrowser* browser() const { return m_browser; }

private:
    QTextBrowser* m_browser = nullptr;
};

/// The resource URL of a help page (and its #section) in the current language (English where it
/// has none).
QUrl helpPageUrl(const QString& page);

} // namespace hc::ui
