// A pool of persistent worker threads for row bands (see row_pool.h).
#include "core/row_pool.h"

#include <algorithm>

#ifndef __EMSCRIPTEN__
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>
#endif

namespace sumyeon {
namespace {

#ifdef __EMSCRIPTEN__
int gThreads = 1;
#else
int defaultThreads() {
  unsigned n = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(n == 0 ? 1u : n, 1u, 8u));
}
int gThreads = defaultThreads();

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// A job's rows are cut into chunks (a few per thread) that the calling thread and the workers
// claim one at a time. The caller never waits for a worker to wake: if none has, it runs every
// chunk itself, so a busy machine (another process on the second core) costs at most one
// thread's time, never a sleeping thread's wake-up. A worker that wakes late finds nothing left.
//
// `claim_` packs the job's number (high 32 bits) with the next chunk (low 32), so a worker
// still holding the previous job's description can never claim a chunk of the next one.
class Pool {
 public:
  explicit Pool(int workers) {
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { loop(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
      job_.fetch_add(1);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  int workers() const { return static_cast<int>(threads_.size()); }

  void run(int rows, int chunks, const std::function<void(int, int)>& band) {
    uint32_t job;
    {
      std::lock_guard<std::mutex> lock(m_);
      rows_ = rows;
      chunks_ = chunks;
      band_ = &band;
      done_.store(0);
      job = job_.load() + 1;
      claim_.store(static_cast<uint64_t>(job) << 32);
      job_.store(job);
    }
    if (sleepers_.load() > 0) wake_.notify_all();
    int mine = work(job, rows, chunks, band);
    // Only chunks a worker has already claimed are left: each is a few rows long.
    for (int spins = 0; done_.load() < chunks - mine; ++spins) {
      if (spins < 4096) relax();
      else std::this_thread::yield();
    }
  }

 private:
  // Claims and runs chunks of `job` until none is left; returns how many it ran.
  int work(uint32_t job, int rows, int chunks, const std::function<void(int, int)>& band) {
    int ran = 0;
    for (;;) {
      uint64_t c = claim_.load();
      if (static_cast<uint32_t>(c >> 32) != job) return ran;
      int chunk = static_cast<int>(c & 0xffffffffu);
      if (chunk >= chunks) return ran;
      if (!claim_.compare_exchange_weak(c, c + 1)) continue;
      int first = static_cast<int>(static_cast<long long>(rows) * chunk / chunks);
      int last = static_cast<int>(static_cast<long long>(rows) * (chunk + 1) / chunks);
      if (first < last) band(first, last);
      ++ran;
    }
  }

  void loop() {
    uint32_t seen = 0;
    for (;;) {
      // Spin a little (a step at grid 512 takes tens of microseconds), then sleep.
      auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
      while (job_.load() == seen) {
        for (int i = 0; i < 64; ++i) relax();
        if (std::chrono::steady_clock::now() > until) break;
      }
      if (job_.load() == seen) {
        std::unique_lock<std::mutex> lock(m_);
        sleepers_.fetch_add(1);
        wake_.wait(lock, [&] { return job_.load() != seen; });
        sleepers_.fetch_sub(1);
      }
      uint32_t job;
      int rows, chunks;
      const std::function<void(int, int)>* band;
      {
        std::lock_guard<std::mutex> lock(m_);  // pairs with run()'s writes of the job
        if (quit_) return;
        job = seen = job_.load();
        rows = rows_;
        chunks = chunks_;
        band = band_;
      }
      // The job cannot end while this worker holds a claimed chunk (run() waits for done_),
      // so `band` stays valid for every chunk it claims.
      int ran = work(job, rows, chunks, *band);
      if (ran > 0) done_.fetch_add(ran);
    }
  }

  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable wake_;
  std::atomic<uint32_t> job_{0};
  std::atomic<uint64_t> claim_{0};
  std::atomic<int> done_{0};
  std::atomic<int> sleepers_{0};
  int rows_ = 0, chunks_ = 1;
  const std::function<void(int, int)>* band_ = nullptr;
  bool quit_ = false;
};

Pool& pool(int workers) {
  static std::unique_ptr<Pool> p;
  if (!p || p->workers() < workers) p = std::make_unique<Pool>(workers);
  return *p;
}
#endif

}  // namespace

int stepThreads() { return gThreads; }

void setStepThreads(int threads) {
#ifdef __EMSCRIPTEN__
  (void)threads;
#else
  gThreads = std::clamp(threads, 1, 64);
#endif
}

void forRowBands(int rows, int threads, const std::function<void(int, int)>& band) {
#ifndef __EMSCRIPTEN__
  int bands = std::min(threads, rows);
  if (bands > 1) {
    static std::mutex one;  // one band job at a time through the shared pool
    std::lock_guard<std::mutex> lock(one);
    // A few chunks a thread, so whoever is free takes the next one (at least 16 rows each).
    int chunks = std::clamp(rows / 16, bands, 4 * bands);
    pool(bands - 1).run(rows, chunks, band);
    return;
  }
#else
  (void)threads;
#endif
  band(0, rows);
}

}  // namespace sumyeon
