# Sourced by the deck tests after they have read their arguments: stop on
# the first error and work in a scratch folder that is removed on exit. A test
# that leaves more behind (a background job) redefines scratch_on_exit, which
# runs first.
set -euo pipefail
work=$(mktemp -d)
scratch_on_exit() { :; }
trap 'scratch_on_exit; rm -rf "$work"' EXIT
cd "$work"
