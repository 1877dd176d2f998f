#pragma once
// The voxel grid in which reference votes are collected (paper Sec. IV-A; docs/original-system.md,
// ISM voting space): cubic bins of edge b centred on integer multiples of b. Built in one go from
// all positions of an ISM's votes and stored sorted, so that a bin's items are one range and the
// bins of a 3×3×3 neighbourhood are nine ranges of bins (the three along z are adjacent in the
// order).

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace asr::ism {

// The bin index of coordinate x (metres) for bin edge b: floor((x + b/2) / b), where a quotient
// within 1e-6 of an integer is snapped to it first (as the original library does).
// Throws std::out_of_range for an index beyond ±2^20 or a non-finite x.
int discretizeToBin(double x, double bin_size);

// A sparse grid of bins over items 0..n-1 placed at given positions.
class VotingSpace {
 public:
  struct Bin {
    Eigen::Vector3i coords;
    int begin = 0;  // the bin's items are items()[begin, end)
    int end = 0;
  };

  // Throws std::invalid_argument unless bin_size is positive and finite.
  explicit VotingSpace(double bin_size);

  // Places item i at positions[i] for every i, replacing what was there (reusing the memory).
  // Bins come ascending by (x, y, z), the items of a bin ascending. Throws std::out_of_range for
  // a bin index beyond ±2^20 (±104 km at b = 0.1 m) or a non-finite position.
  void assign(const std::vector<Eigen::Vector3d>& positions);

  const std::vector<Bin>& bins() const { return bins_; }
  const std::vector<int>& items() const { return items_; }

  // The occupied bins at (c.x, c.y, z) for z in [c.z - 1, c.z + 1]: bins()[first, last), possibly
  // empty.
  std::pair<int, int> column(const Eigen::Vector3i& c) const;

  double binSize() const { return bin_size_; }

 private:
  int lowerBound(const Eigen::Vector3i& coords) const;

  double bin_size_;
  std::vector<Bin> bins_;
  std::vector<int> items_;
  // assign()'s working arrays, kept to reuse their memory
  std::vector<Eigen::Vector3i> coords_;
  std::vector<std::uint64_t> keys_;
  std::vector<int> buffer_;
};

}  // namespace asr::ism
