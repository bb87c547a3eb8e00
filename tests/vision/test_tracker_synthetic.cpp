// Tracker on synthetic images with known motion: a random texture shifted by a known sub-pixel
// amount per frame (left) and by a known disparity (right).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "support/sample_stats.hpp"
#include "synthetic_images.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/vision/corner_strength.hpp"
#include "walkvio/vision/debug_draw.hpp"
#include "walkvio/vision/feature_detection.hpp"
#include "walkvio/vision/feature_tracker.hpp"
#include "walkvio/vision/klt_tracking.hpp"

namespace walkvio::vision {
namespace {

using walkvio::testing::median;

using testing::randomTexture;
using testing::window;

constexpr TimeNs kFramePeriodNs = 50'000'000;  // 20 Hz
const cv::Size kImageSize(640, 480);

CameraModel pinhole() { return CameraModel(CameraIntrinsics{}); }

TEST(TrackerSynthetic, KnownShiftGivesExactTracksMotionAndVelocity) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 3);
  const Eigen::Vector2d shift(1.3, -0.7);  // content motion [px / frame]
  const CameraModel camera = pinhole();
  FeatureTracker tracker(TrackerOptions{}, camera);
  std::map<std::uint64_t, int> previous_length;
  for (int k = 0; k < 12; ++k) {
    const cv::Point2d offset(80.0 - k * shift.x(), 80.0 - k * shift.y());
    const FrameFeatures frame =
        tracker.track(k * kFramePeriodNs, window(texture, offset, kImageSize));
    ASSERT_EQ(frame.status, FrameStatus::kOk);
    EXPECT_EQ(frame.right_status, FrameStatus::kNotProvided);
    EXPECT_EQ(static_cast<int>(frame.features.size()), 150) << "frame " << k << " not replenished";
    std::vector<double> errors;
    std::map<std::uint64_t, int> lengths;
    for (const FeatureObservation& f : frame.features) {
      lengths[f.id] = f.track_length;
      if (f.track_length < 2) continue;
      ASSERT_EQ(previous_length.count(f.id), 1u) << "tracked id " << f.id << " was not in k-1";
      EXPECT_EQ(f.track_length, previous_length[f.id] + 1);
      errors.push_back((f.uv_left - f.uv_left_prev - shift).norm());
      // Pinhole without distortion: velocity = pixel displacement / f / dt exactly.
      const Eigen::Vector2d displacement = f.uv_left - f.uv_left_prev;
      EXPECT_NEAR(f.velocity_left.x(), displacement.x() / camera.intrinsics().fx / 0.05, 1e-6);
      EXPECT_NEAR(f.velocity_left.y(), displacement.y() / camera.intrinsics().fy / 0.05, 1e-6);
    }
    if (k > 0) {
      EXPECT_GE(frame.num_motion_features, 140) << "frame " << k;
      EXPECT_LT(median(errors), 0.05) << "frame " << k;
      EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 0.5) << "frame " << k;
      EXPECT_LT((frame.mean_pixel_motion - shift).norm(), 0.02) << "frame " << k;
    } else {
      EXPECT_EQ(frame.num_motion_features, 0);
      EXPECT_EQ(frame.mean_pixel_motion.norm(), 0.0);
    }
    EXPECT_TRUE(std::is_sorted(frame.features.begin(), frame.features.end(),
                               [](const auto& a, const auto& b) { return a.id < b.id; }));
    previous_length = lengths;
  }
}

