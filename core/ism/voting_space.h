#pragma once
// The voxel grid in which reference votes are collected (paper Sec. IV-A; ism-original.md 4.3):
// cubic bins of edge b centred on integer multiples of b, stored sparsely in a hash map.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace asr::ism {

// The bin index of coordinate x (metres) for bin edge b: floor((x + b/2) / b), where a quotient
// within 1e-6 of an integer is snapped to it first (as the original library does).
int discretizeToBin(double x, double bin_size);

// A sparse grid of bins, each holding item indices in insertion order.
class VotingSpace {
 public:
  struct Bin {
    Eigen::Vector3i coords;
    std::vector<int> items;
  };

  explicit VotingSpace(double bin_size);

  // Removes all items (keeps the capacity).
  void clear();

  // Appends `item` to the bin containing position p.
  void insert(const Eigen::Vector3d& p, int item);

  // All occupied bins, ascending by (x, y, z) after sortBins().
  const std::vector<Bin>& bins() const { return bins_; }
  void sortBins();

  // The items of the bin at `coords`, or nullptr when it is empty.
  const std::vector<int>* find(const Eigen::Vector3i& coords) const;

  // The index in bins() of the bin at `coords`, or -1 when it is empty.
  int findIndex(const Eigen::Vector3i& coords) const;

  double binSize() const { return bin_size_; }

 private:
  static std::int64_t pack(const Eigen::Vector3i& c);

  double bin_size_;
  std::vector<Bin> bins_;
  std::unordered_map<std::int64_t, int> index_;
};

}  // namespace asr::ism
