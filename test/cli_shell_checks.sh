#!/bin/sh
# The command-line checks that need a shell: empty arguments, values echoed escaped and cut,
# SIGTERM and SIGHUP while an output is written, two runs writing one file at once, and outputs
# into a pipe. Usage: cli_shell_checks.sh TOOL MESH WORKDIR (MESH: a small valid mesh, .off).
tool=$1 mesh=$2 work=$3
failures=0
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# expect RC REGEX ARGS...: the exit code and a line of stderr+stdout matching REGEX (grep -E)
expect() {
  rc=$1 regex=$2
  shift 2
  "$tool" "$@" > out.txt 2>&1
  got=$?
  [ "$got" = "$rc" ] || fail "exit code $got, expected $rc: $tool $*"
  grep -Eq -- "$regex" out.txt || { fail "no line matches '$regex': $tool $*"; cat out.txt; }
}

# empty arguments are usage errors, not absent values
expect 2 "an empty argument where a mesh file or an option was expected" ""
for option in --out --field --cancel-cones --report --density; do
  expect 2 "option $option needs a value, not an empty argument" "$mesh" "$option" ""
done

# values are echoed on one line, control characters escaped, at most 200 bytes of them
"$tool" --field "$(printf 'bad\nfield\033[31m')" > out.txt 2>&1
[ $? = 2 ] || fail "a field with a newline: exit code not 2"
[ "$(wc -l < out.txt)" = 1 ] || fail "a field with a newline: not one line"
grep -Fq "unknown field 'bad\\nfield\\x1b[31m'" out.txt || { fail "the field is not shown escaped"; cat out.txt; }
long=$(head -c 100000 /dev/zero | tr '\0' 'a')
"$tool" --texture "$long" > out.txt 2>&1
[ "$(wc -c < out.txt)" -lt 400 ] || fail "a 100 kB value is echoed whole ($(wc -c < out.txt) bytes)"
grep -q "aaa\.\.\.'" out.txt || fail "a long value is not cut with '...'"

# --report into a pipe is written directly
"$tool" "$mesh" --report /dev/stdout | cat > piped.txt
grep -q '"failed_checks": \[\]' piped.txt || fail "--report /dev/stdout | cat: no report in the pipe"
grep -q '^wrote /dev/stdout' piped.txt || fail "--report /dev/stdout | cat: 'wrote /dev/stdout' missing"

# SIGTERM and SIGHUP while a large output is written: no temporary is left, the file is absent
# (SIGINT is ignored by a job a script starts in the background; test_output sends it)
for signal in TERM HUP; do
  rm -f big.obj big.obj.part-*
  "$tool" --tessellated big.obj --tessellation 200 > /dev/null 2>&1 &
  pid=$!
  i=0
  while [ $i -lt 600 ] && ! ls big.obj.part-* > /dev/null 2>&1; do sleep 0.05; i=$((i + 1)); done
  ls big.obj.part-* > /dev/null 2>&1 || fail "SIG$signal: no temporary seen while writing"
  kill -$signal $pid
  wait $pid 2> /dev/null
  ls big.obj.part-* > /dev/null 2>&1 && fail "SIG$signal: a temporary is left: $(ls big.obj.part-*)"
  [ -e big.obj ] && fail "SIG$signal: big.obj exists though its run was stopped"
done

# two runs writing the same file at once: each exits 0 and the file is one run's output, whole
"$tool" "$mesh" --out a.obj --density 3 > /dev/null 2>&1 || fail "run A alone"
"$tool" "$mesh" --out b.obj --density 5 > /dev/null 2>&1 || fail "run B alone"
for round in 1 2 3; do
  "$tool" "$mesh" --out same.obj --density 3 > /dev/null 2>&1 & a=$!
  "$tool" "$mesh" --out same.obj --density 5 > /dev/null 2>&1 & b=$!
  wait $a || fail "concurrent run A failed"
  wait $b || fail "concurrent run B failed"
  cmp -s same.obj a.obj || cmp -s same.obj b.obj || fail "concurrent runs: same.obj is neither run's output (round $round)"
  ls same.obj.part* > /dev/null 2>&1 && fail "concurrent runs: a temporary is left"
done

[ $failures = 0 ] && echo "all shell checks passed"
exit $failures
