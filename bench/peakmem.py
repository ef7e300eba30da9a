# Peak memory of an MPI job: runs COMMAND, samples the VmHWM (peak resident set, kept by
# the kernel) of its descendants named NAME from /proc every INTERVAL s, and writes JSON
# (wall time, return code, per-rank peaks and their sum) to OUT. Only growth in the last
# interval of a rank is missed. usage: peakmem.py OUT NAME INTERVAL -- COMMAND...
import json, os, subprocess, sys, time
out, name, interval = sys.argv[1], sys.argv[2], float(sys.argv[3])
cmd = sys.argv[sys.argv.index("--") + 1:]

def status(pid):
    vals = {}
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                k, _, v = line.partition(":")
                if k in ("Name", "VmHWM", "VmRSS"):
                    vals[k] = v.split()[0] if k == "Name" else int(v.split()[0])
    except OSError:
        pass
    return vals

def children():
    kids = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                s = open(f"/proc/{d}/stat").read()
            except OSError:
                continue
            kids.setdefault(int(s[s.rindex(")") + 2:].split()[1]), []).append(int(d))
    return kids

t0 = time.monotonic()
proc = subprocess.Popen(cmd)
hwm, max_rss, samples, tree, scanned = {}, 0, 0, [], -1.0
while True:
    # the descendants of the command (not the command itself: a launcher); the whole of
    # /proc is scanned only once a second once ranks are seen, their status every sample
    if not hwm or time.monotonic() - scanned > 1.0:
        kids, tree, stack, scanned = children(), [], [proc.pid], time.monotonic()
        while stack:
            for c in kids.get(stack.pop(), []):
                tree.append(c)
                stack.append(c)
    rss = 0
    for pid in tree:
        st = status(pid)
        if st.get("Name") == name and "VmHWM" in st:
            hwm[pid] = max(hwm.get(pid, 0), st["VmHWM"])
            rss += st["VmRSS"]
    max_rss, samples = max(max_rss, rss), samples + 1
    if proc.poll() is not None:
        break
    time.sleep(interval)
json.dump({"wall_s": time.monotonic() - t0, "rc": proc.returncode, "samples": samples,
           "ranks_hwm_kB": sorted(hwm.values()), "sum_hwm_kB": sum(hwm.values()),
           "max_sum_rss_kB": max_rss}, open(out, "w"), indent=1)
sys.exit(proc.returncode)
