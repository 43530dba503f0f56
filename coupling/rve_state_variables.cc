#include "coupling/rve_state_variables.h"

#include "dem/contact_network.h"
#include "dem/degradation_fits.h"
#include "dem/elastic_probe.h"

namespace femxdem::coupling
{
  std::vector<double>
  rve_state_variables(const dem::RveState      &s,
                      const RveSample          &sample,
                      const RveModelParameters &parameters)
  {
    const dem::Measurements &m    = s.measurements;
    const dem::SoilStress    soil = dem::to_soil_stress(m.stress);
    // NaN where eq. 26 is undefined (p <= 0 or B_0 outside [0, 1]).
    const double b_sigma =
      dem::stress_path_independent_degradation(m.bond_degradation_stress,
                                               soil.p,
                                               soil.q,
                                               parameters.envelope);
    const dem::PlasticStrains eps_p =
      dem::plastic_strains(s.cell.strain - sample.state.cell.strain,
                           m.stress,
                           sample.stress0,
                           sample.moduli);
    const double law =
      parameters.law == RveModelParameters::EvolutionLaw::exponential ?
        dem::exponential_degradation(eps_p.equivalent,
                                     parameters.law_a,
                                     parameters.law_b) :
        dem::hyperbolic_degradation(eps_p.equivalent,
                                    parameters.law_a,
                                    parameters.law_b);
    std::vector<double> v(n_state_variables, 0.);
    v[sv_B_N]                 = m.bond_degradation_number;
    v[sv_B_0]                 = m.bond_degradation_stress;
    v[sv_B_sigma]             = b_sigma;
    v[sv_eps_d_p]             = eps_p.equivalent;
    v[sv_void_ratio]          = m.void_ratio;
    v[sv_coordination_number] = m.coordination_number;
    v[sv_intact_bond_fraction] =
      sample.n_bonds0 ? double(s.bonds.n_intact) / double(sample.n_bonds0) :
                        0.0;
    v[sv_fabric_anisotropy] = dem::fabric_anisotropy(dem::fabric_tensor(s));
    v[sv_B_sigma_law]       = law;
    v[sv_B_sigma_error]     = law - b_sigma;
    v[sv_dem_steps]         = double(s.step - sample.state.step);
    return v;
  }
} // namespace femxdem::coupling
