// SPDX-License-Identifier: Apache-2.0
// RTDE (docs/protocols.md §1): a byte stream cut into packages by RtdeFrameReader (whole and in
// chunks: the same packages), each decoded as the client decodes what the robot sends and as the
// emulator's server decodes what a client sends. The first input byte picks the protocol version
// (bit 0) and the chunk size; refusals are RtdeProtocolError, anything else is a finding.
#include "FuzzSupport.h"

#include "protocol/ur/RtdeProtocol.h"

#include <cstdlib>
#include <optional>
#include <vector>

namespace {

using namespace snapid::protocol;

// A recipe with every type, as a setup reply would give it.
const RtdeRecipe& everyTypeRecipe() {
    static const RtdeRecipe recipe = [] {
        RtdeRecipe r;
        r.id = 1;
        for (int t = 0; t <= static_cast<int>(RtdeType::Vector6Uint32); ++t) {
            r.names.push_back("field_" + std::to_string(t));
            r.types.push_back(static_cast<RtdeType>(t));
        }
        return r;
    }();
    return recipe;
}

template <class F>
void refusedOrDecoded(F&& decode) {
    try {
        decode();
    } catch (const RtdeProtocolError&) {
    }
}

// What the client does with a package from the robot.
void asClient(const RtdePackage& p, std::uint16_t version) {
    refusedOrDecoded([&] { decodeAcceptedReply(p, p.type); });
    refusedOrDecoded([&] { decodeUrControlVersionReply(p); });
    refusedOrDecoded([&] { decodeTextMessage(p, version); });
    refusedOrDecoded([&] {
        const RtdeSetupReply reply = decodeSetupReply(p, p.type, version);
        const auto result = interpretSetupReply(p.type, everyTypeRecipe().names, reply);
        if (result.ok() && result.recipe->types.size() != everyTypeRecipe().names.size()) std::abort();
    });
    refusedOrDecoded([&] {
        const auto data = decodeDataPackage(p, version, RtdeDataDirection::RobotToClient, everyTypeRecipe());
        if (data.values.size() != everyTypeRecipe().types.size()) std::abort();
    });
}

// What the emulator's server does with a package from a client.
void asServer(const RtdePackage& p, std::uint16_t version) {
    refusedOrDecoded([&] { decodeRequestProtocolVersion(p); });
    refusedOrDecoded([&] { decodeSetupOutputsRequest(p, version); });
    refusedOrDecoded([&] { decodeSetupInputsRequest(p); });
    refusedOrDecoded([&] { rtdeDataPackageRecipeId(p); });
    refusedOrDecoded([&] {
        const auto data = decodeDataPackage(p, version, RtdeDataDirection::ClientToRobot, everyTypeRecipe());
        // What decoded encodes back to the same payload.
        if (encodeDataPackage(version, RtdeDataDirection::ClientToRobot, everyTypeRecipe(), data.values) !=
            encodeRtdePackage(p))
            std::abort();
    });
}

std::vector<RtdePackage> packagesOf(std::span<const std::uint8_t> stream, std::size_t chunk) {
    RtdeFrameReader reader;
    std::vector<RtdePackage> out;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
        reader.feed(stream.subspan(at, std::min(chunk, stream.size() - at)));
        try {
            while (auto p = reader.next()) out.push_back(std::move(*p));
        } catch (const RtdeProtocolError&) {
            if (!reader.failed()) std::abort();
            return out;
        }
    }
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::uint16_t version = (data[0] & 1) ? 2 : 1;
    const std::size_t chunk = 1 + (data[0] >> 1) % 17;
    const auto stream = snapid::fuzz::bytes(data + 1, size - 1);
    const std::vector<RtdePackage> whole = packagesOf(stream, stream.size() + 1);
    if (packagesOf(stream, chunk) != whole) std::abort();
    for (const RtdePackage& p : whole) {
        asClient(p, version);
        asServer(p, version);
    }
    return 0;
}
