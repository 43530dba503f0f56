#!/usr/bin/python3
"""The critical-state measure of scripts/check_paper_claims.py over windows
of a long CTT (docs/paper_reproduction.md, section 4, "No critical state by
20 %"):

    scripts/critical_state_windows.py SERIES.tsv [--ends 0.2,0.25,0.3,0.35,0.4]
        [--against OTHER.tsv]

For each window of 3 % axial strain ending at one of the given strains
(from the first row of the shearing, the last stage of the series; a run
whose last row is within 1e-3 of an end counts as reaching it), the checker's
changes over the window -- dq/q and de from linear fits, as in
ctt_critical_state_reached -- and q, e, q/p and B_N at the window's end, as
a Markdown table; a last column says whether both rules hold (|dq|/q <=
0.05 and |de| <= 0.005). Ends beyond the series are left out. Exits 1 if the
series cannot be read or no window lies inside it.

With --against OTHER.tsv (the same CTT of the other sample) the table has
both series' windows side by side, and where both meet the rules, the
checker's same-critical-state rule there (|q - q_other| over their mean
<= 0.10 and |e - e_other| <= 0.02, as claim same_critical_state).
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_paper_claims import (CS_DE, CS_DQ, SAME_DE, SAME_DQ, cs_window,  # noqa: E402
                                shear_part, state_difference)
from series_io import read_series  # noqa: E402


def window(v, p, end):
    """The checker's dq/q and de over the window ending at @p end (from the
    first shearing row), and the state at its end; None if the shearing
    does not reach end."""
    eps0 = v["epsilon_1"][0]
    # The first shearing row is an output row, not the strain origin: a run
    # to 40 % ends within a row's strain of 0.4 from here.
    if v["epsilon_1"][-1] - eps0 < end - 1e-3:
        return None
    changes = cs_window(v, eps0 + end + 1e-9)
    if changes is None:
        return None
    dq, de, w = changes
    k = np.nonzero(w)[0][-1]
    return dict(dq=dq, de=de, q=v["q"][k], e=v["void_ratio"][k],
                eta=v["q"][k] / p[k], B_N=v["B_N"][k],
                holds=abs(dq) <= CS_DQ and abs(de) <= CS_DE)


def windows(path, ends):
    try:
        s = read_series(path)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"critical_state_windows.py: cannot read '{path}': {e}")
    v = shear_part(s)
    p = s["p"][s["stage"] == s["stage"].max()]
    return {end: window(v, p, end) for end in ends}


def main():
    args = sys.argv[1:]
    ends = [0.2, 0.25, 0.3, 0.35, 0.4]
    other = None
    try:
        if "--ends" in args:
            i = args.index("--ends")
            ends = [float(x) for x in args[i + 1].split(",")]
            del args[i:i + 2]
        if "--against" in args:
            i = args.index("--against")
            other = args[i + 1]
            del args[i:i + 2]
    except (IndexError, ValueError):
        sys.exit(__doc__)
    if len(args) != 1:
        sys.exit(__doc__)
    mine = windows(args[0], ends)
    rows = [(end, mine[end]) for end in ends if mine[end]]
    if not rows:
        sys.exit(f"critical_state_windows.py: no window inside '{args[0]}'")
    if other is None:
        print("| window ends at | Δq/q | Δe | q [kPa] | e | q/p | B_N | both rules |")
        print("|---|---|---|---|---|---|---|---|")
        for end, r in rows:
            print(f"| {100 * end:g} % | {r['dq']:+.3f} | {r['de']:+.4f} | "
                  f"{r['q'] / 1e3:.0f} | {r['e']:.3f} | {r['eta']:.2f} | "
                  f"{r['B_N']:.3f} | {'yes' if r['holds'] else 'no'} |")
        return
    theirs = windows(other, ends)
    print("| window ends at | q [kPa] | e | both rules | q other [kPa] | e other | both rules (other) "
          "| \\|Δq\\|/q between | \\|Δe\\| between | same critical state |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for end, r in rows:
        t = theirs[end]
        if t is None:
            continue
        dq, de = state_difference(r["q"], r["e"], t["q"], t["e"])
        same = ("yes" if dq <= SAME_DQ and de <= SAME_DE else "no") \
            if r["holds"] and t["holds"] else "(not both at a critical state)"
        print(f"| {100 * end:g} % | {r['q'] / 1e3:.0f} | {r['e']:.3f} | {'yes' if r['holds'] else 'no'} "
              f"| {t['q'] / 1e3:.0f} | {t['e']:.3f} | {'yes' if t['holds'] else 'no'} "
              f"| {dq:.3f} | {de:.4f} | {same} |")


if __name__ == "__main__":
    main()
