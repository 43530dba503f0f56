#!/usr/bin/env bash
# Runs "$@", prints its output, and fails (exit 1) unless it exited with code
# 1, the apps' code for a refused input: success (0), a crash by a signal
# (128 + N, e.g. 134 for SIGABRT) or any other code is not a clean refusal.
# Used with ctest's PASS_REGULAR_EXPRESSION to check the error message AND the
# exit code.
"$@" 2>&1
rc=$?
echo "exit code $rc"
if [[ $rc -eq 0 ]]; then
  echo "EXIT_ZERO: '$*' succeeded but should have failed"
  exit 1
fi
if [[ $rc -ne 1 ]]; then
  echo "NOT_A_REFUSAL: '$*' ended with code $rc (a signal if > 128), not 1"
  exit 1
fi
exit 0
