#!/usr/bin/python3
"""check_series_io.py WORKDIR: scripts/series_io.py reads every layout of
femxdem's series (docs/outputs.md) by column name: the header row of
'name (unit)' cells, and the older ones (numbered comment lines
'# N: name (unit)'; femxdem-bvp's 'name[unit]', 'name(unit)', bare names);
a row of the wrong width and a file without names are refused."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from series_io import column_name, read_array, read_columns, read_series  # noqa: E402

work = sys.argv[1]
os.makedirs(work, exist_ok=True)
layouts = {
    "header_row": "# a comment\ntime (s)\tF_z_5 (N)\tB_N (-)\n0\t1.5\t0\n0.5\t-2\tnan\n",
    "numbered": "# 1: time (s)\n# 2: F_z_5 (N)\n# 3: B_N (-)\n0 1.5 0\n0.5 -2 nan\n",
    "brackets": "time\tF_z_5[N]\tB_N\n0\t1.5\t0\n0.5\t-2\tnan\n",
    "parentheses": "time(s)\tF_z_5(N)\tB_N\n0\t1.5\t0\n0.5\t-2\tnan\n",
}
failures = []
for name, text in layouts.items():
    path = os.path.join(work, name + ".tsv")
    with open(path, "w") as f:
        f.write(text)
    s = read_series(path)
    c = read_columns(path)
    a = read_array(path)
    ok = (list(s) == ["time", "F_z_5", "B_N"] and list(s["F_z_5"]) == [1.5, -2.0]
          and c["time"] == [0.0, 0.5] and a.shape == (2, 3) and a[1, 1] == -2.0
          and s["B_N"][1] != s["B_N"][1])  # nan
    print(f"{name}: {'ok' if ok else 'FAIL'} {list(s)}")
    if not ok:
        failures.append(name)
assert column_name("wall_time (s)") == column_name("wall_time(s)") == column_name("wall_time[s]") == "wall_time"
for name, text in {"ragged": "a (-)\tb (-)\n1\t2\n3\n", "no_names": "1\t2\n3\t4\n"}.items():
    path = os.path.join(work, name + ".tsv")
    with open(path, "w") as f:
        f.write(text)
    try:
        read_series(path)
        failures.append(name)
        print(f"{name}: FAIL (read)")
    except SystemExit as e:
        print(f"{name}: refused ({e})")
if failures:
    sys.exit(f"series_io: {', '.join(failures)}")
print("SERIES_IO_OK")
