// SPDX-License-Identifier: Apache-2.0
// UR RTDE wire protocol. Layouts follow docs/protocols.md §1.1-1.4: every package is a big-endian
// uint16 size (counting the 3 header bytes), a type letter and a payload; values are packed back
// to back without padding.
#include "protocol/ur/RtdeProtocol.h"

#include <bit>

namespace snapid::protocol {
namespace {

constexpr std::size_t kMaxNameListBytes = 2048;  // docs/protocols.md §1.1

void appendU16(RtdeBytes& out, std::uint16_t v) {
    out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v));
}
void appendU32(RtdeBytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}
void appendU64(RtdeBytes& out, std::uint64_t v) {
    for (int shift = 56; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}
void appendDouble(RtdeBytes& out, double v) { appendU64(out, std::bit_cast<std::uint64_t>(v)); }

std::uint64_t readUnsigned(std::span<const std::uint8_t> bytes, std::size_t& offset, std::size_t n) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | bytes[offset + i];
    offset += n;
    return v;
}

std::string packageName(RtdePackageType type) {
    return rtdePackageTypeDescription(static_cast<std::uint8_t>(type));
}

void requireType(const RtdePackage& package, RtdePackageType expected) {
    if (package.type != expected)
        throw RtdeProtocolError("RTDE: expected a " + packageName(expected) + " package, got " +
                                packageName(package.type));
}

void requireLength(const RtdePackage& package, std::size_t expected) {
    if (package.payload.size() != expected)
        throw RtdeProtocolError("RTDE " + packageName(package.type) + ": payload of " +
                                std::to_string(package.payload.size()) + " bytes, expected " +
                                std::to_string(expected));
}

void requireProtocolVersion(std::uint16_t version) {
    if (version != 1 && version != 2)
        throw RtdeProtocolError("RTDE: unsupported protocol version " + std::to_string(version));
}

std::string joinNames(const std::vector<std::string>& names, std::string_view what) {
    if (names.empty()) throw RtdeProtocolError("RTDE " + std::string(what) + ": no variable names");
    std::string joined;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i].empty() || names[i].find(',') != std::string::npos)
            throw RtdeProtocolError("RTDE " + std::string(what) + ": invalid variable name '" +
                                    names[i] + "'");
        if (i) joined += ',';
        joined += names[i];
    }
    if (joined.size() > kMaxNameListBytes)
        throw RtdeProtocolError("RTDE " + std::string(what) + ": name list of " +
                                std::to_string(joined.size()) + " bytes exceeds 2048");
    return joined;
}

std::vector<std::string> splitNames(std::span<const std::uint8_t> bytes) {
    std::vector<std::string> names;
    std::string current;
    for (std::uint8_t b : bytes) {
        if (b == ',') {
            names.push_back(std::move(current));
            current.clear();
        } else {
            current.push_back(static_cast<char>(b));
        }
    }
    if (!bytes.empty()) names.push_back(std::move(current));
    return names;
}

void appendText(RtdeBytes& out, std::string_view text) { out.insert(out.end(), text.begin(), text.end()); }

} // namespace

bool isKnownRtdePackageType(std::uint8_t typeByte) {
    switch (typeByte) {
    case 'V': case 'v': case 'M': case 'U': case 'O': case 'I': case 'S': case 'P': return true;
    default: return false;
    }
}

std::string rtdePackageTypeDescription(std::uint8_t typeByte) {
    std::string name;
    switch (typeByte) {
    case 'V': name = "RTDE_REQUEST_PROTOCOL_VERSION"; break;
    case 'v': name = "RTDE_GET_URCONTROL_VERSION"; break;
    case 'M': name = "RTDE_TEXT_MESSAGE"; break;
    case 'U': name = "RTDE_DATA_PACKAGE"; break;
    case 'O': name = "RTDE_CONTROL_PACKAGE_SETUP_OUTPUTS"; break;
    case 'I': name = "RTDE_CONTROL_PACKAGE_SETUP_INPUTS"; break;
    case 'S': name = "RTDE_CONTROL_PACKAGE_START"; break;
    case 'P': name = "RTDE_CONTROL_PACKAGE_PAUSE"; break;
    default: {
        static constexpr char hex[] = "0123456789abcdef";
        return std::string("unknown type 0x") + hex[typeByte >> 4] + hex[typeByte & 15];
    }
    }
    return name + " ('" + static_cast<char>(typeByte) + "')";
}

