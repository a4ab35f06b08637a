// case.yaml `material` section: a good section parses with its units, and
// each bad value is refused with an InputError naming its key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "material/goh.hpp"
#include "material/material_config.hpp"
#include "material/neo_hookean.hpp"
#include "material/wall_models.hpp"

using namespace tunica::material;
using tunica::ConfigNode;
using tunica::InputError;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

ConfigNode section(const std::string& yaml) {
  return ConfigNode(YAML::Load(yaml), "case.yaml", "material", "coarse");
}

const char* kGoodGoh = R"(
wall: {model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: 0.226, theta: 47 deg,
       bulk_modulus: 676.2 kPa, density: 1.2 g/cm^3}
fluid: {density: 1.06 g/cm^3, viscosity: 0.04 P}
)";

}  // namespace

TEST(MaterialConfig, GohWallAndFluidParseWithUnits) {
  const Materials m = read_materials(section(kGoodGoh));
  ASSERT_TRUE(m.wall);
  const auto* goh = dynamic_cast<const GOH*>(&m.wall->isochoric());
  ASSERT_NE(goh, nullptr);
  EXPECT_DOUBLE_EQ(goh->mu(), 4.14e5);  // dyn/cm^2
  EXPECT_DOUBLE_EQ(goh->k1(), 2.0188e7);
  EXPECT_DOUBLE_EQ(goh->k2(), 20);
  EXPECT_DOUBLE_EQ(goh->dispersion().kappa_ip, 0.226);
  EXPECT_TRUE(goh->dispersion().symmetric());
  EXPECT_FALSE(goh->tension_switch().active());  // default: the paper's fibres bear compression
  const auto* vol = dynamic_cast<const SimoTaylorVolumetric*>(&m.wall->volumetric());
  ASSERT_NE(vol, nullptr);
  EXPECT_DOUBLE_EQ(vol->bulk_modulus(), 6.762e6);
  EXPECT_DOUBLE_EQ(m.wall->rho0(), 1.2);
  ASSERT_TRUE(m.fiber_angles);
  EXPECT_NEAR(m.fiber_angles->theta, 47 * kDeg, 1e-15);
  EXPECT_EQ(m.fiber_angles->gamma, 0.0);
  EXPECT_DOUBLE_EQ(m.fluid.density(), 1.06);
  EXPECT_DOUBLE_EQ(m.fluid.viscosity(), 0.04);
}

TEST(MaterialConfig, IncompressibleNeoHookeanAndDefaults) {
  const Materials m = read_materials(section(
      "wall: {model: neo-hookean, mu: 255.04 kPa, incompressible: true}\n"
      "fluid: {viscosity: 4 cP}"));
  ASSERT_TRUE(m.wall);
  const auto* nh = dynamic_cast<const NeoHookean*>(&m.wall->isochoric());
  ASSERT_NE(nh, nullptr);
  EXPECT_DOUBLE_EQ(nh->mu(), 2.5504e6);
  EXPECT_TRUE(m.wall->incompressible());
  EXPECT_DOUBLE_EQ(m.wall->rho0(), 1.0);  // the paper's wall density
  EXPECT_FALSE(m.fiber_angles);
  EXPECT_DOUBLE_EQ(m.fluid.density(), 1.06);
  EXPECT_DOUBLE_EQ(m.fluid.viscosity(), 0.04);
}

TEST(MaterialConfig, RigidCaseHasNoWallAndDefaultBlood) {
  const Materials m = read_materials(section("{}"));
  EXPECT_FALSE(m.wall);
  EXPECT_DOUBLE_EQ(m.fluid.density(), kBloodDensity);
  EXPECT_DOUBLE_EQ(m.fluid.viscosity(), kBloodViscosity);
}

TEST(MaterialConfig, OutOfPlaneAngleAndPlainCgsNumbers) {
  const ConfigNode wall = section(
      "{model: goh, mu: 414000, k1: 0, k2: 1, theta: 0.5, gamma: -10 deg, bulk_modulus: 1e7}");
  const FiberAngles a = read_fiber_angles(wall);
  EXPECT_DOUBLE_EQ(a.theta, 0.5);
  EXPECT_NEAR(a.gamma, -10 * kDeg, 1e-15);
  const MixedSolid solid = read_wall_material(wall);
  EXPECT_DOUBLE_EQ(dynamic_cast<const GOH&>(solid.isochoric()).dispersion().kappa_op, 0.0);  // default: HGO
}

