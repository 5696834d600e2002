// SPDX-License-Identifier: GPL-3.0-or-later
// One full-batch backpropagation epoch of core/nn against FANN 2.2's
// fann_train_epoch with FANN_TRAIN_BATCH, same network shape, same weights,
// same 20,000 samples. FANN is set up to compute the same logistic network:
// FANN_SIGMOID hidden units with steepness 0.5 (FANN's sigmoid is
// 1/(1+exp(-2 s x))), FANN_LINEAR output with steepness 1, FANN_ERRORFUNC_LINEAR.
//
// Before timing, the program checks (and exits non-zero on failure) that
//  - Mlp::forward_one equals fann_run on the same weights (relative
//    difference < 1e-12), and
//  - one epoch changes the weights as FANN's epoch does. FANN's batch step is
//    w += (lr_fann / N) * sum_n (t - y) dy/dw; the core/nn step is
//    w -= lr * dE/dw with E the MSE over N*K values, so lr = lr_fann * K / 2
//    gives the same update (FANN computes lr_fann / N in float, hence the
//    1e-5 tolerance on the update).
// After the run it prints the time ratio core/nn : FANN per shape.
#include <benchmark/benchmark.h>
#include <doublefann.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "nn/backprop.hpp"
#include "nn/mlp.hpp"

namespace {

using hydrocast::nn::BackpropStep;
using hydrocast::nn::Dataset;
using hydrocast::nn::Mlp;
using hydrocast::nn::Rng;
using hydrocast::nn::uniform;
using hydrocast::nn::uniform01;

constexpr int kSamples = 20000;

struct FannDeleter {
  void operator()(fann* a) const { fann_destroy(a); }
  void operator()(fann_train_data* d) const { fann_destroy_train(d); }
};
using FannPtr = std::unique_ptr<fann, FannDeleter>;
using FannDataPtr = std::unique_ptr<fann_train_data, FannDeleter>;

struct Shape {
  std::string name;
  std::vector<unsigned> layers;
};

Dataset make_data(const Shape& s, std::uint64_t seed) {
  const int nin = static_cast<int>(s.layers.front()), nout = static_cast<int>(s.layers.back());
  Rng rng(seed);
  Dataset d{Eigen::MatrixXd(nin, kSamples), Eigen::MatrixXd(nout, kSamples)};
  for (int n = 0; n < kSamples; ++n) {
    double acc = 0.0;
    for (int j = 0; j < nin; ++j) {
      d.inputs(j, n) = uniform01(rng);
      acc += (j + 1) * d.inputs(j, n);
    }
    for (int k = 0; k < nout; ++k) d.targets(k, n) = 0.5 + 0.4 * std::sin(0.3 * acc + k);
  }
  return d;
}

Mlp make_net(const Shape& s, std::uint64_t seed) {
  std::vector<int> hidden(s.layers.begin() + 1, s.layers.end() - 1);
  Mlp net(static_cast<int>(s.layers.front()), hidden, static_cast<int>(s.layers.back()));
  // Small weights keep FANN's sigmoid derivative out of its [0.01, 0.99] clip.
  Rng rng(seed);
  for (Eigen::Index k = 0; k < net.parameter_count(); ++k) net.parameters()[k] = uniform(rng, -0.3, 0.3);
  return net;
}

FannPtr make_fann(const Shape& s, float learning_rate) {
  FannPtr ann(fann_create_standard_array(static_cast<unsigned>(s.layers.size()), s.layers.data()));
  fann_set_activation_function_hidden(ann.get(), FANN_SIGMOID);
  fann_set_activation_steepness_hidden(ann.get(), 0.5);
  fann_set_activation_function_output(ann.get(), FANN_LINEAR);
  fann_set_activation_steepness_output(ann.get(), 1.0);
  fann_set_train_error_function(ann.get(), FANN_ERRORFUNC_LINEAR);
  fann_set_training_algorithm(ann.get(), FANN_TRAIN_BATCH);
  fann_set_learning_rate(ann.get(), learning_rate);
  fann_set_learning_momentum(ann.get(), 0.0f);
  return ann;
}

FannDataPtr make_fann_data(const Dataset& d) {
  FannDataPtr f(fann_create_train(static_cast<unsigned>(d.size()), static_cast<unsigned>(d.inputs.rows()),
                                  static_cast<unsigned>(d.targets.rows())));
  for (Eigen::Index n = 0; n < d.size(); ++n) {
    for (Eigen::Index j = 0; j < d.inputs.rows(); ++j) f->input[n][j] = d.inputs(j, n);
    for (Eigen::Index k = 0; k < d.targets.rows(); ++k) f->output[n][k] = d.targets(k, n);
  }
  return f;
}

// FANN numbers neurons layer after layer, each layer ending with its bias
// neuron; a connection from neuron j of layer l (or its bias) to neuron i of
// layer l + 1 is W_l(i, j) (or b_l(i)).
struct NeuronMap {
  std::vector<unsigned> start;  // first neuron index of each layer
  std::vector<unsigned> size;   // neurons without bias
};

NeuronMap neuron_map(fann* ann) {
  const unsigned layers = fann_get_num_layers(ann);
  std::vector<unsigned> sizes(layers), bias(layers);
  fann_get_layer_array(ann, sizes.data());
  fann_get_bias_array(ann, bias.data());
  NeuronMap m;
  unsigned s = 0;
  for (unsigned l = 0; l < layers; ++l) {
    m.start.push_back(s);
    m.size.push_back(sizes[l]);
    s += sizes[l] + bias[l];
  }
  return m;
}

std::vector<fann_connection> connections(fann* ann) {
  std::vector<fann_connection> c(fann_get_total_connections(ann));
  fann_get_connection_array(ann, c.data());
  return c;
}

template <class Fn>
void for_each_connection(fann* ann, std::vector<fann_connection>& conns, Fn fn) {
  const NeuronMap m = neuron_map(ann);
  for (fann_connection& c : conns) {
    unsigned l = 0;
    while (l + 1 < m.start.size() && c.from_neuron >= m.start[l + 1]) ++l;
    const unsigned j = c.from_neuron - m.start[l];
    const unsigned i = c.to_neuron - m.start[l + 1];
    fn(c, static_cast<int>(l), static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j), j == m.size[l]);
  }
}

