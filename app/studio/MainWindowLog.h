// SPDX-License-Identifier: Apache-2.0
// The window's logging category ("snapid.studio"), shared by the files that implement MainWindow.
#pragma once

#include <QLoggingCategory>

namespace snapid::studio {
Q_DECLARE_LOGGING_CATEGORY(lcWindow)
} // namespace snapid::studio
