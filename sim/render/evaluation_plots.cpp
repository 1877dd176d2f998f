#include "sim/render/evaluation_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include <opencv2/core.hpp>

#include "core/evaluation/batch_statistics.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {
namespace {

const cv::Scalar kInk(30, 30, 30, 255), kGrid(215, 215, 215, 255), kPaper(255, 255, 255, 255);

// Strategy colours (RGBA): ASR blue, asr-paper purple, coverage green, US orange, the oracle
// black, anything else grey.
cv::Scalar strategyColour(const std::string& strategy) {
  if (strategy == "asr") return {31, 119, 180, 255};
  if (strategy == "asr-paper") return {148, 103, 189, 255};
  if (strategy == "coverage") return {44, 160, 44, 255};
  if (strategy == "us") return {230, 120, 20, 255};
  if (strategy == "oracle") return {20, 20, 20, 255};
  return {120, 120, 120, 255};
}

std::string format(const char* f, double v) {
  char text[32];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

// The drawing calls of the plots on the cairo canvas, in OpenCV's geometry types (points and
// rectangles in pixels; colours RGBA). Text sizes are OpenCV's font scales, as the layout was
// made with: DejaVu Sans at 30 px per unit of scale has about the same cap height.
constexpr double kPxPerFontScale = 30.0;
constexpr int kFilled = -1;  // a rectangle's width for its area, as OpenCV's FILLED

CanvasColour colourOf(const cv::Scalar& c) { return {c[0], c[1], c[2], c[3]}; }
CanvasPoint pointOf(const cv::Point& p) { return {double(p.x), double(p.y)}; }

void text(VectorCanvas& m, const std::string& s, cv::Point at, double scale = 0.5,
          const cv::Scalar& colour = kInk) {
  m.text(s, pointOf(at), kPxPerFontScale * scale, colourOf(colour));
}

void line(VectorCanvas& m, cv::Point a, cv::Point b, const cv::Scalar& colour, double width) {
  m.line(pointOf(a), pointOf(b), colourOf(colour), width);
}

// The rectangle's outline `width` px wide, or its area for width kFilled.
void rectangle(VectorCanvas& m, const cv::Rect& r, const cv::Scalar& colour, int width) {
  m.rectangle(r.x, r.y, r.width, r.height, colourOf(colour), width, width == kFilled);
}

void disc(VectorCanvas& m, cv::Point centre, double radius, const cv::Scalar& colour) {
  m.disc(pointOf(centre), radius, colourOf(colour));
}

// The size of `s` at font scale `scale` (height: about the cap height).
cv::Size textSize(const std::string& s, double scale) {
  return {static_cast<int>(std::ceil(textAdvance(s, kPxPerFontScale * scale))),
          static_cast<int>(std::ceil(kCapHeightEm * kPxPerFontScale * scale))};
}

// `s` written upwards with its baseline's start at `at`: a y-axis title.
void verticalText(VectorCanvas& m, const std::string& s, cv::Point at, double scale = 0.5) {
  m.text(s, pointOf(at), kPxPerFontScale * scale, colourOf(kInk), true);
}

// A plot area inside `frame` mapping data (x in [x0, x1], y in [y0, y1]) to pixels.
struct Axes {
  cv::Rect frame;
  double x0, x1, y0, y1;

  cv::Point at(double x, double y) const {
    const double u = x1 > x0 ? (x - x0) / (x1 - x0) : 0.5;
    const double v = y1 > y0 ? (y - y0) / (y1 - y0) : 0.5;
    return {frame.x + static_cast<int>(std::lround(u * frame.width)),
            frame.y + frame.height - static_cast<int>(std::lround(v * frame.height))};
  }
};

// Frame, horizontal grid lines with labels at `y_ticks` and x labels at `x_ticks`.
void drawAxes(VectorCanvas& m, const Axes& a, const std::vector<double>& x_ticks,
              const std::vector<double>& y_ticks, const char* y_format, const std::string& title,
              const std::string& x_label) {
  for (double y : y_ticks) {
    line(m, a.at(a.x0, y) - cv::Point(0, 0), {a.frame.x + a.frame.width, a.at(a.x0, y).y}, kGrid,
         1);
    text(m, format(y_format, y), a.at(a.x0, y) + cv::Point(-52, 5), 0.45);
  }
  for (double x : x_ticks) text(m, format("%g", x), a.at(x, a.y0) + cv::Point(-10, 22), 0.45);
  rectangle(m, a.frame, kInk, 1);
  text(m, title, {a.frame.x, a.frame.y - 12}, 0.6);
  text(m, x_label, {a.frame.x + a.frame.width / 2 - 40, a.frame.y + a.frame.height + 44}, 0.5);
}

void legend(VectorCanvas& m, const std::vector<std::string>& strategies, cv::Point at) {
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    const cv::Point p = at + cv::Point(static_cast<int>(i) * 130, 0);
    rectangle(m, cv::Rect(p.x, p.y - 10, 14, 10), strategyColour(strategies[i]), kFilled);
    text(m,
         strategies[i] == "asr"  ? "ASR"
         : strategies[i] == "us" ? "US"
                                 : strategies[i],
         p + cv::Point(20, 0));
  }
}

std::vector<double> magnitudesOf(const evaluation::BatchSummary& s) {
  std::vector<double> out;
  for (const auto& c : s.cells)
    if (std::find(out.begin(), out.end(), c.magnitude) == out.end()) out.push_back(c.magnitude);
  return out;
}

std::vector<std::string> strategiesOf(const evaluation::BatchSummary& s) {
  std::vector<std::string> out;
  for (const auto& c : s.cells)
    if (std::find(out.begin(), out.end(), c.strategy) == out.end()) out.push_back(c.strategy);
  return out;
}

// The x range: the magnitudes with a margin; one magnitude sits in the middle.
std::pair<double, double> xRange(const std::vector<double>& magnitudes) {
  const auto [lo, hi] = std::minmax_element(magnitudes.begin(), magnitudes.end());
  const double pad = *hi > *lo ? 0.15 * (*hi - *lo) : 0.5;
  return {*lo - pad, *hi + pad};
}

// One point per cell of each strategy, with its interval as a bar (capped or not) and lines
// between a strategy's points; `valueOf` gives a cell's value and interval, or nothing to skip it.
struct PointWithInterval {
  double value, lo, hi;
};
template <class ValueOf>
void drawSeries(VectorCanvas& m, const Axes& a, const evaluation::BatchSummary& summary,
                const std::vector<std::string>& strategies, bool capped, ValueOf valueOf) {
  for (std::size_t k = 0; k < strategies.size(); ++k) {
    const cv::Scalar colour = strategyColour(strategies[k]);
    const int nudge = static_cast<int>(k) * 6 - 3 * static_cast<int>(strategies.size() - 1);
    std::optional<cv::Point> previous;
    for (const auto& c : summary.cells) {
      if (c.strategy != strategies[k]) continue;
      const std::optional<PointWithInterval> v = valueOf(c);
      if (!v) continue;
      const cv::Point p = a.at(c.magnitude, v->value) + cv::Point(nudge, 0);
      const cv::Point lo = a.at(c.magnitude, v->lo) + cv::Point(nudge, 0);
      const cv::Point hi = a.at(c.magnitude, v->hi) + cv::Point(nudge, 0);
      line(m, lo, hi, colour, 2);
      if (capped) {
        line(m, lo - cv::Point(5, 0), lo + cv::Point(5, 0), colour, 2);
        line(m, hi - cv::Point(5, 0), hi + cv::Point(5, 0), colour, 2);
      }
      if (previous) line(m, *previous, p, colour, 2);
      disc(m, p, 5, colour);
      previous = p;
    }
  }
}

}  // namespace

