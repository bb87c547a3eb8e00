#pragma once
// How VioPipeline runs (config section `pipeline`, `walkvio run --threaded`; docs/speed.md).

#include <cstddef>

namespace walkvio::odometry {

struct PipelineOptions {
  /// false: front end and estimator run in the caller's thread, one frame after the other.
  /// true: the front end (feature tracking) runs in the caller's thread and the estimator in a
  /// worker thread, so tracking frame k+1 overlaps the window optimization of frame k.
  bool threaded = false;
  /// Threaded mode: tracked frames waiting for the worker (IMU, joint and contact samples between
  /// them travel with them and do not count). When full, the caller blocks: nothing is dropped.
  std::size_t queue_capacity = 4;
};

}  // namespace walkvio::odometry
