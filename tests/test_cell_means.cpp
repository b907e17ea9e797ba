// The one aggregation of stored runs (analysis/cell_means.hpp): a cell's totals are sums
// in task order, means are totals over runs, costs per step totals over steps, and
// pooling adds totals; `table` reads its cells from it.
#include "analysis/cell_means.hpp"

#include <gtest/gtest.h>

#include "analysis/results_table.hpp"

namespace swarmbench {
namespace {

RunRecord run(std::size_t condition, std::size_t variant, double tpd, int steps, bool success) {
  RunRecord r;
  r.condition = condition;
  r.variant = variant;
  r.tpd = tpd;
  r.autd = 2.0 * tpd;
  r.robots = 4;
  r.steps = steps;
  r.success = success;
  r.box_blocked = 1;
  r.wall = 2;
  r.evaluations = 10.0 * steps;
  return r;
}

RunSet two_problems() {
  RunSet s;
  s.experiment = "constructed";
  s.variants = {"a", "b"};
  s.conditions.push_back({"problem=1 screen_cost=0", 1, 4, 2, 16.0, "screen_cost=0", 150, 0.0});
  s.conditions.push_back({"problem=2 screen_cost=0", 2, 4, 2, 16.0, "screen_cost=0", 150, 0.0});
  s.runs = {run(0, 0, 1.0, 10, true), run(0, 0, 3.0, 30, false), run(1, 0, 8.0, 20, true), run(0, 1, 5.0, 10, true)};
  return s;
}

TEST(CellMeans, EveryCellHasItsRunsInTaskOrderAndTheirTotals) {
  const RunSet s = two_problems();
  const auto cells = cells_of(s);
  ASSERT_EQ(cells.size(), 2U);
  ASSERT_EQ(cells[0].size(), 2U);
  const CellRuns& c = cells[0][0];
  ASSERT_EQ(c.runs.size(), 2U);
  EXPECT_EQ(c.runs[0], &s.runs[0]);
  EXPECT_EQ(c.totals.runs, 2);
  EXPECT_DOUBLE_EQ(c.totals.mean(c.totals.tpd), 2.0);
  EXPECT_DOUBLE_EQ(c.totals.mean(c.totals.autd), 4.0);
  EXPECT_DOUBLE_EQ(c.totals.mean(c.totals.tpd_per_robot), 0.5);
  EXPECT_DOUBLE_EQ(c.totals.mean(c.totals.success), 0.5);
  EXPECT_DOUBLE_EQ(c.totals.mean(c.totals.collisions), 3.0);
  EXPECT_DOUBLE_EQ(c.totals.per_step(c.totals.evaluations), 10.0);
  EXPECT_EQ(cells[1][1].totals.runs, 0);  // an empty cell is there, with no run
  EXPECT_DOUBLE_EQ(cells[1][1].totals.mean(cells[1][1].totals.tpd), 0.0);
}

TEST(CellMeans, PoolingAddsTotalsSoAPooledMeanIsOverAllRuns) {
  const ResultsTable pooled = pool_over_problems(results_table(two_problems()));
  ASSERT_EQ(pooled.rows.size(), 1U);
  EXPECT_EQ(pooled.rows[0].label, "screen_cost=0");
  const RunTotals& a = pooled.cells[0][0];
  EXPECT_EQ(a.runs, 3);
  EXPECT_DOUBLE_EQ(a.mean(a.tpd), 4.0);  // (1 + 3 + 8) / 3, not the mean of the cells' means
  EXPECT_DOUBLE_EQ(a.per_step(a.evaluations), 10.0);
}

}  // namespace
}  // namespace swarmbench
