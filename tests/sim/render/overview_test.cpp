// overview.png: the framing keeps the configured direction and fills the picture with the room,
// every furniture piece and object is labelled, labels stay inside and apart, and the same
// scenario gives the same picture.
#include "sim/render/overview.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

constexpr int kWidth = 1280, kHeight = 720;  // the scenarios' render size

// A scenario of scenarios/ and what draws it, loaded once per name.
struct Drawn {
  MeshLibrary library;
  Scenario scenario;
  Renderer renderer{kWidth, kHeight};
  SceneMeshes meshes{renderer, library};
};

// Never destroyed: with several GL contexts alive, tearing them down in exit handlers crashes
// inside OSMesa; the process's end frees them.
Drawn& drawn(const std::string& name) {
  static auto* const cache = new std::map<std::string, std::unique_ptr<Drawn>>();
  auto& d = (*cache)[name];
  if (!d) {
    d = std::make_unique<Drawn>();
    d->scenario = loadCheckedScenario(std::string(ASR_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                                      d->library);
  }
  return *d;
}

// Rows (or columns) of nothing but background, as a share of all rows (columns).
double blankShare(const Image& image, bool rows) {
  const int lines = rows ? image.height : image.width;
  const int along = rows ? image.width : image.height;
  int blank = 0;
  for (int i = 0; i < lines; ++i) {
    bool empty = true;
    for (int j = 0; j < along && empty; ++j) {
      const Rgba8 p = rows ? image.at(j, i) : image.at(i, j);
      empty = std::min({p.r, p.g, p.b}) >= 250;
    }
    blank += empty ? 1 : 0;
  }
  return static_cast<double>(blank) / lines;
}

std::vector<Eigen::Vector2d> projected(const std::vector<Eigen::Vector3d>& points,
                                       const OverviewView& view, int width, int height) {
  const RenderCamera camera = RenderCamera::lookAt(view.eye_W, view.target_W, view.fovy,
                                                   double(width) / height, 0.05, 100.0);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : points) out.push_back(camera.pixelOf(p, width, height).value());
  return out;
}

TEST(FramedView, KeepsTheDirectionAndFillsTheFrame) {
  // A flat 10 x 8 m room, 0.5 m high, seen from its -y side and a little from the left.
  std::vector<Eigen::Vector3d> room;
  for (double x : {0.0, 10.0})
    for (double y : {0.0, 8.0})
      for (double z : {0.0, 0.5}) room.emplace_back(x, y, z);
  const OverviewView base{{3.0, -4.0, 9.0}, {5.0, 4.0, 0.5}, 60.0 * M_PI / 180};
  const int width = 640, height = 360;
  const double margin = 10;
  const OverviewView v = framedView(room, base, width, height, margin);
  EXPECT_TRUE((v.target_W - v.eye_W)
                  .normalized()
                  .isApprox((base.target_W - base.eye_W).normalized(), 1e-6));
  EXPECT_EQ(v.fovy, base.fovy);

  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Eigen::Vector2d& p : projected(room, v, width, height)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // The wide room binds left and right at the margin; top and bottom keep equal space.
  EXPECT_NEAR(lo.x(), margin, 0.5);
  EXPECT_NEAR(hi.x(), width - margin, 0.5);
  EXPECT_GT(lo.y(), margin);
  EXPECT_NEAR(lo.y(), height - hi.y(), 0.5);
}

TEST(FramedView, ATallSetBindsTopAndBottom) {
  const std::vector<Eigen::Vector3d> mast{{0, 0, 0}, {0, 0, 3}, {0.2, 0, 0}, {0.2, 0, 3}};
  const OverviewView base{{0.1, -5.0, 1.5}, {0.1, 0.0, 1.5}, 40.0 * M_PI / 180};
  const OverviewView v = framedView(mast, base, 400, 300, 20);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Eigen::Vector2d& p : projected(mast, v, 400, 300)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(lo.y(), 20, 0.5);
  EXPECT_NEAR(hi.y(), 280, 0.5);
  EXPECT_NEAR(lo.x(), 400 - hi.x(), 0.5);
}

TEST(FramedView, NeedsPointsAndRoomInsideTheMargins) {
  const OverviewView base{{0, -5, 5}, {0, 0, 0}, 1.0};
  EXPECT_THROW(framedView({}, base, 100, 100, 5), std::invalid_argument);
  EXPECT_THROW(framedView({{0, 0, 0}}, base, 100, 100, 5), std::invalid_argument);
  const std::vector<Eigen::Vector3d> two{{0, 0, 0}, {1, 1, 0}};
  EXPECT_THROW(framedView(two, base, 8, 100, 4), std::invalid_argument);  // nothing left
  EXPECT_THROW(framedView(two, base, 100, 100, -1), std::invalid_argument);
  EXPECT_NO_THROW(framedView(two, base, 9, 100, 4));
}

// On the real renders: C2's configured camera left 37 % of the columns and a third of the rows
// white. Framed, the room spans the width up to the margins (2.8 % of the columns); the rows
// left white are what a wide room leaves in a 16:9 picture from the configured direction (16 %
// for C2, 24 % for C1).
TEST(Overview, TheRoomFillsThePicture) {
  for (const auto& [name, number, blank_rows] :
       {std::tuple{"C2", 5, 0.2}, std::tuple{"C1", 1, 0.3}}) {
    Drawn& d = drawn(name);
    const Constellation& c = *d.scenario.findConstellation(number);
    const OverviewView framed = framedOverviewView(d.scenario, c, d.meshes, kWidth, kHeight);
    const Image scene =
        renderOverviewScene(d.renderer, d.meshes, d.scenario, c, framed, kWidth, kHeight);
    EXPECT_LT(blankShare(scene, false), 0.04) << name;
    EXPECT_LT(blankShare(scene, true), blank_rows) << name;
    const Image configured = renderOverviewScene(d.renderer, d.meshes, d.scenario, c,
                                                 defaultOverviewView(d.scenario), kWidth, kHeight);
    EXPECT_GT(blankShare(configured, false) + blankShare(configured, true),
              blankShare(scene, false) + blankShare(scene, true) + 0.2)
        << name;
  }
}

