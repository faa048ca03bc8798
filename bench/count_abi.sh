#!/bin/sh
# make bench-instructions: instructions and mispredicted conditional branches
# per call of each routine, counted by callgrind (valgrind): a measure that
# does not depend on the machine's load. Each count is a run of count_abi
# minus a run without the loop (the set-up alone), over 200000 calls.
#   count_abi.sh EXE LIBDIR [BASELINE_LIBDIR]
exe=$1
count() { # libdir routine workload -> "Ir Bcm" totals
    LD_LIBRARY_PATH=$1 valgrind --tool=callgrind --callgrind-out-file=$out --branch-sim=yes "$exe" "$2" "$3" >/dev/null 2>&1 || { echo "0 0"; return; }
    callgrind_annotate "$out" 2>/dev/null | grep -m1 "PROGRAM TOTALS" | tr -d , | awk '{print $1, $5}'
}
out=$(mktemp)
printf '| routine | workload | library | instructions per call | mispredicted branches per call |\n'
printf '| ------- | -------- | ------- | --------------------: | -----------------------------: |\n'
for libdir in "$2" $3; do
    name=$( [ "$libdir" = "$2" ] && echo this || echo baseline )
    for w in a b d; do
        set -- $(count "$libdir" none $w)
        base_ir=$1 base_b=$2
        for r in alpha hopf t tau vec; do
            case "$r$w" in vecb|vecd|hopfd|td|taud) continue ;; esac
            set -- $(count "$libdir" $r $w)
            echo "$1 $2 $base_ir $base_b" | awk -v r=$r -v w=$w -v l=$name '{printf "| %s | %s | %s | %.0f | %.2f |\n", r, (r == "vec" ? "mix" : w), l, ($1-$3)/200000, ($2-$4)/200000}'
        done
    done
done
rm -f "$out"