VectorCanvas successRatePlot(const evaluation::BatchSummary& summary, const std::string& title) {
  VectorCanvas m(1000, 480);
  const auto magnitudes = magnitudesOf(summary);
  const auto strategies = strategiesOf(summary);
  text(m, title, {20, 28}, 0.65);
  legend(m, strategies, {20, 56});
  if (magnitudes.empty()) return m;
  const auto [x0, x1] = xRange(magnitudes);
  const std::vector<double> y_ticks{0.0, 0.25, 0.5, 0.75, 1.0};
  for (int panel = 0; panel < 2; ++panel) {
    const Axes a{cv::Rect(80 + panel * 470, 100, 400, 300), x0, x1, 0.0, 1.0};
    drawAxes(m, a, magnitudes, y_ticks, "%.2f",
             panel == 0 ? "all objects found" : "all scenes recognised", "magnitude (factor)");
    drawSeries(m, a, summary, strategies, true,
               [&](const evaluation::CellSummary& c) -> std::optional<PointWithInterval> {
                 if (c.runs == 0) return std::nullopt;
                 const auto ci = panel == 0 ? c.all_objects_ci : c.all_scenes_ci;
                 return PointWithInterval{panel == 0 ? c.allObjectsRate() : c.allScenesRate(),
                                          ci.lo, ci.hi};
               });
  }
  return m;
}

