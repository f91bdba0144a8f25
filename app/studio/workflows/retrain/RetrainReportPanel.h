// SPDX-License-Identifier: Apache-2.0
// The Retrain & Deploy dock's content: what runs (progress per phase and node, Cancel) and,
// once validated, the candidate's report with the gate's verdict and the diff.
#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QTextBrowser;

namespace snapid::studio {

class RetrainReportPanel : public QWidget {
    Q_OBJECT
public:
    explicit RetrainReportPanel(QWidget* parent = nullptr);

    void setRunning(bool running);
    void setProgress(const QString& text, int done, int total);
    void setStatus(const QString& text);
    QString status() const;
    void setReportHtml(const QString& html);
    QString reportText() const;

    void retranslateUi();
    QSize sizeHint() const override;

signals:
    void cancelRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    QLabel* _status = nullptr;
    QProgressBar* _progress = nullptr;
    QPushButton* _cancel = nullptr;
    QTextBrowser* _report = nullptr;
};

} // namespace snapid::studio
