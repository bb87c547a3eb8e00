#include "walkvio/vision/klt_tracking.hpp"

#include <algorithm>
#include <opencv2/video/tracking.hpp>

namespace walkvio::vision {
namespace {

bool inside(const cv::Point2f& p, const cv::Size& size, int border_px) {
  return p.x >= border_px && p.y >= border_px && p.x <= size.width - 1 - border_px &&
         p.y <= size.height - 1 - border_px;
}

}  // namespace

void buildPyramid(const cv::Mat& gray, const TrackerOptions& options, ImagePyramid& pyramid) {
  pyramid.size = gray.size();
  cv::buildOpticalFlowPyramid(
      gray, pyramid.levels, cv::Size(options.window_size, options.window_size),
      options.pyramid_levels, true, cv::BORDER_REFLECT_101, cv::BORDER_CONSTANT, false);
}

KltResult trackKlt(const ImagePyramid& from, const ImagePyramid& to,
                   const std::vector<cv::Point2f>& points_from, const TrackerOptions& options,
                   const std::vector<cv::Point2f>* initial_guess, int max_level) {
  KltResult result;
  result.outcome.assign(points_from.size(), KltOutcome::kLost);
  if (points_from.empty()) return result;
  const cv::Size window(options.window_size, options.window_size);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                  options.klt_max_iterations, options.klt_epsilon);
  std::vector<unsigned char> status;
  std::vector<float> error;
  int flags = 0;
  if (initial_guess != nullptr && initial_guess->size() == points_from.size()) {
    result.points = *initial_guess;
    flags = cv::OPTFLOW_USE_INITIAL_FLOW;
  }
  cv::calcOpticalFlowPyrLK(from.levels, to.levels, points_from, result.points, status, error,
                           window, max_level < 0 ? options.pyramid_levels : max_level, criteria,
                           flags);

  std::vector<cv::Point2f> forward;
  std::vector<std::size_t> forward_index;
  for (std::size_t i = 0; i < points_from.size(); ++i) {
    if (status[i] == 0 || !inside(result.points[i], to.size, options.border_px)) continue;
    result.outcome[i] = KltOutcome::kOk;
    forward.push_back(result.points[i]);
    forward_index.push_back(i);
  }
  if (!options.flow_back || forward.empty()) return result;

  // Back-tracking starts at the original point (as VINS-Fusion): a consistent track converges
  // there in an iteration or two, so a shallow pyramid suffices.
  std::vector<cv::Point2f> back;
  back.reserve(forward.size());
  for (const std::size_t i : forward_index) back.push_back(points_from[i]);
  cv::calcOpticalFlowPyrLK(to.levels, from.levels, forward, back, status, error, window,
                           std::min(options.flow_back_pyramid_levels, options.pyramid_levels),
                           criteria, cv::OPTFLOW_USE_INITIAL_FLOW);
  const double threshold2 = options.flow_back_threshold * options.flow_back_threshold;
  for (std::size_t j = 0; j < forward.size(); ++j) {
    const cv::Point2f d = back[j] - points_from[forward_index[j]];
    if (status[j] == 0 || static_cast<double>(d.dot(d)) > threshold2) {
      result.outcome[forward_index[j]] = KltOutcome::kFlowBack;
    }
  }
  return result;
}

KltResult trackKltPredicted(const ImagePyramid& from, const ImagePyramid& to,
                            const std::vector<cv::Point2f>& points_from,
                            const std::vector<cv::Point2f>& predicted,
                            const std::vector<bool>& has_prediction, int predicted_levels,
                            const TrackerOptions& options) {
  KltResult result;
  result.outcome.assign(points_from.size(), KltOutcome::kLost);
  result.points.assign(points_from.size(), cv::Point2f());
  std::vector<std::size_t> first, second;  // indices of the two passes
  for (std::size_t i = 0; i < points_from.size(); ++i) {
    (has_prediction[i] ? first : second).push_back(i);
  }
  std::vector<cv::Point2f> from_points, guesses;
  if (!first.empty()) {
    for (const std::size_t i : first) {
      from_points.push_back(points_from[i]);
      guesses.push_back(predicted[i]);
    }
    const KltResult klt = trackKlt(from, to, from_points, options, &guesses,
                                   std::min(predicted_levels, options.pyramid_levels));
    for (std::size_t j = 0; j < first.size(); ++j) {
      if (klt.outcome[j] == KltOutcome::kOk) {
        result.outcome[first[j]] = KltOutcome::kOk;
        result.points[first[j]] = klt.points[j];
      } else {
        second.push_back(first[j]);
      }
    }
  }
  if (!second.empty()) {
    from_points.clear();
    for (const std::size_t i : second) from_points.push_back(points_from[i]);
    const KltResult klt = trackKlt(from, to, from_points, options);
    for (std::size_t j = 0; j < second.size(); ++j) {
      result.outcome[second[j]] = klt.outcome[j];
      result.points[second[j]] = klt.points[j];
    }
  }
  return result;
}

}  // namespace walkvio::vision
