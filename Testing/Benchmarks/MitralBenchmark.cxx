// SPDX-License-Identifier: BSD-3-Clause
// Times MitralKit's filters and writer on one leaflet size, prints one table row per step.
//
//   MitralBenchmark CLOUD.csv AROUND DOWN OUT_DIR [REPEATS]
//   MitralBenchmark CLOUD.csv interactive [REPEATS]
//   MitralBenchmark CLOUD.csv closure [MAX_TRIANGLES] [REPEATS] [MIN_TRIANGLES]
//
// Rows: step, output cells, median seconds, seconds per million output cells, MB/s (writer);
// the last line is the process's peak resident memory and the size of the final mesh, so that a
// driver running one size per process can compare them (scripts/benchmark.sh). The closure
// mode closes the valve (leaflet, chordae, ValveClosure at its defaults) at the default
// resolution and at refinements up to MAX_TRIANGLES (default 54 000; from MIN_TRIANGLES, default
// 0, to time one large size alone) and prints, per size,
// nodes, triangles, iterations, the solve's time, its time per node and per node-iteration.
#include "vtkAbaqusWriter.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"
#include "vtkValveClosure.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> ReadCloud(const std::string& path)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line))
  {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double x[3];
    if (fields >> x[0] >> x[1] >> x[2])
    {
      points->InsertNextPoint(x);
    }
  }
  cloud->SetPoints(points);
  return cloud;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Runs @p step @p repeats times (each after @p touch marks the filter modified) and returns the
/// median wall-clock seconds.
double Time(int repeats, const std::function<void()>& touch, const std::function<void()>& step)
{
  std::vector<double> seconds;
  for (int k = 0; k < repeats; ++k)
  {
    touch();
    const auto start = std::chrono::steady_clock::now();
    step();
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return Median(seconds);
}

void Row(const char* step, vtkIdType cells, double seconds, double megabytes = 0.0)
{
  std::printf("| %-22s | %10lld | %10.4f | %10.4f | %9s |\n",
              step,
              static_cast<long long>(cells),
              seconds,
              cells ? seconds / (static_cast<double>(cells) * 1e-6) : 0.0,
              megabytes > 0.0 ? std::to_string(static_cast<int>(megabytes / seconds)).c_str() : "");
}

/// A P2 box 8 mm wide over the node column at θ = 180°, from beyond the annulus to beyond the
/// free edge (node (j, i) is j * rows + i).
void SetP2Box(vtkResectionClip* clip,
              vtkUnstructuredGrid* leaflet,
              int around,
              int down,
              double shift)
{
  const double* a = leaflet->GetPoint(static_cast<vtkIdType>(around / 2) * down);
  double annulus[3] = { a[0], a[1], a[2] };
  const double* f = leaflet->GetPoint(static_cast<vtkIdType>(around / 2) * down + down - 1);
  clip->SetBoxCenter(0.5 * (annulus[0] + f[0]), shift, 0.5 * (annulus[2] + f[2]));
  clip->SetBoxSize(std::fabs(annulus[0] - f[0]) + 10.0, 8.0, std::fabs(annulus[2] - f[2]) + 10.0);
}

long PeakResidentKilobytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

double MeshMegabytes(vtkUnstructuredGrid* mesh)
{
  return static_cast<double>(mesh->GetActualMemorySize()) / 1024.0;
}

double TableValue(vtkDataObject* data, const char* measure)
{
  auto* table = vtkTable::SafeDownCast(data);
  auto* names = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Measure")) : nullptr;
  auto* values = table ? vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value")) : nullptr;
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    if (names->GetValue(r) == measure)
    {
      return values->GetValue(r);
    }
  }
  return 0.0;
}

