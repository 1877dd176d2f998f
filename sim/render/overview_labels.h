#pragma once
// The labels of overview.png: each furniture piece's name, each object's type with a leader line
// to it, metre marks along two floor edges, a title and a legend. World points are projected into
// the rendered picture and the labels placed greedily (LabelLayout) so that none covers another,
// a title, a legend or an object.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/scenario/scenario.h"
#include "sim/render/image.h"
#include "sim/render/label_layout.h"
#include "sim/render/render_camera.h"
#include "sim/render/scene_meshes.h"
#include "sim/render/text_overlay.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

enum class LabelKind { Title, Legend, Furniture, Object, Metre };

// A label of a world point.
struct WorldLabel {
  LabelKind kind = LabelKind::Furniture;
  std::string text;
  Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();  // what the label names
  Eigen::AlignedBox3d keep_clear_W;  // drawn geometry no label may cover (empty: none)
};

// Furniture names at the centre of each piece's top, object types at each object's centre (kept
// clear), and the metre marks 0, 1, 2, ... m on the floor just outside the walls of the two floor
// edges nearest a camera looking along `view_direction_W`: the x marks along y = 0 or y = room
// y, the y marks along x = 0 or x = room x. The first mark of each names its axis ("x 0 m").
std::vector<WorldLabel> overviewWorldLabels(const Scenario& scenario,
                                            const Constellation& constellation, SceneMeshes& meshes,
                                            const Eigen::Vector3d& view_direction_W);

// A label as placed in the picture.
struct PlacedLabel {
  LabelKind kind = LabelKind::Title;
  std::vector<TextLine> lines;
  TextPanelStyle style;
  PixelRect box;
  std::optional<Eigen::Vector2d> leader_to_px;  // a line from the box to what it names
};

// Places the title and the legend first, each in the corner of `scene` (the rendered picture the
// labels go on) where it covers the fewest drawn pixels (the title preferring the top left, the
// legend the top right), then the world labels projected with `camera` into the picture: metre
// marks, furniture, objects (kept at a distance, with a leader line). World labels whose point
// lies outside the picture are left out.
std::vector<PlacedLabel> layoutOverviewLabels(const std::vector<TextLine>& title,
                                              const std::vector<TextLine>& legend,
                                              const std::vector<WorldLabel>& labels,
                                              const RenderCamera& camera, const Image& scene);

// Draws the leader lines, then the labels over them, on a canvas of the picture's size.
void drawLabels(VectorCanvas& canvas, const std::vector<PlacedLabel>& labels);

}  // namespace asr::sim
