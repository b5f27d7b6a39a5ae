// SPDX-License-Identifier: BSD-3-Clause
#include "psl_rank_report.h"

#include <cstring>

namespace psl {
namespace {
constexpr std::uint32_t Version = 1;
// upper bounds of the counts a report may hold (a corrupted count must not allocate gigabytes)
constexpr std::uint32_t MaxItems = 1u << 20;
constexpr std::uint32_t MaxText = 1u << 24;

class Writer
{
public:
  std::vector<std::uint8_t> Out;
  void U32(std::uint32_t v)
  {
    for (int k = 0; k < 4; ++k)
    {
      this->Out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
    }
  }
  void I32(int v) { this->U32(static_cast<std::uint32_t>(v)); }
  void F64(double v)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    this->U32(static_cast<std::uint32_t>(bits));
    this->U32(static_cast<std::uint32_t>(bits >> 32));
  }
  void Text(const std::string& s)
  {
    this->U32(static_cast<std::uint32_t>(s.size()));
    this->Out.insert(this->Out.end(), s.begin(), s.end());
  }
  void Map(const std::map<std::string, double>& m)
  {
    this->U32(static_cast<std::uint32_t>(m.size()));
    for (const auto& kv : m)
    {
      this->Text(kv.first);
      this->F64(kv.second);
    }
  }
};

class Reader
{
public:
  Reader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {}
  bool Ok = true;
  std::uint32_t U32()
  {
    if (!this->Need(4))
    {
      return 0;
    }
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
    {
      v |= static_cast<std::uint32_t>(this->Data[this->At + k]) << (8 * k);
    }
    this->At += 4;
    return v;
  }
  int I32() { return static_cast<int>(this->U32()); }
  double F64()
  {
    const std::uint64_t lo = this->U32();
    const std::uint64_t hi = this->U32();
    const std::uint64_t bits = lo | (hi << 32);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  std::uint32_t Count(std::uint32_t max)
  {
    const std::uint32_t n = this->U32();
    this->Ok = this->Ok && n <= max;
    return this->Ok ? n : 0;
  }
  std::string Text()
  {
    const std::uint32_t n = this->Count(MaxText);
    if (!this->Need(n))
    {
      return std::string();
    }
    std::string s(reinterpret_cast<const char*>(this->Data + this->At), n);
    this->At += n;
    return s;
  }
  void Map(std::map<std::string, double>& m)
  {
    for (std::uint32_t k = 0, n = this->Count(MaxItems); k < n && this->Ok; ++k)
    {
      const std::string key = this->Text();
      m[key] = this->F64();
    }
  }
  bool AtEnd() const { return this->At == this->Size; }

private:
  bool Need(std::size_t n)
  {
    this->Ok = this->Ok && this->Size - this->At >= n;
    return this->Ok;
  }
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};
}

void RankReport::AddError(const std::string& what)
{
  this->Error += (this->Error.empty() ? "" : "; ") + what;
}

std::vector<std::uint8_t> RankReport::Serialize() const
{
  Writer w;
  w.Out = { 'P', 'S', 'L', 'R' };
  w.U32(Version);
  w.I32(this->Rank);
  w.I32(this->OwnBegin);
  w.I32(this->OwnEnd);
  w.I32(this->ProjBegin);
  w.I32(this->ProjEnd);
  w.Map(this->CpuTimes);
  w.Map(this->WallTimes);
  w.U32(static_cast<std::uint32_t>(this->Profile.size()));
  for (int v : this->Profile)
  {
    w.I32(v);
  }
  w.F64(this->BrickBytes);
  w.F64(this->VolumeTextureBytes);
  w.F64(this->VolumeHostBytes);
  w.F64(this->PeakRSSBytes);
  w.Text(this->Error);
  w.U32(this->ErrorEverywhere ? 1 : 0);
  w.U32(static_cast<std::uint32_t>(this->Warnings.size()));
  for (const std::string& s : this->Warnings)
  {
    w.Text(s);
  }
  w.I32(this->LICProps);
  w.I32(this->EmptyLICProps);
  return w.Out;
}

bool RankReport::Deserialize(
  const std::uint8_t* data, std::size_t size, RankReport& out, std::string& error)
{
  out = RankReport();
  if (!data || size < 8 || std::memcmp(data, "PSLR", 4) != 0)
  {
    error = "not a rank report";
    return false;
  }
  Reader r(data + 4, size - 4);
  if (r.U32() != Version)
  {
    error = "rank report of an unknown version";
    return false;
  }
  out.Rank = r.I32();
  out.OwnBegin = r.I32();
  out.OwnEnd = r.I32();
  out.ProjBegin = r.I32();
  out.ProjEnd = r.I32();
  r.Map(out.CpuTimes);
  r.Map(out.WallTimes);
  for (std::uint32_t k = 0, n = r.Count(MaxItems); k < n && r.Ok; ++k)
  {
    out.Profile.push_back(r.I32());
  }
  out.BrickBytes = r.F64();
  out.VolumeTextureBytes = r.F64();
  out.VolumeHostBytes = r.F64();
  out.PeakRSSBytes = r.F64();
  out.Error = r.Text();
  out.ErrorEverywhere = r.U32() != 0;
  for (std::uint32_t k = 0, n = r.Count(MaxItems); k < n && r.Ok; ++k)
  {
    out.Warnings.push_back(r.Text());
  }
  out.LICProps = r.I32();
  out.EmptyLICProps = r.I32();
  if (!r.Ok || !r.AtEnd())
  {
    error = "truncated or corrupted rank report";
    out = RankReport();
    return false;
  }
  return true;
}

}
