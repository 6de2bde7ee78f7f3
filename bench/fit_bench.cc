// Fitter benchmarks:
//  * speed: one channel, auto model selection, octave and 10-per-decade curves
//    (target < 1 s); a fixed-spec fit; the likelihood refinement; the parametric
//    bootstrap with B = 100 on a 1e7-sample record (target < 1 min).
//  * accuracy study (Iterations(1), counters): 50 seeds of GM + white at fs =
//    100 Hz, T = 100 s, L = 20T / 100T / 300T (docs/theory.md, "Likelihood refinement and achievable accuracy" model):
//    q95 of |relative error| of N, sigma, T for the weighted Allan fit, and for the likelihood refinement at 20T; the
//    ratio of the mean reported stderr to the Monte-Carlo spread; and model selection on the composite cases over 10
//    seeds.
//
// Measured (Release, 2 shared cores under load; CPU times):
//   one channel, auto selection, 2e6-sample GM+white+RW record: octave curve
//   (19 taus) 59 ms, 10-per-decade curve (54 taus) 149 ms (median of 3);
//   fixed spec white+gm 3.8 ms; likelihood refinement 0.19 s per 2e5 samples.
//   Accuracy, 50 seeds, q95 of |est/true - 1|:
//     L/T  estimator        N               sigma           T            stderr/MC sd (sigma, T)
//     20   Allan fit        0.0034 (0.003)  0.39 (0.34)     0.83 (1.1)   0.87, 0.78
//     20   + likelihood     0.0033          0.37            0.87 (mean T bias +0.9 %; Allan fit +4.8 %)
//     100  Allan fit        0.0013 (0.003)  0.18 (0.15)     0.47 (0.36)  0.93, 0.99
//     100  diagonal weights 0.0014          0.17            0.47         0.57, 0.64
//     100  + likelihood     0.0013          0.15            0.37
//     300  Allan fit        0.00065         0.063 (0.087)   0.13 (0.19)  1.14, 1.20
//   (N at 20 T is at the efficient limit 1.96/sqrt(2n) = 0.0031 for n = 2e5.)
//   Model selection, true terms picked (10 seeds; Table 1 x axis at L = 20 T: 5 seeds):
//     penalty        white+gm+rw  white+gm+gm  quant+white+BI  table1-x
//     ln n (default) 10/10        10/10        9/10            0/5 (picks white+random_walk)
//     ln(n)/2         9/10        10/10        9/10            2/5
//     ln(octaves)     7/10         8/10        8/10            4/5
//   Bootstrap B = 100 on 1e7 samples: 0.6 s CPU per replicate (simulation 0.40 s,
//   OADEV of 22 taus by the analysers' kernels, refit 0.01 s): 59.9 s on one
//   core, 29.5 s with 2 threads (fit --bootstrap uses all cores); was 85 s with
//   the plain OADEV loop.
//   Likelihood refinement (block means, m ~ 220): 1.3 ms per 2e5 samples, 11 ms
//   per 2e6 (every-sample likelihood: 190 ms per 2e5).
//   Accuracy with the block-mean likelihood, 400 seeds (q95; target in brackets):
//     L/T  estimator   N                sigma           T             stderr/MC sd (sigma, T)
//     20   Allan fit   0.0034           0.42            1.00          0.89, 0.76
//     20   likelihood  0.0034 (0.003)   0.338 (0.335)   0.71 (1.1)    1.01, 0.99
//     100  Allan fit   0.0015           0.149           0.375         0.91, 0.94
//     100  likelihood  0.0015 (0.003)   0.138 (0.15)    0.312 (0.36)  1.01, 1.00
//   (block-mean vs every-sample likelihood, 50 seeds: sigma 0.372/0.370, T 0.851/0.874 at 20 T;
//   0.153/0.152, 0.371/0.370 at 100 T.)
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "analyzers/allan_deviation.h"
#include "fitters/likelihood_fit.h"
#include "fitters/noise_fit.h"
#include "lib/simulator.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;
constexpr double kN = 8.727e-5, kSigma = 8.727e-5;

NoiseModel GmWhite(double t_c) {
  NoiseModel model;
  model.white = Parameter{kN};
  model.gauss_markov.push_back({Parameter{kSigma}, Parameter{t_c}, true});
  return model;
}

std::vector<double> Simulate(const NoiseModel& model, long long n, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = kRate;
  options.seed = seed;
  options.flicker_max_time_s = 10.0 * static_cast<double>(n) / kRate;
  auto sim = ChannelSimulator::Create(model, options);
  std::vector<double> y(static_cast<std::size_t>(n));
  if (sim) sim->Generate(y);
  return y;
}

AllanCurve Curve(std::span<const double> y, bool decade) {
  AllanOptions options;
  if (decade) {
    options.grid = TauGridKind::kPerDecade;
    options.taus_per_decade = 10;
  }
  return *ComputeAllanCurve(y, kRate, options);
}

