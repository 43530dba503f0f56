// One table per parameter struct (fem/parameter_table.h): the struct's
// member defaults are the declared defaults, every kind of entry parses back
// into its member, and a default's spelling must read back to the member.
#include "fem/parameter_table.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using namespace femxdem::fem;
using dealii::ParameterHandler;
namespace Patterns = dealii::Patterns;

namespace
{
  struct Sample
  {
    double                    tolerance = 0.01;
    double                    curvature = 0.01;
    unsigned int              count     = 4;
    bool                      on        = true;
    std::string               word      = "full";
    dealii::Point<3>          corner{0, 0.5, 1};
    std::vector<unsigned int> cells{1, 2, 3};
    std::vector<std::string>  names;

    template <class Table>
    void
    entries(Table &t)
    {
      t.number("Tolerance", tolerance, Patterns::Double(0), "");
      t.number("Curvature", curvature, Patterns::Double(0), "", "1e-2");
      t.count("Count", count, Patterns::Integer(1), "");
      t.flag("On", on, "");
      t.text("Word", word, Patterns::Selection("full|BFGS"), "");
      t.point("Corner", corner, Patterns::List(Patterns::Double(), 3, 3), "");
      t.counts("Cells", cells, Patterns::List(Patterns::Integer(1), 3, 3), "");
      t.words("Names", names, Patterns::Anything(), "");
    }
  };

  struct BadSpelling
  {
    double value = 0.01;

    template <class Table>
    void
    entries(Table &t)
    {
      t.number("Value", value, Patterns::Double(0), "", "1e-3");
    }
  };
} // namespace

TEST(ParameterTable, ShortestDecimalSpellsTheDocumentedExamples)
{
  EXPECT_EQ(shortest_decimal(1e-5), "1e-5");
  EXPECT_EQ(shortest_decimal(1e5), "1e5");
  EXPECT_EQ(shortest_decimal(0.005), "0.005");
  EXPECT_EQ(shortest_decimal(30), "30");
  EXPECT_EQ(shortest_decimal(15e-6), "15e-6");
  EXPECT_EQ(shortest_decimal(0.01), "0.01");
}

TEST(ParameterTable, DefaultsAreTheMembersAndEveryKindParsesBack)
{
  ParameterHandler prm;
  declare_entries<Sample>(prm);
  EXPECT_EQ(prm.get("Tolerance"), "0.01");
  EXPECT_EQ(prm.get("Curvature"), "1e-2"); // its spelling
  EXPECT_EQ(prm.get("Count"), "4");
  EXPECT_EQ(prm.get("On"), "true");
  EXPECT_EQ(prm.get("Word"), "full");
  EXPECT_EQ(prm.get("Corner"), "0, 0.5, 1");
  EXPECT_EQ(prm.get("Cells"), "1, 2, 3");
  EXPECT_EQ(prm.get("Names"), "");

  std::istringstream in("set Tolerance = 2e-3\nset Curvature = 0.5\n"
                        "set Count = 7\nset On = false\nset Word = BFGS\n"
                        "set Corner = -1, 2, 3.5\nset Cells = 4, 5, 6\n"
                        "set Names = B_sigma, eps_d_p\n");
  prm.parse_input(in);
  Sample s;
  parse_entries(prm, s);
  EXPECT_EQ(s.tolerance, 2e-3);
  EXPECT_EQ(s.curvature, 0.5);
  EXPECT_EQ(s.count, 7u);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.word, "BFGS");
  EXPECT_EQ(s.corner, dealii::Point<3>(-1, 2, 3.5));
  EXPECT_EQ(s.cells, (std::vector<unsigned int>{4, 5, 6}));
  EXPECT_EQ(s.names, (std::vector<std::string>{"B_sigma", "eps_d_p"}));
}

TEST(ParameterTable, ASpellingThatIsNotTheDefaultIsRefused)
{
  ParameterHandler prm;
  EXPECT_THROW(declare_entries<BadSpelling>(prm), dealii::ExceptionBase);
}
