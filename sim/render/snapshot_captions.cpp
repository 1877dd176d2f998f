#include "sim/render/snapshot_captions.h"
#include "sim/render/printf_format.h"

#include <algorithm>
#include <cstdint>

#include "core/geometry/angles.h"
#include "sim/render/snapshot_style.h"

namespace asr::sim {
namespace {

std::string joined(const std::vector<std::string>& items, const std::string& none) {
  if (items.empty()) return none;
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::vector<std::string> names(const IdentityCatalogue& catalogue,
                               const std::vector<Detection>& detections) {
  std::vector<std::string> out;
  for (const Detection& d : detections)
    out.push_back(catalogue.typeName(catalogue.typeOf(d.object)) + " #" +
                  catalogue.instanceName(d.object));
  return out;
}

// "prefix: a, b, c" broken into lines of about `width` characters; later lines are indented.
std::vector<TextLine> wrapped(const std::string& prefix, const std::vector<std::string>& items,
                              const std::string& none, std::size_t width = 38) {
  std::vector<TextLine> lines;
  std::string line = prefix + ": ";
  if (items.empty()) return {TextLine(line + none)};
  bool line_has_item = false;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? ", " : "");
    if (line_has_item && line.size() + item.size() > width) {
      lines.emplace_back(line);
      line = "  ";
    }
    line += item;
    line_has_item = true;
  }
  lines.emplace_back(line);
  return lines;
}

void append(std::vector<TextLine>& to, const std::vector<TextLine>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

std::vector<TextLine> header(const StepRecord& step, const std::string& what) {
  return {TextLine(textf("Step %d  |  %s", step.step, what.c_str())),
          TextLine(textf("state %s", step.state.c_str())),
          TextLine(textf("simulated time %.1f s", step.sim_time_s))};
}

std::vector<TextLine> configuration(const std::string& name, const RobotConfiguration& c) {
  return {TextLine(textf("%s (%.2f, %.2f) m, heading %.0f deg", name.c_str(), c.x, c.y,
                         radToDeg(c.heading))),
          TextLine(textf("  pan %.0f deg, tilt %.0f deg", radToDeg(c.pan), radToDeg(c.tilt)))};
}

Rgba8 swatch(const Rgba& c) { return toRgba8(c); }

}  // namespace

std::vector<TextLine> overviewCaption(const StepRecord& step) {
  return stepCaption(step, "overview");
}

std::vector<TextLine> stepCaption(const StepRecord& step, const std::string& what) {
  std::vector<TextLine> lines = header(step, what);
  append(lines, wrapped("searched", typeNames(*step.catalogue, step.searched_types), "-"));
  if (step.direct_search) {
    lines.emplace_back("direct search view", swatch(style::kNextBestView));
    lines.emplace_back(textf("uncovered surface points %zu,", step.uncovered_W.size()));
    lines.emplace_back(textf("  %zu near predictions (circled)", step.promising_W.size()));
  } else if (step.nbv && step.nbv->found) {
    const nbv::RatedView& v = step.nbv->best;
    lines.emplace_back(textf("NBV utility %.3f, reward %.3f", v.utility, v.reward),
                       swatch(style::kNextBestView));
    lines.emplace_back("inverse costs:");
    lines.emplace_back(
        textf("  base %.2f, rotation %.2f", v.costs.base_distance, v.costs.base_rotation));
    lines.emplace_back(
        textf("  pan %.2f, tilt %.2f, recognition %.2f", v.costs.pan, v.costs.tilt, v.recognition));
  } else {
    lines.emplace_back(step.nbv ? "NBV: no view with any utility" : "NBV: not estimated");
  }
  const int inside = static_cast<int>(
      std::count(step.seen_from_nbv.begin(), step.seen_from_nbv.end(), std::uint8_t{1}));
  lines.emplace_back(textf("predicted poses %zu, %d in the NBV", step.predictions->size(), inside));
  if (step.widened_by > 0)
    lines.emplace_back(textf("  widened by %.0f deg (Sec. VII-C)", radToDeg(step.widened_by)));
  lines.emplace_back(textf("active lines of sight %d", step.predictions->lineCounts().active));
  append(lines, wrapped("detected", names(*step.catalogue, step.detected), "nothing"));
  lines.emplace_back(textf("found so far %zu", step.found.size()));
  for (const SceneSnapshot& s : step.scenes) {
    lines.emplace_back(textf("scene %s: confidence %.2f%s", s.name.c_str(), s.confidence,
                             s.complete ? ", complete" : ""),
                       swatch(style::relationColor(static_cast<int>(s.matched.size()), s.missing)));
    lines.emplace_back(textf("  %zu matched, %d missing; presence %.2f, %s", s.matched.size(),
                             s.missing, s.presence, s.asked ? toString(s.verdict) : "not asked"));
  }
  return lines;
}

std::vector<TextLine> overviewLegend() {
  // Short lines: the legend fits a panel's cell in the paper's figures.
  return {{"before the move", swatch(style::kCurrentView)},
          {"NBV view pair", swatch(style::kNextBestView)},
          {"robot: at the reached view"},
          {"active lines of sight", swatch(style::kLineOfSight)},
          {"detected there", swatch(style::kDetected)},
          {"predictions, half size:"},
          {"  coloured inside the NBV"},
          {"relations, all matched", swatch(style::kRelationComplete)},
          {"  .. none matched", swatch(style::kRelationEmpty)}};
}

std::vector<TextLine> topViewCaption(const StepRecord& step) {
  std::vector<TextLine> lines = header(step, "top view");
  append(lines, configuration("before ", step.before));
  if (step.nbv && step.nbv->found) {
    append(lines, configuration("NBV    ", step.nbv->best.configuration));
    lines.emplace_back(textf("%zu iterations, %zu views rated", step.nbv->steps.size(),
                             step.nbv->candidates_rated));
  }
  append(lines, configuration("reached", step.reached));
  return lines;
}

std::vector<TextLine> topViewLegend(const StepRecord& step) {
  std::vector<TextLine> lines;
  if (step.nbv) {
    for (std::size_t k = 0; k < step.nbv->steps.size(); ++k) {
      const nbv::IterationStep& it = step.nbv->steps[k];
      lines.emplace_back(
          textf("iteration %zu: r %.3f m, %zu positions", k, it.hex_radius, it.positions.size()),
          swatch(style::iterationColor(k)));
    }
    lines.emplace_back("  large dot: its best position and view");
  }
  lines.emplace_back("robot before, current view pair", swatch(style::kCurrentView));
  lines.emplace_back("robot reached, NBV view pair", swatch(style::kNextBestView));
  lines.emplace_back("path so far", swatch(style::kPath));
  lines.emplace_back("occupied", swatch(style::kMapOccupied));
  lines.emplace_back("too close to an obstacle", swatch(style::kMapInflated));
  return lines;
}

std::vector<TextLine> cameraCaption(const StepRecord& step, const std::string& which) {
  return {TextLine(textf("Step %d  |  %s camera at the reached view", step.step, which.c_str())),
          TextLine("detected: " + joined(names(*step.catalogue, step.detected), "nothing"))};
}

std::string contactSheetLabel(const StepRecord& step) {
  std::string label = textf("Step %d, t = %.0f s: ", step.step, step.sim_time_s);
  if (step.direct_search)
    label += "direct-search view";
  else if (step.nbv && step.nbv->found)
    label += textf("next-best view, U = %.2f", step.nbv->best.utility);
  else
    label += "view";
  return label + "; searched: " + joined(typeNames(*step.catalogue, step.searched_types), "-") +
         "; detected: " + joined(names(*step.catalogue, step.detected), "nothing");
}

}  // namespace asr::sim
