#include "dem/laws/bonded_rolling_twisting.h"

#include "dem/assert.h"

namespace femxdem::dem
{
  BondCompliances
  bond_compliances(const ContactParameters &parameters,
                   const double             particle_radius,
                   const double             bond_radius,
                   const double             thickness)
  {
    DEM_REQUIRE(bond_radius < particle_radius,
                "bond radius " << bond_radius
                               << " m is not smaller than particle radius "
                               << particle_radius << " m");
    const double E     = parameters.bond_modulus;
    const double eta   = parameters.bond_modulus_reduction;
    const double Ri    = particle_radius;
    const double Rb    = bond_radius;
    const double ratio = (Rb / Ri) * (Rb / Ri);
    const double xi    = std::sqrt(1. - ratio); // spec B4
    const double area  = M_PI * Rb * Rb;

    BondCompliances c;
    c.core = Ri * xi / (E * area); // spec B5
    if (eta < 1.)
      {
        // Spec B6: integral over the cap of 1/(pi E [eta Rb^2 +
        // (1-eta)(Ri^2-x^2)]).
        const double Lambda = std::sqrt(1. + eta / (1. - eta) * ratio);
        c.cap               = (std::log((Lambda + 1.) / (Lambda - 1.)) -
                 std::log((Lambda + xi) / (Lambda - xi))) /
                (2. * M_PI * E * (1. - eta) * Ri * Lambda);
      }
    else
      c.cap = Ri * (1. - xi) / (E * area);
    c.layer = 0.5 * thickness / (eta * E * area); // spec B7 (AMBIG-2)
    return c;
  }

  BondProperties
  bond_properties(const ContactParameters &parameters,
                  const double             radius_1,
                  const double             radius_2,
                  const double             gap)
  {
    DEM_REQUIRE(radius_1 > 0. && radius_2 > 0.,
                "bond between non-positive radii " << radius_1 << ", "
                                                   << radius_2);
    BondProperties b;
    b.radius = parameters.bond_radius_multiplier *
               common_radius(radius_1, radius_2); // spec B1, AMBIG-4
    b.thickness = gap > 0. ? gap : 0.;            // spec B2
    const BondCompliances c1 =
      bond_compliances(parameters, radius_1, b.radius, b.thickness);
    const BondCompliances c2 =
      bond_compliances(parameters, radius_2, b.radius, b.thickness);
    b.normal_stiffness = 1. / (c1.core + c1.cap + c1.layer + c2.layer + c2.cap +
                               c2.core); // eq. 11
    b.shear_stiffness  = b.normal_stiffness / parameters.bond_stiffness_ratio;
    b.rolling_stiffness  = 0.25 * b.normal_stiffness * b.radius * b.radius;
    b.twisting_stiffness = 0.5 * b.shear_stiffness * b.radius * b.radius;

    const double area = M_PI * b.radius * b.radius;
    const double chi_c =
      parameters.size_effect_c1 /
      std::pow(parameters.bond_radius_multiplier, parameters.size_effect_c3) *
      std::exp(parameters.size_effect_c2 * b.thickness /
               (2. * b.radius)); // eq. 13
    b.compressive_capacity =
      chi_c * parameters.bond_compressive_strength * area;
    b.tensile_capacity = parameters.bond_strength_ratio *
                         parameters.bond_compressive_strength * area; // eq. 14
    const double range       = b.compressive_capacity + b.tensile_capacity;
    b.inverse_capacity_range = 1. / range;
    const double ms          = parameters.envelope_shear * range;
    const double mr          = parameters.envelope_rolling * range * b.radius;
    const double mt          = parameters.envelope_twisting * range * b.radius;
    b.shear_factor           = 1. / (ms * ms);
    b.rolling_factor         = 1. / (mr * mr);
    b.twisting_factor        = 1. / (mt * mt);
    return b;
  }

  double
  lanes::envelope_shape(const double normalized_normal_force)
  {
    return bond_envelope_shape(normalized_normal_force);
  }

  bool
  lanes::avx2_available()
  {
#ifdef FEMXDEM_HAVE_AVX2_LANES
    static const bool available = __builtin_cpu_supports("avx2");
    return available;
#else
    return false;
#endif
  }
} // namespace femxdem::dem
