#pragma once
// The colours of the step pictures (overview, top view, camera images), in one place so the
// pictures and their legends agree.

#include <array>

#include "core/scenario/scenario.h"

namespace asr::sim::style {

inline constexpr Rgba kBackground{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr Rgba kCameraBackground{0.62f, 0.66f, 0.72f, 1.0f};  // beyond the far plane
inline constexpr Rgba kFloor{0.82f, 0.82f, 0.8f, 1.0f};
inline constexpr Rgba kFloorGrid{0.65f, 0.65f, 0.63f, 1.0f};   // 1 m lines on the floor
inline constexpr Rgba kRobot{0.3f, 0.32f, 0.36f, 1.0f};        // the base
inline constexpr Rgba kPtu{0.15f, 0.15f, 0.15f, 1.0f};         // pan-tilt unit and stereo head
inline constexpr Rgba kCurrentView{0.9f, 0.1f, 0.1f, 1.0f};    // the view pair before
inline constexpr Rgba kNextBestView{0.1f, 0.3f, 0.95f, 1.0f};  // the NBV's view pair
inline constexpr float kFrustumFaceAlpha = 0.1f;
inline constexpr Rgba kLineOfSight{0.85f, 0.65f, 0.0f, 1.0f};  // yellow, dark enough on grey
inline constexpr Rgba kDetected{0.0f, 0.75f, 0.85f, 1.0f};     // cyan, unlike relations
inline constexpr Rgba kPath{0.15f, 0.15f, 0.15f, 1.0f};
inline constexpr Rgba kGridLine{0.55f, 0.6f, 0.68f, 1.0f};  // the top view's metre lines
inline constexpr Rgba kOutline{0.0f, 0.0f, 0.0f, 1.0f};
inline constexpr Rgba kRelationComplete{0.1f, 0.8f, 0.1f, 1.0f};  // every object matched
inline constexpr Rgba kRelationEmpty{0.9f, 0.1f, 0.1f, 1.0f};     // none matched
inline constexpr Rgba kGhost{0.2f, 0.45f, 1.0f, 0.4f};  // a reference constellation (Fig. 9)
// Predicted poses outside the NBV keep this much of their type colour (the rest is grey).
inline constexpr float kOutsideSaturation = 0.25f;

// Occupancy map cells.
inline constexpr Rgba kMapFree{0.97f, 0.97f, 0.96f, 1.0f};
inline constexpr Rgba kMapOccupied{0.3f, 0.3f, 0.32f, 1.0f};
inline constexpr Rgba kMapInflated{0.85f, 0.8f, 0.78f, 1.0f};  // free, but too close for the base
inline constexpr Rgba kMapUnknown{0.7f, 0.72f, 0.75f, 1.0f};

// Hexagon-grid samples of NBV iteration k use kIterationColors[k % size] (paper Figs. 4, 5).
inline constexpr std::array<Rgba, 8> kIterationColors{{
    {0.12f, 0.47f, 0.71f, 1.0f},  // blue
    {1.0f, 0.5f, 0.05f, 1.0f},    // orange
    {0.17f, 0.63f, 0.17f, 1.0f},  // green
    {0.84f, 0.15f, 0.16f, 1.0f},  // red
    {0.58f, 0.4f, 0.74f, 1.0f},   // purple
    {0.55f, 0.34f, 0.29f, 1.0f},  // brown
    {0.89f, 0.47f, 0.76f, 1.0f},  // pink
    {0.09f, 0.75f, 0.81f, 1.0f},  // cyan
}};

inline const Rgba& iterationColor(std::size_t k) {
  return kIterationColors[k % kIterationColors.size()];
}

// Colour of a scene's relation lines: green when every object matched, red when none did
// (paper Sec. IV, footnote 2).
inline Rgba relationColor(int matched, int missing) {
  const int total = matched + missing;
  const float t = total > 0 ? static_cast<float>(missing) / static_cast<float>(total) : 1.0f;
  return {kRelationComplete.r + t * (kRelationEmpty.r - kRelationComplete.r),
          kRelationComplete.g + t * (kRelationEmpty.g - kRelationComplete.g),
          kRelationComplete.b + t * (kRelationEmpty.b - kRelationComplete.b), 1.0f};
}

inline Rgba withAlpha(Rgba c, float a) {
  c.a = a;
  return c;
}

}  // namespace asr::sim::style
