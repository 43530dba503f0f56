/**
 * @file fem/hdf5_io.h
 * Minimal HDF5 (C API) helpers for 1-D datasets: checkpoints and the
 * per-Gauss-point output. Errors throw ExcMessage naming file and dataset.
 */
#ifndef FEMXDEM_FEM_HDF5_IO_H
#define FEMXDEM_FEM_HDF5_IO_H

#include <deal.II/base/exceptions.h>

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace femxdem::fem::hdf5_io
{
  using namespace dealii;

  struct File
  {
    hid_t id = -1;
    File(const std::string &name, const bool create)
    {
      id = create ?
             H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT) :
             H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      AssertThrow(id >= 0,
                  ExcMessage("checkpoint: cannot " +
                             std::string(create ? "create" : "open") + " '" +
                             name + "'"));
    }
    ~File()
    {
      if (id >= 0)
        H5Fclose(id);
    }
  };

  template <class T>
  hid_t
  type_of();
  template <>
  inline hid_t
  type_of<double>()
  {
    return H5T_NATIVE_DOUBLE;
  }
  template <>
  inline hid_t
  type_of<std::uint64_t>()
  {
    return H5T_NATIVE_UINT64;
  }
  template <>
  inline hid_t
  type_of<std::uint32_t>()
  {
    return H5T_NATIVE_UINT32;
  }
  template <>
  inline hid_t
  type_of<char>()
  {
    return H5T_NATIVE_CHAR;
  }

  template <class T>
  void
  write(const File &f, const std::string &name, const std::vector<T> &v)
  {
    const hsize_t n     = v.size();
    const hid_t   space = H5Screate_simple(1, &n, nullptr);
    const hid_t   set   = H5Dcreate2(f.id,
                                 name.c_str(),
                                 type_of<T>(),
                                 space,
                                 H5P_DEFAULT,
                                 H5P_DEFAULT,
                                 H5P_DEFAULT);
    herr_t        e =
      n ? H5Dwrite(set, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) :
                 0;
    H5Dclose(set);
    H5Sclose(space);
    AssertThrow(set >= 0 && e >= 0,
                ExcMessage("checkpoint: cannot write dataset '" + name + "'"));
  }

  template <class T>
  std::vector<T>
  read(const File &f, const std::string &file, const std::string &name)
  {
    AssertThrow(H5Lexists(f.id, name.c_str(), H5P_DEFAULT) > 0,
                ExcMessage("checkpoint '" + file + "': dataset '" + name +
                           "' is missing"));
    const hid_t set   = H5Dopen2(f.id, name.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    hsize_t     n     = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    std::vector<T> v(n);
    const herr_t   e =
      n ? H5Dread(set, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) :
            0;
    H5Sclose(space);
    H5Dclose(set);
    AssertThrow(e >= 0,
                ExcMessage("checkpoint '" + file + "': cannot read '" + name +
                           "'"));
    return v;
  }

} // namespace femxdem::fem::hdf5_io

#endif
