// SPDX-License-Identifier: Apache-2.0
// SHA-256 digest (FIPS 180-4), for dataset digests in model metadata.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace snapid {

class Sha256 {
public:
    Sha256();
    void update(std::string_view bytes);
    void update(const void* data, size_t size);
    /// The digest as 64 lower-case hex digits; the object is finished afterwards.
    std::string hexDigest();

private:
    void processBlock(const uint8_t* block);
    uint32_t _h[8];
    uint8_t _buffer[64];
    size_t _bufferSize = 0;
    uint64_t _totalBytes = 0;
};

/// SHA-256 of `bytes` as hex.
std::string sha256Hex(std::string_view bytes);

} // namespace snapid
