// A sample sink that hands the samples on to another one on a thread of its own, so that formatting
// and writing them overlaps the integration that makes them.
//
// NOTE: a Calisto flight with its 0.1 s time history spends twice as long formatting and writing
// trajectory.csv's 104 000 numbers (std::to_chars, 40 ns each; 5 ms in all) as integrating
// (2.4 ms); on two cores the two now overlap.
// The samples travel in chunks of kChunk, so the flight's thread takes a lock once per chunk; at
// most kMaxChunksQueued chunks wait, beyond which the flight waits for the writer. Written chunks
// are filled again, so a flight's whole history passes through at most kMaxChunksQueued + 2 of
// them. NOTE: each page a new chunk first touches costs a fault (11 µs on the virtual machine the
// benchmarks ran on): with 64 chunks allowed to wait, `ascent run examples/calisto.toml` took 298
// faults, with 8 252, and was as fast or faster (12.9 against 14.4 ms in one comparison).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "ascent/simulation/results.hpp"

namespace ascent::io {

class BackgroundSink : public SampleSink {
 public:
  static constexpr std::size_t kChunk = 64;
  static constexpr std::size_t kMaxChunksQueued = 8;

  /// Starts the thread that calls target.on_sample(). `target` must outlive this object and is
  /// called from that thread alone until finish() returns.
  explicit BackgroundSink(SampleSink& target);
  /// Finishes (see finish()) without reporting errors.
  ~BackgroundSink() override;
  BackgroundSink(const BackgroundSink&) = delete;
  BackgroundSink& operator=(const BackgroundSink&) = delete;

  /// Queues one sample. Rethrows, here, what the target threw for an earlier one (nothing more is
  /// handed on after that).
  void on_sample(const Sample& s) override;
  /// Hands on every queued sample, stops the thread and rethrows what the target threw, if it did.
  void finish();

 private:
  void work();
  void hand_over(bool last);

  SampleSink& target_;
  std::vector<Sample> filling_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<Sample>> queue_;
  std::vector<std::vector<Sample>> spare_;  ///< written chunks, emptied, to be filled again
  bool last_handed_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace ascent::io
