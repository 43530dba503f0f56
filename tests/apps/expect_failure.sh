#!/usr/bin/env bash
# Runs "$@", prints its output, and fails (exit 1) if it exited with 0: used
# with ctest's PASS_REGULAR_EXPRESSION to check the error message AND the exit code.
"$@" 2>&1
rc=$?
if [[ $rc -eq 0 ]]; then
  echo "EXIT_ZERO: '$*' succeeded but should have failed"
  exit 1
fi
echo "exit code $rc"
exit 0
