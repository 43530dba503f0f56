#!/usr/bin/python3
"""Writes a copy of a femxdem .prm with some entries set to other values.

    scripts/prm_override.py case.prm out.prm "Newton/Variant=BFGS" \
        "Material 0/dem rve/Tangent=relaxed network" ...

An entry is named by its subsection path and key, '/'-separated. An entry
the file already sets is replaced in place; one it does not set is added at
the end of its subsection (subsections that are missing are opened at the
end of the file). Paths that the original resolves against its own folder
(Mesh/File, every 'Sample files' list, femxdem-rve's Input file, Save sample
and Save unbonded sample) are made absolute, so the copy reads and writes
them where the original did. 'Output/Directory' is left alone unless
overridden: a relative one now starts at the copy's folder (override it, or
pass --output).

Used by benchmarks/time_vs_error/run_grid.py; importable (override(),
value_of()).
"""
import os
import sys

PATH_ENTRIES = ("File", "Sample files", "Input file", "Save sample",
                "Save unbonded sample")


def _absolute(value, base):
    parts = [p.strip() for p in value.split(",")]
    return ", ".join(p if (not p or os.path.isabs(p)) else
                     os.path.normpath(os.path.join(base, p)) for p in parts)


def value_of(text, name):
    """The value that @p text sets for 'A/B/key' (comment cut), or None."""
    path, _, key = name.rpartition("/")
    wanted = (tuple(p for p in path.split("/") if p), key)
    stack = []
    for line in text.splitlines():
        words = line.split(None, 1)
        if words and words[0] == "subsection":
            stack.append(words[1].strip())
        elif words and words[0] == "end":
            stack.pop()
        elif words and words[0] == "set" and "=" in line:
            k, _, v = line.strip()[3:].partition("=")
            if (tuple(stack), k.strip()) == wanted:
                return v.split("#")[0].strip()
    return None


def override(text, settings, base_directory):
    """Returns @p text with @p settings ({'A/B/key': value}) applied."""
    wanted = {}
    for name, value in settings.items():
        path, _, key = name.rpartition("/")
        wanted[(tuple(p for p in path.split("/") if p), key)] = str(value)
    done = set()
    out = []
    stack = []
    for line in text.splitlines():
        stripped = line.strip()
        words = stripped.split(None, 1)
        if words and words[0] == "subsection":
            stack.append(words[1].strip())
            out.append(line)
            continue
        if words and words[0] == "end":
            # Entries of this subsection that the file did not set.
            here = tuple(stack)
            for (path, key), value in wanted.items():
                if path == here and (path, key) not in done:
                    out.append("  " * len(stack) + f"set {key} = {value}")
                    done.add((path, key))
            stack.pop()
            out.append(line)
            continue
        if words and words[0] == "set" and "=" in stripped:
            key, _, value = stripped[3:].partition("=")
            key = key.strip()
            indent = line[:len(line) - len(line.lstrip())]
            entry = (tuple(stack), key)
            if entry in wanted:
                out.append(f"{indent}set {key} = {wanted[entry]}")
                done.add(entry)
                continue
            if key in PATH_ENTRIES:
                out.append(f"{indent}set {key} = "
                           f"{_absolute(value.split('#')[0].strip(), base_directory)}")
                continue
        out.append(line)
    for (path, key), value in wanted.items():
        if (path, key) in done:
            continue
        for depth, name in enumerate(path):
            out.append("  " * depth + f"subsection {name}")
        out.append("  " * len(path) + f"set {key} = {value}")
        for depth in reversed(range(len(path))):
            out.append("  " * depth + "end")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 1
    source, target = argv[1], argv[2]
    settings = {}
    for item in argv[3:]:
        name, sep, value = item.partition("=")
        if not sep or "/" not in name:
            print(f"prm_override.py: '{item}' is not 'Subsection/Key=value'",
                  file=sys.stderr)
            return 1
        settings[name] = value
    with open(source) as f:
        text = f.read()
    result = override(text, settings,
                      os.path.dirname(os.path.abspath(source)))
    with open(target + ".tmp", "w") as f:
        f.write(result)
    os.replace(target + ".tmp", target)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
