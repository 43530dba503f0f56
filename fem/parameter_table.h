#ifndef femxdem_fem_parameter_table_h
#define femxdem_fem_parameter_table_h

/**
 * @file
 * One table per parameter struct declares, documents and parses its
 * ParameterHandler entries, with the struct's default member values as the
 * only defaults (issue 16, "thin drivers"): femxdem-bvp's sections
 * (fem/parameters.h), the 'dem rve' material (coupling/rve_material_point.h)
 * and femxdem-rve's entries (coupling/rve_element_test.cc). In fem/ so that
 * fem/ and coupling/ share it; it knows only deal.II.
 *
 * A struct lists its entries once, in a member template
 *
 *     template <class Table>
 *     void entries(Table &t)
 *     {
 *       t.number("Maximum strain per step", max_strain_per_step,
 *                Patterns::Double(0), "Largest |D_ij| ... [-]");
 *       t.flag("Elastic prediction", elastic_prediction, "...");
 *       t.choice("Tangent", tangent, {{Tangent::probe, "probe"}, ...}, "...");
 *     }
 *
 * and is declared by `declare_entries<S>(prm)` (the defaults are those of
 * a default-constructed S) and parsed by `parse_entries(prm, s)` (both in the
 * .cc that defines S::entries). A number's default is written as the
 * shortest %g form that reads back to the same double (integers below 1e4 as
 * integers, exponents without '+' or leading zeros, an integer mantissa where
 * that is shorter: 1e-5, 1e5, 0.005, 30, 15e-6), unless the entry gives its
 * spelling (checked to read back to the same double: "1e-2" for 0.01).
 */

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace femxdem::fem
{
  /** @p value as the shortest decimal that reads back to it (see above). */
  inline std::string
  shortest_decimal(const double value)
  {
    AssertThrow(std::isfinite(value),
                dealii::ExcMessage("a parameter default must be finite"));
    if (std::abs(value) < 1e4 && value == std::trunc(value))
      return std::to_string(static_cast<long long>(value));
    char buffer[32];
    for (int digits = 1; digits <= 17; ++digits)
      {
        std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
        if (std::strtod(buffer, nullptr) == value)
          break;
      }
    // 1e+05 -> 1e5, 1e-05 -> 1e-5
    std::string s = buffer;
    const auto  e = s.find('e');
    if (e == std::string::npos)
      return s;
    const int         exponent = std::atoi(s.c_str() + e + 1);
    const std::string mantissa = s.substr(0, e);
    s                          = mantissa + "e" + std::to_string(exponent);
    // 1.5e-5 -> 15e-6 where that is shorter (an integer mantissa)
    const auto dot = mantissa.find('.');
    if (dot != std::string::npos)
      {
        const int   decimals = static_cast<int>(mantissa.size() - dot - 1);
        std::string integer =
          mantissa.substr(0, dot) + mantissa.substr(dot + 1);
        const std::string shorter =
          integer + "e" + std::to_string(exponent - decimals);
        if (shorter.size() < s.size() &&
            std::strtod(shorter.c_str(), nullptr) == value)
          return shorter;
      }
    return s;
  }

  /** An enum entry's values and their names in the .prm. */
  template <class Enum>
  using ChoiceNames = std::vector<std::pair<Enum, const char *>>;

  namespace internal
  {
    /** The texts of @p values, by @p text, joined by ", ". */
    template <class Values, class Text>
    std::string
    joined(const Values &values, const Text &text)
    {
      std::string list;
      for (const auto &v : values)
        list += (list.empty() ? "" : ", ") + text(v);
      return list;
    }

    template <class Enum>
    std::string
    choice_pattern(const ChoiceNames<Enum> &names)
    {
      std::string pattern;
      for (const auto &[value, name] : names)
        pattern += (pattern.empty() ? "" : "|") + std::string(name);
      return pattern;
    }

    template <class Enum>
    const char *
    choice_name(const ChoiceNames<Enum> &names, const Enum value)
    {
      for (const auto &[v, name] : names)
        if (v == value)
          return name;
      AssertThrow(false, dealii::ExcMessage("a choice without a name"));
      return "";
    }

    /** Declares each entry with the value it is given as its default. */
    class Declarer
    {
    public:
      explicit Declarer(dealii::ParameterHandler &prm)
        : prm(prm)
      {}

      /** @p spelling, if given, is how the default is written (checked to
       *  read back to @p value: a spelling, not a second default). */
      void
      number(const char                          *name,
             const double                        &value,
             const dealii::Patterns::PatternBase &pattern,
             const char                          *doc,
             const char                          *spelling = nullptr)
      {
        AssertThrow(spelling == nullptr ||
                      std::strtod(spelling, nullptr) == value,
                    dealii::ExcMessage(std::string(name) + ": the default is " +
                                       shortest_decimal(value) + ", not " +
                                       (spelling ? spelling : "")));
        prm.declare_entry(name,
                          spelling ? std::string(spelling) :
                                     shortest_decimal(value),
                          pattern,
                          doc);
      }

      template <class Integer>
      void
      count(const char                          *name,
            const Integer                       &value,
            const dealii::Patterns::PatternBase &pattern,
            const char                          *doc)
      {
        prm.declare_entry(name, std::to_string(value), pattern, doc);
      }

      /** A comma-separated list of numbers. */
      void
      numbers(const char                          *name,
              const std::vector<double>           &values,
              const dealii::Patterns::PatternBase &pattern,
              const char                          *doc)
      {
        prm.declare_entry(name, joined(values, shortest_decimal), pattern, doc);
      }

      void
      flag(const char *name, const bool &value, const char *doc)
      {
        prm.declare_entry(name,
                          value ? "true" : "false",
                          dealii::Patterns::Bool(),
                          doc);
      }

      /** A bool written as one of two words (@p if_false, @p if_true). */
      void
      flag_choice(const char *name,
                  const bool &value,
                  const char *if_false,
                  const char *if_true,
                  const char *doc)
      {
        prm.declare_entry(name,
                          value ? if_true : if_false,
                          dealii::Patterns::Selection(std::string(if_false) +
                                                      "|" + if_true),
                          doc);
      }

      template <class Enum>
      void
      choice(const char              *name,
             const Enum              &value,
             const ChoiceNames<Enum> &names,
             const char              *doc)
      {
        prm.declare_entry(name,
                          choice_name(names, value),
                          dealii::Patterns::Selection(choice_pattern(names)),
                          doc);
      }

      /** A point, as "x, y, z". */
      template <int dim>
      void
      point(const char                          *name,
            const dealii::Point<dim>            &value,
            const dealii::Patterns::PatternBase &pattern,
            const char                          *doc)
      {
        std::vector<double> coordinates(dim);
        for (unsigned int d = 0; d < dim; ++d)
          coordinates[d] = value[d];
        prm.declare_entry(name,
                          joined(coordinates, shortest_decimal),
                          pattern,
                          doc);
      }

      /** A comma-separated list of counts. */
      void
      counts(const char                          *name,
             const std::vector<unsigned int>     &values,
             const dealii::Patterns::PatternBase &pattern,
             const char                          *doc)
      {
        prm.declare_entry(name,
                          joined(values,
                                 [](const unsigned int v) {
                                   return std::to_string(v);
                                 }),
                          pattern,
                          doc);
      }

      /** A string (a word of a Selection, a path, an expression). */
      void
      text(const char                          *name,
           const std::string                   &value,
           const dealii::Patterns::PatternBase &pattern,
           const char                          *doc)
      {
        prm.declare_entry(name, value, pattern, doc);
      }

      /** A comma-separated list of words. */
      void
      words(const char                          *name,
            const std::vector<std::string>      &values,
            const dealii::Patterns::PatternBase &pattern,
            const char                          *doc)
      {
        prm.declare_entry(name,
                          joined(values,
                                 [](const std::string &v) { return v; }),
                          pattern,
                          doc);
      }

    private:
      dealii::ParameterHandler &prm;
    };

    /** Reads each entry into the given member. */
    class Parser
    {
    public:
      explicit Parser(dealii::ParameterHandler &prm)
        : prm(prm)
      {}

      void
      number(const char *name,
             double     &value,
             const dealii::Patterns::PatternBase &,
             const char *,
             const char * = nullptr)
      {
        value = prm.get_double(name);
      }

      template <class Integer>
      void
      count(const char *name,
            Integer    &value,
            const dealii::Patterns::PatternBase &,
            const char *)
      {
        value = static_cast<Integer>(prm.get_integer(name));
      }

      void
      numbers(const char          *name,
              std::vector<double> &values,
              const dealii::Patterns::PatternBase &,
              const char *)
      {
        values.clear();
        for (const std::string &v :
             dealii::Utilities::split_string_list(prm.get(name)))
          values.push_back(dealii::Utilities::string_to_double(v));
      }

      void
      flag(const char *name, bool &value, const char *)
      {
        value = prm.get_bool(name);
      }

      void
      flag_choice(const char *name,
                  bool       &value,
                  const char *,
                  const char *if_true,
                  const char *)
      {
        value = prm.get(name) == if_true;
      }

      template <class Enum>
      void
      choice(const char              *name,
             Enum                    &value,
             const ChoiceNames<Enum> &names,
             const char *)
      {
        const std::string given = prm.get(name);
        for (const auto &[v, n] : names)
          if (given == n)
            {
              value = v;
              return;
            }
        // Unreachable through a ParameterHandler (its Selection pattern
        // refuses the value first), kept for a table used without one.
        AssertThrow(false,
                    dealii::ExcMessage(std::string(name) + " = '" + given +
                                       "' is not one of " +
                                       choice_pattern(names)));
      }

      template <int dim>
      void
      point(const char         *name,
            dealii::Point<dim> &value,
            const dealii::Patterns::PatternBase &,
            const char *)
      {
        const std::vector<double> v = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get(name)));
        AssertThrow(v.size() == dim,
                    dealii::ExcMessage(std::string(name) + ": expected " +
                                       std::to_string(dim) + " numbers"));
        for (unsigned int d = 0; d < dim; ++d)
          value[d] = v[d];
      }

      void
      counts(const char                *name,
             std::vector<unsigned int> &values,
             const dealii::Patterns::PatternBase &,
             const char *)
      {
        values.clear();
        for (const int v : dealii::Utilities::string_to_int(
               dealii::Utilities::split_string_list(prm.get(name))))
          values.push_back(static_cast<unsigned int>(v));
      }

      void
      text(const char  *name,
           std::string &value,
           const dealii::Patterns::PatternBase &,
           const char *)
      {
        value = prm.get(name);
      }

      void
      words(const char               *name,
            std::vector<std::string> &values,
            const dealii::Patterns::PatternBase &,
            const char *)
      {
        values = dealii::Utilities::split_string_list(prm.get(name));
      }

    private:
      dealii::ParameterHandler &prm;
    };
  } // namespace internal

  /** Declare the entries that @p entries (a callable (table, Struct &))
   *  lists, with a default-constructed Struct's members as defaults; for
   *  structs that cannot hold the table themselves (those of dem/). */
  template <class Struct, class Entries>
  void
  declare_entries(dealii::ParameterHandler &prm, const Entries &entries)
  {
    Struct             defaults;
    internal::Declarer declarer(prm);
    entries(declarer, defaults);
  }

  /** Parse the entries that @p entries lists into @p s. */
  template <class Struct, class Entries>
  void
  parse_entries(dealii::ParameterHandler &prm,
                Struct                   &s,
                const Entries            &entries)
  {
    internal::Parser parser(prm);
    entries(parser, s);
  }

  /** Declare the entries of @p Struct (its member template entries()),
   *  its default members as defaults. */
  template <class Struct>
  void
  declare_entries(dealii::ParameterHandler &prm)
  {
    declare_entries<Struct>(prm,
                            [](auto &table, Struct &s) { s.entries(table); });
  }

  /** Parse the entries of @p s (declared by declare_entries<Struct>). */
  template <class Struct>
  void
  parse_entries(dealii::ParameterHandler &prm, Struct &s)
  {
    parse_entries(prm, s, [](auto &table, Struct &t) { t.entries(table); });
  }

  /** declare_entries<Struct> inside the subsection @p section. */
  template <class Struct>
  void
  declare_section(dealii::ParameterHandler &prm, const std::string &section)
  {
    prm.enter_subsection(section);
    declare_entries<Struct>(prm);
    prm.leave_subsection();
  }

  /** parse_entries of @p s inside the subsection @p section. */
  template <class Struct>
  void
  parse_section(dealii::ParameterHandler &prm,
                const std::string        &section,
                Struct                   &s)
  {
    prm.enter_subsection(section);
    parse_entries(prm, s);
    prm.leave_subsection();
  }
} // namespace femxdem::fem

#endif