TEST(TrackerSynthetic, StereoMatchesAKnownDisparity) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 5);
  const double disparity = 12.25;  // right camera at +x: content appears further left
  const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  for (const int predicted_levels : {1, -1}) {
    TrackerOptions options;
    options.stereo_predicted_levels = predicted_levels;  // -1: never start at the last disparity
    FeatureTracker tracker(options, pinhole(), pinhole(), T_cam0_cam1);
    for (int k = 0; k < 5; ++k) {
      const cv::Point2d offset(80.0 - 0.8 * k, 80.0 + 0.3 * k);
      const cv::Mat left = window(texture, offset, kImageSize);
      const cv::Mat right = window(texture, offset + cv::Point2d(disparity, 0.0), kImageSize);
      const FrameFeatures frame = tracker.track(k * kFramePeriodNs, left, right);
      ASSERT_EQ(frame.right_status, FrameStatus::kOk);
      std::vector<double> errors;
      int with_right_velocity = 0;
      for (const FeatureObservation& f : frame.features) {
        if (!f.has_right) continue;
        errors.push_back((f.uv_right - f.uv_left + Eigen::Vector2d(disparity, 0.0)).norm());
        if (f.velocity_right.norm() > 0.0) ++with_right_velocity;
      }
      EXPECT_EQ(frame.stats.num_stereo, static_cast<int>(errors.size()));
      // Features within 'disparity' px of the left edge cannot be seen in the right image.
      EXPECT_GE(errors.size(), 0.9 * frame.features.size()) << "frame " << k;
      EXPECT_LT(median(errors), 0.05) << "frame " << k;
      if (k > 0) {
        EXPECT_GE(with_right_velocity, 100);
      }
    }
  }
}

TEST(TrackerSynthetic, SwitchesFlowBackAndStereoTrackWork) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 7);
  const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  TrackerOptions options;
  options.flow_back = false;
  options.stereo_track = false;
  FeatureTracker tracker(options, pinhole(), pinhole(), T_cam0_cam1);
  for (int k = 0; k < 3; ++k) {
    const cv::Point2d offset(80.0 - 1.5 * k, 80.0);
    const cv::Mat left = window(texture, offset, kImageSize);
    const cv::Mat right = window(texture, offset + cv::Point2d(8.0, 0.0), kImageSize);
    const FrameFeatures frame = tracker.track(k * kFramePeriodNs, left, right);
    EXPECT_EQ(frame.right_status, FrameStatus::kNotProvided);
    EXPECT_EQ(frame.stats.num_stereo, 0);
    EXPECT_EQ(frame.stats.num_rejected_flow_back, 0);
    if (k > 0) {
      EXPECT_GE(frame.num_motion_features, 140);
      EXPECT_LT((frame.mean_pixel_motion - Eigen::Vector2d(1.5, 0.0)).norm(), 0.02);
    }
  }
  // With the check on, a frame of unrelated content loses its tracks to the check.
  options.flow_back = true;
  FeatureTracker checked(options, pinhole());
  checked.track(0, window(texture, {80.0, 80.0}, kImageSize));
  const FrameFeatures other = checked.track(
      kFramePeriodNs, window(randomTexture(cv::Size(800, 640), 8), {80.0, 80.0}, kImageSize));
  EXPECT_GT(other.stats.num_rejected_flow_back + other.stats.num_lost_klt +
                other.stats.num_rejected_ransac,
            100);
}

