#include "walkvio/io/euroc_images.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>
#include <utility>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"

namespace walkvio::io {
namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

TimeNs parseStamp(const std::string& text, const std::string& file, std::size_t line) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    throw ParseError(file, line, "expected an integer timestamp [ns], got '" + text + "'");
  }
  try {
    return std::stoll(text);
  } catch (const std::out_of_range&) {
    throw ParseError(file, line, "timestamp out of range: '" + text + "'");
  }
}

std::string listSummary(const std::vector<TimeNs>& stamps) {
  std::string out;
  for (std::size_t i = 0; i < stamps.size() && i < 4; ++i) {
    out += (i > 0 ? ", " : "") + std::to_string(stamps[i]);
  }
  if (stamps.size() > 4) out += ", ...";
  return out;
}

/// A recording cut off mid-line leaves a last row without its comma or its file name: that row
/// is dropped with a warning (text_table.hpp's rule for the other CSV files).
void dropIncompleteLastImageRow(std::vector<std::pair<std::size_t, std::string>>& rows,
                                const std::string& file) {
  if (rows.empty()) return;
  const std::string& text = rows.back().second;
  const auto comma = text.find(',');
  if (comma != std::string::npos && !trim(text.substr(comma + 1)).empty()) return;
  log::warn("{}:{}: incomplete last row (no file name; the recording was cut off), row dropped",
            file, rows.back().first);
  rows.pop_back();
}

}  // namespace

ImageList readEurocImageList(const std::string& cam_dir) {
  const fs::path list_path = fs::path(cam_dir) / "data.csv";
  const std::string file = list_path.string();
  std::ifstream in(list_path);
  if (!in) throw ParseError(file, "cannot open image list");
  // The data lines (trimmed, not empty, not a '#' comment) with their 1-based line numbers.
  std::vector<std::pair<std::size_t, std::string>> rows;
  std::string raw;
  for (std::size_t number = 1; std::getline(in, raw); ++number) {
    std::string text = trim(raw);
    if (!text.empty() && text[0] != '#') rows.emplace_back(number, std::move(text));
  }
  dropIncompleteLastImageRow(rows, file);
  ImageList list;
  bool have_previous = false;
  TimeNs previous = 0;
  for (const auto& [line, text] : rows) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) throw ParseError(file, line, "expected '<t_ns>,<file>'");
    const TimeNs t_ns = parseStamp(trim(text.substr(0, comma)), file, line);
    const std::string name = trim(text.substr(comma + 1));
    if (name.empty()) throw ParseError(file, line, "empty file name");
    if (have_previous && t_ns <= previous) {
      throw ParseError(file, line, "timestamps must strictly increase");
    }
    have_previous = true;
    previous = t_ns;
    const fs::path image = fs::path(cam_dir) / "data" / name;
    std::error_code ignored;  // a name the file system refuses (too long, ...) names no file
    if (fs::is_regular_file(image, ignored)) {
      list.images.push_back({t_ns, image.string()});
    } else {
      list.missing.push_back(t_ns);
    }
  }
  if (!list.missing.empty()) {
    log::warn("{}: {} listed image(s) have no file and are skipped (stamps {})", file,
              list.missing.size(), listSummary(list.missing));
  }
  return list;
}

StereoImageList readEurocStereoImages(const std::string& dir) {
  fs::path mav0 = dir;
  if (!fs::is_directory(mav0 / "cam0") && fs::is_directory(mav0 / "mav0")) mav0 /= "mav0";
  const ImageList left = readEurocImageList((mav0 / "cam0").string());
  const ImageList right = readEurocImageList((mav0 / "cam1").string());
  StereoImageList stereo;
  stereo.missing_left = left.missing;
  stereo.missing_right = right.missing;
  std::map<TimeNs, std::string> right_by_stamp;
  for (const ImageEntry& e : right.images) right_by_stamp.emplace(e.t_ns, e.path);
  for (const ImageEntry& e : left.images) {
    const auto it = right_by_stamp.find(e.t_ns);
    if (it == right_by_stamp.end()) {
      stereo.unpaired.push_back(e.t_ns);
      continue;
    }
    stereo.frames.push_back({e.t_ns, e.path, it->second});
    right_by_stamp.erase(it);
  }
  for (const auto& [t_ns, path] : right_by_stamp) stereo.unpaired.push_back(t_ns);
  std::sort(stereo.unpaired.begin(), stereo.unpaired.end());
  if (!stereo.unpaired.empty()) {
    log::warn("{}: {} image(s) without a partner in the other camera are skipped (stamps {})",
              mav0.string(), stereo.unpaired.size(), listSummary(stereo.unpaired));
  }
  return stereo;
}

}  // namespace walkvio::io