/// ValveClosure at its defaults on the leaflet at the default resolution and finer ones (the
/// rows' and columns' counts grown alike), from @p minimumTriangles up to @p maximumTriangles
/// leaflet triangles.
int BenchmarkClosure(vtkPolyData* cloud, int maximumTriangles, int repeats, int minimumTriangles)
{
  const int sizes[][2] = { { 120, 15 }, { 170, 21 }, { 240, 30 }, { 340, 42 }, { 480, 57 } };
  std::printf("| leaflet | triangles | nodes | mmHg | iterations | ValveClosure s | solve s | "
              "solve ms / node | solve us / node-iteration | CPU s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  // The closure measures of each mesh (the figures a faster solver must leave unchanged), as a
  // second table after the first.
  std::string measures = "\n| triangles | coaptation mm2 | orifice mm2 | P2 prolapse mm | highest "
                         "prolapse mm | tenting mm3 | residual |\n|---|---|---|---|---|---|---|\n";
  for (const auto& size : sizes)
  {
    const int triangles = 2 * size[0] * (size[1] - 1);
    if (triangles > maximumTriangles)
    {
      break;
    }
    if (triangles < minimumTriangles)
    {
      continue;
    }
    vtkNew<vtkPointCloudToLeaflet> leaflet;
    leaflet->SetInputData(cloud);
    leaflet->SetCircumferentialResolution(size[0]);
    leaflet->SetRadialResolution(size[1]);
    vtkNew<vtkChordaeGenerator> chordae;
    chordae->SetInputConnection(leaflet->GetOutputPort());
    chordae->Update();
    vtkNew<vtkValveClosure> closure;
    closure->SetInputConnection(chordae->GetOutputPort());
    std::vector<double> solves;
    const std::clock_t cpuStart = std::clock();
    const double seconds = Time(
      repeats,
      [&] { closure->Modified(); },
      [&]
      {
        closure->Update();
        solves.push_back(TableValue(closure->GetOutputDataObject(1), "SolveTime"));
      });
    const double cpu =
      static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC / static_cast<double>(repeats);
    const double solve = Median(solves);
    const double nodes = static_cast<double>(chordae->GetOutput()->GetNumberOfPoints());
    const double iterations = TableValue(closure->GetOutputDataObject(1), "Iterations");
    std::printf("| %d x %d | %d | %.0f | %.0f | %.0f | %.2f | %.2f | %.3f | %.3f | %.2f |\n",
                size[0],
                size[1],
                triangles,
                nodes,
                TableValue(closure->GetOutputDataObject(1), "PressureReached"),
                iterations,
                seconds,
                solve,
                1e3 * solve / nodes,
                1e6 * solve / (nodes * std::max(iterations, 1.0)),
                cpu);
    std::fflush(stdout);
    vtkDataObject* table = closure->GetOutputDataObject(1);
    double highest = 0.0;
    for (const char* segment : { "A1", "A2", "A3", "P1", "P2", "P3" })
    {
      highest = std::max(highest, TableValue(table, ("ProlapseHeight" + std::string(segment)).c_str()));
    }
    char row[256];
    std::snprintf(row,
                  sizeof row,
                  "| %d | %.4f | %.4f | %.4f | %.4f | %.3f | %.5f |\n",
                  triangles,
                  TableValue(table, "CoaptationArea"),
                  TableValue(table, "RegurgitantOrificeArea"),
                  TableValue(table, "ProlapseHeightP2"),
                  highest,
                  TableValue(table, "TentingVolume"),
                  TableValue(table, "ResidualNorm"));
    measures += row;
  }
  std::printf("%s", measures.c_str());
  const char* threads = std::getenv("MITRALKIT_THREADS");
  std::printf("\nMITRALKIT_THREADS=%s\n", threads ? threads : "(unset: every core)");
  return 0;
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(
      stderr,
      "usage: %s CLOUD.csv AROUND DOWN OUT_DIR [REPEATS] | CLOUD.csv interactive [REPEATS] | "
      "CLOUD.csv closure [MAX_TRIANGLES] [REPEATS] [MIN_TRIANGLES]\n",
      argv[0]);
    return 2;
  }
  vtkSmartPointer<vtkPolyData> cloud = ReadCloud(argv[1]);
  if (std::string(argv[2]) == "closure")
  {
    return BenchmarkClosure(cloud,
                            argc > 3 ? std::atoi(argv[3]) : 54000,
                            argc > 4 ? std::max(1, std::atoi(argv[4])) : 1,
                            argc > 5 ? std::atoi(argv[5]) : 0);
  }
  const bool interactive = std::string(argv[2]) == "interactive";
  const int around = interactive ? 120 : std::atoi(argv[2]);
  const int down = interactive ? 15 : std::atoi(argv[3]);
  const int repeats =
    interactive ? (argc > 3 ? std::atoi(argv[3]) : 51) : (argc > 5 ? std::atoi(argv[5]) : 3);

  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialResolution(around);
  leaflet->SetRadialResolution(down);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(leaflet->GetOutputPort());
  vtkNew<vtkResectionClip> clip;
  clip->SetInputConnection(leaflet->GetOutputPort());
  vtkNew<vtkChordaeGenerator> repaired;
  repaired->SetInputConnection(clip->GetOutputPort());

  if (interactive)
  {
    // Whole default chain in-process, then a widget move re-executing resection + chordae.
    const double chain = Time(
      repeats,
      [&] { leaflet->Modified(); },
      [&]
      {
        leaflet->Update();
        SetP2Box(clip, leaflet->GetOutput(), around, down, 0.0);
        repaired->Update();
      });
    int move = 0;
    const double drag = Time(
      repeats,
      [&] { SetP2Box(clip, leaflet->GetOutput(), around, down, 0.01 * (++move % 50)); },
      [&] { repaired->Update(); });
    std::printf(
      "| %-40s | %10.2f ms |\n", "default chain (leaflet, resection, chordae)", 1e3 * chain);
    std::printf("| %-40s | %10.2f ms |\n", "widget move: resection + chordae", 1e3 * drag);
    return 0;
  }

  const std::string out = argv[4];
  std::printf(
    "| %-22s | %10s | %10s | %10s | %9s |\n", "step", "cells", "median s", "s / M cells", "MB/s");
  std::printf("|%s|%s|%s|%s|%s|\n",
              std::string(24, '-').c_str(),
              std::string(12, '-').c_str(),
              std::string(12, '-').c_str(),
              std::string(12, '-').c_str(),
              std::string(11, '-').c_str());
  double t = Time(
    repeats, [&] { leaflet->Modified(); }, [&] { leaflet->Update(); });
  Row("PointCloudToLeaflet", leaflet->GetOutput()->GetNumberOfCells(), t);
  t = Time(
    repeats, [&] { chordae->Modified(); }, [&] { chordae->Update(); });
  Row("ChordaeGenerator", chordae->GetOutput()->GetNumberOfCells(), t);
  SetP2Box(clip, leaflet->GetOutput(), around, down, 0.0);
  t = Time(
    repeats, [&] { clip->Modified(); }, [&] { clip->Update(); });
  Row("ResectionClip", clip->GetOutput()->GetNumberOfCells(), t);
  t = Time(
    repeats, [&] { repaired->Modified(); }, [&] { repaired->Update(); });
  Row("ChordaeGenerator (cut)", repaired->GetOutput()->GetNumberOfCells(), t);

  vtkNew<vtkAbaqusWriter> writer;
  writer->SetInputConnection(repaired->GetOutputPort());
  const std::string deck = out + "/benchmark.inp";
  writer->SetFileName(deck.c_str());
  t = Time(
    repeats, [&] { writer->Modified(); }, [&] { writer->Write(); });
  struct stat info
  {
  };
  stat(deck.c_str(), &info);
  const double megabytes = static_cast<double>(info.st_size) / 1e6;
  Row("AbaqusWriter", repaired->GetOutput()->GetNumberOfCells(), t, megabytes);

  // The final mesh for the meshio peer (scripts/benchmark_meshio.py), written untimed.
  vtkNew<vtkXMLUnstructuredGridWriter> vtu;
  vtu->SetInputConnection(repaired->GetOutputPort());
  vtu->SetFileName((out + "/benchmark.vtu").c_str());
  vtu->SetDataModeToBinary();
  vtu->Write();
  std::printf("peak RSS %.1f MB, final mesh %.1f MB in memory, deck %.1f MB\n",
              PeakResidentKilobytes() / 1024.0,
              MeshMegabytes(repaired->GetOutput()),
              megabytes);
  return 0;
}
