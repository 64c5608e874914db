#!/usr/bin/env python3
"""in.bed_fill stopped at checkpoints and resumed ends in the same bits as a fill that never stopped.

  fill_resume.py --work DIR [--shape cube] [--every K] [--np N] [--skip-plain] [-- extra lmp arguments, e.g. -k on t 1 -sf kk]

1. reference: the ci fill without checkpoints (bed.data);
2. the same fill with a checkpoint every K chunks: bed.data must be byte-identical (writing checkpoints
   changes nothing), and its log lists the checkpoints with the loop each was written in;
3. a chain of runs, each stopped (-var halt) at the first checkpoint of the next loop phase (falling
   wave, the last wave's fall, wave coming to rest, settle stage 1, settle stage 2) and the next
   resumed from it (-var resume yes), the last one to the end: each stop must be where the log of 2
   says, and the final bed.data byte-identical to 1;
4. bad resumes stop with BED_FILL_ERROR: no checkpoint, a checkpoint of another seed, a state file
   whose step is not that of the restart it names;
5. a checkpoint being written when the job dies leaves the previous one usable: the restart slot
   after the newest is truncated (a partial write), and the fill still resumes from the newest.
Every run of one check uses the same rank count (--np): LAMMPS's restart puts the atoms back on the
ranks in the order they were written, so the identity holds on several ranks too (measured on 2).
ke_wave is lowered (2e-7 J) so that the last wave needs the "rest" loop, whose resume is tested too.
"""
import argparse
import filecmp
import os
import re
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DECK = os.path.join(REPO, "examples", "inputs", "in.bed_fill")
CK = re.compile(r"^BED_CHECKPOINT (\d+) step (\d+) \S+ (\w+) wave (\d+) stage (\d+) chunk (\d+):", re.M)


NP = 0