TEST(MaterialConfig, GohReadsTheDispersionWeightsAndTheTensionSwitch) {
  const MixedSolid solid = read_wall_material(section(
      "{model: goh, mu: 1 kPa, k1: 1 kPa, k2: 20, theta: 40 deg, bulk_modulus: 1 MPa, kappa_ip: 0.25, kappa_op: 0.02,"
      " tension_only: {criterion: I4, form: smooth, width: 0.02}}"));
  const auto& goh = dynamic_cast<const GOH&>(solid.isochoric());
  EXPECT_EQ(goh.dispersion().kappa_ip, 0.25);
  EXPECT_EQ(goh.dispersion().kappa_op, 0.02);
  EXPECT_TRUE(solid.uses_fiber_normals());
  EXPECT_EQ(goh.tension_switch().criterion, FiberSwitch::Criterion::kI4);
  EXPECT_EQ(goh.tension_switch().form, FiberSwitch::Form::kSmooth);
  EXPECT_EQ(goh.tension_switch().width, 0.02);
  const MixedSolid sharp = read_wall_material(
      section("{model: goh, mu: 1 kPa, k1: 1 kPa, k2: 20, theta: 40 deg, bulk_modulus: 1 MPa, tension_only: {criterion: E}}"));
  const auto& s = dynamic_cast<const GOH&>(sharp.isochoric()).tension_switch();
  EXPECT_EQ(s.criterion, FiberSwitch::Criterion::kE);
  EXPECT_EQ(s.form, FiberSwitch::Form::kSharp);  // the default form
  EXPECT_FALSE(sharp.uses_fiber_normals());
}

TEST(MaterialConfig, LinearElasticEitherLameOrYoungPoisson) {
  const LinearElastic a = read_linear_elastic(section("{lambda: 2 MPa, mu: 1 MPa}"));
  EXPECT_DOUBLE_EQ(a.lambda(), 2e7);
  EXPECT_DOUBLE_EQ(a.mu(), 1e7);
  const LinearElastic b = read_linear_elastic(section("{youngs_modulus: 200 kPa, poisson_ratio: 0.3}"));
  EXPECT_NEAR(b.mu(), 2e6 / 2.6, 1e-8);
  EXPECT_THROW(read_linear_elastic(section("{lambda: 2 MPa, poisson_ratio: 0.3}")), InputError);
  EXPECT_THROW(read_linear_elastic(section("{youngs_modulus: 1 MPa, poisson_ratio: 0.5}")),
               InputError);
}

// One bad material section and the key its refusal must name.
struct Bad {
  const char* name;
  const char* yaml;
  const char* key;
};

class MaterialConfigRefuses : public ::testing::TestWithParam<Bad> {};

TEST_P(MaterialConfigRefuses, NamingTheKey) {
  const Bad& b = GetParam();
  try {
    read_materials(section(b.yaml));
    FAIL() << "accepted: " << b.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "case.yaml");
    EXPECT_EQ(e.record(), std::string("key ") + b.key) << e.what();
  }
}

