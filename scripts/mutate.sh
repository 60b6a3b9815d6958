#!/usr/bin/env bash
# A small mutation runner (issue 22, item 4). For each mutant of the given source files — a
# comparison flipped, a statement dropped, a constant replaced — it rebuilds, runs the chosen
# CTest tests and reports whether they caught it; a mutant that does not build is not counted.
# The file is restored after every mutant (and on interrupt).
#
# Usage: scripts/mutate.sh [-b BUILD] [-L LABEL_REGEX] [-R TEST_REGEX] [-n PER_FILE] [-s SEED]
#                          [-t TARGETS] FILE...
#        scripts/mutate.sh ... -e 'FILE@@OLD TEXT@@NEW TEXT'   (one hand-made mutant; repeatable)
#   -n: mutants sampled per file (default 10; builds are slow); -s: the sample's seed (default 22)
#   -t: ninja targets to rebuild (default: all); -L/-R: passed to ctest (default -L editing)
# Prints one line per mutant (KILLED / SURVIVED / NO-BUILD, file:line, the change) and a score.
set -uo pipefail
cd "$(dirname "$0")/.."
build=build labels="" regex="" per_file=10 seed=22 targets="" explicit=()
while getopts "b:L:R:n:s:t:e:" opt; do
  case $opt in
    b) build=$OPTARG ;; L) labels=$OPTARG ;; R) regex=$OPTARG ;; n) per_file=$OPTARG ;;
    s) seed=$OPTARG ;; t) targets=$OPTARG ;; e) explicit+=("$OPTARG") ;;
    *) sed -n '2,14p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ -z $labels && -z $regex ]] && labels=editing
ctest_args=(--test-dir "$build" -LE "gpu|bench" --timeout 300 -j2 --stop-on-failure -Q)
[[ -n $labels ]] && ctest_args+=(-L "$labels")
[[ -n $regex ]] && ctest_args+=(-R "$regex")

# Lists candidate mutants of one file as "LINE<TAB>OLD<TAB>NEW" (python3: no sed escaping games).
candidates() {
  python3 - "$1" "$per_file" "$seed" <<'EOF'
import random, re, sys
path, per_file, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
flip = {" < ": " >= ", " > ": " <= ", " <= ": " > ", " >= ": " < ", " == ": " != ", " != ": " == ",
        " && ": " || ", " || ": " && "}
number = re.compile(r"(?<![\w.])(\d+\.\d*|\d+)(?:f)?(?![\w.])")
declaration = re.compile(r"^\s*(const |constexpr |static |auto |return|for |if |while |else|case |default|break|continue|"
                         r"(unsigned |signed )?(int|double|float|bool|char|std::|lwv::|size_t)\b|[A-Z]\w* \w)")
out = []
in_comment = False
for n, line in enumerate(open(path, encoding="utf-8"), 1):
    code = line.split("//")[0]
    s = code.strip()
    if not s or s.startswith(("#", "*", "/*")) or '"' in code and code.count('"') % 2:
        continue
    for old, new in flip.items():
        for m in re.finditer(re.escape(old), code):
            if old in (" < ", " > ") and ("template" in code or "<<" in code or ">>" in code):
                continue
            out.append((n, code[max(0, m.start() - 12):m.end() + 12], None, old, new, m.start()))
    for m in number.finditer(code):
        text = m.group(1)
        if '"' in code[:m.start()] and code[:m.start()].count('"') % 2:
            continue
        new = str(int(text) + 1) if "." not in text else repr(float(text) * 2 if float(text) else 1.0)
        out.append((n, text, None, text, new, m.start()))
    if s.endswith(";") and not declaration.match(code) and "=" in s or re.match(r"^\s*[\w:.>\-\[\]]+\(.*\);\s*$", code) \
            and not declaration.match(code):
        out.append((n, s, None, code.rstrip("\n"), "", 0))
rng = random.Random(seed)
rng.shuffle(out)
for n, ctx, _, old, new, col in out[:per_file]:
    print("%d\t%d\t%s\t%s" % (n, col, old.replace("\t", " "), new))
EOF
}

# Applies one mutant: line LINE, the first OLD at or after column COL becomes NEW.
apply() {
  python3 - "$@" <<'EOF'
import sys
path, line, col, old, new = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
lines = open(path, encoding="utf-8").read().split("\n")
text = lines[line - 1]
at = text.find(old, col)
if at < 0:
    sys.exit(1)
# An empty NEW for a whole statement drops the line.
lines[line - 1] = "" if not new and old.strip() == text.strip() else text[:at] + new + text[at + len(old):]
open(path, "w", encoding="utf-8").write("\n".join(lines))
EOF
}

killed=0 survived=0 nobuild=0 survivors=()
current="" backup=$(mktemp)
restore() { [[ -n $current ]] && cp "$backup" "$current"; current=""; }
trap 'restore; exit 130' INT TERM
trap restore EXIT

run_mutant() {  # FILE LINE COL OLD NEW
  local file=$1 line=$2 col=$3 old=$4 new=$5 what
  what="$file:$line: '$(echo "$old" | sed 's/^ *//')' -> '$new'"
  cp "$file" "$backup"; current=$file
  if ! apply "$file" "$line" "$col" "$old" "$new"; then restore; return; fi
  if ! ninja -C "$build" -j2 $targets >/dev/null 2>&1; then
    echo "NO-BUILD  $what"; nobuild=$((nobuild + 1))
  elif ctest "${ctest_args[@]}" >/dev/null 2>&1; then
    echo "SURVIVED  $what"; survived=$((survived + 1)); survivors+=("$what")
  else
    echo "KILLED    $what"; killed=$((killed + 1))
  fi
  restore
}

for e in "${explicit[@]}"; do
  file=${e%%@@*} rest=${e#*@@}
  old=${rest%%@@*} new=${rest#*@@}
  line=$(grep -nF -- "$old" "$file" | head -1 | cut -d: -f1)
  [[ -z $line ]] && { echo "not found in $file: $old"; continue; }
  col=$(python3 -c 'import sys; print(open(sys.argv[1]).read().split("\n")[int(sys.argv[2])-1].find(sys.argv[3]))' "$file" "$line" "$old")
  run_mutant "$file" "$line" "$col" "$old" "$new"
done
for file in "$@"; do
  while IFS=$'\t' read -r line col old new; do
    run_mutant "$file" "$line" "$col" "$old" "$new"
  done < <(candidates "$file")
done
ninja -C "$build" -j2 $targets >/dev/null 2>&1  # the build as the sources are
total=$((killed + survived))
echo "score: $killed of $total killed ($nobuild did not build)"
for s in "${survivors[@]}"; do echo "survivor: $s"; done
