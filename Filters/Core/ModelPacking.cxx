// SPDX-License-Identifier: BSD-3-Clause
#include "ModelPacking.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace mitral
{
namespace
{
class Writer
{
public:
  template <typename T>
  void Value(const T& value)
  {
    static_assert(std::is_trivially_copyable<T>::value, "raw copy");
    const char* bytes = reinterpret_cast<const char*>(&value);
    this->Bytes.insert(this->Bytes.end(), bytes, bytes + sizeof(T));
  }
  template <typename T>
  void Array(const std::vector<T>& values)
  {
    this->Value(static_cast<std::uint64_t>(values.size()));
    const char* bytes = reinterpret_cast<const char*>(values.data());
    this->Bytes.insert(this->Bytes.end(), bytes, bytes + values.size() * sizeof(T));
  }
  void Points(const std::vector<Point3>& points)
  {
    std::vector<double> flat;
    flat.reserve(3 * points.size());
    for (const Point3& p : points)
    {
      flat.insert(flat.end(), { p.x(), p.y(), p.z() });
    }
    this->Array(flat);
  }
  void Text(const std::string& text)
  {
    this->Array(std::vector<char>(text.begin(), text.end()));
  }
  void Sets(const std::vector<NamedIdSet>& sets)
  {
    this->Value(static_cast<std::uint64_t>(sets.size()));
    for (const NamedIdSet& set : sets)
    {
      this->Text(set.first);
      this->Array(set.second);
    }
  }
  std::vector<char> Bytes;
};

class Reader
{
public:
  Reader(const char* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template <typename T>
  bool Value(T& value)
  {
    if (this->Size - this->At < sizeof(T))
    {
      return false;
    }
    std::memcpy(&value, this->Data + this->At, sizeof(T));
    this->At += sizeof(T);
    return true;
  }
  template <typename T>
  bool Array(std::vector<T>& values)
  {
    std::uint64_t count = 0;
    if (!this->Value(count) || count > (this->Size - this->At) / sizeof(T))
    {
      return false;
    }
    values.resize(static_cast<std::size_t>(count));
    std::memcpy(values.data(), this->Data + this->At, values.size() * sizeof(T));
    this->At += values.size() * sizeof(T);
    return true;
  }
  bool Points(std::vector<Point3>& points)
  {
    std::vector<double> flat;
    if (!this->Array(flat) || flat.size() % 3 != 0)
    {
      return false;
    }
    points.resize(flat.size() / 3);
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      points[i] = Point3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    }
    return true;
  }
  bool Text(std::string& text)
  {
    std::vector<char> chars;
    if (!this->Array(chars))
    {
      return false;
    }
    text.assign(chars.begin(), chars.end());
    return true;
  }
  bool Sets(std::vector<NamedIdSet>& sets)
  {
    std::uint64_t count = 0;
    if (!this->Value(count) || count > this->Size)
    {
      return false;
    }
    sets.resize(static_cast<std::size_t>(count));
    for (NamedIdSet& set : sets)
    {
      if (!this->Text(set.first) || !this->Array(set.second))
      {
        return false;
      }
    }
    return true;
  }
  bool AtEnd() const { return this->At == this->Size; }

private:
  const char* Data;
  std::size_t Size;
  std::size_t At = 0;
};

constexpr std::uint32_t PackingMagic = 0x4d4b4d33; // "MKM3"

std::vector<int> KindCodes(const std::vector<ElementKind>& kinds)
{
  std::vector<int> codes(kinds.size());
  for (std::size_t e = 0; e < kinds.size(); ++e)
  {
    codes[e] = static_cast<int>(kinds[e]);
  }
  return codes;
}

void MergeSets(std::vector<NamedIdSet>& into, const std::vector<NamedIdSet>& from, int shift)
{
  for (const NamedIdSet& set : from)
  {
    std::vector<int>* target = nullptr;
    for (NamedIdSet& existing : into)
    {
      target = existing.first == set.first ? &existing.second : target;
    }
    if (!target)
    {
      into.push_back({ set.first, {} });
      target = &into.back().second;
    }
    for (int id : set.second)
    {
      target->push_back(id + shift);
    }
  }
}

/// @p values (per item, possibly empty) extended to @p count items, zeros where missing.
void AppendPadded(std::vector<Point3>& into,
                  std::size_t intoCount,
                  const std::vector<Point3>& from,
                  std::size_t fromCount)
{
  if (into.empty() && from.empty())
  {
    return;
  }
  into.resize(intoCount, Point3::Zero());
  if (from.empty())
  {
    into.resize(intoCount + fromCount, Point3::Zero());
  }
  else
  {
    into.insert(into.end(), from.begin(), from.end());
  }
}
}

std::vector<char> PackModel(const FEModel& model)
{
  Writer out;
  out.Value(PackingMagic);
  out.Points(model.Nodes);
  out.Array(KindCodes(model.Kinds));
  out.Array(model.Offsets);
  out.Array(model.Connectivity);
  out.Sets(model.NodeSets);
  out.Sets(model.ElementSets);
  out.Points(model.FiberDirection);
  out.Points(model.CrossFiberDirection);
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    out.Points(model.*kind.Field);
  }
  out.Array(std::vector<double>{ model.NeochordModulus, model.NeochordDiameter });
  const ValveLandmarks& l = model.Landmarks;
  out.Value(static_cast<std::uint8_t>(model.HasLandmarks));
  out.Points({ l.Frame.Origin, l.Frame.Axes.row(0).transpose(), l.Frame.Axes.row(1).transpose(),
               l.Frame.Axes.row(2).transpose(), l.CommissurePoints[0], l.CommissurePoints[1],
               l.AnteriorMidpoint });
  out.Array(std::vector<double>{ l.CommissureAngles[0], l.CommissureAngles[1], l.AnteriorArcDegrees });
  out.Value(static_cast<std::uint8_t>(l.CommissuresDetected));
  out.Value(static_cast<std::uint8_t>(l.AnteriorLooksShorter));
  out.Text(l.FallbackReason);
  return out.Bytes;
}

