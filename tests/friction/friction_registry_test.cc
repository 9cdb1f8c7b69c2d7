// The model registry: every model builds from its defaults, and a key shared by several
// models means the same in each (the [friction] section registers every key once).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "friction/curve.h"
#include "friction/friction_test_util.h"
#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

TEST(Registry, ListsEveryModelOnce) {
  std::set<std::string> names;
  for (const ModelInfo& info : all_models()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_EQ(find_model(info.name), &info);
    EXPECT_FALSE(info.summary.empty());
  }
  for (const std::string name : {"none", "coulomb", "coulomb_viscous", "stiction", "stribeck",
                                 "thesis", "dahl", "dahl_general", "lugre"})
    EXPECT_EQ(names.count(name), 1u) << name;
  EXPECT_EQ(find_model("nonsense"), nullptr);
  EXPECT_NE(model_names().find("lugre"), std::string::npos);
}

TEST(Registry, HelpListsModelsInRegistrationOrder) {
  // simplest first, as the help text and the thesis introduce them
  EXPECT_EQ(model_names(),
            "none | coulomb | coulomb_viscous | stiction | stribeck | thesis | dahl | "
            "dahl_general | lugre");
  EXPECT_EQ(&models().entries(), &all_models());
  EXPECT_EQ(models().find("thesis"), find_model("thesis"));
}

TEST(Registry, SharedKeysMeanTheSameEverywhere) {
  std::map<std::string, ParameterSpec> seen;
  for (const ModelInfo& info : all_models())
    for (const ParameterSpec& spec : info.parameters) {
      EXPECT_FALSE(spec.unit.empty()) << info.name << "." << spec.key;
      EXPECT_FALSE(spec.meaning.empty()) << info.name << "." << spec.key;
      EXPECT_GE(spec.default_value, spec.minimum) << info.name << "." << spec.key;
      const auto [it, fresh] = seen.emplace(spec.key, spec);
      if (fresh) continue;
      EXPECT_EQ(spec.unit, it->second.unit) << spec.key;
      EXPECT_EQ(spec.meaning, it->second.meaning) << spec.key;
      EXPECT_EQ(spec.default_value, it->second.default_value) << spec.key;
      EXPECT_EQ(spec.minimum, it->second.minimum) << spec.key;
    }
  EXPECT_EQ(shared_parameter("a_c").unit, "N");
  EXPECT_EQ(shared_parameter("sigma0").unit, "N/m");
  EXPECT_THROW(shared_parameter("b1"), std::out_of_range);
}

TEST(Registry, EveryModelBuildsFromItsDefaults) {
  for (const ModelInfo& info : all_models())
    for (ZeroSpeedMode mode : {ZeroSpeedMode::naive, ZeroSpeedMode::stick}) {
      auto model = make_model(info, {}, mode);
      ASSERT_NE(model, nullptr) << info.name;
      const bool is_static = dynamic_cast<const StaticFriction*>(model.get()) != nullptr;
      EXPECT_EQ(is_static, info.static_law && info.name != "none") << info.name;
      if (is_static) {
        EXPECT_EQ(dynamic_cast<const StaticFriction&>(*model).mode(), mode);
      }
      FrictionInput in;
      in.v = 0.3;
      in.applied_force = 2;
      in.mass = 5;
      const double f = model->force(in);
      EXPECT_TRUE(std::isfinite(f)) << info.name;
      if (info.name != "none") {
        EXPECT_GT(f, 0.0) << info.name << " opposes motion";
      }
      const bool dynamic = !info.static_law && info.name != "none";
      EXPECT_EQ(model->presliding_length(0) > 0, dynamic) << info.name;
    }
}

TEST(Registry, StaticModelsAreOddInVelocity) {
  for (const ModelInfo& info : all_models()) {
    if (!info.static_law) continue;
    auto model = make_model(info, {}, ZeroSpeedMode::stick);
    for (double v : {1e-4, 0.1, 2.0})
      EXPECT_DOUBLE_EQ(steady_state_force(*model, -v), -steady_state_force(*model, v)) << info.name;
  }
}

TEST(Registry, GivenValuesOverrideDefaults) {
  auto model = testing::make("coulomb_viscous", {{"a_c", "2"}, {"F_v", "0.5"}});
  EXPECT_DOUBLE_EQ(steady_state_force(*model, 2.0), 3.0);
  auto defaults = testing::make("coulomb_viscous", {{"a_c", "2"}});
  EXPECT_DOUBLE_EQ(steady_state_force(*defaults, 2.0), 4.0);  // F_v = 1 N s/m
}

TEST(Registry, ThesisSection4_9TimeVaryingCoulomb) {
  // F = (6 + sin(0.05 t)) sgn(v), sliding and at rest
  auto model = testing::make("coulomb", {{"a_c", "6 + sin(0.05*t)"}});
  FrictionInput in;
  in.v = -0.2;
  in.mass = 5;
  for (double t = 0; t < 200; t += 1.37) {
    in.t = t;
    EXPECT_NEAR(model->force(in), -(6 + std::sin(0.05 * t)), 1e-14);
  }
  // held at rest by 5.5 N until a_c(t) first drops below it, at t = (7 pi/6)/0.05 s
  testing::Body body;
  while (body.v == 0 && body.t < 100) testing::tick(*model, body, 5.5, 5, 1e-3);
  EXPECT_NEAR(body.t, 7 * std::numbers::pi / 6 / 0.05, 2e-3);
}

}  // namespace
}  // namespace sliderlab::friction
