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

// A 40 x 40 picture in quarters: red, green / blue, black.
Image checker() {
  Image i(40, 40, {0, 0, 0, 255});
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x)
      i.set(x, y, x < 20 ? Rgba8{255, 0, 0, 255} : Rgba8{0, 255, 0, 255});
  for (int y = 20; y < 40; ++y)
    for (int x = 0; x < 20; ++x) i.set(x, y, {0, 0, 255, 255});
  return i;
}

VectorCanvas sample() {
  VectorCanvas c(200, 100);
  c.rectangle(10, 10, 50, 40, {200, 30, 30, 255}, 0, true);
  c.line({0, 90}, {200, 90}, {0, 0, 0, 255}, 2);
  c.disc({150, 30}, 12, {30, 30, 200, 255});
  c.text("views per run", {80, 70}, 14, {20, 20, 20, 255});
  c.image(checker(), 170, 5, 20, 20);  // at half its size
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

TEST(VectorCanvas, EmbedsAPictureScaledIntoItsRectangle) {
  const Image image = sample().raster();
  EXPECT_EQ(image.at(172, 7), (Rgba8{255, 0, 0, 255}));  // the checker's quarters, 10 px each
  EXPECT_EQ(image.at(188, 7), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(image.at(172, 23), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(image.at(188, 23), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(image.at(168, 7), (Rgba8{255, 255, 255, 255}));   // left of it: the canvas
  EXPECT_EQ(image.at(172, 27), (Rgba8{255, 255, 255, 255}));  // below it
}

TEST(VectorCanvas, RastersAtAScale) {
  const Image image = sample().raster(2.5);
  ASSERT_EQ(image.width, 500);
  ASSERT_EQ(image.height, 250);
  EXPECT_EQ(image.at(2 * 35 + 10, 2 * 30 + 10), (Rgba8{200, 30, 30, 255}));
  EXPECT_EQ(image.at(static_cast<int>(2.5 * 150), 75), (Rgba8{30, 30, 200, 255}));
  EXPECT_THROW(sample().raster(0), std::invalid_argument);
  EXPECT_THROW(sample().raster(200), std::invalid_argument);  // 40000 px wide
}

TEST(VectorCanvas, StartsTransparentWithoutABackground) {
  VectorCanvas c(20, 10, std::nullopt);
  c.rectangle(0, 0, 10, 10, {10, 20, 30, 255}, 0, true);
  const Image image = c.raster();
  EXPECT_EQ(image.at(5, 5), (Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(image.at(15, 5).a, 0);
}

// The measured advance is where the drawn ink ends (to a pixel), and grows with the size.
TEST(VectorCanvas, MeasuresTextAsItDrawsIt) {
  const double advance = textAdvance("HHHH", 20);
  VectorCanvas c(200, 40);
  c.text("HHHH", {10, 30}, 20, {0, 0, 0, 255});
  const Image image = c.raster();
  int last_ink = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y).r < 128) last_ink = std::max(last_ink, x);
  // H's right bearing is a little under a tenth of its advance.
  EXPECT_NEAR(last_ink + 1, 10 + advance, 0.1 * advance / 4 + 1.5);
  EXPECT_GT(textAdvance("views per run", 28), 1.9 * textAdvance("views per run", 14));
  EXPECT_EQ(textAdvance("", 14), 0.0);
}

// Bytes that are not UTF-8 are drawn as '?' and spoil nothing: cairo would otherwise stop
// drawing and measuring for good.
TEST(VectorCanvas, InvalidUtf8SpoilsNothing) {
  EXPECT_DOUBLE_EQ(textAdvance("a\xC3", 14), textAdvance("a?", 14));
  VectorCanvas c(120, 40);
  c.text("a\xC3\xA4\xFF", {5, 30}, 20, {0, 0, 0, 255});
  c.rectangle(100, 0, 20, 40, {200, 30, 30, 255}, 0, true);  // drawn after the text
  const Image image = c.raster();
  EXPECT_EQ(image.at(110, 20), (Rgba8{200, 30, 30, 255}));
  EXPECT_GT(textAdvance("after", 14), 0.0);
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
  EXPECT_NE(bytesOf(first[1]).find("<image"), std::string::npos);  // the picture, embedded
  EXPECT_EQ(bytesOf(first[2]).rfind("%PDF-", 0), 0u);
  std::filesystem::remove_all(dir);
}

// A paged PDF: each page at its canvas's size, in order; the same bytes every time.
TEST(VectorCanvas, WritesSeveralPagesIntoOnePdf) {
  const std::string dir = freshDir("pages");
  const VectorCanvas first = sample();
  VectorCanvas second(120, 300);
  second.rectangle(0, 0, 120, 300, {0, 0, 0, 255}, 0, true);
  VectorCanvas::writePdf({&first, &second, &first}, dir + "/a.pdf");
  VectorCanvas::writePdf({&first, &second, &first}, dir + "/b.pdf");
  const std::string pdf = bytesOf(dir + "/a.pdf");
  EXPECT_EQ(pdf, bytesOf(dir + "/b.pdf"));
  EXPECT_NE(pdf.find("/Count 3"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 120 300 ]"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 200 100 ]"), std::string::npos);
  EXPECT_THROW(VectorCanvas::writePdf({}, dir + "/none.pdf"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.pdf"));
  // One page written alone is one page, not followed by a blank one.
  first.write(FigureFormat::Pdf, dir + "/one.pdf");
  EXPECT_NE(bytesOf(dir + "/one.pdf").find("/Count 1"), std::string::npos);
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
