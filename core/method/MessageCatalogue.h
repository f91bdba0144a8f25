// SPDX-License-Identifier: Apache-2.0
// The user-facing messages of the core, each with a stable id and its English format: what the CLI
// prints and the logs keep, and what the Studio maps to its translations (app/studio
// CoreMessageText). A message stays a plain English string on its way (exceptions, warnings in
// the model file, run steps in run logs); parseMessage() recovers its id and arguments from it.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace snapid {

/// One message: `english` with {1}..{9} where its arguments go (each at most once, in any order);
/// [1]..[9] instead mark an argument that holds no space (a number, a key, a unit), which tells
/// the parser where a nested text's arguments end.
struct MessageFormat {
    std::string_view id;
    std::string_view english;
};

/// Every message, ids unique.
std::span<const MessageFormat> messageCatalogue();

/// The English text of message `id` with `args`. Throws std::logic_error for an unknown id or a
/// wrong number of arguments (a programming error, not input).
std::string formatMessage(std::string_view id, const std::vector<std::string>& args = {});

/// How many arguments a format takes (the highest {n} or [n]).
int messageArgumentCount(std::string_view english);

struct Message {
    std::string_view id;
    std::vector<std::string> args; ///< in placeholder order {1}, {2}, ...
};

/// The message `text` was formatted from: of the formats that match the whole text (each
/// argument non-empty), the one with the most text before its first and after its last argument,
/// then the most literal text (so a nested text yields its outermost format; its arguments parse
/// in turn). nullopt for any other text.
std::optional<Message> parseMessage(std::string_view text);

/// The system's text for the errno value `error`: the catalogue's message "errno.NAME" for the
/// errors users meet (missing files, permissions, a full disk: the same English as the C
/// library's, so the CLI prints what it always did; the Studio translates them), the C library's
/// own text for any other.
std::string systemErrorText(int error);
/// The same for an error code of the system (std::filesystem's, <system_error>'s); another
/// category's own message.
std::string systemErrorText(const std::error_code& error);
/// A std::filesystem error as a catalogue message: its path(s) and systemErrorText() of its code
/// (what() is the library's English, "filesystem error: cannot ...: Permission denied [PATH]").
std::string filesystemErrorText(const std::filesystem::filesystem_error& error);

} // namespace snapid
