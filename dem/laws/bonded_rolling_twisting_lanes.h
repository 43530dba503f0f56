#ifndef femxdem_dem_laws_bonded_rolling_twisting_lanes_h
#define femxdem_dem_laws_bonded_rolling_twisting_lanes_h

/**
 * @file
 * The contact law of bonded_rolling_twisting.h (He, Li & Rui 2024, eqs. 1-16;
 * spec K1-K7, P1-P9, V1-V4, B10, F6, C1-C5) on W contacts at once, one per
 * lane of a W-double SIMD vector (GCC/Clang vector extensions, no
 * intrinsics): W = 2 is SSE2 (every x86-64), W = 4 is AVX2, compiled in its
 * own translation unit (contact_lanes_avx2.cc) and chosen at run time when
 * the processor has AVX2.
 *
 * It is the SAME law, not an approximation: every lane performs exactly the
 * IEEE operations of compute_contact_kinematics() followed by
 * BondedRollingTwistingLaw<Features>::compute(), in the same order. Eigen's
 * orders are kept: dot products and squared norms (a0 b0 + a1 b1) + a2 b2;
 * 3x3 matrix times vector, rows 0-1 ((r0 v0 + r1 v1) + r2 v2) and row 2
 * r0 v0 + (r1 v1 + r2 v2). No multiply-add is contracted (the AVX2 unit is
 * compiled without FMA). Branches become selects whose untaken side is
 * discarded (x * 1.0 is exact); the transcendental part of the bond
 * criterion is evaluated per lane, out of line, only where the cheap bound
 * cannot exclude failure. The test
 * PeriodicRve.ContactLanesMatchScalarLawBitwise asserts bitwise equality of
 * whole RVE states for every compiled kernel (bonds, rolling, van der Waals
 * on/off), and the sample-generation regression references (chaotic
 * trajectories) are unchanged.
 *
 * This header and contact_parameters.h hold plain data only (no Eigen, no
 * inline functions outside this file's templates): the AVX2 translation unit
 * must not emit any inline function that a baseline one also emits. The
 * memory layouts it reads (PairStiffness: 5 doubles; ParticleContactHistory:
 * 7; BondProperties: 12; BondHistory: 8; Eigen::Vector3d: 3) are checked by
 * static_asserts in rve.cc.
 *
 * Units and sign conventions are those of bonded_rolling_twisting.h (SI;
 * F_n > 0 repulsive; vectors act on particle 2).
 */

