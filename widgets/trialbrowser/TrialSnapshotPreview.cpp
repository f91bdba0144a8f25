// SPDX-License-Identifier: Apache-2.0
#include "trialbrowser/TrialSnapshotPreview.h"

#include "method/Dataset.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QImageReader>
#include <QPainter>
#include <QtConcurrent/QtConcurrentRun>

namespace snapid::widgets {

namespace {
constexpr int kCacheBudget_KiB = 16 * 1024; // ~40 decoded 480 x 360 previews

QString cacheKey(const QString& path) {
    const QFileInfo info(path);
    return path + QLatin1Char('@') + QString::number(info.lastModified().toMSecsSinceEpoch());
}

// Runs on a pool thread: a 640 x 480 JPEG decodes in a few ms, a large one in tens.
QImage decodeSnapshot(const QString& path) {
    QImageReader reader(path);
    const QSize size = reader.size();
    if (size.width() > TrialSnapshotPreview::kMaxDecodedWidth_px)
        reader.setScaledSize(size.scaled(TrialSnapshotPreview::kMaxDecodedWidth_px, size.height(), Qt::KeepAspectRatio));
    return reader.read();
}
} // namespace

TrialSnapshotPreview::TrialSnapshotPreview(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("trialSnapshotPreview"));
    _cache.setMaxCost(kCacheBudget_KiB);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    connect(&_watcher, &QFutureWatcher<QImage>::finished, this, &TrialSnapshotPreview::onLoaded);
    hide();
}

TrialSnapshotPreview::~TrialSnapshotPreview() { _watcher.waitForFinished(); }

QSize TrialSnapshotPreview::sizeHint() const {
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    return {em * 16, em * 12};
}

QString TrialSnapshotPreview::pathOf(const QString& trialId) const {
    return QDir(_folder).absoluteFilePath(QString::fromStdString(snapid::trialSnapshotFile(trialId.toStdString())));
}

void TrialSnapshotPreview::setDatasetFolder(const QString& folder) {
    _folder = folder;
    setVisible(!folder.isEmpty());
    reload();
}

void TrialSnapshotPreview::reload() {
    _cache.clear();
    if (_watcher.isRunning()) _watcherPath.clear(); // its file may have changed since: decode again
    const QString id = _trialId;
    _trialId.clear();
    showTrial(id);
}

void TrialSnapshotPreview::showTrial(const QString& trialId) {
    if (trialId == _trialId) return;
    _trialId = trialId;
    _image = QImage();
    _loadingPath.clear();
    update();
    if (_folder.isEmpty() || trialId.isEmpty()) {
        _loading = false;
        if (!trialId.isEmpty()) emit snapshotShown(trialId, false);
        return;
    }
    const QString path = pathOf(trialId);
    if (!QFileInfo::exists(path)) {
        _loading = false;
        emit snapshotShown(trialId, false);
        return;
    }
    if (const QImage* cached = _cache.object(cacheKey(path))) {
        _loading = false;
        _image = *cached;
        update();
        emit snapshotShown(trialId, true);
        return;
    }
    // One decode at a time; a newer request waits for it and then starts (see onLoaded).
    _loading = true;
    _loadingPath = path;
    if (!_watcher.isRunning()) startDecode(path);
}

void TrialSnapshotPreview::onLoaded() {
    const QImage image = _watcher.future().result();
    // Whatever was decoded is right for its own file: keep it.
    if (!image.isNull() && !_watcherPath.isEmpty())
        _cache.insert(cacheKey(_watcherPath), new QImage(image), qMax<qsizetype>(1, image.sizeInBytes() / 1024));
    if (!_loading) return;
    if (_watcherPath != _loadingPath) { // the user moved on while it decoded: decode the wanted one
        startDecode(_loadingPath);
        return;
    }
    _loading = false;
    _image = image;
    update();
    emit snapshotShown(_trialId, !image.isNull());
}

void TrialSnapshotPreview::startDecode(const QString& path) {
    _watcherPath = path;
    _watcher.setFuture(QtConcurrent::run(decodeSnapshot, path));
}

void TrialSnapshotPreview::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Window));
    const int line = fontMetrics().height();
    const QRect caption(0, height() - line, width(), line);
    const QRect picture = rect().adjusted(0, 0, 0, -line - line / 4);
    QString text;
    if (_trialId.isEmpty()) text = tr("No trial selected");
    else if (!_image.isNull()) text = tr("Camera snapshot of %1").arg(_trialId);
    else if (_loading) text = tr("Loading the snapshot of %1…").arg(_trialId);
    else text = tr("No camera snapshot for %1").arg(_trialId);
    if (!_image.isNull()) {
        const QSize fitted = _image.size().scaled(picture.size(), Qt::KeepAspectRatio);
        const QRect target(picture.x() + (picture.width() - fitted.width()) / 2,
                           picture.y() + (picture.height() - fitted.height()) / 2, fitted.width(), fitted.height());
        painter.setRenderHint(QPainter::SmoothPixmapTransform);
        painter.drawImage(target, _image);
    } else {
        painter.fillRect(picture, palette().color(QPalette::AlternateBase));
    }
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(caption, Qt::AlignCenter, fontMetrics().elidedText(text, Qt::ElideMiddle, width()));
}

} // namespace snapid::widgets
