// SPDX-License-Identifier: Apache-2.0
#include "method/Sha256.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace snapid {

// SHA-256 as specified in FIPS 180-4: section 4.1.2 (functions), 4.2.2 (constants K),
// 5.1.1 (padding), 5.3.3 (initial hash value) and 6.2.2 (the hash computation).
// Every word is big-endian; the message length is appended in bits as a 64-bit big-endian number.

namespace {

constexpr uint32_t kRoundConstants[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
};

constexpr uint32_t kInitialHash[8] = {
    0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19,
};

constexpr size_t kBlockBytes = 64;

constexpr uint32_t rotateRight(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
constexpr uint32_t choose(uint32_t x, uint32_t y, uint32_t z) { return (x & y) ^ (~x & z); }
constexpr uint32_t majority(uint32_t x, uint32_t y, uint32_t z) { return (x & y) ^ (x & z) ^ (y & z); }
constexpr uint32_t bigSigma0(uint32_t x) { return rotateRight(x, 2) ^ rotateRight(x, 13) ^ rotateRight(x, 22); }
constexpr uint32_t bigSigma1(uint32_t x) { return rotateRight(x, 6) ^ rotateRight(x, 11) ^ rotateRight(x, 25); }
constexpr uint32_t smallSigma0(uint32_t x) { return rotateRight(x, 7) ^ rotateRight(x, 18) ^ (x >> 3); }
constexpr uint32_t smallSigma1(uint32_t x) { return rotateRight(x, 17) ^ rotateRight(x, 19) ^ (x >> 10); }

uint32_t loadBigEndian(const uint8_t* p) {
    return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

} // namespace

Sha256::Sha256() { std::memcpy(_h, kInitialHash, sizeof _h); }

void Sha256::update(std::string_view bytes) { update(bytes.data(), bytes.size()); }

void Sha256::update(const void* data, size_t size) {
    if (_totalBytes == UINT64_MAX) throw std::logic_error("Sha256::update after hexDigest()");
    const auto* in = static_cast<const uint8_t*>(data);
    _totalBytes += size;
    if (_bufferSize > 0) {
        const size_t take = std::min(size, kBlockBytes - _bufferSize);
        std::memcpy(_buffer + _bufferSize, in, take);
        _bufferSize += take;
        in += take;
        size -= take;
        if (_bufferSize < kBlockBytes) return;
        processBlock(_buffer);
        _bufferSize = 0;
    }
    for (; size >= kBlockBytes; in += kBlockBytes, size -= kBlockBytes) processBlock(in);
    if (size > 0) {
        std::memcpy(_buffer, in, size);
        _bufferSize = size;
    }
}

void Sha256::processBlock(const uint8_t* block) {
    // Message schedule W_0..W_63 (FIPS 180-4, 6.2.2 step 1).
    uint32_t w[64];
    for (int t = 0; t < 16; ++t) w[t] = loadBigEndian(block + 4 * t);
    for (int t = 16; t < 64; ++t)
        w[t] = smallSigma1(w[t - 2]) + w[t - 7] + smallSigma0(w[t - 15]) + w[t - 16];

    uint32_t a = _h[0], b = _h[1], c = _h[2], d = _h[3], e = _h[4], f = _h[5], g = _h[6], h = _h[7];
    for (int t = 0; t < 64; ++t) {
        const uint32_t t1 = h + bigSigma1(e) + choose(e, f, g) + kRoundConstants[t] + w[t];
        const uint32_t t2 = bigSigma0(a) + majority(a, b, c);
        h = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    _h[0] += a;
    _h[1] += b;
    _h[2] += c;
    _h[3] += d;
    _h[4] += e;
    _h[5] += f;
    _h[6] += g;
    _h[7] += h;
}

std::string Sha256::hexDigest() {
    if (_totalBytes == UINT64_MAX) throw std::logic_error("Sha256::hexDigest called twice");
    // Padding (5.1.1): a single 1 bit, zeros up to 56 bytes mod 64, then the length in bits.
    const uint64_t messageBits = _totalBytes * 8;
    _buffer[_bufferSize++] = 0x80;
    if (_bufferSize > kBlockBytes - 8) {
        std::memset(_buffer + _bufferSize, 0, kBlockBytes - _bufferSize);
        processBlock(_buffer);
        _bufferSize = 0;
    }
    std::memset(_buffer + _bufferSize, 0, kBlockBytes - 8 - _bufferSize);
    for (int i = 0; i < 8; ++i) _buffer[kBlockBytes - 1 - i] = uint8_t(messageBits >> (8 * i));
    processBlock(_buffer);
    _bufferSize = 0;
    _totalBytes = UINT64_MAX; // finished

    static constexpr char kHexDigits[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(64);
    for (uint32_t word : _h)
        for (int shift = 28; shift >= 0; shift -= 4) hex.push_back(kHexDigits[(word >> shift) & 0xf]);
    return hex;
}

std::string sha256Hex(std::string_view bytes) {
    Sha256 sha;
    sha.update(bytes);
    return sha.hexDigest();
}

} // namespace snapid