bool UnpackModel(const char* data, std::size_t size, FEModel& model)
{
  Reader in(data, size);
  std::uint32_t magic = 0;
  std::vector<int> kinds;
  std::vector<Point3> frame;
  std::vector<double> angles, neochord;
  std::uint8_t hasLandmarks = 0, detected = 0, shorter = 0;
  model = FEModel();
  if (!in.Value(magic) || magic != PackingMagic || !in.Points(model.Nodes) || !in.Array(kinds) ||
      !in.Array(model.Offsets) || !in.Array(model.Connectivity) || !in.Sets(model.NodeSets) ||
      !in.Sets(model.ElementSets) || !in.Points(model.FiberDirection) ||
      !in.Points(model.CrossFiberDirection) ||
      !std::all_of(RepairMotionKinds().begin(),
                   RepairMotionKinds().end(),
                   [&](const RepairMotionKind& kind) { return in.Points(model.*kind.Field); }) ||
      !in.Array(neochord) || neochord.size() != 2 || !in.Value(hasLandmarks) || !in.Points(frame) ||
      frame.size() != 7 || !in.Array(angles) || angles.size() != 3 || !in.Value(detected) ||
      !in.Value(shorter) || !in.Text(model.Landmarks.FallbackReason) || !in.AtEnd())
  {
    return false;
  }
  model.NeochordModulus = neochord[0];
  model.NeochordDiameter = neochord[1];
  model.Kinds.resize(kinds.size());
  for (std::size_t e = 0; e < kinds.size(); ++e)
  {
    if (kinds[e] < 0 || kinds[e] > static_cast<int>(ElementKind::Truss))
    {
      return false;
    }
    model.Kinds[e] = static_cast<ElementKind>(kinds[e]);
  }
  if (!model.Kinds.empty() && model.Offsets.size() != model.Kinds.size() + 1)
  {
    return false;
  }
  ValveLandmarks& l = model.Landmarks;
  l.Frame.Origin = frame[0];
  for (int r = 0; r < 3; ++r)
  {
    l.Frame.Axes.row(r) = frame[static_cast<std::size_t>(r) + 1].transpose();
  }
  l.CommissurePoints = { { frame[4], frame[5] } };
  l.AnteriorMidpoint = frame[6];
  l.CommissureAngles = { { angles[0], angles[1] } };
  l.AnteriorArcDegrees = angles[2];
  l.CommissuresDetected = detected != 0;
  l.AnteriorLooksShorter = shorter != 0;
  model.HasLandmarks = hasLandmarks != 0;
  return true;
}

void AppendModel(FEModel& model, const FEModel& piece)
{
  const int nodeShift = model.GetNumberOfNodes();
  const int elementShift = model.GetNumberOfElements();
  const std::size_t nodes = model.Nodes.size(), elements = model.Kinds.size();
  model.Nodes.insert(model.Nodes.end(), piece.Nodes.begin(), piece.Nodes.end());
  if (model.Offsets.empty())
  {
    model.Offsets.push_back(0);
  }
  const int connectivityShift = static_cast<int>(model.Connectivity.size());
  for (std::size_t e = 0; e < piece.Kinds.size(); ++e)
  {
    model.Kinds.push_back(piece.Kinds[e]);
    model.Offsets.push_back(piece.Offsets[e + 1] + connectivityShift);
  }
  for (int id : piece.Connectivity)
  {
    model.Connectivity.push_back(id + nodeShift);
  }
  MergeSets(model.NodeSets, piece.NodeSets, nodeShift);
  MergeSets(model.ElementSets, piece.ElementSets, elementShift);
  AppendPadded(model.FiberDirection, elements, piece.FiberDirection, piece.Kinds.size());
  AppendPadded(model.CrossFiberDirection, elements, piece.CrossFiberDirection, piece.Kinds.size());
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    AppendPadded(model.*kind.Field, nodes, piece.*kind.Field, piece.Nodes.size());
  }
  if (model.NeochordModulus <= 0.0)
  {
    model.NeochordModulus = piece.NeochordModulus;
    model.NeochordDiameter = piece.NeochordDiameter;
  }
  if (!model.HasLandmarks && piece.HasLandmarks)
  {
    model.Landmarks = piece.Landmarks;
    model.HasLandmarks = true;
  }
}
}
