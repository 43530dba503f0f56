// HDF5 RVE states: bit-exact round trip, identical continuation, and clear
// refusal of missing, foreign, truncated or inconsistent files.
#include "dem/assert.h"
#include "dem/io/rve_state_bytes.h"
#include "dem/io/rve_state_hdf5.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"
#include "expect_error.h"

#include <gtest/gtest.h>

#include <cstring>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <type_traits>

using namespace femxdem::dem;

namespace
{
  PeriodicRve
  sheared_bonded_sample(const RveParameters &parameters)
  {
    GasParameters gas;
    gas.n_particles = 120;
    gas.seed        = 9;
    PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
    compact_isotropically(rve, 50e3, 1000., 0.05, 1e-1, 40000);
    rve.install_bonds();
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L(0, 1)           = 300.;
    L(2, 2)           = -100.;
    rve.set_control(CellControl::velocity_gradient_control(L));
    rve.run(3000);
    return rve;
  }

  void
  expect_error(const std::string &path, const std::string &needle)
  {
    femxdem::testing::expect_error([&] { read_rve_state_hdf5(path); }, needle);
  }
} // namespace

TEST(RveStateHdf5, RoundTripIsBitExactAndContinuesIdentically)
{
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 25e6;
  PeriodicRve       rve  = sheared_bonded_sample(parameters);
  const std::string path = ::testing::TempDir() + "state.h5";
  write_rve_state_hdf5(path,
                       rve.state(),
                       parameters.contact,
                       {{"seed", "9"}, {"sample", "II"}});
  EXPECT_FALSE(std::ifstream(path + ".part").good());

  const RveStateFileContents in = read_rve_state_hdf5(path);
  EXPECT_TRUE(in.state == rve.state());
  EXPECT_EQ(in.parameters.bond_compressive_strength, 25e6);
  EXPECT_EQ(in.parameters.van_der_waals_force,
            parameters.contact.van_der_waals_force);
  EXPECT_EQ(in.metadata.at("seed"), "9");
  EXPECT_EQ(in.metadata.at("sample"), "II");
  EXPECT_GT(in.state.bonds.size(), 0u);

  PeriodicRve reloaded(parameters, in.state);
  reloaded.set_control(rve.control());
  rve.run(2000);
  reloaded.run(2000);
  EXPECT_TRUE(reloaded.state() == rve.state());
}

// The field lists of the pair data (dem/field_list.h): a change in any one
// listed field makes the states differ (operator== iterates the list), and
// every history field is written as its own dataset, pairs/<name> or
// bonds/<name>, and read back, so a field that the list names is compared
// and saved everywhere.
namespace
{
  template <class S>
  void
  expect_each_field_compared(const S &value, const char *what)
  {
    for_each_field<S>([&](const auto &f) {
      S changed = value;
      using T   = typename std::decay_t<decltype(f)>::type;
      if constexpr (std::is_same_v<T, double>)
        changed.*(f.member) += 1.;
      else
        (changed.*(f.member))[1] += 1.;
      EXPECT_FALSE(changed == value) << what << "." << f.name;
      EXPECT_FALSE(value == changed) << what << "." << f.name;
    });
  }
} // namespace

TEST(RveStateHdf5, EveryListedFieldIsComparedAndSavedByName)
{
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 25e6;
  const PeriodicRve rve = sheared_bonded_sample(parameters);
  const RveState   &s   = rve.state();
  ASSERT_GT(s.pairs.size(), 0u);
  ASSERT_GT(s.bonds.size(), 0u);
  expect_each_field_compared(s.pairs.history[0], "ParticleContactHistory");
  expect_each_field_compared(s.bonds.history[0], "BondHistory");
  // BondProperties has no operator== of its own: BondList's compares it.
  for_each_field<BondProperties>([&](const auto &f) {
    RveState changed = s;
    double  &v       = changed.bonds.properties[0].*(f.member);
    v                = v != 0. ? 2. * v : 1.; // a change at any magnitude
    EXPECT_FALSE(changed.bonds == s.bonds) << "BondProperties." << f.name;
  });
  EXPECT_EQ(field_names<BondProperties>(),
            "normal_stiffness shear_stiffness rolling_stiffness "
            "twisting_stiffness radius thickness compressive_capacity "
            "tensile_capacity inverse_capacity_range shear_factor "
            "rolling_factor twisting_factor");

  const std::string path = ::testing::TempDir() + "fields.h5";
  write_rve_state_hdf5(path, s, parameters.contact, {});
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto has = [&](const std::string &name) {
    return H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0;
  };
  for_each_field<ParticleContactHistory>([&](const auto &f) {
    EXPECT_TRUE(has(std::string("pairs/") + f.name)) << f.name;
  });
  for_each_field<BondHistory>([&](const auto &f) {
    EXPECT_TRUE(has(std::string("bonds/") + f.name)) << f.name;
  });
  H5Fclose(file);
  EXPECT_TRUE(read_rve_state_hdf5(path).state == s);
}

