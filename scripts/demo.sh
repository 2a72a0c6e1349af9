#!/usr/bin/env bash
# The main job on the built-in default: the offline rules translator turns a few instructions
# into LTL with its chain of thought, the automata engine checks one, and the planner plans one
# on the drone world, with a picture.
set -euo pipefail
cottl=${1:-build/bin/cottl}
out=${COTTL_DEMO_OUT:-build/demo}
mkdir -p "$out"

say() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

say "Translate drone instructions (offline rules backend, no model, no network)"
for instruction in \
  "go to the red room, then the blue room, and never through landmark two" \
  "avoid the green room until you reach landmark three" \
  "stay on the second floor and visit the yellow room" \
  "go to the purple room by passing through the orange room first"; do
  printf '\n> %s\n' "$instruction"
  "$cottl" translate --domain drone_plan --explain "$instruction" || true
done

say "Translate CleanUp and pick-and-place instructions (prefix notation)"
for instruction in \
  "pass through the blue room to reach the green room" \
  "enter the red room but stay out of the yellow room"; do
  printf '\n> %s\n' "$instruction"
  "$cottl" translate --domain clean_up --explain "$instruction" || true
done
printf '\n> %s\n' "pick up every block except the green ones and drop them in the bin"
"$cottl" translate --domain pick_and_place --explain \
  "pick up every block except the green ones and drop them in the bin" || true

say "Translate in a world of your own: a domain file is all it needs (data/domains/city_blocks.toml)"
for instruction in \
  "whenever you pass the gas station, head to the diner afterwards" \
  "drive to xavier hall and stay there, but never go near the theatre" \
  "go back and forth between elm street and the diner"; do
  printf '\n> %s\n' "$instruction"
  "$cottl" translate --domain city_blocks "$instruction" || true
done

say "Check: are two ways of writing a task the same? (exit 1 = no, with a distinguishing word)"
"$cottl" equiv "F (red_room & F blue_room)" "F red_room & F blue_room" || true
"$cottl" equiv "!green_room U landmark_3" "(!green_room U landmark_3) & F landmark_3" || true

say "Plan on the drone world"
"$cottl" plan --map drone_plan --domain drone_plan \
  --instruction "go to the red room, then the blue room, and never through landmark two" \
  --svg "$out/plan.svg" || true
echo
echo "picture of the plan: $out/plan.svg (open it in a browser)"
