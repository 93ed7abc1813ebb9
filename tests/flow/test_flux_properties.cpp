// Properties every inviscid flux scheme must have, run on each scheme
// through the with_flux factory: consistency F(W, W) = F(W), conservation
// F(L, R, n, s) = -F(R, L, -n, -s), rotational invariance, pure upwinding at supersonic relative
// normal Mach, and the face-speed term of a uniform flow seen from a moving grid.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "engine/flow/flux_scheme.hpp"
#include "flow_test_util.hpp"

namespace mtsflow::flow {
namespace {

using test::Random;

struct SchemeCase {
  FluxScheme scheme;
  FluxParameters params;
  std::string label;
};

void PrintTo(const SchemeCase& c, std::ostream* os) {
  *os << c.label;
}

std::vector<SchemeCase> scheme_cases() {
  std::vector<SchemeCase> cases;
  for (FluxScheme s : all_flux_schemes) cases.push_back({s, {}, std::string(flux_scheme_name(s))});
  FluxParameters no_fix;
  no_fix.roe_entropy_fix = 0.0;
  cases.push_back({FluxScheme::roe, no_fix, "roe_no_entropy_fix"});
  FluxParameters rieper;
  rieper.roe_low_mach_fix = true;
  cases.push_back({FluxScheme::roe, rieper, "roe_low_mach_fix"});
  FluxParameters low_mach;
  low_mach.ausm_up_mach_inf = 0.2;
  cases.push_back({FluxScheme::ausm_plus_up, low_mach, "ausm_plus_up_mach_inf_0_2"});
  return cases;
}

class FluxProperties : public ::testing::TestWithParam<SchemeCase> {
 protected:
  template <class Body>
  void with_scheme(Body&& body) const {
    with_flux(GetParam().scheme, gas_, GetParam().params, body);
  }
  Gas gas_;
  Random rng_{7};
};

// A left state with relative normal Mach in [1.6, 3] (times direction) and a different right
// state that is supersonic the same way.
struct SupersonicPair {
  Prim left, right;
  Vec3 n;
  double s;
};
SupersonicPair supersonic_pair(const Gas& gas, Random& rng, double direction) {
  for (;;) {
    const Vec3 n = test::random_area_normal(rng);
    const Vec3 nh = (1.0 / norm(n)) * n;
    Prim l{rng.uniform(0.2, 2.0), {}, rng.uniform(1e4, 2e5)};
    const double c = sound_speed(gas, l);
    const double s = rng.uniform(-0.5, 0.5) * c * norm(n);
    const Vec3 tangential = rng.uniform(0.0, 1.5) * c * rng.unit_vector();
    l.u = tangential - dot(tangential, nh) * nh +
          (direction * rng.uniform(1.6, 3.0) * c + s / norm(n)) * nh;
    Prim r{l.rho * rng.uniform(0.8, 1.25), l.u + (0.2 * c) * rng.unit_vector(),
           l.p * rng.uniform(0.8, 1.25)};
    const double mr = (dot(r.u, nh) - s / norm(n)) / sound_speed(gas, r);
    if (direction * mr >= 1.6) return {l, r, n, s};
  }
}

TEST_P(FluxProperties, ConsistentWithThePhysicalFlux) {
  with_scheme([&](const auto& flux) {
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      const Prim w = test::random_prim(gas_, rng_);
      const Vec3 n = test::random_area_normal(rng_);
      const double s = test::random_face_speed(gas_, rng_, w, n);
      worst = std::max(worst, test::scaled_error(flux(w, w, n, s), physical_flux(gas_, w, n, s),
                                                 test::flux_scale(gas_, w, w, n, s)));
    }
    EXPECT_LT(worst, 1e-12);
  });
}

TEST_P(FluxProperties, ConservativeWhenTheFaceIsSeenFromTheOtherSide) {
  with_scheme([&](const auto& flux) {
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      const Prim l = test::random_prim(gas_, rng_), r = test::random_prim(gas_, rng_);
      const Vec3 n = test::random_area_normal(rng_);
      const double s = test::random_face_speed(gas_, rng_, l, n);
      worst = std::max(worst, test::scaled_error(flux(l, r, n, s), -flux(r, l, -n, -s),
                                                 test::flux_scale(gas_, l, r, n, s)));
    }
    EXPECT_LT(worst, 1e-12);
  });
}

