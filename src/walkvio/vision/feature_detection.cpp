#include "walkvio/vision/feature_detection.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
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

namespace {

/// Largest row[x] over the free x of [x0, x0 + count) and `start`; the values are >= 0, so their
/// bit patterns order as integers (a loop the compiler vectorises).
float freeMax(const float* __restrict row, const unsigned char* __restrict free, int x0, int count,
              float start) {
  std::int32_t best = 0;
  std::memcpy(&best, &start, sizeof best);
  for (int k = 0; k < count; ++k) {
    std::int32_t bits = 0;
    std::memcpy(&bits, &row[x0 + k], sizeof bits);
    bits &= -static_cast<std::int32_t>(free[x0 + k] != 0);
    best = bits > best ? bits : best;
  }
  float result = 0.0f;
  std::memcpy(&result, &best, sizeof result);
  return result;
}

/// flags[k] = 1 where pixel x = x0 + k is free and not below any of its 8 neighbours.
void freeLocalMaxima(const float* __restrict above, const float* __restrict row,
                     const float* __restrict below, const unsigned char* __restrict free, int x0,
                     int count, unsigned char* __restrict flags) {
  for (int k = 0; k < count; ++k) {
    const int x = x0 + k;
    const float v = row[x];
    const bool maximum = (v >= row[x - 1]) & (v >= row[x + 1]) & (v >= above[x - 1]) &
                         (v >= above[x]) & (v >= above[x + 1]) & (v >= below[x - 1]) &
                         (v >= below[x]) & (v >= below[x + 1]);
    flags[k] = static_cast<unsigned char>(maximum & (free[x] != 0));
  }
}

/// any[x] |= row[x].
void orRow(unsigned char* __restrict any, const unsigned char* __restrict row, int count) {
  for (int x = 0; x < count; ++x) any[x] |= row[x];
}

}  // namespace

void CornerDetector::findFreeRegions(const cv::Mat& mask, const cv::Size& size) {
  regions_.clear();
  if (mask.empty()) {
    regions_.emplace_back(0, 0, size.width, size.height);
    return;
  }
  column_free_.resize(static_cast<std::size_t>(size.width));
  unsigned char* free = column_free_.data();
  for (int y0 = 0; y0 < size.height; y0 += kBandRows) {
    const int rows = std::min(kBandRows, size.height - y0);
    std::fill(column_free_.begin(), column_free_.end(), static_cast<unsigned char>(0));
    for (int y = y0; y < y0 + rows; ++y) orRow(free, mask.ptr<unsigned char>(y), size.width);
    int start = -1, last = -1;
    for (int x = 0; x < size.width; ++x) {
      if (free[x] == 0) continue;
      if (start >= 0 && x - last > kMergeGapPx) {
        regions_.emplace_back(start, y0, last - start + 1, rows);
        start = -1;
      }
      if (start < 0) start = x;
      last = x;
    }
    if (start >= 0) regions_.emplace_back(start, y0, last - start + 1, rows);
  }
}

std::vector<cv::Point2f> CornerDetector::detect(const cv::Mat& gray, const cv::Mat& mask,
                                                int max_count, const TrackerOptions& options) {
  if (max_count <= 0 || gray.empty()) return {};
  CV_Assert(gray.type() == CV_8UC1 &&
            (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == gray.size())));
  findFreeRegions(mask, gray.size());
  const float max_strength = findCandidates(gray, mask, options);
  const auto threshold =
      static_cast<float>(static_cast<double>(max_strength) * options.quality_level);
  candidates_.erase(
      std::remove_if(candidates_.begin(), candidates_.end(),
                     [threshold](const Candidate& c) { return !(c.strength > threshold); }),
      candidates_.end());
  return selectCorners(max_count, options.min_dist, gray.cols, gray.rows);
}

float CornerDetector::findCandidates(const cv::Mat& gray, const cv::Mat& mask,
                                     const TrackerOptions& options) {
  const int rows = gray.rows, cols = gray.cols;
  const cv::Rect image(0, 0, cols, rows);
  // One pass over the free pixels: lambda_min (computed on each region grown by one pixel, the
  // neighbours of the local-maximum test), its largest value, and the local maxima off the 1 px
  // image border. With lambda_min >= 0 and so a threshold >= 0, a pixel above the threshold is a
  // maximum of the thresholded map (cv::threshold THRESH_TOZERO, cv::dilate) exactly when it is a
  // maximum of the raw map, so the threshold can be applied afterwards.
  strength_.setImage(gray, options.block_size);
  const cv::Mat& eig = strength_.map();
  if (mask.empty()) all_free_.assign(static_cast<std::size_t>(cols), 255);
  flags_.resize(static_cast<std::size_t>(cols));
  float max_strength = 0.0f;
  candidates_.clear();
  for (const cv::Rect& region : regions_) {
    strength_.compute((region + cv::Size(2, 2) - cv::Point(1, 1)) & image);
    const int x0 = std::max(region.x, 1), x1 = std::min(region.x + region.width, cols - 1);
    for (int y = region.y; y < region.y + region.height; ++y) {
      const float* row = eig.ptr<float>(y);
      const unsigned char* free = mask.empty() ? all_free_.data() : mask.ptr<unsigned char>(y);
      max_strength = freeMax(row, free, region.x, region.width, max_strength);
      if (y == 0 || y == rows - 1 || x1 <= x0) continue;
      freeLocalMaxima(eig.ptr<float>(y - 1), row, eig.ptr<float>(y + 1), free, x0, x1 - x0,
                      flags_.data());
      const unsigned char* flags = flags_.data();
      for (int k = 0; k < x1 - x0; ++k) {
        if (k + 8 <= x1 - x0) {  // skip 8 flags at a time: maxima are sparse
          std::uint64_t eight = 0;
          std::memcpy(&eight, flags + k, sizeof eight);
          if (eight == 0) {
            k += 7;
            continue;
          }
        }
        if (flags[k] != 0) candidates_.push_back({row[x0 + k], y * cols + x0 + k});
      }
    }
  }
  return max_strength;
}

std::vector<cv::Point2f> CornerDetector::selectCorners(int max_count, int min_dist, int cols,
                                                       int rows) {
  std::vector<cv::Point2f> corners;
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
    if (!farFromCorners(x, y, cx, cy, grid_w, grid_h, min_dist2)) continue;
    const cv::Point2f p(static_cast<float>(x), static_cast<float>(y));
    grid_[static_cast<std::size_t>(cy * grid_w + cx)].push_back(p);
    corners.push_back(p);
    if (static_cast<int>(corners.size()) >= max_count) break;
  }
  return corners;
}

bool CornerDetector::farFromCorners(int x, int y, int cx, int cy, int grid_w, int grid_h,
                                    float min_dist2) const {
  for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, grid_h - 1); ++gy) {
    for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, grid_w - 1); ++gx) {
      for (const cv::Point2f& p : grid_[static_cast<std::size_t>(gy * grid_w + gx)]) {
        const float dx = static_cast<float>(x) - p.x;
        const float dy = static_cast<float>(y) - p.y;
        if (dx * dx + dy * dy < min_dist2) return false;
      }
    }
  }
  return true;
}

}  // namespace walkvio::vision
