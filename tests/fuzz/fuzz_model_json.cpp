// SPDX-License-Identifier: Apache-2.0
// Model JSON (formats.md "Model file"): modelFromJson on the input, and every model that loads
// identifies a trial (all its phases), so a validation hole shows as an out-of-bounds read or a
// sanitizer report in the identifier rather than only in the reader. Structure-aware: the custom
// mutator parses a valid model and changes one number or one array's length, so the fuzzer walks
// the space of nearly valid models instead of syntax errors.
#include "FuzzSupport.h"

#include "method/Error.h"
#include "method/Identifier.h"
#include "method/JsonField.h"
#include "method/ModelFormat.h"

#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace {

using nlohmann::json;

// A trial of 3 s at 100 Hz per phase: smooth, different per channel, the same every run.
const std::map<snapid::Phase, snapid::Profile>& trialPhases() {
    static const std::map<snapid::Phase, snapid::Profile> phases = [] {
        std::map<snapid::Phase, snapid::Profile> out;
        for (const snapid::Phase phase : snapid::kAllPhases) {
            snapid::Profile p;
            for (int i = 0; i <= 300; ++i) {
                const double t = i / 100.0;
                p.append(t, {std::sin(t), std::cos(2 * t), -5 * t, 0.1 * std::sin(3 * t), 0.02 * t, -0.01});
            }
            out[phase] = p;
        }
        return out;
    }();
    return phases;
}

// Every number and array of a document, as JSON pointers.
void collect(const json& value, const json::json_pointer& at, std::vector<json::json_pointer>& numbers,
             std::vector<json::json_pointer>& arrays) {
    if (value.is_number()) numbers.push_back(at);
    if (value.is_array()) {
        arrays.push_back(at);
        for (std::size_t i = 0; i < value.size(); ++i) collect(value[i], at / i, numbers, arrays);
    } else if (value.is_object()) {
        for (auto it = value.begin(); it != value.end(); ++it) collect(it.value(), at / it.key(), numbers, arrays);
    }
}

json mutatedNumber(const json& number, std::mt19937& random) {
    const double v = number.get<double>();
    switch (random() % 8) {
    case 0: return 0;
    case 1: return -v;
    case 2: return v * 2;
    case 3: return v + 1;
    case 4: return v - 1;
    case 5: return 1e300;
    case 6: return static_cast<std::int64_t>(random() % 4096) - 16;
    default: return v * 0.5;
    }
}

void mutateArray(json& array, std::mt19937& random) {
    if (array.empty() || random() % 3 == 0) {
        array.push_back(array.empty() ? json(1.0) : array[random() % array.size()]);
    } else if (random() % 2 == 0) {
        array.erase(array.begin() + static_cast<std::ptrdiff_t>(random() % array.size()));
    } else {
        array = json::array(); // the length checks' edge
    }
}

} // namespace

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed) {
    std::mt19937 random(seed);
    json document;
    try {
        document = json::parse(snapid::fuzz::text(data, size));
    } catch (const json::exception&) {
        return LLVMFuzzerMutate(data, size, maxSize);
    }
    if (random() % 8 == 0) return LLVMFuzzerMutate(data, size, maxSize); // some byte-level mutation too
    std::vector<json::json_pointer> numbers, arrays;
    collect(document, json::json_pointer(), numbers, arrays);
    if (numbers.empty() && arrays.empty()) return LLVMFuzzerMutate(data, size, maxSize);
    const int changes = 1 + static_cast<int>(random() % 3);
    for (int k = 0; k < changes; ++k) {
        if (!numbers.empty() && (arrays.empty() || random() % 4 != 0)) {
            const auto& at = numbers[random() % numbers.size()];
            if (document.contains(at) && document[at].is_number()) document[at] = mutatedNumber(document[at], random);
        } else {
            const auto& at = arrays[random() % arrays.size()];
            if (document.contains(at) && document[at].is_array()) mutateArray(document[at], random);
        }
    }
    const std::string out = document.dump();
    if (out.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
    std::copy(out.begin(), out.end(), data);
    return out.size();
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    Model model;
    try {
        model = modelFromJson(parseJsonText(std::string(fuzz::text(data, size)), "model.json"), "model.json");
    } catch (const DataError&) {
        return 0;
    }
    // A model that loads must identify: an exception here is a hole in the validation.
    const Decision decision = identifyTrial(model, trialPhases(), IdentifySettings{}, "t1");
    (void)decision;
    // And it writes what it read.
    if (modelToJson(modelFromJson(modelToJson(model), "again")) != modelToJson(model)) std::abort();
    return 0;
}
