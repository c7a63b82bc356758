#!/usr/bin/env bash
# The main job of README.md: install what is missing, regenerate the tree code, build, run the
# paper's examples, run a short verification and write the report to build/report/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
samples=${OTG_VERIFY_SAMPLES:-20000}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target otg-regenerate
cmake --build build -j"$(nproc)"
out=build/report
mkdir -p "$out/examples"
status=0
echo "== paper examples"
build/examples/otg_example_fig06 "$out/examples/fig06.svg"
echo '{"current_position":[50],"current_velocity":[80],"target_position":[300],"target_velocity":[70],"max_velocity":[1000],"max_acceleration":[20]}' \
  | build/cli/otg solve | tee "$out/examples/fig06-solve.json"
build/cli/otg simulate examples/scenarios/fig19_type2.json --csv "$out/examples/fig19_type2.csv" \
  --summary "$out/examples/fig19_type2.json" --plot "$out/examples/fig19_type2.svg"
# Type IV (jerk-limited): Figs. 17, 18/19 and 15; a failing one fails the job at the end, after the
# report is written
build/examples/otg_example_fig17 "$out/examples/fig17_type4.svg" || status=$?
build/examples/otg_example_fig19 "$out/examples/fig19_type4.svg" "$out/examples/fig18_type4.svg" || status=$?
for scenario in fig19 fig15; do
  build/cli/otg simulate "examples/scenarios/$scenario.json" --csv "$out/examples/$scenario.csv" \
    --summary "$out/examples/$scenario.json" --plot "$out/examples/$scenario.svg" || status=$?
done
echo "== verification ($samples cases per check)"
build/cli/otg verify --samples "$samples" --seed 1 --quiet --output "$out/verify-type2.json" || status=$?
build/cli/otg report html "$out/verify-type2.json" --output "$out" --source-root .
echo "== verification, Type IV ($samples cases per check)"
build/cli/otg verify --family type4 --samples "$samples" --seed 1 --quiet --output "$out/verify-type4.json" || status=$?
build/cli/otg report html "$out/verify-type4.json" --output "$out/type4" --source-root .
echo "== verification on the whole documented domain ($samples cases per check, both families)"
# Only the checks' failures count here: the hard-domain runs above hit every edge, while the
# whole domain's draws leave a few that its steering does not reach (1B.018 -> 1B.081 at 20000).
for family in type2 type4; do
  doc="$out/verify-$family-whole.json"
  build/cli/otg verify --family "$family" --domain whole --samples "$samples" --seed 1 --quiet \
    --output "$doc" || true
  python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
bad = [c["name"] + " " + str(c["failed"]) for c in d["checks"] if c["failed"]]
print("whole domain, " + sys.argv[2] + ": " + (", ".join(bad) + " failed" if bad else "no check failed"))
sys.exit(1 if bad else 0)' "$doc" "$family" || status=1
  build/cli/otg report html "$doc" --output "$out/$family-whole" --source-root .
done
echo "== mutation testing"
build/cli/otg verify --mutants --seed 1 --output "$out/mutants-type2.json" 2>"$out/mutants-type2.log" || status=$?
grep -E "^tree|UNEXPLAINED" "$out/mutants-type2.log"
# Type IV: recorded and summarized; its unexplained survivors (verify/MUTANTS_TYPE4.md, "Current
# result") do not fail the job until the trees' remaining issues (one profile per leaf, the shared
# brake prelude) are done. A failing baseline (the unmutated trees fail a check) does.
build/cli/otg verify --mutants --family type4 --samples "$samples" --seed 1 --output "$out/mutants-type4.json" \
  2>"$out/mutants-type4.log" || true
grep -E "^tree|^baseline" "$out/mutants-type4.log"
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
print("type4 mutants: %d unexplained survivors (listed in %s)" % (d["unexplained"], sys.argv[1]))
sys.exit(0 if d["baseline"]["passed"] else 1)' "$out/mutants-type4.json" || status=1
echo "report: $out/index.html (Type II), $out/type4/index.html (Type IV), $out/type2-whole/ and $out/type4-whole/ (the whole domain)"
exit $status
