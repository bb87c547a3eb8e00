#pragma once
// EuRoC / ASL image lists: <cam>/data.csv with the header "#timestamp [ns],filename" and rows
// "<t_ns>,<file>" naming <cam>/data/<file>. Listed files that do not exist are skipped with a
// warning (the EuRoC excerpt's cam1 list names four missing PNGs); stereo frames pair the two
// cameras by equal stamps.

#include <string>
#include <vector>

#include "walkvio/core/time.hpp"

namespace walkvio::io {

struct ImageEntry {
  TimeNs t_ns = 0;
  std::string path;  ///< <cam>/data/<file>
};

struct ImageList {
  std::vector<ImageEntry> images;  ///< existing files, increasing stamps
  std::vector<TimeNs> missing;     ///< listed stamps whose file does not exist
};

struct StereoImageEntry {
  TimeNs t_ns = 0;
  std::string left_path;
  std::string right_path;
};

struct StereoImageList {
  std::vector<StereoImageEntry> frames;  ///< stamps with an existing image in both cameras
  std::vector<TimeNs> missing_left;      ///< listed in cam0 without a file
  std::vector<TimeNs> missing_right;     ///< listed in cam1 without a file
  std::vector<TimeNs> unpaired;          ///< existing in one camera only
};

/// Reads <cam_dir>/data.csv. Throws walkvio::ParseError (file and line) for an unreadable list,
/// a malformed row or stamps that do not strictly increase.
ImageList readEurocImageList(const std::string& cam_dir);

/// Pairs <mav0>/cam0 and <mav0>/cam1; `dir` is the mav0 folder or the sequence folder holding it.
/// Warns once per camera about missing files and once about unpaired stamps.
StereoImageList readEurocStereoImages(const std::string& dir);

}  // namespace walkvio::io
