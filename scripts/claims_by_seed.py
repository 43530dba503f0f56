#!/usr/bin/python3
"""How robust each verdict of scripts/check_paper_claims.py is to the seed
(docs/paper_reproduction.md, section 4):

    scripts/claims_by_seed.py CAMPAIGN_DIR > by_seed.md

Runs the checker on the whole campaign (all its seed_<k> folders, already
analysed by scripts/paper_campaign.py) and on each seed folder alone (a
temporary folder that links to it), and prints a Markdown table: a count
of the claims whose verdict is the same in every seed, then one row per
claim whose verdict differs between seeds, or between a seed and the
campaign: the claim, the campaign's verdict, and each seed's verdict with
the numbers it was decided on. Exits 1 if the folder has fewer than two
seed folders or the checker fails.
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_paper_claims import seed_folders  # noqa: E402

CHECKER = os.path.join(HERE, "check_paper_claims.py")


def verdicts(folder):
    """claim -> (verdict, numbers) of the checker run on @p folder."""
    r = subprocess.run([sys.executable, CHECKER, folder], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"claims_by_seed.py: the checker failed on {folder}:\n{r.stderr}")
    out = {}
    for line in r.stdout.splitlines():
        m = re.match(r"claim=(\S+) verdict=(\S+) ?(.*?)\s*(\(.*\))?\s*$", line)
        if m:
            numbers = re.sub(r"\s*seeds=\d+", "", m.group(3)).strip()
            out[m.group(1)] = (m.group(2), numbers)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    seeds = seed_folders(root)
    if len(seeds) < 2:
        sys.exit(f"claims_by_seed.py: '{root}' has {len(seeds)} seed folder(s); "
                 "two or more are needed")
    everything = verdicts(root)
    per_seed = {}
    for s in seeds:
        with tempfile.TemporaryDirectory() as alone:
            os.symlink(os.path.abspath(s), os.path.join(alone, os.path.basename(s)))
            per_seed[os.path.basename(s)] = verdicts(alone)
    names = list(per_seed)
    differ = [c for c in everything
              if len({per_seed[s].get(c, ("missing", ""))[0] for s in names}
                     | {everything[c][0]}) > 1]
    print(f"{len(everything) - len(differ)} of {len(everything)} claims have the same "
          f"verdict in each of the {len(names)} seeds ({', '.join(names)}) and in the "
          f"campaign; {len(differ)} differ:\n")
    if not differ:
        return
    print("| claim | campaign | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for c in differ:
        cells = []
        for s in names:
            v, numbers = per_seed[s].get(c, ("missing", ""))
            cells.append(f"{v}: {numbers}" if numbers else v)
        print(f"| `{c}` | {everything[c][0]} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
