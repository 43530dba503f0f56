#ifndef femxdem_dem_laws_contact_law_h
#define femxdem_dem_laws_contact_law_h

/**
 * @file
 * The registry of contact laws (docs/model.md section 1; dem/README.md,
 * "Adding a contact law"): for ContactParameters::law, the per-pair
 * constants made when a pair enters the neighbour list and their
 * stiffnesses at a given overlap (for the servo, the network tangent and
 * the critical time step). The per-step update of each law is its kernel
 * interaction policy (lanes::LinearSpringInteraction,
 * lanes::HertzMindlinInteraction), chosen by PeriodicRve's feature
 * dispatch.
 */

#include "dem/contact_parameters.h"
#include "dem/laws/bonded_rolling_twisting.h"
#include "dem/laws/hertz_mindlin.h"

namespace femxdem::dem
{
  /** The per-pair constants of @p parameters' law for spheres @p radius_1,
   *  @p radius_2. */
  inline PairStiffness
  pair_constants(const ContactParameters &parameters,
                 const double             radius_1,
                 const double             radius_2)
  {
    switch (parameters.law)
      {
        case ContactLaw::hertz_mindlin:
          return hertz_mindlin_constants(parameters, radius_1, radius_2);
        case ContactLaw::bonded_rolling_twisting:
        default:
          return pair_stiffness(parameters, radius_1, radius_2);
      }
  }

  /** The stiffnesses of per-pair constants @p c of @p law at overlap
   *  @p overlap [m]: @p c itself for a law with constant stiffnesses. */
  inline PairStiffness
  stiffness_at(const ContactLaw     law,
               const PairStiffness &c,
               const double         overlap)
  {
    return law == ContactLaw::hertz_mindlin ?
             hertz_mindlin_stiffness(c, overlap) :
             c;
  }

  /** Whether @p law has cementation bonds. */
  inline bool
  law_has_bonds(const ContactLaw law)
  {
    return law == ContactLaw::bonded_rolling_twisting;
  }
} // namespace femxdem::dem

#endif
