#include "wavedir/nn/mlstm.hpp"

#include <cstring>

#include "wavedir/nn/gemm.hpp"

namespace wavedir::nn {

MlstmSizes mlstm_sizes(const MlstmShape& s) {
  const Index H = s.hidden, TB = s.steps * s.batch, B = s.batch;
  return {H * TB, H * TB, H * TB, 4 * H * TB, H * (TB + B), H * (TB + B), H * TB,
          4 * H * TB, H * TB, H * TB, H * B, H * B, H * B};
}

template <typename T>
void mlstm_forward(const MlstmShape& s, const T* x, const MlstmParams<T>& p, const MlstmCache<T>& cache) {
  const Index In = s.input, H = s.hidden, B = s.batch, TB = s.steps * B;
  const ConstMatMap<T> X(x, In, TB);
  gemm(MatMap<T>(cache.mx, H, TB), ConstWeightMap<T>(p.w_mx, H, In), X, false);
  MatMap<T> G(cache.gates, 4 * H, TB);
  gemm(G, ConstWeightMap<T>(p.w_x, 4 * H, In), X, false);
  G.colwise() += ConstVecMap<T>(p.b_x, 4 * H);
  std::memset(cache.h, 0, sizeof(T) * std::size_t(H * B));
  std::memset(cache.c, 0, sizeof(T) * std::size_t(H * B));
  const ConstWeightMap<T> Wmh(p.w_mh, H, H), Wm(p.w_m, 4 * H, H);
  for (Index t = 0; t < s.steps; ++t) {
    const Index o = t * B;
    MatMap<T> MH(cache.mh + H * o, H, B), M(cache.m + H * o, H, B);
    if (t == 0) {  // h0 = 0: m_0 = 0 and the recurrent products vanish
      MH.setZero();
      M.setZero();
    } else {
      gemm(MH, Wmh, ConstMatMap<T>(cache.h + H * o, H, B), false);
      M.array() = ConstMatMap<T>(cache.mx + H * o, H, B).array() * MH.array();
      gemm(MatMap<T>(cache.gates + 4 * H * o, 4 * H, B), Wm, M, true);
    }
    T* g = cache.gates + 4 * H * o;
    const Index ld = 4 * H;
    StridedArr<T> gi(g, H, B, Eigen::OuterStride<>(ld)), gf(g + H, H, B, Eigen::OuterStride<>(ld)),
        gg(g + 2 * H, H, B, Eigen::OuterStride<>(ld)), go(g + 3 * H, H, B, Eigen::OuterStride<>(ld));
    gi = T(1) / (T(1) + (-gi).exp());
    gf = T(1) / (T(1) + (-gf).exp());
    gg = gg.tanh();
    go = T(1) / (T(1) + (-go).exp());
    auto cprev = ConstMatMap<T>(cache.c + H * o, H, B).array();
    MatMap<T> C(cache.c + H * (o + B), H, B), TC(cache.tanh_c + H * o, H, B);
    C.array() = gf * cprev + gi * gg;
    TC.array() = C.array().tanh();
    MatMap<T>(cache.h + H * (o + B), H, B).array() = go * TC.array();
  }
}

template <typename T>
void mlstm_backward(const MlstmShape& s, const T* x, const MlstmParams<T>& p, const MlstmCache<T>& cache,
                    const T* dy, const T* dh_last, T* dx, const MlstmGrads<T>& g, const MlstmBackwardWork<T>& work) {
  const Index In = s.input, H = s.hidden, B = s.batch, TB = s.steps * B, ld = 4 * H;
  const ConstWeightMap<T> Wmh(p.w_mh, H, H), Wm(p.w_m, 4 * H, H);
  MatMap<T> dH(work.dh, H, B), dC(work.dc, H, B), dM(work.dm, H, B);
  if (dh_last) dH = ConstMatMap<T>(dh_last, H, B);
  else dH.setZero();
  dC.setZero();
  for (Index t = s.steps - 1; t >= 0; --t) {
    const Index o = t * B;
    if (dy) dH += ConstMatMap<T>(dy + H * o, H, B);
    const T* ga = cache.gates + 4 * H * o;
    ConstStridedArr<T> gi(ga, H, B, Eigen::OuterStride<>(ld)), gf(ga + H, H, B, Eigen::OuterStride<>(ld)),
        gg(ga + 2 * H, H, B, Eigen::OuterStride<>(ld)), go(ga + 3 * H, H, B, Eigen::OuterStride<>(ld));
    T* dg = work.dgates + 4 * H * o;
    StridedArr<T> di(dg, H, B, Eigen::OuterStride<>(ld)), df(dg + H, H, B, Eigen::OuterStride<>(ld)),
        dgg(dg + 2 * H, H, B, Eigen::OuterStride<>(ld)), dgo(dg + 3 * H, H, B, Eigen::OuterStride<>(ld));
    auto tc = ConstMatMap<T>(cache.tanh_c + H * o, H, B).array();
    auto cprev = ConstMatMap<T>(cache.c + H * o, H, B).array();
    dgo = dH.array() * tc * go * (T(1) - go);
    dC.array() += dH.array() * go * (T(1) - tc * tc);
    di = dC.array() * gg * gi * (T(1) - gi);
    dgg = dC.array() * gi * (T(1) - gg * gg);
    df = dC.array() * cprev * gf * (T(1) - gf);
    dC.array() *= gf;
    MatMap<T> dMX(work.dmx + H * o, H, B), dMH(work.dmh + H * o, H, B);
    if (t == 0) {  // m_0 = 0 does not depend on anything trainable through h0 = 0
      gemm(dM, Wm.transpose(), ConstMatMap<T>(dg, 4 * H, B), false);
      dMX.array() = dM.array() * ConstMatMap<T>(cache.mh + H * o, H, B).array();  // zero: mh_0 = 0
      dMH.setZero();
    } else {
      gemm(dM, Wm.transpose(), ConstMatMap<T>(dg, 4 * H, B), false);
      dMX.array() = dM.array() * ConstMatMap<T>(cache.mh + H * o, H, B).array();
      dMH.array() = dM.array() * ConstMatMap<T>(cache.mx + H * o, H, B).array();
      gemm(dH, Wmh.transpose(), dMH, false);  // dL/dh_{t-1} through m_t
    }
  }
  const ConstMatMap<T> X(x, In, TB), dG(work.dgates, 4 * H, TB), dMXa(work.dmx, H, TB), dMHa(work.dmh, H, TB);
  gemm(WeightMap<T>(g.w_x, 4 * H, In), dG, X.transpose(), true);
  VecMap<T>(g.b_x, 4 * H).noalias() += dG.rowwise().sum();
  gemm(WeightMap<T>(g.w_m, 4 * H, H), dG, ConstMatMap<T>(cache.m, H, TB).transpose(), true);
  gemm(WeightMap<T>(g.w_mx, H, In), dMXa, X.transpose(), true);
  gemm(WeightMap<T>(g.w_mh, H, H), dMHa, ConstMatMap<T>(cache.h, H, TB).transpose(), true);  // h_{t-1} blocks 0..T-1
  if (dx) {
    MatMap<T> dX(dx, In, TB);
    gemm(dX, ConstWeightMap<T>(p.w_x, 4 * H, In).transpose(), dG, false);
    gemm(dX, ConstWeightMap<T>(p.w_mx, H, In).transpose(), dMXa, true);
  }
}

#define WAVEDIR_INSTANTIATE(T)                                                                                    \
  template void mlstm_forward<T>(const MlstmShape&, const T*, const MlstmParams<T>&, const MlstmCache<T>&);       \
  template void mlstm_backward<T>(const MlstmShape&, const T*, const MlstmParams<T>&, const MlstmCache<T>&, const T*, \
                                  const T*, T*, const MlstmGrads<T>&, const MlstmBackwardWork<T>&);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