// The energy accounts (docs/energy_balance.md) are saved in a group
// "energy" once tracking has started, and a loaded state continues its
// balance exactly.
TEST(RveStateHdf5, EnergyAccountsRoundTrip)
{
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 25e6;
  PeriodicRve rve = sheared_bonded_sample(parameters);
  rve.set_energy_tracking(true);
  // Tracking on but not started (a refresh fills the stored energy before
  // the first step): saved and read back as it is.
  rve.refresh_measurements();
  ASSERT_FALSE(rve.state().energy.started);
  ASSERT_GT(rve.state().energy.elastic, 0.);
  const std::string early = ::testing::TempDir() + "energy_early.h5";
  write_rve_state_hdf5(early, rve.state(), parameters.contact);
  EXPECT_TRUE(read_rve_state_hdf5(early).state == rve.state());
  rve.run(500);
  ASSERT_TRUE(rve.state().energy.started);
  ASSERT_GT(rve.state().energy.boundary_work, 0.);
  const std::string path = ::testing::TempDir() + "energy.h5";
  write_rve_state_hdf5(path, rve.state(), parameters.contact);
  const RveStateFileContents in = read_rve_state_hdf5(path);
  EXPECT_TRUE(in.state == rve.state());
  RveParameters tracked = parameters;
  tracked.track_energy  = true;
  PeriodicRve reloaded(tracked, in.state);
  reloaded.set_control(rve.control());
  rve.run(500);
  reloaded.run(500);
  EXPECT_TRUE(reloaded.state() == rve.state());
}

TEST(RveStateHdf5, BadFilesAreRefused)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles         = 30;
  const RveState    state = generate_periodic_gas(gas, parameters);
  const std::string dir   = ::testing::TempDir();

  expect_error(dir + "no_such_file.h5", "is missing or not an HDF5 file");

  std::ofstream(dir + "text.h5") << "not hdf5\n";
  expect_error(dir + "text.h5", "is missing or not an HDF5 file");

  // A valid file, then truncated: refused, never read half.
  write_rve_state_hdf5(dir + "good.h5", state, parameters.contact);
  {
    std::ifstream     in(dir + "good.h5", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)),
                            std::istreambuf_iterator<char>());
    std::ofstream(dir + "truncated.h5", std::ios::binary)
      << bytes.substr(0, bytes.size() / 2);
  }
  try
    {
      read_rve_state_hdf5(dir + "truncated.h5");
      ADD_FAILURE() << "truncated file accepted";
    }
  catch (const Error &)
    {}

  // An HDF5 file of another kind.
  {
    const hid_t f = H5Fcreate((dir + "foreign.h5").c_str(),
                              H5F_ACC_TRUNC,
                              H5P_DEFAULT,
                              H5P_DEFAULT);
    H5Fclose(f);
  }
  expect_error(dir + "foreign.h5", "is not a femxdem RVE state file");

  // Inconsistent sizes (a state whose arrays disagree).
  RveState broken = state;
  broken.particles.mass.pop_back();
  write_rve_state_hdf5(dir + "broken.h5", broken, parameters.contact);
  expect_error(dir + "broken.h5", "dataset 'mass'");

  // A NaN in a particle dataset: refused naming the dataset and particle.
  RveState nan_position                 = state;
  nan_position.particles.position[3][1] = std::nan("");
  write_rve_state_hdf5(dir + "nan.h5", nan_position, parameters.contact);
  expect_error(dir + "nan.h5",
               "dataset 'particles/position', particle 3, column 1: nan is "
               "not finite");

  // A file of another format version (here a future one): refused naming
  // both versions. The attribute of a good file is rewritten in place.
  write_rve_state_hdf5(dir + "version.h5", state, parameters.contact);
  {
    const hid_t f =
      H5Fopen((dir + "version.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t a       = H5Aopen(f, "version", H5P_DEFAULT);
    const int   version = rve_state_format_version + 1;
    ASSERT_GE(a, 0);
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT, &version), 0);
    H5Aclose(a);
    H5Fclose(f);
  }
  expect_error(dir + "version.h5",
               "has format version " +
                 std::to_string(rve_state_format_version + 1) +
                 ", this build reads version " +
                 std::to_string(rve_state_format_version));
}