VectorCanvas scoresPlot(const evaluation::BatchSummary& summary, const std::string& title) {
  VectorCanvas m(1000, 480);
  const auto magnitudes = magnitudesOf(summary);
  const auto strategies = strategiesOf(summary);
  text(m, title, {20, 28}, 0.65);
  legend(m, strategies, {20, 56});
  if (magnitudes.empty()) return m;
  const auto [x0, x1] = xRange(magnitudes);
  double top = 1.0;  // of time / coverage
  for (const auto& c : summary.cells)
    if (c.time_vs_coverage.n > 0) top = std::max(top, c.time_vs_coverage.ci95.hi);
  top = std::ceil(top * 4) / 4;
  for (int panel = 0; panel < 2; ++panel) {
    const double y1 = panel == 0 ? 1.0 : top;
    std::vector<double> y_ticks;
    for (int i = 0; i <= 4; ++i) y_ticks.push_back(y1 * i / 4);
    const Axes a{cv::Rect(80 + panel * 470, 100, 400, 300), x0, x1, 0.0, y1};
    drawAxes(m, a, magnitudes, y_ticks, "%.2f",
             panel == 0 ? "efficiency against the oracle" : "time / coverage's time",
             "magnitude (factor)");
    drawSeries(m, a, summary, strategies, false,
               [&](const evaluation::CellSummary& c) -> std::optional<PointWithInterval> {
                 const evaluation::MedianEstimate& e =
                     panel == 0 ? c.efficiency : c.time_vs_coverage;
                 if (e.n == 0) return std::nullopt;
                 return PointWithInterval{e.median, e.ci95.lo, e.ci95.hi};
               });
  }
  text(m,
       "medians with distribution-free 95 % intervals; efficiency = success x T_oracle / "
       "max(T_oracle, T)",
       {80, 470}, 0.45);
  return m;
}

VectorCanvas reliabilityPlot(const evaluation::BatchSummary& summary, const std::string& title) {
  const auto magnitudes = magnitudesOf(summary);
  const auto strategies = strategiesOf(summary);
  const int panels = std::max(1, static_cast<int>(magnitudes.size()));
  VectorCanvas m(1, 1);
  const double title_w = textAdvance(title, kPxPerFontScale * 0.65);
  m = VectorCanvas(std::max({530, static_cast<int>(std::ceil(title_w)) + 40, panels * 470 + 60}),
                   560);
  text(m, title, {20, 28}, 0.65);
  legend(m, strategies, {20, 56});
  int most = 1;  // the largest bin count: the largest point
  for (const auto& c : summary.cells)
    for (const auto& b : c.presence.reliability.bins) most = std::max(most, b.count);
  const std::vector<double> ticks{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  for (std::size_t panel = 0; panel < magnitudes.size(); ++panel) {
    const Axes a{cv::Rect(80 + static_cast<int>(panel) * 470, 100, 340, 340), 0.0, 1.0, 0.0, 1.0};
    drawAxes(m, a, ticks, ticks, "%.1f",
             "magnitude " + format("%g", magnitudes[panel]) + ": share present",
             "predicted probability");
    line(m, a.at(0.0, 0.0), a.at(1.0, 1.0), kGrid, 2);                   // perfect calibration
    std::vector<std::tuple<std::string, cv::Point, cv::Scalar>> labels;  // over every point
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      const cv::Scalar colour = strategyColour(strategies[k]);
      // Strategies side by side, as in drawSeries, so that equal points stay apart; their
      // counts one line apart.
      const cv::Point nudge(static_cast<int>(k) * 6 - 3 * static_cast<int>(strategies.size() - 1),
                            0);
      const cv::Point label_row(0, 14 * static_cast<int>(k));
      const cv::Point right_of_points(3 * static_cast<int>(strategies.size() - 1) + 16, -4);
      for (const auto& c : summary.cells) {
        if (c.strategy != strategies[k] || c.magnitude != magnitudes[panel]) continue;
        std::optional<cv::Point> previous;
        for (const auto& b : c.presence.reliability.bins) {
          if (b.count == 0) continue;
          const cv::Point p = a.at(b.mean_predicted, b.observed_frequency) + nudge;
          if (previous) line(m, *previous, p, colour, 2);
          const int radius =
              3 + static_cast<int>(std::lround(9.0 * std::sqrt(double(b.count) / most)));
          disc(m, p, radius, colour);
          // Right of the largest point any strategy may draw there (radius 12).
          labels.emplace_back("n=" + std::to_string(b.count),
                              p - nudge + right_of_points + label_row, colour);
          previous = p;
        }
      }
    }
    // Labels of points close together would overlap: each goes down a line until it is clear of
    // the ones placed before it.
    std::vector<cv::Rect> placed;
    for (const auto& [label, at, colour] : labels) {
      const int baseline = 3;
      const cv::Size size = textSize(label, 0.4);
      cv::Point where = at;
      const auto box = [&] {
        return cv::Rect(where.x, where.y - size.height, size.width, size.height + baseline);
      };
      for (int tries = 0; tries < 20; ++tries) {
        const cv::Rect b = box();
        if (std::none_of(placed.begin(), placed.end(),
                         [&](const cv::Rect& r) { return (r & b).area() > 0; }))
          break;
        where.y += size.height + baseline + 2;
      }
      placed.push_back(box());
      text(m, label, where, 0.4, colour);
    }
  }
  text(m, "share present against mean predicted probability per bin of 0.1;", {20, 522}, 0.45);
  text(m, "n: predictions in the bin; grey: perfect calibration", {20, 544}, 0.45);
  return m;
}

