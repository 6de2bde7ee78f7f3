// The model spec text (lib/model_spec.h): a user names terms, never tones; a
// fitted spec written into results.json (with the fit's tones) parses back to
// the same spec.
#include <gtest/gtest.h>

#include "lib/model_spec.h"

namespace sn {
namespace {

TEST(ModelSpec, AUserCannotNameATone) {
  auto spec = ParseModelSpec("white+sinusoid");
  ASSERT_FALSE(spec.has_value());
  EXPECT_EQ(spec.error().code, ErrorCode::kUsage);
  EXPECT_NE(spec.error().message.find("unknown term 'sinusoid'"), std::string::npos) << spec.error().message;
}

TEST(ModelSpec, AFittedSpecWithTonesReadsBackAsWritten) {
  ModelSpec fitted;
  fitted.bias_instability = true;
  fitted.random_walk = true;
  fitted.gauss_markov_count = 1;
  fitted.sinusoid_count = 2;
  const std::string text = fitted.ToString();
  EXPECT_EQ(text, "bias_instability+gm+random_walk+sinusoid+sinusoid");
  auto back = ParseModelSpec(text, SpecSource::kFitted);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->sinusoid_count, 2);
  EXPECT_EQ(back->gauss_markov_count, 1);
  EXPECT_EQ(back->ToString(), text);
  EXPECT_EQ(back->ParameterCount(), fitted.ParameterCount());
}

}  // namespace
}  // namespace sn