// The contact law and its grain elasticity are stored (format version 2)
// and read back; a version 1 file (written before there was a choice of
// law, without them) is read as the bonded law; an unknown law name is
// refused naming the file.
TEST(RveStateHdf5, ContactLawIsStored)
{
  RveParameters     parameters;
  const PeriodicRve rve = sheared_bonded_sample(parameters);
  const std::string dir = ::testing::TempDir();
  ContactParameters hertz;
  hertz.law           = ContactLaw::hertz_mindlin;
  hertz.young_modulus = 30e9;
  hertz.poisson_ratio = 0.3;
  write_rve_state_hdf5(dir + "law.h5", rve.state(), hertz);
  const RveStateFileContents c = read_rve_state_hdf5(dir + "law.h5");
  EXPECT_EQ(c.parameters.law, ContactLaw::hertz_mindlin);
  EXPECT_EQ(c.parameters.young_modulus, 30e9);
  EXPECT_EQ(c.parameters.poisson_ratio, 0.3);

  const auto rewrite =
    [&](const std::string &file, const int version, const char *law) {
      const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      ASSERT_GE(f, 0);
      const hid_t a = H5Aopen(f, "version", H5P_DEFAULT);
      ASSERT_GE(a, 0);
      ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT, &version), 0);
      H5Aclose(a);
      const hid_t g = H5Gopen2(f, "parameters", H5P_DEFAULT);
      ASSERT_GE(H5Adelete(g, "contact_law"), 0);
      if (law != nullptr)
        {
          const hid_t type = H5Tcopy(H5T_C_S1);
          H5Tset_size(type, std::strlen(law) + 1);
          const hid_t space = H5Screate(H5S_SCALAR);
          const hid_t attr =
            H5Acreate2(g, "contact_law", type, space, H5P_DEFAULT, H5P_DEFAULT);
          ASSERT_GE(H5Awrite(attr, type, law), 0);
          H5Aclose(attr);
          H5Sclose(space);
          H5Tclose(type);
        }
      else
        {
          ASSERT_GE(H5Adelete(g, "young_modulus"), 0);
          ASSERT_GE(H5Adelete(g, "poisson_ratio"), 0);
        }
      H5Gclose(g);
      H5Fclose(f);
    };
  write_rve_state_hdf5(dir + "v1.h5", rve.state(), hertz);
  rewrite(dir + "v1.h5", 1, nullptr);
  const RveStateFileContents old = read_rve_state_hdf5(dir + "v1.h5");
  EXPECT_EQ(old.parameters.law, ContactLaw::bonded_rolling_twisting);
  EXPECT_EQ(old.parameters.young_modulus, ContactParameters().young_modulus);

  write_rve_state_hdf5(dir + "bad_law.h5", rve.state(), hertz);
  rewrite(dir + "bad_law.h5", rve_state_format_version, "hertz");
  expect_error(dir + "bad_law.h5", "bad_law.h5': unknown contact law 'hertz'");
}

// The byte image used in FEM x DEM checkpoints: exact, continues
// identically, and a damaged image is refused.
TEST(RveStateHdf5, NonFiniteValuesOutsideParticlesAreRefused)
{
  // A NaN in a bond's stiffness or a pair's shear force (datasets the
  // particle checks do not see): refused naming the dataset and the row
  // (a NaN bond stiffness was read and changed B_N silently).
  RveParameters     parameters;
  const PeriodicRve rve = sheared_bonded_sample(parameters);
  const std::string dir = ::testing::TempDir();
  ASSERT_GT(rve.state().bonds.size(), 2u);
  RveState bond                             = rve.state();
  bond.bonds.properties[2].normal_stiffness = std::nan("");
  write_rve_state_hdf5(dir + "nan_bond.h5", bond, parameters.contact);
  expect_error(dir + "nan_bond.h5",
               "dataset 'bonds/properties', row 2, column 0: nan is not "
               "finite");
  RveState pair = rve.state();
  ASSERT_GT(pair.pairs.size(), 1u);
  pair.pairs.history[1].shear_force[2] =
    std::numeric_limits<double>::infinity();
  write_rve_state_hdf5(dir + "inf_pair.h5", pair, parameters.contact);
  expect_error(dir + "inf_pair.h5",
               "dataset 'pairs/shear_force', row 1, column 2: inf is not "
               "finite");
}

TEST(RveStateBytes, RoundTripIsBitExactAndDamageIsRefused)
{
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 25e6;
  PeriodicRve       rve = sheared_bonded_sample(parameters);
  std::vector<char> bytes(3, 'x'); // an offset in front
  append_rve_state_bytes(rve.state(), bytes);
  append_rve_state_bytes(rve.state(), bytes); // two images back to back
  std::size_t    position = 3;
  const RveState first    = read_rve_state_bytes(bytes, position);
  const RveState second   = read_rve_state_bytes(bytes, position);
  EXPECT_EQ(position, bytes.size());
  EXPECT_TRUE(first == rve.state());
  EXPECT_TRUE(second == rve.state());
  PeriodicRve reloaded(parameters, first);
  reloaded.set_control(rve.control());
  rve.run(1000);
  reloaded.run(1000);
  EXPECT_TRUE(reloaded.state() == rve.state());

  std::vector<char> truncated(bytes.begin(), bytes.begin() + bytes.size() / 4);
  position = 3;
  EXPECT_THROW(read_rve_state_bytes(truncated, position), Error);
  position = 0;
  EXPECT_THROW(read_rve_state_bytes(bytes, position), Error); // no magic at 0
}
