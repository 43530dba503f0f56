#include "dem/io/rve_state_hdf5.h"

#include "dem/assert.h"
#include "dem/io/write_atomically.h"
#include "dem/laws/contact_law.h"

#include <hdf5.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <type_traits>
#include <vector>

namespace femxdem::dem
{
  namespace
  {
    /** Owner of an HDF5 identifier, closed with @p close. */
    class Handle
    {
    public:
      Handle(const hid_t id, herr_t (*close)(hid_t))
        : id(id)
        , close(close)
      {}
      Handle(const Handle &) = delete;
      Handle &
      operator=(const Handle &) = delete;
      ~Handle()
      {
        if (id >= 0)
          close(id);
      }
      operator hid_t() const
      {
        return id;
      }
      bool
      valid() const
      {
        return id >= 0;
      }

    private:
      hid_t id;
      herr_t (*close)(hid_t);
    };

    /** The library never prints: HDF5's own error stack printing is off. */
    void
    silence_hdf5()
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }

    struct Writer
    {
      const std::string &file;

      void
      dataset(const hid_t       group,
              const char       *name,
              const hid_t       type,
              const void       *data,
              const std::size_t rows,
              const std::size_t columns) const
      {
        const hsize_t dims[2] = {rows, columns};
        Handle space(H5Screate_simple(columns > 1 ? 2 : 1, dims, nullptr),
                     H5Sclose);
        Handle set(H5Dcreate2(group,
                              name,
                              type,
                              space,
                              H5P_DEFAULT,
                              H5P_DEFAULT,
                              H5P_DEFAULT),
                   H5Dclose);
        DEM_REQUIRE(set.valid(),
                    "cannot create dataset '" << name << "' in '" << file
                                              << "'");
        if (rows * columns > 0)
          DEM_REQUIRE(
            H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0,
            "cannot write dataset '" << name << "' to '" << file << "'");
      }

      void
      vectors(const hid_t                         group,
              const char                         *name,
              const std::vector<Eigen::Vector3d> &v) const
      {
        dataset(group, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 3);
      }

      void
      doubles(const hid_t                group,
              const char                *name,
              const std::vector<double> &v) const
      {
        dataset(group, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 1);
      }

      void
      matrix(const hid_t            group,
             const char            *name,
             const Eigen::Matrix3d &m) const
      {
        const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> row_major = m;
        dataset(group, name, H5T_NATIVE_DOUBLE, row_major.data(), 3, 3);
      }

      void
      attribute(const hid_t object,
                const char *name,
                const hid_t type,
                const void *value) const
      {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle attr(
          H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
        DEM_REQUIRE(attr.valid() && H5Awrite(attr, type, value) >= 0,
                    "cannot write attribute '" << name << "' to '" << file
                                               << "'");
      }

      void
      string_attribute(const hid_t        object,
                       const std::string &name,
                       const std::string &value) const
      {
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, value.size() + 1);
        attribute(object, name.c_str(), type, value.c_str());
      }
    };

    struct Reader
    {
      const std::string &file;

      /** Size (rows, columns) of dataset @p name, which must exist. */
      std::pair<std::size_t, std::size_t>
      shape(const hid_t group, const char *name) const
      {
        DEM_REQUIRE(H5Lexists(group, name, H5P_DEFAULT) > 0,
                    "file '" << file << "' has no dataset '" << name << "'");
        Handle    set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
        Handle    space(H5Dget_space(set), H5Sclose);
        hsize_t   dims[2] = {0, 1};
        const int rank    = H5Sget_simple_extent_ndims(space);
        DEM_REQUIRE(rank == 1 || rank == 2,
                    "dataset '" << name << "' in '" << file << "' has rank "
                                << rank);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        return {dims[0], rank == 2 ? dims[1] : 1};
      }

