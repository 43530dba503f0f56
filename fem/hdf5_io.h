/**
 * @file fem/hdf5_io.h
 * Minimal HDF5 (C API) helpers for 1-D datasets: checkpoints and the
 * per-Gauss-point output. Errors throw ExcMessage naming file and dataset.
 */
#ifndef FEMXDEM_FEM_HDF5_IO_H
#define FEMXDEM_FEM_HDF5_IO_H

#include <deal.II/base/exceptions.h>

#include "fem/output_files.h"

#include <hdf5.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace femxdem::fem::hdf5_io
{
  using namespace dealii;

  /** " (system: <strerror(errno)>)" when errno is set, for messages of
   *  failed writes (a full disk, a file-size limit). */
  inline std::string
  system_error_text()
  {
    return errno != 0 ? " (system: " + std::string(std::strerror(errno)) + ")" :
                        std::string();
  }

  /**
   * An HDF5 file. Created files are built in memory (HDF5's core driver)
   * and written to disk by close() with ordinary I/O: HDF5 1.10 cannot
   * recover from a write that fails on disk (a full disk leaves its file
   * half-closed, and the library then crashes at exit), so here a failed
   * write throws naming the file and the reason, removes the partial file,
   * and leaves HDF5 clean. Opened files are read from disk.
   */
  struct File
  {
    hid_t       id = -1;
    std::string name;
    bool        created = false;
    File(const std::string &file_name, const bool create)
      : name(file_name)
      , created(create)
    {
      errno = 0;
      if (create)
        {
          const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
          H5Pset_fapl_core(access, 1 << 20, false);
          id = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
          H5Pclose(access);
        }
      else
        id = H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      AssertThrow(id >= 0,
                  ExcMessage("cannot " +
                             std::string(create ? "create" : "open") + " '" +
                             name + "'" + system_error_text()));
    }
    /** Writes a created file to disk (see the class comment); throws
     *  naming it if that fails. */
    void
    close()
    {
      std::vector<char> image;
      if (created)
        {
          H5Fflush(id, H5F_SCOPE_LOCAL);
          const ssize_t size = H5Fget_file_image(id, nullptr, 0);
          if (size > 0)
            {
              image.resize(size);
              H5Fget_file_image(id, image.data(), image.size());
            }
          AssertThrow(size > 0,
                      ExcMessage("cannot make the HDF5 image of '" + name +
                                 "'"));
        }
      H5Fclose(id);
      id = -1;
      if (!created)
        return;
      errno = 0;
      std::ofstream out(name, std::ios::binary | std::ios::trunc);
      out.write(image.data(), std::streamsize(image.size()));
      out.close();
      if (!out)
        {
          const std::string reason = system_error_text();
          const bool        removed = remove_partial_file(name);
          AssertThrow(false,
                      ExcMessage(
                        "cannot write '" + name + "'" + reason +
                        (removed ? "; the partial file was removed" : "")));
        }
    }
    /** Without close() (an error on the way), nothing reaches the disk. */
    ~File()
    {
      if (id >= 0)
        H5Fclose(id);
    }
    File(const File &) = delete;
    File &
    operator=(const File &) = delete;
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
    errno               = 0;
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
                ExcMessage("cannot write dataset '" + name + "' to '" + f.name +
                           "'" + system_error_text()));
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
