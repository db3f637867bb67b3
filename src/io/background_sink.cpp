#include "ascent/io/background_sink.hpp"

#include <utility>

namespace ascent::io {

BackgroundSink::BackgroundSink(SampleSink& target) : target_(target) {
  filling_.reserve(kChunk);
  worker_ = std::thread([this] { work(); });
}

BackgroundSink::~BackgroundSink() {
  try {
    finish();
  } catch (...) {  // NOTE: a destructor cannot report it; finish() is how errors are seen
  }
}

void BackgroundSink::on_sample(const Sample& s) {
  filling_.push_back(s);
  if (filling_.size() >= kChunk) hand_over(false);
}

void BackgroundSink::hand_over(bool last) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (error_ && !last) std::rethrow_exception(error_);
  changed_.wait(lock, [&] { return queue_.size() < kMaxChunksQueued || error_; });
  if (!filling_.empty()) queue_.push_back(std::move(filling_));
  if (last) last_handed_ = true;
  filling_ = std::vector<Sample>();
  if (!spare_.empty()) {
    filling_ = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  changed_.notify_all();
  filling_.reserve(kChunk);
}

void BackgroundSink::finish() {
  if (!worker_.joinable()) return;
  hand_over(true);
  worker_.join();
  if (error_) std::rethrow_exception(error_);
}

void BackgroundSink::work() {
  for (;;) {
    std::vector<Sample> chunk;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || last_handed_; });
      if (queue_.empty()) return;  // the last chunk is handed on
      chunk = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    try {
      for (const Sample& s : chunk) target_.on_sample(s);
      chunk.clear();
      const std::lock_guard<std::mutex> lock(mutex_);
      spare_.push_back(std::move(chunk));
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      last_handed_ = true;
      changed_.notify_all();
      return;
    }
  }
}

}  // namespace ascent::io
