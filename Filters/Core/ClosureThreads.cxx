// SPDX-License-Identifier: BSD-3-Clause
// The closure solver's thread count and worker pool.
#include "ClosureThreads.h"

#include <algorithm>
#include <cstdlib>

namespace mitral::closure
{
namespace
{
/// Polls of a waiting thread before it sleeps on the condition variable (a few
/// microseconds: an iteration of a valve model takes a millisecond or less).
constexpr int SpinPolls = 1000;
}

int ClosureThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  if (const char* text = std::getenv("MITRALKIT_THREADS"))
  {
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && value > 0)
    {
      return static_cast<int>(std::min(value, 1024L));
    }
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int ThreadsForModel(int threads, int elements)
{
  return std::max(1, std::min(threads, elements / ElementsPerThread));
}

WorkerPool::WorkerPool(int threads)
{
  for (int w = 1; w < threads; ++w)
  {
    this->Threads.emplace_back([this, w] { this->Loop(w); });
  }
}

WorkerPool::~WorkerPool()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Stop = true;
    this->Generation.fetch_add(1);
  }
  this->Wake.notify_all();
  for (std::thread& thread : this->Threads)
  {
    thread.join();
  }
}

void WorkerPool::Run(const std::function<void(int)>& task)
{
  if (this->Threads.empty())
  {
    task(0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Task = &task;
    this->Pending.store(static_cast<int>(this->Threads.size()));
    this->Generation.fetch_add(1);
  }
  this->Wake.notify_all();
  task(0);
  for (int poll = 0; poll < SpinPolls && this->Pending.load() != 0; ++poll)
  {
    std::this_thread::yield();
  }
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Done.wait(lock, [this] { return this->Pending.load() == 0; });
}

void WorkerPool::Loop(int worker)
{
  int seen = 0;
  for (;;)
  {
    for (int poll = 0; poll < SpinPolls && this->Generation.load() == seen; ++poll)
    {
      std::this_thread::yield();
    }
    const std::function<void(int)>* task = nullptr;
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Wake.wait(lock, [&] { return this->Stop || this->Generation.load() != seen; });
      if (this->Stop)
      {
        return;
      }
      seen = this->Generation.load();
      task = this->Task;
    }
    (*task)(worker);
    if (this->Pending.fetch_sub(1) == 1)
    {
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
      }
      this->Done.notify_one();
    }
  }
}
} // namespace mitral::closure
