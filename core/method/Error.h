// SPDX-License-Identifier: Apache-2.0
// Error types of the identification core: bad data and cancelled work.
#pragma once

#include <stdexcept>
#include <string>

namespace snapid {

/// Input that does not follow a SnapID format. The message names the file, line or field.
class DataError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Long work stopped because the caller asked for it.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace snapid
