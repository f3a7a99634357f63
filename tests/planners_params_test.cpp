// The planner parameters' one declaration (planners/params.hpp) against its uses: configs/SCHEMA.md
// embeds the generated table verbatim, every default lies in its own domain, and the registry
// refuses a value just outside each declared bound or choice list.
#include <gtest/gtest.h>

#include <filesystem>

#include "planners/registry.hpp"
#include "test_support.hpp"

namespace {

using namespace vigil::planners;

TEST(PlannerParams, SchemaTableIsTheGeneratedOne) {
  const std::string schema = vigil::test::read_text(std::filesystem::path(VIGIL_TEST_DATA) / ".." / ".." / "configs" / "SCHEMA.md");
  const std::string begin = "<!-- params:begin (vigil params --markdown) -->\n", end = "<!-- params:end -->";
  const auto a = schema.find(begin), b = schema.find(end);
  ASSERT_NE(a, std::string::npos) << "configs/SCHEMA.md lacks the marker " << begin;
  ASSERT_NE(b, std::string::npos) << "configs/SCHEMA.md lacks the marker " << end;
  EXPECT_EQ(schema.substr(a + begin.size(), b - a - begin.size()), params_markdown())
      << "configs/SCHEMA.md's parameter table is stale: paste the output of `vigil params --markdown`";
}

TEST(PlannerParams, DefaultsLieInTheirDomainAndResolveToThemselves) {
  for (const auto& name : planner_names()) {
    const auto planner = make_planner(name);
    const auto specs = all_param_specs(*planner);
    const Params resolved = resolve_params(name, Params::object());
    EXPECT_EQ(resolved.size(), specs.size()) << name;
    for (const auto& spec : specs) {
      EXPECT_NO_THROW(check_value(spec, spec.default_value)) << name << "." << spec.name;
      ASSERT_TRUE(resolved.contains(spec.name)) << name << "." << spec.name;
      EXPECT_EQ(resolved[spec.name], spec.default_value) << name << "." << spec.name;
      EXPECT_FALSE(spec.doc.empty()) << name << "." << spec.name << " has no doc line";
    }
  }
}

TEST(PlannerParams, ValuesJustOutsideEachBoundAreRefused) {
  int checked = 0;
  for (const auto& name : planner_names()) {
    for (const auto& spec : all_param_specs(*make_planner(name))) {
      const bool integer = spec.default_value.is_number_integer();
      const double step = integer ? 1.0 : 1e-9;
      if (spec.min) {
        const double below = spec.min_exclusive ? *spec.min : *spec.min - step;
        const nlohmann::json v = integer ? nlohmann::json(static_cast<long long>(below)) : nlohmann::json(below);
        EXPECT_THROW(resolve_params(name, {{spec.name, v}}), ParamError) << name << "." << spec.name << " = " << v;
        const nlohmann::json at = integer ? nlohmann::json(static_cast<long long>(*spec.min + (spec.min_exclusive ? 1 : 0)))
                                          : nlohmann::json(*spec.min + (spec.min_exclusive ? step : 0.0));
        EXPECT_NO_THROW(resolve_params(name, {{spec.name, at}})) << name << "." << spec.name << " = " << at;
        ++checked;
      }
      if (spec.max) {
        const nlohmann::json above = integer ? nlohmann::json(static_cast<long long>(*spec.max + 1)) : nlohmann::json(*spec.max * (1 + 1e-9));
        EXPECT_THROW(resolve_params(name, {{spec.name, above}}), ParamError) << name << "." << spec.name;
        ++checked;
      }
      if (!spec.choices.empty()) {
        EXPECT_THROW(resolve_params(name, {{spec.name, spec.choices.front() + "x"}}), ParamError) << name << "." << spec.name;
        for (const auto& c : spec.choices) EXPECT_NO_THROW(resolve_params(name, {{spec.name, c}})) << name << "." << spec.name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
