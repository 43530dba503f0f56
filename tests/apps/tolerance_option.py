"""The tolerance options of the comparison scripts (compare_tsv.py,
compare_series.py, compare_gauss_points.py): one parser for '--rtol R' and
'--atol A' style options."""


def pop_float_option(args, name, default):
    """Removes 'name value' from the list args and returns float(value), or
    returns default if name is not in args."""
    if name not in args:
        return default
    i = args.index(name)
    value = float(args[i + 1])
    del args[i:i + 2]
    return value
