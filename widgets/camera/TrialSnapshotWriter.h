// SPDX-License-Identifier: Apache-2.0
// A trial's camera snapshot in a dataset folder: trials/<id>.jpg (docs/formats.md).
#pragma once

#include <QImage>
#include <QString>

namespace snapid::widgets {

/// The JPEG quality snapshots are stored with (0..100): sharp enough to see a part's seat.
inline constexpr int kSnapshotJpegQuality = 90;

/// The absolute path of a trial's snapshot in `datasetFolder` (trials/<id>.jpg).
QString trialSnapshotPath(const QString& datasetFolder, const QString& trialId);

/// Writes `image` as trials/<id>.jpg into `datasetFolder` atomically (a temporary beside it,
/// flushed, renamed: readers see the old snapshot or the new one, never a torn file); creates
/// trials/ when missing. Returns the path written. Throws std::runtime_error naming the file, or
/// the trial id when it is not a valid one, or saying the image is empty.
QString writeTrialSnapshot(const QImage& image, const QString& datasetFolder, const QString& trialId,
                           int jpegQuality = kSnapshotJpegQuality);

} // namespace snapid::widgets
