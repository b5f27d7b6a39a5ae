// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file fuzz_tile_decoder.cxx
 * @brief libFuzzer target for psl::DecodeTile (RenderPasses/Core/psl_tile_codec.h).
 *
 * Build and run (clang):
 *
 *     clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -IRenderPasses/Core \
 *       Testing/Fuzz/fuzz_tile_decoder.cxx RenderPasses/Core/psl_tile_codec.cxx -llz4 -o fuzz_tile
 *     ./fuzz_tile -max_total_time=120 corpus/
 *
 * Seed corpus and replay without libFuzzer (any compiler):
 *
 *     g++ -std=c++17 -DPSL_FUZZ_STANDALONE -IRenderPasses/Core Testing/Fuzz/fuzz_tile_decoder.cxx \
 *       RenderPasses/Core/psl_tile_codec.cxx -llz4 -o fuzz_tile_replay
 *     ./fuzz_tile_replay --write-seeds corpus/   # writes a few valid encoded tiles
 *     ./fuzz_tile_replay crash-file ...          # replays inputs
 *
 * The first input byte selects how the rest is used, so that the fuzzer gets past the checksum:
 *  - mode 0: the bytes are a message, decoded as is;
 *  - mode 1: the bytes are a message whose checksum field is recomputed first (exercises the size
 *    checks, LZ4_decompress_safe and the payload parser on arbitrary compressed bytes);
 *  - mode 2: 24 bytes of header fields then a raw payload, wrapped by WrapTilePayload() in a valid
 *    LZ4 block and checksum (exercises the mask-run and value parser directly).
 * Every successful decode is checked for consistency and re-encoded and decoded again, which must
 * reproduce it bit for bit; a violation aborts. Limits are tightened (8 MiB) to keep runs fast.
 */
#include "psl_tile_codec.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {
psl::TileLimits FuzzLimits()
{
  psl::TileLimits limits;
  limits.MaxDecodedBytes = 8u << 20;
  limits.MaxPayloadBytes = 8u << 20;
  return limits;
}

std::uint32_t Get32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

