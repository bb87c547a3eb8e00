#include "walkvio/vision/corner_strength.hpp"

#include <algorithm>
#include <cmath>

namespace walkvio::vision {
namespace {

int reflect101(int i, int n) { return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i); }

/// Sobel products of image columns x0 .. x0 + count - 1 (all with both neighbours in the image)
/// of the row b between rows a (above) and c (below).
void sobelProducts(const unsigned char* __restrict a, const unsigned char* __restrict b,
                   const unsigned char* __restrict c, int x0, int count, float* __restrict xx,
                   float* __restrict xy, float* __restrict yy) {
  for (int k = 0; k < count; ++k) {
    const int x = x0 + k;
    const int gx = (a[x + 1] - a[x - 1]) + 2 * (b[x + 1] - b[x - 1]) + (c[x + 1] - c[x - 1]);
    const int gy = (c[x - 1] + 2 * c[x] + c[x + 1]) - (a[x - 1] + 2 * a[x] + a[x + 1]);
    const auto fx = static_cast<float>(gx), fy = static_cast<float>(gy);
    xx[k] = fx * fx;
    xy[k] = fx * fy;
    yy[k] = fy * fy;
  }
}

/// dst[k] += src[k] for the three channels.
void addRows(float* __restrict dxx, float* __restrict dxy, float* __restrict dyy,
             const float* __restrict sxx, const float* __restrict sxy, const float* __restrict syy,
             int count) {
  for (int k = 0; k < count; ++k) {
    dxx[k] += sxx[k];
    dxy[k] += sxy[k];
    dyy[k] += syy[k];
  }
}

/// out[k] = s2 ((a + c) - sqrt((a - c)^2 + b^2)) with a = m11[k] / 2, b = m12[k], c = m22[k] / 2,
/// at least 0.
void minEigenvalues(const float* __restrict m11, const float* __restrict m12,
                    const float* __restrict m22, float s2, int count, float* __restrict out) {
  for (int k = 0; k < count; ++k) {
    const float a = m11[k] * 0.5f, b = m12[k], c = m22[k] * 0.5f;
    const float t = a - c;
    out[k] = std::max(0.0f, ((a + c) - std::sqrt(t * t + b * b)) * s2);
  }
}

}  // namespace

void CornerStrengthMap::setImage(const cv::Mat& gray, int block_size) {
  CV_Assert(gray.type() == CV_8UC1 && gray.rows >= 2 && gray.cols >= 2);
  CV_Assert(block_size >= 3 && block_size % 2 == 1);
  gray_ = gray;
  map_.create(gray.size(), CV_32FC1);
  block_size_ = block_size;
  const double s = 1.0 / (4.0 * block_size * 255.0);
  scale2_ = static_cast<float>(s * s);
}

void CornerStrengthMap::compute(const cv::Rect& rect) {
  const cv::Rect n = rect & cv::Rect(0, 0, gray_.cols, gray_.rows);
  if (n.empty()) return;
  gradientProducts(n);
  // Horizontal box sums, then vertical ones and lambda_min, always in the same order.
  horizontalBoxSums(n);
  verticalBoxSumsAndMinEigen(n);
}

