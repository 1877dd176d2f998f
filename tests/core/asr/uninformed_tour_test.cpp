// The uninformed search's tour on the loop tests' table world: views within the PTU limits on a
// tessellated sphere, stops free, connected, turned towards the table, seeing it from every side,
// in nearest-neighbour order, planned from the map alone.
#include "core/asr/uninformed_tour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/geodesic_sphere.h"
#include "core/scenario/scenario_catalogue.h"
#include "tests/core/asr/fake_robot.h"
#include "tests/core/asr/test_world.h"

namespace asr::testing {
namespace {

struct TourSetup {
  Scenario scenario = tableScenario();
  FakeRobot robot{scenario, scenario.constellations.front(),
                  std::make_shared<const IdentityCatalogue>(catalogueOf(scenario))};
  UninformedSearchParams params;
  Eigen::Vector2d start() const { return {robot.configuration().x, robot.configuration().y}; }
  UninformedTour plan(const OccupancyGrid& floor) const {
    return planUninformedTour(scenario.known(), floor, start(), params);
  }
  UninformedTour plan() const { return plan(robot.occupancyGrid()); }
};

Eigen::Vector3d directionOf(const PanTilt& v) {
  return {std::cos(v.tilt) * std::cos(v.pan), std::cos(v.tilt) * std::sin(v.pan), std::sin(v.tilt)};
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

TEST(TessellatedViews, GeodesicDirectionsWithinThePtuLimitsChained) {
  const PanTiltUnit ptu;  // pan +-20 deg, tilt -45 .. 25 deg
  const double spacing = degToRad(20);
  const auto views = tessellatedViews(ptu, spacing);
  ASSERT_GE(views.size(), 6u);
  // Frequency 4: 63.43 deg / 4 = 15.9 deg <= 20 < 63.43 / 3.
  const auto sphere = geodesicSphere(4);
  for (std::size_t i = 0; i < views.size(); ++i) {
    EXPECT_GE(views[i].pan, ptu.pan_min);
    EXPECT_LE(views[i].pan, ptu.pan_max);
    EXPECT_GE(views[i].tilt, ptu.tilt_min);
    EXPECT_LE(views[i].tilt, ptu.tilt_max);
    const Eigen::Vector3d d = directionOf(views[i]);
    const bool vertex = std::any_of(sphere.begin(), sphere.end(), [&](const Eigen::Vector3d& v) {
      return (v - d).norm() < 1e-9;
    });
    EXPECT_TRUE(vertex) << "view " << i << " is no direction of the sphere";
    for (std::size_t j = i + 1; j < views.size(); ++j)
      EXPECT_GT(angleBetween(d, directionOf(views[j])), degToRad(10)) << i << " " << j;
    // The chain: from the smallest pan on, each next view is the nearest one left in (pan, tilt).
    EXPECT_GE(views[i].pan, views[0].pan);
    if (i + 1 < views.size()) {
      const auto dist = [&](const PanTilt& a) {
        return std::hypot(a.pan - views[i].pan, a.tilt - views[i].tilt);
      };
      for (std::size_t j = i + 2; j < views.size(); ++j)
        EXPECT_LE(dist(views[i + 1]), dist(views[j]) + 1e-12) << i;
    }
  }
  // No gap: every direction the PTU can take is within the spacing of a view.
  for (double pan = ptu.pan_min; pan <= ptu.pan_max + 1e-9; pan += degToRad(2))
    for (double tilt = ptu.tilt_min; tilt <= ptu.tilt_max + 1e-9; tilt += degToRad(2)) {
      double nearest = kPi;
      for (const auto& v : views)
        nearest = std::min(nearest, angleBetween(directionOf({pan, tilt}), directionOf(v)));
      EXPECT_LE(nearest, spacing) << radToDeg(pan) << " " << radToDeg(tilt);
    }
  // The MILD's sphere at half the 20 deg field of view (docs/asr-loop.md): 35 views.
  EXPECT_EQ(tessellatedViews(ptu, degToRad(10)).size(), 35u);
  // A coarser sphere gives fewer views; a spacing must be positive.
  EXPECT_LT(tessellatedViews(ptu, degToRad(40)).size(), views.size());
  EXPECT_THROW(tessellatedViews(ptu, 0.0), std::invalid_argument);
}

TEST(UninformedTour, StopsAreFreeConnectedAndSeeTheTableFromEverySide) {
  const TourSetup t;
  const UninformedTour tour = t.plan();
  ASSERT_FALSE(tour.stops.empty());
  EXPECT_LT(tour.stops.size() * 4, static_cast<std::size_t>(tour.candidates));  // a few points
  EXPECT_EQ(tour.surface_samples, 9 * 4);  // the 2.2 x 0.8 m table top in 0.25 m cells
  EXPECT_EQ(tour.covered_samples, tour.surface_samples);
  EXPECT_GT(tour.covered_targets, 3 * tour.surface_samples);  // most samples from 4 sides
  const OccupancyGrid inflated =
      t.robot.occupancyGrid().inflated(t.scenario.robot.radius + t.params.clearance);
  const auto sphere = tessellatedViews(t.scenario.robot.ptu, degToRad(10));
  EXPECT_EQ(tour.sphere_views, static_cast<int>(sphere.size()));
  int chosen_for = 0;
  bool sides[4] = {false, false, false, false};  // a stop on each side of the table
  for (const TourStop& s : tour.stops) {
    EXPECT_EQ(inflated.stateAt({s.x, s.y}), CellState::Free);
    EXPECT_GE(s.new_targets, t.params.min_new_targets);
    chosen_for += s.new_targets;
    sides[0] |= s.x > 4.1;
    sides[1] |= s.y > 3.4;
    sides[2] |= s.x < 1.9;
    sides[3] |= s.y < 2.6;
    // Turned towards the table: some point of it lies within the views' reach of the heading.
    const double reach = t.scenario.robot.ptu.pan_max + t.scenario.robot.frustum.fovx / 2;
    double closest = kPi;
    for (double x = 1.9; x <= 4.1; x += 0.05)
      for (double y = 2.6; y <= 3.4; y += 0.05)
        closest =
            std::min(closest, std::abs(angleDifference(std::atan2(y - s.y, x - s.x), s.heading)));
    EXPECT_LE(closest, reach);
    // Its views are views of the sphere, in the sphere's order, none looking up.
    ASSERT_FALSE(s.views.empty());
    std::size_t at = 0;
    for (const PanTilt& v : s.views) {
      while (at < sphere.size() && (sphere[at].pan != v.pan || sphere[at].tilt != v.tilt)) ++at;
      EXPECT_LT(at, sphere.size()) << "not a sphere view, or out of order";
      EXPECT_LT(v.tilt, 0.0);
    }
  }
  EXPECT_TRUE(sides[0] && sides[1] && sides[2] && sides[3]);
  EXPECT_EQ(chosen_for, tour.covered_targets);
}

TEST(UninformedTour, VisitsTheStopsByNearestNeighbourFromTheStart) {
  const TourSetup t;
  const UninformedTour tour = t.plan();
  Eigen::Vector2d at = t.start();
  for (std::size_t i = 0; i < tour.stops.size(); ++i) {
    const double d = (Eigen::Vector2d(tour.stops[i].x, tour.stops[i].y) - at).norm();
    for (std::size_t j = i + 1; j < tour.stops.size(); ++j)
      EXPECT_LE(d, (Eigen::Vector2d(tour.stops[j].x, tour.stops[j].y) - at).norm() + 1e-12);
    at = {tour.stops[i].x, tour.stops[i].y};
  }
}

TEST(UninformedTour, IsDeterministicAndIgnoresTheObjects) {
  TourSetup t;
  const UninformedTour a = t.plan();
  t.scenario.constellations.front().objects.clear();
  const UninformedTour b = t.plan();
  ASSERT_EQ(a.stops.size(), b.stops.size());
  for (std::size_t i = 0; i < a.stops.size(); ++i) {
    EXPECT_EQ(a.stops[i].x, b.stops[i].x);
    EXPECT_EQ(a.stops[i].y, b.stops[i].y);
    EXPECT_EQ(a.stops[i].heading, b.stops[i].heading);
    EXPECT_EQ(a.stops[i].views.size(), b.stops[i].views.size());
  }
}

TEST(UninformedTour, NoStopBeyondAWallThatCutsTheRoom) {
  const TourSetup t;
  OccupancyGrid floor = t.robot.occupancyGrid();
  floor.fillBox({4.4, 0.0}, {4.6, 5.0}, CellState::Occupied);
  const UninformedTour tour = t.plan(floor);
  ASSERT_FALSE(tour.stops.empty());
  for (const TourStop& s : tour.stops) EXPECT_LT(s.x, 4.4);
}

TEST(UninformedTour, WallsAroundTheTableHideIt) {
  TourSetup t;
  const auto wall = [](double x0, double y0, double x1, double y1) {
    WallSegment w;
    w.from = {x0, y0};
    w.to = {x1, y1};
    w.height = 2.5;
    return w;
  };
  t.scenario.world.walls = {wall(1.6, 2.3, 4.4, 2.3), wall(4.4, 2.3, 4.4, 3.7),
                            wall(4.4, 3.7, 1.6, 3.7), wall(1.6, 3.7, 1.6, 2.3)};
  const UninformedTour tour = t.plan();
  EXPECT_EQ(tour.covered_samples, 0);
  EXPECT_EQ(tour.covered_targets, 0);
  EXPECT_TRUE(tour.stops.empty());
}

TEST(UninformedTour, RejectsInvalidParameters) {
  TourSetup t;
  t.params.grid_spacing = 0;
  EXPECT_THROW(t.plan(), std::invalid_argument);
  t.params = {};
  t.params.view_spacing = -1.0;
  EXPECT_THROW(t.plan(), std::invalid_argument);
  t.params = {};
  t.params.object_radius = -0.1;
  EXPECT_THROW(t.plan(), std::invalid_argument);
  t.params = {};
  t.params.min_new_targets = 0;
  EXPECT_THROW(t.plan(), std::invalid_argument);
  t.params = {};
  t.params.max_views = 0;
  EXPECT_THROW(t.plan(), std::invalid_argument);
}

}  // namespace
}  // namespace asr::testing
