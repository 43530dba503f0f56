#ifndef femxdem_dem_laws_contact_law_h
#define femxdem_dem_laws_contact_law_h

/**
 * @file
 * What the engine asks of ContactParameters::law, generated from the
 * registry (law_list.h: ContactLawKernels and each law's LawTraits;
 * docs/model.md section 1; dem/README.md, "Adding a contact law"): the
 * per-pair constants made when a pair enters the neighbour list, their
 * stiffnesses at a given overlap (for the servo, the network tangent and
 * the critical time step), and whether the law has bonds or energy terms.
 * The per-step update of each law is its kernel interaction policy, chosen
 * by PeriodicRve's feature dispatch.
 */

#include "dem/contact_parameters.h"
#include "dem/laws/law_list.h"
#include "dem/laws/law_traits.h"

namespace femxdem::dem
{
  namespace internal
  {
    /** A law of the registry: its interaction policy and its traits. */
    template <class Interaction>
    struct Law
    {
      using kernel = Interaction;
      using traits = LawTraits<Interaction>;
    };

    /** Call @p f with Law<policy> for each law of @p list, in order. */
    template <class Function, class... Interactions>
    void
    for_each_law(InteractionList<Interactions...>, const Function &f)
    {
      (f(Law<Interactions>()), ...);
    }

    /** Whether every law's id is its place in the list. */
    template <class... Interactions>
    constexpr bool
    ids_in_order(InteractionList<Interactions...>)
    {
      int  index = 0;
      bool ok    = true;
      ((ok = ok && static_cast<int>(LawTraits<Interactions>::id) == index++),
       ...);
      return ok;
    }
    static_assert(ids_in_order(ContactLawKernels()),
                  "ContactLawKernels must list the laws in the order of "
                  "the enum ContactLaw");

    /** @p call(Law<policy>()) for the law @p law. */
    template <class Result, class Call>
    Result
    dispatch(const ContactLaw law, const Call &call)
    {
      Result result{};
      for_each_law(ContactLawKernels(), [&](auto l) {
        if (decltype(l)::traits::id == law)
          result = call(l);
      });
      return result;
    }
  } // namespace internal

  /** The per-pair constants of @p parameters' law for spheres @p radius_1,
   *  @p radius_2. */
  inline PairStiffness
  pair_constants(const ContactParameters &parameters,
                 const double             radius_1,
                 const double             radius_2)
  {
    return internal::dispatch<PairStiffness>(parameters.law, [&](auto l) {
      return decltype(l)::traits::constants(parameters, radius_1, radius_2);
    });
  }

  /** The stiffnesses of per-pair constants @p c of @p law at overlap
   *  @p overlap [m]: @p c itself for a law with constant stiffnesses. */
  inline PairStiffness
  stiffness_at(const ContactLaw     law,
               const PairStiffness &c,
               const double         overlap)
  {
    return internal::dispatch<PairStiffness>(law, [&](auto l) {
      return decltype(l)::traits::at_overlap(c, overlap);
    });
  }

  /** Whether @p law's stiffnesses depend on the overlap (stiffness_at()
   *  returns other values than the constants). */
  inline bool
  law_overlap_dependent(const ContactLaw law)
  {
    return internal::dispatch<bool>(law, [](auto l) {
      return decltype(l)::kernel::overlap_dependent;
    });
  }

  /** Whether @p law has cementation bonds. */
  inline bool
  law_has_bonds(const ContactLaw law)
  {
    return internal::dispatch<bool>(law, [](auto l) {
      return decltype(l)::kernel::has_bonds;
    });
  }

  /** The law's name (its .prm and HDF5 name). */
  inline std::string
  law_name(const ContactLaw law)
  {
    return internal::dispatch<std::string>(law, [](auto l) {
      return std::string(decltype(l)::traits::name);
    });
  }

  /** The number of values of @p law's own per-pair history
   *  (lanes::LawHistorySize: 0 for a law that keeps only the sliders'). */
  inline std::size_t
  law_history_size(const ContactLaw law)
  {
    return internal::dispatch<std::size_t>(law, [](auto l) {
      return lanes::LawHistorySize<typename decltype(l)::kernel>::value;
    });
  }

  /** The name of value @p f (< law_history_size()) of @p law's own per-pair
   *  history (its HDF5 name). */
  inline std::string
  law_history_name(const ContactLaw law, const std::size_t f)
  {
    return internal::dispatch<std::string>(law, [f](auto l) {
      using Kernel = typename decltype(l)::kernel;
      if constexpr (lanes::LawHistorySize<Kernel>::value == 0)
        return std::string();
      else
        return std::string(Kernel::law_history_names[f]);
    });
  }

  /** The names of @p law's own per-pair history, joined by spaces (the
   *  HDF5 attribute law_history_columns; empty for a law without one). */
  inline std::string
  law_history_columns(const ContactLaw law)
  {
    std::string names;
    for (std::size_t f = 0; f < law_history_size(law); ++f)
      names += (f > 0 ? " " : "") + law_history_name(law, f);
    return names;
  }

  /** Whether @p law's kernel computes the energy terms
   *  (docs/energy_balance.md). */
  inline bool
  law_tracks_energy(const ContactLaw law)
  {
    return internal::dispatch<bool>(law, [](auto l) {
      return decltype(l)::traits::tracks_energy;
    });
  }
} // namespace femxdem::dem

#endif
