#!/usr/bin/env bash
# Assembly and linear-solve time per Newton iteration of femxdem-bvp against
# the number of DoFs (1e3 .. 1e5) on 1 and 2 MPI ranks (1 thread each), for
# Q1 linear elasticity (CG + BoomerAMG) and Q1 von Mises plasticity.
#   benchmarks/fem_newton/run_benchmark.sh <build dir> [out.tsv]
set -euo pipefail
build=${1:?usage: run_benchmark.sh <build dir> [out.tsv]}
out=${2:-fem_newton.tsv}
bvp=$(realpath "$build/apps/femxdem-bvp")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo -e "model\tranks\tcells_per_direction\tdofs\tnewton_iterations\tassembly_per_iteration[s]\tsolve_per_iteration[s]\ttotal[s]" > "$out"
for model in "linear elastic" "von Mises"; do
  for n in 6 14 22 31; do
    for ranks in 1 2; do
      cat > "$work/case.prm" <<PRM
subsection Mesh
  set Subdivisions = $n, $n, $n
end
subsection Material 0
  set Model = $model
  subsection von Mises
    set Yield stress = 5e4
    set Hardening modulus = 1e6
  end
end
subsection Boundary conditions
  set Dirichlet boundaries = 0: x; 2: y; 4: z; 5: xyz: 0, 0, -2e-3*t
  set Pressures = 1: 1e4
end
subsection Time stepping
  set Initial step = 0.5
  set Maximum step = 0.5
end
subsection Output
  set Directory = $work/out
  set VTU = false
  set Verbosity = 0
end
PRM
      log=$(mpirun --oversubscribe -np $ranks "$bvp" --threads 1 "$work/case.prm")
      dofs=$(echo "$log" | sed -n 's/.*cells, \([0-9]*\) dofs.*/\1/p')
      its=$(echo "$log" | sed -n 's/.* \([0-9]*\) Newton iterations in \([0-9.e+-]*\) s.*/\1/p')
      total=$(echo "$log" | sed -n 's/.* Newton iterations in \([0-9.e+-]*\) s.*/\1/p')
      asm=$(echo "$log" | sed -n 's/.*per Newton iteration: assembly \([0-9.e+-]*\) s, solve \([0-9.e+-]*\) s.*/\1/p')
      sol=$(echo "$log" | sed -n 's/.*per Newton iteration: assembly \([0-9.e+-]*\) s, solve \([0-9.e+-]*\) s.*/\2/p')
      echo -e "$model\t$ranks\t$n\t$dofs\t$its\t$asm\t$sol\t$total" | tee -a "$out"
    done
  done
done