void CornerStrengthMap::gradientProducts(const cv::Rect& n) {
  const int rows = gray_.rows, cols = gray_.cols;
  const int r = block_size_ / 2;
  const int lw = n.width + 2 * r, lh = n.height + 2 * r;
  const auto lsize = static_cast<std::size_t>(lw * lh);
  xx_.resize(lsize);
  xy_.resize(lsize);
  yy_.resize(lsize);

  // Products on the rectangle grown by r: local column j is image column reflect101(off + j).
  const int off = n.x - r;
  const int j0 = std::max(0, -off), j1 = std::min(lw, cols - off);  // columns inside the image
  const int inner0 = std::max(j0, 1 - off), inner1 = std::min(j1, cols - 1 - off);
  for (int i = 0; i < lh; ++i) {
    const int y = reflect101(n.y - r + i, rows);
    const unsigned char* a = gray_.ptr<unsigned char>(reflect101(y - 1, rows));
    const unsigned char* b = gray_.ptr<unsigned char>(y);
    const unsigned char* c = gray_.ptr<unsigned char>(reflect101(y + 1, rows));
    float* pxx = &xx_[static_cast<std::size_t>(i * lw)];
    float* pxy = &xy_[static_cast<std::size_t>(i * lw)];
    float* pyy = &yy_[static_cast<std::size_t>(i * lw)];
    const auto border = [&](int j, int xm, int x, int xp) {
      const int gx = (a[xp] - a[xm]) + 2 * (b[xp] - b[xm]) + (c[xp] - c[xm]);
      const int gy = (c[xm] + 2 * c[x] + c[xp]) - (a[xm] + 2 * a[x] + a[xp]);
      const auto fx = static_cast<float>(gx), fy = static_cast<float>(gy);
      pxx[j] = fx * fx;
      pxy[j] = fx * fy;
      pyy[j] = fy * fy;
    };
    if (inner1 > inner0) {
      sobelProducts(a, b, c, off + inner0, inner1 - inner0, pxx + inner0, pxy + inner0,
                    pyy + inner0);
    }
    for (int j = j0; j < inner0; ++j) border(j, 1, 0, 1);  // image column 0
    for (int j = std::max(inner1, j0); j < j1; ++j) {
      border(j, cols - 2, cols - 1, cols - 2);  // image column cols - 1
    }
    const auto mirror = [&](int j) {  // a column outside the image
      const int source = reflect101(off + j, cols) - off;
      pxx[j] = pxx[source];
      pxy[j] = pxy[source];
      pyy[j] = pyy[source];
    };
    for (int j = 0; j < j0; ++j) mirror(j);
    for (int j = j1; j < lw; ++j) mirror(j);
  }
}

void CornerStrengthMap::horizontalBoxSums(const cv::Rect& n) {
  const int r = block_size_ / 2;
  const int lw = n.width + 2 * r, lh = n.height + 2 * r;
  const auto hsize = static_cast<std::size_t>(n.width * lh);
  hxx_.resize(hsize);
  hxy_.resize(hsize);
  hyy_.resize(hsize);
  const int w = n.width;
  for (int i = 0; i < lh; ++i) {
    const float* pxx = &xx_[static_cast<std::size_t>(i * lw)];
    const float* pxy = &xy_[static_cast<std::size_t>(i * lw)];
    const float* pyy = &yy_[static_cast<std::size_t>(i * lw)];
    float* qxx = &hxx_[static_cast<std::size_t>(i * w)];
    float* qxy = &hxy_[static_cast<std::size_t>(i * w)];
    float* qyy = &hyy_[static_cast<std::size_t>(i * w)];
    std::copy(pxx, pxx + w, qxx);
    std::copy(pxy, pxy + w, qxy);
    std::copy(pyy, pyy + w, qyy);
    for (int d = 1; d < block_size_; ++d) addRows(qxx, qxy, qyy, pxx + d, pxy + d, pyy + d, w);
  }
}

void CornerStrengthMap::verticalBoxSumsAndMinEigen(const cv::Rect& n) {
  const int w = n.width;
  a_.resize(static_cast<std::size_t>(w));
  b_.resize(static_cast<std::size_t>(w));
  c_.resize(static_cast<std::size_t>(w));
  float* sa = a_.data();
  float* sb = b_.data();
  float* sc = c_.data();
  for (int i = 0; i < n.height; ++i) {
    const float* qxx = &hxx_[static_cast<std::size_t>(i * w)];
    const float* qxy = &hxy_[static_cast<std::size_t>(i * w)];
    const float* qyy = &hyy_[static_cast<std::size_t>(i * w)];
    std::copy(qxx, qxx + w, sa);
    std::copy(qxy, qxy + w, sb);
    std::copy(qyy, qyy + w, sc);
    for (int d = 1; d < block_size_; ++d)
      addRows(sa, sb, sc, qxx + d * w, qxy + d * w, qyy + d * w, w);
    minEigenvalues(sa, sb, sc, scale2_, w, map_.ptr<float>(n.y + i) + n.x);
  }
}

}  // namespace walkvio::vision
