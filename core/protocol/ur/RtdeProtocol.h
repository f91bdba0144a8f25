// SPDX-License-Identifier: Apache-2.0
// UR RTDE wire protocol (port 30004): package framing, typed values and every package SnapID uses.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace snapid::protocol {

using RtdeBytes = std::vector<std::uint8_t>;

/// A malformed or unexpected RTDE package; the message says which package and what is wrong.
class RtdeProtocolError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Package type byte = ASCII letter (docs/protocols.md §1.2).
enum class RtdePackageType : std::uint8_t {
    RequestProtocolVersion = 'V',
    GetUrControlVersion = 'v',
    TextMessage = 'M',
    DataPackage = 'U',
    SetupOutputs = 'O',
    SetupInputs = 'I',
    Start = 'S',
    Pause = 'P',
};

inline constexpr std::size_t kRtdeHeaderSize = 3;
inline constexpr std::size_t kRtdeMaxPackageSize = 0xFFFF;
inline constexpr std::uint16_t kRtdeNewestProtocolVersion = 2;
inline constexpr double kRtdeCb3MaxFrequency_Hz = 125.0;
inline constexpr double kRtdeESeriesMaxFrequency_Hz = 500.0;

/// True for the eight type letters of docs/protocols.md §1.2.
bool isKnownRtdePackageType(std::uint8_t typeByte);
/// "RTDE_DATA_PACKAGE ('U')" and the like, for messages.
std::string rtdePackageTypeDescription(std::uint8_t typeByte);

/// One whole package: its type and the payload after the 3-byte header.
struct RtdePackage {
    RtdePackageType type{};
    RtdeBytes payload;
    bool operator==(const RtdePackage&) const = default;
};

/// Header (uint16 size including the header, uint8 type, big-endian) + payload. Throws
/// RtdeProtocolError when the package would exceed 65535 bytes.
RtdeBytes encodeRtdePackage(RtdePackageType type, std::span<const std::uint8_t> payload);
RtdeBytes encodeRtdePackage(const RtdePackage& package);
/// Exactly one whole package; throws RtdeProtocolError if the size field disagrees with `bytes`.
RtdePackage decodeRtdePackage(std::span<const std::uint8_t> bytes);

// ---- typed values -----------------------------------------------------------------------------

/// RTDE data types (docs/protocols.md §1.4), in the order of the alternatives of RtdeValue.
enum class RtdeType {
    Bool, Uint8, Uint32, Uint64, Int32, Double, Vector3d, Vector6d, Vector6Int32, Vector6Uint32,
};

/// One value of a recipe field; the alternative index equals static_cast<int>(RtdeType).
using RtdeValue = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t,
                               double, std::array<double, 3>, std::array<double, 6>,
                               std::array<std::int32_t, 6>, std::array<std::uint32_t, 6>>;

/// "BOOL", "VECTOR6D", ...
std::string_view rtdeTypeName(RtdeType type);
std::optional<RtdeType> rtdeTypeFromName(std::string_view name);
/// Bytes on the wire (1, 1, 4, 8, 4, 8, 24, 48, 24, 24).
std::size_t rtdeWireSize(RtdeType type);
RtdeType rtdeTypeOf(const RtdeValue& value);
/// A zero of the given type (false, 0, 0.0, arrays of zeros).
RtdeValue rtdeZeroValue(RtdeType type);

/// Big-endian value encoding appended to `out`, and its inverse reading at `offset` (advanced).
void appendRtdeValue(RtdeBytes& out, const RtdeValue& value);
RtdeValue readRtdeValue(std::span<const std::uint8_t> bytes, std::size_t& offset, RtdeType type);

// ---- protocol version ('V'), start ('S'), pause ('P') -----------------------------------------

RtdeBytes encodeRequestProtocolVersion(std::uint16_t protocolVersion);
/// Server side: the version the client asks for.
std::uint16_t decodeRequestProtocolVersion(const RtdePackage& package);
/// The protocol version to try after `rejectedVersion` was refused (v2 -> v1), nullopt when
/// there is nothing older to try (docs/protocols.md §1.3: URCL tries 2 then 1).
std::optional<std::uint16_t> rtdeFallbackProtocolVersion(std::uint16_t rejectedVersion);

RtdeBytes encodeStartRequest();
RtdeBytes encodePauseRequest();
/// The 1-byte "accepted" reply of 'V', 'S' and 'P'.
RtdeBytes encodeAcceptedReply(RtdePackageType type, bool accepted);
/// Throws RtdeProtocolError if the package is not of `expectedType` or not 1 byte long.
bool decodeAcceptedReply(const RtdePackage& package, RtdePackageType expectedType);

// ---- controller version ('v') -----------------------------------------------------------------

struct UrControlVersion {
    std::uint32_t major = 0;
    std::uint32_t minor = 0;
    std::uint32_t bugfix = 0;
    std::uint32_t build = 0;
    bool operator==(const UrControlVersion&) const = default;
    /// "3.15.7.106331"
    std::string text() const;
    /// CB3 (major < 5): 125 Hz; e-Series: 500 Hz (docs/protocols.md §1.5).
    double maxOutputFrequency_Hz() const;
};

RtdeBytes encodeGetUrControlVersionRequest();
RtdeBytes encodeUrControlVersionReply(const UrControlVersion& version);
UrControlVersion decodeUrControlVersionReply(const RtdePackage& package);

// ---- recipes ('O', 'I') -----------------------------------------------------------------------