TEST(TrackerSynthetic, RansacRejectsAnIndependentlyMovingPatchAndCanBeSwitchedOff) {
  // A sideways-moving camera over four depth bands: each band moves horizontally at its own
  // speed (one epipolar geometry, horizontal lines, and no single homography, so F is unique).
  // A patch moves vertically, against the epipolar geometry.
  const cv::Mat background = randomTexture(cv::Size(800, 640), 11);
  const cv::Mat object = randomTexture(cv::Size(800, 640), 12);
  const std::vector<double> band_shift{3.0, 1.0, 2.0, 0.5};  // [px / frame]
  const Eigen::Vector2d object_shift(0.0, 2.5);
  const cv::Rect patch(220, 150, 200, 180);
  auto frameImage = [&](int k) {
    cv::Mat image(kImageSize, CV_8UC1);
    for (std::size_t b = 0; b < band_shift.size(); ++b) {
      const cv::Rect band(0, static_cast<int>(b) * 120, kImageSize.width, 120);
      window(background, {80.0 - k * band_shift[b], 80.0}, kImageSize)(band).copyTo(image(band));
    }
    const cv::Mat moving =
        window(object, {80.0 - k * object_shift.x(), 80.0 - k * object_shift.y()}, kImageSize);
    moving(patch).copyTo(image(patch));
    return image;
  };
  int rejected_with = 0;
  int wrong_with = 0, wrong_without = 0;
  for (const bool ransac : {true, false}) {
    TrackerOptions options;
    options.ransac = ransac;
    FeatureTracker tracker(options, pinhole());
    for (int k = 0; k < 6; ++k) {
      const FrameFeatures frame = tracker.track(k * kFramePeriodNs, frameImage(k));
      ASSERT_EQ(frame.status, FrameStatus::kOk);
      for (const FeatureObservation& f : frame.features) {
        if (f.track_length < 2) continue;
        // Off the epipolar geometry: vertical motion (the patch moves 2.5 px down).
        if (std::abs(f.uv_left.y() - f.uv_left_prev.y()) > 1.0)
          ++(ransac ? wrong_with : wrong_without);
      }
      if (ransac) rejected_with += frame.stats.num_rejected_ransac;
      if (!ransac) {
        EXPECT_EQ(frame.stats.num_rejected_ransac, 0);
      }
    }
  }
  // Without RANSAC the patch corners survive as tracks against the epipolar geometry; with it
  // they are rejected.
  EXPECT_GE(wrong_without, 50);
  EXPECT_LE(wrong_with, wrong_without / 10);
  EXPECT_GE(rejected_with, 20);
}

TEST(TrackerSynthetic, EqualizeFindsCornersInALowContrastRegion) {
  // Right half: texture with a flat histogram (CLAHE leaves it about as it is). Left half: the
  // same kind of texture squeezed into 0..30 grey, whose corners are below 1 % of the strongest
  // (quality_level) unless CLAHE stretches them.
  cv::Mat image;
  randomTexture(kImageSize, 21).convertTo(image, CV_8UC1);
  const cv::Rect dark(0, 0, 320, 480), bright(320, 0, 320, 480);
  cv::Mat flat;
  cv::equalizeHist(image(bright), flat);
  flat.copyTo(image(bright));
  image(dark).convertTo(image(dark), CV_8UC1, 30.0 / 255.0);
  int dark_plain = 0, dark_equalized = 0;
  for (const bool equalize : {false, true}) {
    TrackerOptions options;
    options.equalize = equalize;
    options.max_cnt = 400;  // room beyond what the bright half holds
    FeatureTracker tracker(options, pinhole());
    const FrameFeatures frame = tracker.track(0, image);
    for (const FeatureObservation& f : frame.features) {
      if (f.uv_left.x() < 300.0) ++(equalize ? dark_equalized : dark_plain);
    }
  }
  EXPECT_LE(dark_plain, 5);
  EXPECT_GE(dark_equalized, 40);
}