VectorCanvas viewsPlot(const std::vector<evaluation::RunRecord>& records,
                       const evaluation::BatchSummary& summary, const std::string& title) {
  const auto magnitudes = magnitudesOf(summary);
  const auto strategies = strategiesOf(summary);
  const int panel_w = 420;
  VectorCanvas m(std::max(1, static_cast<int>(strategies.size())) * (panel_w + 80) + 60, 480);
  text(m, title, {20, 28}, 0.65);
  if (magnitudes.empty()) return m;
  const auto [x0, x1] = xRange(magnitudes);
  // One y scale for every panel, so that panels side by side compare at a glance.
  double top = 1.0;
  for (const auto& r : records)
    if (r.placed()) top = std::max(top, static_cast<double>(r.views));
  // Ticks at whole multiples of 1, 2 or 5 times a power of ten, four to six of them.
  const double decade = std::pow(10.0, std::floor(std::log10(top / 4)));
  double step = decade;
  for (const double f : {1.0, 2.0, 5.0, 10.0})
    if (top / (f * decade) <= 5) {
      step = f * decade;
      break;
    }
  const double y1 = std::max(1.0, std::ceil(top / step)) * step;
  std::vector<double> y_ticks;
  for (double y = 0; y <= y1 + 1e-9; y += step) y_ticks.push_back(y);
  for (std::size_t k = 0; k < strategies.size(); ++k) {
    std::map<double, std::vector<double>> views;  // by magnitude, placed runs only
    for (const auto& r : records)
      if (r.strategy == strategies[k] && r.placed()) views[r.magnitude].push_back(r.views);
    const Axes a{cv::Rect(100 + static_cast<int>(k) * (panel_w + 80), 80, panel_w, 320), x0, x1,
                 0.0, y1};
    drawAxes(m, a, magnitudes, y_ticks, "%.0f", strategies[k], "magnitude (factor)");
    verticalText(m, "views per run", {a.frame.x - 58, a.frame.y + a.frame.height / 2 + 45});
    const cv::Scalar colour = strategyColour(strategies[k]);
    const int half = std::max(6, a.frame.width / (6 * static_cast<int>(magnitudes.size()) + 2));
    for (const auto& [magnitude, values] : views) {
      using evaluation::quantile;
      const int x = a.at(magnitude, 0).x;
      const int p10 = a.at(magnitude, quantile(values, 0.1)).y;
      const int p25 = a.at(magnitude, quantile(values, 0.25)).y;
      const int p50 = a.at(magnitude, quantile(values, 0.5)).y;
      const int p75 = a.at(magnitude, quantile(values, 0.75)).y;
      const int p90 = a.at(magnitude, quantile(values, 0.9)).y;
      line(m, {x, p10}, {x, p25}, colour, 2);
      line(m, {x, p75}, {x, p90}, colour, 2);
      line(m, {x - half / 2, p10}, {x + half / 2, p10}, colour, 2);
      line(m, {x - half / 2, p90}, {x + half / 2, p90}, colour, 2);
      rectangle(m, cv::Rect(x - half, p75, 2 * half, std::max(1, p25 - p75)), colour, 2);
      line(m, {x - half, p50}, {x + half, p50}, kInk, 2);
      text(m, "n=" + std::to_string(values.size()), {x - 14, a.frame.y + a.frame.height - 6}, 0.4);
    }
  }
  text(m, "boxes: 25-75 % of the runs, whiskers 10-90 %, black: median; one scale for every panel",
       {20, 470}, 0.45);
  return m;
}

}  // namespace asr::sim
