#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/kvh_format_a.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <wmmintrin.h>  // _mm_clmulepi64_si128

#include <cstring>
#define GYROCOMPASS_CRC_CLMUL 1
#endif

namespace gyrocompass::hal {
namespace {

constexpr std::uint32_t kPolynomial = 0x04C11DB7u;
constexpr std::uint32_t kInit = 0xFFFFFFFFu;
constexpr std::size_t kSlices = 16;

using Table = std::array<std::uint32_t, 256>;

// Slicing-by-16 tables for the MSB-first (non-reflected) CRC: kTables[0][i] is the register
// after shifting byte i into a zero register; kTables[k][i] is the same followed by k zero
// bytes. A 16-byte block is folded in with 16 independent look-ups (the byte at position j of the
// block is followed by 15 - j bytes, so it uses kTables[15 - j]); the look-ups do not depend on
// each other, only the XOR tree at the end does, which keeps the dependency chain per block short.
// 16 KiB of tables: they stay in L1 on the decode path, where the CRC is the main per-frame cost.
constexpr std::array<Table, kSlices> make_tables() noexcept {
  std::array<Table, kSlices> tables{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t crc = i << 24;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) ? (crc << 1) ^ kPolynomial : crc << 1;
    }
    tables[0][i] = crc;
  }
  for (std::size_t k = 1; k < tables.size(); ++k) {
    for (std::size_t i = 0; i < 256; ++i) {
      const std::uint32_t previous = tables[k - 1][i];
      tables[k][i] = (previous << 8) ^ tables[0][previous >> 24];
    }
  }
  return tables;
}

constexpr std::array<Table, kSlices> kTables = make_tables();

constexpr std::uint32_t load_be32(const std::uint8_t* p) noexcept {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// Look-ups of the four bytes of `word` (big-endian order) placed `after` bytes before the end of
// their block: byte 0 of the word is followed by after + 3 bytes.
constexpr std::uint32_t fold_word(std::uint32_t word, std::size_t after) noexcept {
  return kTables[after + 3][word >> 24] ^ kTables[after + 2][(word >> 16) & 0xFFu] ^
         kTables[after + 1][(word >> 8) & 0xFFu] ^ kTables[after][word & 0xFFu];
}

constexpr std::uint32_t crc_of(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint32_t crc = kInit;
  for (; size >= kSlices; data += kSlices, size -= kSlices) {
    const std::uint32_t w0 = load_be32(data) ^ crc;
    const std::uint32_t w1 = load_be32(data + 4);
    const std::uint32_t w2 = load_be32(data + 8);
    const std::uint32_t w3 = load_be32(data + 12);
    crc = (fold_word(w0, 12) ^ fold_word(w1, 8)) ^ (fold_word(w2, 4) ^ fold_word(w3, 0));
  }
  for (; size >= 4; data += 4, size -= 4) {
    crc = fold_word(load_be32(data) ^ crc, 0);
  }
  for (; size > 0; ++data, --size) {
    crc = (crc << 8) ^ kTables[0][((crc >> 24) ^ *data) & 0xFFu];
  }
  return crc;  // xorout 0
}

constexpr bool check_value_matches() noexcept {
  constexpr std::array<std::uint8_t, 9> kCheck{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  return crc_of(kCheck.data(), kCheck.size()) == 0x0376E6E7u;
}
static_assert(check_value_matches(), "CRC-32/MPEG-2 check value");

constexpr bool vendor_packet_matches() noexcept {
  // Bytes 0-31 of the vendor's Format A sample packet; its trailer is 0x4BFA34D8.
  constexpr std::array<std::uint8_t, 32> kPacket{0xFE, 0x81, 0xFF, 0x55, 0x37, 0xA9, 0x6A, 0x6E,
                                                 0x38, 0x58, 0x6C, 0x1F, 0xB7, 0x5B, 0xF8, 0x62,
                                                 0xBF, 0x80, 0x3E, 0x78, 0xBB, 0x65, 0x0D, 0x28,
                                                 0x3B, 0x0A, 0x37, 0xAC, 0x77, 0x3D, 0x00, 0x28};
  return crc_of(kPacket.data(), kPacket.size()) == 0x4BFA34D8u;
}
static_assert(vendor_packet_matches(), "CRC-32/MPEG-2 of the KVH vendor packet");

#if defined(GYROCOMPASS_CRC_CLMUL)

// Carry-less multiply (PCLMULQDQ) path, 32 bytes at a time. With the register folded into the
// first four bytes, a 32-byte block M = A x^192 + B x^128 + C x^64 + D (64-bit big-endian words)
// leaves the register M x^32 mod P. The three high words are moved down by multiplying with
// x^224, x^160 and x^96 mod P (independent products), which leaves a 96-bit sum S; its top 32
// bits are folded once more (x^64 mod P) into a 64-bit T, and T mod P is a Barrett reduction
// with mu = floor(x^64 / P): q = (T_hi mu) >> 32, T mod P = low 32 bits of T ^ q P.
// Six multiplications per frame instead of 32 table look-ups; the constants were derived with
// a polynomial-arithmetic model of the steps above and the tests compare this path with the
// table path on random inputs.
constexpr std::uint64_t kX224 = 0xCD8C54B5u;   // x^224 mod P
constexpr std::uint64_t kX160 = 0x17D3315Du;   // x^160 mod P
constexpr std::uint64_t kX96 = 0xF200AA66u;    // x^96 mod P
constexpr std::uint64_t kX64 = 0x490D678Du;    // x^64 mod P
constexpr std::uint64_t kMu = 0x104D101DFull;  // floor(x^64 / P)
constexpr std::uint64_t kP = 0x104C11DB7ull;   // P with its x^32 term

constexpr std::uint32_t fold_constant_check(std::uint32_t n) noexcept {
  // x^n mod P by shifting, to check the constants above at compile time.
  std::uint32_t r = 1;  // x^0
  for (std::uint32_t i = 0; i < n; ++i) r = (r & 0x80000000u) ? (r << 1) ^ kPolynomial : r << 1;
  return r;
}
static_assert(fold_constant_check(224) == kX224 && fold_constant_check(160) == kX160 &&
              fold_constant_check(96) == kX96 && fold_constant_check(64) == kX64);

__attribute__((target("pclmul"))) inline __m128i clmul(std::uint64_t a, std::uint64_t b) noexcept {
  return _mm_clmulepi64_si128(_mm_cvtsi64_si128(static_cast<long long>(a)),
                              _mm_cvtsi64_si128(static_cast<long long>(b)), 0x00);
}

inline std::uint64_t low64(__m128i v) noexcept {
  return static_cast<std::uint64_t>(_mm_cvtsi128_si64(v));
}
inline std::uint64_t high64(__m128i v) noexcept {
  return static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v, v)));
}