RtdeBytes encodeRtdePackage(RtdePackageType type, std::span<const std::uint8_t> payload) {
    const std::size_t size = kRtdeHeaderSize + payload.size();
    if (size > kRtdeMaxPackageSize)
        throw RtdeProtocolError("RTDE " + packageName(type) + ": package of " + std::to_string(size) +
                                " bytes exceeds the 65535-byte limit of the size field");
    RtdeBytes out;
    out.reserve(size);
    appendU16(out, static_cast<std::uint16_t>(size));
    out.push_back(static_cast<std::uint8_t>(type));
    out.insert(out.end(), payload.begin(), payload.end());
    return out;
}

RtdeBytes encodeRtdePackage(const RtdePackage& package) {
    return encodeRtdePackage(package.type, package.payload);
}

RtdePackage decodeRtdePackage(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < kRtdeHeaderSize)
        throw RtdeProtocolError("RTDE: " + std::to_string(bytes.size()) +
                                " bytes are shorter than the 3-byte header");
    const std::size_t size = (std::size_t{bytes[0]} << 8) | bytes[1];
    if (size != bytes.size())
        throw RtdeProtocolError("RTDE " + rtdePackageTypeDescription(bytes[2]) + ": size field says " +
                                std::to_string(size) + " bytes, got " + std::to_string(bytes.size()));
    return {static_cast<RtdePackageType>(bytes[2]), RtdeBytes(bytes.begin() + 3, bytes.end())};
}

// ---- typed values -----------------------------------------------------------------------------

namespace {
constexpr std::array<std::string_view, 10> kTypeNames{
    "BOOL", "UINT8", "UINT32", "UINT64", "INT32", "DOUBLE",
    "VECTOR3D", "VECTOR6D", "VECTOR6INT32", "VECTOR6UINT32"};
constexpr std::array<std::size_t, 10> kWireSizes{1, 1, 4, 8, 4, 8, 24, 48, 24, 24};
} // namespace

std::string_view rtdeTypeName(RtdeType type) { return kTypeNames.at(static_cast<std::size_t>(type)); }

std::optional<RtdeType> rtdeTypeFromName(std::string_view name) {
    for (std::size_t i = 0; i < kTypeNames.size(); ++i)
        if (kTypeNames[i] == name) return static_cast<RtdeType>(i);
    return std::nullopt;
}

std::size_t rtdeWireSize(RtdeType type) { return kWireSizes.at(static_cast<std::size_t>(type)); }

RtdeType rtdeTypeOf(const RtdeValue& value) { return static_cast<RtdeType>(value.index()); }

RtdeValue rtdeZeroValue(RtdeType type) {
    switch (type) {
    case RtdeType::Bool: return false;
    case RtdeType::Uint8: return std::uint8_t{0};
    case RtdeType::Uint32: return std::uint32_t{0};
    case RtdeType::Uint64: return std::uint64_t{0};
    case RtdeType::Int32: return std::int32_t{0};
    case RtdeType::Double: return 0.0;
    case RtdeType::Vector3d: return std::array<double, 3>{};
    case RtdeType::Vector6d: return std::array<double, 6>{};
    case RtdeType::Vector6Int32: return std::array<std::int32_t, 6>{};
    case RtdeType::Vector6Uint32: return std::array<std::uint32_t, 6>{};
    }
    throw RtdeProtocolError("RTDE: invalid type");
}

void appendRtdeValue(RtdeBytes& out, const RtdeValue& value) {
    std::visit(
        [&out](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool>) out.push_back(v ? 1 : 0);
            else if constexpr (std::is_same_v<T, std::uint8_t>) out.push_back(v);
            else if constexpr (std::is_same_v<T, std::uint32_t>) appendU32(out, v);
            else if constexpr (std::is_same_v<T, std::uint64_t>) appendU64(out, v);
            else if constexpr (std::is_same_v<T, std::int32_t>) appendU32(out, static_cast<std::uint32_t>(v));
            else if constexpr (std::is_same_v<T, double>) appendDouble(out, v);
            else if constexpr (std::is_same_v<typename T::value_type, double>)
                for (double d : v) appendDouble(out, d);
            else if constexpr (std::is_same_v<typename T::value_type, std::int32_t>)
                for (std::int32_t i : v) appendU32(out, static_cast<std::uint32_t>(i));
            else
                for (std::uint32_t u : v) appendU32(out, u);
        },
        value);
}

