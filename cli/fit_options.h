// Flags of the fit stage, shared by `fit` and `run`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "cli/flag_checks.h"
#include "lib/model_spec.h"
#include "workbench/analysis_settings.h"

namespace sn::cli {

struct FitFlags : FitSettings {
  void Add(CLI::App& app) {
    app.add_option("--model", model, "auto, or terms joined by '+': " + ModelSpecTermNames() + " (gm repeatable)")
        ->capture_default_str();
    app.add_option("--max-gm", max_gm, "auto selection: at most this many Gauss-Markov terms (0-3)")
        ->check(CLI::Range(0, 3))
        ->capture_default_str();
    app.add_option("--bootstrap", bootstrap, "parametric bootstrap replicates (0 = off)")->check(NonNegativeInteger());
    app.add_option("--seed", seed, "seed of the bootstrap simulations");
    app.add_flag("--refine,!--no-refine", refine,
                 "refine white+gm[+gm][+random_walk] and white+random_walk fits by the exact likelihood of "
                 "block means (docs/theory.md, \"Likelihood refinement and achievable accuracy\"; default on; "
                 "--no-refine keeps the Allan fit)");
    app.add_option("--selection", selection,
                   "--model auto: 'likelihood' chooses the terms by the exact likelihood of the samples after the "
                   "Allan criterion's search (docs/theory.md, \"Model selection by the likelihood\"); 'allan' keeps "
                   "the Allan criterion's choice")
        ->check(CLI::IsMember({"likelihood", "allan"}))
        ->capture_default_str();
  }
};

}  // namespace sn::cli