#define GOH_WALL(extra) "wall: {model: goh, k2: 20, theta: 47 deg, " extra "}"
const Bad kBad[] = {
    {"negative_mu", GOH_WALL("mu: -41.4 kPa, k1: 1 kPa, bulk_modulus: 1 MPa"), "material.wall.mu"},
    {"zero_mu", GOH_WALL("mu: 0, k1: 1 kPa, bulk_modulus: 1 MPa"), "material.wall.mu"},
    {"missing_mu", GOH_WALL("k1: 1 kPa, bulk_modulus: 1 MPa"), "material.wall.mu"},
    {"mu_not_a_pressure", GOH_WALL("mu: 41.4 cm, k1: 1 kPa, bulk_modulus: 1 MPa"),
     "material.wall.mu"},
    {"negative_k1", GOH_WALL("mu: 1 kPa, k1: -1 kPa, bulk_modulus: 1 MPa"), "material.wall.k1"},
    {"missing_k1", GOH_WALL("mu: 1 kPa, bulk_modulus: 1 MPa"), "material.wall.k1"},
    {"zero_k2", "wall: {model: goh, mu: 1 kPa, k1: 1 kPa, k2: 0, theta: 1, bulk_modulus: 1 MPa}",
     "material.wall.k2"},
    {"kappa_above_third", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa: 0.34, bulk_modulus: 1 MPa"),
     "material.wall.kappa"},
    {"negative_kappa", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa: -0.01, bulk_modulus: 1 MPa"),
     "material.wall.kappa"},
    {"negative_bulk_modulus", GOH_WALL("mu: 1 kPa, k1: 1 kPa, bulk_modulus: -1 MPa"),
     "material.wall.bulk_modulus"},
    {"missing_bulk_modulus", GOH_WALL("mu: 1 kPa, k1: 1 kPa"), "material.wall.bulk_modulus"},
    {"bulk_modulus_and_incompressible",
     GOH_WALL("mu: 1 kPa, k1: 1 kPa, bulk_modulus: 1 MPa, incompressible: true"),
     "material.wall.bulk_modulus"},
    {"incompressible_not_a_flag", GOH_WALL("mu: 1 kPa, k1: 1 kPa, incompressible: maybe"),
     "material.wall.incompressible"},
    {"zero_density", GOH_WALL("mu: 1 kPa, k1: 1 kPa, bulk_modulus: 1 MPa, density: 0 g/cm^3"),
     "material.wall.density"},
    {"theta_too_large",
     "wall: {model: goh, mu: 1 kPa, k1: 1 kPa, k2: 1, theta: 200 deg, bulk_modulus: 1 MPa}",
     "material.wall.theta"},
    {"missing_theta", "wall: {model: goh, mu: 1 kPa, k1: 1 kPa, k2: 1, bulk_modulus: 1 MPa}",
     "material.wall.theta"},
    {"gamma_too_large", GOH_WALL("mu: 1 kPa, k1: 1 kPa, bulk_modulus: 1 MPa, gamma: 100 deg"),
     "material.wall.gamma"},
    {"unknown_model", "wall: {model: mooney-rivlin, mu: 1 kPa, bulk_modulus: 1 MPa}",
     "material.wall.model"},
    {"missing_model", "wall: {mu: 1 kPa, bulk_modulus: 1 MPa}", "material.wall.model"},
    {"fibre_key_on_neo_hookean", "wall: {model: neo-hookean, mu: 1 kPa, k1: 1 kPa, "
     "bulk_modulus: 1 MPa}", "material.wall.k1"},
    {"typo", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kapa: 0.1, bulk_modulus: 1 MPa"),
     "material.wall.kapa"},
    {"kappa_and_kappa_ip", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa: 0.1, kappa_ip: 0.1, kappa_op: 0, bulk_modulus: 1 MPa"),
     "material.wall.kappa"},
    {"kappa_ip_alone", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa_ip: 0.1, bulk_modulus: 1 MPa"), "material.wall.kappa_op"},
    {"negative_kappa_op", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa_ip: 0.1, kappa_op: -0.1, bulk_modulus: 1 MPa"),
     "material.wall.kappa_op"},
    {"dispersion_past_the_mean", GOH_WALL("mu: 1 kPa, k1: 1 kPa, kappa_ip: 0.45, kappa_op: 0.2, bulk_modulus: 1 MPa"),
     "material.wall.kappa_op"},
    {"tension_only_not_a_map", GOH_WALL("mu: 1 kPa, k1: 1 kPa, tension_only: true, bulk_modulus: 1 MPa"),
     "material.wall.tension_only"},
    {"tension_only_without_criterion", GOH_WALL("mu: 1 kPa, k1: 1 kPa, tension_only: {form: smooth}, bulk_modulus: 1 MPa"),
     "material.wall.tension_only.criterion"},
    {"tension_only_unknown_criterion", GOH_WALL("mu: 1 kPa, k1: 1 kPa, tension_only: {criterion: I6}, bulk_modulus: 1 MPa"),
     "material.wall.tension_only.criterion"},
    {"tension_only_width_of_sharp", GOH_WALL("mu: 1 kPa, k1: 1 kPa, tension_only: {criterion: E, width: 0.1}, bulk_modulus: 1 MPa"),
     "material.wall.tension_only.width"},
    {"tension_only_zero_width", GOH_WALL("mu: 1 kPa, k1: 1 kPa, tension_only: {criterion: E, form: smooth, width: 0}, bulk_modulus: 1 MPa"),
     "material.wall.tension_only.width"},
    {"negative_viscosity", "fluid: {viscosity: -0.04 P}", "material.fluid.viscosity"},
    {"viscosity_not_a_viscosity", "fluid: {viscosity: 0.04 kPa}", "material.fluid.viscosity"},
    {"zero_fluid_density", "fluid: {density: 0}", "material.fluid.density"},
    {"unknown_fluid_key", "fluid: {viscocity: 0.04 P}", "material.fluid.viscocity"},
    {"unknown_section", "solid: {model: goh}", "material.solid"},
};
#undef GOH_WALL

INSTANTIATE_TEST_SUITE_P(BadValues, MaterialConfigRefuses, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<Bad>& info) {
                           return std::string(info.param.name);
                         });

