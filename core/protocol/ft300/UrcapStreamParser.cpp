// SPDX-License-Identifier: Apache-2.0
// URCap text stream decoding (docs/protocols.md §6.9). The server printf's each value with "%f" and
// writes tuples back to back with no newline, so framing is by '(' ... ')' only. A '(' inside an
// open tuple means the previous one was cut (a dropped chunk or a reconnect mid-tuple): it is
// counted malformed and the new '(' starts over, so one bad span costs at most one sample.
#include "protocol/ft300/UrcapStreamParser.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace snapid::protocol {

namespace {
std::string_view trimmed(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
        text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.remove_suffix(1);
    return text;
}
} // namespace

std::optional<std::array<double, 6>> UrcapStreamParser::parseTupleBody(std::string_view body,
                                                                       std::string* why) {
    std::array<double, 6> values{};
    std::size_t field = 0;
    for (;;) {
        const std::size_t comma = body.find(',');
        std::string_view text = trimmed(body.substr(0, comma));
        if (field >= values.size()) {
            if (why)
                *why = "more than 6 fields";
            return std::nullopt;
        }
        if (!text.empty() && text.front() == '+')
            text.remove_prefix(1);
        const char* end = text.data() + text.size();
        const auto [stop, error] =
            std::from_chars(text.data(), end, values[field], std::chars_format::fixed);
        if (text.empty() || error != std::errc() || stop != end || !std::isfinite(values[field])) {
            if (why)
                *why = "field " + std::to_string(field + 1) + " '" + std::string(text) +
                       "' is not a number";
            return std::nullopt;
        }
        ++field;
        if (comma == std::string_view::npos)
            break;
        body.remove_prefix(comma + 1);
    }
    if (field != values.size()) {
        if (why)
            *why = std::to_string(field) + " fields, expected 6";
        return std::nullopt;
    }
    return values;
}

void UrcapStreamParser::malformed(std::string_view span, const std::string& why) {
    ++_counters.malformed;
    _lastError = "URCap stream tuple '(" + std::string(span.substr(0, 80)) + "': " + why;
}

std::vector<SensorSample> UrcapStreamParser::feed(std::string_view chunk, double decodeTime_s) {
    std::vector<SensorSample> samples;
    for (const char c : chunk) {
        if (!_inTuple) {
            if (c == '(') {
                _inTuple = true;
                _tuple.clear();
            } else if (!std::isspace(static_cast<unsigned char>(c))) {
                ++_counters.garbageBytes;
            }
            continue;
        }
        if (c == '(') {
            malformed(_tuple, "not closed before the next '('");
            _tuple.clear();
            continue;
        }
        if (c != ')') {
            _tuple += c;
            if (_tuple.size() > kMaxTupleLength_chars) {
                malformed(_tuple,
                          "no ')' within " + std::to_string(kMaxTupleLength_chars) + " characters");
                _inTuple = false;
                _tuple.clear();
            }
            continue;
        }
        _inTuple = false;
        std::string why;
        if (const auto wrench = parseTupleBody(_tuple, &why)) {
            SensorSample sample;
            sample.t_s = decodeTime_s;
            sample.wrench = *wrench;
            sample.saturated = _range.saturates(sample.wrench);
            samples.push_back(sample);
            ++_counters.tuples;
        } else {
            malformed(_tuple + ")", why);
        }
        _tuple.clear();
    }
    return samples;
}

void UrcapStreamParser::reset() {
    _tuple.clear();
    _inTuple = false;
    _counters = {};
    _lastError.clear();
}

} // namespace snapid::protocol
