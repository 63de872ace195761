#!/usr/bin/env bash
# The style checks of `make test` (and `make lint`): clang-format (.clang-format) on every tracked
# C++ file, flake8 (.flake8) on every Python file, the extensionless Python scripts and the .cfg
# generators. Fails listing what differs; `clang-format -i FILE` fixes the C++.
set -eo pipefail
cd "$(dirname "$0")/.."
mapfile -t cpp < <(git ls-files '*.cpp' '*.h' '*.hpp')
clang-format --dry-run --Werror "${cpp[@]}"
mapfile -t py < <(git ls-files '*.py' 'cfg/*.cfg'; for f in $(git ls-files 'scripts/*'); do
  [ -f "$f" ] && [[ $f != *.* ]] && head -1 "$f" | grep -q '^#!.*python' && echo "$f"; done)
/usr/bin/python3 -m flake8 --config .flake8 "${py[@]}"
echo "lint: ${#cpp[@]} C++ files formatted, ${#py[@]} Python files clean"