TEST(MaterialConfig, MessagesSayWhatIsWrong) {
  try {
    read_materials(section(
        "wall: {model: goh, mu: 1 kPa, k1: 1 kPa, k2: 1, kappa: 0.5, theta: 1, bulk_modulus: 1}"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kappa must be in [0, 1/3] (got 0.5)"),
              std::string::npos) << e.what();
  }
  try {
    read_materials(section("wall: {model: goh, mu: 1 kPa, k1: 1, k2: 1, kapa: 0.1, theta: 1}"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'kappa'"), std::string::npos) << e.what();
  }
}

// The wall-model table: every model reads exactly its keys, says whether it
// needs fibres as its energy does, and is a valid scene.wall. A model added
// to the table with a key this test has no value for fails here first.
TEST(WallModels, EveryModelReadsItsKeysAndNoOther) {
  const std::map<std::string, std::string> sample = {{"mu", "40 kPa"},    {"k1", "2000 kPa"},   {"k2", "20"},
                                                     {"kappa", "0.2"},    {"theta", "40 deg"},  {"gamma", "5 deg"},
                                                     {"kappa_ip", "0.2"}, {"kappa_op", "0.1"},
                                                     {"tension_only", "{criterion: E}"}};
  // Keys that are another form of one already given (kappa or kappa_ip and
  // kappa_op): the sample takes the first form, and the second in its place.
  const std::map<std::string, std::string> second_form = {{"kappa_ip", "kappa"}, {"kappa_op", "kappa"}};
  ASSERT_GE(wall_models().size(), 2u);
  for (const WallModel& m : wall_models()) {
    std::string yaml = "wall: {model: " + m.name + ", bulk_modulus: 600 kPa", other = yaml;
    for (const std::string& k : m.keys) {
      ASSERT_TRUE(sample.count(k)) << m.name << ": no sample value for key " << k << ": add one to this test";
      const bool second = second_form.count(k) > 0;
      const bool replaced = std::any_of(second_form.begin(), second_form.end(), [&](const auto& kv) {
        return kv.second == k && std::count(m.keys.begin(), m.keys.end(), kv.first);
      });
      if (!second) yaml += ", " + k + ": " + sample.at(k);
      if (!replaced) other += ", " + k + ": " + sample.at(k);
    }
    if (other != yaml) EXPECT_NO_THROW(read_materials(section(other + "}"))) << other;
    const Materials read = read_materials(section(yaml + "}"));
    ASSERT_TRUE(read.wall) << m.name;
    EXPECT_EQ(read.wall->isochoric().name(), m.name);
    EXPECT_EQ(read.wall->uses_fibers(), m.needs_fibres) << m.name;
    EXPECT_EQ(find_wall_model(m.name), &m);
    // A key of no model is refused, naming it.
    try {
      read_materials(section(yaml + ", stiffness: 3}"));
      ADD_FAILURE() << m.name << " accepted an unknown key";
    } catch (const InputError& e) {
      EXPECT_EQ(e.record(), "key material.wall.stiffness") << e.what();
    }
  }
  EXPECT_EQ(find_wall_model("rigid"), nullptr);
  EXPECT_EQ(wall_model_names().front(), wall_models().front().name);
}