RtdeValue readRtdeValue(std::span<const std::uint8_t> bytes, std::size_t& offset, RtdeType type) {
    if (offset + rtdeWireSize(type) > bytes.size())
        throw RtdeProtocolError("RTDE: " + std::string(rtdeTypeName(type)) + " at byte " +
                                std::to_string(offset) + " runs past the end of " +
                                std::to_string(bytes.size()) + " bytes");
    auto u32 = [&] { return static_cast<std::uint32_t>(readUnsigned(bytes, offset, 4)); };
    auto f64 = [&] { return std::bit_cast<double>(readUnsigned(bytes, offset, 8)); };
    switch (type) {
    case RtdeType::Bool: {
        const std::uint8_t b = bytes[offset++];
        if (b > 1)
            throw RtdeProtocolError("RTDE: BOOL at byte " + std::to_string(offset - 1) +
                                    " has value " + std::to_string(b) + ", expected 0 or 1");
        return b == 1;
    }
    case RtdeType::Uint8: return bytes[offset++];
    case RtdeType::Uint32: return u32();
    case RtdeType::Uint64: return readUnsigned(bytes, offset, 8);
    case RtdeType::Int32: return static_cast<std::int32_t>(u32());
    case RtdeType::Double: return f64();
    case RtdeType::Vector3d: {
        std::array<double, 3> v{};
        for (double& d : v) d = f64();
        return v;
    }
    case RtdeType::Vector6d: {
        std::array<double, 6> v{};
        for (double& d : v) d = f64();
        return v;
    }
    case RtdeType::Vector6Int32: {
        std::array<std::int32_t, 6> v{};
        for (std::int32_t& i : v) i = static_cast<std::int32_t>(u32());
        return v;
    }
    case RtdeType::Vector6Uint32: {
        std::array<std::uint32_t, 6> v{};
        for (std::uint32_t& u : v) u = u32();
        return v;
    }
    }
    throw RtdeProtocolError("RTDE: invalid type");
}

// ---- protocol version, start, pause -----------------------------------------------------------

RtdeBytes encodeRequestProtocolVersion(std::uint16_t protocolVersion) {
    RtdeBytes payload;
    appendU16(payload, protocolVersion);
    return encodeRtdePackage(RtdePackageType::RequestProtocolVersion, payload);
}

std::uint16_t decodeRequestProtocolVersion(const RtdePackage& package) {
    requireType(package, RtdePackageType::RequestProtocolVersion);
    requireLength(package, 2);
    std::size_t offset = 0;
    return static_cast<std::uint16_t>(readUnsigned(package.payload, offset, 2));
}

std::optional<std::uint16_t> rtdeFallbackProtocolVersion(std::uint16_t rejectedVersion) {
    if (rejectedVersion <= 1) return std::nullopt;
    return static_cast<std::uint16_t>(rejectedVersion - 1);
}

RtdeBytes encodeStartRequest() { return encodeRtdePackage(RtdePackageType::Start, {}); }
RtdeBytes encodePauseRequest() { return encodeRtdePackage(RtdePackageType::Pause, {}); }

RtdeBytes encodeAcceptedReply(RtdePackageType type, bool accepted) {
    const std::uint8_t byte = accepted ? 1 : 0;
    return encodeRtdePackage(type, std::span(&byte, 1));
}

bool decodeAcceptedReply(const RtdePackage& package, RtdePackageType expectedType) {
    requireType(package, expectedType);
    requireLength(package, 1);
    return package.payload[0] != 0;
}

// ---- controller version -----------------------------------------------------------------------

std::string UrControlVersion::text() const {
    return std::to_string(major) + '.' + std::to_string(minor) + '.' + std::to_string(bugfix) + '.' +
           std::to_string(build);
}

double UrControlVersion::maxOutputFrequency_Hz() const {
    return major < 5 ? kRtdeCb3MaxFrequency_Hz : kRtdeESeriesMaxFrequency_Hz;
}

RtdeBytes encodeGetUrControlVersionRequest() {
    return encodeRtdePackage(RtdePackageType::GetUrControlVersion, {});
}

RtdeBytes encodeUrControlVersionReply(const UrControlVersion& version) {
    RtdeBytes payload;
    for (std::uint32_t part : {version.major, version.minor, version.bugfix, version.build})
        appendU32(payload, part);
    return encodeRtdePackage(RtdePackageType::GetUrControlVersion, payload);
}

UrControlVersion decodeUrControlVersionReply(const RtdePackage& package) {
    requireType(package, RtdePackageType::GetUrControlVersion);
    requireLength(package, 16);
    std::size_t offset = 0;
    UrControlVersion v;
    for (std::uint32_t* part : {&v.major, &v.minor, &v.bugfix, &v.build})
        *part = static_cast<std::uint32_t>(readUnsigned(package.payload, offset, 4));
    return v;
}

