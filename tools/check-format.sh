#!/usr/bin/env bash
# Fails when a C++ file of the repository differs from clang-format's layout (.clang-format), or
# when a test's name holds a character that ctest cannot pass back to Catch2
# (tools/check_test_names.py).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror
echo "check-format: $(git ls-files '*.cpp' '*.h' | wc -l) files formatted"
git ls-files -z 'tests/*.cpp' | xargs -0 tools/check_test_names.py