double Quantile95(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
}

// --- speed -----------------------------------------------------------------

void BM_FitOneChannelAuto(benchmark::State& state) {
  NoiseModel model = GmWhite(100.0);
  model.random_walk = Parameter{2e-7};
  const auto y = Simulate(model, 2000000, 1);
  const AllanCurve curve = Curve(y, state.range(0) == 1);
  std::size_t candidates = 0;
  for (auto _ : state) {
    auto fit = FitNoiseModel(curve, nullptr, FitOptions{});
    candidates = fit ? fit->candidates.size() : 0;
    benchmark::DoNotOptimize(fit);
  }
  state.counters["taus"] = static_cast<double>(curve.size());
  state.counters["candidates"] = static_cast<double>(candidates);
  state.SetLabel(state.range(0) == 1 ? "10 per decade" : "octave");
}
BENCHMARK(BM_FitOneChannelAuto)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FitFixedSpec(benchmark::State& state) {
  const auto y = Simulate(GmWhite(100.0), 2000000, 2);
  const AllanCurve curve = Curve(y, false);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  for (auto _ : state) benchmark::DoNotOptimize(FitNoiseModel(curve, nullptr, options));
}
BENCHMARK(BM_FitFixedSpec)->Unit(benchmark::kMillisecond);

void BM_LikelihoodRefine(benchmark::State& state) {
  const long long n = state.range(0);
  const auto y = Simulate(GmWhite(100.0), n, 3);
  for (auto _ : state) benchmark::DoNotOptimize(RefineByLikelihood(y, kRate, GmWhite(100.0)));
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_LikelihoodRefine)->Arg(200000)->Arg(2000000)->Unit(benchmark::kMillisecond);

void BM_Bootstrap(benchmark::State& state) {
  const long long n = 10000000;
  const auto y = Simulate(GmWhite(100.0), n, 4);
  const AllanCurve curve = Curve(y, false);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  options.bootstrap = static_cast<int>(state.range(0));
  options.bootstrap_threads = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(FitNoiseModel(curve, nullptr, options));
  state.counters["B"] = static_cast<double>(options.bootstrap);
  state.counters["threads"] = static_cast<double>(options.bootstrap_threads);
}
BENCHMARK(BM_Bootstrap)->Args({100, 1})->Args({100, 2})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// --- accuracy study --------------------------------------------------------

