#include "mot3d/media/frame_sink.hpp"

#include <chrono>
#include <cstdio>

namespace mot3d::viewer {

std::string frame_file_name(std::int64_t frame, const char* extension) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%06lld%s", static_cast<long long>(frame), extension);
  return buf;
}

FrameSink::FrameSink(std::string frames_dir, int png_level, VideoInput video, bool async, std::size_t max_queued)
    : dir_(std::move(frames_dir)), png_(png_level), video_(std::move(video)),
      max_queued_(std::max<std::size_t>(1, max_queued)), async_(async) {
  if (async_) worker_ = std::thread([this] { run(); });
}

FrameSink::FrameSink(std::string frames_dir, int png_level, VideoWriter* video, bool async, std::size_t max_queued)
    : FrameSink(std::move(frames_dir), png_level,
                video ? VideoInput([video](const Image& image) { video->write(image); }) : VideoInput(), async,
                max_queued) {}

FrameSink::~FrameSink() {
  if (!async_) return;
  {
    std::lock_guard<std::mutex> lk(m_);
    done_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void FrameSink::encode(std::int64_t frame, const Image& image) {
  if (!dir_.empty()) png_.write(dir_ + "/" + frame_file_name(frame, ".png"), image);
  if (video_) video_(image);
}

Image FrameSink::spare() {
  std::lock_guard<std::mutex> lk(m_);
  if (spares_.empty()) return {};
  Image image = std::move(spares_.back());
  spares_.pop_back();
  return image;
}

void FrameSink::keep_spare(Image image) {
  std::lock_guard<std::mutex> lk(m_);
  if (spares_.size() <= max_queued_) spares_.push_back(std::move(image));  // enough for every frame in flight
}

void FrameSink::push(std::int64_t frame, Image image) {
  if (!async_) {
    const auto t0 = std::chrono::steady_clock::now();
    encode(frame, image);
    encode_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    keep_spare(std::move(image));
    return;
  }
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.emplace_back(frame, std::move(image));
  cv_.notify_all();
}

void FrameSink::finish() {
  if (!async_) return;
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

std::vector<double> FrameSink::encode_ms() const {
  std::lock_guard<std::mutex> lk(m_);
  return encode_ms_;
}

void FrameSink::run() {
  for (;;) {
    std::pair<std::int64_t, Image> item;
    {
      std::unique_lock<std::mutex> lk(m_);
      cv_.wait(lk, [&] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    cv_.notify_all();  // room in the queue
    const auto t0 = std::chrono::steady_clock::now();
    std::exception_ptr err;
    try {
      encode(item.first, item.second);
    } catch (...) {
      err = std::current_exception();
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard<std::mutex> lk(m_);
      busy_ = false;
      encode_ms_.push_back(ms);
      if (err && !error_) error_ = err;
      if (!err && spares_.size() <= max_queued_) spares_.push_back(std::move(item.second));  // before finish() returns
    }
    cv_.notify_all();
  }
}

}  // namespace mot3d::viewer