def lmp(extra, args, expect_ok=True):
    cmd = [os.path.join(REPO, "bin", "lmp"), "-log", "none"] + extra + ["-in", DECK] + args
    if NP > 0:
        cmd = ["mpirun", "--oversubscribe", "-np", str(NP)] + cmd
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
                                OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))
    if expect_ok and p.returncode != 0:
        sys.stdout.write(p.stdout[-4000:])
        raise SystemExit(f"FAIL: exit code {p.returncode}")
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--shape", default="cube")
    ap.add_argument("--every", type=int, default=3)
    ap.add_argument("--np", type=int, default=0, help="run every fill under mpirun -np N")
    ap.add_argument("--skip-plain", action="store_true",
                    help="no fill without checkpoints (1.); the chain is compared with the fill of 2.")
    ap.add_argument("extra", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    extra = a.extra[1:] if a.extra[:1] == ["--"] else a.extra
    global NP
    NP = a.np
    shutil.rmtree(a.work, ignore_errors=True)
    dirs = {k: os.path.join(a.work, k) for k in ("plain", "ckpt", "chain")}
    for d in dirs.values():
        os.makedirs(d)
    base = ["-var", "shape", a.shape, "-var", "size", "ci", "-var", "ke_wave", "2e-7"]
    problems = []

    p = lmp(extra, base + ["-var", "out", dirs["ckpt"], "-var", "checkpoint", str(a.every)])
    ref = os.path.join(dirs["ckpt"], "bed.data")
    if not a.skip_plain:
        lmp(extra, base + ["-var", "out", dirs["plain"]])
        ref = os.path.join(dirs["plain"], "bed.data")
        if not filecmp.cmp(ref, os.path.join(dirs["ckpt"], "bed.data"), False):
            problems.append("writing checkpoints changed the fill (bed.data differs)")
    cks = [(int(n), int(step), ph, int(w), int(st)) for n, step, ph, w, st, _ in CK.findall(p.stdout)]
    # stop at the first checkpoint of each phase (settle: of each stage), and of the last wave's fall
    last_wave = max((w for _, _, ph, w, _ in cks if ph == "fall"), default=0)
    stops, seen = [], set()
    for n, step, ph, w, st in cks:
        key = (ph, st, w == last_wave and ph == "fall")
        if key not in seen:
            seen.add(key)
            seen.add((ph, st))
            stops.append((n, step, ph))
    print("checkpoints:", len(cks), "phases (first checkpoint):", stops)
    for want in (("fall", 0), ("rest", 0), ("settle", 1), ("settle", 2)):
        if want not in seen:
            problems.append(f"no checkpoint in phase {want}: the chain would not test its resume")

    done, resume = 0, []
    for n, step, ph in stops:
        r = lmp(extra, base + ["-var", "out", dirs["chain"], "-var", "checkpoint", str(a.every),
                               "-var", "halt", str(n - done)] + resume)
        m = re.search(r"^BED_FILL_HALTED after \d+ checkpoints at step (\d+)", r.stdout, re.M)
        got = CK.findall(r.stdout)
        if not m or int(m.group(1)) != step or not got or got[-1][2] != ph:
            problems.append(f"run stopping at checkpoint {n}: expected step {step} in phase {ph}, "
                            f"got {m.group(0) if m else 'no halt'}")
        if resume and not re.search(r"^BED_RESUME step \d+", r.stdout, re.M):
            problems.append("no BED_RESUME line in a resumed run")
        done, resume = n, ["-var", "resume", "yes"]
        # the job "died" while writing the next checkpoint: the slot the state does not name is cut short
        slot = re.search(r"r_slot string ([ab])", open(os.path.join(dirs["chain"], "fill.state")).read())
        other = os.path.join(dirs["chain"], f"fill-{'b' if slot and slot.group(1) == 'a' else 'a'}.restart")
        if os.path.exists(other):
            os.truncate(other, os.path.getsize(other) // 2)
    r = lmp(extra, base + ["-var", "out", dirs["chain"], "-var", "checkpoint", str(a.every)] + resume)
    if "BED_PACKING" not in r.stdout:
        problems.append("the last resumed run did not finish the fill")
    elif not filecmp.cmp(ref, os.path.join(dirs["chain"], "bed.data"), False):
        problems.append("the stopped-and-resumed fill differs from the uninterrupted one (bed.data)")
    else:
        print(f"resumed {len(stops)} times: bed.data identical to the uninterrupted fill")

    # bad resumes
    empty = os.path.join(a.work, "empty")
    os.makedirs(empty)
    bad = [(["-var", "out", empty], r"BED_FILL_ERROR -var resume yes: no checkpoint"),
           (["-var", "out", dirs["chain"], "-var", "seed", "77"],
            r"BED_FILL_ERROR -var resume yes: the checkpoint is of shape/size/seed/chunk " + a.shape + r"/ci/4928/500, "
            r"this run asks for " + a.shape + r"/ci/77/500")]
    state = os.path.join(dirs["chain"], "fill.state")
    with open(state) as f:
        text = f.read()
    for args, rx in bad:
        r = lmp(extra, base + ["-var", "resume", "yes"] + args, expect_ok=False)
        if r.returncode == 0 or not re.search(rx, r.stdout):
            problems.append(f"bad resume {args}: expected a non-zero exit and /{rx}/")
    with open(state, "w") as f:
        f.write(re.sub(r"r_step string (\d+)", lambda m: f"r_step string {int(m.group(1)) + 1}", text))
    r = lmp(extra, base + ["-var", "resume", "yes", "-var", "out", dirs["chain"]], expect_ok=False)
    if r.returncode == 0 or not re.search(r"BED_FILL_ERROR .*fill-[ab].restart is at step \d+ but fill.state says \d+", r.stdout):
        problems.append("a state file of another step was not refused")

    if problems:
        print("\nFILL RESUME CHECK FAILED:\n  " + "\n  ".join(problems))
        return 1
    print("\nFILL RESUME CHECK PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