void BM_AccuracyGmWhite(benchmark::State& state) {
  const double t_c = 100.0, ratio = static_cast<double>(state.range(0));
  const int seeds = state.range(3) > 0 ? static_cast<int>(state.range(3)) : 50;
  const long long n = static_cast<long long>(ratio * t_c * kRate);
  std::vector<double> en, es, et, ml_n, ml_s, ml_t, se_s, se_t, full_s, full_t, ml_se_s, ml_se_t;
  double block = 0.0;
  int unusable = 0;
  for (auto _ : state) {
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto y = Simulate(GmWhite(t_c), n, 1000 + seed);
      FitOptions options;
      options.auto_select = false;
      options.spec = *ParseModelSpec("white+gm");
      options.fit_psd = false;
      options.correlated_weights = state.range(1) == 1;
      auto fit = FitNoiseModel(Curve(y, false), nullptr, options);
      if (!fit) continue;
      unusable += !fit->usable;
      const auto& g = fit->model.gauss_markov[0];
      en.push_back(fit->model.white->value / kN - 1.0);
      es.push_back(g.sigma.value / kSigma - 1.0);
      et.push_back(g.correlation_time_s.value / t_c - 1.0);
      se_s.push_back(g.sigma.stderr_ / kSigma);
      se_t.push_back(g.correlation_time_s.stderr_ / t_c);
      if (ratio < 100.0 || state.range(2) == 1) {
        auto ml = RefineByLikelihood(y, kRate, fit->model);  // block means (the default)
        if (ml) {
          block = static_cast<double>(ml->block_size);
          ml_n.push_back(ml->model.white->value / kN - 1.0);
          ml_s.push_back(ml->model.gauss_markov[0].sigma.value / kSigma - 1.0);
          ml_t.push_back(ml->model.gauss_markov[0].correlation_time_s.value / t_c - 1.0);
          ml_se_s.push_back(ml->model.gauss_markov[0].sigma.stderr_ / kSigma);
          ml_se_t.push_back(ml->model.gauss_markov[0].correlation_time_s.stderr_ / t_c);
        }
        LikelihoodFitOptions every_sample;
        every_sample.block_size = 1;
        auto full = seeds <= 50 ? RefineByLikelihood(y, kRate, fit->model, every_sample)
                                : Expected<LikelihoodFit>(UsageError("skipped: many seeds"));
        if (full) {
          full_s.push_back(full->model.gauss_markov[0].sigma.value / kSigma - 1.0);
          full_t.push_back(full->model.gauss_markov[0].correlation_time_s.value / t_c - 1.0);
        }
      }
    }
  }
  auto sd = [](const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    return m / static_cast<double>(v.size());
  };
  state.counters["runs"] = static_cast<double>(en.size());
  state.counters["unusable"] = unusable;
  state.counters["wls_N_q95"] = Quantile95(en);
  state.counters["wls_sigma_q95"] = Quantile95(es);
  state.counters["wls_T_q95"] = Quantile95(et);
  state.counters["wls_T_mean"] = mean(et);
  state.counters["wls_sigma_se_over_sd"] = mean(se_s) / sd(es);
  state.counters["wls_T_se_over_sd"] = mean(se_t) / sd(et);
  state.counters["bound_sigma_1.5sqrt"] = 1.5 * std::sqrt(1.0 / ratio);
  if (!ml_t.empty()) {
    state.counters["ml_N_q95"] = Quantile95(ml_n);
    state.counters["ml_sigma_q95"] = Quantile95(ml_s);
    state.counters["ml_T_q95"] = Quantile95(ml_t);
    state.counters["ml_T_mean"] = mean(ml_t);
    state.counters["ml_block"] = block;
    state.counters["ml_sigma_se_over_sd"] = mean(ml_se_s) / sd(ml_s);
    state.counters["ml_T_se_over_sd"] = mean(ml_se_t) / sd(ml_t);
  }
  if (!full_t.empty()) {
    state.counters["full_sigma_q95"] = Quantile95(full_s);
    state.counters["full_T_q95"] = Quantile95(full_t);
    state.counters["full_T_mean"] = mean(full_t);
  }
}
// Args: L/T, full weighting matrix (1) or diagonal (0), likelihood also above 100 T (1),
// seeds (0 = 50; above 50 the every-sample likelihood is skipped).
BENCHMARK(BM_AccuracyGmWhite)
    ->Args({20, 1, 0, 0})
    ->Args({100, 1, 0, 0})
    ->Args({300, 1, 0, 0})
    ->Args({100, 0, 0, 0})
    ->Args({100, 1, 1, 0})
    ->Args({20, 1, 0, 400})
    ->Args({100, 1, 1, 400})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_SelectionComposite(benchmark::State& state) {
  struct Case {
    std::string spec;
    NoiseModel model;
    long long samples;
  };
  std::vector<Case> cases;
  NoiseModel a;
  a.white = Parameter{1e-3};
  a.gauss_markov.push_back({Parameter{5e-4}, Parameter{10.0}, true});
  a.random_walk = Parameter{2e-5};
  cases.push_back({"white+gm+random_walk", a, 2500000});
  NoiseModel b;
  b.white = Parameter{1e-3};
  b.gauss_markov.push_back({Parameter{2e-3}, Parameter{1.0}, true});
  b.gauss_markov.push_back({Parameter{1e-3}, Parameter{100.0}, true});
  cases.push_back({"white+gm+gm", b, 3000000});
  NoiseModel c;
  c.quantization = Parameter{1.8e-4};
  c.white = Parameter{1e-3};
  c.bias_instability = Parameter{1.5e-4};
  cases.push_back({"quantization+white+bias_instability", c, 1000000});
  NoiseModel d;  // Table 1 x axis (seed paper), L = 20 T
  d.white = Parameter{0.01};
  d.gauss_markov.push_back({Parameter{0.1}, Parameter{1.0e4}, true});
  cases.push_back({"white+gm", d, 20000000});
  NoiseModel e;  // a GM hump well above the white line, L = 67 T
  e.white = Parameter{5.9e-4};
  e.gauss_markov.push_back({Parameter{1e-3}, Parameter{300.0}, true});
  cases.push_back({"white+gm", e, 2000000});
  const Case& k = cases[static_cast<std::size_t>(state.range(0))];
  FitOptions options;
  options.penalty = static_cast<SelectionPenalty>(state.range(1));
  int right = 0, seeds = k.samples > 5000000 ? 5 : 20;
  std::string wrong;
  for (auto _ : state)
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto y = Simulate(k.model, k.samples, 500 + seed);
      auto fit = FitNoiseModel(Curve(y, false), nullptr, options);
      const bool ok = fit && fit->spec.ToString() == k.spec;
      right += ok;
      if (!ok) wrong += " " + (fit ? fit->spec.ToString() : std::string("(failed)"));
    }
  state.SetLabel(k.spec + (wrong.empty() ? "" : "; picked instead:" + wrong));
  state.counters["right"] = right;
  state.counters["seeds"] = seeds;
}
// Args: case, SelectionPenalty (0 ln n, 1 ln(n)/2, 2 ln octaves).
BENCHMARK(BM_SelectionComposite)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2}})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace sn

BENCHMARK_MAIN();
