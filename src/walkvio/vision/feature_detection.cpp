#include "walkvio/vision/feature_detection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace walkvio::vision {

std::vector<bool> applyMinDistanceMask(const std::vector<cv::Point2f>& points,
                                       const std::vector<int>& track_lengths, int min_dist,
                                       const cv::Size& size, cv::Mat& mask) {
  mask.create(size, CV_8UC1);
  mask.setTo(255);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return track_lengths[a] > track_lengths[b];
  });
  std::vector<bool> keep(points.size(), false);
  for (const std::size_t i : order) {
    const cv::Point pixel(cvRound(points[i].x), cvRound(points[i].y));
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= size.width || pixel.y >= size.height) continue;
    if (mask.at<unsigned char>(pixel) == 0) continue;
    keep[i] = true;
    cv::circle(mask, pixel, min_dist, cv::Scalar(0), cv::FILLED);
  }
  return keep;
}

std::vector<cv::Point2f> CornerDetector::detect(const cv::Mat& gray, const cv::Mat& mask,
                                                int max_count, const TrackerOptions& options) {
  std::vector<cv::Point2f> corners;
  if (max_count <= 0 || gray.empty()) return corners;
  CV_Assert(gray.type() == CV_8UC1 &&
            (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == gray.size())));

  cv::cornerMinEigenVal(gray, eig_, options.block_size, 3);
  double max_strength = 0.0;
  cv::minMaxLoc(eig_, nullptr, &max_strength, nullptr, nullptr, mask);
  cv::threshold(eig_, eig_, max_strength * options.quality_level, 0, cv::THRESH_TOZERO);
  cv::dilate(eig_, dilated_, cv::Mat());

  // Candidates: non-zero local maxima inside the mask, 1 px image border excluded (vectorised
  // OpenCV passes, then one scan of the few survivors).
  cv::compare(eig_, dilated_, selected_, cv::CMP_EQ);
  cv::compare(eig_, 0.0, positive_, cv::CMP_GT);
  cv::bitwise_and(selected_, positive_, selected_);
  if (!mask.empty()) cv::bitwise_and(selected_, mask, selected_);
  const int rows = gray.rows, cols = gray.cols;
  selected_.row(0).setTo(0);
  selected_.row(rows - 1).setTo(0);
  selected_.col(0).setTo(0);
  selected_.col(cols - 1).setTo(0);
  cv::findNonZero(selected_, locations_);
  candidates_.clear();
  for (const cv::Point& p : locations_) {
    candidates_.push_back({eig_.at<float>(p), p.y * cols + p.x});
  }
  // Strongest first, taken lazily from a heap: only the candidates examined before max_count
  // corners are accepted get ordered (a full sort of all local maxima costs more).
  const auto weaker = [](const Candidate& a, const Candidate& b) {
    return a.strength < b.strength || (a.strength == b.strength && a.index < b.index);
  };
  std::make_heap(candidates_.begin(), candidates_.end(), weaker);
  auto heap_end = candidates_.end();
  const auto next = [&]() {
    std::pop_heap(candidates_.begin(), heap_end, weaker);
    --heap_end;
    return *heap_end;
  };

  const int min_dist = options.min_dist;
  if (min_dist < 1) {
    while (heap_end != candidates_.begin() && static_cast<int>(corners.size()) < max_count) {
      const Candidate c = next();
      corners.emplace_back(static_cast<float>(c.index % cols), static_cast<float>(c.index / cols));
    }
    return corners;
  }
  // Grid of min_dist cells: a new corner only needs checking against the 3x3 cells around it.
  const int grid_w = (cols + min_dist - 1) / min_dist;
  const int grid_h = (rows + min_dist - 1) / min_dist;
  grid_.resize(static_cast<std::size_t>(grid_w * grid_h));
  for (auto& cell : grid_) cell.clear();
  const float min_dist2 = static_cast<float>(min_dist) * static_cast<float>(min_dist);
  while (heap_end != candidates_.begin()) {
    const Candidate c = next();
    const int x = c.index % cols;
    const int y = c.index / cols;
    const int cx = x / min_dist, cy = y / min_dist;
    bool good = true;
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, grid_h - 1) && good; ++gy) {
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, grid_w - 1) && good; ++gx) {
        for (const cv::Point2f& p : grid_[static_cast<std::size_t>(gy * grid_w + gx)]) {
          const float dx = static_cast<float>(x) - p.x;
          const float dy = static_cast<float>(y) - p.y;
          if (dx * dx + dy * dy < min_dist2) {
            good = false;
            break;
          }
        }
      }
    }
    if (!good) continue;
    const cv::Point2f p(static_cast<float>(x), static_cast<float>(y));
    grid_[static_cast<std::size_t>(cy * grid_w + cx)].push_back(p);
    corners.push_back(p);
    if (static_cast<int>(corners.size()) >= max_count) break;
  }
  return corners;
}

}  // namespace walkvio::vision
