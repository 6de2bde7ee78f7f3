// Flags of the fit stage, shared by `fit` and `run`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "cli/flag_checks.h"
#include "fitters/noise_fit.h"
#include "lib/parallel.h"

namespace sn::cli {

struct FitFlags {
  std::string model = "auto";    ///< auto | SPEC
  int max_gm = 3;                ///< auto: at most this many GM terms
  int bootstrap = 0;             ///< parametric bootstrap replicates
  std::uint64_t seed = 1;        ///< bootstrap seed
  bool refine = true;            ///< refine white+GM fits of short records by the exact likelihood
  void Add(CLI::App& app) {
    app.add_option("--model", model, "auto, or terms joined by '+': quantization, white, bias_instability, gm, "
                                     "random_walk, rate_ramp (gm repeatable)")->capture_default_str();
    app.add_option("--max-gm", max_gm, "auto selection: at most this many Gauss-Markov terms (0-3)")
        ->check(CLI::Range(0, 3))->capture_default_str();
    app.add_option("--bootstrap", bootstrap, "parametric bootstrap replicates (0 = off)")->check(NonNegativeInteger());
    app.add_option("--seed", seed, "seed of the bootstrap simulations");
    app.add_flag("--refine,!--no-refine", refine,
                 "refine white+gm[+gm][+random_walk] fits of records shorter than 300 T by the exact likelihood of "
                 "block means (docs/theory.md, Likelihood refinement; default on; --no-refine keeps the Allan fit)");
  }
  [[nodiscard]] Expected<FitOptions> ToOptions() const {
    FitOptions o;
    o.auto_select = model == "auto";
    if (!o.auto_select) {
      auto spec = ParseModelSpec(model);
      if (!spec) return UsageError("--model: " + spec.error().message);
      o.spec = *spec;
    }
    o.max_gauss_markov = max_gm;
    o.bootstrap = bootstrap;
    o.bootstrap_seed = seed;
    o.bootstrap_threads = DefaultJobs();  // replicates are independent; results do not depend on it
    if (auto ok = o.Validate(); !ok) return UsageError(ok.error().message);
    return o;
  }
};

}  // namespace sn::cli
