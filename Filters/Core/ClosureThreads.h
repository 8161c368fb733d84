// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosureThreads.h
 * @brief The closure solver's threads: how many (ClosureOptions::Threads, else the environment
 * variable MITRALKIT_THREADS, else every core), a small pool that runs one task on all of them
 * at once, and the gather that sums the per-element force contributions into each node in a
 * fixed order, so that a solve gives the same numbers, to the last bit, whatever the thread
 * count.
 */
#ifndef MitralKit_ClosureThreads_h
#define MitralKit_ClosureThreads_h

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mitral::closure
{
/// Threads to use: @p requested when positive, else MITRALKIT_THREADS when it is a positive
/// integer, else std::thread::hardware_concurrency() (at least 1).
int ClosureThreadCount(int requested);

/// Threads for a model of @p elements membrane triangles: @p threads, but one per
/// ElementsPerThread elements at most (below that the hand-over costs more than it saves).
constexpr int ElementsPerThread = 1000;
int ThreadsForModel(int threads, int elements);

/// [begin, end) of worker @p worker's share of @p count items among @p workers.
inline void ShareOf(int count, int worker, int workers, int& begin, int& end)
{
  begin = static_cast<int>(static_cast<long long>(count) * worker / workers);
  end = static_cast<int>(static_cast<long long>(count) * (worker + 1) / workers);
}

/// A fixed set of threads that run one task together: Run(task) calls task(w) for every worker
/// w in [0, Size()), the calling thread being worker 0, and returns when all have returned.
/// Workers wait by spinning briefly, then on a condition variable.
class WorkerPool
{
public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int Size() const { return static_cast<int>(this->Threads.size()) + 1; }
  void Run(const std::function<void(int)>& task);

private:
  void Loop(int worker);

  std::vector<std::thread> Threads;
  std::mutex Mutex;
  std::condition_variable Wake;
  std::condition_variable Done;
  const std::function<void(int)>* Task = nullptr;
  std::atomic<int> Generation{ 0 };
  std::atomic<int> Pending{ 0 };
  bool Stop = false;
};

/// Per node, the slots (element contributions) that add to it, in the order a serial loop over
/// the elements would add them: a CSR list built from each element's corner nodes.
struct NodeSlots
{
  std::vector<int> Start; ///< per node + 1
  std::vector<int> Slot;  ///< element × corners + corner, ascending per node

  /// @p corners nodes per element, @p node(e, k) the k-th of element e (@p elements of them),
  /// on @p nodeCount nodes.
  template <class NodeOf>
  void Build(int nodeCount, int elements, int corners, NodeOf node)
  {
    this->Start.assign(nodeCount + 1, 0);
    for (int e = 0; e < elements; ++e)
    {
      for (int k = 0; k < corners; ++k)
      {
        ++this->Start[node(e, k) + 1];
      }
    }
    for (int i = 0; i < nodeCount; ++i)
    {
      this->Start[i + 1] += this->Start[i];
    }
    this->Slot.resize(this->Start[nodeCount]);
    std::vector<int> fill(this->Start.begin(), this->Start.end() - 1);
    for (int e = 0; e < elements; ++e)
    {
      for (int k = 0; k < corners; ++k)
      {
        this->Slot[fill[node(e, k)]++] = e * corners + k;
      }
    }
  }
};
} // namespace mitral::closure

#endif
