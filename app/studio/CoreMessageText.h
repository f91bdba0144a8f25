// SPDX-License-Identifier: Apache-2.0
// The core's messages in the Studio's language: the one place where a text the core wrote in
// English (an exception, a training warning, a safety refusal, a run step) is shown. It finds the
// text's id and arguments in the core's catalogue (method/MessageCatalogue) and fills the tr()
// text of that id; any other text is returned as it is (English).
#pragma once

#include "cell/RecoveryStep.h"

#include <QString>
#include <QStringList>

#include <exception>
#include <string_view>

namespace snapid::studio {

/// The translated text of a core message; `english` itself for a text not in the catalogue, and
/// for every text while no translation is installed (English: the line the logs and the CLI show).
QString coreMessageText(std::string_view english);
/// The same for an exception's what(); a std::filesystem error as its path(s) and the system's text of its
/// code (filesystemErrorText), not the library's English.
QString coreMessageText(const std::exception& error);
/// A run step as the Run dock lists it: a motion worded from its numbers, the others translated.
QString recoveryStepText(const cell::RecoveryStep& step);

/// What is wrong between the core's catalogue and the Studio's map (empty when every id has its
/// entry with the core's English and one argument kind per argument): for the tests.
QStringList coreMessageMapProblems();

} // namespace snapid::studio
