#include "core/strategies/covering_tour.h"

#include <limits>
#include <stdexcept>

namespace asr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxGroups = 30;
constexpr double kMaxStates = 2e6;  // the exact plan's tables stay within about 64 MB

std::uint32_t groupsOf(const CoverProblem& p, std::uint32_t items) {
  std::uint32_t g = 0;
  for (int i = 0; i < p.items; ++i)
    if (items >> i & 1u) g |= 1u << p.item_group[i];
  return g;
}

std::uint32_t itemsOfGroups(const CoverProblem& p, std::uint32_t items, std::uint32_t groups) {
  std::uint32_t out = 0;
  for (int i = 0; i < p.items; ++i)
    if ((items >> i & 1u) && (groups >> p.item_group[i] & 1u)) out |= 1u << i;
  return out;
}

double lookCost(const CoverProblem& p, std::uint32_t groups) {
  double c = p.look_cost;
  for (std::size_t g = 0; g < p.group_cost.size(); ++g)
    if (groups >> g & 1u) c += p.group_cost[g];
  return c;
}

void check(const CoverProblem& p) {
  const auto views = static_cast<Eigen::Index>(p.covers.size());
  if (p.items < 0 || p.items > kMaxCoverItems)
    throw std::invalid_argument("covering tour: at most 30 items");
  if (p.travel.rows() != views + 1 || p.travel.cols() != views + 1)
    throw std::invalid_argument("covering tour: travel must be (views + 1) x (views + 1)");
  if (static_cast<int>(p.item_group.size()) != p.items ||
      p.group_cost.size() > static_cast<std::size_t>(kMaxGroups))
    throw std::invalid_argument("covering tour: one group per item, at most 30 groups");
  for (const int g : p.item_group)
    if (g < 0 || g >= static_cast<int>(p.group_cost.size()))
      throw std::invalid_argument("covering tour: an item's group is out of range");
}

// Dynamic programming over (detected items, last view); every step detects something new, so
// masks only grow and are processed in increasing order.
CoveringTour exactPlan(const CoverProblem& p, std::uint32_t target) {
  const int views = static_cast<int>(p.covers.size());
  const std::size_t states = (std::size_t{1} << p.items) * (views + 1);
  std::vector<double> best(states, kInf);
  struct Step {
    std::uint32_t mask = 0;
    int at = 0;
    PlannedLook look;
  };
  std::vector<Step> from(states);
  const auto index = [&](std::uint32_t mask, int at) {
    return static_cast<std::size_t>(mask) * (views + 1) + at;
  };
  best[index(0, 0)] = 0;
  for (std::uint32_t mask = 0; mask < target; ++mask) {
    if ((mask & ~target) != 0) continue;
    for (int at = 0; at <= views; ++at) {
      const double here = best[index(mask, at)];
      if (here == kInf) continue;
      for (int j = 0; j < views; ++j) {
        const std::uint32_t fresh = p.covers[j] & target & ~mask;
        if (fresh == 0) continue;
        const std::uint32_t present = groupsOf(p, fresh);
        // Every non-empty choice of the detectors to run: running fewer may be cheaper when
        // another look runs the others anyway.
        for (std::uint32_t g = present; g != 0; g = (g - 1) & present) {
          const std::uint32_t got = itemsOfGroups(p, fresh, g);
          const double c = here + p.travel(at, j + 1) + lookCost(p, g);
          const std::size_t next = index(mask | got, j + 1);
          if (c < best[next]) best[next] = c, from[next] = {mask, at, {j, g, got}};
        }
      }
    }
  }
  CoveringTour tour;
  tour.exact = true;
  tour.covered = target;
  int end = 0;
  double end_cost = kInf;
  for (int at = 0; at <= views; ++at)
    if (best[index(target, at)] < end_cost) end_cost = best[index(target, at)], end = at;
  tour.cost = target == 0 ? 0.0 : end_cost;
  for (std::uint32_t mask = target; mask != 0;) {
    const Step& s = from[index(mask, end)];
    tour.looks.insert(tour.looks.begin(), s.look);
    mask = s.mask;
    end = s.at;
  }
  return tour;
}

// From where the robot is, the look with the least cost per new item, every detector of them.
CoveringTour greedyPlan(const CoverProblem& p, std::uint32_t target) {
  CoveringTour tour;
  tour.covered = target;
  std::uint32_t mask = 0;
  int at = 0;
  while (mask != target) {
    int best = -1;
    double best_ratio = kInf;
    for (int j = 0; j < static_cast<int>(p.covers.size()); ++j) {
      const std::uint32_t fresh = p.covers[j] & target & ~mask;
      if (fresh == 0) continue;
      const double ratio = (p.travel(at, j + 1) + lookCost(p, groupsOf(p, fresh))) /
                           static_cast<double>(__builtin_popcount(fresh));
      if (ratio < best_ratio) best_ratio = ratio, best = j;
    }
    const std::uint32_t fresh = p.covers[best] & target & ~mask;
    tour.looks.push_back({best, groupsOf(p, fresh), fresh});
    mask |= fresh;
    at = best + 1;
  }
  tour.cost = planCost(p, tour.looks);
  return tour;
}

}  // namespace

double planCost(const CoverProblem& p, const std::vector<PlannedLook>& looks) {
  double c = 0;
  int at = 0;
  for (const PlannedLook& l : looks) {
    c += p.travel(at, l.view + 1) + lookCost(p, l.groups);
    at = l.view + 1;
  }
  return c;
}

CoveringTour planCoveringTour(const CoverProblem& p, double exact_budget) {
  check(p);
  std::uint32_t target = 0;
  for (const std::uint32_t c : p.covers) target |= c;
  target &= (1u << p.items) - 1;
  const double views = static_cast<double>(p.covers.size());
  const double states = static_cast<double>(std::size_t{1} << p.items) * (views + 1);
  const bool small = states * views <= exact_budget && states <= kMaxStates;
  return small ? exactPlan(p, target) : greedyPlan(p, target);
}

}  // namespace asr
