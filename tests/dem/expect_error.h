#ifndef femxdem_tests_dem_expect_error_h
#define femxdem_tests_dem_expect_error_h

// Test helper: @p f must throw dem::Error whose message contains @p needle.
#include "dem/assert.h"

#include <gtest/gtest.h>

#include <string>

namespace femxdem::testing
{
  template <class Function>
  void
  expect_error(const Function &f, const std::string &needle)
  {
    try
      {
        f();
        ADD_FAILURE() << "no exception, expected '" << needle << "'";
      }
    catch (const dem::Error &e)
      {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << e.what();
      }
  }
} // namespace femxdem::testing

#endif
