// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/SuggestedOffsetTable.h"

#include "CoreMessageText.h"

#include <QHeaderView>

namespace snapid::studio {

namespace {

QTableWidgetItem* numberItem(double value) {
    // Two decimals with '.', as `snapid suggest` prints them and the plan CSV holds them.
    auto* item = new QTableWidgetItem(QString::number(value, 'f', 2));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

} // namespace

SuggestedOffsetTable::SuggestedOffsetTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
    setObjectName(QStringLiteral("suggestedOffsets"));
    setHorizontalHeaderLabels({tr("dx (mm)"), tr("dθz (°)"), tr("Why suggested")});
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setWordWrap(true);
    setTextElideMode(Qt::ElideNone);
    setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the reasons wrap instead
    QHeaderView* header = horizontalHeader();
    header->setSectionResizeMode(Dx, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(DthetaZ, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(Why, QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents); // wrapped reasons: taller rows
    // A narrower or wider reason column wraps its reasons again.
    connect(header, &QHeaderView::sectionResized, this, [this](int column) {
        if (column == Why) resizeRowsToContents();
    });
    setToolTip(tr("Why each offset is worth collecting, best first: trials near it the model decided with a small "
                  "margin (wrongly, or with its phases disagreeing), or a sparsely covered stretch of the success "
                  "boundary"));
}

void SuggestedOffsetTable::setSuggestions(const std::vector<snapid::SuggestedOffset>& suggestions) {
    clearContents();
    setRowCount(static_cast<int>(suggestions.size()));
    for (int row = 0; row < rowCount(); ++row) {
        const snapid::SuggestedOffset& s = suggestions[static_cast<std::size_t>(row)];
        setItem(row, Dx, numberItem(s.offset.dx_mm));
        setItem(row, DthetaZ, numberItem(s.offset.dtheta_z_deg));
        const QString why = coreMessageText(s.reason);
        auto* reason = new QTableWidgetItem(why);
        reason->setToolTip(why);
        setItem(row, Why, reason);
    }
    updateGeometry();
}

int SuggestedOffsetTable::heightForRows(int rows) const {
    const int row = fontMetrics().height() + 8;
    return horizontalHeader()->sizeHint().height() + rows * row + 2 * frameWidth();
}

// Room for a few reasons; the page's preview shares the rest of the column.
QSize SuggestedOffsetTable::sizeHint() const { return {QTableWidget::sizeHint().width(), heightForRows(5)}; }

QSize SuggestedOffsetTable::minimumSizeHint() const {
    return {QTableWidget::minimumSizeHint().width(), heightForRows(2)};
}

} // namespace snapid::studio
