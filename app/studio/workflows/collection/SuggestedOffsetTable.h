// SPDX-License-Identifier: Apache-2.0
// The Plan page's list of what "Suggest more" proposes, best first: each offset with why it is
// worth collecting (the core's reason, e.g. "unsure near t0041 (margin 0.12, wrong)", in the
// Studio's language through coreMessageText: the words `snapid suggest` prints in English).
// The reasons wrap in their column, so none is cut, and each is the cell's tooltip too.
#pragma once

#include "method/OffsetSuggestion.h"

#include <QTableWidget>

#include <vector>

namespace snapid::studio {

class SuggestedOffsetTable : public QTableWidget {
    Q_OBJECT
public:
    enum Column { Dx, DthetaZ, Why, ColumnCount };

    explicit SuggestedOffsetTable(QWidget* parent = nullptr);

    /// One row per suggestion, in the given (ranked) order; an empty list clears the table.
    void setSuggestions(const std::vector<snapid::SuggestedOffset>& suggestions);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

private:
    /// The height of the header and `rows` rows of one line, with the frame.
    int heightForRows(int rows) const;
};

} // namespace snapid::studio
