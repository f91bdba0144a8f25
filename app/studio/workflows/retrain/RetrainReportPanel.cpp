// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/RetrainReportPanel.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace snapid::studio {

RetrainReportPanel::RetrainReportPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("retrainReportPanel"));
    auto* layout = new QVBoxLayout(this);
    _status = new QLabel(this);
    _status->setObjectName(QStringLiteral("retrainStatus"));
    _status->setWordWrap(true);
    layout->addWidget(_status);
    auto* row = new QHBoxLayout;
    _progress = new QProgressBar(this);
    _progress->setObjectName(QStringLiteral("retrainProgress"));
    _cancel = new QPushButton(this);
    _cancel->setObjectName(QStringLiteral("retrainCancelButton"));
    row->addWidget(_progress, 1);
    row->addWidget(_cancel);
    layout->addLayout(row);
    _report = new QTextBrowser(this);
    _report->setObjectName(QStringLiteral("retrainReportView"));
    _report->setOpenLinks(false);
    layout->addWidget(_report, 1);
    connect(_cancel, &QPushButton::clicked, this, &RetrainReportPanel::cancelRequested);
    setRunning(false);
    retranslateUi();
}

void RetrainReportPanel::setRunning(bool running) {
    _cancel->setEnabled(running);
    _progress->setVisible(running);
    if (running) _progress->setRange(0, 0);
}

void RetrainReportPanel::setProgress(const QString& text, int done, int total) {
    _status->setText(text);
    if (total > 0) {
        _progress->setRange(0, total);
        _progress->setValue(done);
    } else {
        _progress->setRange(0, 0);
    }
}

void RetrainReportPanel::setStatus(const QString& text) {
    _status->setText(text);
}

QString RetrainReportPanel::status() const {
    return _status->text();
}

void RetrainReportPanel::setReportHtml(const QString& html) {
    _report->setHtml(html);
}

QString RetrainReportPanel::reportText() const {
    return _report->toPlainText();
}

void RetrainReportPanel::retranslateUi() {
    _cancel->setText(tr("Cancel"));
    if (_status->text().isEmpty())
        _status->setText(tr("Model ▸ Retrain & Deploy trains on the active dataset, validates and deploys."));
}

void RetrainReportPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QSize RetrainReportPanel::sizeHint() const {
    return {520, 480};
}

} // namespace snapid::studio
