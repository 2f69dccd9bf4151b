#include <catch2/catch.hpp>

#include <vector>

#include "wavedir/data/robust.hpp"
#include "wavedir/data/row_ring.hpp"

using namespace wavedir::data;

TEST_CASE("median of odd and even counts", "[robust]") {
  std::vector<double> odd = {5, 1, 3};
  CHECK(median_inplace(odd.data(), odd.size()) == 3.0);
  std::vector<double> even = {4, 1, 3, 2};
  CHECK(median_inplace(even.data(), even.size()) == 2.5);
}

TEST_CASE("Hampel spike test with hand-computed median and MAD", "[robust]") {
  // Neighbourhood {1, 2, 3, 4, 100}: median 3; |x - 3| = {2, 1, 0, 1, 97}: MAD 1;
  // robust sd = 1.4826. 100 is 97 / 1.4826 = 65 sd away: a spike at threshold 8.
  std::vector<double> w = {1, 2, 3, 4, 100}, scratch(5);
  CHECK(is_spike(100, w.data(), w.size(), 8.0, 1e-3, scratch.data()));
  // 4 is 1 / 1.4826 = 0.67 sd away: not a spike.
  CHECK_FALSE(is_spike(4, w.data(), w.size(), 8.0, 1e-3, scratch.data()));
  // A flat neighbourhood has MAD 0: the floor min_scale = 0.1 decides. 3.5 is 5 floors away.
  std::vector<double> flat = {3, 3, 3, 3.5, 3};
  CHECK_FALSE(is_spike(3.5, flat.data(), flat.size(), 8.0, 0.1, scratch.data()));
  CHECK(is_spike(3.5, flat.data(), flat.size(), 4.0, 0.1, scratch.data()));
}

TEST_CASE("RowRing keeps rows by sequence number while growing", "[robust]") {
  RowRing ring(2);
  for (int i = 0; i < 200; ++i) {
    const double row[2] = {double(i), double(-i)};
    CHECK(ring.push(row) == i);
    if (i % 3 == 0) ring.pop_front();
  }
  for (std::int64_t s = ring.front_seq(); s < ring.end_seq(); ++s) {
    CHECK(ring.at(s)[0] == double(s));
    CHECK(ring.at(s)[1] == -double(s));
  }
}
