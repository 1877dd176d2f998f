#include "core/ism/voting_space.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace asr::ism {
namespace {

constexpr double kSnap = 1e-6;
constexpr int kMaxCoord = 1 << 20;
constexpr int kRadixBits = 8;

bool lexLess(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

int bitsFor(std::uint64_t range) {
  int bits = 0;
  while (bits < 64 && (range >> bits) != 0) ++bits;
  return bits;
}

// The bin of q = (x + b/2) / b, for |q| < kMaxCoord: the integer nearest q when q is within the
// snap distance of it, else floor(q). Inline and without std::floor or std::round (library calls
// on baseline x86-64): a truncation corrected by one below zero is floor exactly in that range,
// and the nearest integer may differ from round(q) only for q near a half-integer, where neither
// is within the snap distance.
inline int binOfQuotient(double q) {
  double below = static_cast<double>(static_cast<int>(q));
  if (below > q) below -= 1.0;
  const double nearest = q - below >= 0.5 ? below + 1.0 : below;
  return static_cast<int>(std::abs(q - nearest) < kSnap ? nearest : below);
}

}  // namespace

int discretizeToBin(double x, double bin_size) {
  const double q = (x + 0.5 * bin_size) / bin_size;
  if (!(std::abs(q) < kMaxCoord)) {
    throw std::out_of_range("discretizeToBin: bin index " + std::to_string(q) +
                            " is outside the grid");
  }
  return binOfQuotient(q);
}

VotingSpace::VotingSpace(double bin_size) : bin_size_(bin_size) {
  if (!(bin_size > 0.0) || !std::isfinite(bin_size)) {
    throw std::invalid_argument("VotingSpace: bin size must be a positive finite number, got " +
                                std::to_string(bin_size));
  }
}

void VotingSpace::assign(const std::vector<Eigen::Vector3d>& positions) {
  const int n = static_cast<int>(positions.size());
  std::vector<Eigen::Vector3i>& coords = coords_;
  coords.resize(n);
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(kMaxCoord);
  Eigen::Vector3i hi = Eigen::Vector3i::Constant(-kMaxCoord);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double q = (positions[i][a] + 0.5 * bin_size_) / bin_size_;
      if (!(std::abs(q) < kMaxCoord)) {
        throw std::out_of_range("VotingSpace: bin index " + std::to_string(q) +
                                " is outside the grid (vote too far from the origin)");
      }
      coords[i][a] = binOfQuotient(q);
    }
    lo = lo.cwiseMin(coords[i]);
    hi = hi.cwiseMax(coords[i]);
  }
  // A stable LSD radix sort of the items by their packed bin coordinates (relative to the lowest
  // occupied bin, so a few passes suffice): the lexicographic (x, y, z) order, items ascending
  // within a bin.
  int bits[3] = {0, 0, 0};
  for (int a = 0; a < 3 && n > 0; ++a) bits[a] = bitsFor(static_cast<std::uint64_t>(hi[a] - lo[a]));
  std::vector<std::uint64_t>& keys = keys_;
  keys.resize(n);
  for (int i = 0; i < n; ++i) {
    keys[i] = (static_cast<std::uint64_t>(coords[i].x() - lo.x()) << (bits[1] + bits[2])) |
              (static_cast<std::uint64_t>(coords[i].y() - lo.y()) << bits[2]) |
              static_cast<std::uint64_t>(coords[i].z() - lo.z());
  }
  items_.resize(n);
  for (int i = 0; i < n; ++i) items_[i] = i;
  std::vector<int>& buffer = buffer_;
  buffer.resize(n);
  const int total_bits = bits[0] + bits[1] + bits[2];
  int count[1 << kRadixBits];
  for (int shift = 0; shift < total_bits; shift += kRadixBits) {
    std::fill(std::begin(count), std::end(count), 0);
    const std::uint64_t mask = (std::uint64_t{1} << kRadixBits) - 1;
    for (int i = 0; i < n; ++i) ++count[(keys[i] >> shift) & mask];
    int sum = 0;
    for (int& c : count) {
      const int k = c;
      c = sum;
      sum += k;
    }
    for (const int item : items_) buffer[count[(keys[item] >> shift) & mask]++] = item;
    items_.swap(buffer);
  }
  bins_.clear();
  for (int i = 0; i < n; ++i) {
    if (i == 0 || keys[items_[i]] != keys[items_[i - 1]]) {
      if (!bins_.empty()) bins_.back().end = i;
      bins_.push_back(Bin{coords[items_[i]], i, n});
    }
  }
}

int VotingSpace::lowerBound(const Eigen::Vector3i& coords) const {
  const auto it =
      std::lower_bound(bins_.begin(), bins_.end(), coords,
                       [](const Bin& b, const Eigen::Vector3i& c) { return lexLess(b.coords, c); });
  return static_cast<int>(it - bins_.begin());
}

std::pair<int, int> VotingSpace::column(const Eigen::Vector3i& c) const {
  const int first = lowerBound(Eigen::Vector3i(c.x(), c.y(), c.z() - 1));
  int last = first;
  while (last < static_cast<int>(bins_.size()) && bins_[last].coords.x() == c.x() &&
         bins_[last].coords.y() == c.y() && bins_[last].coords.z() <= c.z() + 1) {
    ++last;
  }
  return {first, last};
}

}  // namespace asr::ism
