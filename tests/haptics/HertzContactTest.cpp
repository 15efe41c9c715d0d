#include <gtest/gtest.h>

#include <cmath>

#include "sg/haptics/HertzContact.h"

using sg::haptics::HertzContact;
using sg::haptics::HertzParameters;

namespace {

HertzParameters uncapped(double eKPa, double radiusM) {
  HertzParameters p;
  p.youngsModulusKPa = eKPa;
  p.poissonRatio = 0.49;
  p.tipRadiusM = radiusM;
  p.maxStiffnessNPerM = 1e9;
  p.maxDampingNsPerM = 1e9;
  return p;
}

}  // namespace

TEST(HertzContact, MatchesTheAnalyticForce) {
  for (double e : {5.0, 7.5, 13.0, 25.0})
    for (double r : {0.002, 0.005, 0.01})
      for (double d : {0.0005, 0.002, 0.004}) {
        const HertzContact contact(uncapped(e, r));
        // Written out here on its own: 4/3 E/(1 - nu^2) sqrt(R) d^(3/2), E in Pa.
        const double expected =
            4.0 / 3.0 * (e * 1000.0 / (1.0 - 0.49 * 0.49)) * std::sqrt(r) * std::pow(d, 1.5);
        EXPECT_NEAR(contact.force(d, 0.0), expected, 1e-12 * expected) << e << " " << r << " " << d;
        EXPECT_NEAR(HertzContact::hertzForce(e, 0.49, r, d), expected, 1e-12 * expected);
      }
  // A worked value: 5 kPa, nu 0.49, R 5 mm, 3 mm deep: E* = 6580 Pa, F = 0.1019 N.
  EXPECT_NEAR(HertzContact(uncapped(5.0, 0.005)).force(0.003, 0.0), 0.10193, 1e-4);
}

TEST(HertzContact, NoForceOutsideAndNeverPulling) {
  const HertzContact contact(uncapped(13.0, 0.005));
  EXPECT_EQ(contact.force(0.0, 0.0), 0.0);
  EXPECT_EQ(contact.force(-0.001, 0.0), 0.0);
  EXPECT_EQ(contact.force(0.002, -1000.0), 0.0);  // withdrawing fast: zero, not negative
  EXPECT_EQ(contact.force(std::nan(""), 0.0), 0.0);
}

TEST(HertzContact, HuntCrossleyDamping) {
  HertzParameters p = uncapped(13.0, 0.005);
  p.damping = 0.2;
  p.periodS = 0.0;  // no passivity floor: the pure law
  const HertzContact contact(p);
  const double d = 0.003, v = 0.05;
  const double elastic = contact.force(d, 0.0);
  EXPECT_NEAR(contact.force(d, v), elastic * (1.0 + 1.5 * 0.2 * v), 1e-12);
  EXPECT_NEAR(contact.force(d, -v), elastic * (1.0 - 1.5 * 0.2 * v), 1e-12);
}

TEST(HertzContact, StiffnessCappedToTheDevice) {
  HertzParameters p = uncapped(25.0, 0.01);
  p.maxStiffnessNPerM = 200.0;
  const HertzContact contact(p);
  ASSERT_GT(contact.capDepthM(), 0.0);
  ASSERT_LT(contact.capDepthM(), 0.004);
  const double h = 1e-7;
  for (double d = 1e-5; d < 0.01; d += 1e-4) {
    const double slope = (contact.elasticForce(d + h) - contact.elasticForce(d)) / h;
    EXPECT_LE(slope, 200.0 * (1.0 + 1e-4)) << d;
    EXPECT_LE(contact.stiffness(d), 200.0);
  }
  // Continuous at the cap, and the uncapped law below it.
  const double c = contact.capDepthM();
  EXPECT_NEAR(contact.elasticForce(c - 1e-12), contact.elasticForce(c + 1e-12), 1e-8);
  EXPECT_NEAR(contact.elasticForce(c * 0.5), HertzContact::hertzForce(25.0, 0.49, 0.01, c * 0.5),
              1e-12);
  EXPECT_LT(contact.elasticForce(0.01), HertzContact::hertzForce(25.0, 0.49, 0.01, 0.01));
}

TEST(HertzContact, PresetsOrderTheStiffness) {
  double previous = 0.0;
  for (double e : {5.0, 7.5, 10.0, 13.0, 25.0}) {
    const double f = HertzContact(uncapped(e, 0.005)).force(0.004, 0.0);
    EXPECT_GT(f, previous);
    previous = f;
  }
}
