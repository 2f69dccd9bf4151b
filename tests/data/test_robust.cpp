#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "temp_dir.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/robust.hpp"
#include "wavedir/data/row_ring.hpp"
#include "wavedir/io/csv.hpp"

using namespace wavedir;
using namespace wavedir::data;

namespace {

// The full recomputation the sorted window replaces (a selection over a copy of the window for
// the median, another over the distances for the MAD), as the spike test ran it before: the
// reference the window must reproduce.
struct Reference {
  double median, mad;
  bool spike;
};

Reference reference_test(double x, const std::vector<double>& window, double threshold, double min_scale) {
  std::vector<double> scratch = window;
  const double med = median_inplace(scratch.data(), scratch.size());
  for (std::size_t i = 0; i < window.size(); ++i) scratch[i] = std::abs(window[i] - med);
  const double mad = median_inplace(scratch.data(), scratch.size());
  const double scale = std::max(1.4826 * mad, min_scale);
  return {med, mad, std::abs(x - med) > threshold * scale};
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Bit for bit, except that a zero median may carry either sign (0.0 == -0.0: which of them a
// selection returns depends on where they lie); |v - median| and the MAD are the same either way.
void check_same(const SortedWindow& window, const std::vector<double>& values, double x) {
  const double threshold = 3.0, min_scale = 0.05;
  const Reference ref = reference_test(x, values, threshold, min_scale);
  const double med = window.median();
  if (ref.median == 0.0)
    CHECK(med == 0.0);
  else
    CHECK(bits(med) == bits(ref.median));
  CHECK(bits(window.mad(med)) == bits(ref.mad));
  CHECK(is_spike(x, window, threshold, min_scale) == ref.spike);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  CHECK(window.min() == sorted.front());
  CHECK(window.max() == sorted.back());
}

}  // namespace

TEST_CASE("median and MAD of odd and even counts, hand-computed", "[robust]") {
  SortedWindow w(8);
  for (double v : {5.0, 1.0, 3.0}) w.push_back(v);
  CHECK(w.median() == 3.0);
  CHECK(w.mad(3.0) == 2.0);  // |v - 3| = {2, 2, 0}
  w.push_back(2.0);          // {5, 1, 3, 2}
  CHECK(w.median() == 2.5);
  CHECK(w.mad(2.5) == 1.0);  // |v - 2.5| = {2.5, 1.5, 0.5, 0.5}: (0.5 + 1.5) / 2
  w.pop_front();             // {1, 3, 2}
  CHECK(w.median() == 2.0);
  w.pop_back();  // {1, 3}
  CHECK(w.median() == 2.0);
  CHECK(w.min() == 1.0);
  CHECK(w.max() == 3.0);
}

TEST_CASE("Hampel spike test with hand-computed median and MAD", "[robust]") {
  // Neighbourhood {1, 2, 3, 4, 100}: median 3; |x - 3| = {2, 1, 0, 1, 97}: MAD 1;
  // robust sd = 1.4826. 100 is 97 / 1.4826 = 65 sd away: a spike at threshold 8.
  SortedWindow w(5);
  for (double v : {1.0, 2.0, 3.0, 4.0, 100.0}) w.push_back(v);
  CHECK(is_spike(100, w, 8.0, 1e-3));
  // 4 is 1 / 1.4826 = 0.67 sd away: not a spike.
  CHECK_FALSE(is_spike(4, w, 8.0, 1e-3));
  // A flat neighbourhood has MAD 0: the floor min_scale = 0.1 decides. 3.5 is 5 floors away.
  SortedWindow flat(5);
  for (double v : {3.0, 3.0, 3.0, 3.5, 3.0}) flat.push_back(v);
  CHECK_FALSE(is_spike(3.5, flat, 8.0, 0.1));
  CHECK(is_spike(3.5, flat, 4.0, 0.1));
}

TEST_CASE("the sorted window gives the full recomputation's median, MAD and verdict for every window",
          "[robust]") {
  // Values from a few levels (ties, signed zeros) or continuous; windows that grow from one
  // value, slide, lose their newest value (clean's taken-back row), shrink to one at the end.
  std::mt19937_64 rng(20261224);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t capacity = 1 + static_cast<std::size_t>(rng() % 41);
    const bool levels = trial % 2 == 0;
    auto draw = [&]() {
      if (levels) {
        static const double kLevels[] = {-2.5, -1.0, -0.0, 0.0, 0.0, 1.0, 1.0, 3.25, 1e-300, -1e300};
        return kLevels[rng() % 10];
      }
      return std::ldexp(static_cast<double>(static_cast<std::int64_t>(rng() >> 11)) - 4.5e15, -50);
    };
    SortedWindow window(capacity);
    std::vector<double> values;
    for (int step = 0; step < 300; ++step) {
      const auto action = rng() % 8;
      if (!values.empty() && action == 3) {  // a row in for a row out, as a tested row slides
        const double v = draw();
        window.slide(v);
        values.erase(values.begin());
        values.push_back(v);
      } else if (!values.empty() && (values.size() == capacity || action < 2)) {
        window.pop_front();
        values.erase(values.begin());
      } else if (!values.empty() && action == 2) {
        window.pop_back();
        values.pop_back();
      } else {
        const double v = draw();
        window.push_back(v);
        values.push_back(v);
      }
      REQUIRE(window.size() == values.size());
      if (values.empty()) continue;
      check_same(window, values, values[rng() % values.size()]);
      check_same(window, values, draw());
    }
    while (!values.empty()) {  // the end of a log: the window shrinks
      check_same(window, values, values.back());
      window.pop_front();
      values.erase(values.begin());
    }
  }
}

TEST_CASE("a slide leaves the window as pop_front then push_back does, value for value", "[robust]") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const std::size_t capacity = 1 + static_cast<std::size_t>(rng() % 20);
    SortedWindow slid(capacity), popped(capacity);
    const auto draw = [&]() { return static_cast<double>(static_cast<int>(rng() % 7) - 3) * ((rng() & 1) ? 1.0 : -1.0) * 0.5; };
    for (std::size_t i = 0; i < 1 + rng() % capacity; ++i) {
      const double v = draw();
      slid.push_back(v);
      popped.push_back(v);
    }
    for (int step = 0; step < 200; ++step) {
      const double v = draw();
      slid.slide(v);
      popped.pop_front();
      popped.push_back(v);
      REQUIRE(slid.size() == popped.size());
      // The same values in the same places, signed zeros included, so every later step agrees too.
      REQUIRE(bits(slid.median()) == bits(popped.median()));
      REQUIRE(bits(slid.min()) == bits(popped.min()));
      REQUIRE(bits(slid.max()) == bits(popped.max()));
      REQUIRE(bits(slid.mad(0.25)) == bits(popped.mad(0.25)));
    }
  }
}