// ---- recipes ----------------------------------------------------------------------------------

std::optional<std::size_t> RtdeRecipe::indexOf(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return i;
    return std::nullopt;
}

std::size_t RtdeRecipe::valueBytes() const {
    std::size_t n = 0;
    for (RtdeType t : types) n += rtdeWireSize(t);
    return n;
}

RtdeBytes encodeSetupOutputsRequest(std::uint16_t protocolVersion, double frequency_Hz,
                                    const std::vector<std::string>& names) {
    requireProtocolVersion(protocolVersion);
    const std::string joined = joinNames(names, "output setup");
    RtdeBytes payload;
    if (protocolVersion >= 2) {
        if (!(frequency_Hz > 0.0))
            throw RtdeProtocolError("RTDE output setup: frequency " + std::to_string(frequency_Hz) +
                                    " Hz must be positive");
        appendDouble(payload, frequency_Hz);
    }
    appendText(payload, joined);
    return encodeRtdePackage(RtdePackageType::SetupOutputs, payload);
}

RtdeOutputSetupRequest decodeSetupOutputsRequest(const RtdePackage& package,
                                                 std::uint16_t protocolVersion) {
    requireType(package, RtdePackageType::SetupOutputs);
    requireProtocolVersion(protocolVersion);
    RtdeOutputSetupRequest request;
    std::size_t offset = 0;
    if (protocolVersion >= 2) {
        if (package.payload.size() < 8)
            throw RtdeProtocolError("RTDE output setup request: " +
                                    std::to_string(package.payload.size()) +
                                    " bytes, too short for the frequency");
        request.frequency_Hz = std::bit_cast<double>(readUnsigned(package.payload, offset, 8));
    }
    request.names = splitNames(std::span(package.payload).subspan(offset));
    return request;
}

RtdeBytes encodeSetupInputsRequest(const std::vector<std::string>& names) {
    const std::string joined = joinNames(names, "input setup");
    RtdeBytes payload;
    appendText(payload, joined);
    return encodeRtdePackage(RtdePackageType::SetupInputs, payload);
}

std::vector<std::string> decodeSetupInputsRequest(const RtdePackage& package) {
    requireType(package, RtdePackageType::SetupInputs);
    return splitNames(package.payload);
}

namespace {
bool replyHasRecipeId(RtdePackageType type, std::uint16_t protocolVersion) {
    return !(type == RtdePackageType::SetupOutputs && protocolVersion < 2);
}
void requireSetupType(RtdePackageType type) {
    if (type != RtdePackageType::SetupOutputs && type != RtdePackageType::SetupInputs)
        throw RtdeProtocolError("RTDE: " + packageName(type) + " is not a recipe setup package");
}
} // namespace

RtdeBytes encodeSetupReply(RtdePackageType type, std::uint16_t protocolVersion,
                           const RtdeSetupReply& reply) {
    requireSetupType(type);
    requireProtocolVersion(protocolVersion);
    RtdeBytes payload;
    if (replyHasRecipeId(type, protocolVersion)) payload.push_back(reply.recipeId);
    for (std::size_t i = 0; i < reply.typeNames.size(); ++i) {
        if (i) payload.push_back(',');
        appendText(payload, reply.typeNames[i]);
    }
    return encodeRtdePackage(type, payload);
}

RtdeSetupReply decodeSetupReply(const RtdePackage& package, RtdePackageType expectedType,
                                std::uint16_t protocolVersion) {
    requireSetupType(expectedType);
    requireType(package, expectedType);
    requireProtocolVersion(protocolVersion);
    RtdeSetupReply reply;
    std::span<const std::uint8_t> rest(package.payload);
    if (replyHasRecipeId(expectedType, protocolVersion)) {
        if (rest.empty())
            throw RtdeProtocolError("RTDE " + packageName(expectedType) +
                                    " reply: empty, expected a recipe id");
        reply.recipeId = rest[0];
        rest = rest.subspan(1);
    }
    reply.typeNames = splitNames(rest);
    return reply;
}

