#ifndef femxdem_tests_file_size_limit_h
#define femxdem_tests_file_size_limit_h

// A full disk in a test: a file-size limit (RLIMIT_FSIZE) of a few bytes,
// with SIGXFSZ ignored so that a write past it fails with EFBIG ("File too
// large") instead of killing the process, as femxdem-rve's reliability test
// does with ulimit -f. Both are restored when the object goes.

#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <stdexcept>

namespace femxdem::testing
{
  class FileSizeLimit
  {
  public:
    explicit FileSizeLimit(const rlim_t bytes)
    {
      if (getrlimit(RLIMIT_FSIZE, &saved) != 0)
        throw std::runtime_error("getrlimit(RLIMIT_FSIZE) failed");
      previous = std::signal(SIGXFSZ, SIG_IGN);
      if (previous == SIG_ERR)
        throw std::runtime_error("cannot ignore SIGXFSZ");
      rlimit small   = saved;
      small.rlim_cur = saved.rlim_max == RLIM_INFINITY ?
                         bytes :
                         std::min<rlim_t>(bytes, saved.rlim_max);
      if (setrlimit(RLIMIT_FSIZE, &small) != 0)
        {
          std::signal(SIGXFSZ, previous);
          throw std::runtime_error("setrlimit(RLIMIT_FSIZE) failed");
        }
    }

    ~FileSizeLimit()
    {
      setrlimit(RLIMIT_FSIZE, &saved);
      std::signal(SIGXFSZ, previous);
    }

    FileSizeLimit(const FileSizeLimit &) = delete;
    FileSizeLimit &
    operator=(const FileSizeLimit &) = delete;

  private:
    rlimit saved;
    void (*previous)(int) = SIG_DFL;
  };
} // namespace femxdem::testing

#endif
