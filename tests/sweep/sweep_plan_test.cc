#include "railfreq/sweep/sweep_plan.h"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace railfreq::sweep {
namespace {

ParameterRange Range(const std::string& name, std::vector<double> values) {
  ParameterRange p;
  p.name = name;
  p.values = values;
  for (double v : values) p.texts.push_back(std::to_string(static_cast<int>(v)));
  return p;
}

TEST(SweepPlanTest, CartesianProductWithTheFirstParameterSlowest) {
  const SweepPlan plan({Range("a", {1, 2}), Range("b", {10, 20, 30})});
  EXPECT_EQ(plan.total_points(), 6u);
  EXPECT_EQ(plan.points(), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(plan.Values(0), (std::vector<double>{1, 10}));
  EXPECT_EQ(plan.Values(1), (std::vector<double>{1, 20}));
  EXPECT_EQ(plan.Values(2), (std::vector<double>{1, 30}));
  EXPECT_EQ(plan.Values(3), (std::vector<double>{2, 10}));
  EXPECT_EQ(plan.ValueIndices(5), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(plan.Overrides(4), (std::map<std::string, std::string>{{"a", "2"}, {"b", "20"}}));
  EXPECT_THROW(plan.Values(6), std::out_of_range);
}

TEST(SweepPlanTest, ThreeParametersIndexLikeNestedLoops) {
  const SweepPlan plan({Range("a", {1, 2}), Range("b", {1, 2, 3}), Range("c", {1, 2, 3, 4})});
  std::size_t p = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 4; ++k, ++p) {
        EXPECT_EQ(plan.ValueIndices(p), (std::vector<std::size_t>{i, j, k})) << p;
      }
    }
  }
  EXPECT_EQ(plan.total_points(), p);
}

TEST(SweepPlanTest, ShardsAreDisjointAndTogetherComplete) {
  const std::vector<ParameterRange> params{Range("a", {1, 2}), Range("b", {1, 2, 3, 4, 5})};
  for (int n = 1; n <= 12; ++n) {
    std::set<std::size_t> all;
    std::size_t count = 0;
    for (int i = 1; i <= n; ++i) {
      const SweepPlan plan(params, Shard{i, n});
      for (std::size_t p : plan.points()) {
        EXPECT_EQ(p % static_cast<std::size_t>(n), static_cast<std::size_t>(i - 1));
        all.insert(p);
        ++count;
      }
    }
    EXPECT_EQ(count, 10u) << n;      // disjoint
    EXPECT_EQ(all.size(), 10u) << n; // complete
  }
  EXPECT_TRUE(SweepPlan(params, Shard{11, 12}).points().empty());
  EXPECT_EQ(SweepPlan(params, Shard{2, 3}).points(), (std::vector<std::size_t>{1, 4, 7}));
}

TEST(SweepPlanTest, ShardParsing) {
  const Shard s = Shard::Parse("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.ToString(), "2/4");
  for (const char* bad : {"0/3", "4/3", "a/b", "3", "1/0", "", "/", "1/-2", "1.5/3"}) {
    EXPECT_THROW(Shard::Parse(bad), std::invalid_argument) << bad;
  }
  try {
    Shard::Parse("5/4");
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--shard 5/4: expected i/N with integers 1 <= i <= N (e.g. 2/4)");
  }
}

TEST(SweepPlanTest, RejectsInvalidPlans) {
  EXPECT_THROW(SweepPlan({}), std::invalid_argument);
  EXPECT_THROW(SweepPlan({Range("a", {1}), Range("A", {2})}), std::invalid_argument);
  EXPECT_THROW(SweepPlan({Range("a", {})}), std::invalid_argument);
  EXPECT_THROW(SweepPlan({Range("a", {1})}, Shard{3, 2}), std::invalid_argument);
  std::vector<double> many(1000);  // 1000 x 1000 x 11 points, above the 1e6 limit
  for (std::size_t k = 0; k < many.size(); ++k) many[k] = static_cast<double>(k);
  try {
    SweepPlan({Range("a", many), Range("b", many), Range("c", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11})});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "the sweep has more than 1000000 points");
  }
}

}  // namespace
}  // namespace railfreq::sweep