TEST_P(FluxProperties, RotationallyInvariant) {
  with_scheme([&](const auto& flux) {
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      const Prim l = test::random_prim(gas_, rng_), r = test::random_prim(gas_, rng_);
      const Vec3 n = test::random_area_normal(rng_);
      const double s = test::random_face_speed(gas_, rng_, l, n);
      const test::Rotation rot = test::random_rotation(rng_);
      const Flux f = flux(l, r, n, s);
      const Flux expected{f.mass, rot(f.momentum), f.energy};
      const Flux g = flux(test::rotated(rot, l), test::rotated(rot, r), rot(n), s);
      worst = std::max(worst, test::scaled_error(g, expected, test::flux_scale(gas_, l, r, n, s)));
    }
    EXPECT_LT(worst, 1e-12);
  });
}

TEST_P(FluxProperties, PureUpwindAtSupersonicRelativeNormalMach) {
  with_scheme([&](const auto& flux) {
    double worst = 0.0;
    for (int k = 0; k < 300; ++k) {
      const SupersonicPair pos = supersonic_pair(gas_, rng_, 1.0);
      worst = std::max(
          worst, test::scaled_error(flux(pos.left, pos.right, pos.n, pos.s),
                                    physical_flux(gas_, pos.left, pos.n, pos.s),
                                    test::flux_scale(gas_, pos.left, pos.right, pos.n, pos.s)));
      // Flow towards the left: the right state is upwind.
      const SupersonicPair neg = supersonic_pair(gas_, rng_, -1.0);
      worst = std::max(
          worst, test::scaled_error(flux(neg.right, neg.left, neg.n, neg.s),
                                    physical_flux(gas_, neg.left, neg.n, neg.s),
                                    test::flux_scale(gas_, neg.left, neg.right, neg.n, neg.s)));
    }
    EXPECT_LT(worst, 1e-12);
  });
}

TEST_P(FluxProperties, UniformFlowSeenFromAMovingGridGivesFluxMinusFaceSpeedTimesU) {
  with_scheme([&](const auto& flux) {
    double worst = 0.0;
    for (int k = 0; k < 300; ++k) {
      const Prim w = test::random_prim(gas_, rng_);
      const Vec3 n = test::random_area_normal(rng_);
      // Any grid velocity, including one moving with the fluid.
      const double s = k % 3 == 0 ? dot(w.u, n) : test::random_face_speed(gas_, rng_, w, n, 2.0);
      const Flux expected =
          physical_flux(gas_, w, n, 0.0) - s * flux_from_array(to_array(to_cons(gas_, w)));
      worst = std::max(worst, test::scaled_error(flux(w, w, n, s), expected,
                                                 test::flux_scale(gas_, w, w, n, s)));
      if (k % 3 == 0) {  // grid moving with the fluid: only the pressure acts
        const Flux f = flux(w, w, n, s);
        const State5 scale = test::flux_scale(gas_, w, w, n, s);
        EXPECT_LT(std::abs(f.mass) / scale[0], 1e-12);
        EXPECT_LT(std::abs(f.energy - w.p * s) / scale[4], 1e-12);
      }
    }
    EXPECT_LT(worst, 1e-12);
  });
}

INSTANTIATE_TEST_SUITE_P(AllSchemes, FluxProperties, ::testing::ValuesIn(scheme_cases()),
                         [](const auto& param_info) { return param_info.param.label; });

}  // namespace
}  // namespace mtsflow::flow
