// meta.law_plugin's program: built against a copy of dem/ whose laws/ holds
// the made-up law of toy_kernel.h and toy.h and nothing else edited. Checks
// that the law is registered everywhere the engine asks (its enum value,
// .prm name, list of names, bonds and energy flags) and that the engine runs
// its kernel: every active contact of a packing carries twice the
// Hertz-Mindlin normal force, and the 2- and 4-lane kernels (the latter
// from the AVX2 unit) give the one-lane state bitwise. Prints LAW_PLUGIN_OK.
#include "dem/assert.h"
#include "dem/contact_parameters.h"
#include "dem/laws/contact_law.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace femxdem::dem;

namespace
{
  int failures = 0;

  void
  check(const bool ok, const std::string &what)
  {
    if (!ok)
      {
        std::cout << "FAIL: " << what << "\n";
        ++failures;
      }
  }
} // namespace

int
main()
{
  static_assert(static_cast<int>(ContactLaw::toy) == 2, "the toy's id");
  static_assert(n_contact_laws == 3, "three laws");
  check(parse_contact_law("toy") == ContactLaw::toy, "parse_contact_law");
  check(to_string(ContactLaw::toy) == "toy", "to_string");
  check(contact_law_names("|") == "bonded rolling twisting|hertz mindlin|toy",
        "contact_law_names: " + contact_law_names("|"));
  check(!law_has_bonds(ContactLaw::toy), "law_has_bonds");
  check(law_overlap_dependent(ContactLaw::toy), "law_overlap_dependent");
  check(!law_tracks_energy(ContactLaw::toy), "law_tracks_energy");

  // A packing compacted under Hertz-Mindlin, evaluated by both laws at the
  // same positions (no attraction, so F_n . n is the law's normal force).
  RveParameters hertz;
  hertz.contact.law                 = ContactLaw::hertz_mindlin;
  hertz.contact.van_der_waals_force = 0.;
  GasParameters gas;
  gas.n_particles = 150;
  PeriodicRve packing(hertz, generate_periodic_gas(gas, hertz));
  check(
    compact_isotropically(packing, 50e3, 1000., 0.02, 1e-2, 300000).converged,
    "compaction");
  packing.refresh_measurements();
  RveParameters toy = hertz;
  toy.contact.law   = ContactLaw::toy;
  PeriodicRve doubled(toy, packing.state());
  doubled.refresh_measurements();
  const RveState &a = packing.state(), &b = doubled.state();
  std::size_t     compared = 0;
  for (std::size_t k = 0; k < a.pairs.size(); ++k)
    if (a.pair_active[k])
      {
        const Eigen::Vector3d branch =
          a.particles.position[key_second(a.pairs.keys[k])] -
          a.particles.position[key_first(a.pairs.keys[k])] +
          a.cell.h * a.pairs.image_shift[k];
        const Eigen::Vector3d n     = branch.normalized();
        const double          f_ref = a.pairs.force[k].dot(n);
        const double          f_toy = b.pairs.force[k].dot(n);
        if (std::abs(f_toy - 2. * f_ref) > 1e-9 * std::abs(f_ref) + 1e-15)
          {
            check(false,
                  "pair " + std::to_string(k) + ": toy " +
                    std::to_string(f_toy) + " N, Hertz " +
                    std::to_string(f_ref) + " N");
            break;
          }
        ++compared;
      }
  check(compared > 150, "active contacts: " + std::to_string(compared));

#ifndef FEMXDEM_NATIVE_BUILD
  const bool has_four = PeriodicRve(toy, a).contact_lanes_in_use() == 4;
  std::cout << "four lanes (AVX2): " << (has_four ? "yes" : "no") << "\n";
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1)           = 2000.;
  for (const int width : {2, 4})
    {
      if (width == 4 && !has_four)
        continue;
      PeriodicRve lanes(toy, a), scalar(toy, a);
      lanes.set_contact_lanes(width);
      scalar.set_contact_lanes(1);
      lanes.set_control(CellControl::velocity_gradient_control(L));
      scalar.set_control(CellControl::velocity_gradient_control(L));
      lanes.run(500);
      scalar.run(500);
      check(lanes.state() == scalar.state(),
            std::to_string(width) + " lanes differ from one");
    }
#endif
  if (failures == 0)
    std::cout << "LAW_PLUGIN_OK\n";
  return failures == 0 ? 0 : 1;
}