void copy_weights(const Mlp& net, fann* ann) {
  auto conns = connections(ann);
  if (static_cast<Eigen::Index>(conns.size()) != net.parameter_count()) {
    std::fprintf(stderr, "connection count %zu != parameter count %ld\n", conns.size(),
                 static_cast<long>(net.parameter_count()));
    std::exit(2);
  }
  for_each_connection(ann, conns,
                      [&](fann_connection& c, int l, Eigen::Index i, Eigen::Index j, bool is_bias) {
                        c.weight = is_bias ? net.bias(l)(i) : net.weights(l)(i, j);
                      });
  fann_set_weight_array(ann, conns.data(), static_cast<unsigned>(conns.size()));
}

Eigen::VectorXd fann_parameters(const Mlp& like, fann* ann) {
  Mlp net = like;
  auto conns = connections(ann);
  for_each_connection(ann, conns,
                      [&](fann_connection& c, int l, Eigen::Index i, Eigen::Index j, bool is_bias) {
                        if (is_bias) {
                          net.bias(l)(i) = c.weight;
                        } else {
                          net.weights(l)(i, j) = c.weight;
                        }
                      });
  return net.parameters();
}

bool check_shape(const Shape& s) {
  bool ok = true;
  const Dataset data = make_data(s, 1);
  Mlp net = make_net(s, 2);
  const float lr_fann = 0.7f;
  FannPtr ann = make_fann(s, lr_fann);
  copy_weights(net, ann.get());
  FannDataPtr fdata = make_fann_data(data);

  double worst = 0.0;
  for (Eigen::Index n = 0; n < 500; ++n) {
    std::vector<fann_type> in(data.inputs.col(n).data(), data.inputs.col(n).data() + data.inputs.rows());
    const fann_type* out = fann_run(ann.get(), in.data());
    const Eigen::VectorXd y = net.forward_one(data.inputs.col(n));
    for (Eigen::Index k = 0; k < y.size(); ++k) {
      worst = std::max(worst, std::abs(y[k] - out[k]) / std::max(std::abs(out[k]), 1e-300));
    }
  }
  std::printf("%-9s forward vs fann_run: max relative difference %.3g (limit 1e-12)\n", s.name.c_str(),
              worst);
  if (!(worst < 1e-12)) ok = false;

  const Eigen::VectorXd p0 = net.parameters();
  BackpropStep step(net, data);
  const double k_out = static_cast<double>(data.targets.rows());
  const double our_mse = step.epoch(static_cast<double>(lr_fann) * k_out / 2.0);
  const float fann_mse = fann_train_epoch(ann.get(), fdata.get());
  const Eigen::VectorXd d_ours = net.parameters() - p0;
  const Eigen::VectorXd d_fann = fann_parameters(net, ann.get()) - p0;
  const double upd = (d_ours - d_fann).cwiseAbs().maxCoeff() / d_fann.cwiseAbs().maxCoeff();
  std::printf(
      "%-9s one epoch: MSE %.9g (core/nn) vs %.9g (FANN); update max relative difference %.3g (limit 1e-5)\n",
      s.name.c_str(), our_mse, static_cast<double>(fann_mse), upd);
  if (!(upd < 1e-5) || !(std::abs(our_mse - fann_mse) <= 1e-5 * our_mse)) ok = false;
  return ok;
}

