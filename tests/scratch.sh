# Sourced by the deck tests after they have read their arguments: stop on
# the first error and work in a scratch folder that is removed on exit.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