RtdeRecipeSetupResult interpretSetupReply(RtdePackageType type,
                                          const std::vector<std::string>& requestedNames,
                                          const RtdeSetupReply& reply) {
    requireSetupType(type);
    const std::string what = packageName(type) + " reply";
    if (reply.typeNames.size() != requestedNames.size())
        throw RtdeProtocolError("RTDE " + what + ": " + std::to_string(reply.typeNames.size()) +
                                " types for " + std::to_string(requestedNames.size()) + " names");
    RtdeRecipeSetupResult result;
    RtdeRecipe recipe;
    recipe.id = reply.recipeId;
    recipe.names = requestedNames;
    for (std::size_t i = 0; i < requestedNames.size(); ++i) {
        const std::string& typeName = reply.typeNames[i];
        if (typeName == "NOT_FOUND") {
            result.notFound.push_back(requestedNames[i]);
        } else if (typeName == "IN_USE") {
            result.inUse.push_back(requestedNames[i]);
        } else if (const auto t = rtdeTypeFromName(typeName)) {
            recipe.types.push_back(*t);
        } else {
            throw RtdeProtocolError("RTDE " + what + ": unknown type '" + typeName + "' for '" +
                                    requestedNames[i] + "'");
        }
    }
    if (result.notFound.empty() && result.inUse.empty()) result.recipe = std::move(recipe);
    return result;
}

std::string RtdeRecipeSetupResult::errorText() const {
    if (ok()) return {};
    auto list = [](const std::vector<std::string>& names) {
        std::string s;
        for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
        return s;
    };
    std::string text = "RTDE recipe setup refused:";
    if (!notFound.empty())
        text += " unknown to this controller: " + list(notFound) + (inUse.empty() ? "" : ";");
    if (!inUse.empty()) text += " in use by another client or fieldbus: " + list(inUse);
    return text;
}

// ---- text message -----------------------------------------------------------------------------

RtdeBytes encodeTextMessage(std::uint16_t protocolVersion, const RtdeTextMessage& message) {
    requireProtocolVersion(protocolVersion);
    RtdeBytes payload;
    if (protocolVersion >= 2) {
        if (message.message.size() > 255 || message.source.size() > 255)
            throw RtdeProtocolError("RTDE text message: message or source longer than 255 bytes");
        payload.push_back(static_cast<std::uint8_t>(message.message.size()));
        appendText(payload, message.message);
        payload.push_back(static_cast<std::uint8_t>(message.source.size()));
        appendText(payload, message.source);
        payload.push_back(static_cast<std::uint8_t>(message.level));
    } else {
        payload.push_back(static_cast<std::uint8_t>(message.level));
        appendText(payload, message.message);
    }
    return encodeRtdePackage(RtdePackageType::TextMessage, payload);
}

RtdeTextMessage decodeTextMessage(const RtdePackage& package, std::uint16_t protocolVersion) {
    requireType(package, RtdePackageType::TextMessage);
    requireProtocolVersion(protocolVersion);
    const RtdeBytes& p = package.payload;
    auto levelFrom = [](std::uint8_t b) {
        if (b > 3) throw RtdeProtocolError("RTDE text message: level " + std::to_string(b) +
                                           " is not 0..3");
        return static_cast<RtdeMessageLevel>(b);
    };
    RtdeTextMessage m;
    if (protocolVersion >= 2) {
        const auto shortMessage = [&] {
            return RtdeProtocolError("RTDE text message: " + std::to_string(p.size()) +
                                     " bytes do not hold the declared lengths");
        };
        std::size_t offset = 0;
        if (p.empty()) throw shortMessage();
        const std::size_t messageLength = p[offset++];
        if (offset + messageLength + 1 > p.size()) throw shortMessage();
        m.message.assign(p.begin() + offset, p.begin() + offset + messageLength);
        offset += messageLength;
        const std::size_t sourceLength = p[offset++];
        if (offset + sourceLength + 1 != p.size()) throw shortMessage();
        m.source.assign(p.begin() + offset, p.begin() + offset + sourceLength);
        offset += sourceLength;
        m.level = levelFrom(p[offset]);
    } else {
        if (p.empty()) throw RtdeProtocolError("RTDE text message (v1): empty, expected a level");
        m.level = levelFrom(p[0]);
        m.message.assign(p.begin() + 1, p.end());
    }
    return m;
}

// ---- data package -----------------------------------------------------------------------------

namespace {
bool dataHasRecipeId(std::uint16_t protocolVersion, RtdeDataDirection direction) {
    return protocolVersion >= 2 || direction == RtdeDataDirection::ClientToRobot;
}
} // namespace

