#!/usr/bin/env bash
# Memory bandwidth of this machine (STREAM-like triad, bench/stream_triad.cpp) for 1 and 2
# threads; the table replaces the "bench:stream" section of docs/performance.md. This is
# the bandwidth a memory-bound SIMPLE iteration is compared with.
#   usage: bash bench/stream_triad.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
work="$(mktemp -d /tmp/freerun-bench-stream.XXXX)"
g++ -O3 -march=native -fopenmp "$here/stream_triad.cpp" -o "$work/stream_triad"
out=$("$work/stream_triad" "$(nproc)")
echo "$out"
/usr/bin/python3 - "$root/docs/performance.md" "$out" "$(date -u +%Y-%m-%d)" <<'PY'
import sys, re
doc, out, day = sys.argv[1:]
rows = [l.split() for l in out.strip().splitlines()]
table = "| threads | triad bandwidth (GB/s) |\n|---|---|\n" + "\n".join(f"| {t} | {b} |" for t, b in rows)
section = (f"<!-- bench:stream begin -->\nMeasured {day} by `bench/stream_triad.sh`: "
           f"a[i] = b[i] + s c[i] over three arrays of 2^25 doubles, best of 10, 24 bytes per "
           f"element (write-allocate traffic not counted, as in STREAM).\n\n{table}\n"
           f"<!-- bench:stream end -->")
text = open(doc).read()
pat = re.compile(r"<!-- bench:stream begin -->.*?<!-- bench:stream end -->", re.S)
text = pat.sub(section, text) if pat.search(text) else text.rstrip() + "\n\n## Memory bandwidth\n\n" + section + "\n"
open(doc, "w").write(text)
PY
echo "bench: wrote $root/docs/performance.md"
