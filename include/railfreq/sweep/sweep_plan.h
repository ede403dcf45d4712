#pragma once
/// The points of a parameter sweep: the Cartesian product of the parameters' values, the
/// first parameter varying slowest. With n_k values of parameter k (K parameters), point
///   p = ((i_1·n_2 + i_2)·n_3 + i_3)… + i_K,   0 ≤ p < P = n_1·n_2·…·n_K,
/// sets parameter k to its value i_k.
/// A shard i/N (1 ≤ i ≤ N) holds the points p with p mod N = i − 1: the N shards of a sweep
/// are disjoint and together hold every point, and each shard's points are spread over the
/// whole parameter space (similar run times). Results carry the global p, so the shards'
/// outputs can be merged (sweep_output.h, MergeShards).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "railfreq/sweep/parameter_range.h"

namespace railfreq::sweep {

struct Shard {
  int index = 1;   ///< i, 1-based
  int count = 1;   ///< N
  /// Parses "i/N" (integers, 1 ≤ i ≤ N).
  /// @throws std::invalid_argument naming the text.
  static Shard Parse(const std::string& text);
  std::string ToString() const;   ///< "i/N"
};

/// Most points a sweep may have (a guard against typos such as 1:2:1000000 twice): 1e6, the
/// limit ParseParameters applies before the values are made (parameter_range.h).
constexpr std::size_t kMaxSweepPoints = kMaxSweepValues;

class SweepPlan {
 public:
  /// @throws std::invalid_argument if `parameters` is empty, names repeat
  ///         (CheckDistinctNames), a parameter has no values, P exceeds kMaxSweepPoints or
  ///         the shard is invalid (1 ≤ index ≤ count).
  explicit SweepPlan(std::vector<ParameterRange> parameters, Shard shard = {});

  const std::vector<ParameterRange>& parameters() const { return parameters_; }
  const Shard& shard() const { return shard_; }
  std::size_t total_points() const { return total_points_; }   ///< P (whole sweep)
  /// Global indices p of this shard's points, ascending (may be empty when N > P).
  const std::vector<std::size_t>& points() const { return points_; }

  /// Value index i_k of each parameter at global point p (p < P).
  std::vector<std::size_t> ValueIndices(std::size_t point) const;
  /// Parameter values at p, in parameter order.
  std::vector<double> Values(std::size_t point) const;
  /// PARAM overrides at p: parameter name → deck text of its value.
  std::map<std::string, std::string> Overrides(std::size_t point) const;

 private:
  std::vector<ParameterRange> parameters_;
  Shard shard_;
  std::size_t total_points_ = 0;
  std::vector<std::size_t> points_;
};

}  // namespace railfreq::sweep
