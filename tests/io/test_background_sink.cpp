// io::BackgroundSink: every sample reaches the target, in order, on the sink's own thread; an error
// the target throws comes back to the flight's thread; destroying it without finish() neither
// hangs nor throws.
#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

#include "ascent/io/background_sink.hpp"

using namespace ascent;

namespace {

struct Collecting : SampleSink {
  std::vector<double> times;
  std::vector<std::thread::id> threads;
  long throw_at = -1;
  void on_sample(const Sample& s) override {
    if (static_cast<long>(times.size()) == throw_at) throw std::runtime_error("disk full");
    times.push_back(s.time_s);
    threads.push_back(std::this_thread::get_id());
  }
};

Sample at(double t) {
  Sample s;
  s.time_s = t;
  return s;
}

}  // namespace

TEST(BackgroundSink, HandsOnEverySampleInOrderFromItsOwnThread) {
  // More samples than the queue holds (kChunk × kMaxChunksQueued), and a partial last chunk.
  const long n =
      static_cast<long>(io::BackgroundSink::kChunk * io::BackgroundSink::kMaxChunksQueued * 2 + 7);
  Collecting target;
  {
    io::BackgroundSink sink(target);
    for (long i = 0; i < n; ++i) sink.on_sample(at(static_cast<double>(i)));
    sink.finish();
  }
  ASSERT_EQ(static_cast<long>(target.times.size()), n);
  for (long i = 0; i < n; ++i) EXPECT_EQ(target.times[static_cast<std::size_t>(i)], i);
  for (const std::thread::id id : target.threads) EXPECT_NE(id, std::this_thread::get_id());
}

TEST(BackgroundSink, TheTargetsErrorComesBackToTheCaller) {
  Collecting target;
  target.throw_at = 10;
  io::BackgroundSink sink(target);
  // NOTE: the error is seen at a chunk's hand-over after it happened, or at the latest by finish().
  bool thrown = false;
  try {
    for (int i = 0; i < 100000 && !thrown; ++i) sink.on_sample(at(i));
    sink.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(target.times.size(), 10u);  // nothing handed on after the error
}

TEST(BackgroundSink, DestroyedWithoutFinishItStillHandsOnWhatItHas) {
  Collecting target;
  {
    io::BackgroundSink sink(target);
    for (int i = 0; i < 100; ++i) sink.on_sample(at(i));
  }
  EXPECT_EQ(target.times.size(), 100u);
}
