#include "benchmarks/cuda/frame_pipeline.hpp"


namespace canyon::bench {

FramePipeline::FramePipeline(Backend& backend, const OdometryParams& params) : step_(backend, params) {}

FrameResult FramePipeline::add(const PointCloud& raw_scan) {
  FrameResult out;
  Stopwatch clock;
  FrameOutcome frame = step_.run(raw_scan, target_.get(), Eigen::Isometry3d::Identity());
  target_ = step_.target(*frame.cloud);
  target_->size();  // the frame ends when its target exists on the device
  out.milliseconds = clock.lap();
  out.iterations = frame.registration.iterations;
  out.T_previous_frame = frame.registration.T_target_source;
  return out;
}

}  // namespace canyon::bench
