#!/usr/bin/env bash
# The bead-wall rolling lever, measured against LIGGGHTS 3.8 (Debian `liggghts`): one glass bead
# (R = 0.3 mm) pressed onto the bottom wall by a constant 1 N (grainsweep: external_forces;
# LIGGGHTS: fix addforce), started at the static overlap of that force (delta0 = 1.16 um,
# delta0 / 2R = 1.9e-3), in two runs of each code:
#   spin-down: mu_s = 0, spin 3e4 rad/s about z: only the CDT torque mu_r F L acts,
#              d omega/dt = -mu_r F L / I (it stops after about 1270 steps);
#   rolling:   mu_s = 0.22, v_x = 3 m/s rolling without slip: rolling resistance decelerates
#              the bead at a = -mu_r F L L_t / (I + m L_t^2), L_t = R - delta/2 (about 1490
#              steps to stop).
# (A bead this small stops fast: I = 1e-14 kg m^2.) The rates are fitted between steps `from`
# and `steps` (after the first steps: at mu_s = 0 LIGGGHTS' set-up adds a one-off tangential
# damping kick) and printed with the closed forms for L = R and L = R - delta/2.
# Usage: benchmarks/liggghts/rolling_lever.sh [STEPS [FROM]]   (default 1000 100)
# Env: GRAINSWEEP (default build/src/cli/grainsweep). Needs python3 (standard library only).
set -euo pipefail
steps=${1:-1000}
from=${2:-100}
every=10
repo=$(cd "$(dirname "$0")/../.." && pwd)
gs=${GRAINSWEEP:-$repo/build/src/cli/grainsweep}
input=$repo/benchmarks/liggghts/in.rolling_lever
die() {
  echo "rolling_lever.sh: $*" >&2
  exit 1
}
[[ -x $gs ]] || die "grainsweep not found at $gs (build it, or set GRAINSWEEP=/path/to/grainsweep)"
command -v liggghts > /dev/null ||
  die "liggghts not found; GRAINSWEEP_WITH_LIGGGHTS=1 scripts/install-deps.sh installs it"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work" "$steps" "$every" << 'EOF_PY'
import json, math, sys
work, steps, every = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
R, rho, Y, nu, press = 3e-4, 2500.0, 65e9, 0.25, 1.0
y_eff = Y / (2 * (1 - nu * nu))
delta0 = (press / (4 / 3 * y_eff * math.sqrt(R))) ** (2 / 3)
y0 = R - delta0
for name, mu_s, vx, wz in (("spin", 0.0, 0.0, 3e4), ("roll", 0.22, 3.0, -3.0 / (R - delta0 / 2))):
    scene = {
        "description": f"rolling lever: {name}",
        "material": {"youngs_modulus": Y, "poisson_ratio": nu, "density": rho, "friction": mu_s,
                     "rolling_friction": 0.01, "restitution": 0.9500970383, "air_damping": 0},
        "box": {"lx": 4e-3, "lz": 4e-3},
        "walls": {"bottom": {"y": 0.0}, "top": {"y": 4e-3}},
        "particles": [{"id": 0, "radius": R, "position": [2e-3, y0, 2e-3],
                       "velocity": [vx, 0, 0], "angular_velocity": [0, 0, wz]}],
        "external_forces": [{"ids": [0], "force": [0, -press, 0]}],
        "steps": steps, "threads": 1,
        "output": {"directory": f"{work}/gs_{name}", "every": every, "particles": True,
                   "walls": False}}
    json.dump(scene, open(f"{work}/{name}.json", "w"))
    open(f"{work}/{name}.vars", "w").write(f"{mu_s!r}\n")
    open(f"{work}/{name}.data", "w").write(
        "rolling lever bead\n\n1 atoms\n1 atom types\n\n0 4e-3 xlo xhi\n-1e-4 4e-3 ylo yhi\n"
        f"0 4e-3 zlo zhi\n\nAtoms\n\n1 1 {2 * R!r} {rho!r} 2e-3 {y0!r} 2e-3\n\n"
        f"Velocities\n\n1 {vx!r} 0 0 0 0 {wz!r}\n")
json.dump({"R": R, "rho": rho, "press": press, "delta0": delta0}, open(f"{work}/setup.json", "w"))
EOF_PY

for name in spin roll; do
  read -r mu_s < "$work/$name.vars"
  "$gs" scene --quiet "$work/$name.json" > "$work/gs_$name.log"
  mkdir -p "$work/lg_$name"
  (cd "$work/lg_$name" && liggghts -in "$input" -var data "../$name.data" -var press 1.0 \
    -var mu_s "$mu_s" -var steps "$steps" -var every "$every" -log none > out.txt 2>&1) ||
    die "liggghts failed; see $work/lg_$name/out.txt"
done

python3 - "$work" "$from" << 'EOF_PY'
import csv, json, math, sys
work, start = sys.argv[1], int(sys.argv[2])
c = json.load(open(f"{work}/setup.json"))
R, rho, press, delta0 = c["R"], c["rho"], c["press"], c["delta0"]
m = rho * 4 / 3 * math.pi * R ** 3
inertia = 0.4 * m * R * R
dt, mu_r = 8e-8, 0.01

def grainsweep(name):
    out = {}
    for row in csv.DictReader(open(f"{work}/gs_{name}/particles.csv")):
        out[int(row["step"])] = (float(row["vx_m_s"]), float(row["wz_rad_s"]))
    return out

def liggghts(name):
    out, lines = {}, open(f"{work}/lg_{name}/bead.dump").read().split("\n")
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        elif line.startswith("ITEM: ATOMS"):
            f = lines[k + 1].split()
            out[step] = (float(f[4]), float(f[9]))
    return out

def slope(series, which):
    pts = [(s * dt, v[which]) for s, v in sorted(series.items()) if s >= start]
    n = len(pts)
    mt = sum(t for t, _ in pts) / n
    my = sum(y for _, y in pts) / n
    return sum((t - mt) * (y - my) for t, y in pts) / sum((t - mt) ** 2 for t, _ in pts)

lever = {"R": R, "R - delta/2": R - delta0 / 2}
lt = R - delta0 / 2
closed = {
    "spin": {k: -mu_r * press * L / inertia for k, L in lever.items()},
    "roll": {k: -mu_r * press * L * lt / (inertia + m * lt * lt) for k, L in lever.items()},
}
print(f"bead R = {R} m, pressed by {press} N: delta0 = {delta0:.6e} m, delta0/(2R) = {delta0 / (2 * R):.4e}")
print(f"fits over steps {start}..end, dt = {dt} s")
for name, which, unit in (("spin", 1, "rad/s^2 (d omega_z/dt)"), ("roll", 0, "m/s^2 (d v_x/dt)")):
    gs, lg = slope(grainsweep(name), which), slope(liggghts(name), which)
    print(f"{name}: {unit}")
    print(f"  LIGGGHTS 3.8      {lg:.10e}")
    print(f"  grainsweep        {gs:.10e}   rel to LIGGGHTS {(gs - lg) / abs(lg):+.2e}")
    for k, v in closed[name].items():
        print(f"  closed form L = {k:<12} {v:.10e}   LIGGGHTS rel {(lg - v) / abs(v):+.2e}"
              f"   grainsweep rel {(gs - v) / abs(v):+.2e}")
EOF_PY
