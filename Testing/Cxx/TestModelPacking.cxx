// SPDX-License-Identifier: BSD-3-Clause
// The byte form in which deck pieces travel between ranks: an exact round trip of every field,
// truncated or foreign buffers refused, and the union of pieces writing the same deck as the whole.
#include "AbaqusDeck.h"
#include "DeckTestModels.h"
#include "ModelPacking.h"
#include "TestHarness.h"

#include <sstream>

using namespace mitral;

namespace
{
std::string DeckText(const FEModel& model)
{
  std::ostringstream out;
  std::string error;
  const bool written = WriteDeck(model, DeckOptions(), out, &error);
  CHECK(written);
  if (!written)
  {
    std::cerr << error << "\n";
  }
  return out.str();
}

void TestRoundTrip()
{
  FEModel model = mitraltest::TinyValve();
  model.SutureDisplacement.assign(model.Nodes.size(), Point3(0.1, -0.2, 0.3));
  model.HasLandmarks = true;
  model.Landmarks.CommissureAngles = { { 77.0, 283.0 } };
  model.Landmarks.AnteriorArcDegrees = 154.0;
  model.Landmarks.Frame.Origin = Point3(1.0, 2.0, 3.0);
  model.Landmarks.FallbackReason = "flat heights";
  const std::vector<char> bytes = PackModel(model);
  FEModel back;
  CHECK(UnpackModel(bytes.data(), bytes.size(), back));
  CHECK(back.Nodes == model.Nodes);
  CHECK(back.Kinds == model.Kinds);
  CHECK(back.Offsets == model.Offsets);
  CHECK(back.Connectivity == model.Connectivity);
  CHECK(back.NodeSets == model.NodeSets);
  CHECK(back.ElementSets == model.ElementSets);
  CHECK(back.FiberDirection == model.FiberDirection);
  CHECK(back.SutureDisplacement == model.SutureDisplacement);
  CHECK(back.HasLandmarks);
  CHECK_NEAR(back.Landmarks.CommissureAngles[1], 283.0, 0.0);
  CHECK_NEAR(back.Landmarks.AnteriorArcDegrees, 154.0, 0.0);
  CHECK((back.Landmarks.Frame.Origin - Point3(1.0, 2.0, 3.0)).norm() == 0.0);
  CHECK(back.Landmarks.FallbackReason == "flat heights");
  back.SutureDisplacement.clear(); // (a suture motion needs cut-edge sets to be written)
  model.SutureDisplacement.clear();
  CHECK(DeckText(back) == DeckText(model));

  // Truncated, padded or foreign bytes are refused.
  FEModel bad;
  CHECK(!UnpackModel(bytes.data(), bytes.size() - 1, bad));
  std::vector<char> longer = bytes;
  longer.push_back(0);
  CHECK(!UnpackModel(longer.data(), longer.size(), bad));
  std::vector<char> foreign = bytes;
  foreign[0] ^= 0x5a;
  CHECK(!UnpackModel(foreign.data(), foreign.size(), bad));
  CHECK(!UnpackModel(nullptr, 0, bad));
}

void TestAppend()
{
  // An empty piece (a rank without data) changes nothing; two pieces give both meshes.
  const FEModel whole = mitraltest::TinyValve();
  FEModel merged;
  AppendModel(merged, FEModel());
  AppendModel(merged, whole);
  AppendModel(merged, FEModel());
  CHECK(DeckText(merged) == DeckText(whole));

  FEModel twice = whole;
  AppendModel(twice, whole);
  CHECK(twice.GetNumberOfNodes() == 2 * whole.GetNumberOfNodes());
  CHECK(twice.GetNumberOfElements() == 2 * whole.GetNumberOfElements());
  CHECK(twice.NodeSets.size() == whole.NodeSets.size());
  for (std::size_t s = 0; s < whole.NodeSets.size(); ++s)
  {
    CHECK(twice.NodeSets[s].second.size() == 2 * whole.NodeSets[s].second.size());
    CHECK(twice.NodeSets[s].second.back() ==
          whole.NodeSets[s].second.back() + whole.GetNumberOfNodes());
  }
  const int last = twice.GetNumberOfElements() - 1;
  CHECK(twice.Connectivity[static_cast<std::size_t>(twice.Offsets[static_cast<std::size_t>(last)])] ==
        whole.Connectivity[static_cast<std::size_t>(whole.Offsets[static_cast<std::size_t>(last - whole.GetNumberOfElements())])] +
          whole.GetNumberOfNodes());
  CHECK(twice.FiberDirection.size() == twice.Kinds.size());
  // Suture motion on one piece only: the other's nodes get zeros.
  FEModel sutured = whole;
  sutured.SutureDisplacement.assign(sutured.Nodes.size(), Point3(1.0, 0.0, 0.0));
  FEModel mixed = whole;
  AppendModel(mixed, sutured);
  CHECK(mixed.SutureDisplacement.size() == mixed.Nodes.size());
  CHECK(mixed.SutureDisplacement.front().norm() == 0.0);
  CHECK(mixed.SutureDisplacement.back().x() == 1.0);
}
}

int main()
{
  TestRoundTrip();
  TestAppend();
  return mitraltest::Finish("TestModelPacking");
}
