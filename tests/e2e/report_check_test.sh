#!/usr/bin/env bash
# report/check in a temporary repository of its own: a page measured on an ancestor of HEAD
# passes and says whether src/ changed since; one claiming a made-up commit, a commit of a side
# branch, or no commit at all fails; outside a git checkout the check skips (exit 77).
#
#   tests/e2e/report_check_test.sh PATH/TO/report/check
set -euo pipefail

check=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/report-check.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# This machine's git configuration stays out of the temporary repository.
export GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null
export GIT_AUTHOR_NAME=test GIT_AUTHOR_EMAIL=test@example.invalid
export GIT_COMMITTER_NAME=test GIT_COMMITTER_EMAIL=test@example.invalid

repo="$tmp/repo"
mkdir -p "$repo/report" "$repo/src"
cp "$check" "$repo/report/check"
git() { command git -C "$repo" "$@"; }
commit_all() { git add -A && git commit -q -m "$1" && git rev-parse HEAD; }
claim() { printf '# Report\n\n| | |\n|---|---|\n| commit | `%s`; src/ as committed |\n' "$1" >"$repo/report/README.md"; }
# expect STATUS TEXT WHAT: report/check's exit status, and TEXT in what it said
expect() {
  local status=0 said
  said=$("$repo/report/check" 2>&1) || status=$?
  [[ $status -eq $1 ]] || fail "$3: exit $status, expected $1 (it said: '$said')"
  [[ "$said" == *"$2"* ]] || fail "$3: said '$said', expected it to mention '$2'"
}

git init -q -b main
echo 'int main() {}' >"$repo/src/main.cpp"
measured=$(commit_all "the code")
claim "$measured"
commit_all "the report, measured on the commit before" >/dev/null
expect 0 "unchanged since" "a page measured on HEAD's parent"

echo 'int main() { return 0; }' >"$repo/src/main.cpp"
echo '// new' >"$repo/src/extra.h"
commit_all "src/ changes" >/dev/null
echo 'notes' >"$repo/NOTES"
commit_all "not code" >/dev/null
expect 0 "changed since in 1 commit (2 files)" "a page measured before a change of src/"
echo '// edited' >>"$repo/src/extra.h"
expect 0 "and 1 file there with uncommitted changes" "a page measured before an uncommitted change"
git checkout -q -- src

claim 0123456789abcdef0123456789abcdef01234567
expect 1 "not a commit of this repository" "a page claiming a made-up commit"
git checkout -q -- report
git checkout -q -b side "$measured"
echo '// side' >"$repo/src/side.h"
side=$(commit_all "on a side branch")
git checkout -q main
claim "$side"
expect 1 "not an ancestor of HEAD" "a page claiming a commit of a side branch"
printf '# Report\n\nno table\n' >"$repo/report/README.md"
expect 1 "no '| commit |" "a page without a commit row"

plain="$tmp/plain"
mkdir -p "$plain/report"
cp "$check" "$plain/report/check"
claim "$measured" && cp "$repo/report/README.md" "$plain/report/README.md"
status=0
"$plain/report/check" >/dev/null 2>&1 || status=$?
[[ $status -eq 77 ]] || fail "outside a git checkout: exit $status, expected 77 (skip)"

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "report_check_test: only a commit that is an ancestor of HEAD passes"