/// A configured recipe: its id, the field names and their types, in wire order.
struct RtdeRecipe {
    std::uint8_t id = 0;
    std::vector<std::string> names;
    std::vector<RtdeType> types;
    /// Index of a field, nullopt if the recipe does not have it.
    std::optional<std::size_t> indexOf(std::string_view name) const;
    /// Payload bytes of the values (without the recipe id byte).
    std::size_t valueBytes() const;
};

/// An output setup request as the robot sees it (v1 carries no frequency: 0 here).
struct RtdeOutputSetupRequest {
    double frequency_Hz = 0.0;
    std::vector<std::string> names;
};

/// v2: double frequency + "a,b,c"; v1: names only. Throws on an empty or over-long name list
/// (> 2048 bytes, docs/protocols.md §1.1) or a name containing a comma.
RtdeBytes encodeSetupOutputsRequest(std::uint16_t protocolVersion, double frequency_Hz,
                                    const std::vector<std::string>& names);
RtdeOutputSetupRequest decodeSetupOutputsRequest(const RtdePackage& package,
                                                 std::uint16_t protocolVersion);
/// Input setup: names only, in both versions.
RtdeBytes encodeSetupInputsRequest(const std::vector<std::string>& names);
std::vector<std::string> decodeSetupInputsRequest(const RtdePackage& package);

/// A setup reply as sent: recipe id (absent in v1 outputs: 0) and one type string per name,
/// which may be "NOT_FOUND" or "IN_USE".
struct RtdeSetupReply {
    std::uint8_t recipeId = 0;
    std::vector<std::string> typeNames;
    bool operator==(const RtdeSetupReply&) const = default;
};

/// `type` is SetupOutputs or SetupInputs; v1 outputs carry no recipe id byte (docs/protocols.md
/// §1.3).
RtdeBytes encodeSetupReply(RtdePackageType type, std::uint16_t protocolVersion,
                           const RtdeSetupReply& reply);
RtdeSetupReply decodeSetupReply(const RtdePackage& package, RtdePackageType expectedType,
                                std::uint16_t protocolVersion);

/// The outcome of a recipe setup: the recipe, or the names the robot did not know (NOT_FOUND)
/// and the inputs another client owns (IN_USE).
struct RtdeRecipeSetupResult {
    std::optional<RtdeRecipe> recipe;
    std::vector<std::string> notFound;
    std::vector<std::string> inUse;
    bool ok() const { return recipe.has_value(); }
    /// One line for the user, e.g. "RTDE input setup refused: input_int_register_24 is in use by
    /// another client"; empty when ok().
    std::string errorText() const;
};

/// Matches the reply to the requested names. A reply with a different number of types or a type
/// string that is neither a type nor NOT_FOUND / IN_USE is a protocol error (thrown); NOT_FOUND
/// and IN_USE are expected refusals, reported in the result.
RtdeRecipeSetupResult interpretSetupReply(RtdePackageType type,
                                          const std::vector<std::string>& requestedNames,
                                          const RtdeSetupReply& reply);

// ---- text message ('M') -----------------------------------------------------------------------

enum class RtdeMessageLevel : std::uint8_t { Exception = 0, Error = 1, Warning = 2, Info = 3 };

struct RtdeTextMessage {
    std::string message;
    std::string source;  ///< empty in protocol v1
    RtdeMessageLevel level = RtdeMessageLevel::Info;
    bool operator==(const RtdeTextMessage&) const = default;
};

/// v2: uint8 len, text, uint8 len, source, uint8 level; v1: uint8 level, text to the end.
/// Throws if message or source exceeds 255 bytes in v2.
RtdeBytes encodeTextMessage(std::uint16_t protocolVersion, const RtdeTextMessage& message);
RtdeTextMessage decodeTextMessage(const RtdePackage& package, std::uint16_t protocolVersion);

// ---- data package ('U') -----------------------------------------------------------------------

/// Who sends the data package: in v1 the robot's output packages carry no recipe id
/// (docs/protocols.md §1.3); input packages always do (inferred from the clients, which always
/// prepend the input recipe id).
enum class RtdeDataDirection { RobotToClient, ClientToRobot };

struct RtdeDataPackage {
    std::uint8_t recipeId = 0;
    std::vector<RtdeValue> values;
};

/// Values must match the recipe's types one by one (throws naming the field otherwise).
RtdeBytes encodeDataPackage(std::uint16_t protocolVersion, RtdeDataDirection direction,
                            const RtdeRecipe& recipe, const std::vector<RtdeValue>& values);
/// Throws if the recipe id differs from `recipe.id` or the payload length does not fit the recipe.
RtdeDataPackage decodeDataPackage(const RtdePackage& package, std::uint16_t protocolVersion,
                                  RtdeDataDirection direction, const RtdeRecipe& recipe);
/// The recipe id of a data package (to pick the recipe when several inputs are set up).
std::uint8_t rtdeDataPackageRecipeId(const RtdePackage& package);

// ---- streaming --------------------------------------------------------------------------------

/// Cuts whole packages out of a TCP byte stream fed in arbitrary chunks. A size below the header
/// or an unknown type byte means the stream cannot be trusted any more: next() throws and the
/// reader stays failed until reset().
class RtdeFrameReader {
public:
    void feed(std::span<const std::uint8_t> bytes);
    /// The next whole package, nullopt when more bytes are needed.
    std::optional<RtdePackage> next();
    std::size_t bufferedBytes() const { return _buffer.size() - _readPosition; }
    bool failed() const { return !_error.empty(); }
    const std::string& error() const { return _error; }
    void reset();

private:
    RtdeBytes _buffer;
    std::size_t _readPosition = 0;
    std::uint64_t _streamOffset = 0;  // stream position of _buffer[_readPosition]
    std::string _error;
};

} // namespace snapid::protocol
