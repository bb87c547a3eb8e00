#pragma once
// Files in OpenCV's FileStorage YAML dialect (VINS-Fusion configs and camera files, EuRoC's
// sensor.yaml): a first line "%YAML:1.0" and matrices tagged !!opencv-matrix. They are read with
// yaml-cpp, not cv::FileStorage: OpenCV 4.6's reader loops forever on some malformed files (three
// such inputs found by fuzzing) and throws cv::Exception or std::length_error on others.

#include <yaml-cpp/yaml.h>

#include <string>

namespace walkvio::io {

/// The YAML document of `path`. A first line starting with "%YAML" must be "%YAML:1.<digits>" or
/// "%YAML 1.<digits>" (else ParseError naming line 1); it is blanked, since YAML 1.2 parsers reject
/// OpenCV's form, and the line count stays so that error lines match the file. Tags such as
/// !!opencv-matrix stay on their nodes (the readers ignore them). Throws ParseError naming the file
/// (and the line) when it cannot be read or parsed, or when the top level is not a map.
YAML::Node loadOpenCvYaml(const std::string& path);

}  // namespace walkvio::io
