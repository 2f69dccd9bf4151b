// The trailing smoother of metrics' smoothing and the streaming Predictor, by hand.
#include <catch2/catch.hpp>

#include "wavedir/core/fifo.hpp"
#include "wavedir/core/trailing_circular_mean.hpp"

using namespace wavedir;

TEST_CASE("trailing circular mean keeps the samples less than the window old", "[core][smoothing]") {
  TrailingCircularMean m(2.0);
  CHECK(m.add(0.0, 10.0) == Approx(10.0));
  CHECK(m.add(1.0, 30.0) == Approx(20.0));  // 10 and 30: the mean of two unit vectors bisects them
  // The sample at t = 0 is exactly 2 s old and leaves: 30 and 50.
  CHECK(m.add(2.0, 50.0) == Approx(40.0));
  // Within 1 us of the window's length counts as that length (rounding of the times).
  CHECK(m.add(3.0 - 1e-7, 70.0) == Approx(60.0));
}

TEST_CASE("trailing circular mean wraps at north and keeps a sample whose window cancels out", "[core][smoothing]") {
  TrailingCircularMean m(10.0);
  m.add(0.0, 350.0);
  const double across = m.add(0.5, 10.0);
  CHECK((across < 1e-9 || across > 360.0 - 1e-9));  // 0, not 180
  m.restart();
  CHECK(m.add(5.0, 0.0) == Approx(0.0));
  // 0 and 180 cancel (resultant below kMinResultant): the sample's own direction.
  CHECK(m.add(5.5, 180.0) == 180.0);
  m.restart();
  CHECK(m.add(6.0, 90.0) == Approx(90.0));  // restart forgot 0 and 180
}

TEST_CASE("fifo keeps its order across growth and reuse", "[core]") {
  Fifo<int> q;
  for (int i = 0; i < 20; ++i) q.push_back(i);  // grows past its first 16 slots
  for (int i = 0; i < 5; ++i) q.pop_front();
  REQUIRE(q.size() == 15);
  CHECK(q.front() == 5);
  CHECK(q[14] == 19);
  for (int i = 20; i < 30; ++i) q.push_back(i);  // wraps in the 32 slots
  CHECK(q[24] == 29);
  q.clear();
  CHECK(q.empty());
  q.push_back(7);
  CHECK(q.front() == 7);
}