TEST(Overview, LabelsEveryFurniturePieceObjectAndMetre) {
  Drawn& d = drawn("C2");
  const Constellation& c = *d.scenario.findConstellation(5);
  const OverviewPicture picture =
      renderOverview(d.renderer, d.meshes, d.scenario, c, kWidth, kHeight);
  std::multiset<std::string> furniture, objects, metres;
  for (const PlacedLabel& l : picture.labels) {
    ASSERT_EQ(l.lines.size(), l.kind == LabelKind::Title || l.kind == LabelKind::Legend ? 2u : 1u);
    const std::string& text = l.lines.front().text;
    if (l.kind == LabelKind::Furniture) furniture.insert(text);
    if (l.kind == LabelKind::Object) {
      objects.insert(text);
      EXPECT_TRUE(l.leader_to_px.has_value()) << text;  // objects are found by their leader
    }
    if (l.kind == LabelKind::Metre) metres.insert(text);
    if (l.kind == LabelKind::Title) {
      EXPECT_EQ(text, "C2, constellation 5: 7 objects");
      EXPECT_EQ(l.lines[1].text.rfind("robot start (", 0), 0u) << l.lines[1].text;
    }
  }
  for (const Furniture& f : d.scenario.world.furniture) EXPECT_EQ(furniture.count(f.name), 1u);
  EXPECT_EQ(furniture.size(), d.scenario.world.furniture.size());
  ASSERT_EQ(c.objects.size(), 7u);
  for (const PlacedObject& o : c.objects) EXPECT_GE(objects.count(o.type), 1u) << o.type;
  EXPECT_EQ(objects.size(), c.objects.size());
  // 0 to 10 m along x, 0 to 8 m along y; the first of each names its axis.
  EXPECT_EQ(metres.count("x 0 m"), 1u);
  EXPECT_EQ(metres.count("y 0 m"), 1u);
  EXPECT_EQ(metres.count("10"), 1u);
  EXPECT_EQ(metres.count("8"), 2u);
  EXPECT_EQ(metres.count("9"), 1u);
  EXPECT_EQ(metres.size(), 11u + 9u);
}

TEST(Overview, LabelsStayInsideAndApart) {
  for (const auto& [name, number] : {std::pair{"C2", 5}, std::pair{"C1", 1}}) {
    Drawn& d = drawn(name);
    const Constellation& c = *d.scenario.findConstellation(number);
    const OverviewPicture picture =
        renderOverview(d.renderer, d.meshes, d.scenario, c, kWidth, kHeight);
    const auto& labels = picture.labels;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      EXPECT_TRUE(labels[i].box.insideImage(kWidth, kHeight)) << labels[i].lines.front().text;
      for (std::size_t j = i + 1; j < labels.size(); ++j) {
        EXPECT_EQ(labels[i].box.overlapArea(labels[j].box), 0)
            << name << ": " << labels[i].lines.front().text << " and "
            << labels[j].lines.front().text;
      }
    }
    // Each leader ends on its object in a dot of the labels' ink.
    const Image image = overviewCanvas(picture).raster();
    for (const PlacedLabel& l : labels) {
      if (!l.leader_to_px) continue;
      const Rgba8 p =
          image.at(static_cast<int>(l.leader_to_px->x()), static_cast<int>(l.leader_to_px->y()));
      EXPECT_LT(std::max({p.r, p.g, p.b}), 90) << name << ": " << l.lines.front().text;
    }
  }
}

TEST(Overview, SameScenarioSamePicture) {
  Drawn& d = drawn("C2");
  const Constellation& c = *d.scenario.findConstellation(5);
  const Image a =
      overviewCanvas(renderOverview(d.renderer, d.meshes, d.scenario, c, kWidth, kHeight)).raster();
  const Image b =
      overviewCanvas(renderOverview(d.renderer, d.meshes, d.scenario, c, kWidth, kHeight)).raster();
  EXPECT_TRUE(a == b);
}

// A camera in a wall's vertical plane sees the wall edge-on, as a thin post (C2's inner wall
// used to be): every scenario's overview camera stands at least 0.5 m off each inner wall's plane.
TEST(Overview, NoScenarioSeesAnInnerWallEdgeOn) {
  int walls = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(ASR_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    Drawn& d = drawn(entry.path().stem().string());
    const Constellation& c = d.scenario.constellations.front();
    const OverviewView v = framedOverviewView(d.scenario, c, d.meshes, kWidth, kHeight);
    for (const WallSegment& w : d.scenario.world.walls) {
      const Eigen::Vector2d along = (w.to - w.from).normalized();
      const Eigen::Vector2d normal(-along.y(), along.x());
      EXPECT_GT(std::abs(normal.dot(v.eye_W.head<2>() - w.from)), 0.5)
          << entry.path().filename() << ": eye " << v.eye_W.transpose();
      ++walls;
    }
  }
  EXPECT_GE(walls, 1);  // C2's
}

}  // namespace
}  // namespace asr::sim
