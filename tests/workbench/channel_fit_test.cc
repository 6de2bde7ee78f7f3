// FitChannel's likelihood stage on records where the Allan fit leaves a random
// walk at its lower bound: the refinement starts the walk where it would just
// show and keeps the fit unusable unless the samples' likelihood determines it.
#include "workbench/channel_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/simulator.h"

namespace sn {
namespace {

TEST(ChannelFit, ARandomWalkTheAllanFitLeftAtItsBoundIsWeighedByTheLikelihood) {
  // White + GM (sigma 1e-4, T 50 s) + a random walk crossing the white line
  // at 1000 s, 3 h at 100 Hz: the walk's Cramér-Rao bound is ~50 %, and the
  // Allan fit drops it on about a fifth of the seeds.
  const double rate = 100.0, n_white = 1e-3, k = std::sqrt(3.0) * n_white / 1000.0;
  NoiseModel truth;
  truth.white = Parameter{n_white};
  truth.gauss_markov.push_back(GaussMarkovTerm{Parameter{1e-4}, Parameter{50.0}, true});
  truth.random_walk = Parameter{k};
  FitOptions options;
  options.auto_select = false;
  options.spec = ModelSpec{.white = true, .gauss_markov_count = 1, .random_walk = true};
  int at_bound = 0, rescued = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SimulatorOptions so;
    so.sample_rate_hz = rate;
    so.seed = seed;
    auto sim = ChannelSimulator::Create(truth, so);
    ASSERT_TRUE(sim.has_value());
    SampleBuffer samples(3 * 3600 * 100), workspace;
    sim->Generate(samples.span());
    AnalysisOptions ao;
    auto analysis = AnalyzeChannel(samples, rate, ao, workspace);
    ASSERT_TRUE(analysis.has_value()) << analysis.error().message;
    FitOptions allan_only = options;
    allan_only.refine_by_likelihood = false;
    auto plain = FitChannel(*analysis, FitSamples::InMemory(samples.span()), allan_only);
    auto fit = FitChannel(*analysis, FitSamples::InMemory(samples.span()), options);
    ASSERT_TRUE(plain.has_value() && fit.has_value());
    const auto& bound = plain->allan_fit.at_lower_bound;
    if (std::find(bound.begin(), bound.end(), "random_walk.density") == bound.end()) continue;
    ++at_bound;
    EXPECT_FALSE(plain->usable);
    if (!fit->usable) continue;
    ++rescued;
    // Usable only with the walk determined: a standard error above 0.
    ASSERT_TRUE(fit->model.random_walk.has_value());
    EXPECT_GT(fit->model.random_walk->value, fit->model.random_walk->stderr_) << seed;
    EXPECT_NE(fit->message.find("the likelihood of the samples determines"), std::string::npos);
  }
  // The case arises, and the likelihood takes some of the walks back.
  EXPECT_GT(at_bound, 0);
  EXPECT_GT(rescued, 0);
}

}  // namespace
}  // namespace sn

namespace sn {
namespace {

// The selection's close runners-up (params.yaml alternatives): clean ones
// within BIC_w 10 of the best, not the chosen one, each GM the record cannot
// tell from a random walk given as that random walk.
TEST(CloseAlternatives, KeepsTheCleanRunnersUpWithinTenAndMapsARandomWalkLikeGm) {
  FitResult fit;
  auto candidate = [](std::string spec, double criterion, bool clean, NoiseModel model) {
    Candidate c;
    c.spec = std::move(spec);
    c.criterion = criterion;
    c.clean = clean;
    c.model = std::move(model);
    return c;
  };
  NoiseModel white;
  white.white = Parameter{1e-3};
  NoiseModel slow = white;
  slow.gauss_markov.push_back({Parameter{2e-3}, Parameter{5e4}, true});
  NoiseModel fast = white;
  fast.gauss_markov.push_back({Parameter{2e-3}, Parameter{50.0}, true});
  fit.candidates = {candidate("white", 100.0, true, white), candidate("white+gm", 104.0, true, slow),
                    candidate("white+gm+gm", 109.5, true, fast), candidate("white+random_walk", 111.0, true, white),
                    candidate("white+bias_instability", 101.0, false, white)};
  const auto out = CloseAlternatives(fit, "white", 0.01, 1000.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].spec, "white+gm");
  EXPECT_DOUBLE_EQ(out[0].delta_criterion, 4.0);
  EXPECT_TRUE(out[0].model.gauss_markov.empty());
  ASSERT_TRUE(out[0].model.random_walk.has_value());
  EXPECT_NEAR(out[0].model.random_walk->value, 2e-3 * std::sqrt(2.0 / 5e4), 1e-15);
  EXPECT_EQ(out[1].spec, "white+gm+gm");
  ASSERT_EQ(out[1].model.gauss_markov.size(), 1u);  // T = 50 s < 1000 s: kept as a GM
  EXPECT_FALSE(out[1].model.random_walk.has_value());
}

}  // namespace
}  // namespace sn
