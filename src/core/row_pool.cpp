// A pool of persistent worker threads for row bands (see row_pool.h).
#include "core/row_pool.h"

#include <algorithm>

#ifndef __EMSCRIPTEN__
#include <atomic>
#include <condition_variable>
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

// Workers wait for a new generation of work, run their band, and count themselves done. A
// step at grid 512 takes about 0.1 ms: waking a sleeping thread can cost as much, so both
// sides spin a little (kSpins polls) before they sleep on the condition variable.
constexpr int kSpins = 20000;

class Pool {
 public:
  explicit Pool(int workers) {
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this, i] { loop(i + 1); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  int workers() const { return static_cast<int>(threads_.size()); }

  // Band 0 runs on the calling thread, bands 1..bands-1 on the workers.
  void run(int rows, int bands, const std::function<void(int, int)>& band) {
    {
      std::lock_guard<std::mutex> lock(m_);
      rows_ = rows;
      bands_ = bands;
      band_ = &band;
      pending_.store(bands - 1);
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    runBand(0);
    for (int i = 0; i < kSpins && pending_.load() != 0; ++i) relax();
    if (pending_.load() != 0) {
      std::unique_lock<std::mutex> lock(m_);
      done_.wait(lock, [this] { return pending_.load() == 0; });
    }
    band_ = nullptr;
  }

 private:
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  void runBand(int b) {
    int first = static_cast<int>(static_cast<long long>(rows_) * b / bands_);
    int last = static_cast<int>(static_cast<long long>(rows_) * (b + 1) / bands_);
    if (first < last) (*band_)(first, last);
  }
  void loop(int index) {
    unsigned long long seen = 0;
    for (;;) {
      for (int i = 0; i < kSpins && generation_.load() == seen; ++i) relax();
      if (generation_.load() == seen) {
        std::unique_lock<std::mutex> lock(m_);
        wake_.wait(lock, [&] { return generation_.load() != seen; });
      }
      int bands;
      {
        std::lock_guard<std::mutex> lock(m_);  // pairs with run()'s writes of the job
        seen = generation_.load();
        if (quit_) return;
        bands = bands_;
      }
      if (index >= bands) continue;  // fewer bands than workers this time
      runBand(index);
      if (pending_.fetch_sub(1) == 1) {
        std::lock_guard<std::mutex> lock(m_);
        done_.notify_one();
      }
    }
  }

  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable wake_, done_;
  std::atomic<unsigned long long> generation_{0};
  std::atomic<int> pending_{0};
  int rows_ = 0, bands_ = 1;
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
    pool(bands - 1).run(rows, bands, band);
    return;
  }
#else
  (void)threads;
#endif
  band(0, rows);
}

}  // namespace sumyeon