void Put32(std::uint8_t* p, std::uint32_t v)
{
  for (int k = 0; k < 4; ++k)
  {
    p[k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
}

[[noreturn]] void Fail(const char* what)
{
  std::fprintf(stderr, "fuzz_tile_decoder: invariant violated: %s\n", what);
  std::abort();
}

void CheckDecode(const std::uint8_t* data, std::size_t size)
{
  const psl::TileLimits limits = FuzzLimits();
  psl::TileHeader h;
  std::vector<float> values;
  std::vector<std::uint8_t> mask;
  std::string error;
  const float fill = -7.0f;
  if (!psl::DecodeTile(data, size, h, values, mask, error, fill, limits))
  {
    if (error.empty() || !values.empty() || !mask.empty())
    {
      Fail("failure without an error message or with non-empty outputs");
    }
    return;
  }
  const std::size_t n = static_cast<std::size_t>(h.Width) * static_cast<std::size_t>(h.Height);
  if (!error.empty() || mask.size() != n ||
      values.size() != n * static_cast<std::size_t>(h.Channels))
  {
    Fail("inconsistent output sizes");
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    if (mask[p] > 1)
    {
      Fail("mask value other than 0/1");
    }
  }

  // Re-encode (same byte-shuffle flag) and decode again: must reproduce the tile bit for bit.
  psl::TileEncodeOptions options;
  options.ByteShuffle = (data[6] & psl::TileFlagByteShuffle) != 0;
  options.Limits = limits;
  std::vector<std::uint8_t> again;
  if (!psl::EncodeTile(h, values.data(), mask.data(), again, error, options))
  {
    Fail(("re-encoding a decoded tile failed: " + error).c_str());
  }
  psl::TileHeader h2;
  std::vector<float> values2;
  std::vector<std::uint8_t> mask2;
  if (!psl::DecodeTile(again.data(), again.size(), h2, values2, mask2, error, fill, limits))
  {
    Fail(("decoding a re-encoded tile failed: " + error).c_str());
  }
  if (h2.X0 != h.X0 || h2.Y0 != h.Y0 || h2.Width != h.Width || h2.Height != h.Height ||
      h2.Channels != h.Channels || mask2 != mask ||
      (!values.empty() &&
        std::memcmp(values2.data(), values.data(), values.size() * sizeof(float)) != 0))
  {
    Fail("re-encoded tile differs");
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    psl::TileHeader h;
    std::vector<float> v;
    std::vector<std::uint8_t> m;
    std::string e;
    if (psl::DecodeTile(nullptr, 0, h, v, m, e))
    {
      Fail("empty input accepted");
    }
    return 0;
  }
  const int mode = data[0] % 3;
  const std::uint8_t* body = data + 1;
  const std::size_t n = size - 1;
  // Exact-size heap copies, so that ASan sees any read past the end.
  if (mode == 0)
  {
    std::vector<std::uint8_t> msg(body, body + n);
    CheckDecode(msg.data(), msg.size());
  }
  else if (mode == 1)
  {
    std::vector<std::uint8_t> msg(body, body + n);
    if (msg.size() >= psl::TileMessageHeaderSize)
    {
      Put32(msg.data() + 28, 0);
      Put32(msg.data() + 28, psl::Crc32(msg.data(), msg.size()));
    }
    CheckDecode(msg.data(), msg.size());
  }
  else
  {
    if (n < 24)
    {
      return 0;
    }
    // Header fields from the input, kept small so that most inputs pass the size checks.
    psl::TileHeader h;
    h.X0 = static_cast<int>(Get32(body) % 70000);
    h.Y0 = static_cast<int>(Get32(body + 4) % 70000);
    h.Width = static_cast<int>(Get32(body + 8) % 300);
    h.Height = static_cast<int>(Get32(body + 12) % 300);
    h.Channels = static_cast<int>(body[16] % 10); // 0 and 9 are invalid
    const std::uint16_t flags = body[17] < 250 ? (body[17] & 1) : body[17];
    const std::uint32_t covered = Get32(body + 20) % (300u * 300u + 2u);
    std::vector<std::uint8_t> msg = psl::WrapTilePayload(h, covered, flags, body + 24, n - 24);
    if (!msg.empty())
    {
      CheckDecode(msg.data(), msg.size());
    }
  }
  return 0;
}

#ifdef PSL_FUZZ_STANDALONE
namespace {
bool WriteFile(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    return false;
  }
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

/// A few valid tiles: tiny, empty, sparse disc, all covered, RGBA8+depth; each in modes 0 and 1,
/// plus the raw payload of each in mode 2.
int WriteSeeds(const std::string& dir)
{
  int count = 0;
  const int shapes[][3] = { { 1, 1, 1 }, { 0, 0, 1 }, { 5, 3, 2 }, { 40, 20, 3 }, { 64, 8, 4 },
    { 16, 16, 2 } };
  std::uint32_t seed = 12345;
  auto rnd = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  for (const auto& s : shapes)
  {
    for (int shuffle = 0; shuffle < 2; ++shuffle)
    {
      psl::TileHeader h;
      h.X0 = 3;
      h.Y0 = 100;
      h.Width = s[0];
      h.Height = s[1];
      h.Channels = s[2];
      const std::size_t n = static_cast<std::size_t>(h.Width) * h.Height;
      std::vector<float> values(n * h.Channels);
      std::vector<std::uint8_t> mask(n);
      for (int j = 0; j < h.Height; ++j)
      {
        for (int i = 0; i < h.Width; ++i)
        {
          const std::size_t p = static_cast<std::size_t>(j) * h.Width + i;
          const float dx = i - h.Width * 0.5f, dy = j - h.Height * 0.5f;
          mask[p] = (s[0] == 64) ? 1 : (dx * dx + dy * dy < 0.3f * h.Width * h.Width);
          for (int c = 0; c < h.Channels; ++c)
          {
            values[p * h.Channels + c] =
              (s[0] == 16 && c == 0)
                ? psl::PackRGBA8(static_cast<std::uint8_t>(i * 16),
                    static_cast<std::uint8_t>(j * 16), static_cast<std::uint8_t>(rnd()), 255)
                : 0.01f * (i + 2 * j + c) + (rnd() % 3 == 0 ? 0.5f : 0.0f);
          }
        }
      }
      psl::TileEncodeOptions options;
      options.ByteShuffle = shuffle != 0;
      std::vector<std::uint8_t> msg;
      std::string error;
      if (!psl::EncodeTile(h, values.data(), mask.data(), msg, error, options))
      {
        std::fprintf(stderr, "encode failed: %s\n", error.c_str());
        return 1;
      }
      for (std::uint8_t mode = 0; mode < 2; ++mode)
      {
        std::vector<std::uint8_t> seedBytes(1, mode);
        seedBytes.insert(seedBytes.end(), msg.begin(), msg.end());
        if (!WriteFile(dir + "/seed_" + std::to_string(count++), seedBytes))
        {
          std::fprintf(stderr, "cannot write to %s\n", dir.c_str());
          return 1;
        }
      }
      // Mode 2: header fields, then a raw payload laid out as the encoder does (mask runs, then
      // the covered values; their bits are arbitrary here).
      std::vector<std::uint8_t> payload;
      auto putVarint = [&payload](std::uint64_t v) {
        while (v >= 0x80)
        {
          payload.push_back(static_cast<std::uint8_t>(v | 0x80));
          v >>= 7;
        }
        payload.push_back(static_cast<std::uint8_t>(v));
      };
      std::uint32_t covered = 0;
      bool state = false;
      std::uint64_t run = 0;
      for (std::size_t p = 0; p < n; ++p)
      {
        if ((mask[p] != 0) != state)
        {
          putVarint(run);
          run = 0;
          state = !state;
        }
        ++run;
        covered += mask[p] != 0;
      }
      if (n > 0)
      {
        putVarint(run);
      }
      payload.resize(payload.size() + 4u * covered * h.Channels, 0x3f); // values: arbitrary bits
      std::vector<std::uint8_t> fields(1 + 24, 0);
      fields[0] = 2;
      Put32(&fields[1], static_cast<std::uint32_t>(h.X0));
      Put32(&fields[5], static_cast<std::uint32_t>(h.Y0));
      Put32(&fields[9], static_cast<std::uint32_t>(h.Width));
      Put32(&fields[13], static_cast<std::uint32_t>(h.Height));
      fields[17] = static_cast<std::uint8_t>(h.Channels);
      fields[18] = static_cast<std::uint8_t>(shuffle);
      Put32(&fields[21], covered);
      fields.insert(fields.end(), payload.begin(), payload.end());
      if (!WriteFile(dir + "/seed_" + std::to_string(count++), fields))
      {
        return 1;
      }
    }
  }
  std::printf("wrote %d seeds to %s\n", count, dir.c_str());
  return 0;
}
}

int main(int argc, char** argv)
{
  if (argc == 3 && std::string(argv[1]) == "--write-seeds")
  {
    return WriteSeeds(argv[2]);
  }
  for (int a = 1; a < argc; ++a)
  {
    FILE* f = std::fopen(argv[a], "rb");
    if (!f)
    {
      std::fprintf(stderr, "cannot open %s\n", argv[a]);
      return 1;
    }
    std::vector<std::uint8_t> bytes;
    std::uint8_t buf[65536];
    std::size_t got;
    while ((got = std::fread(buf, 1, sizeof(buf), f)) > 0)
    {
      bytes.insert(bytes.end(), buf, buf + got);
    }
    std::fclose(f);
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    std::printf("%s: ok (%zu bytes)\n", argv[a], bytes.size());
  }
  return 0;
}
#endif
