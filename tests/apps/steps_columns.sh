# Sourced by the comparison scripts: steps_columns <steps.tsv> <name>...
# prints the named columns of a femxdem-bvp steps.tsv (tab-separated, in the
# order given; a name is a heading without its unit, "time" for "time (s)"),
# failing if one is missing. Each script names the columns its
# comparison can hold equal (timings never; linear iterations and residuals
# only where the partition and thread count are the same).
steps_columns() {
  local file=$1; shift
  awk -F'\t' -v want="$*" '
    NR == 1 { n = split(want, w, " ")
              for (i = 1; i <= n; i++) { for (j = 1; j <= NF; j++) { h = $j; sub(/ \(.*$/, "", h); if (h == w[i]) c[i] = j }
                                         if (!c[i]) { print "no column " w[i] > "/dev/stderr"; exit 1 } } }
    { line = $c[1]; for (i = 2; i <= n; i++) line = line "\t" $c[i]; print line }' "$file"
}