inline std::uint64_t load_be64(const std::uint8_t* p) noexcept {
  std::uint64_t word = 0;
  std::memcpy(&word, p, sizeof word);
  return __builtin_bswap64(word);
}

__attribute__((target("pclmul"))) std::uint32_t crc_clmul(const std::uint8_t* data,
                                                          std::size_t size) noexcept {
  std::uint32_t crc = kInit;
  for (; size >= 32; data += 32, size -= 32) {
    const std::uint64_t a = load_be64(data) ^ (std::uint64_t{crc} << 32);
    const std::uint64_t d = load_be64(data + 24);
    const __m128i s = _mm_xor_si128(
        _mm_xor_si128(clmul(a, kX224), clmul(load_be64(data + 8), kX160)),
        _mm_xor_si128(
            clmul(load_be64(data + 16), kX96),
            _mm_set_epi64x(static_cast<long long>(d >> 32), static_cast<long long>(d << 32))));
    const std::uint64_t t = low64(clmul(high64(s), kX64)) ^ low64(s);
    const std::uint64_t q = low64(clmul(t >> 32, kMu)) >> 32;
    crc = static_cast<std::uint32_t>(t ^ low64(clmul(q, kP)));
  }
  // The tail (not taken by Format A frames) by the tables, continuing from the register.
  for (; size >= 4; data += 4, size -= 4) crc = fold_word(load_be32(data) ^ crc, 0);
  for (; size > 0; ++data, --size) crc = (crc << 8) ^ kTables[0][((crc >> 24) ^ *data) & 0xFFu];
  return crc;
}

bool cpu_has_clmul() noexcept {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("pclmul") != 0;
  }();
  return has;
}

#endif  // GYROCOMPASS_CRC_CLMUL

}  // namespace

std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept {
#if defined(GYROCOMPASS_CRC_CLMUL)
  if (cpu_has_clmul()) return crc_clmul(bytes.data(), bytes.size());
#endif
  return crc_of(bytes.data(), bytes.size());
}

std::uint32_t crc32_mpeg2_portable(std::span<const std::uint8_t> bytes) noexcept {
  return crc_of(bytes.data(), bytes.size());
}

bool crc32_mpeg2_clmul_available() noexcept {
#if defined(GYROCOMPASS_CRC_CLMUL)
  return cpu_has_clmul();
#else
  return false;
#endif
}

std::uint32_t crc32_mpeg2_clmul(std::span<const std::uint8_t> bytes) noexcept {
#if defined(GYROCOMPASS_CRC_CLMUL)
  if (cpu_has_clmul()) return crc_clmul(bytes.data(), bytes.size());
#endif
  return crc_of(bytes.data(), bytes.size());
}

}  // namespace gyrocompass::hal
