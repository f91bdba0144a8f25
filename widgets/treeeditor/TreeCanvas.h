// SPDX-License-Identifier: Apache-2.0
// The drawing of one phase's decision tree: node boxes in a tidy layout, the accuracy legend,
// the selected node and the decision path of the current trial. Paints the screen and exports.
#pragma once

#include "treeeditor/TreeLayout.h"

#include "method/Identifier.h"
#include "method/Tree.h"

#include <QWidget>

#include <map>
#include <optional>
#include <set>

namespace snapid::widgets {

class TreeCanvas : public QWidget {
    Q_OBJECT
public:
    explicit TreeCanvas(QWidget* parent = nullptr);

    /// Copies what the drawing needs from `tree`; `title` heads the exported picture (on screen the
    /// editor shows it above the scroll area, where scrolling never cuts it).
    void setTree(const Tree& tree, const QString& title);
    const QString& title() const { return _title; }
    /// No tree: `message` is drawn instead.
    void clearTree(const QString& message);
    void setFoldedNodes(const std::set<int>& ids);
    void setSelectedNode(int id); ///< -1: none
    int selectedNode() const { return _selected; }
    /// The path of the current trial in this tree (or none) and the thresholds it was judged by.
    void setPath(const std::optional<PhasePath>& path, const IdentifySettings& settings);

    /// Fit: the drawing scales down (never up) to the widget, but not below legibleScale(): a
    /// larger tree keeps that scale and the widget asks for the room (the scroll area scrolls).
    /// Otherwise it is drawn at `zoom`.
    void setFitToView(bool fit);
    bool fitToView() const { return _fit; }
    void zoomBy(double factor);
    double scale() const;
    /// The scale at which the node text is 8 px high.
    double legibleScale() const;

    /// The box of node `id` in this widget's coordinates (empty when the node is not drawn).
    QRect nodeRect(int id) const;
    /// The node under a point of this widget, or -1.
    int nodeAt(const QPoint& point) const;
    bool isOnPath(int id) const;
    /// The visited node has |score| or its accuracy at or under the probing thresholds.
    bool isUnderThreshold(int id) const;
    /// "s +0.53 · p 0.87" for a visited internal node, empty otherwise.
    QString pathBadge(int id) const;
    const TreeLayout& layout() const { return _layout; }

    /// The drawing at scale 1 as on screen (legend and tree): its size and painter.
    QSize contentSize() const;
    void paintContent(QPainter& painter) const;
    /// The exported picture: the title above the drawing.
    QSize pictureSize() const;
    void paintPicture(QPainter& painter) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void nodeClicked(int id);
    /// Keyboard navigation asks for another node (parent, child).
    void nodeRequested(int id);
    /// A drag on empty space asks the view to scroll by `delta` pixels (as a map is dragged).
    void panRequested(const QPoint& delta);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    struct Visit {
        double score = 0.0;
        double probability = 0.0;
        bool underThreshold = false;
        bool positiveSide = false;
    };
    QRectF _boxOf(const TreeLayoutNode& n) const; ///< content coordinates
    QTransform _toWidget() const;
    void _relayout();
    void _updateMinimumSize();
    void _drawNode(QPainter& p, const TreeNode& node, const TreeLayoutNode& ln) const;
    void _drawLegend(QPainter& p, double width) const;
    void _drawBadge(QPainter& p, const QRectF& box, const Visit& v) const;
    QString _badgeText(const Visit& v) const;

    Tree _tree; ///< the nodes without their classifiers and fPCA (not drawn)
    QString _title;
    QString _message;
    std::set<int> _folded;
    TreeLayout _layout;
    int _selected = -1;
    std::map<int, Visit> _visits;
    std::set<int> _pathNodes;
    bool _fit = true;
    double _zoom = 1.0;
    std::optional<QPoint> _panFrom; ///< the screen position of a drag on empty space
};

} // namespace snapid::widgets
