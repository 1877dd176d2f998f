// The replay page (sim/replay/replay_page.h): one HTML file holding three.js and OrbitControls as
// base64 data: URLs, the script and the data, with the data's '<' escaped so that nothing in it
// can end its <script>; base64 itself against RFC 4648's vectors.
#include "sim/replay/replay_page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/replay/base64.h"

namespace asr::sim {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Base64, EncodesTheRfcVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ReplayPage, HoldsThreeJsTheScriptAndTheDataAndNothingEndsItsScripts) {
  const std::string data = R"({"title":"a </script><!-- b","views":[]})";
  const std::string page = replayPage("C1 <x> & y", data);
  const std::string three =
      fileBytes(std::string(ASR_SOURCE_DIR) + "/third_party/three/three.module.min.js");
  ASSERT_FALSE(three.empty());
  EXPECT_NE(page.find("\"three\": \"data:text/javascript;base64," + base64(three) + "\""),
            std::string::npos);
  const std::string controls =
      fileBytes(std::string(ASR_SOURCE_DIR) + "/third_party/three/OrbitControls.js");
  EXPECT_NE(page.find(base64(controls)), std::string::npos);
  const std::string exporter =
      fileBytes(std::string(ASR_SOURCE_DIR) + "/third_party/three/GLTFExporter.js");
  ASSERT_FALSE(exporter.empty());
  EXPECT_NE(page.find("\"three/addons/exporters/GLTFExporter.js\": \"data:text/javascript;base64," +
                      base64(exporter) + "\""),
            std::string::npos);
  const std::string script = fileBytes(std::string(ASR_SOURCE_DIR) + "/assets/replay/replay.js");
  EXPECT_NE(page.find(script), std::string::npos);
  EXPECT_NE(page.find("<title>C1 &lt;x&gt; &amp; y - asr-sim replay</title>"), std::string::npos);
  EXPECT_NE(page.find(R"({"title":"a \u003c/script>\u003c!-- b","views":[]})"), std::string::npos);
  EXPECT_EQ(page.find("{{"), std::string::npos);  // every placeholder filled
  EXPECT_EQ(page.find("a </script>"), std::string::npos);
}

}  // namespace
}  // namespace asr::sim
