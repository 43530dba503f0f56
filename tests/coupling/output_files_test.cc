// The two sides' atomic writers keep one contract (fem/output_files.h,
// dem/io/write_atomically.h; docs/outputs.md): each case below runs both.
// A file is written as PATH.part and renamed over PATH, so PATH holds a
// whole earlier or a whole new text; a write that cannot complete throws
// naming PATH.part and the system's reason, removes a partial file (never a
// directory of that name) and leaves PATH as it was.
#include "dem/io/write_atomically.h"
#include "fem/exception_text.h"
#include "fem/hdf5_io.h"
#include "fem/output_files.h"
#include "tests/file_size_limit.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  namespace fs = std::filesystem;

  struct Writer
  {
    const char                                                   *name;
    std::function<void(const std::string &, const std::string &)> write;
  };

  std::vector<Writer>
  writers()
  {
    return {{"fem::write_atomically",
             [](const std::string &path, const std::string &text) {
               femxdem::fem::write_atomically(path, text);
             }},
            {"dem::write_file_atomically",
             [](const std::string &path, const std::string &text) {
               femxdem::dem::write_file_atomically(path, text);
             }}};
  }

  std::string
  contents(const std::string &path)
  {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  /** A fresh folder per process and test. */
  fs::path
  fresh_folder(const std::string &test)
  {
    const fs::path d =
      fs::temp_directory_path() /
      ("femxdem_output_files_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }

  /** The message of what @p f throws ("" if it throws nothing), without
   *  deal.II's banner. */
  std::string
  thrown(const std::function<void()> &f)
  {
    try
      {
        f();
      }
    catch (const std::exception &e)
      {
        return femxdem::fem::exception_text(e);
      }
    return "";
  }
} // namespace

TEST(OutputFiles, BothWritersReplaceWholeOrNotAtAll)
{
  for (const auto &w : writers())
    {
      SCOPED_TRACE(w.name);
      const fs::path    d    = fresh_folder("whole");
      const std::string path = (d / "table.tsv").string();
      w.write(path, "a\t1\n");
      EXPECT_EQ(contents(path), "a\t1\n");
      w.write(path, "a\t2\n");
      EXPECT_EQ(contents(path), "a\t2\n");
      EXPECT_FALSE(fs::exists(path + ".part"));
      EXPECT_EQ(femxdem::fem::partial_path(path), path + ".part");

      // The temporary name taken by a directory: refused, named, and the
      // directory is not removed.
      fs::create_directory(path + ".part");
      const std::string error = thrown([&] { w.write(path, "a\t3\n"); });
      EXPECT_NE(error.find("table.tsv.part"), std::string::npos) << error;
      EXPECT_EQ(contents(path), "a\t2\n");
      EXPECT_TRUE(fs::is_directory(path + ".part"));
      fs::remove_all(d);
    }
}

// PATH itself a directory (not empty): the rename fails, is named with the
// system's reason, and neither the .part file nor anything of the directory
// is left changed.
TEST(OutputFiles, BothWritersNameAFailedRename)
{
  for (const auto &w : writers())
    {
      SCOPED_TRACE(w.name);
      const fs::path    d    = fresh_folder("rename");
      const std::string path = (d / "table.tsv").string();
      fs::create_directories(path);
      femxdem::fem::write_atomically(path + "/inside", "kept");
      const std::string error = thrown([&] { w.write(path, "a\t1\n"); });
      EXPECT_NE(error.find("cannot rename"), std::string::npos) << error;
      EXPECT_NE(error.find("Is a directory"), std::string::npos) << error;
      EXPECT_FALSE(fs::exists(path + ".part"));
      EXPECT_EQ(contents(path + "/inside"), "kept");
      fs::remove_all(d);
    }
}

// The Gauss-point files' way (fem/quasi_static_solver.cc): an HDF5 file made
// under the temporary name. A directory in the way is refused, named, and
// not removed (the HDF5 writer removes a partial file only).
TEST(OutputFiles, AnHdf5FileMadeUnderTheTemporaryNameLeavesADirectoryAlone)
{
  const fs::path    d    = fresh_folder("hdf5");
  const std::string path = (d / "gauss_points_0001.h5").string();
  const auto        make = [&] {
    femxdem::fem::replace_atomically(path, [](const std::string &part) {
      femxdem::fem::hdf5_io::File f(part, true);
      femxdem::fem::hdf5_io::write(f, "x", std::vector<double>{1., 2.});
      f.close();
    });
  };
  make();
  EXPECT_TRUE(fs::is_regular_file(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  fs::create_directory(path + ".part");
  const std::string error = thrown(make);
  EXPECT_NE(error.find("cannot write '" + path + ".part'"), std::string::npos)
    << error;
  EXPECT_EQ(error.find("partial file was removed"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(path + ".part"));
  EXPECT_TRUE(fs::is_regular_file(path));
  fs::remove_all(d);
}

// A full disk (tests/file_size_limit.h).
TEST(OutputFiles, BothWritersNameAFullDiskAndLeaveNoPartialFile)
{
  for (const auto &w : writers())
    {
      SCOPED_TRACE(w.name);
      const fs::path    d    = fresh_folder("full");
      const std::string path = (d / "table.tsv").string();
      w.write(path, "a\t1\n");
      const std::string error = thrown([&] {
        const femxdem::testing::FileSizeLimit limit(4096);
        w.write(path, std::string(100000, 'x'));
      });
      EXPECT_NE(error.find("table.tsv.part"), std::string::npos) << error;
      EXPECT_NE(error.find("File too large"), std::string::npos) << error;
      EXPECT_FALSE(fs::exists(path + ".part"));
      EXPECT_EQ(contents(path), "a\t1\n");
      fs::remove_all(d);
    }
}

// replace_atomically (a file made through a library, e.g. HDF5): a writer
// that fails half-way leaves no partial file and PATH as it was.
TEST(OutputFiles, ReplaceAtomicallyRemovesWhatAFailedWriterLeft)
{
  const fs::path    d    = fresh_folder("replace");
  const std::string path = (d / "points.h5").string();
  femxdem::fem::write_atomically(path, "old");
  const std::string error = thrown([&] {
    femxdem::fem::replace_atomically(path, [](const std::string &part) {
      std::ofstream(part) << "half";
      throw std::runtime_error("writer failed on '" + part + "'");
    });
  });
  EXPECT_EQ(error, "writer failed on '" + path + ".part'");
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_EQ(contents(path), "old");

  femxdem::fem::replace_atomically(path, [](const std::string &part) {
    std::ofstream(part) << "new";
  });
  EXPECT_EQ(contents(path), "new");
  EXPECT_FALSE(fs::exists(path + ".part"));
  fs::remove_all(d);
}

// Output folders: made with their parents; a folder that cannot be made is
// refused naming the entry that gave it.
TEST(OutputFiles, OutputFoldersNameTheirEntry)
{
  const fs::path d = fresh_folder("folders");
  femxdem::fem::make_output_directory((d / "a" / "b").string(),
                                      "Output/Directory");
  EXPECT_TRUE(fs::is_directory(d / "a" / "b"));
  femxdem::fem::ensure_writable_directory((d / "a").string(),
                                          "Output/Directory");
  EXPECT_FALSE(fs::exists(d / "a" / ".femxdem_write_probe"));

  femxdem::fem::write_atomically((d / "file").string(), "x");
  const std::string under_file = (d / "file" / "out").string();
  const std::string error      = thrown([&] {
    femxdem::fem::make_output_directory(under_file, "Output/Directory");
  });
  EXPECT_NE(error.find("Output/Directory = '" + under_file +
                       "': cannot create the directory ("),
            std::string::npos)
    << error;
  // A folder that takes no file (here a full disk): the probe write fails,
  // is named, and no probe file is left.
  const std::string full_error = thrown([&] {
    const femxdem::testing::FileSizeLimit limit(0);
    femxdem::fem::ensure_writable_directory((d / "a").string(),
                                            "Output/Directory");
  });
  EXPECT_NE(full_error.find("Output/Directory = '" + (d / "a").string() +
                            "': cannot write files there (File too large)"),
            std::string::npos)
    << full_error;
  EXPECT_FALSE(fs::exists(d / "a" / ".femxdem_write_probe"));
  // A directory where the probe file goes: refused, and left alone.
  fs::create_directories(d / "c" / ".femxdem_write_probe");
  const std::string probe_error = thrown([&] {
    femxdem::fem::ensure_writable_directory((d / "c").string(),
                                            "Output/Directory");
  });
  EXPECT_NE(probe_error.find("cannot write files there"), std::string::npos)
    << probe_error;
  EXPECT_TRUE(fs::is_directory(d / "c" / ".femxdem_write_probe"));
  const std::string parent_error = thrown([&] {
    femxdem::fem::ensure_writable_parent((d / "a").string(),
                                         "Sample/Save sample");
  });
  EXPECT_NE(parent_error.find("is a folder; give a file name"),
            std::string::npos)
    << parent_error;
  fs::remove_all(d);
}
