# Sourced by run_benchmark.sh and interleaved.sh: the LAMMPS pair granular
# reference run on a packing cached by femxdem-dem-throughput --write-lammps,
# with the step count and time step both scripts use.

# lammps_steps <particle-steps> <particles>: steps of one run (at least 200).
lammps_steps() {
  /usr/bin/python3 -c "print(max(200, int(float('$1')/$2)))"
}

# lammps_run <cache dir> <particles> <steps>: LAMMPS's screen output.
lammps_run() {
  (cd "$1" && OMP_NUM_THREADS=1 lmp -in "$(dirname "${BASH_SOURCE[0]}")/lammps_granular.in" \
     -var data "dense_$2.data" -var steps "$3" -var dt 2.6e-9 -log none -echo none)
}

# lammps_loop_time: the last "Loop time" [s] of lammps_run's output on stdin.
lammps_loop_time() {
  grep "Loop time" | tail -1 | awk '{print $4}'
}
