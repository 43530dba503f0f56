#ifndef femxdem_dem_field_list_h
#define femxdem_dem_field_list_h

/**
 * @file
 * Named field lists of plain structs: a struct S lists its data members
 * once, in its order, as
 *
 *   static constexpr auto fields()
 *   { return std::make_tuple(field("a", &S::a), field("b", &S::b)); }
 *
 * and comparison (fields_equal), the HDF5 image (dem/io/rve_state_hdf5.cc:
 * one dataset per field, named by it) and column lists (field_names) iterate
 * over that list, so a field added to the struct and its list is compared
 * and written everywhere, and one missing from the list is caught by
 * fields_cover (its size check).
 */

#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>

namespace femxdem::dem
{
  /** One data member of S: its name (the HDF5 dataset or column name) and
   *  its pointer. */
  template <class S, class T>
  struct NamedMember
  {
    using type = T;
    const char *name;
    T S::*member;
  };

  template <class S, class T>
  constexpr NamedMember<S, T>
  field(const char *name, T S::*member)
  {
    return {name, member};
  }

  /** Calls f(field) for every field of S, in order. */
  template <class S, class Function>
  constexpr void
  for_each_field(const Function &f)
  {
    std::apply([&](const auto &...x) { (f(x), ...); }, S::fields());
  }

  /** a == b field by field (each with its own operator==). */
  template <class S>
  bool
  fields_equal(const S &a, const S &b)
  {
    return std::apply(
      [&](const auto &...x) {
        return ((a.*(x.member) == b.*(x.member)) && ...);
      },
      S::fields());
  }

  /** The field names of S joined by @p separator. */
  template <class S>
  std::string
  field_names(const char *separator = " ")
  {
    std::string names;
    for_each_field<S>([&](const auto &x) {
      names += (names.empty() ? "" : separator);
      names += x.name;
    });
    return names;
  }

  /** True if the listed fields' sizes add up to sizeof(S): no member is
   *  left out of the list (for structs without padding). */
  template <class S>
  constexpr bool
  fields_cover()
  {
    std::size_t bytes = 0;
    for_each_field<S>([&](const auto &x) {
      bytes += sizeof(typename std::decay_t<decltype(x)>::type);
    });
    return bytes == sizeof(S);
  }
} // namespace femxdem::dem

#endif