TEST_CASE("clean's spike drops match the full recomputation over the finite rows, NaN cells and ties included",
          "[robust][clean]") {
  // A moving log (no stationary rows, no gaps) whose spike channels take a few repeated levels
  // and occasional outliers; some cells are NaN. Rows with a NaN are dropped before the spike
  // test, so the test's centred window (clipped at both ends) runs over the remaining rows.
  test::TempDir dir;
  const std::string path = dir.file("raw.csv");
  const int h = 4;
  std::mt19937_64 rng(7);
  std::vector<std::vector<double>> finite;  // accel_x, accel_y of the rows without NaN
  std::vector<double> finite_t;
  {
    io::CsvWriter w(path, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "accel_x", "accel_y"});
    for (int i = 0; i < 3000; ++i) {
      const double t = i / 8.0;
      double a[2];
      for (double& v : a) {
        v = static_cast<double>(static_cast<int>(rng() % 5)) * 0.25 - 0.5;
        if (rng() % 40 == 0) v += (rng() % 2 ? 30.0 : -30.0);
        if (rng() % 60 == 0) v = std::numeric_limits<double>::quiet_NaN();
      }
      w.row(std::vector<double>{t, 0.1, -0.2, 1.0, 2.0, 0.0, a[0], a[1]});
      if (!std::isnan(a[0]) && !std::isnan(a[1])) {
        finite.push_back({a[0], a[1]});
        finite_t.push_back(t);
      }
    }
    w.commit();
  }
  CleanConfig config = clean_binder().read(params::with_defaults(clean_section(), nlohmann::json::object()));
  config.spike.channels = {"accel_x", "accel_y"};
  config.spike.half_window = h;
  config.spike.threshold = 3.0;
  config.spike.min_scale = 0.1;
  std::int64_t spikes = 0;
  std::vector<double> kept_t;
  const auto n = static_cast<std::int64_t>(finite.size());
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t lo = std::max<std::int64_t>(0, i - h), hi = std::min(n - 1, i + h);
    bool spike = false;
    for (int c = 0; c < 2 && !spike && hi - lo + 1 >= 3; ++c) {
      std::vector<double> window;
      for (std::int64_t s = lo; s <= hi; ++s) window.push_back(finite[static_cast<std::size_t>(s)][static_cast<std::size_t>(c)]);
      spike = reference_test(finite[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)], window, config.spike.threshold,
                             config.spike.min_scale)
                  .spike;
    }
    if (spike)
      ++spikes;
    else
      kept_t.push_back(finite_t[static_cast<std::size_t>(i)]);
  }
  REQUIRE(spikes > 50);
  const auto out = dir.file("clean.csv");
  const auto result = clean_log(path, "", out, config);
  CHECK(result.dropped.at("non_finite") == 3000 - n);
  CHECK(result.dropped.at("spike") == spikes);
  io::CsvReader reader(out);
  const int t_col = reader.require_column("time");
  std::vector<double> out_t;
  while (reader.next()) out_t.push_back(reader.number(t_col));
  CHECK(out_t == kept_t);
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
