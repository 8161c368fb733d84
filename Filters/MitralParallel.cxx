// SPDX-License-Identifier: BSD-3-Clause
#include "MitralParallel.h"

#include "ModelPacking.h"

#include "vtkMultiProcessController.h"

#include <vector>

namespace mitral
{
bool RunsInParallel()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1;
}

bool GatherModelToFirstRank(FEModel& model)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return true;
  }
  const int ranks = controller->GetNumberOfProcesses();
  const bool first = controller->GetLocalProcessId() == 0;
  const std::vector<char> piece = PackModel(model);
  const vtkIdType length = static_cast<vtkIdType>(piece.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(ranks), 0);
  controller->Gather(&length, lengths.data(), 1, 0);
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(ranks), 0);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[static_cast<std::size_t>(r)] = total;
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::vector<char> all(first ? static_cast<std::size_t>(total) : 1);
  controller->GatherV(piece.data(), all.data(), length, lengths.data(), offsets.data(), 0);
  if (!first)
  {
    return false;
  }
  FEModel merged;
  for (int r = 0; r < ranks; ++r)
  {
    FEModel part;
    if (UnpackModel(all.data() + offsets[static_cast<std::size_t>(r)],
                    static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)]), part))
    {
      AppendModel(merged, part);
    }
  }
  model = std::move(merged);
  return true;
}
}