      void
      dataset(const hid_t       group,
              const char       *name,
              const hid_t       type,
              void             *data,
              const std::size_t rows,
              const std::size_t columns) const
      {
        const auto [r, c] = shape(group, name);
        DEM_REQUIRE(r == rows && c == columns,
                    "dataset '" << name << "' in '" << file << "' is " << r
                                << " x " << c << ", expected " << rows << " x "
                                << columns);
        if (rows * columns == 0)
          return;
        Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
        DEM_REQUIRE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >=
                      0,
                    "cannot read dataset '" << name << "' from '" << file
                                            << "'");
        // Every stored double is finite (a NaN in a bond's stiffness ran
        // on silently and changed the result), named with its row.
        if (H5Tequal(type, H5T_NATIVE_DOUBLE) > 0)
          {
            const auto *v = static_cast<const double *>(data);
            for (std::size_t k = 0; k < rows * columns; ++k)
              if (!std::isfinite(v[k]))
                {
                  char path[256] = "";
                  H5Iget_name(group, path, sizeof(path));
                  const std::string where = path[0] == '/' ? path + 1 : path;
                  DEM_REQUIRE(false,
                              "'"
                                << file << "': dataset '" << where << "/"
                                << name << "', "
                                << (where == "particles" ? "particle " : "row ")
                                << k / columns << ", column " << k % columns
                                << ": " << v[k] << " is not finite");
                }
          }
      }

      void
      vectors(const hid_t                   group,
              const char                   *name,
              const std::size_t             n,
              std::vector<Eigen::Vector3d> &v) const
      {
        v.resize(n);
        dataset(group, name, H5T_NATIVE_DOUBLE, v.data(), n, 3);
      }

      void
      doubles(const hid_t          group,
              const char          *name,
              const std::size_t    n,
              std::vector<double> &v) const
      {
        v.resize(n);
        dataset(group, name, H5T_NATIVE_DOUBLE, v.data(), n, 1);
      }

      Eigen::Matrix3d
      matrix(const hid_t group, const char *name) const
      {
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> m;
        dataset(group, name, H5T_NATIVE_DOUBLE, m.data(), 3, 3);
        return m;
      }

      void
      attribute(const hid_t object,
                const char *name,
                const hid_t type,
                void       *value) const
      {
        DEM_REQUIRE(H5Aexists(object, name) > 0,
                    "file '" << file << "' has no attribute '" << name << "'");
        Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
        DEM_REQUIRE(H5Aread(attr, type, value) >= 0,
                    "cannot read attribute '" << name << "' from '" << file
                                              << "'");
      }

      std::string
      string_attribute(const hid_t object, const char *name) const
      {
        DEM_REQUIRE(H5Aexists(object, name) > 0,
                    "file '" << file << "' has no attribute '" << name << "'");
        Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
        Handle type(H5Aget_type(attr), H5Tclose);
        DEM_REQUIRE(H5Tget_class(type) == H5T_STRING,
                    "attribute '" << name << "' in '" << file
                                  << "' is not a string");
        std::vector<char> buffer(H5Tget_size(type) + 1, '\0');
        Handle            memory(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(memory, buffer.size());
        DEM_REQUIRE(H5Aread(attr, memory, buffer.data()) >= 0,
                    "cannot read attribute '" << name << "' from '" << file
                                              << "'");
        return std::string(buffer.data());
      }
    };

    // The contact parameters as (name, member) pairs, for both directions.
    template <class Parameters, class Function>
    void
    for_each_parameter(Parameters &p, const Function &f)
    {
      f("density", p.density);
      f("local_damping", p.local_damping);
      f("particle_modulus", p.particle_modulus);
      f("stiffness_ratio", p.stiffness_ratio);
      f("friction_coefficient", p.friction_coefficient);
      f("shape_factor", p.shape_factor);
      f("crushing_parameter", p.crushing_parameter);
      f("van_der_waals_force", p.van_der_waals_force);
      f("bond_modulus", p.bond_modulus);
      f("bond_modulus_reduction", p.bond_modulus_reduction);
      f("bond_stiffness_ratio", p.bond_stiffness_ratio);
      f("bond_compressive_strength", p.bond_compressive_strength);
      f("bond_strength_ratio", p.bond_strength_ratio);
      f("bond_radius_multiplier", p.bond_radius_multiplier);
      f("bond_gap_threshold", p.bond_gap_threshold);
      f("size_effect_c1", p.size_effect_c1);
      f("size_effect_c2", p.size_effect_c2);
      f("size_effect_c3", p.size_effect_c3);
      f("envelope_shear", p.envelope_shear);
      f("envelope_rolling", p.envelope_rolling);
      f("envelope_twisting", p.envelope_twisting);
    }

