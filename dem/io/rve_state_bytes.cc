#include "dem/io/rve_state_bytes.h"

#include "dem/assert.h"

#include <cstring>
#include <type_traits>

namespace femxdem::dem
{
  namespace
  {
    /** Version 03 adds the energy accounts, field by field; 01 images
     *  (without them) are still read, with empty accounts. (02, the
     *  accounts as a raw struct with its padding, existed for one day of
     *  development and is refused.) Version 04 is 03 with the law's own
     *  pair history (PairList::law_history) after it, written only for a
     *  state that has one, so that the image of every other state stays
     *  03, byte for byte. */
    constexpr char magic[8]    = {'F', 'X', 'D', 'R', 'V', 'E', '0', '3'};
    constexpr char magic_04[8] = {'F', 'X', 'D', 'R', 'V', 'E', '0', '4'};
    constexpr char magic_01[8] = {'F', 'X', 'D', 'R', 'V', 'E', '0', '1'};

    template <class T>
    void
    put(std::vector<char> &b, const T &value)
    {
      static_assert(std::is_trivially_destructible_v<T>,
                    "owns memory: cannot be copied raw");
      const char *p = reinterpret_cast<const char *>(&value);
      b.insert(b.end(), p, p + sizeof(T));
    }

    template <class T>
    void
    put(std::vector<char> &b, const std::vector<T> &v)
    {
      static_assert(std::is_trivially_destructible_v<T>,
                    "owns memory: cannot be copied raw");
      put(b, static_cast<std::uint64_t>(v.size()));
      const char *p = reinterpret_cast<const char *>(v.data());
      b.insert(b.end(), p, p + v.size() * sizeof(T));
    }

    struct Reader
    {
      const std::vector<char> &b;
      std::size_t             &pos;

      void
      need(const std::size_t n) const
      {
        DEM_REQUIRE(pos + n <= b.size(),
                    "RVE state image truncated: need "
                      << n << " bytes at offset " << pos << " of " << b.size());
      }
      template <class T>
      void
      get(T &value)
      {
        static_assert(std::is_trivially_destructible_v<T>,
                      "owns memory: cannot be copied raw");
        need(sizeof(T));
        std::memcpy(static_cast<void *>(&value), b.data() + pos, sizeof(T));
        pos += sizeof(T);
      }
      template <class T>
      void
      get(std::vector<T> &v)
      {
        std::uint64_t n = 0;
        get(n);
        DEM_REQUIRE(n <= (b.size() - pos) / sizeof(T) + 1,
                    "RVE state image: array of "
                      << n << " elements does not fit the buffer");
        need(n * sizeof(T));
        v.resize(n);
        std::memcpy(static_cast<void *>(v.data()),
                    b.data() + pos,
                    n * sizeof(T));
        pos += n * sizeof(T);
      }
    };

    /** The energy accounts field by field (a raw copy of the struct would
     *  carry its padding, indeterminate bytes, into every image). */
    template <class Visitor, class Accounts>
    void
    visit_energy(Visitor &&f, Accounts &e)
    {
      f(e.started);
      f(e.boundary_work);
      f(e.elastic);
      f(e.kinetic);
      f(e.sliding);
      f(e.rolling);
      f(e.twisting);
      f(e.damping);
      f(e.breakage);
      f(e.fire);
      f(e.initial_elastic);
      f(e.initial_kinetic);
      f(e.volume_stress);
      f(e.has_volume_stress);
      f(e.last_damping);
      f(e.last_fire);
    }

    /** The one list of fields, used for writing and for reading. */
    template <class Visitor, class State>
    void
    visit(Visitor  &&f,
          State     &s,
          const bool with_energy      = true,
          const bool with_law_history = false)
    {
      auto &p = s.particles;
      f(p.reduced_position);
      f(p.position);
      f(p.velocity);
      f(p.angular_velocity);
      f(p.force);
      f(p.torque);
      f(p.radius);
      f(p.mass);
      f(p.inertia);
      f(s.cell);
      f(s.pairs.keys);
      f(s.pairs.image_shift);
      f(s.pairs.normal);
      f(s.pairs.history);
      f(s.pairs.bond);
      f(s.pairs.force);
      f(s.pair_active);
      f(s.bonds.keys);
      f(s.bonds.properties);
      f(s.bonds.history);
      f(s.bonds.intact);
      f(s.bonds.n_intact);
      f(s.displacement_since_rebuild);
      f(s.h_at_rebuild);
      f(s.needs_rebuild);
      f(s.step);
      f(s.time);
      f(s.time_step);
      f(s.n_rebuilds);
      f(s.measurements);
      if (with_energy)
        visit_energy(f, s.energy);
      if (with_law_history)
        f(s.pairs.law_history);
    }
  } // namespace

  std::size_t
  energy_accounts_image_size()
  {
    std::vector<char> b;
    EnergyAccounts    e;
    visit_energy([&](const auto &field) { put(b, field); }, e);
    return b.size();
  }

  void
  append_rve_state_bytes(const RveState &state, std::vector<char> &bytes)
  {
    const bool law_history = !state.pairs.law_history.empty();
    bytes.insert(bytes.end(),
                 law_history ? magic_04 : magic,
                 (law_history ? magic_04 : magic) + 8);
    visit([&](const auto &field) { put(bytes, field); },
          state,
          true,
          law_history);
  }

  RveState
  read_rve_state_bytes(const std::vector<char> &bytes, std::size_t &position)
  {
    auto is = [&](const char(&m)[8]) {
      return position + 8 <= bytes.size() &&
             std::memcmp(bytes.data() + position, m, 8) == 0;
    };
    const bool law_history     = is(magic_04);
    const bool current_version = law_history || is(magic);
    DEM_REQUIRE(current_version || is(magic_01),
                "not an RVE state image (magic 'FXDRVE04', 'FXDRVE03' or "
                "'FXDRVE01' missing at offset "
                  << position << ")");
    position += 8;
    RveState state;
    Reader   r{bytes, position};
    visit([&](auto &field) { r.get(field); },
          state,
          current_version,
          law_history);
    DEM_REQUIRE(
      state.particles.position.size() == state.particles.radius.size() &&
        state.pairs.normal.size() == state.pairs.keys.size() &&
        state.bonds.history.size() == state.bonds.keys.size() &&
        (state.pairs.law_history.empty() ||
         (!state.pairs.keys.empty() &&
          state.pairs.law_history.size() % state.pairs.keys.size() == 0)),
      "RVE state image: inconsistent array sizes");
    return state;
  }
} // namespace femxdem::dem