TEST(TrackerSynthetic, BadInputGivesAStatusAndLeavesTheTrackerUnchanged) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 31);
  const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  FeatureTracker tracker(TrackerOptions{}, pinhole(), pinhole(), T_cam0_cam1);
  const cv::Mat first = window(texture, {80.0, 80.0}, kImageSize);
  const cv::Mat second = window(texture, {79.0, 80.0}, kImageSize);
  ASSERT_EQ(tracker.track(1000, first, first).status, FrameStatus::kOk);

  EXPECT_EQ(tracker.track(2000, cv::Mat()).status, FrameStatus::kEmptyImage);
  EXPECT_EQ(tracker.track(2000, cv::Mat(240, 320, CV_8UC1, cv::Scalar(7))).status,
            FrameStatus::kWrongImageSize);
  EXPECT_EQ(tracker.track(2000, cv::Mat(480, 640, CV_16UC1, cv::Scalar(7))).status,
            FrameStatus::kWrongImageType);
  EXPECT_EQ(tracker.track(1000, second).status, FrameStatus::kStampNotIncreasing);
  EXPECT_EQ(tracker.track(500, second).status, FrameStatus::kStampNotIncreasing);
  EXPECT_TRUE(tracker.track(500, second).features.empty());

  // Bad right image: the frame is tracked on the left only.
  const FrameFeatures frame = tracker.track(2000, second, cv::Mat(10, 10, CV_8UC1));
  ASSERT_EQ(frame.status, FrameStatus::kOk);
  EXPECT_EQ(frame.right_status, FrameStatus::kWrongImageSize);
  EXPECT_EQ(frame.stats.num_stereo, 0);
  int tracked = 0;
  for (const FeatureObservation& f : frame.features) {
    EXPECT_FALSE(f.has_right);
    if (f.track_length == 2) ++tracked;
  }
  EXPECT_GE(tracked, 140) << "tracks must continue across refused frames";
  const cv::Mat third = window(texture, {78.0, 80.0}, kImageSize);
  EXPECT_EQ(tracker.track(3000, third, cv::Mat()).right_status, FrameStatus::kEmptyImage);

  // Colour input is converted.
  cv::Mat colour;
  cv::cvtColor(window(texture, {77.0, 80.0}, kImageSize), colour, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(tracker.track(4000, colour, colour).status, FrameStatus::kOk);
}

TEST(TrackerSynthetic, FrozenFramesAreRefusedAndAGapRestartsTheTracks) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 37);
  FeatureTracker tracker(TrackerOptions{}, pinhole());
  const cv::Mat first = window(texture, {80.0, 80.0}, kImageSize);
  const FrameFeatures a = tracker.track(0, first);
  ASSERT_EQ(a.status, FrameStatus::kOk);
  // A stuck driver repeats the frame (a copy, not the same buffer): refused, nothing changes.
  for (int k = 1; k <= 3; ++k) {
    const FrameFeatures frozen = tracker.track(k * kFramePeriodNs, first.clone());
    EXPECT_EQ(frozen.status, FrameStatus::kFrozenImage);
    EXPECT_TRUE(frozen.features.empty());
  }
  // One grey level in one pixel is a different frame.
  cv::Mat almost = first.clone();
  almost.at<std::uint8_t>(100, 100) = static_cast<std::uint8_t>(almost.at<std::uint8_t>(100, 100) ^ 1);
  const FrameFeatures b = tracker.track(4 * kFramePeriodNs, almost);
  ASSERT_EQ(b.status, FrameStatus::kOk);
  int continued = 0;
  for (const FeatureObservation& f : b.features) continued += f.track_length == 2 ? 1 : 0;
  EXPECT_GE(continued, 140) << "within max_track_gap_s the tracks continue";

  // After more than max_track_gap_s (0.5 s) without an accepted frame: new tracks only.
  const FrameFeatures c =
      tracker.track(4 * kFramePeriodNs + secondsToNs(0.6), window(texture, {79.0, 80.0}, kImageSize));
  ASSERT_EQ(c.status, FrameStatus::kOk);
  ASSERT_FALSE(c.features.empty());
  for (const FeatureObservation& f : c.features) EXPECT_EQ(f.track_length, 1);
  EXPECT_GT(c.features.front().id, b.features.back().id);

  // Off: a repeated frame is tracked (zero motion).
  TrackerOptions off;
  off.detect_frozen = false;
  FeatureTracker plain(off, pinhole());
  ASSERT_EQ(plain.track(0, first).status, FrameStatus::kOk);
  const FrameFeatures repeated = plain.track(kFramePeriodNs, first);
  ASSERT_EQ(repeated.status, FrameStatus::kOk);
  EXPECT_NEAR(repeated.mean_pixel_motion.norm(), 0.0, 1e-3);
}

