// SPDX-License-Identifier: Apache-2.0
// The dx–dθz plane of a campaign: the planned offsets (hollow), the recorded trials (filled, in
// their state's colour), the skipped ones (crosses) and the trial running now (ringed). The Plan
// page's preview and the Summary page's coverage.
#pragma once

#include <QRectF>
#include <QStringList>
#include <QWidget>

#include <optional>
#include <vector>

namespace snapid::studio {

class OffsetPlaneWidget : public QWidget {
    Q_OBJECT
public:
    struct Point {
        enum class Kind { Planned, Recorded, Skipped };
        double dx_mm = 0.0;
        double dtheta_z_deg = 0.0;
        Kind kind = Kind::Planned;
        std::optional<int> state; ///< Recorded: the trial's state
    };

    explicit OffsetPlaneWidget(QWidget* parent = nullptr);

    void setPoints(std::vector<Point> points);
    const std::vector<Point>& points() const { return _points; }
    /// The offset of the running trial, ringed (nothing: none).
    void setCurrent(std::optional<Point> current);

    /// The legend's entries above the plane, in the current language: planned, recorded, skipped, current.
    QStringList legendTexts() const;
    /// Where each legend item (marker and meaning) is drawn, wrapped into as many rows as the width
    /// needs (a translation, a narrow page); `height` (if given) gets the rows' height.
    std::vector<QRectF> legendLayout(double* height = nullptr) const;

    QSize sizeHint() const override { return {300, 260}; }
    QSize minimumSizeHint() const override { return {160, 140}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    /// Where the plane is drawn: the plot rectangle and its symmetric ranges (whole units).
    struct Frame {
        QRectF plot;
        double rangeX = 2.0, rangeT = 2.0;
        int left = 0; ///< the width left of the plot for the tick labels and the axis title
        QPointF toScreen(double dx, double dt) const;
    };
    Frame frame() const;
    /// The markers with their meaning at the top of the widget (legendLayout()).
    void drawLegend(QPainter& p) const;
    /// Grid lines and ticks at whole units, the frame and the axis titles.
    void drawAxes(QPainter& p, const Frame& f) const;
    /// One marker per offset (repeats: one, bigger, with the recorded count), then the running one.
    void drawMarkers(QPainter& p, const Frame& f) const;

    std::vector<Point> _points;
    std::optional<Point> _current;
};

} // namespace snapid::studio