struct Fixture {
  Shape shape;
  Dataset data;
  Mlp net;
  FannPtr ann;
  FannDataPtr fdata;
};

std::vector<std::unique_ptr<Fixture>>& fixtures() {
  static std::vector<std::unique_ptr<Fixture>> f;
  return f;
}

// A learning rate small enough that thousands of epochs leave the weights
// where they started: the timing is of the same network throughout.
constexpr float kBenchLearningRate = 1e-6f;

void bm_hydrocast(benchmark::State& state, Fixture* f) {
  Mlp net = f->net;
  BackpropStep step(net, f->data);
  const double lr =
      static_cast<double>(kBenchLearningRate) * static_cast<double>(f->data.targets.rows()) / 2.0;
  for (auto _ : state) benchmark::DoNotOptimize(step.epoch(lr));
  state.SetItemsProcessed(state.iterations() * f->data.size());
}

void bm_fann(benchmark::State& state, Fixture* f) {
  for (auto _ : state) benchmark::DoNotOptimize(fann_train_epoch(f->ann.get(), f->fdata.get()));
  state.SetItemsProcessed(state.iterations() * f->data.size());
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (!r.error_occurred && r.run_type == Run::RT_Iteration) {
        ns_[r.benchmark_name()] = {r.GetAdjustedRealTime(), r.GetAdjustedCPUTime()};
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const std::map<std::string, std::pair<double, double>>& ns() const { return ns_; }

 private:
  std::map<std::string, std::pair<double, double>> ns_;  // real, CPU
};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Shape> shapes = {
      {"5-12-1", {5, 12, 1}}, {"6-9-10-5", {6, 9, 10, 5}}, {"8-8-1", {8, 8, 1}}};
  bool ok = true;
  for (const Shape& s : shapes) ok = check_shape(s) && ok;
  if (!ok) {
    std::fprintf(stderr, "bench_nn: core/nn and FANN disagree\n");
    return 1;
  }

  for (const Shape& s : shapes) {
    auto f = std::make_unique<Fixture>(Fixture{s, make_data(s, 1), make_net(s, 2), nullptr, nullptr});
    f->ann = make_fann(s, kBenchLearningRate);
    copy_weights(f->net, f->ann.get());
    f->fdata = make_fann_data(f->data);
    benchmark::RegisterBenchmark(("epoch/hydrocast/" + s.name).c_str(), bm_hydrocast, f.get())
        ->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark(("epoch/fann/" + s.name).c_str(), bm_fann, f.get())
        ->Unit(benchmark::kNanosecond);
    fixtures().push_back(std::move(f));
  }

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nOne batch epoch, %d samples, ns per epoch, ratio core/nn : FANN (target <= 1.5)\n",
              kSamples);
  for (const Shape& s : shapes) {
    const auto a = reporter.ns().find("epoch/hydrocast/" + s.name);
    const auto b = reporter.ns().find("epoch/fann/" + s.name);
    if (a == reporter.ns().end() || b == reporter.ns().end()) continue;
    std::printf("%-9s core/nn %10.0f ns (CPU %10.0f)   FANN %10.0f ns (CPU %10.0f)   ratio %.3f (CPU %.3f)\n",
                s.name.c_str(), a->second.first, a->second.second, b->second.first, b->second.second,
                a->second.first / b->second.first, a->second.second / b->second.second);
  }
  benchmark::Shutdown();
  return 0;
}
