#include "core/ism/voting_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace asr::ism {
namespace {

constexpr double kSnap = 1e-6;
constexpr std::int64_t kCoordBits = 21;
constexpr std::int64_t kCoordOffset = std::int64_t{1} << (kCoordBits - 1);

}  // namespace

int discretizeToBin(double x, double bin_size) {
  double q = (x + 0.5 * bin_size) / bin_size;
  const double nearest = std::round(q);
  if (std::abs(q - nearest) < kSnap) q = nearest;
  return static_cast<int>(std::floor(q));
}

VotingSpace::VotingSpace(double bin_size) : bin_size_(bin_size) {
  if (!(bin_size > 0.0) || !std::isfinite(bin_size)) {
    throw std::invalid_argument("VotingSpace: bin size must be a positive finite number, got " +
                                std::to_string(bin_size));
  }
}

void VotingSpace::clear() {
  bins_.clear();
  index_.clear();
}

std::int64_t VotingSpace::pack(const Eigen::Vector3i& c) {
  // 21 bits per axis cover ±1,048,576 bins (±104 km at b = 0.1 m).
  std::int64_t key = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t v = std::int64_t{c[i]} + kCoordOffset;
    if (v < 0 || v >= (std::int64_t{1} << kCoordBits)) {
      throw std::out_of_range("VotingSpace: bin index " + std::to_string(c[i]) +
                              " is outside the grid (vote too far from the origin)");
    }
    key = (key << kCoordBits) | v;
  }
  return key;
}

void VotingSpace::insert(const Eigen::Vector3d& p, int item) {
  const Eigen::Vector3i c(discretizeToBin(p.x(), bin_size_), discretizeToBin(p.y(), bin_size_),
                          discretizeToBin(p.z(), bin_size_));
  const auto [it, added] = index_.try_emplace(pack(c), static_cast<int>(bins_.size()));
  if (added) bins_.push_back(Bin{c, {}});
  bins_[it->second].items.push_back(item);
}

void VotingSpace::sortBins() {
  std::sort(bins_.begin(), bins_.end(), [](const Bin& a, const Bin& b) {
    return std::lexicographical_compare(a.coords.data(), a.coords.data() + 3, b.coords.data(),
                                        b.coords.data() + 3);
  });
  for (int i = 0; i < static_cast<int>(bins_.size()); ++i) index_[pack(bins_[i].coords)] = i;
}

int VotingSpace::findIndex(const Eigen::Vector3i& coords) const {
  const auto it = index_.find(pack(coords));
  return it == index_.end() ? -1 : it->second;
}

const std::vector<int>* VotingSpace::find(const Eigen::Vector3i& coords) const {
  const int k = findIndex(coords);
  return k < 0 ? nullptr : &bins_[k].items;
}

}  // namespace asr::ism
