// SPDX-License-Identifier: Apache-2.0
// The current trial's camera snapshot (trials/<id>.jpg) under the trial table: decoded off the
// GUI thread, a few kept in memory, shown scaled to fit with its aspect kept.
#pragma once

#include <QCache>
#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

namespace snapid::widgets {

class TrialSnapshotPreview : public QWidget {
    Q_OBJECT
public:
    explicit TrialSnapshotPreview(QWidget* parent = nullptr);
    ~TrialSnapshotPreview() override;

    /// The dataset folder the snapshots are in; empty hides the preview (nothing to look in).
    void setDatasetFolder(const QString& folder);
    QString datasetFolder() const { return _folder; }
    /// Shows this trial's snapshot (an empty id: none).
    void showTrial(const QString& trialId);
    /// Forgets the decoded images (the files may have changed) and reloads the shown one.
    void reload();

    QString trialId() const { return _trialId; }
    /// The decoded snapshot shown (scaled to at most kMaxDecodedWidth_px), null when none.
    QImage image() const { return _image; }

    QSize sizeHint() const override;

    static constexpr int kMaxDecodedWidth_px = 480;

signals:
    /// The preview finished looking for `trialId`'s snapshot; `found` false when it has none.
    void snapshotShown(const QString& trialId, bool found);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QString pathOf(const QString& trialId) const;
    void onLoaded();
    void startDecode(const QString& path);

    QString _folder;
    QString _trialId;
    QImage _image;
    bool _loading = false;
    QFutureWatcher<QImage> _watcher;
    QString _loadingPath; // the file wanted now
    QString _watcherPath; // the file being decoded (may be an older request)
    QCache<QString, QImage> _cache; // by path + modification time; cost in KiB
};

} // namespace snapid::widgets
