// SPDX-License-Identifier: Apache-2.0
#include "camera/TrialSnapshotWriter.h"

#include "method/AtomicFile.h"
#include "method/Dataset.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QImageWriter>

#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace snapid::widgets {

namespace {
std::runtime_error failure(const QString& message) { return std::runtime_error(message.toStdString()); }
// The translation context of these free functions; lupdate reads it from the macro.
struct TrialSnapshotWriterText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::TrialSnapshotWriter)
};
} // namespace

QString trialSnapshotPath(const QString& datasetFolder, const QString& trialId) {
    return QDir(datasetFolder).absoluteFilePath(QString::fromStdString(snapid::trialSnapshotFile(trialId.toStdString())));
}

QString writeTrialSnapshot(const QImage& image, const QString& datasetFolder, const QString& trialId, int jpegQuality) {
    if (!snapid::isValidTrialId(trialId.toStdString()))
        throw failure(TrialSnapshotWriterText::tr(
                          "cannot store a snapshot for trial '%1': not a valid trial id ([A-Za-z0-9_.-]+)")
                          .arg(trialId));
    const QString path = trialSnapshotPath(datasetFolder, trialId);
    if (image.isNull())
        throw failure(
            TrialSnapshotWriterText::tr("cannot write %1: there is no image (no frame yet)").arg(path));

    // Encoded in memory first, so that the file on disk is only ever replaced by a whole JPEG.
    QByteArray jpeg;
    QBuffer buffer(&jpeg);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "jpg");
    writer.setQuality(jpegQuality);
    if (!writer.write(image))
        throw failure(TrialSnapshotWriterText::tr("cannot write %1: %2").arg(path, writer.errorString()));

    const std::filesystem::path file = path.toStdString();
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    if (error)
        throw failure(TrialSnapshotWriterText::tr("cannot write %1: cannot create its folder (%2)")
                          .arg(path, QString::fromStdString(error.message())));
    snapid::writeFileAtomically(file, std::string_view(jpeg.constData(), size_t(jpeg.size())));
    return path;
}

} // namespace snapid::widgets