TEST(TrackerSynthetic, ResetForgetsTracksButKeepsIdsUnique) {
  const cv::Mat image = window(randomTexture(cv::Size(800, 640), 41), {80.0, 80.0}, kImageSize);
  FeatureTracker tracker(TrackerOptions{}, pinhole());
  const FrameFeatures a = tracker.track(1000, image);
  tracker.reset();
  const FrameFeatures b = tracker.track(500, image);  // earlier stamps are fine after reset
  ASSERT_EQ(b.status, FrameStatus::kOk);
  ASSERT_FALSE(a.features.empty());
  ASSERT_FALSE(b.features.empty());
  EXPECT_GT(b.features.front().id, a.features.back().id);
  for (const FeatureObservation& f : b.features) EXPECT_EQ(f.track_length, 1);
}

TEST(FeatureDetection, MaskGivesLongerTracksPriority) {
  const std::vector<cv::Point2f> points{{100.f, 100.f}, {110.f, 100.f}, {300.f, 300.f}};
  cv::Mat mask;
  const std::vector<bool> keep = applyMinDistanceMask(points, {2, 9, 1}, 30, kImageSize, mask);
  EXPECT_FALSE(keep[0]);  // within 30 px of the longer track 1
  EXPECT_TRUE(keep[1]);
  EXPECT_TRUE(keep[2]);
  EXPECT_EQ(mask.at<unsigned char>(100, 110), 0);
  EXPECT_EQ(mask.at<unsigned char>(100, 150), 255);
  const std::vector<bool> ties = applyMinDistanceMask(points, {4, 4, 4}, 30, kImageSize, mask);
  EXPECT_TRUE(ties[0]);
  EXPECT_FALSE(ties[1]);
}

TEST(FeatureDetection, CornerDetectorGivesTheCornersOfGoodFeaturesToTrack) {
  cv::Mat image;
  randomTexture(kImageSize, 61).convertTo(image, CV_8UC1);
  cv::Mat mask;
  applyMinDistanceMask({{100.f, 100.f}, {400.f, 300.f}, {630.f, 20.f}}, {1, 1, 1}, 30, kImageSize,
                       mask);
  CornerDetector detector;
  for (const int min_dist : {30, 12, 0}) {
    for (const bool with_mask : {true, false}) {
      TrackerOptions options;
      options.min_dist = min_dist;
      const cv::Mat m = with_mask ? mask : cv::Mat();
      std::vector<cv::Point2f> expected;
      cv::goodFeaturesToTrack(image, expected, 150, options.quality_level, options.min_dist, m,
                              options.block_size);
      // Twice: the reused buffers must not change the result.
      for (int repeat = 0; repeat < 2; ++repeat) {
        const std::vector<cv::Point2f> corners = detector.detect(image, m, 150, options);
        ASSERT_EQ(corners.size(), expected.size()) << "min_dist " << min_dist;
        for (std::size_t i = 0; i < corners.size(); ++i) {
          EXPECT_EQ(corners[i], expected[i]) << "corner " << i << ", min_dist " << min_dist;
        }
      }
    }
  }
  EXPECT_TRUE(detector.detect(image, mask, 0, TrackerOptions{}).empty());
}

