#!/usr/bin/env bash
# The input bombs of issue 10, each given to a release `lightc check` under
# `/usr/bin/time -v`: exit code, wall and CPU time, peak RSS, the error's kind (its
# first line) and the message's size, as the Markdown table of
# docs/spec-format.md ("Limits").
#
#   cargo build --release -p lightc-cli && fuzz/bombs.sh [path/to/lightc]
#
# Each bomb is also checked for its error kind and a message under 4 KB in
# the suite (tests/it/spec_errors.rs, issue_10_case_5_and_6_*); time and
# memory are measured here, not asserted.
set -euo pipefail
cd "$(dirname "$0")/.."
lightc="${1:-target/release/lightc}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

# repeat TEXT N: TEXT written N times, no newline.
# (yes ends on SIGPIPE, which pipefail would count as a failure.)
repeat() { (set +o pipefail; yes "$1" | head -n "$2" | tr -d '\n'); }

bomb() { # NAME FILE [stdin]
    local name="$1" file="$2" out="$dir/out" timing="$dir/time"
    local code=0
    if [ "${3:-}" = stdin ]; then
        /usr/bin/time -v "$lightc" check - <"$file" >"$dir/stdout" 2>"$out" || code=$?
    else
        /usr/bin/time -v "$lightc" check "$file" >"$dir/stdout" 2>"$out" || code=$?
    fi
    # /usr/bin/time appends its report to stderr; split it off the message.
    grep -E '^\s(User time|System time|Elapsed|Maximum resident|Command exited)' "$out" >"$timing" || true
    sed -i -E '/^(\s(Command being timed|User time|System time|Percent of CPU|Elapsed|Average|Maximum resident|Major|Minor|Voluntary|Involuntary|Swaps|File system|Socket|Signals|Page size|Exit status)|Command exited)/d' "$out"
    local wall cpu rss bytes first
    cpu="$(awk -F': ' '/User time|System time/ { t += $2 } END { printf "%.2f s", t }' "$timing")"
    wall="$(sed -nE 's/.*Elapsed.*: (.*)/\1/p' "$timing")"
    rss="$(sed -nE 's/.*Maximum resident set size \(kbytes\): (.*)/\1/p' "$timing")"
    bytes="$(wc -c <"$out")"
    first="$(head -n 1 "$out" | cut -c1-70)"
    [ "$code" = 0 ] && first="$(head -n 1 "$dir/stdout" | cut -c1-70)"
    printf '| %s | %s | %s | %s | %s | %.1f MB | %s B | %s |\n' \
        "$name" "$(wc -c <"$file")" "$code" "$wall" "$cpu" "$(awk "BEGIN { print $rss / 1000 }")" "$bytes" "$first"
}

repeat '(' 100000 >"$dir/paren.ron"
repeat '[' 100000 >"$dir/bracket.ron"
{ printf 'Scene('; repeat 'front: (' 100000; } >"$dir/fields.ron"
{ printf 'Scene(lights: ['; repeat '(position: (1, 2, 3, 1)), ' 1000000; printf '])'; } >"$dir/lights.ron"
{ printf 'Scene(lights: ['; repeat '(),' 1000000; printf '])'; } >"$dir/empty_lights.ron"
{ printf 'Scene(dynamic: ["'; head -c 52428800 /dev/zero | tr '\0' a; printf '"])'; } >"$dir/string.ron"
{ printf 'Scene() // '; head -c 52428800 /dev/zero | tr '\0' x; } >"$dir/file.ron"
{ printf 'Scene(lights: ['; repeat '(),' 300000; printf '])'; } >"$dir/under_size.ron"
# Under the 1 MiB limit (1 048 576 bytes): what locating an error costs.
{ printf 'Scene(dynamic: ["'; head -c 1048476 /dev/zero | tr '\0' a; printf '"])'; } >"$dir/string_1mb.ron"
{ printf 'Scene(lights: ['; repeat '(position: (1, 2, 3, 1)), ' 30; printf '], '
  head -c 1046576 /dev/zero | tr '\0' x; printf ': 1)'; } >"$dir/field_1mb.ron"
texels() { printf 'Scene(shading: PerFragment, textures: (diffuse: Texels(size: (256, 256), texels: ['
  repeat '(0,0,0,1),' 65536; printf '])%s))' "$1"; }
texels ', colour: 1' >"$dir/texels_bad.ron"
texels '' >"$dir/texels.ron"

echo "| bomb | bytes | exit | wall (m:ss) | CPU (user + sys) | peak RSS | message | first line |"
echo "|---|---|---|---|---|---|---|---|"
bomb '`(` x 10^5, unclosed' "$dir/paren.ron"
bomb '`[` x 10^5, unclosed' "$dir/bracket.ron"
bomb '`Scene(front: (front: (...` 10^5 deep, unclosed' "$dir/fields.ron"
bomb '10^6 lights on one line' "$dir/lights.ron"
bomb '10^6 empty lights on one line' "$dir/empty_lights.ron"
bomb 'a 50 MB string' "$dir/string.ron"
bomb 'a 50 MB file' "$dir/file.ron"
bomb 'a 50 MB file on standard input' "$dir/file.ron" stdin
bomb '3 x 10^5 empty lights, under the size limit' "$dir/under_size.ron"
bomb 'a 1 MB string, under the size limit' "$dir/string_1mb.ron"
bomb 'an unknown 1 MB field name at the end of one line' "$dir/field_1mb.ron"
bomb 'a 256 x 256 `Texels` map, then an unknown field' "$dir/texels_bad.ron"
bomb 'the same map, valid (for comparison)' "$dir/texels.ron"
