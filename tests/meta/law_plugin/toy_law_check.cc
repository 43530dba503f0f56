// meta.law_plugin's program: built against a copy of dem/ whose laws/ holds
// the made-up law of toy_kernel.h and toy.h and nothing else edited. Checks
// that the law is registered everywhere the engine asks (its enum value,
// .prm name, list of names, bonds and energy flags, its own history's size
// and names) and that the engine runs its kernel: every active contact of a
// packing carries twice the Hertz-Mindlin normal force, the law's own
// history holds each touching pair's largest overlap, survives neighbour
// rebuilds and goes through the HDF5 file and the byte image, and the 2-
// and 4-lane kernels (the latter from the AVX2 unit) give the one-lane state
// bitwise. Exits 0 when every check passes.
#include "dem/assert.h"
#include "dem/contact_parameters.h"
#include "dem/io/rve_state_bytes.h"
#include "dem/io/rve_state_hdf5.h"
#include "dem/laws/contact_law.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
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
  check(law_history_size(ContactLaw::toy) == 2, "law_history_size");
  check(law_history_name(ContactLaw::toy, 0) == "max_overlap" &&
          law_history_name(ContactLaw::toy, 1) == "touching_steps",
        "law_history_name");
  check(law_history_size(ContactLaw::hertz_mindlin) == 0 &&
          law_history_size(ContactLaw::bonded_rolling_twisting) == 0,
        "the other laws keep no history of their own");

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

  // The law's own history: none under Hertz-Mindlin; under the toy, two
  // values per pair, zero in a state that had none.
  check(a.pairs.law_history.empty(), "Hertz-Mindlin keeps no law history");
  check(b.pairs.law_history.size() == 2 * b.pairs.size(),
        "toy law history: " + std::to_string(b.pairs.law_history.size()) +
          " values for " + std::to_string(b.pairs.size()) + " pairs");

  // Step by step through a shear with neighbour rebuilds, every pair's two
  // values must be those tracked here by pair key: a pair that touched in
  // the step (overlap >= 0 at the positions its force was computed at)
  // has the largest overlap so far and one more touching step; any other
  // pair has zeros (a new pair, or one that stopped touching and was
  // dropped from the contacts).
  PeriodicRve     tracked(toy, a);
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1)           = 2e4;
  tracked.set_control(CellControl::velocity_gradient_control(shear));
  std::map<std::uint64_t, std::array<double, 2>> expected;
  const std::uint64_t rebuilds0      = tracked.state().n_rebuilds;
  std::size_t         checked_values = 0, mismatches = 0, longest = 0;
  for (int step = 0; step < 3000 && mismatches == 0; ++step)
    {
      const RveState before = tracked.state();
      tracked.run(1);
      const RveState                                &after = tracked.state();
      std::map<std::uint64_t, std::array<double, 2>> next;
      for (std::size_t k = 0; k < after.pairs.size(); ++k)
        {
          const std::uint64_t   key = after.pairs.keys[k];
          const std::uint32_t   i = key_first(key), j = key_second(key);
          const Eigen::Vector3d branch =
            before.particles.position[j] - before.particles.position[i] +
            before.cell.h * after.pairs.image_shift[k];
          const double r =
            before.particles.radius[i] + before.particles.radius[j];
          const double overlap = r - branch.norm();
          const auto   old =
            expected.count(key) ? expected[key] : std::array<double, 2>{0., 0.};
          std::array<double, 2> e =
            overlap >= 0. ?
              std::array<double, 2>{std::max(old[0], overlap), old[1] + 1.} :
              std::array<double, 2>{0., 0.};
          const double got_0 = after.pairs.law_history[2 * k];
          const double got_1 = after.pairs.law_history[2 * k + 1];
          if (std::abs(overlap) < 1e-12 * r)
            e = {got_0, got_1}; // touching by round-off: the kernel decides
          else if (std::abs(got_0 - e[0]) > 1e-9 * r || got_1 != e[1])
            {
              check(false,
                    "step " + std::to_string(step) + ", pair " +
                      std::to_string(k) + ": law history " +
                      std::to_string(got_0) + ", " + std::to_string(got_1) +
                      "; expected " + std::to_string(e[0]) + ", " +
                      std::to_string(e[1]));
              ++mismatches;
              break;
            }
          checked_values += 2;
          longest   = std::max(longest, std::size_t(e[1]));
          next[key] = e;
        }
      expected.swap(next);
    }
  const RveState &c = tracked.state();
  check(c.n_rebuilds >= rebuilds0 + 2,
        "neighbour rebuilds in the shear: " +
          std::to_string(c.n_rebuilds - rebuilds0));
  check(longest > 100, "no pair touched for long: " + std::to_string(longest));
  std::cout << "law history tracked: " << checked_values << " values, "
            << c.n_rebuilds - rebuilds0 << " rebuilds, longest contact "
            << longest << " steps\n";

  // Another law drops it; the toy again starts from zeros.
  {
    PeriodicRve switched(toy, c);
    switched.set_contact_parameters(hertz.contact);
    check(switched.state().pairs.law_history.empty(),
          "Hertz-Mindlin after the toy keeps law history");
    switched.set_contact_parameters(toy.contact);
    const auto &h = switched.state().pairs.law_history;
    check(h.size() == 2 * c.pairs.size() &&
            std::all_of(h.begin(), h.end(), [](double v) { return v == 0.; }),
          "the toy after Hertz-Mindlin does not start from zeros");
  }
  // A state with the toy's history cannot be written as another law's.
  {
    bool refused = false;
    try
      {
        write_rve_state_hdf5("wrong_law.h5", c, hertz.contact, {});
      }
    catch (const Error &)
      {
        refused = true;
      }
    check(refused, "a state with the toy's history written as Hertz-Mindlin");
  }

  // Through the HDF5 file and the byte image, and back.
  write_rve_state_hdf5("toy_state.h5", c, toy.contact, {});
  const RveStateFileContents read = read_rve_state_hdf5("toy_state.h5");
  check(read.parameters.law == ContactLaw::toy, "HDF5: the law");
  check(read.state == c, "HDF5: the state (with its law history) read back");
  std::vector<char> image;
  append_rve_state_bytes(c, image);
  check(std::memcmp(image.data(), "FXDRVE04", 8) == 0,
        "byte image of a state with law history: not FXDRVE04");
  std::size_t position = 0;
  check(read_rve_state_bytes(image, position) == c,
        "byte image: the state read back");
  std::vector<char> plain;
  append_rve_state_bytes(a, plain);
  check(std::memcmp(plain.data(), "FXDRVE03", 8) == 0,
        "byte image of a state without law history: not FXDRVE03");
  // A continued run from the read state goes on as the original.
  PeriodicRve original(toy, c), restarted(toy, read.state);
  original.set_control(CellControl::velocity_gradient_control(shear));
  restarted.set_control(CellControl::velocity_gradient_control(shear));
  original.run(500);
  restarted.run(500);
  check(original.state() == restarted.state(), "restart from the HDF5 file");

#ifndef FEMXDEM_NATIVE_BUILD
  const bool has_four = PeriodicRve(toy, a).contact_lanes_in_use() == 4;
  std::cout << "four lanes (AVX2): " << (has_four ? "yes" : "no") << "\n";
#  ifdef FEMXDEM_PLUGIN_HAS_AVX2_UNIT
  check(has_four == static_cast<bool>(__builtin_cpu_supports("avx2")),
        "the AVX2 unit is built and the processor has AVX2, but the engine "
        "does not use four lanes");
#  endif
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
    std::cout << "toy_law_check: all checks passed\n";
  return failures == 0 ? 0 : 1;
}