// The detector evaluates only the free area of the mask; with the dense masks of a full tracker
// (features up to the image border, flat and noisy image parts) it must still give exactly the
// corners of cv::goodFeaturesToTrack.
TEST(FeatureDetection, CornerDetectorMatchesGoodFeaturesToTrackUnderDenseMasks) {
  CornerDetector detector;
  cv::RNG rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    cv::Mat image;
    randomTexture(kImageSize, 100 + static_cast<std::uint64_t>(trial)).convertTo(image, CV_8UC1);
    if (trial % 2 == 1) {
      image(cv::Rect(0, 0, 200, 480)).setTo(90);  // flat: lambda_min 0
      cv::Mat noise(image.size(), CV_8UC1);
      rng.fill(noise, cv::RNG::UNIFORM, 0, 4);
      image(cv::Rect(400, 0, 240, 480)) += noise(cv::Rect(400, 0, 240, 480));
    }
    std::vector<cv::Point2f> points;
    std::vector<int> lengths;
    const int num_points = trial < 4 ? 150 : 400;
    for (int i = 0; i < num_points; ++i) {
      points.emplace_back(rng.uniform(0.0f, 639.0f), rng.uniform(0.0f, 479.0f));
      lengths.push_back(rng.uniform(1, 20));
    }
    points.emplace_back(0.0f, 0.0f);  // discs cut by the image border
    points.emplace_back(639.0f, 479.0f);
    lengths.insert(lengths.end(), {30, 30});
    cv::Mat mask;
    applyMinDistanceMask(points, lengths, 30, kImageSize, mask);
    ASSERT_GT(cv::countNonZero(mask), 0);
    ASSERT_LT(cv::countNonZero(mask), kImageSize.area() / 2) << "trial " << trial;
    for (const int max_count : {8, 150}) {
      TrackerOptions options;
      std::vector<cv::Point2f> expected;
      cv::goodFeaturesToTrack(image, expected, max_count, options.quality_level, options.min_dist,
                              mask, options.block_size);
      const std::vector<cv::Point2f> corners = detector.detect(image, mask, max_count, options);
      ASSERT_EQ(corners.size(), expected.size()) << "trial " << trial;
      ASSERT_FALSE(corners.empty());
      for (std::size_t i = 0; i < corners.size(); ++i) {
        EXPECT_EQ(corners[i], expected[i]) << "trial " << trial << ", corner " << i;
      }
    }
  }
  // A fully occupied mask gives no corners.
  cv::Mat image;
  randomTexture(kImageSize, 3).convertTo(image, CV_8UC1);
  const cv::Mat full(kImageSize, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(detector.detect(image, full, 10, TrackerOptions{}).empty());
}

// CornerStrengthMap against cv::cornerMinEigenVal (float rounding apart), and the same bits for
// a pixel whatever rectangle it is computed in (the detector relies on both).
TEST(CornerStrength, MatchesCornerMinEigenValOnAnyRectangle) {
  cv::RNG rng(11);
  for (const int block_size : {3, 5}) {
    cv::Mat image;
    randomTexture(kImageSize, 21 + static_cast<std::uint64_t>(block_size))
        .convertTo(image, CV_8UC1);
    image(cv::Rect(0, 0, 120, 90)).setTo(77);                   // flat corner: lambda_min 0
    cv::line(image, {300, 0}, {300, 479}, cv::Scalar(255), 3);  // straight edge
    cv::Mat expected;
    cv::cornerMinEigenVal(image, expected, block_size, 3);
    double largest = 0.0;
    cv::minMaxLoc(expected, nullptr, &largest);
    CornerStrengthMap whole;
    whole.setImage(image, block_size);
    whole.compute(cv::Rect(0, 0, kImageSize.width, kImageSize.height));
    const cv::Mat reference = whole.map().clone();
    double min_value = 0.0;
    cv::minMaxLoc(reference, &min_value);
    EXPECT_GE(min_value, 0.0);
    EXPECT_LE(cv::norm(reference, expected, cv::NORM_INF), 2e-6 * largest)
        << "block_size " << block_size;
    CornerStrengthMap parts;
    parts.setImage(image, block_size);
    for (int i = 0; i < 200; ++i) {
      const cv::Rect rect(rng.uniform(-10, kImageSize.width), rng.uniform(-10, kImageSize.height),
                          rng.uniform(1, 90), rng.uniform(1, 40));
      parts.compute(rect);
      const cv::Rect inside = rect & cv::Rect(0, 0, kImageSize.width, kImageSize.height);
      if (inside.empty()) continue;
      ASSERT_EQ(cv::norm(parts.map()(inside), reference(inside), cv::NORM_INF), 0.0)
          << "rectangle " << rect << ", block_size " << block_size;
    }
  }
}

