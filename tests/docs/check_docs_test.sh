#!/usr/bin/env bash
# Test: check_docs.py names the page, the block's line and the reason for each kind of fault:
# a fragment that is not in its file, a shell line with an option the command does not have or a
# path that is not in the tree, a whole experiment that does not load, a block without its
# marker, a machine path, an issue number, a link or a path to nothing, a README test command
# that is not .ci/run's.
#   check_docs_test.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src="$1"; bin="$2"
t="$(mktemp -d)"
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/docs" "$t/experiments" "$t/user/controllers" "$t/.ci"
printf '#!/usr/bin/env bash\nscripts/test\n' > "$t/.ci/run"
printf 'line one\nline two\nline three\n' > "$t/experiments/notes.txt"
cat > "$t/README.md" <<'MD'
# test
```sh
scripts/test --release
```
MD
cat > "$t/docs/page.md" <<'MD'
# page

<!-- fragment of experiments/notes.txt -->
```text
line one
line three
```

```sh
build/bin/swarmanoid run experiments/nothere.xml --no-such-flag
```

```xml
<swarmanoid-configuration><framework><experiment length="1" ticks_per_second="abc"/></framework></swarmanoid-configuration>
```

```cpp
int main() {}
```

Built in /work/someone/tree, see issue 12.
See [the missing page](missing.md) and `experiments/gone.xml`; `user/controllers/NAME/` is a placeholder.
MD
set +e
out="$(/usr/bin/python3 "$src/tests/docs/check_docs.py" "$t" "$bin" 2>&1)"
status=$?
set -e
fail() { echo "FAIL: $1"; echo "$out"; exit 1; }
[ "$status" -eq 1 ] || fail "exit status $status, expected 1"
expect() { case "$out" in *"$1"*) ;; *) fail "missing: $1";; esac; }
expect "docs/page.md:4: the \`\`\`text block is marked as a fragment of experiments/notes.txt: its first 1 lines match that file's, then the block has 'line three' where the file has 'line two'"
expect "docs/page.md:9: the \`\`\`sh block: 'build/bin/swarmanoid run experiments/nothere.xml --no-such-flag': --no-such-flag is not an option of \`swarmanoid run\`"
expect "docs/page.md:9: the \`\`\`sh block: 'build/bin/swarmanoid run experiments/nothere.xml --no-such-flag' names experiments/nothere.xml, which is not in the source tree"
expect "docs/page.md:13: the \`\`\`xml block: the experiment does not run (swarmanoid run --ticks 1): swarmanoid: error: docs/page.md:14: <experiment> attribute 'ticks_per_second'"
expect "docs/page.md:17: the \`\`\`cpp block has no marker"
expect "docs/page.md:21: a machine path (/work/...)"
expect "docs/page.md:21: an issue number ('issue 12')"
expect "docs/page.md:22: the link to missing.md names no file of the tree"
expect "docs/page.md:22: \`experiments/gone.xml\` is not in the source tree"
case "$out" in *"NAME"*) fail "a placeholder path was reported";; esac
expect "README.md: its test command is 'scripts/test --release' but .ci/run runs ['scripts/test']: they must be the same"
echo "check_docs: ok"
