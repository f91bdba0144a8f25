// SPDX-License-Identifier: Apache-2.0
// --screenshot: the window, or one of its docks, rendered to a PNG with QWidget::grab().
#pragma once

#include <QString>

namespace snapid::studio {

class MainWindow;

/// Renders `window` (an empty `viewName`) or its dock with that objectName to `file`.
/// Returns an empty string on success, else what went wrong (naming the view or the file).
QString writeScreenshot(MainWindow& window, const QString& viewName, const QString& file);

} // namespace snapid::studio
