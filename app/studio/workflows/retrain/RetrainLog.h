// SPDX-License-Identifier: Apache-2.0
// The retrain workflow's logging category ("snapid.studio.retrain"), shared by its files.
#pragma once

#include <QLoggingCategory>

Q_DECLARE_LOGGING_CATEGORY(lcRetrain)
