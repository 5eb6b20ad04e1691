#include "frame_source.h"

#include <chrono>
#include <stdexcept>

namespace sepia {

ClusterFramePtr make_cluster_frame(FrameScene scene, PipelinePlan plan,
                                   std::shared_ptr<const void> host_data) {
  auto cf = std::make_shared<ClusterFrame>();
  cf->stages = plan_stages(scene, plan);
  cf->stage_of_node.assign(scene.nodes.size(), -1);
  for (size_t k = 0; k < cf->stages.size(); ++k) {
    cf->stage_of_node.at(static_cast<size_t>(cf->stages[k].node)) = static_cast<int>(k);
  }
  auto pixels = std::make_shared<std::vector<int>>();
  for (int t = 0; t < scene.grid.count(); ++t) {
    pixels->push_back(scene.grid.tile_width(t) * scene.grid.tile_height(t));
  }
  cf->tile_pixels = std::move(pixels);
  cf->active = std::make_shared<const std::vector<int>>(active_tiles(scene));
  cf->scene = std::move(scene);
  cf->plan = std::move(plan);
  cf->host_data = std::move(host_data);
  return cf;
}

FrameList::FrameList(const std::vector<FrameScene>& scenes,
                     const std::vector<PipelinePlan>& plans) {
  if (scenes.empty()) throw std::invalid_argument("cluster: no frames");
  for (size_t f = 0; f < scenes.size(); ++f) {
    if (scenes[f].nodes.size() != scenes[0].nodes.size()) {
      throw std::invalid_argument("cluster: frames differ in node count");
    }
    frames_.push_back(make_cluster_frame(scenes[f], plans.at(f)));
  }
}

int FrameList::node_count() const { return static_cast<int>(frames_[0]->scene.nodes.size()); }

RenderedFrames::RenderedFrames(int frames, int nodes, int takers, Make make)
    : frames_(frames), nodes_(nodes), takers_(takers), make_(std::move(make)) {
  if (frames < 1 || nodes < 1 || takers < 1) {
    throw std::invalid_argument("RenderedFrames: frames, nodes and takers must be positive");
  }
  worker_ = std::thread([this] { render_loop(); });
}

RenderedFrames::~RenderedFrames() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void RenderedFrames::render_loop() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock,
             [&] { return stop_ || (next_ < frames_ && next_ <= wanted_ + kAhead && !error_); });
    if (stop_) return;
    const int f = next_++;
    rendering_ = f;
    lock.unlock();
    ClusterFramePtr cf;
    std::exception_ptr err;
    try {
      cf = make_(f);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    rendering_ = -1;
    if (err) {
      error_ = err;
      error_frame_ = f;
    } else {
      cache_[f].frame = std::move(cf);
    }
    cv_.notify_all();
  }
}

ClusterFramePtr RenderedFrames::frame(int f) {
  if (f < 0 || f >= frames_) {
    throw std::out_of_range("RenderedFrames: no frame " + std::to_string(f));
  }
  std::unique_lock<std::mutex> lock(mu_);
  // A frame that failed to render (and every later one) is never in the cache.
  const auto failed = [&] { return error_ && f >= error_frame_; };
  if (failed()) std::rethrow_exception(error_);
  if (f < next_ && f != rendering_ && !cache_.count(f)) {
    throw std::logic_error("RenderedFrames: frame " + std::to_string(f) +
                           " asked for after every taker had it");
  }
  if (f > wanted_) {
    wanted_ = f;
    cv_.notify_all();
  }
  const auto t0 = std::chrono::steady_clock::now();
  cv_.wait(lock, [&] { return failed() || (cache_.count(f) && cache_[f].frame); });
  waited_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (failed()) std::rethrow_exception(error_);
  auto it = cache_.find(f);
  ClusterFramePtr cf = it->second.frame;
  if (++it->second.taken == takers_) cache_.erase(it);
  return cf;
}

double RenderedFrames::wait_seconds() const {
  std::lock_guard<std::mutex> lock(mu_);
  return waited_;
}

size_t RenderedFrames::held() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cache_.size();
}

void FrameCollector::frame_done(const ClusterFrame&, ImageRgba8 sbp, const sc_core::sc_time&) {
  sbps_.push_back(std::move(sbp));
}

}  // namespace sepia
