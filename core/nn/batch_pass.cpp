// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/batch_pass.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "nn/errors.hpp"
#include "nn/logistic_exp.hpp"

#if defined(__GNUC__) && !defined(__clang__)
// 32-byte vectors in the helpers below: they are always inlined, no call passes one.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace hydrocast::nn {
namespace {

using v4d = double __attribute__((vector_size(32)));
using v4u = std::uint64_t __attribute__((vector_size(32)));

#define HC_KERNEL_INLINE inline __attribute__((always_inline))

HC_KERNEL_INLINE v4d splat(double s) { return v4d{s, s, s, s}; }

// logistic_exp on four lanes: the same IEEE operations in the same order.
HC_KERNEL_INLINE v4d exp4(v4d x) {
  using namespace exp_detail;
  const v4d lo = splat(kExpLo), hi = splat(kExpHi);
  x = x < lo ? lo : x;  // NaN compares false and stays NaN
  x = x > hi ? hi : x;
  const v4d shift = splat(kShift);
  const v4d t = x * splat(kLog2e) + shift;
  const v4d n = t - shift;
  const v4d r = (x - n * splat(kLn2Hi)) - n * splat(kLn2Lo);
  const v4d r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const v4d p0 = splat(kC[0]) + splat(kC[1]) * r, p2 = splat(kC[2]) + splat(kC[3]) * r;
  const v4d p4 = splat(kC[4]) + splat(kC[5]) * r, p6 = splat(kC[6]) + splat(kC[7]) * r;
  const v4d p8 = splat(kC[8]) + splat(kC[9]) * r, p10 = splat(kC[10]) + splat(kC[11]) * r;
  const v4d p12 = splat(kC[12]) + splat(kC[13]) * r;
  const v4d q0 = p0 + p2 * r2, q1 = p4 + p6 * r2, q2 = p8 + p10 * r2;
  const v4d s0 = q0 + q1 * r4, s1 = q2 + p12 * r4;
  const v4d p = s0 + s1 * r8;
  const v4u bits = reinterpret_cast<v4u>(t);
  const v4u one = {std::uint64_t{1023} << 52, std::uint64_t{1023} << 52, std::uint64_t{1023} << 52,
                   std::uint64_t{1023} << 52};
  return p * reinterpret_cast<v4d>((bits << 52) + one);
}

// nn::logistic on four lanes.
HC_KERNEL_INLINE v4d logistic4(v4d z) { return splat(1.0) / (splat(1.0) + exp4(-z)); }

// Zeroed 32-byte-aligned storage of vectors (std::allocator aligns to
// alignof(v4d), which is 16 in a build without AVX).
class VecBuf {
 public:
  VecBuf() = default;
  VecBuf(const VecBuf&) = delete;
  VecBuf& operator=(const VecBuf&) = delete;
  VecBuf(VecBuf&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  VecBuf& operator=(VecBuf&& o) noexcept {
    std::swap(p_, o.p_);
    return *this;
  }
  ~VecBuf() { std::free(p_); }
  void assign(std::size_t n) {
    std::free(p_);
    // 32 bytes whatever alignof(v4d) says: without AVX the compiler caps it at 16
    p_ = static_cast<v4d*>(std::aligned_alloc(32, std::max<std::size_t>(n, 1) * sizeof(v4d)));
    if (p_ == nullptr) throw std::bad_alloc();
    for (std::size_t k = 0; k < n; ++k) p_[k] = v4d{0.0, 0.0, 0.0, 0.0};
  }
  v4d* data() { return p_; }
  const v4d* data() const { return p_; }
  v4d& operator[](std::size_t k) { return p_[k]; }

 private:
  v4d* p_ = nullptr;
};

static_assert(sizeof(v4d) == 32);
constexpr int kVecs = BatchPass::kBlock / 4;  // vectors of 4 samples per block
static_assert(kVecs == 4, "the kernel is written for blocks of 16 samples");

// What a chunk needs: the network's shape, its parameters and the packed data.
struct Ctx {
  int layers = 0;
  const int* lin = nullptr;            // inputs of each layer
  const int* lout = nullptr;           // outputs of each layer
  const Eigen::Index* woff = nullptr;  // parameter offset of W_l
  const Eigen::Index* boff = nullptr;  // parameter offset of b_l
  const Eigen::Index* aoff = nullptr;  // offset of layer l's units in the scratch (in vectors / kVecs)
  Eigen::Index params = 0;
  bool sigmoid_out = false;
  const double* p = nullptr;  // the network's parameters
  const v4d* x = nullptr;     // [block][input][kVecs]
  const v4d* t = nullptr;     // [block][output][kVecs]
  const double* w = nullptr;  // output weights
  double scale = 0.0;         // 2 / (N K)
  int blocks = 0;
  bool masked = false;  // the last block is partly padding
  const v4d* mask = nullptr;
};

struct Scratch {
  VecBuf act, delta;  // [unit][kVecs], every layer
  VecBuf gacc;        // one per parameter, four lanes of partial sums
  VecBuf sacc;        // one per output
};

// Layer outputs i .. i + U - 1 of a block: bias + sum_j W(i, j) in[j], the
// sum in the order of j. U units at a time share the loads of the inputs.
template <int U>
HC_KERNEL_INLINE void forward_units(const double* W, const double* B, const v4d* in, v4d* out, int i, int ni,
                                    int no) {
  v4d z[U][kVecs];
  for (int u = 0; u < U; ++u) {
    const v4d w = splat(W[i + u]);
    for (int r = 0; r < kVecs; ++r) z[u][r] = w * in[r];
  }
  for (int j = 1; j < ni; ++j) {
    const v4d* a = in + j * kVecs;
    const v4d a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
    for (int u = 0; u < U; ++u) {
      const v4d w = splat(W[i + u + j * no]);
      z[u][0] = z[u][0] + w * a0;
      z[u][1] = z[u][1] + w * a1;
      z[u][2] = z[u][2] + w * a2;
      z[u][3] = z[u][3] + w * a3;
    }
  }
  for (int u = 0; u < U; ++u) {
    const v4d bi = splat(B[i + u]);
    for (int r = 0; r < kVecs; ++r) out[(i + u) * kVecs + r] = z[u][r] + bi;
  }
}

// Gradient of W(i, j) for every i and inputs j .. j + J - 1: the block's
// products added to the four-lane sums. J inputs at a time share the loads of D.
template <int J>
HC_KERNEL_INLINE void grad_weights(const v4d* D, const v4d* A, v4d* gw, int j, int no) {
  v4d a[J][kVecs];
  for (int u = 0; u < J; ++u)
    for (int r = 0; r < kVecs; ++r) a[u][r] = A[(j + u) * kVecs + r];
  for (int i = 0; i < no; ++i) {
    const v4d* di = D + i * kVecs;
    const v4d d0 = di[0], d1 = di[1], d2 = di[2], d3 = di[3];
    for (int u = 0; u < J; ++u) {
      v4d* g = gw + (j + u) * no + i;
      *g = *g + ((d0 * a[u][0] + d1 * a[u][1]) + (d2 * a[u][2] + d3 * a[u][3]));
    }
  }
}

// dE/dz of the previous layer's units j .. j + J - 1: (sum_i W(i, j) D_i) a (1 - a),
// the sum in the order of i.
template <int J>
HC_KERNEL_INLINE void delta_inputs(const double* W, const v4d* D, const v4d* Ap, v4d* Dp, int j, int no) {
  v4d s[J][kVecs];
  for (int u = 0; u < J; ++u) {
    const v4d w = splat(W[(j + u) * no]);
    for (int r = 0; r < kVecs; ++r) s[u][r] = w * D[r];
  }
  for (int i = 1; i < no; ++i) {
    const v4d* di = D + i * kVecs;
    const v4d d0 = di[0], d1 = di[1], d2 = di[2], d3 = di[3];
    for (int u = 0; u < J; ++u) {
      const v4d w = splat(W[i + (j + u) * no]);
      s[u][0] = s[u][0] + w * d0;
      s[u][1] = s[u][1] + w * d1;
      s[u][2] = s[u][2] + w * d2;
      s[u][3] = s[u][3] + w * d3;
    }
  }
  for (int u = 0; u < J; ++u)
    for (int r = 0; r < kVecs; ++r) {
      const v4d a = Ap[(j + u) * kVecs + r];
      Dp[(j + u) * kVecs + r] = s[u][r] * (a * (splat(1.0) - a));
    }
}

template <bool Grad>
HC_KERNEL_INLINE void chunk_impl(const Ctx& c, int chunk, Scratch& s, double* cgrad, double* csse) {
  const int b0 = chunk * BatchPass::kChunkBlocks, b1 = std::min(c.blocks, b0 + BatchPass::kChunkBlocks);
  const int L = c.layers, K = c.lout[L - 1], nin0 = c.lin[0];
  const v4d zero = splat(0.0);
  v4d* const act = s.act.data();
  v4d* const delta = s.delta.data();
  v4d* const gacc = s.gacc.data();
  v4d* const sacc = s.sacc.data();
  if constexpr (Grad)
    for (Eigen::Index q = 0; q < c.params; ++q) gacc[q] = zero;
  for (int k = 0; k < K; ++k) sacc[k] = zero;
  for (int b = b0; b < b1; ++b) {
    const v4d* xb = c.x + static_cast<std::size_t>(b) * static_cast<std::size_t>(nin0) * kVecs;
    const v4d* tb = c.t + static_cast<std::size_t>(b) * static_cast<std::size_t>(K) * kVecs;
    // forward
    for (int l = 0; l < L; ++l) {
      const int ni = c.lin[l], no = c.lout[l];
      const double* W = c.p + c.woff[l];
      const double* B = c.p + c.boff[l];
      const v4d* in = l == 0 ? xb : act + c.aoff[l - 1] * kVecs;
      v4d* out = act + c.aoff[l] * kVecs;
      int i = 0;
      for (; i + 2 <= no; i += 2) forward_units<2>(W, B, in, out, i, ni, no);
      if (i < no) forward_units<1>(W, B, in, out, i, ni, no);
      if (l < L - 1 || c.sigmoid_out)
        for (int q = 0; q < no * kVecs; ++q) out[q] = logistic4(out[q]);
    }
    // output error
    const v4d* y = act + c.aoff[L - 1] * kVecs;
    v4d* d = delta + c.aoff[L - 1] * kVecs;
    const bool masked = c.masked && b == c.blocks - 1;
    for (int k = 0; k < K; ++k) {
      const v4d wk = splat(c.w[k]);
      for (int r = 0; r < kVecs; ++r) {
        const int q = k * kVecs + r;
        v4d e = y[q] - tb[q];
        if (masked) e = e * c.mask[r];
        sacc[k] = sacc[k] + e * e;
        if constexpr (Grad) {
          v4d dd = (e * splat(c.scale)) * wk;
          if (c.sigmoid_out) dd = dd * (y[q] * (splat(1.0) - y[q]));
          d[q] = dd;
        }
      }
    }
    if constexpr (!Grad) continue;
    // backward
    for (int l = L - 1; l >= 0; --l) {
      const int ni = c.lin[l], no = c.lout[l];
      const v4d* D = delta + c.aoff[l] * kVecs;
      const v4d* A = l == 0 ? xb : act + c.aoff[l - 1] * kVecs;
      v4d* gw = gacc + c.woff[l];
      v4d* gb = gacc + c.boff[l];
      int j = 0;
      for (; j + 2 <= ni; j += 2) grad_weights<2>(D, A, gw, j, no);
      if (j < ni) grad_weights<1>(D, A, gw, j, no);
      for (int i = 0; i < no; ++i) {
        const v4d* di = D + i * kVecs;
        gb[i] = gb[i] + ((di[0] + di[1]) + (di[2] + di[3]));
      }
      if (l == 0) break;
      const double* W = c.p + c.woff[l];
      v4d* Dp = delta + c.aoff[l - 1] * kVecs;
      const v4d* Ap = act + c.aoff[l - 1] * kVecs;
      for (j = 0; j + 2 <= ni; j += 2) delta_inputs<2>(W, D, Ap, Dp, j, no);
      if (j < ni) delta_inputs<1>(W, D, Ap, Dp, j, no);
    }
  }
  if constexpr (Grad)
    for (Eigen::Index q = 0; q < c.params; ++q)
      cgrad[q] = (gacc[q][0] + gacc[q][1]) + (gacc[q][2] + gacc[q][3]);
  for (int k = 0; k < K; ++k) csse[k] = (sacc[k][0] + sacc[k][1]) + (sacc[k][2] + sacc[k][3]);
}

using ChunkFn = void (*)(const Ctx&, int, Scratch&, double*, double*);

void chunk_portable_mse(const Ctx& c, int chunk, Scratch& s, double* g, double* e) {
  chunk_impl<false>(c, chunk, s, g, e);
}
void chunk_portable_grad(const Ctx& c, int chunk, Scratch& s, double* g, double* e) {
  chunk_impl<true>(c, chunk, s, g, e);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HC_BATCH_AVX2 1
// AVX2 without FMA: the same operations as the portable build, four lanes per instruction.
__attribute__((target("avx2"))) void chunk_avx2_mse(const Ctx& c, int chunk, Scratch& s, double* g,
                                                    double* e) {
  chunk_impl<false>(c, chunk, s, g, e);
}
__attribute__((target("avx2"))) void chunk_avx2_grad(const Ctx& c, int chunk, Scratch& s, double* g,
                                                     double* e) {
  chunk_impl<true>(c, chunk, s, g, e);
}
#endif

std::atomic<bool> g_allow_avx2{true};

bool have_avx2() {
#ifdef HC_BATCH_AVX2
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes && g_allow_avx2.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

// Threads that share the chunks of a pass: the calling thread and threads - 1
// workers; chunks are handed out one at a time, in order.
class ChunkPool {
 public:
  explicit ChunkPool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~ChunkPool() {
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  ChunkPool(const ChunkPool&) = delete;
  ChunkPool& operator=(const ChunkPool&) = delete;

  /// fn(chunk, thread) for every chunk in [0, n).
  void run(int n, const std::function<void(int, int)>& fn) {
    if (workers_.empty()) {
      for (int i = 0; i < n; ++i) fn(i, 0);
      return;
    }
    std::unique_lock<std::mutex> lk(m_);
    fn_ = &fn;
    n_ = n;
    next_ = 0;
    done_ = 0;
    ++generation_;
    wake_.notify_all();
    drain(lk, 0);
    finished_.wait(lk, [&] { return done_ == n_; });
    fn_ = nullptr;
  }

 private:
  // claims and runs chunks until none is left; lk is held on entry and exit
  void drain(std::unique_lock<std::mutex>& lk, int thread) {
    while (fn_ != nullptr && next_ < n_) {
      const int i = next_++;
      const auto* fn = fn_;
      lk.unlock();
      (*fn)(i, thread);
      lk.lock();
      if (++done_ == n_) finished_.notify_all();
    }
  }
  void work(int thread) {
    std::unique_lock<std::mutex> lk(m_);
    std::uint64_t seen = 0;
    for (;;) {
      wake_.wait(lk, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      drain(lk, thread);
    }
  }

  std::mutex m_;
  std::condition_variable wake_, finished_;
  std::vector<std::thread> workers_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_ = 0, next_ = 0, done_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace

struct BatchPass::Impl {
  int inputs = 0, outputs = 0;
  std::vector<int> hidden;
  OutputActivation output = OutputActivation::Linear;
  std::vector<int> lin, lout;
  std::vector<Eigen::Index> woff, boff, aoff;
  Eigen::Index params = 0, n = 0;
  int blocks = 0, chunks = 0, threads = 1;
  bool masked = false;
  VecBuf mask;  // kVecs vectors
  VecBuf x, t;
  std::vector<double> w;
  std::vector<Scratch> scratch;
  std::vector<double> cgrad, csse;
  std::unique_ptr<ChunkPool> pool;

  void check(const Mlp& net) const {
    if (net.inputs() != inputs || net.outputs() != outputs || net.hidden() != hidden ||
        net.output_activation() != output)
      throw ModelError("batch pass: the network's shape differs from the one the data were packed for");
  }

  double run(const Mlp& net, Eigen::VectorXd* grad) {
    check(net);
    Ctx c;
    c.layers = static_cast<int>(lin.size());
    c.lin = lin.data();
    c.lout = lout.data();
    c.woff = woff.data();
    c.boff = boff.data();
    c.aoff = aoff.data();
    c.params = params;
    c.sigmoid_out = output == OutputActivation::Sigmoid;
    c.p = net.parameters().data();
    c.x = x.data();
    c.t = t.data();
    c.w = w.data();
    c.scale = 2.0 / static_cast<double>(n * outputs);
    c.blocks = blocks;
    c.masked = masked;
    c.mask = mask.data();
    ChunkFn fn = grad != nullptr ? chunk_portable_grad : chunk_portable_mse;
#ifdef HC_BATCH_AVX2
    if (have_avx2()) fn = grad != nullptr ? chunk_avx2_grad : chunk_avx2_mse;
#endif
    const auto P = static_cast<std::size_t>(params), K = static_cast<std::size_t>(outputs);
    pool->run(chunks, [&](int ch, int thread) {
      const auto u = static_cast<std::size_t>(ch);
      fn(c, ch, scratch[static_cast<std::size_t>(thread)], grad != nullptr ? cgrad.data() + u * P : nullptr,
         csse.data() + u * K);
    });
    if (grad != nullptr) {
      grad->resize(params);
      for (std::size_t q = 0; q < P; ++q) (*grad)(static_cast<Eigen::Index>(q)) = cgrad[q];
      for (std::size_t ch = 1; ch < static_cast<std::size_t>(chunks); ++ch)
        for (std::size_t q = 0; q < P; ++q) (*grad)(static_cast<Eigen::Index>(q)) += cgrad[ch * P + q];
    }
    double e = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      double sk = csse[k];
      for (std::size_t ch = 1; ch < static_cast<std::size_t>(chunks); ++ch) sk += csse[ch * K + k];
      e += sk * w[k];
    }
    return e / static_cast<double>(n * outputs);
  }
};

BatchPass::BatchPass(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                     const Eigen::Ref<const Eigen::MatrixXd>& t, const Eigen::VectorXd& w, int threads)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (x.rows() != net.inputs() || t.rows() != net.outputs() || x.cols() != t.cols() || x.cols() == 0)
    throw TrainingError("batch pass: expected " + std::to_string(net.inputs()) + " input rows and " +
                        std::to_string(net.outputs()) +
                        " target rows with the same positive number of samples, got " +
                        std::to_string(x.rows()) + "x" + std::to_string(x.cols()) + " and " +
                        std::to_string(t.rows()) + "x" + std::to_string(t.cols()));
  if (w.size() != 0 && w.size() != net.outputs())
    throw TrainingError("output weights: expected " + std::to_string(net.outputs()) + ", got " +
                        std::to_string(w.size()));
  m.inputs = net.inputs();
  m.outputs = net.outputs();
  m.hidden = net.hidden();
  m.output = net.output_activation();
  Eigen::Index units = 0;
  for (int l = 0; l < net.layer_count(); ++l) {
    m.lin.push_back(net.layer_inputs(l));
    m.lout.push_back(net.layer_outputs(l));
    m.woff.push_back(net.weights_offset(l));
    m.boff.push_back(net.bias_offset(l));
    m.aoff.push_back(units);
    units += net.layer_outputs(l);
  }
  m.params = net.parameter_count();
  m.n = x.cols();
  m.blocks = static_cast<int>((m.n + kBlock - 1) / kBlock);
  m.chunks = (m.blocks + kChunkBlocks - 1) / kChunkBlocks;
  m.masked = m.n % kBlock != 0;
  const Eigen::Index tail =
      m.n - static_cast<Eigen::Index>(m.blocks - 1) * kBlock;  // samples in the last block
  m.mask.assign(kVecs);
  for (int r = 0; r < kVecs; ++r)
    for (int lane = 0; lane < 4; ++lane)
      m.mask[static_cast<std::size_t>(r)][lane] = r * 4 + lane < tail ? 1.0 : 0.0;
  auto pack = [&](const Eigen::Ref<const Eigen::MatrixXd>& src, VecBuf& dst) {
    const Eigen::Index rows = src.rows();
    dst.assign(static_cast<std::size_t>(m.blocks) * static_cast<std::size_t>(rows) * kVecs);
    for (Eigen::Index s = 0; s < m.n; ++s) {
      const Eigen::Index b = s / kBlock, within = s % kBlock;
      for (Eigen::Index f = 0; f < rows; ++f)
        dst[static_cast<std::size_t>((b * rows + f) * kVecs + within / 4)][within % 4] = src(f, s);
    }
  };
  pack(x, m.x);
  pack(t, m.t);
  m.w.assign(static_cast<std::size_t>(m.outputs), 1.0);
  for (Eigen::Index k = 0; k < w.size(); ++k) m.w[static_cast<std::size_t>(k)] = w(k);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  m.threads = std::clamp(threads, 1, m.chunks);
  m.scratch.resize(static_cast<std::size_t>(m.threads));
  for (Scratch& s : m.scratch) {
    s.act.assign(static_cast<std::size_t>(units) * kVecs);
    s.delta.assign(static_cast<std::size_t>(units) * kVecs);
    s.gacc.assign(static_cast<std::size_t>(m.params));
    s.sacc.assign(static_cast<std::size_t>(m.outputs));
  }
  m.cgrad.assign(static_cast<std::size_t>(m.chunks) * static_cast<std::size_t>(m.params), 0.0);
  m.csse.assign(static_cast<std::size_t>(m.chunks) * static_cast<std::size_t>(m.outputs), 0.0);
  m.pool = std::make_unique<ChunkPool>(m.threads);
}

BatchPass::~BatchPass() = default;

double BatchPass::mse(const Mlp& net) { return impl_->run(net, nullptr); }

double BatchPass::mse_gradient(const Mlp& net, Eigen::VectorXd& grad) { return impl_->run(net, &grad); }

Eigen::Index BatchPass::size() const { return impl_->n; }

int BatchPass::threads() const { return impl_->threads; }

bool BatchPass::vectorised() { return have_avx2(); }

void BatchPass::allow_vectorised(bool allow) { g_allow_avx2.store(allow, std::memory_order_relaxed); }

}  // namespace hydrocast::nn
