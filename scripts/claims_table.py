#!/usr/bin/python3
"""The verdicts of scripts/check_paper_claims.py as a Markdown table (for
docs/paper_reproduction.md, section 4):

    scripts/claims_table.py claims.txt > table.md

One row per claim line (`claim=<id> verdict=<holds|fails|not-run> ...`):
the claim, its verdict, the numbers it was decided on (mean, and the seed
spread where there are several seeds, as the checker prints them) and its
rule. A count of verdicts comes first. Other lines (comments, report=) are
left out. Exits 1 if the file has no claim line.
"""
import re
import sys


def parse(line):
    m = re.match(r"claim=(\S+) verdict=(\S+) ?(.*)$", line.strip())
    if not m:
        return None
    claim, verdict, rest = m.groups()
    rule = ""
    r = re.search(r"\((.*)\)\s*$", rest)
    if r:
        rule, rest = r.group(1), rest[: r.start()].strip()
    return claim, verdict, rest, rule


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    try:
        lines = open(sys.argv[1]).read().splitlines()
    except OSError as e:
        sys.exit(f"claims_table.py: cannot read '{sys.argv[1]}': {e.strerror}")
    rows = [r for r in map(parse, lines) if r]
    if not rows:
        sys.exit(f"claims_table.py: no 'claim=' line in '{sys.argv[1]}'")
    count = {v: sum(1 for r in rows if r[1] == v) for v in ("holds", "fails", "not-run")}
    print(f"{len(rows)} claims: {count['holds']} hold, {count['fails']} fail, "
          f"{count['not-run']} not run.\n")
    print("| claim | verdict | numbers | rule |")
    print("|---|---|---|---|")
    esc = lambda t: t.replace("|", "\\|")
    for claim, verdict, nums, rule in rows:
        shown = f"**{verdict}**" if verdict == "fails" else verdict
        print(f"| `{claim}` | {shown} | {esc(nums)} | {esc(rule)} |")


if __name__ == "__main__":
    main()
