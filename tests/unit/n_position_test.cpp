#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/fit/polynomial.hpp"
#include "tumble_simulation.hpp"

namespace accelcal::fit {
namespace {

using model::Coefficients;
using model::Mounting;

struct Positions {
  std::vector<double> angles_deg;
  std::vector<double> current_A;
};

Positions simulate(const Coefficients& c, Mounting m, int n, double theta0, double g) {
  Positions p;
  for (int k = 0; k < n; ++k) {
    const double deg = 360.0 * k / n;
    p.angles_deg.push_back(deg);
    p.current_A.push_back(testing::current_at(c, m, deg, theta0, g));
  }
  return p;
}

// docs/reference-values.md §2: K1 = 1.2 mA/g, K0 = 50 ug, K2 = 10 ug/g^2, K3 = 2 ug/g^3, Kip = 20
// ug/g^2, Kpp = 0, delta_o = 100 urad: N = 8, 12, 16, 24, 36 recover every coefficient exactly (to
// the rounding of the data, 1e-9 of the reported units here).
TEST(NPosition, RecoversTheStandardsNotesCase) {
  const Coefficients c = testing::standards_notes_case();
  for (int n : {8, 12, 16, 24, 36}) {
    SCOPED_TRACE(n);
    const auto p = simulate(c, Mounting::output_axis_along_head, n, 0.0, 1.0);
    const auto r = fit_n_position(p.angles_deg, p.current_A, {});
    ASSERT_TRUE(r.usable) << r.reason;
    ASSERT_EQ(r.terms.size(), 6u);
    EXPECT_NEAR(r.find(Term::k1)->reported(), 1.2, 1e-12);
    EXPECT_NEAR(r.find(Term::k0)->reported(), 50.0, 1e-9);
    EXPECT_NEAR(r.find(Term::k2)->reported(), 10.0, 1e-9);
    EXPECT_NEAR(r.find(Term::k3)->reported(), 2.0, 1e-9);
    EXPECT_NEAR(r.find(Term::kip)->reported(), 20.0, 1e-9);
    EXPECT_NEAR(r.find(Term::delta_o)->reported(), 100.0, 1e-9);
    EXPECT_EQ(r.find(Term::kpp), nullptr);      // Kpp is never reported by itself
    EXPECT_EQ(r.find(Term::delta_p), nullptr);  // not in this mounting's model
    ASSERT_EQ(r.not_identified.size(), 1u);
    EXPECT_EQ(r.not_identified[0], "Kpp");
    EXPECT_LT(r.residual_std_A, 1e-15);
  }
}

// With Kpp != 0 the guard is seen at work: K0 and K2 report K0 + g^2 Kpp and K2 - Kpp, the
// combinations say so, and asking for Kpp is refused.
TEST(NPosition, KppIsFoldedAndTheGuardRefusesIt) {
  Coefficients c;
  c.k1_A_per_g = 1.0e-3;
  c.k0_g = 50e-6;
  c.k2_g_per_g2 = 10e-6;
  c.kpp_g_per_g2 = 7e-6;
  const auto p = simulate(c, Mounting::output_axis_along_head, 12, 0.0, 1.0);
  const auto r = fit_n_position(p.angles_deg, p.current_A, {});
  EXPECT_NEAR(r.find(Term::k0)->reported(), 57.0, 1e-9);
  EXPECT_NEAR(r.find(Term::k2)->reported(), 3.0, 1e-9);
  bool k0_says = false, k2_says = false;
  for (const auto& s : r.combinations) {
    k0_says = k0_says || s == "K0 reports K0 +1 Kpp";
    k2_says = k2_says || s == "K2 reports K2 -1 Kpp";
  }
  EXPECT_TRUE(k0_says && k2_says) << r.combinations.size();
  NPositionOptions o;
  o.terms = {Term::k1, Term::k0, Term::k2, Term::kpp};
  try {
    fit_n_position(p.angles_deg, p.current_A, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot identify the terms K1, K0, K2, Kpp together"),
              std::string::npos);
  }
}

// Four positions: only K1, K0, delta_o and K2; K3 folds into K1 and Kip is not seen.
TEST(NPosition, FourPositionsIdentifyFourTerms) {
  Coefficients c;
  c.k1_A_per_g = 1.2e-3;
  c.k3_g_per_g3 = 2e-6;
  const auto p = simulate(c, Mounting::output_axis_along_head, 4, 0.0, 1.0);
  const auto r = fit_n_position(p.angles_deg, p.current_A, {});
  ASSERT_EQ(r.terms.size(), 4u);
  EXPECT_NEAR(r.find(Term::k1)->reported(), 1.2000024, 1e-12);  // K1 (1 + K3), as the closed form
  EXPECT_EQ(r.dof, 0u);
  EXPECT_FALSE(r.terms[0].std_uncertainty);  // no residual degrees of freedom
}

// Random coefficient sets, both mountings, tilted bases, unequal angles: the identified terms
// come back; with noise the covariance from the residuals is there and an outlier is flagged.
TEST(NPosition, RandomCasesAndOutliers) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Coefficients c;
    c.k1_A_per_g = 1e-3 * (1.0 + 0.5 * u(rng));
    c.k0_g = 1e-4 * u(rng);
    c.k2_g_per_g2 = 1e-5 * u(rng);
    c.k3_g_per_g3 = 1e-5 * u(rng);
    const Mounting m =
        i % 2 == 0 ? Mounting::output_axis_along_head : Mounting::pendulous_axis_along_head;
    (m == Mounting::output_axis_along_head ? c.kip_g_per_g2 : c.kio_g_per_g2) = 1e-5 * u(rng);
    (m == Mounting::output_axis_along_head ? c.delta_o_rad : c.delta_p_rad) = 1e-3 * u(rng);
    NPositionOptions o;
    o.mounting = m;
    o.level_angle_rad = 1e-3 * u(rng);
    Positions p;
    for (int k = 0; k < 10; ++k) {
      const double deg = 36.0 * k + 5.0 * u(rng);
      p.angles_deg.push_back(deg);
      p.current_A.push_back(testing::current_at(c, m, deg, o.level_angle_rad, 1.0));
    }
    const auto r = fit_n_position(p.angles_deg, p.current_A, o);
    ASSERT_TRUE(r.usable);
    EXPECT_NEAR(r.find(Term::k1)->reported() / (c.k1_A_per_g * 1e3), 1.0, 1e-10);
    EXPECT_NEAR(r.find(Term::k3)->reported(), c.k3_g_per_g3 * 1e6, 1e-6);
    const double mis = m == Mounting::output_axis_along_head ? c.delta_o_rad : c.delta_p_rad;
    const Term mis_term = m == Mounting::output_axis_along_head ? Term::delta_o : Term::delta_p;
    EXPECT_NEAR(r.find(mis_term)->reported(), mis * 1e6, 1e-6);
  }
  Coefficients c;
  c.k1_A_per_g = 1e-3;
  auto p = simulate(c, Mounting::output_axis_along_head, 24, 0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1e-9);
  for (auto& v : p.current_A) v += noise(rng);
  p.current_A[5] += 50e-9;
  const auto r = fit_n_position(p.angles_deg, p.current_A, {});
  ASSERT_TRUE(r.terms[0].std_uncertainty);
  EXPECT_GT(*r.terms[0].std_uncertainty, 0.0);
  EXPECT_TRUE(r.outliers[5]);
  int flagged = 0;
  for (bool o : r.outliers) flagged += o ? 1 : 0;
  EXPECT_EQ(flagged, 1);
}

