#include <gtest/gtest.h>

#include <fstream>

#include "support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/euroc_images.hpp"

namespace walkvio::io {
namespace {

namespace fs = std::filesystem;

const fs::path kEuroc = walkvio::testing::fixturesDir() / "euroc_v101_micro";

TEST(EurocImages, SkipsTheFourMissingCam1Images) {
  WALKVIO_REQUIRE_FIXTURE(kEuroc);
  const ImageList cam1 = readEurocImageList((kEuroc / "mav0" / "cam1").string());
  EXPECT_EQ(cam1.images.size(), 95u);
  const std::vector<TimeNs> expected_missing{1403715278012143104, 1403715278062142976,
                                             1403715278112143104, 1403715278162142976};
  EXPECT_EQ(cam1.missing, expected_missing);
  for (const ImageEntry& e : cam1.images) EXPECT_TRUE(fs::is_regular_file(e.path)) << e.path;

  const StereoImageList stereo = readEurocStereoImages(kEuroc.string());
  EXPECT_EQ(stereo.frames.size(), 95u);
  EXPECT_TRUE(stereo.missing_left.empty());
  EXPECT_EQ(stereo.missing_right, expected_missing);
  EXPECT_TRUE(stereo.unpaired.empty());
  EXPECT_EQ(stereo.frames.front().t_ns, 1403715273262142976);
  EXPECT_EQ(stereo.frames.back().t_ns, 1403715277962142976);
  EXPECT_EQ(fs::path(stereo.frames.front().right_path).filename(), "1403715273262142976.png");
  EXPECT_NE(stereo.frames.front().left_path, stereo.frames.front().right_path);
}

fs::path camDir(const std::string& test, const std::string& csv) {
  const fs::path dir = walkvio::testing::makeTempDir(test) / "cam0";
  fs::create_directories(dir / "data");
  std::ofstream(dir / "data.csv") << csv;
  std::ofstream(dir / "data" / "100.png") << "x";
  std::ofstream(dir / "data" / "200.png") << "x";
  return dir;
}

TEST(EurocImages, ReadsWindowsLineEndsAndReportsMissingFiles) {
  const auto dir = camDir("euroc_list",
                          "#timestamp [ns],filename\r\n100,100.png\r\n150,150.png\r\n"
                          "200,200.png\r\n");
  const ImageList list = readEurocImageList(dir.string());
  ASSERT_EQ(list.images.size(), 2u);
  EXPECT_EQ(list.images[1].t_ns, 200);
  EXPECT_EQ(list.missing, std::vector<TimeNs>{150});
}

TEST(EurocImages, AFileNameTooLongForTheFileSystemIsAMissingImage) {
  // Found by fuzzing: std::filesystem threw filesystem_error ("File name too long").
  const auto dir = camDir("euroc_long_name",
                          "#timestamp [ns],filename\n100,100.png\n150," + std::string(300, 'n') +
                              ".png\n200,200.png\n");
  const ImageList list = readEurocImageList(dir.string());
  EXPECT_EQ(list.images.size(), 2u);
  EXPECT_EQ(list.missing, std::vector<TimeNs>{150});
}

TEST(EurocImages, MalformedListsThrowWithTheLine) {
  const auto expectLine = [](const std::string& csv, std::size_t line) {
    try {
      readEurocImageList(camDir("euroc_bad", csv).string());
      ADD_FAILURE() << "no ParseError for\n" << csv;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  };
  // A short row followed by another is a corrupt list; a short LAST row is dropped (see below).
  expectLine("#t,f\n100,100.png\n200 200.png\n300,300.png\n", 3);
  expectLine("#t,f\n100,100.png\nabc,200.png\n", 3);
  expectLine("#t,f\n200,200.png\n100,100.png\n", 3);
  expectLine("#t,f\n100,\n200,200.png\n", 2);
  EXPECT_THROW(readEurocImageList((walkvio::testing::makeTempDir("euroc_none")).string()),
               ParseError);
}

TEST(EurocImages, ACutOffLastRowIsDropped) {
  for (const char* tail : {"200", "200,", "200\n", "200,  \r\n"}) {
    const ImageList list =
        readEurocImageList(camDir("euroc_cut", std::string("#t,f\n100,100.png\n") + tail).string());
    ASSERT_EQ(list.images.size(), 1u) << tail;
    EXPECT_TRUE(list.missing.empty()) << tail;
  }
}

}  // namespace
}  // namespace walkvio::io