RtdeBytes encodeDataPackage(std::uint16_t protocolVersion, RtdeDataDirection direction,
                            const RtdeRecipe& recipe, const std::vector<RtdeValue>& values) {
    requireProtocolVersion(protocolVersion);
    if (values.size() != recipe.types.size())
        throw RtdeProtocolError("RTDE data package for recipe " + std::to_string(recipe.id) + ": " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(recipe.types.size()) + " fields");
    RtdeBytes payload;
    payload.reserve(1 + recipe.valueBytes());
    if (dataHasRecipeId(protocolVersion, direction)) payload.push_back(recipe.id);
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (rtdeTypeOf(values[i]) != recipe.types[i]) {
            const std::string name = i < recipe.names.size() ? recipe.names[i] : std::to_string(i);
            throw RtdeProtocolError("RTDE data package for recipe " + std::to_string(recipe.id) +
                                    ": field '" + name + "' is " +
                                    std::string(rtdeTypeName(recipe.types[i])) + ", value is " +
                                    std::string(rtdeTypeName(rtdeTypeOf(values[i]))));
        }
        appendRtdeValue(payload, values[i]);
    }
    return encodeRtdePackage(RtdePackageType::DataPackage, payload);
}

RtdeDataPackage decodeDataPackage(const RtdePackage& package, std::uint16_t protocolVersion,
                                  RtdeDataDirection direction, const RtdeRecipe& recipe) {
    requireType(package, RtdePackageType::DataPackage);
    requireProtocolVersion(protocolVersion);
    const bool hasId = dataHasRecipeId(protocolVersion, direction);
    requireLength(package, (hasId ? 1 : 0) + recipe.valueBytes());
    RtdeDataPackage data;
    std::size_t offset = 0;
    if (hasId) {
        data.recipeId = package.payload[offset++];
        if (data.recipeId != recipe.id)
            throw RtdeProtocolError("RTDE data package: recipe id " + std::to_string(data.recipeId) +
                                    ", expected " + std::to_string(recipe.id));
    } else {
        data.recipeId = recipe.id;
    }
    data.values.reserve(recipe.types.size());
    for (RtdeType t : recipe.types) data.values.push_back(readRtdeValue(package.payload, offset, t));
    return data;
}

std::uint8_t rtdeDataPackageRecipeId(const RtdePackage& package) {
    requireType(package, RtdePackageType::DataPackage);
    if (package.payload.empty()) throw RtdeProtocolError("RTDE data package: empty payload");
    return package.payload[0];
}

// ---- streaming --------------------------------------------------------------------------------

void RtdeFrameReader::feed(std::span<const std::uint8_t> bytes) {
    // Compact once the consumed prefix dominates, so a long stream does not grow the buffer.
    if (_readPosition > 4096 && _readPosition * 2 > _buffer.size()) {
        _buffer.erase(_buffer.begin(), _buffer.begin() + static_cast<std::ptrdiff_t>(_readPosition));
        _readPosition = 0;
    }
    _buffer.insert(_buffer.end(), bytes.begin(), bytes.end());
}

std::optional<RtdePackage> RtdeFrameReader::next() {
    if (failed()) throw RtdeProtocolError(_error);
    if (bufferedBytes() < kRtdeHeaderSize) return std::nullopt;
    const std::uint8_t* head = _buffer.data() + _readPosition;
    const std::size_t size = (std::size_t{head[0]} << 8) | head[1];
    // A size below the header can never be a package, and an unknown type letter means we are
    // no longer at a package boundary: RTDE has no sync marker, so the connection must be reset.
    if (size < kRtdeHeaderSize) {
        _error = "RTDE stream at byte " + std::to_string(_streamOffset) + ": package size " +
                 std::to_string(size) + " is smaller than the 3-byte header";
        throw RtdeProtocolError(_error);
    }
    if (!isKnownRtdePackageType(head[2])) {
        _error = "RTDE stream at byte " + std::to_string(_streamOffset) + ": " +
                 rtdePackageTypeDescription(head[2]) + " (size " + std::to_string(size) + ")";
        throw RtdeProtocolError(_error);
    }
    if (bufferedBytes() < size) return std::nullopt;
    RtdePackage package{static_cast<RtdePackageType>(head[2]), RtdeBytes(head + 3, head + size)};
    _readPosition += size;
    _streamOffset += size;
    if (_readPosition == _buffer.size()) {
        _buffer.clear();
        _readPosition = 0;
    }
    return package;
}

void RtdeFrameReader::reset() {
    _buffer.clear();
    _readPosition = 0;
    _streamOffset = 0;
    _error.clear();
}

} // namespace snapid::protocol
