// The sign conventions written in accelcal/model/static_model.hpp, one test each.
#include <gtest/gtest.h>

#include <cmath>

#include <numbers>

#include "accelcal/model/coefficient.hpp"
#include "accelcal/model/static_model.hpp"

namespace accelcal::model {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GravityComponents, OutputAxisMountingFollowsSeedEq2) {
  const auto m = Mounting::output_axis_along_head;
  // theta = 0: IA horizontal, PA down (a_p = -g).
  auto a = gravity_components(m, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(a.a_i_g, 0.0);
  EXPECT_DOUBLE_EQ(a.a_p_g, -1.0);
  EXPECT_DOUBLE_EQ(a.a_o_g, 0.0);
  // theta = 90 deg: IA up, a_i = +g.
  a = gravity_components(m, kPi / 2, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(a.a_i_g, 1.0);
  EXPECT_NEAR(a.a_p_g, 0.0, 1e-16);
  // theta = 270 deg: IA down.
  a = gravity_components(m, 3 * kPi / 2, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(a.a_i_g, -1.0);
}

TEST(GravityComponents, LevelAngleAddsToIndexingAngle) {
  const double t0 = 1e-3;
  const auto a = gravity_components(Mounting::output_axis_along_head, 0.0, t0, 0.9997);
  EXPECT_DOUBLE_EQ(a.a_i_g, 0.9997 * std::sin(t0));
  EXPECT_DOUBLE_EQ(a.a_p_g, -0.9997 * std::cos(t0));
}

TEST(GravityComponents, PendulousAxisMountingUsesOutputAxis) {
  const auto a = gravity_components(Mounting::pendulous_axis_along_head, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(a.a_i_g, 0.0);
  EXPECT_DOUBLE_EQ(a.a_p_g, 0.0);
  EXPECT_DOUBLE_EQ(a.a_o_g, -1.0);
}

TEST(GravityComponents, MagnitudeIsLocalGravity) {
  for (double theta = 0.0; theta < 2 * kPi; theta += 0.1) {
    const auto a = gravity_components(Mounting::output_axis_along_head, theta, 2e-4, 0.99973);
    EXPECT_NEAR(std::hypot(a.a_i_g, a.a_p_g, a.a_o_g), 0.99973, 1e-15);
  }
}

// Each term of the model equation, alone, against its written form.
TEST(IndicatedAcceleration, EachTermHasTheDocumentedSign) {
  const GravityComponents<double> a{0.6, -0.8, 0.3};
  // The term alone: the model minus its unit input term a_i. The terms are ~1e-6 g; a wrong
  // sign shows as 2e-6, rounding of the 0.6 g input as 1e-16.
  auto only = [&](auto set) {
    Coefficients c;
    set(c);
    return indicated_acceleration_g(c, a) - a.a_i_g;
  };
  EXPECT_NEAR(only([](Coefficients& c) { c.k0_g = 5e-5; }), 5e-5, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.k2_g_per_g2 = 1e-5; }), 1e-5 * 0.36, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.k3_g_per_g3 = 1e-5; }), 1e-5 * 0.216, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.kip_g_per_g2 = 1e-5; }), 1e-5 * 0.6 * -0.8, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.kio_g_per_g2 = 1e-5; }), 1e-5 * 0.6 * 0.3, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.kpo_g_per_g2 = 1e-5; }), 1e-5 * -0.8 * 0.3, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.kpp_g_per_g2 = 1e-5; }), 1e-5 * 0.64, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.koo_g_per_g2 = 1e-5; }), 1e-5 * 0.09, 1e-15);
  // [YuXiong2018] eq. (1): + delta_o a_p - delta_p a_o.
  EXPECT_NEAR(only([](Coefficients& c) { c.delta_o_rad = 1e-4; }), 1e-4 * -0.8, 1e-15);
  EXPECT_NEAR(only([](Coefficients& c) { c.delta_p_rad = 1e-4; }), -1e-4 * 0.3, 1e-15);
}

TEST(ForwardModel, VoltageIsCurrentTimesResistance) {
  Coefficients c;
  c.k1_A_per_g = 1.2e-3;
  c.k0_g = 5e-5;
  const auto a = gravity_components(Mounting::output_axis_along_head, kPi / 2, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(output_current_A(c, a), 1.2e-3 * (1.0 + 5e-5));
  EXPECT_DOUBLE_EQ(output_voltage_V(c, a, 500.0), 500.0 * 1.2e-3 * (1.0 + 5e-5));
}

}  // namespace
}  // namespace accelcal::model

namespace accelcal::model {
namespace {

// The mounting's codes, parsed in one place for files and options alike.
TEST(Mounting, CodesParseBothWaysAndNothingElse) {
  for (Mounting m : {Mounting::output_axis_along_head, Mounting::pendulous_axis_along_head})
    EXPECT_EQ(parse_mounting(code(m)), m);
  EXPECT_EQ(code(Mounting::output_axis_along_head), "oa");
  EXPECT_EQ(code(Mounting::pendulous_axis_along_head), "pa");
  for (const char* bad : {"", "OA", "oa ", "ia", "output_axis_along_head"})
    EXPECT_FALSE(parse_mounting(bad)) << bad;
}

}  // namespace
}  // namespace accelcal::model

namespace accelcal::model {
namespace {

// One spelling of every coefficient: keys carry the reported unit, the factor converts from SI
// (K1 in A/g to mA/g: 1e3; g and rad to µg and µrad: 1e6), and each looks itself up.
TEST(CoefficientRegistry, EveryCoefficientOnceAndConsistent) {
  ASSERT_EQ(coefficients().size(), kCoefficientCount);
  for (const auto& c : coefficients()) {
    EXPECT_EQ(&info(c.id), &c);
    EXPECT_EQ(coefficient_by_key(c.key), &c);
    EXPECT_EQ(coefficient_by_name(c.name), &c);
    EXPECT_DOUBLE_EQ(c.from_si, c.id == Coefficient::k1 ? 1e3 : 1e6) << c.key;
    Coefficients values;
    value_of(values, c.id) = 1.0;
    EXPECT_EQ(value_of(values, c.id), 1.0);
  }
  EXPECT_EQ(label(info(Coefficient::k3)), "K3 (µg/g³)");
  EXPECT_EQ(info(Coefficient::delta_o).key, "delta_o_urad");
  EXPECT_EQ(coefficient_by_key("k9_ug"), nullptr);
  Coefficients v;
  value_of(v, Coefficient::kpp) = 2.0;
  EXPECT_EQ(v.kpp_g_per_g2, 2.0);
}

}  // namespace
}  // namespace accelcal::model