// Two-pass KLT: a prediction the shallow first pass cannot use (here outside the image) is
// retried on the full pyramid from the point's own pixel; good predictions are kept.
TEST(KltTracking, FailedPredictionsRetryOnTheFullPyramid) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 31);
  const cv::Point2f shift(4.3f, -2.6f);
  TrackerOptions options;
  ImagePyramid from, to;
  buildPyramid(window(texture, {80.0, 80.0}, kImageSize), options, from);
  buildPyramid(window(texture, {80.0 - shift.x, 80.0 - shift.y}, kImageSize), options, to);
  std::vector<cv::Point2f> points, predicted;
  std::vector<bool> has_prediction;
  for (int i = 0; i < 40; ++i) {
    points.emplace_back(60.0f + 13.0f * static_cast<float>(i),
                        100.0f + 7.0f * static_cast<float>(i));
    has_prediction.push_back(i % 4 != 3);
    // Predictions 0.36 px off for even i, outside the image for odd i.
    predicted.push_back(i % 2 == 0 ? points.back() + shift + cv::Point2f(0.3f, -0.2f)
                                   : cv::Point2f(-50.0f, 700.0f));
  }
  const KltResult r = trackKltPredicted(from, to, points, predicted, has_prediction, 0, options);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(r.outcome[i], KltOutcome::kOk) << "point " << i;
    EXPECT_LT(cv::norm(r.points[i] - (points[i] + shift)), 0.05) << "point " << i;
  }
}

