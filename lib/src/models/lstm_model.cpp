#include "wavedir/models/lstm_model.hpp"

#include <cmath>
#include <cstring>

#include "wavedir/core/error.hpp"
#include "wavedir/nn/linear.hpp"

namespace wavedir::models {

template <typename T>
LstmModel<T>::LstmModel(Index features, Index steps, Index hidden, Index layers)
    : Model<T>(features, steps), hidden_(hidden), layers_(layers) {
  if (features < 1 || steps < 1 || hidden < 1 || layers < 1)
    throw ConfigError("lstm: features, steps, hidden and layers must all be at least 1");
  const std::int64_t H = hidden;
  for (Index l = 0; l < layers; ++l) {
    const std::int64_t in = l == 0 ? features : hidden;
    const std::string k = std::to_string(l);
    this->add_parameter("lstm.weight_ih_l" + k, {4 * H, in});
    this->add_parameter("lstm.weight_hh_l" + k, {4 * H, H});
    this->add_parameter("lstm.bias_ih_l" + k, {4 * H});
    this->add_parameter("lstm.bias_hh_l" + k, {4 * H});
  }
  this->add_parameter("head.weight", {2, H});
  this->add_parameter("head.bias", {2});
  this->allocate_parameters();
  for (Index l = 0; l < layers; ++l)
    layer_offset_.push_back(this->parameter("lstm.weight_ih_l" + std::to_string(l)).offset);
  head_offset_ = this->parameter("head.weight").offset;

  Index total = 0;
  for (Index l = 0; l < layers; ++l) {
    single_offset_.push_back(total);
    total += 4 * H * ((l == 0 ? features : hidden) + hidden + 1);
  }
  const Index work = 4 * H + H + 2 * H * steps;
  single_.assign(std::size_t(total + work), T(0));
  s_gates_ = single_.data() + total;
  s_c_ = s_gates_ + 4 * H;
  s_seq_[0] = s_c_ + H;
  s_seq_[1] = s_seq_[0] + H * steps;
}

template <typename T>
nlohmann::json LstmModel<T>::config() const {
  return {{"type", "lstm"}, {"features", this->features_}, {"steps", this->steps_},
          {"hidden", hidden_}, {"layers", layers_}};
}

template <typename T>
void LstmModel<T>::reset_parameters(Rng& rng) {
  // nn.LSTM: every tensor U(-1/sqrt(H), 1/sqrt(H)); nn.Linear(H, 2): fan_in = H, same bound.
  const double bound = 1.0 / std::sqrt(double(hidden_));
  fill_uniform(this->params(), this->num_params(), bound, rng);
}

template <typename T>
double LstmModel<T>::macs_per_window() const {
  double m = 0;
  for (Index l = 0; l < layers_; ++l)
    m += nn::lstm_macs_per_window(l == 0 ? this->features_ : hidden_, hidden_, this->steps_);
  return m + double(hidden_) * 2.0;
}

template <typename T>
nn::LstmShape LstmModel<T>::layer_shape(Index layer, Index batch) const {
  return nn::LstmShape{layer == 0 ? this->features_ : hidden_, hidden_, this->steps_, batch, true};
}

template <typename T>
nn::LstmParams<T> LstmModel<T>::layer_params(Index layer) const {
  const T* p = this->params() + layer_offset_[std::size_t(layer)];
  const Index H4 = 4 * hidden_, in = layer == 0 ? this->features_ : hidden_;
  return {p, p + H4 * in, p + H4 * (in + hidden_), p + H4 * (in + hidden_ + 1)};
}

template <typename T>
nn::LstmGrads<T> LstmModel<T>::layer_grads(Index layer) {
  T* g = this->grads() + layer_offset_[std::size_t(layer)];
  const Index H4 = 4 * hidden_, in = layer == 0 ? this->features_ : hidden_;
  return {g, g + H4 * in, g + H4 * (in + hidden_), g + H4 * (in + hidden_ + 1)};
}

template <typename T>
void LstmModel<T>::reserve(Index batch) {
  if (batch <= this->capacity_) return;
  const Index H = hidden_, TB = this->steps_ * batch;
  // Every layer's cache has the shape of layer 0's except for the input width, which the
  // cache does not depend on.
  const nn::LstmSizes sz = nn::lstm_sizes(layer_shape(0, batch));
  const Index per_layer = sz.gates + sz.h + sz.c + sz.tanh_c;
  const Index total = this->features_ * TB + layers_ * per_layer + 2 * batch + sz.dgates + sz.dh + sz.dc +
                      2 * H * TB + H * batch;
  arena_.assign(std::size_t(total), T(0));
  T* p = arena_.data();
  auto take = [&p](Index n) { T* q = p; p += n; return q; };
  x_tm_ = take(this->features_ * TB);
  cache_.resize(std::size_t(layers_));
  for (auto& c : cache_) {
    c.gates = take(sz.gates);
    c.h = take(sz.h);
    c.c = take(sz.c);
    c.tanh_c = take(sz.tanh_c);
  }
  out_ = take(2 * batch);
  work_.dgates = take(sz.dgates);
  work_.dh = take(sz.dh);
  work_.dc = take(sz.dc);
  dseq_[0] = take(H * TB);
  dseq_[1] = take(H * TB);
  dlast_ = take(H * batch);
  this->capacity_ = batch;
}

template <typename T>
const T* LstmModel<T>::forward(const T* x, Index batch) {
  reserve(batch);
  batch_ = batch;
  const Index F = this->features_, Tn = this->steps_, H = hidden_;
  nn::to_time_major(x_tm_, x, batch, Tn, F);

  const T* input = x_tm_;
  for (Index l = 0; l < layers_; ++l) {
    const auto& c = cache_[std::size_t(l)];
    nn::lstm_forward(layer_shape(l, batch), input, layer_params(l), c);
    input = c.h + H * batch;  // h_1..h_T feed the next layer
  }
  const T* h_last = cache_.back().h + Tn * H * batch;
  const T* w = static_cast<const Model<T>&>(*this).params() + head_offset_;  // const: no generation bump
  nn::linear_forward(out_, h_last, w, w + 2 * H, H, Index(2), batch);
  return out_;
}

template <typename T>
void LstmModel<T>::backward(const T* dout) {
  const Index B = batch_, Tn = this->steps_, H = hidden_;
  const T* h_last = cache_.back().h + Tn * H * B;
  const T* w = static_cast<const Model<T>&>(*this).params() + head_offset_;
  T* gw = this->grads() + head_offset_;
  nn::linear_backward(dlast_, gw, gw + 2 * H, dout, h_last, w, H, Index(2), B);

  for (Index l = layers_ - 1; l >= 0; --l) {
    const auto& c = cache_[std::size_t(l)];
    const T* input = l == 0 ? x_tm_ : cache_[std::size_t(l - 1)].h + H * B;
    const bool top = l == layers_ - 1;
    const T* dy = top ? nullptr : dseq_[(l + 1) % 2];
    T* dx = l == 0 ? nullptr : dseq_[l % 2];  // the input gradient of layer 0 is not needed
    const T* dh_last = top ? dlast_ : nullptr;
    nn::lstm_backward<T>(layer_shape(l, B), input, layer_params(l), c, dy, dh_last, nullptr, dx, nullptr, nullptr,
                         layer_grads(l), work_);
  }
}

template <typename T>
void LstmModel<T>::refresh_single() {
  const Index H4 = 4 * hidden_;
  for (Index l = 0; l < layers_; ++l) {
    const Index in = l == 0 ? this->features_ : hidden_;
    const nn::LstmParams<T> p = layer_params(l);
    T* w = single_.data() + single_offset_[std::size_t(l)];
    nn::MatMap<T>(w, H4, in) = nn::ConstWeightMap<T>(p.w_ih, H4, in);
    nn::MatMap<T>(w + H4 * in, H4, hidden_) = nn::ConstWeightMap<T>(p.w_hh, H4, hidden_);
    nn::VecMap<T>(w + H4 * (in + hidden_), H4) = nn::ConstVecMap<T>(p.b_ih, H4) + nn::ConstVecMap<T>(p.b_hh, H4);
  }
  single_generation_ = this->params_generation();
}

template <typename T>
void LstmModel<T>::forward_single(const T* x, T* out) {
  using Arr = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>>;
  if (single_generation_ != this->params_generation()) refresh_single();
  const Index H = hidden_, H4 = 4 * H, Tn = this->steps_;
  const T* input = x;  // [In, T] column-major: a single window's row-major [T, F] as is
  nn::VecMap<T> g(s_gates_, H4);
  Arr gi(s_gates_, 2 * H), gg(s_gates_ + 2 * H, H), go(s_gates_ + 3 * H, H), gf(s_gates_ + H, H), c(s_c_, H);
  const Arr ii(s_gates_, H);
  for (Index l = 0; l < layers_; ++l) {
    const Index in = l == 0 ? this->features_ : hidden_;
    const T* w = single_.data() + single_offset_[std::size_t(l)];
    const nn::ConstMatMap<T> Wih(w, H4, in), Whh(w + H4 * in, H4, H);
    const nn::ConstVecMap<T> bias(w + H4 * (in + H), H4);
    T* seq = s_seq_[l % 2];
    c.setZero();
    for (Index t = 0; t < Tn; ++t) {
      g.noalias() = bias;
      g.noalias() += Wih * nn::ConstVecMap<T>(input + t * in, in);
      if (t > 0) g.noalias() += Whh * nn::ConstVecMap<T>(seq + (t - 1) * H, H);
      gi = gi.logistic();  // i and f
      gg = gg.tanh();
      go = go.logistic();
      c = gf * c + ii * gg;
      Arr(seq + t * H, H) = go * c.tanh();
    }
    input = seq;
  }
  const T* h_last = s_seq_[(layers_ - 1) % 2] + (Tn - 1) * H;
  const T* wh = static_cast<const Model<T>&>(*this).params() + head_offset_;
  nn::linear_forward(out, h_last, wh, wh + 2 * H, H, Index(2), Index(1));
}

template class LstmModel<float>;
template class LstmModel<double>;

}  // namespace wavedir::models
