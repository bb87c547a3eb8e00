#pragma once
// Options of the KLT feature tracker. Field names follow VINS-Fusion's
// config keys where it has one (max_cnt, min_dist, F_threshold, flow_back, equalize); the
// defaults are VINS-Fusion's, except that RANSAC is on (VINS-Fusion ships it switched off) and
// that the KLT runs a 17x17 window to 0.03 px with a single-level back-check instead of 21x21 to
// 0.01 px with two levels: half the KLT time at the same accuracy (docs/frontend.md).
// The stereo sanity check and the disparity prediction are ours. docs/frontend.md lists them.

namespace walkvio::vision {

struct TrackerOptions {
  // Detection (Shi-Tomasi, the corners of cv::goodFeaturesToTrack), replenished every frame up
  // to max_cnt.
  int max_cnt = 150;            ///< features kept per frame (VINS max_cnt)
  int min_dist = 30;            ///< [px] minimum distance between features (VINS min_dist)
  double quality_level = 0.01;  ///< corner strength relative to the strongest corner
  int block_size = 3;           ///< [px] Shi-Tomasi covariance window

  // Pyramidal KLT (cv::calcOpticalFlowPyrLK), frame to frame and left to right.
  int pyramid_levels = 3;            ///< highest pyramid level (0 = no pyramid), VINS maxLevel 3
  int window_size = 17;              ///< [px] square KLT window side (VINS 21; 17 = 2 x 8 + 1 fits
                                     ///< OpenCV's 8-pixel SIMD rows, 21 leaves 5 scalar pixels)
  int klt_max_iterations = 30;       ///< iterations per pyramid level
  double klt_epsilon = 0.03;         ///< [px] iteration stops when the update is below this
  bool flow_back = true;             ///< forward-backward check (VINS flow_back)
  double flow_back_threshold = 0.5;  ///< [px] max distance of the back-tracked point to the start
  int flow_back_pyramid_levels = 0;  ///< back-tracking starts at the start point, so level 0
                                     ///< suffices (VINS: 1 level)
  int border_px = 1;                 ///< [px] tracks closer than this to the image edge are dropped
  int predicted_levels = 1;          ///< pyramid levels of frame-to-frame tracking that starts at a
                                     ///< rotation-predicted position (track() with R_cam_cur_prev);
                                     ///< failures retry on the full pyramid from the previous pixel

  // Outlier rejection: RANSAC on the fundamental matrix between consecutive left frames, on
  // undistorted points expressed in the left camera's ideal pixel frame (fx, fy, cx, cy).
  bool ransac = true;               ///< VINS-Fusion has its rejectWithF call commented out
  double F_threshold = 1.0;         ///< [px] RANSAC inlier distance (VINS F_threshold)
  double ransac_confidence = 0.99;  ///< RANSAC success probability

  // Contrast (VINS equalize): CLAHE on the input images before anything else.
  bool equalize = false;          ///< VINS equalize
  double clahe_clip_limit = 3.0;  ///< CLAHE contrast limit
  int clahe_tile_grid = 8;        ///< CLAHE tiles per image side

  // Stereo: left-to-right KLT (initial guess: the left pixel, or the left pixel plus the
  // feature's disparity at k-1 if it was matched then) with the forward-backward check, then
  // a sanity check on the undistorted points after rotating the right ray into the left camera's
  // orientation: disparity x_left - x_right along the baseline above stereo_min_disparity_px and
  // |vertical disparity| at most stereo_max_vertical_px (a rectified-ish rig, right camera at
  // +x of the left).
  bool stereo_track = true;               ///< match features into the right image when given
  int stereo_predicted_levels = 1;        ///< pyramid levels for a feature matched at k-1, whose
                                          ///< search starts at its previous disparity
                                          ///< (-1: full pyramid from the left pixel always)
  double stereo_min_disparity_px = -1.0;  ///< [px] tolerance for far points and noise
  double stereo_max_vertical_px = 2.0;    ///< [px] max vertical disparity (left fy)

  // Camera faults. A stuck driver repeats its last frame; sensor noise makes two real frames
  // differ in some pixel, so a left image equal to the previous one is refused (kFrozenImage).
  // After a gap (dropped or refused frames) the old tracks would only find wrong matches.
  bool detect_frozen = true;     ///< refuse a left image identical to the previous accepted one
  double max_track_gap_s = 0.5;  ///< [s] longer since the previous accepted frame: re-detect
};

}  // namespace walkvio::vision
