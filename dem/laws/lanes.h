#ifndef femxdem_dem_laws_lanes_h
#define femxdem_dem_laws_lanes_h

/**
 * @file
 * Arithmetic on W contacts at once, one per lane, for the contact-law
 * kernels (docs/model.md section 1, "one source per law"): a law is written
 * once as a template on W and instantiated with W = 1 (plain doubles: the
 * scalar law), W = 2 (SSE2, every x86-64) and W = 4 (AVX2, its own
 * translation unit, chosen at run time). GCC/Clang vector extensions, no
 * intrinsics.
 *
 * Every operation is the same IEEE operation in every width, so the widths
 * agree bitwise by construction: dot products and squared norms are
 * (a0 b0 + a1 b1) + a2 b2, 3x3 matrix times vector is ((r0 v0 + r1 v1) +
 * r2 v2) in rows 0-1 and r0 v0 + (r1 v1 + r2 v2) in row 2 (the order the
 * engine's Eigen code used before the law had one source, kept so that the
 * reference trajectories stay unchanged). No multiply-add is contracted (the
 * AVX2 unit is compiled without FMA). Branches are selects whose untaken
 * side is discarded (x * 1.0 is exact).
 *
 * Plain data only (no Eigen, no non-template inline function): the AVX2
 * translation unit must not emit any inline function that a baseline one
 * also emits, and only W = 4 is instantiated there.
 */

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace femxdem::dem::lanes
{
  /** Widest lane count of any kernel (ContactResults are sized for it). */
  inline constexpr int max_width = 4;

/** Every function of Ops is inlined into its caller: as out-of-line
 *  functions the AVX2 unit would emit copies that baseline code shares by
 *  name (a crash on processors without AVX2; meta.avx_confined), which the
 *  compiler does once a law's kernel grows (meta.law_plugin's third law
 *  made it outline Rotation::rotate_tangential). */
#if defined(__GNUC__)
#  define FEMXDEM_LANES_INLINE [[gnu::always_inline]]
#else
#  define FEMXDEM_LANES_INLINE
#endif

  /** Lane types of width W: values and the masks of their comparisons. */
  template <int W>
  struct LaneTypes;
  /** One lane: plain doubles and bools (the scalar law). */
  template <>
  struct LaneTypes<1>
  {
    using Real = double;
    using Mask = bool;
  };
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

    /** Three lane values: a vector of W contacts. */
    struct Vec
    {
      Real x, y, z;
    };

    FEMXDEM_LANES_INLINE static Real
    broadcast(const double value)
    {
      if constexpr (W == 1)
        return value;
      else
        {
          Real r;
          for (int s = 0; s < W; ++s)
            r[s] = value;
          return r;
        }
    }
    FEMXDEM_LANES_INLINE static Mask
    broadcast_mask(const bool value)
    {
      if constexpr (W == 1)
        return value;
      else
        {
          Mask r;
          for (int s = 0; s < W; ++s)
            r[s] = value ? -1 : 0;
          return r;
        }
    }
    /** Lane @p s of @p r. */
    FEMXDEM_LANES_INLINE static double
    get(const Real &r, const int s)
    {
      if constexpr (W == 1)
        return (void)s, r;
      else
        return r[s];
    }
    FEMXDEM_LANES_INLINE static bool
    get(const Mask &m, const int s)
    {
      if constexpr (W == 1)
        return (void)s, m;
      else
        return m[s] != 0;
    }
    FEMXDEM_LANES_INLINE static void
    set(Mask &m, const int s, const bool value)
    {
      if constexpr (W == 1)
        (void)s, m = value;
      else
        m[s] = value ? -1 : 0;
    }
    FEMXDEM_LANES_INLINE static Mask
    mask_not(const Mask m)
    {
      if constexpr (W == 1)
        return !m;
      else
        return ~m;
    }
    FEMXDEM_LANES_INLINE static Mask
    mask_and(const Mask a, const Mask b)
    {
      if constexpr (W == 1)
        return a && b;
      else
        return a & b;
    }
    FEMXDEM_LANES_INLINE static bool
    any(const Mask m)
    {
      if constexpr (W == 1)
        return m;
      else
        {
          std::int64_t r = 0;
          for (int s = 0; s < W; ++s)
            r |= m[s];
          return r != 0;
        }
    }
    FEMXDEM_LANES_INLINE static Vec
    add(const Vec &a, const Vec &b)
    {
      return {a.x + b.x, a.y + b.y, a.z + b.z};
    }
    FEMXDEM_LANES_INLINE static Vec
    sub(const Vec &a, const Vec &b)
    {
      return {a.x - b.x, a.y - b.y, a.z - b.z};
    }
    FEMXDEM_LANES_INLINE static Vec
    scale(const Real s, const Vec &a)
    {
      return {s * a.x, s * a.y, s * a.z};
    }
    /** (a0 b0 + a1 b1) + a2 b2. */
    FEMXDEM_LANES_INLINE static Real
    dot(const Vec &a, const Vec &b)
    {
      return a.x * b.x + a.y * b.y + a.z * b.z;
    }
    FEMXDEM_LANES_INLINE static Vec
    cross(const Vec &a, const Vec &b)
    {
      return {a.y * b.z - a.z * b.y,
              a.z * b.x - a.x * b.z,
              a.x * b.y - a.y * b.x};
    }
    FEMXDEM_LANES_INLINE static Vec
    select(const Mask m, const Vec &a, const Vec &b)
    {
      return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
    }
    FEMXDEM_LANES_INLINE static Real
    sqrt(const Real a)
    {
      if constexpr (W == 1)
        return std::sqrt(a);
      else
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
    }
    /** |a| (the sign bit cleared, as std::abs). */
    FEMXDEM_LANES_INLINE static Real
    abs(const Real a)
    {
      if constexpr (W == 1)
        return std::abs(a);
      else
        {
          Mask bits;
          std::memcpy(&bits, &a, sizeof bits);
          bits &= INT64_MAX;
          Real r;
          std::memcpy(&r, &bits, sizeof r);
          return r;
        }
    }
    /** std::copysign(magnitude, sign) per lane. */
    FEMXDEM_LANES_INLINE static Real
    copysign(const Real magnitude, const Real sign)
    {
      if constexpr (W == 1)
        return std::copysign(magnitude, sign);
      else
        {
          Mask m, s;
          std::memcpy(&m, &magnitude, sizeof m);
          std::memcpy(&s, &sign, sizeof s);
          m = (m & INT64_MAX) | (s & INT64_MIN);
          Real r;
          std::memcpy(&r, &m, sizeof r);
          return r;
        }
    }
    /** Lanes of a[index[s] * stride + offset]. */
    FEMXDEM_LANES_INLINE static Real
    gather(const double *a,
           const std::size_t (&index)[W],
           const std::size_t stride,
           const std::size_t offset)
    {
      if constexpr (W == 1)
        return a[index[0] * stride + offset];
      else
        {
          Real r;
          for (int s = 0; s < W; ++s)
            r[s] = a[index[s] * stride + offset];
          return r;
        }
    }
    /** Lanes of the three doubles at a[index[s] * stride + offset]. */
    FEMXDEM_LANES_INLINE static Vec
    gather_vec(const double *a,
               const std::size_t (&index)[W],
               const std::size_t stride,
               const std::size_t offset)
    {
      return {gather(a, index, stride, offset),
              gather(a, index, stride, offset + 1),
              gather(a, index, stride, offset + 2)};
    }
    FEMXDEM_LANES_INLINE static void
    scatter(double *a,
            const std::size_t (&index)[W],
            const std::size_t stride,
            const std::size_t offset,
            const Real        v)
    {
      for (int s = 0; s < W; ++s)
        a[index[s] * stride + offset] = get(v, s);
    }
    FEMXDEM_LANES_INLINE static void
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
    /** out[c][s] = component c of lane s. */
    FEMXDEM_LANES_INLINE static void
    store(double (&out)[3][max_width], const Vec &v)
    {
      for (int s = 0; s < W; ++s)
        {
          out[0][s] = get(v.x, s);
          out[1][s] = get(v.y, s);
          out[2][s] = get(v.z, s);
        }
    }

    /** A 3x3 rotation per lane (the contact frame's, docs/model.md 2.6). */
    struct Rotation
    {
      Real r[3][3];

      /** R v (the order of the file comment). */
      FEMXDEM_LANES_INLINE Vec
      apply(const Vec &v) const
      {
        return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
                r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
                r[2][0] * v.x + (r[2][1] * v.y + r[2][2] * v.z)};
      }

      /** Carry a tangential vector with the contact frame (spec K7, 2.6):
       *  R v, then the projection onto the tangent plane of @p normal
       *  (removing round-off drift only: R is orthogonal). */
      FEMXDEM_LANES_INLINE Vec
      rotate_tangential(const Vec &v, const Vec &normal) const
      {
        const Vec  rotated = apply(v);
        const Real d       = dot(rotated, normal);
        return sub(rotated, scale(d, normal));
      }
    };

    /** Cayley rotation R = I + g ([q]x + [q]x^2) (docs/model.md 2.6). */
    FEMXDEM_LANES_INLINE static Rotation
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
} // namespace femxdem::dem::lanes

#endif
