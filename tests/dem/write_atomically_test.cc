// The atomic outputs of dem/io/write_atomically.h: a reader never sees a
// half-written file, and a failed write leaves no partial file behind.
#include "dem/io/write_atomically.h"

#include "expect_error.h"
#include "tests/file_size_limit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
  using femxdem::dem::AtomicOutputFile;
  using femxdem::testing::expect_error;
  namespace fs = std::filesystem;

  std::string
  contents(const fs::path &path)
  {
    std::ifstream      in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path
  fresh_directory(const std::string &name)
  {
    const fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }
} // namespace

TEST(AtomicOutputFile, FileAppearsOnlyAtCommit)
{
  const fs::path d    = fresh_directory("femxdem_atomic_commit");
  const fs::path path = d / "series.tsv";
  {
    std::ofstream old(path);
    old << "old\n";
  }
  AtomicOutputFile file(path.string());
  file.stream() << "# 1: a\n1\n";
  file.flush();
  // Until the commit a reader sees the old file, the rows go to .part.
  EXPECT_EQ(contents(path), "old\n");
  EXPECT_EQ(contents(file.partial_path()), "# 1: a\n1\n");
  file.stream() << "2\n";
  file.commit();
  EXPECT_EQ(contents(path), "# 1: a\n1\n2\n");
  EXPECT_FALSE(fs::exists(d / "series.tsv.part"));
}

TEST(AtomicOutputFile, FailedRenameRemovesThePartialFile)
{
  // PATH is a folder that is not empty: the rename at commit() fails; the
  // error names both files and the reason, and PATH.part is gone.
  const fs::path d    = fresh_directory("femxdem_atomic_rename");
  const fs::path path = d / "series.tsv";
  fs::create_directories(path / "inside");
  AtomicOutputFile file(path.string());
  file.stream() << "1\n";
  std::string message;
  try
    {
      file.commit();
    }
  catch (const femxdem::dem::Error &e)
    {
      message = e.what();
    }
  EXPECT_NE(message.find("cannot rename '" + path.string() + ".part' to '" +
                         path.string() + "' ("),
            std::string::npos)
    << message;
  EXPECT_NE(message.find("; the partial file was removed"), std::string::npos)
    << message;
  EXPECT_FALSE(fs::exists(d / "series.tsv.part"));
  EXPECT_TRUE(fs::is_directory(path / "inside"));
}

TEST(AtomicOutputFile, UnwritableFolderIsNamed)
{
  const fs::path d = fresh_directory("femxdem_atomic_missing");
  expect_error([&] { AtomicOutputFile f((d / "no" / "x.tsv").string()); },
               "cannot write '" + (d / "no" / "x.tsv.part").string() + "'");
}

TEST(AtomicOutputFile, FailedWriteRemovesThePartialFile)
{
  const fs::path d    = fresh_directory("femxdem_atomic_full");
  const fs::path path = d / "series.tsv";
  // A file-size limit of 1 KiB makes the write of 64 KiB fail (EFBIG), as
  // a full disk would.
  {
    const femxdem::testing::FileSizeLimit limit(1024);
    AtomicOutputFile                      file(path.string());
    file.stream() << std::string(1 << 16, 'x');
    expect_error([&] { file.flush(); },
                 "error while writing '" + path.string() +
                   ".part' (File too large); the partial file was removed");
  }
  EXPECT_FALSE(fs::exists(d / "series.tsv.part"));
  EXPECT_FALSE(fs::exists(path));
}
