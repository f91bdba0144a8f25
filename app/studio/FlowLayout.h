// SPDX-License-Identifier: Apache-2.0
// A row of widgets (buttons) that wraps into more rows when its width is too small for them, so a
// narrow dock never needs a horizontal scroll bar for longer texts (Japanese) and none is cut.
#pragma once

#include <QLayout>
#include <QList>

namespace snapid::studio {

class FlowLayout final : public QLayout {
public:
    FlowLayout() = default;
    ~FlowLayout() override;

    void addItem(QLayoutItem* item) override;
    int count() const override { return int(_items.size()); }
    QLayoutItem* itemAt(int index) const override { return _items.value(index); }
    QLayoutItem* takeAt(int index) override;
    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    /// The widest item: narrower than that, an item would be cut.
    QSize minimumSize() const override;
    /// All items in one row.
    QSize sizeHint() const override;
    void setGeometry(const QRect& rect) override;

private:
    int gap() const;
    /// Places the items in rows within `rect` (only measures unless `apply`); the height used.
    int arrange(const QRect& rect, bool apply) const;

    QList<QLayoutItem*> _items;
};

} // namespace snapid::studio