/// The view of a texture lying on the plane at infinity from a camera rotated by R_cam_ref
/// (p_cam = R_cam_ref p_ref); the texture is seen by the reference camera with the same focal
/// length, centred. Rotation-only views are related by homographies, so the motion of every
/// pixel is known exactly.
cv::Mat rotatedView(const cv::Mat& texture, const CameraModel& camera,
                    const Eigen::Matrix3d& R_cam_ref) {
  const CameraIntrinsics& k = camera.intrinsics();
  Eigen::Matrix3d K, K_texture;
  K << k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0;
  K_texture << k.fx, 0.0, 0.5 * (texture.cols - 1), 0.0, k.fy, 0.5 * (texture.rows - 1), 0.0, 0.0,
      1.0;
  const Eigen::Matrix3d view_to_texture = K_texture * R_cam_ref.transpose() * K.inverse();
  cv::Mat M(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M.at<double>(r, c) = view_to_texture(r, c);
  }
  cv::Mat view;
  cv::warpPerspective(texture, view, M, cv::Size(k.width, k.height),
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
  cv::Mat mono;
  view.convertTo(mono, CV_8UC1);
  return mono;
}

// A camera yawing 8 deg per frame (50-80 px of image motion) tracked with a 1-level pyramid:
// lost without a prediction, tracked to the homography's motion with the gyro's rotation.
TEST(TrackerSynthetic, RotationPredictionTracksFastTurns) {
  const cv::Mat texture = randomTexture(cv::Size(960, 720), 41);
  const CameraModel camera = pinhole();
  const double yaw = 8.0 * kPi / 180.0;
  std::vector<Eigen::Matrix3d> R_cam_ref;
  for (int k = 0; k < 6; ++k) {
    R_cam_ref.push_back(
        Eigen::AngleAxisd(k % 2 == 0 ? 0.0 : yaw, Eigen::Vector3d::UnitY()).toRotationMatrix());
  }
  TrackerOptions options;
  options.pyramid_levels = 1;
  options.predicted_levels = 1;
  FeatureTracker predicted(options, camera), unpredicted(options, camera);
  for (int k = 0; k < 6; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const cv::Mat image = rotatedView(texture, camera, R_cam_ref[i]);
    const Eigen::Matrix3d R_cam_cur_prev =
        k == 0 ? Eigen::Matrix3d::Identity()
               : Eigen::Matrix3d(R_cam_ref[i] * R_cam_ref[i - 1].transpose());
    const FrameFeatures with =
        predicted.track(k * kFramePeriodNs, image, cv::Mat(), R_cam_cur_prev);
    const FrameFeatures without = unpredicted.track(k * kFramePeriodNs, image);
    ASSERT_EQ(with.status, FrameStatus::kOk);
    if (k == 0) continue;
    // Most features stay in view (about 15 % leave per frame); without prediction almost none
    // survive the flow-back check.
    EXPECT_GE(with.num_motion_features, 100) << "frame " << k;
    EXPECT_LE(without.num_motion_features, 20) << "frame " << k;
    std::vector<double> errors;
    for (const FeatureObservation& f : with.features) {
      if (f.track_length < 2) continue;
      const Eigen::Vector3d ray =
          R_cam_cur_prev *
          Eigen::Vector3d((f.uv_left_prev.x() - camera.intrinsics().cx) / camera.intrinsics().fx,
                          (f.uv_left_prev.y() - camera.intrinsics().cy) / camera.intrinsics().fy,
                          1.0);
      const Eigen::Vector2d truth = *camera.project(ray);
      errors.push_back((f.uv_left - truth).norm());
    }
    std::cout << "[rotation] frame " << k << ": tracked " << with.num_motion_features
              << " predicted, " << without.num_motion_features << " unpredicted; error median "
              << median(errors) << " px, max " << *std::max_element(errors.begin(), errors.end())
              << " px\n";
    EXPECT_LE(median(errors), 0.15) << "frame " << k;  // 8-bit views, 1/32 px warp steps
    EXPECT_LE(*std::max_element(errors.begin(), errors.end()), 1.0) << "frame " << k;
  }
}

TEST(TrackerSynthetic, DebugImageDrawsTracksSideBySide) {
  const cv::Mat texture = randomTexture(cv::Size(800, 640), 51);
  const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  FeatureTracker tracker(TrackerOptions{}, pinhole(), pinhole(), T_cam0_cam1);
  const cv::Mat left = window(texture, {80.0, 80.0}, kImageSize);
  const cv::Mat right = window(texture, {90.0, 80.0}, kImageSize);
  const FrameFeatures frame = tracker.track(0, left, right);
  const cv::Mat debug = drawTracks(frame, left, right);
  ASSERT_EQ(debug.type(), CV_8UC3);
  EXPECT_EQ(debug.cols, 2 * left.cols);
  EXPECT_EQ(debug.rows, left.rows);
  // A new feature is drawn red, its right match green.
  const FeatureObservation& f = frame.features.front();
  const cv::Vec3b centre_left = debug.at<cv::Vec3b>(cvRound(f.uv_left.y()), cvRound(f.uv_left.x()));
  EXPECT_EQ(centre_left, cv::Vec3b(0, 0, 255));
  EXPECT_TRUE(drawTracks(frame, cv::Mat()).empty());
  EXPECT_EQ(drawTracks(frame, left).cols, left.cols);
}

TEST(TrackerSynthetic, InvalidOptionsAndRigThrow) {
  TrackerOptions options;
  options.max_cnt = 0;
  EXPECT_THROW(FeatureTracker(options, pinhole()), InvalidArgument);
  options = TrackerOptions{};
  options.window_size = 20;
  EXPECT_THROW(FeatureTracker(options, pinhole()), InvalidArgument);
  options = TrackerOptions{};
  options.max_track_gap_s = 0.0;
  EXPECT_THROW(FeatureTracker(options, pinhole()), InvalidArgument);
  const Se3 leftwards(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.05, 0.0, 0.0));
  EXPECT_THROW(FeatureTracker(TrackerOptions{}, pinhole(), pinhole(), leftwards), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::vision
