#include "sim/render/vector_canvas.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace asr::sim {
namespace {

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asr-vector-canvas-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

VectorCanvas sample() {
  VectorCanvas c(200, 100);
  c.rectangle(10, 10, 50, 40, {200, 30, 30, 255}, 0, true);
  c.line({0, 90}, {200, 90}, {0, 0, 0, 255}, 2);
  c.disc({150, 30}, 12, {30, 30, 200, 255});
  c.text("views per run", {80, 70}, 14, {20, 20, 20, 255});
  return c;
}

TEST(VectorCanvas, RastersWhatWasDrawn) {
  const Image image = sample().raster();
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 100);
  EXPECT_EQ(image.at(35, 30), (Rgba8{200, 30, 30, 255}));    // inside the rectangle
  EXPECT_EQ(image.at(150, 30), (Rgba8{30, 30, 200, 255}));   // the disc's centre
  EXPECT_EQ(image.at(100, 90), (Rgba8{0, 0, 0, 255}));       // on the line
  EXPECT_EQ(image.at(190, 5), (Rgba8{255, 255, 255, 255}));  // the white canvas
  int ink = 0;  // the text's pixels, between the rectangle and the line
  for (int y = 55; y < 75; ++y)
    for (int x = 80; x < 180; ++x) ink += image.at(x, y).r < 128;
  EXPECT_GT(ink, 60);
}

TEST(VectorCanvas, WritesTheSameFilesEveryTime) {
  const std::string dir = freshDir("same");
  const auto formats = parseFigureFormats("png,svg,pdf");
  const auto first = writeFigure(sample(), dir + "/a", formats);
  const auto second = writeFigure(sample(), dir + "/b", formats);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[1], dir + "/a.svg");
  for (std::size_t i = 0; i < first.size(); ++i)
    EXPECT_EQ(bytesOf(first[i]), bytesOf(second[i])) << first[i];
  EXPECT_NE(bytesOf(first[1]).find("<svg"), std::string::npos);
  EXPECT_EQ(bytesOf(first[2]).rfind("%PDF-", 0), 0u);
  std::filesystem::remove_all(dir);
}

TEST(VectorCanvas, FormatsAreParsedAndBadOnesNamed) {
  EXPECT_EQ(parseFigureFormats("pdf"), std::vector<FigureFormat>{FigureFormat::Pdf});
  EXPECT_EQ(parseFigureFormats("svg,png").size(), 2u);
  for (const std::string bad : {"", "png,", "jpg", "png,png"})
    EXPECT_THROW(parseFigureFormats(bad), std::invalid_argument) << bad;
  EXPECT_STREQ(extensionOf(FigureFormat::Svg), "svg");
  EXPECT_THROW(VectorCanvas(0, 10), std::invalid_argument);
  EXPECT_THROW(VectorCanvas(10, 30000), std::invalid_argument);
}

TEST(VectorCanvas, AnUnwritablePathIsAnError) {
  EXPECT_THROW(sample().write(FigureFormat::Pdf, "/proc/asr-no/x.pdf"), std::runtime_error);
}

}  // namespace
}  // namespace asr::sim
