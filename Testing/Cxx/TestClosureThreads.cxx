// SPDX-License-Identifier: BSD-3-Clause
// The closure solver's threads: the thread count (option, MITRALKIT_THREADS, cores), the shares
// of a loop, the worker pool, the per-node slot lists in element order, and the default valve
// model solved on 1, 2 and 3 threads to the same numbers, bit for bit.
#include "ClosureSolver.h"
#include "ClosureThreads.h"
#include "DeckTestModels.h"
#include "TestHarness.h"

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <vector>

using mitral::ClosureOptions;
using mitral::ClosureResult;
using mitral::ClosureState;
using mitral::Point3;
using namespace mitral::closure;

namespace
{
void TestThreadCount()
{
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CHECK(ClosureThreadCount(3) == 3);
  unsetenv("MITRALKIT_THREADS");
  CHECK(ClosureThreadCount(0) == cores);
  setenv("MITRALKIT_THREADS", "1", 1);
  CHECK(ClosureThreadCount(0) == 1);
  CHECK(ClosureThreadCount(5) == 5); // the option wins over the environment
  setenv("MITRALKIT_THREADS", "7", 1);
  CHECK(ClosureThreadCount(0) == 7);
  for (const char* bad : { "0", "-2", "two", "3x", "" })
  {
    setenv("MITRALKIT_THREADS", bad, 1);
    CHECK(ClosureThreadCount(0) == cores);
  }
  unsetenv("MITRALKIT_THREADS");
  // One thread per ElementsPerThread membranes at most, never none.
  CHECK(ThreadsForModel(8, 3360) == 3);
  CHECK(ThreadsForModel(2, 3360) == 2);
  CHECK(ThreadsForModel(8, 999) == 1);
  CHECK(ThreadsForModel(1, 100000) == 1);
}

void TestShares()
{
  for (int count : { 0, 1, 7, 3360 })
  {
    for (int workers : { 1, 2, 3, 16 })
    {
      int covered = 0, previous = 0;
      for (int w = 0; w < workers; ++w)
      {
        int begin = 0, end = 0;
        ShareOf(count, w, workers, begin, end);
        CHECK(begin == previous);
        CHECK(end >= begin);
        CHECK(end - begin <= count / workers + 1);
        covered += end - begin;
        previous = end;
      }
      CHECK(covered == count);
      CHECK(previous == count);
    }
  }
}

void TestPool()
{
  for (int threads : { 1, 2, 4 })
  {
    WorkerPool pool(threads);
    CHECK(pool.Size() == threads);
    std::vector<int> hits(threads, 0);
    std::atomic<int> calls{ 0 };
    for (int round = 0; round < 200; ++round)
    {
      pool.Run(
        [&](int worker)
        {
          ++hits[worker];
          ++calls;
        });
    }
    CHECK(calls.load() == 200 * threads);
    for (int h : hits)
    {
      CHECK(h == 200); // every worker once a round
    }
    // A sum over shares, written per worker and reduced in worker order.
    std::vector<double> partial(threads, 0.0);
    pool.Run(
      [&](int worker)
      {
        int begin = 0, end = 0;
        ShareOf(1000, worker, threads, begin, end);
        for (int i = begin; i < end; ++i)
        {
          partial[worker] += i;
        }
      });
    double sum = 0.0;
    for (double p : partial)
    {
      sum += p;
    }
    CHECK(sum == 999.0 * 1000.0 / 2.0);
  }
}

void TestNodeSlots()
{
  // Triangles (0 1 2), (2 1 3), (3 4 2) on 5 nodes: node 2 is in all three.
  const int corners[3][3] = { { 0, 1, 2 }, { 2, 1, 3 }, { 3, 4, 2 } };
  NodeSlots slots;
  slots.Build(5, 3, 3, [&](int e, int k) { return corners[e][k]; });
  CHECK(slots.Start.size() == 6);
  CHECK(slots.Start[5] == 9);
  const std::vector<int> two(slots.Slot.begin() + slots.Start[2],
                             slots.Slot.begin() + slots.Start[3]);
  CHECK((two == std::vector<int>{ 2, 3, 8 })); // ascending: the serial loop's order
  const std::vector<int> one(slots.Slot.begin() + slots.Start[1],
                             slots.Slot.begin() + slots.Start[2]);
  CHECK((one == std::vector<int>{ 1, 4 }));
  CHECK(slots.Start[4] - slots.Start[3] == 2);
  CHECK(slots.Start[1] - slots.Start[0] == 1);
}

bool Same(const std::vector<Point3>& a, const std::vector<Point3>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (!(a[i].x() == b[i].x() && a[i].y() == b[i].y() && a[i].z() == b[i].z()))
    {
      return false;
    }
  }
  return true;
}

void TestSameResultOnAnyThreadCount()
{
  const mitral::FEModel model = mitraltest::ValveLike(true); // sutured: prescribed motions, then contact
  ClosureOptions options;
  options.LoadSteps = 6;
  std::vector<ClosureResult> results;
  for (int threads : { 1, 2, 3 })
  {
    options.Threads = threads;
    results.push_back(mitral::SolveClosure(model, options));
    std::cout << threads << " thread(s): " << results.back().Iterations << " iterations, "
              << results.back().SolveTime << " s, "
              << (results.back().Converged ? "converged" : "NOT converged") << "\n";
  }
  const ClosureResult& one = results.front();
  CHECK(one.Converged);
  CHECK(one.States.size() == 7);
  for (std::size_t k = 1; k < results.size(); ++k)
  {
    const ClosureResult& r = results[k];
    CHECK(r.Converged == one.Converged);
    CHECK(r.Iterations == one.Iterations);
    CHECK(r.ResidualNorm == one.ResidualNorm);
    CHECK(r.States.size() == one.States.size());
    for (std::size_t s = 0; s < r.States.size() && s < one.States.size(); ++s)
    {
      const ClosureState& a = one.States[s];
      const ClosureState& b = r.States[s];
      CHECK(a.Iterations == b.Iterations);
      CHECK(Same(a.Displacement, b.Displacement));
      CHECK(Same(a.ContactForce, b.ContactForce));
      CHECK(a.MembraneStress == b.MembraneStress);
      CHECK(a.MembraneStrain == b.MembraneStrain);
      CHECK(a.ChordForce == b.ChordForce);
    }
  }
}
}

int main()
{
  TestThreadCount();
  TestShares();
  TestPool();
  TestNodeSlots();
  TestSameResultOnAnyThreadCount();
  return mitraltest::Finish("TestClosureThreads");
}
