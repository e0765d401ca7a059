#!/usr/bin/env bash
# docs/cli.md's reference part is every command's --help, verbatim: fail when it is out of date
# (run scripts/update_cli_doc.sh build/dancecut to refresh it).
. "$(dirname "$0")/lib.sh"
doc="$SRC/docs/cli.md"
[ -f "$doc" ] || { fail "docs/cli.md is missing"; finish; }
"$SRC/scripts/update_cli_doc.sh" "$DC" --print > "$TMP/gen" || fail "update_cli_doc.sh --print failed"
awk '/^<!-- BEGIN GENERATED/{on=1} on{print} /^<!-- END GENERATED -->/{on=0}' "$doc" > "$TMP/doc"
if diff -u "$TMP/doc" "$TMP/gen" > "$TMP/diff"; then
  pass "docs/cli.md matches every command's --help"
else
  fail "docs/cli.md is out of date (run scripts/update_cli_doc.sh build/dancecut):"
  head -40 "$TMP/diff" >&2
fi
# Every subcommand appears in the hand-written overview too.
for cmd in $("$DC" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1}'); do
  awk '/^<!-- BEGIN GENERATED/{exit} {print}' "$doc" | grep -q "dancecut $cmd" \
    && pass "overview mentions $cmd" || fail "docs/cli.md's overview does not mention 'dancecut $cmd'"
done
finish
