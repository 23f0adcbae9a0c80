#!/usr/bin/env bash
# Physics cross-check of grainsweep against LIGGGHTS 3.8 on the benchmark scene: both codes start
# from the same state (data/bench/packed_4100.json, zero contact history in both) and step it with
# the same model; every EVERY steps the force on the top wall and the translational and rotational
# kinetic energies are printed side by side with their relative differences.
#
# Usage: benchmarks/liggghts/compare_physics.sh [STEPS [EVERY [VARIANT]]]
#   STEPS default 2000, EVERY default 200, VARIANT full | no-rolling | frictionless (default full)
# Env: GRAINSWEEP (default build/src/cli/grainsweep), SCENE (default data/bench/packed_4100.json).
# Needs python3 (standard library only) for the scene edit and the table.
set -euo pipefail

steps=${1:-2000}
every=${2:-200}
variant=${3:-full}
repo=$(cd "$(dirname "$0")/../.." && pwd)
gs=${GRAINSWEEP:-$repo/build/src/cli/grainsweep}
scene=${SCENE:-$repo/data/bench/packed_4100.json}
input=$repo/benchmarks/liggghts/in.packed_bench

die() {
  echo "compare_physics.sh: $*" >&2
  exit 1
}
[[ -x $gs ]] || die "grainsweep not found at $gs (build it, or set GRAINSWEEP=/path/to/grainsweep)"
[[ -f $scene ]] || die "scene $scene not found (run 'grainsweep bench prepare')"
command -v liggghts > /dev/null ||
  die "liggghts not found; GRAINSWEEP_WITH_LIGGGHTS=1 scripts/install-deps.sh installs it"
command -v python3 > /dev/null || die "python3 not found"

case $variant in
  full) mu_s=0.22 mu_r=0.01 rolling=cdt ;;
  no-rolling) mu_s=0.22 mu_r=0 rolling=off ;;
  frictionless) mu_s=0 mu_r=0 rolling=off ;;
  *) die "unknown variant '$variant' (full, no-rolling or frictionless)" ;;
esac

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$gs" bench export-lammps --scene "$scene" --out "$work/packed.data" > /dev/null
ly=$(awk '$3 == "ylo" { print $2 }' "$work/packed.data")
python3 - "$scene" "$work" "$steps" "$every" "$mu_s" "$mu_r" << 'EOF'
import json, sys
scene, work, steps, every, mu_s, mu_r = sys.argv[1:]
d = json.load(open(scene))
d["steps"] = int(steps)
d["material"]["friction"] = float(mu_s)
d["material"]["rolling_friction"] = float(mu_r)
d["output"] = {"directory": work + "/gs", "every": int(every), "particles": True, "walls": True}
json.dump(d, open(work + "/scene.json", "w"))
EOF

"$gs" scene --quiet --threads 1 "$work/scene.json" > "$work/gs.log"
(cd "$work" && liggghts -in "$input" -var data packed.data -var steps "$steps" \
  -var thermo "$every" -var ly "$ly" -var rolling "$rolling" -var mu_s "$mu_s" -var mu_r "$mu_r" \
  -log lg.log > lg.out 2>&1) || die "liggghts failed; its output: $work/lg.out (kept)"

python3 - "$work" "$variant" << 'EOF'
import csv, math, sys
work, variant = sys.argv[1:]

# grainsweep: top wall force from walls.csv, kinetic energies from particles.csv.
gs = {}
for row in csv.DictReader(open(work + "/gs/walls.csv")):
    if row["wall"] == "top":
        gs.setdefault(int(row["step"]), {})["fy"] = float(row["fy_N"])
rho = 2500.0
for row in csv.DictReader(open(work + "/gs/particles.csv")):
    e = gs.setdefault(int(row["step"]), {})
    r = float(row["radius_m"])
    m = rho * 4.0 / 3.0 * math.pi * r**3
    v2 = sum(float(row[k]) ** 2 for k in ("vx_m_s", "vy_m_s", "vz_m_s"))
    w2 = sum(float(row[k]) ** 2 for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s"))
    e["ke"] = e.get("ke", 0.0) + 0.5 * m * v2
    e["erot"] = e.get("erot", 0.0) + 0.5 * 0.4 * m * r * r * w2

# LIGGGHTS: thermo table Step Atoms KinEng erot top_force; neighbour list builds.
lg, builds = {}, None
lines = open(work + "/lg.out").read().splitlines()
for k, line in enumerate(lines):
    f = line.split()
    if len(f) == 5 and f[0].isdigit() and f[1] == "4100":
        lg[int(f[0])] = {"ke": float(f[2]), "erot": float(f[3]), "fy": float(f[4])}
    if line.startswith("Neighbor list builds"):
        builds = int(line.split("=")[1])

def rel(a, b):
    return (a - b) / abs(b) if b else float("nan")

print(f"variant {variant}: grainsweep (gs) vs LIGGGHTS 3.8 (lg), 1 core each")
print(f"{'step':>6} {'F_top gs [N]':>14} {'F_top lg [N]':>14} {'rel':>9}"
      f" {'KE_t gs [J]':>12} {'KE_t lg [J]':>12} {'rel':>9}"
      f" {'KE_r gs [J]':>12} {'KE_r lg [J]':>12} {'rel':>9}")
for s in sorted(set(gs) & set(lg)):
    a, b = gs[s], lg[s]
    print(f"{s:>6} {a['fy']:>14.8f} {b['fy']:>14.8f} {rel(a['fy'], b['fy']):>9.1e}"
          f" {a['ke']:>12.6e} {b['ke']:>12.6e} {rel(a['ke'], b['ke']):>9.1e}"
          f" {a['erot']:>12.6e} {b['erot']:>12.6e} {rel(a['erot'], b['erot']):>9.1e}")
print(f"LIGGGHTS neighbour list builds: {builds}")
EOF