// A dividing-head error of 4 arcsec at the 6th harmonic of the angle (an encoder's periodic
// error) leaves the model's terms alone and shows in the residuals at harmonic 6: the output
// error is K1 g cos(theta) e(theta), whose 5th and 7th harmonics carry it (amplitude K1 e / 2).
TEST(NPosition, AngleErrorShowsInTheResidualHarmonics) {
  Coefficients c;
  c.k1_A_per_g = 1e-3;
  Positions p;
  const double e = 4.0 * std::numbers::pi / 648000.0;
  for (int k = 0; k < 36; ++k) {
    const double th = 10.0 * k * std::numbers::pi / 180.0;
    p.angles_deg.push_back(10.0 * k);
    p.current_A.push_back(
        model::output_current_A(c, model::gravity_components(Mounting::output_axis_along_head,
                                                             th + e * std::sin(6 * th), 0.0, 1.0)));
  }
  const auto r = fit_n_position(p.angles_deg, p.current_A, {});
  ASSERT_EQ(r.residual_harmonics_A.size(), 8u);
  EXPECT_NEAR(r.residual_harmonics_A[4], 1e-3 * e / 2, 1e-3 * e * 0.05);  // harmonic 5
  EXPECT_NEAR(r.residual_harmonics_A[6], 1e-3 * e / 2, 1e-3 * e * 0.05);  // harmonic 7
  EXPECT_LT(r.residual_harmonics_A[1], 1e-3 * e * 0.01);                  // harmonic 2: fitted
}

