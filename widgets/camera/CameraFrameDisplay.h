// SPDX-License-Identifier: Apache-2.0
// The picture area of the camera view: the newest frame, scaled to fit with its aspect kept.
#pragma once

#include <QImage>
#include <QWidget>

namespace snapid::widgets {

class CameraFrameDisplay : public QWidget {
    Q_OBJECT
public:
    explicit CameraFrameDisplay(QWidget* parent = nullptr);

    void setFrame(const QImage& frame);
    QImage frame() const { return _frame; }
    /// Shown while there is no frame ("No camera open").
    void setPlaceholderText(const QString& text);
    /// Where the frame is drawn: the largest rectangle of the frame's aspect that fits, centred.
    QRect frameRect() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage _frame;
    QString _placeholder;
};

} // namespace snapid::widgets
