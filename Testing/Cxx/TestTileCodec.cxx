// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the tile codec (psl_tile_codec): exact round trips, compression of a typical sparse
// stripe, and robustness of the decoder against truncated, corrupted, forged and random input.
#include <catch2/catch.hpp>

#include "psl_tile_codec.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <random>

// The huge-header tests check that the decoder does not allocate what a forged header claims. They
// do so by replacing the global (non-aligned) operator new / delete with malloc / free wrappers
// that record the largest request while tracking is on. Define PSL_TEST_NO_OPERATOR_NEW_HOOK to
// build without the replacement (the tests then still check rejection, not the allocation size).
#ifndef PSL_TEST_NO_OPERATOR_NEW_HOOK
namespace {
std::atomic<bool> TrackAllocations{ false };
std::atomic<std::size_t> LargestAllocation{ 0 };

void* TrackedAlloc(std::size_t n) noexcept
{
  if (TrackAllocations.load(std::memory_order_relaxed))
  {
    std::size_t prev = LargestAllocation.load(std::memory_order_relaxed);
    while (n > prev && !LargestAllocation.compare_exchange_weak(prev, n))
    {}
  }
  return std::malloc(n ? n : 1);
}
}

void* operator new(std::size_t n)
{
  void* p = TrackedAlloc(n);
  if (!p)
  {
    throw std::bad_alloc();
  }
  return p;
}
void* operator new[](std::size_t n)
{
  void* p = TrackedAlloc(n);
  if (!p)
  {
    throw std::bad_alloc();
  }
  return p;
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  return TrackedAlloc(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  return TrackedAlloc(n);
}
void operator delete(void* p) noexcept
{
  std::free(p);
}
void operator delete[](void* p) noexcept
{
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}
#define PSL_HAVE_ALLOCATION_TRACKING 1
#else
#define PSL_HAVE_ALLOCATION_TRACKING 0
#endif

using namespace psl;

namespace {
using Bytes = std::vector<std::uint8_t>;

struct Tile
{
  TileHeader Header;
  std::vector<float> Values;
  Bytes Mask;
};

std::uint32_t Bits(float f)
{
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof(b));
  return b;
}

float FromBits(std::uint32_t b)
{
  float f;
  std::memcpy(&f, &b, sizeof(f));
  return f;
}

/// A tile with random bit patterns (every float value, NaNs and infinities included) and a mask
/// of the given kind: 0 none covered, 1 all covered, 2 random with probability p, 3 random runs.
Tile RandomTile(std::mt19937& rng, int w, int h, int channels, int maskKind, double p = 0.5)
{
  Tile t;
  t.Header.X0 = static_cast<int>(rng() % 4096);
  t.Header.Y0 = static_cast<int>(rng() % 4096);
  t.Header.Width = w;
  t.Header.Height = h;
  t.Header.Channels = channels;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  t.Values.resize(n * channels);
  for (auto& v : t.Values)
  {
    v = FromBits(static_cast<std::uint32_t>(rng()));
  }
  t.Mask.resize(n);
  std::bernoulli_distribution coin(p);
  bool state = coin(rng);
  for (std::size_t k = 0; k < n; ++k)
  {
    switch (maskKind)
    {
      case 0:
        t.Mask[k] = 0;
        break;
      case 1:
        t.Mask[k] = static_cast<std::uint8_t>(1 + rng() % 255); // any nonzero means covered
        break;
      case 2:
        t.Mask[k] = coin(rng) ? 1 : 0;
        break;
      default:
        if (rng() % 17 == 0)
        {
          state = !state;
        }
        t.Mask[k] = state ? 1 : 0;
        break;
    }
  }
  return t;
}

/// Decode msg and require it to reproduce t exactly (bitwise; uncovered pixels = fill).
void RequireRoundTrip(const Tile& t, const Bytes& msg, float fill)
{
  TileHeader h;
  std::vector<float> values;
  Bytes mask;
  std::string error;
  const bool ok = DecodeTile(msg.data(), msg.size(), h, values, mask, error, fill);
  INFO("decode error: " << error);
  REQUIRE(ok);
  REQUIRE(error.empty());
  REQUIRE(h.X0 == t.Header.X0);
  REQUIRE(h.Y0 == t.Header.Y0);
  REQUIRE(h.Width == t.Header.Width);
  REQUIRE(h.Height == t.Header.Height);
  REQUIRE(h.Channels == t.Header.Channels);
  const std::size_t n = static_cast<std::size_t>(t.Header.Width) * t.Header.Height;
  const std::size_t c = static_cast<std::size_t>(t.Header.Channels);
  REQUIRE(mask.size() == n);
  REQUIRE(values.size() == n * c);
  std::size_t bad = 0;
  for (std::size_t p = 0; p < n; ++p)
  {
    const bool covered = t.Mask.empty() || t.Mask[p] != 0;
    bad += mask[p] != (covered ? 1 : 0);
    for (std::size_t k = 0; k < c; ++k)
    {
      const std::uint32_t want = covered ? Bits(t.Values[p * c + k]) : Bits(fill);
      bad += Bits(values[p * c + k]) != want;
    }
  }
  REQUIRE(bad == 0);
}

Bytes Encode(const Tile& t, bool shuffle = true)
{
  TileEncodeOptions opt;
  opt.ByteShuffle = shuffle;
  Bytes out;
  std::string error;
  const bool ok = EncodeTile(t.Header, t.Values.empty() ? nullptr : t.Values.data(),
    t.Mask.empty() ? nullptr : t.Mask.data(), out, error, opt);
  INFO("encode error: " << error);
  REQUIRE(ok);
  REQUIRE(out.size() >= TileMessageHeaderSize);
  return out;
}

bool Decodes(const Bytes& msg, std::string& error, const TileLimits& limits = TileLimits())
{
  TileHeader h;
  std::vector<float> values;
  Bytes mask;
  const bool ok = DecodeTile(msg.data(), msg.size(), h, values, mask, error, 0.0f, limits);
  if (ok)
  {
    // A successful decode must always be self-consistent.
    const std::size_t n = static_cast<std::size_t>(h.Width) * h.Height;
    REQUIRE(mask.size() == n);
    REQUIRE(values.size() == n * h.Channels);
    REQUIRE(error.empty());
  }
  else
  {
    REQUIRE(!error.empty());
    REQUIRE(values.empty());
    REQUIRE(mask.empty());
  }
  return ok;
}

/// Decode expecting failure with an error containing `what`.
void RequireRejected(
  const Bytes& msg, const std::string& what, const TileLimits& limits = TileLimits())
{
  std::string error;
  const bool ok = Decodes(msg, error, limits);
  INFO("error: " << error << "; expected to contain: " << what);
  REQUIRE(!ok);
  REQUIRE(error.find(what) != std::string::npos);
}

void Put32(Bytes& m, std::size_t at, std::uint32_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    m[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

void Put64(Bytes& m, std::size_t at, std::uint64_t v)
{
  for (int k = 0; k < 8; ++k)
  {
    m[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

void PutVarint(Bytes& out, std::uint64_t v)
{
  while (v >= 0x80)
  {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

TileHeader Shape(int w, int h, int c)
{
  TileHeader t;
  t.X0 = 10;
  t.Y0 = 20;
  t.Width = w;
  t.Height = h;
  t.Channels = c;
  return t;
}

/// Payload of mask runs followed by `values` zero floats.
Bytes RunsPayload(std::initializer_list<std::uint64_t> runs, std::size_t values)
{
  Bytes p;
  for (auto r : runs)
  {
    PutVarint(p, r);
  }
  p.resize(p.size() + 4 * values, 0);
  return p;
}

/// Recompute the checksum of a hand-modified message, so that deeper checks are reached.
void Reseal(Bytes& m)
{
  Put32(m, 28, 0);
  Put32(m, 28, Crc32(m.data(), m.size()));
}

Bytes Wrap(const TileHeader& h, std::uint64_t covered, const Bytes& payload,
  std::uint16_t flags = TileFlagByteShuffle)
{
  return WrapTilePayload(h, covered, flags, payload.data(), payload.size());
}

/// The "typical" stripe: 800x100 rows of a disc covering ~30% of it, smooth values.
Tile DiscTile(int channels)
{
  const int w = 800, h = 100;
  // Disc centred in the stripe, clipped by its top and bottom; radius chosen for ~30% coverage.
  double lo = 1, hi = 800;
  auto coverage = [&](double r) {
    std::size_t n = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const double dx = i + 0.5 - 400, dy = j + 0.5 - 50;
        n += dx * dx + dy * dy <= r * r;
      }
    }
    return static_cast<double>(n) / (w * h);
  };
  for (int it = 0; it < 40; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    (coverage(mid) < 0.3 ? lo : hi) = mid;
  }
  const double r = 0.5 * (lo + hi);
  Tile t;
  t.Header = Shape(w, h, channels);
  t.Values.assign(static_cast<std::size_t>(w) * h * channels, 0.0f);
  t.Mask.assign(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double dx = i + 0.5 - 400, dy = j + 0.5 - 50;
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      if (dx * dx + dy * dy > r * r)
      {
        continue;
      }
      t.Mask[p] = 1;
      const double x = i / 800.0, y = j / 100.0;
      const double smooth[4] = { 0.5 + 0.5 * std::sin(6 * x + 2 * y),
        0.5 + 0.5 * std::cos(5 * y - x), std::sqrt(dx * dx + dy * dy) / r, x * y };
      for (int c = 0; c < channels; ++c)
      {
        t.Values[p * channels + c] = static_cast<float>(smooth[c]);
      }
    }
  }
  return t;
}
}

TEST_CASE("tile codec round-trips random tiles exactly", "[tilecodec]")
{
  std::mt19937 rng(1234);
  const int sizes[][2] = { { 1, 1 }, { 0, 0 }, { 0, 7 }, { 7, 0 }, { 1, 9 }, { 9, 1 }, { 3, 5 },
    { 17, 13 }, { 64, 64 }, { 800, 100 }, { 1000, 3 } };
  for (const auto& s : sizes)
  {
    for (int channels = 1; channels <= 4; ++channels)
    {
      for (int maskKind = 0; maskKind < 4; ++maskKind)
      {
        for (int shuffle = 0; shuffle < 2; ++shuffle)
        {
          INFO(s[0] << "x" << s[1] << " channels=" << channels << " mask=" << maskKind
                    << " shuffle=" << shuffle);
          const Tile t = RandomTile(rng, s[0], s[1], channels, maskKind, 0.3);
          const Bytes msg = Encode(t, shuffle != 0);
          RequireRoundTrip(t, msg, 0.0f);
          RequireRoundTrip(t, msg, std::numeric_limits<float>::quiet_NaN());
          // Deterministic: the same tile encodes to the same bytes.
          REQUIRE(Encode(t, shuffle != 0) == msg);
        }
      }
    }
  }
}

TEST_CASE("tile codec preserves special float values bit-exactly", "[tilecodec]")
{
  const std::uint32_t specials[] = {
    0x7fc00000u, // quiet NaN
    0xffc00001u, // negative quiet NaN with payload
    0x7f800001u, // signalling NaN
    0x7fbfffffu, // signalling NaN, all payload bits
    0x7f800000u, // +Inf
    0xff800000u, // -Inf
    0x80000000u, // -0
    0x00000001u, // smallest denormal
    0x807fffffu, // largest negative denormal
    0x7f7fffffu, // FLT_MAX
  };
  const int n = static_cast<int>(sizeof(specials) / sizeof(specials[0]));
  for (int channels = 1; channels <= 4; ++channels)
  {
    Tile t;
    t.Header = Shape(n, 2, channels);
    for (int j = 0; j < 2 * n * channels; ++j)
    {
      t.Values.push_back(FromBits(specials[(j * 7 + channels) % n]));
    }
    t.Mask.assign(2 * n, 1);
    t.Mask[3] = 0;
    RequireRoundTrip(t, Encode(t, true), -1.0f);
    RequireRoundTrip(t, Encode(t, false), -1.0f);
  }
}

TEST_CASE("tile codec: null mask means all covered, 8-bit RGBA packs into a float", "[tilecodec]")
{
  std::mt19937 rng(99);
  Tile t = RandomTile(rng, 31, 7, 2, 1);
  t.Mask.clear();
  RequireRoundTrip(t, Encode(t), 0.0f);

  // Final-image stripe: channel 0 = RGBA8 packed bitwise, channel 1 = depth.
  Tile img;
  img.Header = Shape(256, 4, 2);
  img.Mask.assign(256 * 4, 0);
  for (int p = 0; p < 256 * 4; ++p)
  {
    const auto b = static_cast<std::uint8_t>(p);
    img.Values.push_back(PackRGBA8(b, 255, static_cast<std::uint8_t>(255 - b), b)); // some NaNs
    img.Values.push_back(p / 1024.0f);
    img.Mask[p] = p % 3 != 0;
  }
  const Bytes msg = Encode(img);
  RequireRoundTrip(img, msg, 0.0f);
  TileHeader h;
  std::vector<float> values;
  Bytes mask;
  std::string error;
  REQUIRE(DecodeTile(msg.data(), msg.size(), h, values, mask, error));
  std::uint8_t rgba[4];
  UnpackRGBA8(values[2 * 5], rgba);
  REQUIRE((rgba[0] == 5 && rgba[1] == 255 && rgba[2] == 250 && rgba[3] == 5));
  REQUIRE(values[2 * 5 + 1] == 5 / 1024.0f);
}

TEST_CASE("tile codec compresses a typical sparse stripe", "[tilecodec]")
{
  for (int channels = 1; channels <= 4; ++channels)
  {
    const Tile t = DiscTile(channels);
    std::size_t covered = 0;
    for (auto m : t.Mask)
    {
      covered += m != 0;
    }
    const double fraction = static_cast<double>(covered) / t.Mask.size();
    REQUIRE(std::abs(fraction - 0.3) < 0.005);
    const std::uint64_t raw = RawTileBytes(t.Header);
    REQUIRE(raw == 800ull * 100 * (4 * channels + 1));
    const Bytes shuffled = Encode(t, true);
    const Bytes plain = Encode(t, false);
    RequireRoundTrip(t, shuffled, 0.0f);
    RequireRoundTrip(t, plain, 0.0f);
    const std::uint64_t packedOnly = covered * 4 * channels; // covered values, no mask at all
    std::printf("tile codec, 800x100 disc %.1f%% covered, %d channel(s): raw %llu B, "
                "encoded %zu B (ratio %.2f; without byte shuffle %zu B, ratio %.2f; "
                "covered values alone %llu B)\n",
      100 * fraction, channels, static_cast<unsigned long long>(raw), shuffled.size(),
      static_cast<double>(raw) / shuffled.size(), plain.size(),
      static_cast<double>(raw) / plain.size(), static_cast<unsigned long long>(packedOnly));
    REQUIRE(shuffled.size() < raw);
    REQUIRE(plain.size() < raw);
    // Sending only covered values already beats raw by > 3x; shuffle + LZ4 must do better still.
    REQUIRE(shuffled.size() < packedOnly);
  }
}

TEST_CASE("tile codec wire format: header layout and CRC-32", "[tilecodec]")
{
  const char* check = "123456789";
  const auto* c = reinterpret_cast<const std::uint8_t*>(check);
  REQUIRE(Crc32(c, 9) == 0xCBF43926u); // the standard CRC-32 check value (as zlib)
  REQUIRE(Crc32(c + 4, 5, Crc32(c, 4)) == 0xCBF43926u);
  REQUIRE(Crc32(nullptr, 0) == 0u);

  Tile t;
  t.Header = Shape(3, 2, 2);
  t.Values = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
  t.Mask = { 0, 1, 1, 0, 0, 1 };
  const Bytes msg = Encode(t, true);
  auto get32 = [&msg](std::size_t at) {
    return static_cast<std::uint32_t>(msg[at]) | (static_cast<std::uint32_t>(msg[at + 1]) << 8) |
           (static_cast<std::uint32_t>(msg[at + 2]) << 16) |
           (static_cast<std::uint32_t>(msg[at + 3]) << 24);
  };
  REQUIRE(std::memcmp(msg.data(), "PSLT", 4) == 0);
  REQUIRE(get32(4) == (1u | (static_cast<std::uint32_t>(TileFlagByteShuffle) << 16)));
  REQUIRE(get32(8) == 10);
  REQUIRE(get32(12) == 20);
  REQUIRE(get32(16) == 3);
  REQUIRE(get32(20) == 2);
  REQUIRE(get32(24) == 2);
  REQUIRE((get32(32) == 3 && get32(36) == 0));             // covered pixels
  REQUIRE((get32(40) == 4 + 3 * 2 * 4 && get32(44) == 0)); // runs 1,2,2,1 + 6 floats
  REQUIRE((get32(48) == msg.size() - TileMessageHeaderSize && get32(52) == 0));
  Bytes zeroed = msg;
  Put32(zeroed, 28, 0);
  REQUIRE(get32(28) == Crc32(zeroed.data(), zeroed.size()));
  REQUIRE(Encode(t, false)[6] == 0);
}

TEST_CASE("tile codec encoder refuses invalid tiles", "[tilecodec]")
{
  std::vector<float> v(16, 1.0f);
  Bytes m(16, 1);
  Bytes out;
  std::string error;
  REQUIRE(!EncodeTile(Shape(-1, 4, 1), v.data(), m.data(), out, error));
  REQUIRE(!error.empty());
  REQUIRE(!EncodeTile(Shape(65537, 1, 1), v.data(), nullptr, out, error));
  REQUIRE(!EncodeTile(Shape(4, 4, 0), v.data(), m.data(), out, error));
  REQUIRE(!EncodeTile(Shape(4, 4, 9), v.data(), m.data(), out, error));
  TileHeader neg = Shape(4, 4, 1);
  neg.X0 = -1;
  REQUIRE(!EncodeTile(neg, v.data(), m.data(), out, error));
  neg.X0 = std::numeric_limits<int>::max() - 2;
  REQUIRE(!EncodeTile(neg, v.data(), m.data(), out, error));
  REQUIRE(!EncodeTile(Shape(4, 4, 1), nullptr, m.data(), out, error));
  REQUIRE(error.find("null") != std::string::npos);
  REQUIRE(out.empty());
  REQUIRE(EncodeTile(Shape(4, 4, 1), nullptr, nullptr).empty());
  // No covered pixel: values may be null.
  Bytes none(16, 0);
  REQUIRE(EncodeTile(Shape(4, 4, 1), nullptr, none.data(), out, error));
  TileEncodeOptions small;
  small.Limits.MaxDecodedBytes = 16 * 5 - 1;
  REQUIRE(!EncodeTile(Shape(4, 4, 1), v.data(), m.data(), out, error, small));
}

TEST_CASE("tile decoder rejects every truncation of a valid message", "[tilecodec]")
{
  std::mt19937 rng(7);
  const Tile tiles[] = { RandomTile(rng, 1, 1, 1, 1), RandomTile(rng, 0, 0, 1, 0),
    RandomTile(rng, 40, 30, 3, 3), DiscTile(2) };
  for (const Tile& t : tiles)
  {
    const Bytes msg = Encode(t);
    for (std::size_t len = 0; len < msg.size(); ++len)
    {
      // Copy to an exact-size buffer so that ASan catches any read past `len`.
      const Bytes cut(msg.begin(), msg.begin() + static_cast<std::ptrdiff_t>(len));
      std::string error;
      INFO("length " << len << " of " << msg.size());
      REQUIRE(!Decodes(cut, error));
    }
    // One extra byte is rejected too.
    Bytes longer = msg;
    longer.push_back(0);
    RequireRejected(longer, "trailing");
  }
  std::string error;
  TileHeader h;
  std::vector<float> values;
  Bytes mask;
  REQUIRE(!DecodeTile(nullptr, 0, h, values, mask, error));
  REQUIRE(!DecodeTile(nullptr, 100, h, values, mask, error));
}

TEST_CASE("tile decoder rejects corrupted bytes", "[tilecodec]")
{
  std::mt19937 rng(11);
  const Tile tiles[] = { RandomTile(rng, 1, 1, 1, 1), RandomTile(rng, 24, 10, 2, 3), DiscTile(1) };
  for (const Tile& t : tiles)
  {
    const Bytes msg = Encode(t);
    // Every single-byte change is detected (header checks, LZ4, CRC-32 over header and payload).
    const std::size_t stride = msg.size() > 4000 ? 7 : 1;
    for (std::size_t at = 0; at < msg.size(); at += stride)
    {
      for (std::uint8_t x : { std::uint8_t(0x01), std::uint8_t(0x80), std::uint8_t(0xff),
             static_cast<std::uint8_t>(1 + rng() % 255) })
      {
        Bytes bad = msg;
        bad[at] ^= x;
        std::string error;
        INFO("byte " << at << " ^= " << int(x));
        REQUIRE(!Decodes(bad, error));
      }
    }
    // Several random changes at once: rejected, or (in principle) a self-consistent result.
    std::size_t rejected = 0;
    const int trials = 3000;
    for (int trial = 0; trial < trials; ++trial)
    {
      Bytes bad = msg;
      const int flips = 2 + static_cast<int>(rng() % 8);
      for (int f = 0; f < flips; ++f)
      {
        bad[rng() % bad.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
      }
      std::string error;
      rejected += !Decodes(bad, error);
    }
    REQUIRE(rejected == static_cast<std::size_t>(trials));
  }
}

TEST_CASE("tile decoder rejects random garbage", "[tilecodec]")
{
  std::mt19937 rng(2024);
  std::size_t n = 0;
  for (std::size_t size = 0; size < 3000; size += 1 + size / 16)
  {
    for (int rep = 0; rep < 20; ++rep)
    {
      Bytes g(size);
      for (auto& b : g)
      {
        b = static_cast<std::uint8_t>(rng());
      }
      std::string error;
      REQUIRE(!Decodes(g, error));
      if (size >= TileMessageHeaderSize)
      {
        // Garbage behind a plausible header start (magic, version, flags) as well.
        std::memcpy(g.data(), "PSLT\x01\x00\x01\x00", 8);
        REQUIRE(!Decodes(g, error));
        // ... and with plausible small sizes and an exact compressed size.
        Put32(g, 16, 1 + rng() % 64);
        Put32(g, 20, 1 + rng() % 64);
        Put32(g, 24, 1 + rng() % 4);
        Put64(g, 32, rng() % 64);
        Put64(g, 40, rng() % 4096);
        Put64(g, 48, size - TileMessageHeaderSize);
        REQUIRE(!Decodes(g, error));
      }
      ++n;
    }
  }
  REQUIRE(n > 1000);
}

TEST_CASE("tile decoder rejects malformed headers and payloads with clear errors", "[tilecodec]")
{
  const Bytes good = Wrap(Shape(4, 2, 1), 3, RunsPayload({ 2, 3, 3 }, 3));
  std::string error;
  REQUIRE(Decodes(good, error));

  Bytes m = good;
  m[0] = 'X';
  RequireRejected(m, "magic");
  m = good;
  m[4] = 2;
  RequireRejected(m, "version");
  m = good;
  m[7] = 0x40;
  RequireRejected(m, "flags");
  m = good;
  Put32(m, 16, 65537);
  RequireRejected(m, "exceeds the limit");
  m = good;
  Put32(m, 20, 0xffffffffu);
  RequireRejected(m, "negative");
  m = good;
  Put32(m, 24, 0);
  RequireRejected(m, "channel count");
  m = good;
  Put32(m, 24, 9);
  RequireRejected(m, "channel count");
  m = good;
  Put32(m, 8, 0x80000000u);
  RequireRejected(m, "origin");
  m = good;
  Put32(m, 12, 0x7fffffffu);
  RequireRejected(m, "origin");
  m = good;
  Put32(m, 8, 11); // X0 changed, CRC not updated
  RequireRejected(m, "checksum");
  m = good;
  Put64(m, 32, 9);
  RequireRejected(m, "covered pixel count");
  m = good;
  Put64(m, 40, 1ull << 40);
  RequireRejected(m, "raw payload size");
  m = good;
  Put64(m, 48, good.size()); // claims more compressed bytes than present
  RequireRejected(m, "truncated input");
  m = good;
  Put64(m, 48, good.size() - TileMessageHeaderSize - 1);
  RequireRejected(m, "trailing");
  m = good;
  m[TileMessageHeaderSize] ^= 0x10; // any change to the compressed bytes
  RequireRejected(m, "checksum");

  // Resealed (valid checksum) but inconsistent LZ4 blocks.
  m.assign(good.begin(), good.begin() + TileMessageHeaderSize);
  m.insert(m.end(), { 0x00, 0x01, 0x00 }); // match before the start of the output
  Put64(m, 48, 3);
  Reseal(m);
  RequireRejected(m, "LZ4 decoding failed");
  m = good;
  Put64(m, 40, 16); // the block decodes to 15 bytes
  Reseal(m);
  RequireRejected(m, "decoded to 15 bytes");
  m = good;
  Put64(m, 40, 14); // output buffer too small for the block
  Reseal(m);
  RequireRejected(m, "LZ4 decoding failed");
  m = good;
  Reseal(m);
  REQUIRE(m == good);

  // Well-formed envelopes (correct LZ4 and checksum) around inconsistent payloads.
  const TileHeader s = Shape(4, 2, 1);
  RequireRejected(Wrap(s, 3, RunsPayload({ 2, 3, 2 }, 3)), "truncated or malformed");
  RequireRejected(Wrap(s, 3, RunsPayload({ 2, 3, 4 }, 3)), "more than width*height");
  RequireRejected(Wrap(s, 3, RunsPayload({ 2, 3, 3, 1 }, 3)), "left over");
  RequireRejected(Wrap(s, 3, RunsPayload({ 2, 0, 3, 3 }, 3)), "zero-length");
  RequireRejected(Wrap(s, 2, RunsPayload({ 2, 3, 3 }, 2)), "value count mismatch");
  RequireRejected(Wrap(s, 4, RunsPayload({ 2, 3, 3 }, 4)), "value count mismatch");
  RequireRejected(Wrap(s, 3, RunsPayload({}, 2)), "smaller than");
  RequireRejected(Wrap(s, 0, RunsPayload({}, 0)), "truncated or malformed");
  RequireRejected(Wrap(s, 3,
                    Bytes{ 0x82, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x00, 0, 0,
                      0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }),
    "truncated or malformed"); // 11-byte varint
  RequireRejected(Wrap(s, 0, Bytes{ 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f }),
    "truncated or malformed"); // 10-byte varint over 64 bits
  RequireRejected(Wrap(s, 0, Bytes{ 0x88, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x01 }),
    "more than width*height"); // 2^63 + 8
  RequireRejected(Wrap(s, 3, RunsPayload({ 2, 3, 3 }, 3), 0x8000), "flags");
  // Empty tiles: no runs at all.
  REQUIRE(Decodes(Wrap(Shape(0, 5, 2), 0, Bytes{}), error));
  RequireRejected(Wrap(Shape(0, 5, 2), 0, Bytes{ 0 }), "left over");
}

TEST_CASE("tile decoder rejects huge size claims without allocating them", "[tilecodec]")
{
  struct Case
  {
    const char* Name;
    TileHeader Header;
    std::uint64_t Covered, Raw, Compressed;
    const char* Error;
  };
  const Case cases[] = {
    { "65536^2 x 8 channels", Shape(65536, 65536, 8), 1ull << 32, 1ull << 30, 64, "exceeds" },
    { "65536^2 x 1 channel, all uncovered", Shape(65536, 65536, 1), 0, 5, 8, "exceeds" },
    { "8192^2, 1 GiB payload from 64 bytes", Shape(8192, 8192, 1), 8192ull * 8192, 1ull << 30, 64,
      "raw payload size" },
    { "4096^2, 256 MiB payload from 64 bytes", Shape(4096, 4096, 4), 4096ull * 4096, 256ull << 20,
      64, "raw payload size" },
    { "4096^2, 64 MiB payload, huge compressed claim", Shape(4096, 4096, 1), 4096ull * 4096,
      64ull << 20, ~0ull, "truncated" },
    { "max raw size", Shape(16, 16, 1), 0, ~0ull, 64, "raw payload size" },
  };
  for (const Case& c : cases)
  {
    INFO(c.Name);
    Bytes msg = Wrap(c.Header, 0, RunsPayload({ 1 }, 0));
    Put64(msg, 32, c.Covered);
    Put64(msg, 40, c.Raw);
    Put64(msg, 48, c.Compressed);
    msg.resize(TileMessageHeaderSize + std::min<std::uint64_t>(c.Compressed, 64), 0);
#if PSL_HAVE_ALLOCATION_TRACKING
    LargestAllocation = 0;
    TrackAllocations = true;
#endif
    std::string error;
    TileHeader h;
    std::vector<float> values;
    Bytes mask;
    const bool ok = DecodeTile(msg.data(), msg.size(), h, values, mask, error);
#if PSL_HAVE_ALLOCATION_TRACKING
    TrackAllocations = false;
    INFO("largest allocation " << LargestAllocation.load());
    REQUIRE(LargestAllocation.load() < 4096);
#endif
    INFO("error: " << error);
    REQUIRE(!ok);
    REQUIRE(error.find(c.Error) != std::string::npos);
  }

  // A genuine message whose decoded size exceeds a caller's tighter limit is refused before the
  // output is allocated, even though its payload is tiny.
  std::vector<float> v(1024 * 1024, 0.5f);
  Bytes m(1024 * 1024, 0);
  m[12345] = 1;
  const Bytes big = EncodeTile(Shape(1024, 1024, 1), v.data(), m.data());
  REQUIRE(!big.empty());
  REQUIRE(big.size() < 200);
  TileLimits tight;
  tight.MaxDecodedBytes = 1 << 20;
#if PSL_HAVE_ALLOCATION_TRACKING
  LargestAllocation = 0;
  TrackAllocations = true;
#endif
  RequireRejected(big, "exceeds the limit", tight);
#if PSL_HAVE_ALLOCATION_TRACKING
  TrackAllocations = false;
  REQUIRE(LargestAllocation.load() < 4096);
#endif
  tight.MaxDimension = 1000;
  RequireRejected(big, "exceeds the limit", tight);
  tight = TileLimits();
  tight.MaxChannels = 0;
  RequireRejected(big, "channel count", tight);
  tight = TileLimits();
  tight.MaxPayloadBytes = 4;
  RequireRejected(big, "raw payload size", tight);
  std::string error;
  REQUIRE(Decodes(big, error));
}

TEST_CASE("covered-pixel packer: rows, channels and mask", "[tilecodec]")
{
  // a 3 x 5 image: rows 1 and 3 hold covered pixels, rows 0, 2 (inside) and 4 not
  const int w = 3, h = 5;
  std::vector<float> depth(w * h, 1.0f), vec(2 * w * h);
  std::vector<std::uint8_t> rgba(4 * w * h);
  depth[1 * w + 2] = 0.25f;
  depth[3 * w + 0] = 0.5f;
  for (int i = 0; i < w * h; ++i)
  {
    vec[2 * i] = static_cast<float>(i);
    vec[2 * i + 1] = -static_cast<float>(i);
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * i + c] = static_cast<std::uint8_t>(10 * i + c);
    }
  }
  std::vector<float> values;
  std::vector<std::uint8_t> mask;
  int first = -1, rows = -1;
  REQUIRE(psl::PackCoveredRows(depth.data(), w, h,
    { { vec.data(), 8 }, { rgba.data(), 4 }, { depth.data(), 4 } }, values, mask, first, rows));
  CHECK(first == 1);
  CHECK(rows == 3);
  REQUIRE(values.size() == 4u * w * 3);
  REQUIRE(mask.size() == static_cast<std::size_t>(w * 3));
  for (int i = 0; i < w * 3; ++i)
  {
    const int src = w + i;
    CHECK(mask[i] == (depth[src] < 1.0f ? 1 : 0));
    CHECK(values[4 * i] == vec[2 * src]);
    CHECK(values[4 * i + 1] == vec[2 * src + 1]);
    std::uint8_t back[4];
    psl::UnpackRGBA8(values[4 * i + 2], back);
    CHECK(back[0] == rgba[4 * src]);
    CHECK(back[3] == rgba[4 * src + 3]);
    CHECK(values[4 * i + 3] == depth[src]);
  }
  // nothing covered: false, empty outputs
  std::vector<float> empty(w * h, 1.0f);
  CHECK_FALSE(
    psl::PackCoveredRows(empty.data(), w, h, { { empty.data(), 4 } }, values, mask, first, rows));
  CHECK(rows == 0);
  CHECK(values.empty());
  CHECK(mask.empty());
}