#include "dem/contact_parameters.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace femxdem::dem::lanes
{
  /** Widest lane count of any kernel (ContactResults are sized for it). */
  inline constexpr int max_width = 4;

  /**
   * One block of compute_forces' pass 2: its scratch (per block position
   * l), the pairs and bonds, and the particles, as plain arrays.
   */
  struct BlockView
  {
    // Block scratch of pass 1, indexed by the block position l.
    const double *bx, *by, *bz;     ///< branch [m]
    const double *squared_distance; ///< |branch|^2 [m^2]
    /** Normal [-]: written by the kernel (the caller reads it back). */
    double              *nx, *ny, *nz;
    const std::uint32_t *near;       ///< block positions of the near pairs
    std::size_t          first_pair; ///< pair index of block position 0
    // Pairs (indexed by pair k) and bonds (by bond b).
    const std::uint64_t *keys;      ///< pair_key(i, j)
    const std::int32_t  *bond;      ///< bond of the pair or -1
    const double        *stiffness; ///< 5 per pair (PairStiffness)
    double              *history;   ///< 7 per pair (ParticleContactHistory)
    const double        *bond_properties; ///< 12 per bond (BondProperties)
    double              *bond_history;    ///< 8 per bond (BondHistory)
    const double *old_normal; ///< 3 per pair: the previous step's normal [-]
    // Particles.
    const double *velocity;         ///< 3 per particle [m/s]
    const double *angular_velocity; ///< 3 per particle [rad/s]
    const double *radius;           ///< [m]
    // Cell and step.
    const double *velocity_gradient; ///< L, 9, column-major [1/s]
    double        dt;                ///< [s]
  };

  /** What finishing a contact needs, per contact of a group. */
  struct ContactResults
  {
    double       force[3][max_width];    ///< total force on particle 2 [N]
    double       torque_2[3][max_width]; ///< lever_2 x force + moment [N m]
    double       torque_1[3][max_width]; ///< lever_1 x force + moment [N m]
    double       force_norm[max_width];  ///< |force| (Eigen's norm()) [N]
    std::int64_t touching[max_width];    ///< overlap >= 0
    std::int64_t broken[max_width];      ///< bonded and failed this step
  };

  /** f (ln 1/f)^{3/5} of the Shen envelope (bond_envelope_shape()), out of
   *  line so that no SIMD translation unit compiles it. */
  double
  envelope_shape(double normalized_normal_force);

  /** SIMD vector types of W doubles and of their comparison masks. */
  template <int W>
  struct LaneTypes;
  template <>
  struct LaneTypes<2>
  {
    typedef double       Real __attribute__((vector_size(16)));
    typedef std::int64_t Mask __attribute__((vector_size(16)));
  };
  template <>
  struct LaneTypes<4>
  {
    typedef double       Real __attribute__((vector_size(32)));
    typedef std::int64_t Mask __attribute__((vector_size(32)));
  };

  /** Lane arithmetic of width W. */
  template <int W>
  struct Ops
  {
    using Real = typename LaneTypes<W>::Real;
    using Mask = typename LaneTypes<W>::Mask;

    struct Vec
    {
      Real x, y, z;
    };

    static Real
    broadcast(const double value)
    {
      Real r;
      for (int s = 0; s < W; ++s)
        r[s] = value;
      return r;
    }
    static Mask
    broadcast_mask(const std::int64_t value)
    {
      Mask r;
      for (int s = 0; s < W; ++s)
        r[s] = value;
      return r;
    }
    static Vec
    add(const Vec &a, const Vec &b)
    {
      return {a.x + b.x, a.y + b.y, a.z + b.z};
    }
    static Vec
    sub(const Vec &a, const Vec &b)
    {
      return {a.x - b.x, a.y - b.y, a.z - b.z};
    }
    static Vec
    scale(const Real s, const Vec &a)
    {
      return {s * a.x, s * a.y, s * a.z};
    }
    /** Eigen's order: (a0 b0 + a1 b1) + a2 b2. */
    static Real
    dot(const Vec &a, const Vec &b)
    {
      return a.x * b.x + a.y * b.y + a.z * b.z;
    }
    static Vec
    cross(const Vec &a, const Vec &b)
    {
      return {a.y * b.z - a.z * b.y,
              a.z * b.x - a.x * b.z,
              a.x * b.y - a.y * b.x};
    }
    static Vec
    select(const Mask m, const Vec &a, const Vec &b)
    {
      return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
    }
    static Real
    sqrt(const Real a)
    {
#if defined(__AVX__) && defined(__GNUC__) && !defined(__clang__)
      if constexpr (W == 4)
        return __builtin_ia32_sqrtpd256(a);
      else
#endif
#if defined(__SSE2__) && defined(__GNUC__) && !defined(__clang__)
        if constexpr (W == 2)
        return __builtin_ia32_sqrtpd(a);
      else
#endif
        {
          Real r;
          for (int s = 0; s < W; ++s)
            r[s] = std::sqrt(a[s]);
          return r;
        }
    }
    static bool
    any(const Mask m)
    {
      std::int64_t r = 0;
      for (int s = 0; s < W; ++s)
        r |= m[s];
      return r != 0;
    }
    static Real
    abs(const Real a)
    {
      Mask bits;
      std::memcpy(&bits, &a, sizeof bits);
      bits &= broadcast_mask(INT64_MAX);
      Real r;
      std::memcpy(&r, &bits, sizeof r);
      return r;
    }
    /** std::copysign(magnitude, sign) per lane. */
    static Real
    copysign(const Real magnitude, const Real sign)
    {
      Mask m, s;
      std::memcpy(&m, &magnitude, sizeof m);
      std::memcpy(&s, &sign, sizeof s);
      m = (m & broadcast_mask(INT64_MAX)) | (s & broadcast_mask(INT64_MIN));
      Real r;
      std::memcpy(&r, &m, sizeof r);
      return r;
    }
    /** Lanes of a[index[s] * stride + offset]. */
    static Real
    gather(const double *a,
           const std::size_t (&index)[W],
           const std::size_t stride,
           const std::size_t offset)
    {
      Real r;
      for (int s = 0; s < W; ++s)
        r[s] = a[index[s] * stride + offset];
      return r;
    }
    static Vec
    gather_vec(const double *a,
               const std::size_t (&index)[W],
               const std::size_t stride,
               const std::size_t offset)
    {
      return {gather(a, index, stride, offset),
              gather(a, index, stride, offset + 1),
              gather(a, index, stride, offset + 2)};
    }
    static void
    scatter(double *a,
            const std::size_t (&index)[W],
            const std::size_t stride,
            const std::size_t offset,
            const Real        v)
    {
      for (int s = 0; s < W; ++s)
        a[index[s] * stride + offset] = v[s];
    }
    static void
    scatter_vec(double *a,
                const std::size_t (&index)[W],
                const std::size_t stride,
                const std::size_t offset,
                const Vec        &v)
    {
      scatter(a, index, stride, offset, v.x);
      scatter(a, index, stride, offset + 1, v.y);
      scatter(a, index, stride, offset + 2, v.z);
    }
    static void
    store(double (&out)[3][max_width], const Vec &v)
    {
      for (int s = 0; s < W; ++s)
        {
          out[0][s] = v.x[s];
          out[1][s] = v.y[s];
          out[2][s] = v.z[s];
        }
    }

    /** Cayley frame rotation (cayley_rotation()) of W contacts. */
    struct Rotation
    {
      Real r[3][3];

      /** rotate_tangential(): R v, then the projection onto the tangent
       * plane of @p normal (Eigen's orders, see the file comment). */
      Vec
      rotate_tangential(const Vec &v, const Vec &normal) const
      {
        Vec        rotated{r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
                    r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
                    r[2][0] * v.x + (r[2][1] * v.y + r[2][2] * v.z)};
        const Real d = dot(rotated, normal);
        return sub(rotated, scale(d, normal));
      }
    };

    static Rotation
    cayley_rotation(const Vec &q, const Real g)
    {
      const Real one = broadcast(1.);
      const Real s   = dot(q, q);
      Rotation   rot;
      rot.r[0][0] = one + g * (q.x * q.x - s);
      rot.r[0][1] = g * (q.x * q.y - q.z);
      rot.r[0][2] = g * (q.x * q.z + q.y);
      rot.r[1][0] = g * (q.y * q.x + q.z);
      rot.r[1][1] = one + g * (q.y * q.y - s);
      rot.r[1][2] = g * (q.y * q.z - q.x);
      rot.r[2][0] = g * (q.z * q.x - q.y);
      rot.r[2][1] = g * (q.z * q.y + q.x);
      rot.r[2][2] = one + g * (q.z * q.z - s);
      return rot;
    }
  };

  /**
   * Contacts near[t], ..., near[t + W - 1] of block @p v: kinematics and law,
   * new particle and (intact) bond histories written to the pair and bond
   * arrays, force and torque contributions to @p results. The caller
   * finishes each contact in order (bond removal, particle sums).
   */
  template <int W, bool Bonds, bool Rolling, bool Adhesion>
  void
  compute_group(const ContactParameters &parameters,
                const BlockView         &v,
                const std::size_t        t,
                ContactResults          &results) noexcept
  {
    using O    = Ops<W>;
    using Real = typename O::Real;
    using Mask = typename O::Mask;
    using Vec  = typename O::Vec;
    std::size_t l[W], k[W], i[W], j[W], b[W];
    Mask        bonded;
    for (int s = 0; s < W; ++s)
      {
        l[s]                    = v.near[t + s];
        k[s]                    = v.first_pair + l[s];
        const std::uint64_t key = v.keys[k[s]];
        i[s]                    = std::size_t(key >> 32);
        j[s]                    = std::size_t(key & 0xffffffffu);
        const std::int32_t bs   = Bonds ? v.bond[k[s]] : -1;
        bonded[s]               = bs >= 0 ? -1 : 0;
        b[s]                    = bs >= 0 ? std::size_t(bs) : 0;
      }
    const Real zero = O::broadcast(0.);
    const Real one  = O::broadcast(1.);
    const Real dt   = O::broadcast(v.dt);
    const Vec  branch{O::gather(v.bx, l, 1, 0),
                     O::gather(v.by, l, 1, 0),
                     O::gather(v.bz, l, 1, 0)};
    // Distance and normal (spec K1-K2): |b| = sqrt(|b|^2), n = b / |b|.
    const Real distance = O::sqrt(O::gather(v.squared_distance, l, 1, 0));
    const Vec  n{branch.x / distance, branch.y / distance, branch.z / distance};
    for (int s = 0; s < W; ++s)
      {
        v.nx[l[s]] = n.x[s];
        v.ny[l[s]] = n.y[s];
        v.nz[l[s]] = n.z[s];
      }
    const Real radius_1 = O::gather(v.radius, i, 1, 0);
    const Real radius_2 = O::gather(v.radius, j, 1, 0);
    // v2 - v1 + L branch, in Eigen's order.
    const double *L  = v.velocity_gradient; // column-major
    const Vec     dv = O::sub(O::gather_vec(v.velocity, j, 3, 0),
                          O::gather_vec(v.velocity, i, 3, 0));
    const Vec     relative_velocity{
      dv.x + (L[0] * branch.x + L[3] * branch.y + L[6] * branch.z),
      dv.y + (L[1] * branch.x + L[4] * branch.y + L[7] * branch.z),
      dv.z + (L[2] * branch.x + (L[5] * branch.y + L[8] * branch.z))};
    const Vec w1 = O::gather_vec(v.angular_velocity, i, 3, 0);
    const Vec w2 = O::gather_vec(v.angular_velocity, j, 3, 0);

    // Kinematics (compute_contact_kinematics(), spec K1-K7).
    const Real overlap = radius_1 + radius_2 - distance;
    const Vec  lever_1 = O::scale(radius_1 - O::broadcast(0.5) * overlap, n);
    const Vec  lever_2 = O::sub(lever_1, branch);
    const Vec  contact_velocity =
      O::sub(O::add(relative_velocity, O::cross(w2, lever_2)),
             O::cross(w1, lever_1));
    const Vec  increment        = O::scale(dt, contact_velocity);
    const Real normal_increment = O::dot(increment, n);
    const Vec  shear_increment =
      O::sub(increment, O::scale(normal_increment, n));
    const Vec  rotation           = O::scale(dt, O::sub(w2, w1));
    const Real twisting_increment = O::dot(rotation, n);
    const Vec  rolling_increment =
      O::sub(rotation, O::scale(twisting_increment, n));
    // Frame rotation (frame_rotation_half_vector(), cayley_factor(), spec
    // 2.6): q = 1/2 (n_old x n + twist n), twist = 1/2 dt (w1 + w2) . n,
    // g = 2 / (1 + |q|^2).
    const Real twist = O::broadcast(0.5 * v.dt) * O::dot(O::add(w1, w2), n);
    const Vec  q =
      O::scale(O::broadcast(0.5),
               O::add(O::cross(O::gather_vec(v.old_normal, k, 3, 0), n),
                      O::scale(twist, n)));
    const typename O::Rotation frame =
      O::cayley_rotation(q, O::broadcast(2.) / (one + O::dot(q, q)));

    // Particle interaction (ParticleInteractionLaw, eqs. 1-4), kept only
    // where the spheres touch.
    const Mask touching   = overlap >= zero;
    const Real k_normal   = O::gather(v.stiffness, k, 5, 0);
    const Real limit_base = k_normal * overlap;
    const Real normal_force =
      Adhesion ? limit_base - O::broadcast(parameters.van_der_waals_force) :
                 limit_base;
    Vec shear =
      O::sub(frame.rotate_tangential(O::gather_vec(v.history, k, 7, 0), n),
             O::scale(O::gather(v.stiffness, k, 5, 1), shear_increment));
    {
      const Real limit =
        O::broadcast(parameters.friction_coefficient) * limit_base;
      const Real m2 = O::dot(shear, shear);
      shear = O::scale(m2 > limit * limit ? limit / O::sqrt(m2) : one, shear);
    }
    const Vec vzero{zero, zero, zero};
    Vec       rolling  = vzero;
    Real      twisting = zero;
    Vec       moment   = vzero;
    if constexpr (Rolling)
      {
        const Real contact_radius = O::gather(v.stiffness, k, 5, 4);
        rolling =
          O::sub(frame.rotate_tangential(O::gather_vec(v.history, k, 7, 3), n),
                 O::scale(O::gather(v.stiffness, k, 5, 2), rolling_increment));
        const Real rolling_limit =
          O::broadcast(0.25 * parameters.crushing_parameter) * contact_radius *
          limit_base;
        const Real m2 = O::dot(rolling, rolling);
        rolling       = O::scale(m2 > rolling_limit * rolling_limit ?
                             rolling_limit / O::sqrt(m2) :
                             one,
                           rolling);
        twisting = O::gather(v.history, k, 7, 6) -
                   O::gather(v.stiffness, k, 5, 3) * twisting_increment;
        const Real twisting_limit =
          O::broadcast(0.65 * parameters.friction_coefficient) *
          contact_radius * limit_base;
        twisting = O::abs(twisting) > twisting_limit ?
                     O::copysign(twisting_limit, twisting) :
                     twisting;
        moment   = O::add(rolling, O::scale(twisting, n));
      }
    shear    = O::select(touching, shear, vzero);
    rolling  = O::select(touching, rolling, vzero);
    twisting = touching ? twisting : zero;
    O::scatter_vec(v.history, k, 7, 0, shear);
    O::scatter_vec(v.history, k, 7, 3, rolling);
    O::scatter(v.history, k, 7, 6, twisting);
    Real total_normal = touching ? normal_force : zero;
    Vec  total_shear  = shear;
    Vec  total_moment = O::select(touching, moment, vzero);

    // Bond in parallel (CementationBondLaw, eqs. 7-16), where there is one.
    Mask broken = O::broadcast_mask(0);
    if constexpr (Bonds)
      if (O::any(bonded))
        {
          const double *bp = v.bond_properties;
          const double *bh = v.bond_history;
          const Real    fn =
            O::gather(bh, b, 8, 0) - O::gather(bp, b, 12, 0) * normal_increment;
          const Vec fs =
            O::sub(frame.rotate_tangential(O::gather_vec(bh, b, 8, 1), n),
                   O::scale(O::gather(bp, b, 12, 1), shear_increment));
          const Vec mr =
            O::sub(frame.rotate_tangential(O::gather_vec(bh, b, 8, 4), n),
                   O::scale(O::gather(bp, b, 12, 2), rolling_increment));
          const Real mt = O::gather(bh, b, 8, 7) -
                          O::gather(bp, b, 12, 3) * twisting_increment;
          // CementationBondLaw::fails(): tensile capacity [7], inverse
          // capacity range [8], shear/rolling/twisting factors [9..11].
          const Real f_n =
            (fn + O::gather(bp, b, 12, 7)) * O::gather(bp, b, 12, 8);
          const Mask in_range = (f_n > zero) & (f_n < one);
          const Real load     = O::dot(fs, fs) * O::gather(bp, b, 12, 9) +
                            O::dot(mr, mr) * O::gather(bp, b, 12, 10) +
                            mt * mt * O::gather(bp, b, 12, 11);
          const Real lower = f_n * (one - f_n);
          Mask       fails = ~in_range;
          const Mask doubt = in_range & (load >= lower * lower) & bonded;
          if (O::any(doubt))
            for (int s = 0; s < W; ++s)
              if (doubt[s])
                {
                  const double g = envelope_shape(f_n[s]);
                  fails[s]       = load[s] >= g * g ? -1 : 0;
                }
          broken            = fails & bonded;
          const Mask intact = ~fails & bonded;
          const Real new_fn = intact ? fn : zero;
          const Vec  new_fs = O::select(intact, fs, vzero);
          const Vec  new_mr = O::select(intact, mr, vzero);
          const Real new_mt = intact ? mt : zero;
          for (int s = 0; s < W; ++s)
            if (intact[s])
              {
                double *h = v.bond_history + 8 * b[s];
                h[0]      = new_fn[s];
                h[1]      = new_fs.x[s];
                h[2]      = new_fs.y[s];
                h[3]      = new_fs.z[s];
                h[4]      = new_mr.x[s];
                h[5]      = new_mr.y[s];
                h[6]      = new_mr.z[s];
                h[7]      = new_mt[s];
              }
          total_normal += new_fn;
          total_shear = O::add(total_shear, new_fs);
          total_moment =
            O::add(total_moment, O::add(new_mr, O::scale(new_mt, n)));
        }

    const Vec force = O::add(O::scale(total_normal, n), total_shear);
    O::store(results.force, force);
    const Real force_norm = O::sqrt(O::dot(force, force));
    O::store(results.torque_2, O::add(O::cross(lever_2, force), total_moment));
    O::store(results.torque_1, O::add(O::cross(lever_1, force), total_moment));
    for (int s = 0; s < W; ++s)
      {
        results.force_norm[s] = force_norm[s];
        results.touching[s]   = touching[s];
        results.broken[s]     = broken[s];
      }
  }

  /** compute_group<4, ...> compiled for AVX2 (contact_lanes_avx2.cc);
   *  call only where avx2_available(). */
  template <bool Bonds, bool Rolling, bool Adhesion>
  void
  compute_group_avx2(const ContactParameters &parameters,
                     const BlockView         &v,
                     std::size_t              t,
                     ContactResults          &results) noexcept;

  /** Whether this build has the AVX2 kernel and the processor runs it. */
  bool
  avx2_available();
} // namespace femxdem::dem::lanes

#endif