    template <class M, class Function>
    void
    for_each_measurement_scalar(M &m, const Function &f)
    {
      f("bond_degradation_number", m.bond_degradation_number);
      f("bond_degradation_stress", m.bond_degradation_stress);
      f("coordination_number", m.coordination_number);
      f("void_ratio", m.void_ratio);
      f("unbalanced_force_ratio", m.unbalanced_force_ratio);
      f("mean_contact_force", m.mean_contact_force);
      f("kinetic_energy", m.kinetic_energy);
      f("inertial_number", m.inertial_number);
    }

    /** The scalars of EnergyAccounts (group "energy", written once
     *  tracking has started). */
    template <class E, class Function>
    void
    for_each_energy_scalar(E &e, const Function &f)
    {
      f("boundary_work", e.boundary_work);
      f("elastic", e.elastic);
      f("kinetic", e.kinetic);
      f("sliding", e.sliding);
      f("rolling", e.rolling);
      f("twisting", e.twisting);
      f("damping", e.damping);
      f("breakage", e.breakage);
      f("fire", e.fire);
      f("initial_elastic", e.initial_elastic);
      f("initial_kinetic", e.initial_kinetic);
      f("last_damping", e.last_damping);
      f("last_fire", e.last_fire);
    }

    template <class M, class Function>
    void
    for_each_measurement_count(M &m, const Function &f)
    {
      f("n_active_contacts", m.n_active_contacts);
      f("n_bonded_contacts", m.n_bonded_contacts);
      f("n_touching_contacts", m.n_touching_contacts);
      f("n_intact_bonds", m.n_intact_bonds);
      f("n_broken_bonds", m.n_broken_bonds);
    }

    constexpr int bond_property_count =
      std::tuple_size_v<decltype(BondProperties::fields())>;

    /** The fields of @p b in order (bonds/properties, one row). */
    void
    pack(const BondProperties &b, double *out)
    {
      for_each_field<BondProperties>(
        [&](const auto &f) { *out++ = b.*(f.member); });
    }

    BondProperties
    unpack(const double *in)
    {
      BondProperties b;
      for_each_field<BondProperties>(
        [&](const auto &f) { b.*(f.member) = *in++; });
      return b;
    }

    /** One dataset per field of S (a history struct), named by it: the
     *  field's values over @p items. */
    template <class S>
    void
    write_fields(const Writer         &w,
                 const hid_t           group,
                 const std::vector<S> &items)
    {
      for_each_field<S>([&](const auto &f) {
        using T = typename std::decay_t<decltype(f)>::type;
        std::vector<T> column(items.size());
        for (std::size_t k = 0; k < items.size(); ++k)
          column[k] = items[k].*(f.member);
        if constexpr (std::is_same_v<T, double>)
          w.doubles(group, f.name, column);
        else
          w.vectors(group, f.name, column);
      });
    }

