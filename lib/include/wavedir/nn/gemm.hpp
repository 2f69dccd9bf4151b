#pragma once
// Matrix products without heap allocation.
//
// Eigen packs the operands of a GEMM into panels of mc x kc (lhs) and kc x nc (rhs) values with
// mc <= m, nc <= n, kc <= k; panels up to EIGEN_STACK_ALLOCATION_LIMIT (128 KiB) live on the
// stack, larger ones are malloc'ed on every call. gemm() splits a product into sub-products
// whose panels are bounded by the stack limit, so no product in a training step allocates
// (checked by tests/train/test_no_allocation.cpp). Sub-products of the paper's sizes are
// the whole product; only hidden sizes near 100 and long windows get split.
#include <algorithm>

#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

// Values of type T that one packed panel may hold: below the stack limit with some headroom.
template <typename T>
constexpr Index gemm_panel_limit() {
  return Index(120 * 1024 / sizeof(T));
}

// dst = a * b (accumulate false) or dst += a * b (accumulate true). dst must not alias a or b.
// dst, a and b are Eigen matrix expressions that support blocks (maps, blocks, transposes).
template <typename Dst, typename A, typename B>
void gemm(Dst&& dst, const A& a, const B& b, bool accumulate) {
  const Index m = a.rows(), k = a.cols(), n = b.cols();
  Index mc = m, nc = n, kc = k;
  const Index limit = gemm_panel_limit<typename A::Scalar>();
  // Halve the largest extent until both panels fit.
  while (kc * mc > limit || kc * nc > limit) {
    if (kc >= mc && kc >= nc) kc = (kc + 1) / 2;
    else if (mc >= nc) mc = (mc + 1) / 2;
    else nc = (nc + 1) / 2;
  }
  if (mc == m && nc == n && kc == k) {
    if (accumulate) dst.noalias() += a * b; else dst.noalias() = a * b;
    return;
  }
  for (Index i = 0; i < m; i += mc) {
    const Index mi = std::min(mc, m - i);
    for (Index j = 0; j < n; j += nc) {
      const Index nj = std::min(nc, n - j);
      auto d = dst.block(i, j, mi, nj);
      for (Index p = 0; p < k; p += kc) {
        const Index kp = std::min(kc, k - p);
        if (p == 0 && !accumulate) d.noalias() = a.block(i, p, mi, kp) * b.block(p, j, kp, nj);
        else d.noalias() += a.block(i, p, mi, kp) * b.block(p, j, kp, nj);
      }
    }
  }
}

}  // namespace wavedir::nn
