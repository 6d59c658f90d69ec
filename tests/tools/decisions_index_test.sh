#!/bin/sh
# docs/decisions/README.md lists every decision record, and only those that exist.
set -eu
dir="$1/docs/decisions"
status=0
for f in "$dir"/[0-9][0-9][0-9][0-9]-*.md; do
    name=$(basename "$f")
    grep -q "($name)" "$dir/README.md" || { echo "decisions_index: $name is not in README.md" >&2; status=1; }
done
for name in $(grep -o '([0-9][0-9][0-9][0-9]-[^)]*\.md)' "$dir/README.md" | tr -d '()'); do
    [ -f "$dir/$name" ] || { echo "decisions_index: README.md lists $name, which is not there" >&2; status=1; }
done
exit $status