    /** write_fields() read back into @p items (resized to @p n). */
    template <class S>
    void
    read_fields(const Reader     &r,
                const hid_t       group,
                const std::size_t n,
                std::vector<S>   &items)
    {
      items.resize(n);
      for_each_field<S>([&](const auto &f) {
        using T = typename std::decay_t<decltype(f)>::type;
        std::vector<T> column;
        if constexpr (std::is_same_v<T, double>)
          r.doubles(group, f.name, n, column);
        else
          r.vectors(group, f.name, n, column);
        for (std::size_t k = 0; k < n; ++k)
          items[k].*(f.member) = column[k];
      });
    }
  } // namespace

  void
  write_rve_state_hdf5(const std::string                        &file_name,
                       const RveState                           &s,
                       const ContactParameters                  &parameters,
                       const std::map<std::string, std::string> &metadata)
  {
    silence_hdf5();
    const std::string temporary = file_name + ".part";
    // The file is built in memory (HDF5's core driver) and written to disk
    // with ordinary I/O: HDF5 1.10 cannot recover from a write that fails
    // on disk (a full disk left a half-closed file and a crash at exit).
    // A failed write removes the partial file and names the reason.
    std::vector<char> image;
    {
      const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      DEM_REQUIRE(access.valid() && H5Pset_fapl_core(access, 1 << 20, 0) >= 0,
                  "cannot set up the in-memory HDF5 file of '" << file_name
                                                               << "'");
      Handle file(
        H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access),
        H5Fclose);
      DEM_REQUIRE(file.valid(), "cannot create '" << temporary << "'");
      const Writer w{file_name};
      w.string_attribute(file, "format", "femxdem-rve-state");
      const int version = rve_state_format_version;
      w.attribute(file, "version", H5T_NATIVE_INT, &version);

      auto group = [&](const char *name) {
        return H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      };
      {
        Handle                g(group("particles"), H5Gclose);
        const ParticleArrays &p = s.particles;
        w.vectors(g, "reduced_position", p.reduced_position);
        w.vectors(g, "position", p.position);
        w.vectors(g, "velocity", p.velocity);
        w.vectors(g, "angular_velocity", p.angular_velocity);
        w.vectors(g, "force", p.force);
        w.vectors(g, "torque", p.torque);
        w.doubles(g, "radius", p.radius);
        w.doubles(g, "mass", p.mass);
        w.doubles(g, "inertia", p.inertia);
      }
      {
        Handle g(group("cell"), H5Gclose);
        w.matrix(g, "h", s.cell.h);
        w.matrix(g, "h_inverse", s.cell.h_inverse);
        w.matrix(g, "velocity_gradient", s.cell.velocity_gradient);
        w.matrix(g, "strain", s.cell.strain);
        w.matrix(g, "reference_h", s.cell.reference_h);
      }
      {
        Handle            g(group("pairs"), H5Gclose);
        const PairList   &pl = s.pairs;
        const std::size_t m  = pl.size();
        w.dataset(g, "keys", H5T_NATIVE_UINT64, pl.keys.data(), m, 1);
        w.vectors(g, "image_shift", pl.image_shift);
        w.vectors(g, "normal", pl.normal);
        write_fields(w, g, pl.history);
        w.dataset(g, "bond", H5T_NATIVE_INT32, pl.bond.data(), m, 1);
        w.vectors(g, "force", pl.force);
        w.dataset(g, "active", H5T_NATIVE_UINT8, s.pair_active.data(), m, 1);
        // The law's own history (lanes::LawHistorySize), where it has one:
        // m x N, its columns named by the law.
        const std::size_t n_law = law_history_size(parameters.law);
        DEM_REQUIRE(pl.law_history.size() == m * n_law ||
                      (n_law > 0 && pl.law_history.empty()),
                    "'" << file_name << "': the state holds "
                        << pl.law_history.size()
                        << " values of law history for " << m
                        << " pairs; the law '" << to_string(parameters.law)
                        << "' keeps " << n_law << " per pair");
        if (n_law > 0 && pl.law_history.size() == m * n_law)
          {
            w.dataset(g,
                      "law_history",
                      H5T_NATIVE_DOUBLE,
                      pl.law_history.data(),
                      m,
                      n_law);
            w.string_attribute(g,
                               "law_history_columns",
                               law_history_columns(parameters.law));
          }
      }
      {
        Handle              g(group("bonds"), H5Gclose);
        const BondList     &bl = s.bonds;
        const std::size_t   n  = bl.size();
        std::vector<double> properties(n * bond_property_count);
        for (std::size_t b = 0; b < n; ++b)
          pack(bl.properties[b], &properties[b * bond_property_count]);
        w.dataset(g, "keys", H5T_NATIVE_UINT64, bl.keys.data(), n, 1);
        w.dataset(g,
                  "properties",
                  H5T_NATIVE_DOUBLE,
                  properties.data(),
                  n,
                  bond_property_count);
        w.string_attribute(g,
                           "properties_columns",
                           field_names<BondProperties>());
        write_fields(w, g, bl.history);
        w.dataset(g, "intact", H5T_NATIVE_UINT8, bl.intact.data(), n, 1);
        const std::uint64_t n_intact = bl.n_intact;
        w.attribute(g, "n_intact", H5T_NATIVE_UINT64, &n_intact);
      }
      {
        Handle g(group("bookkeeping"), H5Gclose);
        w.vectors(g,
                  "displacement_since_rebuild",
                  s.displacement_since_rebuild);
        w.matrix(g, "h_at_rebuild", s.h_at_rebuild);
        const std::uint8_t needs_rebuild = s.needs_rebuild;
        w.attribute(g, "needs_rebuild", H5T_NATIVE_UINT8, &needs_rebuild);
        w.attribute(g, "step", H5T_NATIVE_UINT64, &s.step);
        w.attribute(g, "time", H5T_NATIVE_DOUBLE, &s.time);
        w.attribute(g, "time_step", H5T_NATIVE_DOUBLE, &s.time_step);
        w.attribute(g, "n_rebuilds", H5T_NATIVE_UINT64, &s.n_rebuilds);
      }
      {
        Handle              g(group("measurements"), H5Gclose);
        const Measurements &m = s.measurements;
        w.matrix(g, "stress", m.stress);
        w.matrix(g, "stress_bonded", m.stress_bonded);
        w.matrix(g, "stress_unbonded", m.stress_unbonded);
        for_each_measurement_scalar(m, [&](const char *name, const double &v) {
          w.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
        });
        for_each_measurement_count(
          m,
          [&](const char *name, const std::uint64_t &v) {
            w.attribute(g, name, H5T_NATIVE_UINT64, &v);
          });
      }
      // Only states that keep (or kept) an energy balance have the group,
      // so that sample files stay as they were.
      if (!(s.energy == EnergyAccounts()))
        {
          Handle                g(group("energy"), H5Gclose);
          const EnergyAccounts &e       = s.energy;
          const std::uint8_t    started = e.started;
          w.attribute(g, "started", H5T_NATIVE_UINT8, &started);
          w.matrix(g, "volume_stress", e.volume_stress);
          for_each_energy_scalar(e, [&](const char *name, const double &v) {
            w.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
          });
          const std::uint8_t has = e.has_volume_stress;
          w.attribute(g, "has_volume_stress", H5T_NATIVE_UINT8, &has);
        }
      {
        Handle g(group("parameters"), H5Gclose);
        for_each_parameter(parameters, [&](const char *name, const double &v) {
          w.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
        });
        // The contact law and its grain elasticity (files without them,
        // written before there was a choice, have the bonded law).
        w.string_attribute(g, "contact_law", to_string(parameters.law));
        w.attribute(g,
                    "young_modulus",
                    H5T_NATIVE_DOUBLE,
                    &parameters.young_modulus);
        w.attribute(g,
                    "poisson_ratio",
                    H5T_NATIVE_DOUBLE,
                    &parameters.poisson_ratio);
      }
      {
        Handle g(group("metadata"), H5Gclose);
        for (const auto &[key, value] : metadata)
          w.string_attribute(g, key, value);
      }
      DEM_REQUIRE(H5Fflush(file, H5F_SCOPE_LOCAL) >= 0,
                  "cannot flush '" << temporary << "'");
      const ssize_t size = H5Fget_file_image(file, nullptr, 0);
      DEM_REQUIRE(size > 0,
                  "cannot make the HDF5 image of '" << file_name << "'");
      image.resize(static_cast<std::size_t>(size));
      DEM_REQUIRE(H5Fget_file_image(file, image.data(), image.size()) == size,
                  "cannot make the HDF5 image of '" << file_name << "'");
    }
    write_file_atomically(file_name, image.data(), image.size());
  }

  RveStateFileContents
  read_rve_state_hdf5(const std::string &file_name)
  {
    silence_hdf5();
    DEM_REQUIRE(std::ifstream(file_name).good() &&
                  H5Fis_hdf5(file_name.c_str()) > 0,
                "'" << file_name << "' is missing or not an HDF5 file");
    Handle file(H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                H5Fclose);
    DEM_REQUIRE(file.valid(), "cannot open '" << file_name << "'");
    const Reader r{file_name};
    DEM_REQUIRE(H5Aexists(file, "format") > 0 &&
                  r.string_attribute(file, "format") == "femxdem-rve-state",
                "'" << file_name << "' is not a femxdem RVE state file "
                    << "(no format attribute 'femxdem-rve-state')");
    int version = 0;
    r.attribute(file, "version", H5T_NATIVE_INT, &version);
    DEM_REQUIRE(
      version >= rve_state_oldest_format_version &&
        version <= rve_state_format_version,
      "'" << file_name << "' has format version " << version
          << ", this build reads version " << rve_state_format_version
          << (rve_state_oldest_format_version < rve_state_format_version ?
                " (and older ones from " +
                  std::to_string(rve_state_oldest_format_version) + ")" :
                std::string()));

    auto group = [&](const char *name) {
      DEM_REQUIRE(H5Lexists(file, name, H5P_DEFAULT) > 0,
                  "file '" << file_name << "' has no group '" << name << "'");
      return H5Gopen2(file, name, H5P_DEFAULT);
    };
    RveStateFileContents contents;
    RveState            &s = contents.state;
    {
      Handle            g(group("particles"), H5Gclose);
      ParticleArrays   &p = s.particles;
      const std::size_t n = r.shape(g, "radius").first;
      r.vectors(g, "reduced_position", n, p.reduced_position);
      r.vectors(g, "position", n, p.position);
      r.vectors(g, "velocity", n, p.velocity);
      r.vectors(g, "angular_velocity", n, p.angular_velocity);
      r.vectors(g, "force", n, p.force);
      r.vectors(g, "torque", n, p.torque);
      r.doubles(g, "radius", n, p.radius);
      r.doubles(g, "mass", n, p.mass);
      r.doubles(g, "inertia", n, p.inertia);
      // (Every dataset is finite: Reader::dataset.) Sizes positive.
      const std::pair<const char *, const std::vector<double> *> scalar_sets[] =
        {{"radius", &p.radius}, {"mass", &p.mass}, {"inertia", &p.inertia}};
      for (std::size_t i = 0; i < n; ++i)
        for (const auto &[name, v] : scalar_sets)
          DEM_REQUIRE((*v)[i] > 0.,
                      "'" << file_name << "': dataset 'particles/" << name
                          << "', particle " << i << ": " << (*v)[i]
                          << " is not positive");
    }
    {
      Handle g(group("cell"), H5Gclose);
      s.cell.h                 = r.matrix(g, "h");
      s.cell.h_inverse         = r.matrix(g, "h_inverse");
      s.cell.velocity_gradient = r.matrix(g, "velocity_gradient");
      s.cell.strain            = r.matrix(g, "strain");
      s.cell.reference_h       = r.matrix(g, "reference_h");
    }
    {
      Handle            g(group("pairs"), H5Gclose);
      PairList         &pl = s.pairs;
      const std::size_t m  = r.shape(g, "keys").first;
      pl.keys.resize(m);
      r.dataset(g, "keys", H5T_NATIVE_UINT64, pl.keys.data(), m, 1);
      r.vectors(g, "image_shift", m, pl.image_shift);
      r.vectors(g, "normal", m, pl.normal);
      read_fields(r, g, m, pl.history);
      pl.bond.resize(m);
      r.dataset(g, "bond", H5T_NATIVE_INT32, pl.bond.data(), m, 1);
      r.vectors(g, "force", m, pl.force);
      s.pair_active.resize(m);
      r.dataset(g, "active", H5T_NATIVE_UINT8, s.pair_active.data(), m, 1);
      if (H5Lexists(g, "law_history", H5P_DEFAULT) > 0)
        {
          const std::size_t n_law = r.shape(g, "law_history").second;
          pl.law_history.resize(m * n_law);
          r.dataset(g,
                    "law_history",
                    H5T_NATIVE_DOUBLE,
                    pl.law_history.data(),
                    m,
                    n_law);
        }
    }
    {
      Handle            g(group("bonds"), H5Gclose);
      BondList         &bl = s.bonds;
      const std::size_t n  = r.shape(g, "keys").first;
      bl.keys.resize(n);
      r.dataset(g, "keys", H5T_NATIVE_UINT64, bl.keys.data(), n, 1);
      std::vector<double> properties(n * bond_property_count);
      r.dataset(g,
                "properties",
                H5T_NATIVE_DOUBLE,
                properties.data(),
                n,
                bond_property_count);
      read_fields(r, g, n, bl.history);
      bl.properties.resize(n);
      for (std::size_t b = 0; b < n; ++b)
        bl.properties[b] = unpack(&properties[b * bond_property_count]);
      bl.intact.resize(n);
      r.dataset(g, "intact", H5T_NATIVE_UINT8, bl.intact.data(), n, 1);
      std::uint64_t n_intact = 0;
      r.attribute(g, "n_intact", H5T_NATIVE_UINT64, &n_intact);
      bl.n_intact         = n_intact;
      std::size_t counted = 0;
      for (const std::uint8_t flag : bl.intact)
        counted += flag != 0;
      DEM_REQUIRE(counted == bl.n_intact,
                  "'" << file_name << "': bonds/n_intact = " << bl.n_intact
                      << " but " << counted << " bonds are flagged intact");
    }
    {
      Handle            g(group("bookkeeping"), H5Gclose);
      const std::size_t n = s.particles.size();
      r.vectors(g,
                "displacement_since_rebuild",
                n,
                s.displacement_since_rebuild);
      s.h_at_rebuild             = r.matrix(g, "h_at_rebuild");
      std::uint8_t needs_rebuild = 0;
      r.attribute(g, "needs_rebuild", H5T_NATIVE_UINT8, &needs_rebuild);
      s.needs_rebuild = needs_rebuild != 0;
      r.attribute(g, "step", H5T_NATIVE_UINT64, &s.step);
      r.attribute(g, "time", H5T_NATIVE_DOUBLE, &s.time);
      r.attribute(g, "time_step", H5T_NATIVE_DOUBLE, &s.time_step);
      r.attribute(g, "n_rebuilds", H5T_NATIVE_UINT64, &s.n_rebuilds);
    }
    {
      Handle        g(group("measurements"), H5Gclose);
      Measurements &m   = s.measurements;
      m.stress          = r.matrix(g, "stress");
      m.stress_bonded   = r.matrix(g, "stress_bonded");
      m.stress_unbonded = r.matrix(g, "stress_unbonded");
      for_each_measurement_scalar(m, [&](const char *name, double &v) {
        r.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
      });
      for_each_measurement_count(m, [&](const char *name, std::uint64_t &v) {
        r.attribute(g, name, H5T_NATIVE_UINT64, &v);
      });
    }
    if (H5Lexists(file, "energy", H5P_DEFAULT) > 0)
      {
        Handle          g(group("energy"), H5Gclose);
        EnergyAccounts &e       = s.energy;
        std::uint8_t    started = 0;
        r.attribute(g, "started", H5T_NATIVE_UINT8, &started);
        e.started       = started != 0;
        e.volume_stress = r.matrix(g, "volume_stress");
        for_each_energy_scalar(e, [&](const char *name, double &v) {
          r.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
        });
        std::uint8_t has = 0;
        r.attribute(g, "has_volume_stress", H5T_NATIVE_UINT8, &has);
        e.has_volume_stress = has != 0;
      }
    {
      Handle g(group("parameters"), H5Gclose);
      for_each_parameter(contents.parameters, [&](const char *name, double &v) {
        r.attribute(g, name, H5T_NATIVE_DOUBLE, &v);
      });
      // Version 1 files have no law: the bonded one (the defaults).
      if (version >= 2)
        {
          const std::string law = r.string_attribute(g, "contact_law");
          try
            {
              contents.parameters.law = parse_contact_law(law);
            }
          catch (const Error &e)
            {
              DEM_REQUIRE(false, "'" << file_name << "': " << e.what());
            }
          r.attribute(g,
                      "young_modulus",
                      H5T_NATIVE_DOUBLE,
                      &contents.parameters.young_modulus);
          r.attribute(g,
                      "poisson_ratio",
                      H5T_NATIVE_DOUBLE,
                      &contents.parameters.poisson_ratio);
        }
    }
    if (!s.pairs.law_history.empty())
      {
        Handle            g(group("pairs"), H5Gclose);
        const std::string names = r.string_attribute(g, "law_history_columns");
        const std::string expected =
          law_history_columns(contents.parameters.law);
        DEM_REQUIRE(names == expected,
                    "'" << file_name << "': pairs/law_history has the columns '"
                        << names << "'; the law '"
                        << to_string(contents.parameters.law) << "' keeps '"
                        << expected << "'");
      }
    {
      const std::size_t n_law = law_history_size(contents.parameters.law);
      const std::size_t m     = s.pairs.size();
      DEM_REQUIRE(s.pairs.law_history.empty() ||
                    s.pairs.law_history.size() == m * n_law,
                  "'" << file_name << "': pairs/law_history has "
                      << (m > 0 ? s.pairs.law_history.size() / m : 0)
                      << " columns; the law '"
                      << to_string(contents.parameters.law) << "' keeps "
                      << n_law);
    }
    if (H5Lexists(file, "metadata", H5P_DEFAULT) > 0)
      {
        Handle     g(H5Gopen2(file, "metadata", H5P_DEFAULT), H5Gclose);
        H5O_info_t info; // HDF5 1.10 API (Debian 12)
        H5Oget_info2(g, &info, H5O_INFO_NUM_ATTRS);
        for (hsize_t a = 0; a < info.num_attrs; ++a)
          {
            char name[256] = {0};
            H5Aget_name_by_idx(g,
                               ".",
                               H5_INDEX_NAME,
                               H5_ITER_INC,
                               a,
                               name,
                               sizeof(name),
                               H5P_DEFAULT);
            contents.metadata[name] = r.string_attribute(g, name);
          }
      }
    return contents;
  }
} // namespace femxdem::dem
