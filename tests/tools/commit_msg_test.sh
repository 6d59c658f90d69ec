#!/bin/sh
# The commit-msg hook (.githooks/commit-msg): accepts a subject of 72 characters with a body
# after a blank line (ü is one character), refuses 73 characters, an empty subject and a body without the blank line.
set -eu
hook="$1/.githooks/commit-msg"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
s72=$(printf '%072d' 0 | tr 0 a)
expect() {  # expect STATUS TEXT
    printf '%b' "$2" > "$dir/msg"
    if "$hook" "$dir/msg" 2>"$dir/err"; then got=0; else got=1; fi
    if [ "$got" != "$1" ]; then
        echo "commit_msg_test: expected exit $1 for: $2 (got $got: $(cat "$dir/err"))" >&2
        exit 1
    fi
}
expect 0 "$s72\n\nthe detail\n"
expect 0 "short subject\n"
expect 0 "$(printf '%071d' 0 | tr 0 a)ü\n\nü counts as one character, not two bytes\n"
expect 1 "${s72}b\n\nthe detail\n"
expect 1 "\n\nno subject\n"
expect 1 "subject\nbody without a blank line\n"
expect 0 "# a comment git adds\nsubject after it\n"
echo "commit_msg_test: 7 messages as expected"
