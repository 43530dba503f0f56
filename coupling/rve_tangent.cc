#include "coupling/rve_tangent.h"

#include "coupling/tensor_conversion.h"
#include "dem/contact_network.h"
#include "fem/voigt.h"

#include <algorithm>

namespace femxdem::coupling
{
  using namespace dealii;

  SymmetricTensor<4, 3>
  network_tangent(const dem::PeriodicRve &rve, const bool relaxed)
  {
    return relaxed ?
             to_symmetric_tensor(dem::relaxed_contact_stiffness_tensor(rve)) :
             to_symmetric_tensor(dem::contact_stiffness_tensor(rve));
  }

  SymmetricTensor<4, 3>
  secant_tangent(const SymmetricTensor<4, 3> &C,
                 const SymmetricTensor<2, 3> &d_eps,
                 const SymmetricTensor<2, 3> &d_sigma,
                 const SymmetricTensor<2, 3> &committed_stress,
                 const SymmetricTensor<4, 3> &committed_tangent,
                 const double                 minimum)
  {
    const SymmetricTensor<2, 3> m    = C * d_eps;
    const double                work = d_eps * m;
    if (!(work > 0) || !(m.norm() > 1e-3 * committed_stress.norm()))
      return committed_tangent;
    const double a = std::clamp((d_sigma * d_eps) / work, minimum, 1.);
    return C - ((1 - a) / work) * outer_product(m, m);
  }

  SymmetricTensor<4, 3>
  probe_tangent(dem::PeriodicRve  &engine,
                const double       h,
                const unsigned int steps,
                const double       dt,
                std::uint64_t     &particle_steps)
  {
    const dem::RveState   trial = engine.state();
    SymmetricTensor<4, 3> C;
    for (const auto &c : fem::voigt_pairs)
      {
        SymmetricTensor<2, 3> stress[2];
        for (int side = 0; side < 2; ++side)
          {
            Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
            E(c[0], c[1]) += 0.5 * h;
            E(c[1], c[0]) += 0.5 * h;
            if (side == 1)
              E = -E;
            engine.set_state(trial);
            engine.set_control(
              dem::CellControl::velocity_gradient_control(E / (steps * dt)));
            engine.run(steps);
            particle_steps += std::uint64_t(steps) * trial.particles.size();
            stress[side] = to_symmetric_tensor(engine.measurements().stress);
          }
        // d sigma / d eps_kl with eps_kl = eps_lk = h/2 (engineering h for
        // shear).
        const SymmetricTensor<2, 3> column = (stress[0] - stress[1]) / (2 * h);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = i; j < 3; ++j)
            C[i][j][c[0]][c[1]] = column[i][j] * (c[0] == c[1] ? 1.0 : 0.5);
      }
    engine.set_state(trial);
    // Major symmetry (the Newton solver uses CG).
    SymmetricTensor<4, 3> S;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = k; l < 3; ++l)
            S[i][j][k][l] = 0.5 * (C[i][j][k][l] + C[k][l][i][j]);
    return S;
  }
} // namespace femxdem::coupling
