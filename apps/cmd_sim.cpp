// walkvio sim: generates a simulated quadruped dataset (issue 3; design sections 5, 6, 8).
// Config and model files are found below the data dir: $WALKVIO_DATA_DIR if set, else the
// source tree this binary was built from.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/dataset_writer.hpp"
#include "walkvio/io/motion_profile_yaml.hpp"
#include "walkvio/io/robot_config_yaml.hpp"
#include "walkvio/io/sim_config_yaml.hpp"
#include "walkvio/sim/generator.hpp"

namespace walkvio::apps {
namespace {
namespace fs = std::filesystem;

struct SimOptions {
  std::string path;
  std::string motion;
  std::string out;
  double seconds = 60.0;
  double speed = 0.4;
  std::uint64_t seed = 1;
  std::string robot = "anymal_c";
  bool no_images = false;
  std::string config;
  bool slip = false;
  int blur = 0;
  bool noise_free = false;
  bool force = false;
  std::int64_t world_seed = -1;
  int png_compression = 1;
};

/// A name ("small") maps to <data>/<folder>/<prefix><name>.yaml; anything that looks like a
/// file (ends in .yaml/.yml or exists) is taken as a path.
fs::path resolve(const std::string& value, const fs::path& folder, const std::string& prefix) {
  const fs::path p(value);
  if (p.extension() == ".yaml" || p.extension() == ".yml" || fs::exists(p)) return p;
  const fs::path candidate = dataDir() / folder / (prefix + value + ".yaml");
  if (!fs::exists(candidate)) {
    throw InvalidArgument("'" + value + "': no such file and no " + candidate.string() +
                          " (set WALKVIO_DATA_DIR to the folder holding config/)");
  }
  return candidate;
}

void prepareOutput(const fs::path& out, bool force) {
  if (fs::exists(out) && !fs::is_directory(out)) {
    throw InvalidArgument(out.string() + " exists and is not a directory");
  }
  if (fs::exists(out) && !fs::is_empty(out)) {
    if (!force) throw InvalidArgument(out.string() + " is not empty (use --force to overwrite)");
    fs::remove_all(out / "mav0");
  }
  fs::create_directories(out);
}

/// A \r progress bar on a terminal, else one line every 10 %.
std::function<void(double)> progressPrinter() {
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto next_decile = std::make_shared<int>(1);
  return [tty, next_decile](double f) {
    if (tty) {
      const int width = 40;
      const int filled = static_cast<int>(f * width);
      std::fprintf(stderr, "\r[%s%s] %3d %%",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                   static_cast<int>(f * 100.0));
      if (f >= 1.0) std::fprintf(stderr, "\n");
    } else if (f * 10.0 >= *next_decile) {
      std::fprintf(stderr, "sim: %d %%\n", *next_decile * 10);
      *next_decile = static_cast<int>(f * 10.0) + 1;
    }
  };
}

int runSim(const SimOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  sim::GeneratorConfig c;
  c.seed = o.seed;
  c.duration_s = o.seconds;
  c.path.shape = sim::parsePathShape(o.path);
  c.path.speed_m_s = o.speed;

  std::vector<io::SourceFile> sources;
  const fs::path motion_file = resolve(o.motion, "config/sim", "motion_");
  c.motion = io::loadMotionProfile(motion_file.string());
  c.motion_name = o.motion;
  sources.push_back({"motion_profile", motion_file.string()});
  const fs::path robot_file = resolve(o.robot, "config/robots", "");
  c.robot = io::loadRobotConfig(robot_file.string());
  c.robot_name = o.robot;
  sources.push_back({"robot", robot_file.string()});
  if (!o.config.empty()) {
    c.sensors = io::loadSensorConfig(o.config);
    sources.push_back({"sensors", o.config});
  }
  if (o.noise_free) c.sensors = sim::noiseFree(c.sensors);
  if (o.no_images) c.sensors.camera.enabled = false;
  if (o.blur > 0) c.sensors.camera.blur_samples = o.blur;
  if (o.slip) c.slip.enabled = true;
  if (o.world_seed >= 0) c.world_seed = static_cast<std::uint64_t>(o.world_seed);

  const fs::path out(o.out);
  prepareOutput(out, o.force);
  const sim::Generator generator(c);
  log::info("sim: {} s of {} / {} (robot {}, seed {}, {}) -> {}", o.seconds, o.path, o.motion,
            o.robot, o.seed, generator.hasImages() ? "with images" : "no images", out.string());
  io::DatasetWriteOptions options;
  options.png_compression = o.png_compression;
  options.sources = sources;
  options.progress = progressPrinter();
  const io::DatasetWriteSummary s = io::writeDataset(generator, out, options);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log::info(
      "sim: wrote {} stereo frames, {} IMU, {} joint states, {} ground-truth rows in {:.1f} s",
      s.num_frames, s.num_imu, s.num_joint_states, s.num_ground_truth, wall_s);
  return 0;
}

}  // namespace

Command addSimCommand(CLI::App& root) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* app =
      root.add_subcommand("sim", "Generate a simulated quadruped dataset (EuRoC layout + leg0)");
  app->add_option("--path", o->path, "square, circle or figure8")->required();
  app->add_option("--motion", o->motion, "walking motion: small, large or a profile YAML")
      ->required();
  app->add_option("--out", o->out, "output sequence folder")->required();
  app->add_option("--seconds", o->seconds, "duration [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--speed", o->speed, "commanded speed [m/s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--seed", o->seed, "seed of every random stream")->capture_default_str();
  app->add_option("--robot", o->robot, "anymal_c, anymal_b or a robot YAML")->capture_default_str();
  app->add_flag("--no-images", o->no_images, "no cameras (fast; no cam0/cam1 folders)");
  app->add_option("--config", o->config,
                  "sensor config YAML overriding the defaults (config/sim/sensors.yaml)");
  app->add_flag("--slip", o->slip, "enable random foot slip");
  app->add_option("--blur", o->blur, "motion blur: poses averaged over the exposure")
      ->check(CLI::Range(1, 64));
  app->add_flag("--noise-free", o->noise_free, "no sensor noise, biases or mount vibration");
  app->add_flag("--force", o->force, "overwrite a non-empty output folder");
  app->add_option("--world-seed", o->world_seed, "world seed (default: derived from --seed)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--png-compression", o->png_compression, "PNG compression 0..9")
      ->capture_default_str()
      ->check(CLI::Range(0, 9));
  return Command{app, [o] { return runSim(*o); }};
}

}  // namespace walkvio::apps
