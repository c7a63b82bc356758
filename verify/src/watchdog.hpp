// A per-case watchdog for `otg verify`: a thread that watches the case the check runner is in and,
// when one case runs longer than the timeout, reports it as a hang, with the check, the case index
// and the command that replays it, and ends the process with exit status 1 (a hung check cannot
// be stopped from outside, and a run that never ends reports nothing). The runner announces each
// case (begin) and its end; both are a few atomic stores, no allocation.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace otg::verify {

class Watchdog {
 public:
  // Describes the case in flight (its replay command); called from the watchdog's thread while
  // the case still runs, so what `context` points to is alive (a case that ends within the few
  // microseconds of the description after running longer than the timeout is not reported).
  using Describe = std::string (*)(const void* context);
  using Report = std::function<void(const std::string& message)>;

  // timeout > 0 seconds; `report` receives the message (default: standard error) before the
  // process exits with status 1.
  explicit Watchdog(double timeout, Report report = {}) : timeout_(timeout), report_(std::move(report)) {
    thread_ = std::thread([this] { watch(); });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  double timeout() const noexcept { return timeout_; }

  void begin(const char* check, std::uint64_t index, Describe describe, const void* context) noexcept {
    check_.store(check, std::memory_order_relaxed);
    index_.store(index, std::memory_order_relaxed);
    describe_.store(describe, std::memory_order_relaxed);
    context_.store(context, std::memory_order_relaxed);
    start_.store(now(), std::memory_order_relaxed);
    seq_.fetch_add(1, std::memory_order_release);  // odd: a case runs
  }
  void end() noexcept { seq_.fetch_add(1, std::memory_order_release); }

 private:
  static std::int64_t now() noexcept {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  void watch() {
    // polls often enough that the report comes within a tenth of the timeout (at most 0.1 s)
    const auto period = std::chrono::duration<double>(timeout_ / 10 < 0.1 ? timeout_ / 10 : 0.1);
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
      const std::uint64_t s = seq_.load(std::memory_order_acquire);
      if (s % 2 == 0) continue;
      const double elapsed = static_cast<double>(now() - start_.load(std::memory_order_relaxed)) * 1e-9;
      // the same case still runs (the sequence did not move): it is hung
      if (elapsed <= timeout_ || seq_.load(std::memory_order_acquire) != s) continue;
      const Describe describe = describe_.load(std::memory_order_relaxed);
      std::string message = std::string("[hang] check ") + check_.load(std::memory_order_relaxed) + " case " +
                            std::to_string(index_.load(std::memory_order_relaxed)) + " did not finish within " +
                            std::to_string(timeout_) + " s";
      if (describe) message += "; replay: " + describe(context_.load(std::memory_order_relaxed));
      // a case that ended while it was described (its timeout passed just as it finished) is no
      // hang, and its description may mix in the next case's: watch on
      if (seq_.load(std::memory_order_acquire) != s) continue;
      if (report_) report_(message);
      else std::fprintf(stderr, "otg verify: %s\n", message.c_str());
      std::fflush(nullptr);
      std::_Exit(1);
    }
  }

  double timeout_;
  Report report_;
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::int64_t> start_{0};
  std::atomic<const char*> check_{""};
  std::atomic<std::uint64_t> index_{0};
  std::atomic<Describe> describe_{nullptr};
  std::atomic<const void*> context_{nullptr};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace otg::verify