// Both mountings in one fit: 12 positions in each of a unit with every coefficient non-zero.
// Everything but Koo is identified; the reported K0, K2 and Kpp are K0 + g^2 Koo, K2 - Koo and
// Kpp - Koo, and the combinations say so. Recovered to the rounding of the data.
TEST(NPosition, BothMountingsTogether) {
  Coefficients c = testing::standards_notes_case();
  c.kpp_g_per_g2 = 7e-6;
  c.koo_g_per_g2 = 3e-6;
  c.kio_g_per_g2 = -15e-6;
  c.delta_p_rad = -40e-6;
  c.kpo_g_per_g2 = 0.0;  // a_p a_o = 0 in both mountings: never seen on a dividing head
  std::vector<double> angles, currents;
  std::vector<Mounting> mountings;
  const double theta0 = 2e-4, g = 0.99981;
  for (Mounting m : {Mounting::output_axis_along_head, Mounting::pendulous_axis_along_head}) {
    for (int k = 0; k < 12; ++k) {
      angles.push_back(30.0 * k);
      currents.push_back(testing::current_at(c, m, 30.0 * k, theta0, g));
      mountings.push_back(m);
    }
  }
  NPositionOptions o;
  o.level_angle_rad = theta0;
  o.gravity_g = g;
  const auto r = fit_n_position(angles, currents, mountings, o);
  ASSERT_TRUE(r.usable) << r.reason;
  ASSERT_EQ(r.terms.size(), 9u);
  ASSERT_EQ(r.not_identified, std::vector<std::string>{"Koo"});
  EXPECT_NEAR(r.find(Term::k1)->reported(), 1.2, 1e-12);
  EXPECT_NEAR(r.find(Term::k0)->reported(), 50.0 + g * g * 3.0, 1e-8);
  EXPECT_NEAR(r.find(Term::k2)->reported(), 10.0 - 3.0, 1e-8);
  EXPECT_NEAR(r.find(Term::kpp)->reported(), 7.0 - 3.0, 1e-8);
  EXPECT_NEAR(r.find(Term::k3)->reported(), 2.0, 1e-8);
  EXPECT_NEAR(r.find(Term::kip)->reported(), 20.0, 1e-8);
  EXPECT_NEAR(r.find(Term::kio)->reported(), -15.0, 1e-8);
  EXPECT_NEAR(r.find(Term::delta_o)->reported(), 100.0, 1e-8);
  EXPECT_NEAR(r.find(Term::delta_p)->reported(), -40.0, 1e-8);
  int koo_said = 0;
  for (const auto& s : r.combinations) koo_said += s.ends_with(" Koo") ? 1 : 0;
  EXPECT_EQ(koo_said, 3);  // into K0, K2 and Kpp
  // One mounting alone cannot identify Kpp; asking for Kio there is refused by name.
  o.terms = {Term::k1, Term::kio};
  try {
    fit_n_position(std::span(angles).first(12), std::span(currents).first(12),
                   std::span(mountings).first(12), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Kio needs the pa mounting"), std::string::npos)
        << e.what();
  }
}

// Positions bunched within a few degrees barely separate K2 from K0 and K1: the fit is made, and
// flagged, not printed as if exact. A tumble over the full circle is not flagged.
TEST(NPosition, IllConditionedDesignIsFlagged) {
  Coefficients c;
  c.k1_A_per_g = 1e-3;
  std::vector<double> angles, currents;
  for (int k = 0; k < 8; ++k) {
    angles.push_back(88.0 + 0.5 * k);
    currents.push_back(
        testing::current_at(c, Mounting::output_axis_along_head, angles.back(), 0.0, 1.0));
  }
  NPositionOptions o;
  o.terms = {Term::k1, Term::k0, Term::k2, Term::k3, Term::delta_o};
  o.rank_tolerance = 1e-12;
  const auto r = fit_n_position(angles, currents, o);
  EXPECT_GT(r.condition, kIllConditioned);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("the design is ill-conditioned"), std::string::npos);
  const auto good =
      simulate(testing::standards_notes_case(), Mounting::output_axis_along_head, 12, 0.0, 1.0);
  const auto ok = fit_n_position(good.angles_deg, good.current_A, {});
  EXPECT_LT(ok.condition, 100.0);
  EXPECT_TRUE(ok.warnings.empty());
}

TEST(NPosition, BadInput) {
  EXPECT_THROW(fit_n_position(std::vector<double>{0, 90}, std::vector<double>{0, 1e-3}, {}), Error);
  EXPECT_THROW(fit_n_position(std::vector<double>{0, 90, 180}, std::vector<double>{0, 1e-3}, {}),
               Error);
  EXPECT_THROW(
      fit_n_position(std::vector<double>{0, 90, std::nan("")}, std::vector<double>{0, 1e-3, 0}, {}),
      Error);
}

}  // namespace
}  // namespace accelcal::fit

namespace accelcal::fit {
namespace {

// Term lists as `accelcal fit --terms` takes them: names in order, an unknown one named.
TEST(ParseTerms, NamesInOrderAndTheUnknownOneNamed) {
  EXPECT_EQ(parse_terms("K1,K0,delta_o"), (std::vector<Term>{Term::k1, Term::k0, Term::delta_o}));
  EXPECT_EQ(parse_terms("K1"), std::vector<Term>{Term::k1});
  try {
    parse_terms("K1,K9");
    ADD_FAILURE() << "K9 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown term 'K9'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_terms(""), Error);
  EXPECT_THROW(parse_terms("K1,"), Error);
}

}  // namespace
}  // namespace accelcal::fit
