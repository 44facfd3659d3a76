#!/usr/bin/env bash
# fresh_check.sh (`make fresh-check`): do a new user's first two commands work on a really
# fresh Debian 12?
#
# Contract:
#   - builds a minimal Debian 12 (bookworm) root with debootstrap (--variant=minbase, plus only
#     git and make: what a user needs to get the repository and type `make`), with this
#     machine's apt sources (/etc/apt/sources.list and sources.list.d/*.list|*.sources, and the
#     keyrings they name), so bookworm-security's cargo-web 1.96 and chromium are found, and
#     its local certificate authorities (/usr/local/share/ca-certificates/*.crt), so the
#     package registries can be reached through the same network as here;
#   - mounts /proc, /sys and /dev (with /dev/pts, and a private /dev/shm) into it, copies
#     /etc/resolv.conf, and clones this repository's HEAD into /root/toonflect (committed work
#     only: a file that is not committed is not there);
#   - runs in it, as root with a clean environment: `make setup` (the first, fresh set-up),
#     `make setup` again (idempotence: nothing to do), `make verify`, `make test` (with -rs);
#   - times each step, prints a table, and writes docs/figures/fresh-check.md (and, when every
#     step passed, README.md's sentence between <!-- generated:fresh-check --> markers) (date, machine,
#     command, commit, the versions installed in the root, each step's seconds and result);
#     each step's output goes to build/fresh-check/<step>.log in this checkout;
#   - removes what it mounted and built on every exit (a trap: also when a step fails or on
#     Ctrl-C); it never deletes a folder that still has something mounted under it;
#   - exit 0 when every step passed, 1 when a step failed, 2 when it cannot start (not root,
#     no debootstrap and it cannot be installed).
# Needs root, network to the Debian mirror and the package registries, ~6 GiB in
# ${TOONFLECT_FRESH_DIR:-/var/tmp}, and minutes (see the figure). Not part of .ci/run.
set -uo pipefail
# the whole script is one function, parsed before it runs: editing this file meanwhile cannot
# change a run in progress
main() {
cd "$(dirname "$0")/.."
REPO=$PWD
say() { printf '[fresh-check] %s\n' "$*"; }
die() { echo "fresh-check: $*" >&2; exit 2; }

[ "$(id -u)" = 0 ] || die "needs root (debootstrap, chroot and mounts)"
if ! command -v debootstrap >/dev/null; then
  say "installing debootstrap"
  apt-get install -y -qq -o DPkg::Lock::Timeout=300 --no-install-recommends debootstrap >/dev/null \
    || die "debootstrap is not installed and apt-get install debootstrap failed"
fi
COMMIT=$(git -C "$REPO" rev-parse HEAD) || die "$REPO is not a git checkout"
MIRROR=${TOONFLECT_FRESH_MIRROR:-$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null)}
[ -n "$MIRROR" ] || MIRROR=$(awk '$1 == "deb" && $2 !~ /^\[/ {print $2; exit}' /etc/apt/sources.list 2>/dev/null)
[ -n "$MIRROR" ] || MIRROR=http://deb.debian.org/debian

BASE=${TOONFLECT_FRESH_DIR:-/var/tmp}
mkdir -p "$BASE" || die "cannot make $BASE"
WORK=$(mktemp -d "$BASE/toonflect-fresh.XXXXXX") || die "cannot make a folder in $BASE"
ROOT=$WORK/root
LOGS=$REPO/build/fresh-check
rm -rf "$LOGS"; mkdir -p "$LOGS"

MOUNTS=()          # mount points, in the order mounted
cleanup() {
  local rc=$? m i
  for ((i = ${#MOUNTS[@]} - 1; i >= 0; i--)); do
    m=${MOUNTS[$i]}
    umount -R "$m" 2>/dev/null || umount -lR "$m" 2>/dev/null || echo "fresh-check: could not unmount $m" >&2
  done
  if findmnt -rn -o TARGET | grep -q "^$WORK/"; then
    echo "fresh-check: something is still mounted under $WORK; left it in place (findmnt | grep $WORK)" >&2
  else
    rm -rf --one-file-system "$WORK"
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

mnt() {  # mnt TARGET MOUNT-ARGS...: mount and remember it for cleanup
  local t=$1; shift
  mkdir -p "$t" && mount "$@" "$t" && MOUNTS+=("$t")
}
rbind() {  # rbind SRC TARGET: a recursive bind, made a slave first, so that unmounting it later
  # never propagates to the host's own mounts (without --make-rslave it could)
  mkdir -p "$2" && mount --rbind "$1" "$2" || return 1
  mount --make-rslave "$2" || { echo "fresh-check: mount --make-rslave $2 failed; not unmounting it" >&2; return 1; }
  MOUNTS+=("$2")
}

# STEPS: name, seconds, result, one line each; written into the figure at the end
STEPS=()
step() {  # step NAME COMMAND...: run it, log it, time it
  local name=$1 t0 t1 rc; shift
  say "$name ..."
  t0=$(date +%s.%N)
  "$@" >"$LOGS/$name.log" 2>&1
  rc=$?
  t1=$(date +%s.%N)
  local secs; secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.0f", b - a}')
  local res="ok"; [ $rc -eq 0 ] || res="FAIL (exit $rc; build/fresh-check/$name.log)"
  STEPS+=("$name"$'\t'"$secs"$'\t'"$res")
  say "$name: ${secs} s, $res"
  [ $rc -eq 0 ] || tail -n 15 "$LOGS/$name.log" | sed 's/^/    /' >&2
  return $rc
}

in_root() {  # in_root COMMAND: a login-like root shell in the clone, with nothing of ours in the environment
  chroot "$ROOT" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/toonflect && $1"
}

prepare_root() {
  rm -f "$ROOT/etc/apt/sources.list"
  local f k
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    cp "$f" "$ROOT$f"
    # the keyrings a source names (Signed-By: / [signed-by=...]) come along
    for k in $(grep -oE '(Signed-By:[[:space:]]*|signed-by=)/[^] ]+' "$f" | sed -E 's/^(Signed-By:[[:space:]]*|signed-by=)//'); do
      [ -f "$k" ] && [ ! -e "$ROOT$k" ] && mkdir -p "$(dirname "$ROOT$k")" && cp "$k" "$ROOT$k"
    done
  done
  cp -a /etc/apt/trusted.gpg.d/. "$ROOT/etc/apt/trusted.gpg.d/" 2>/dev/null || true
  cp /etc/resolv.conf "$ROOT/etc/resolv.conf"
  # this machine's own certificate authorities (Debian's place for them: a TLS-inspecting
  # proxy's CA, say), so the registries answer in the root as they do here; the root's
  # ca-certificates (installed by setup) adds them to its bundle
  if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
    mkdir -p "$ROOT/usr/local/share/ca-certificates" && cp /usr/local/share/ca-certificates/*.crt "$ROOT/usr/local/share/ca-certificates/"
    [ ! -x "$ROOT/usr/sbin/update-ca-certificates" ] || chroot "$ROOT" update-ca-certificates >/dev/null
  fi
  mnt "$ROOT/proc" -t proc proc &&
  rbind /sys "$ROOT/sys" && rbind /dev "$ROOT/dev" &&
  mnt "$ROOT/dev/shm" -t tmpfs -o mode=1777 shm &&
  git clone -q --no-local "$REPO" "$ROOT/root/toonflect" && git -C "$ROOT/root/toonflect" checkout -q "$COMMIT"
}

say "root: $ROOT (Debian 12 from $MIRROR); repository: $COMMIT"
LOAD0=$(cut -d' ' -f1 /proc/loadavg)
failed=0
if step debootstrap debootstrap --variant=minbase --include=git,make bookworm "$ROOT" "$MIRROR" &&
   step prepare prepare_root &&
   step setup in_root "make setup"; then
  step setup-again in_root 'out=$(make -s setup) && [ -z "$out" ] || { echo "a second set-up did something:"; echo "$out"; exit 1; }' || failed=1
  step verify in_root "make verify" || failed=1
  step test in_root "make test PYTEST_ARGS=-rs" || failed=1     # -rs: why each skipped test skipped
else
  failed=1
fi

# what the fresh set-up installed, for the figure
VERSIONS=$(in_root 'for p in rustc-web cargo-web nodejs npm chromium python3 mesa-vulkan-drivers; do
  v=$(dpkg-query -W -f="\${Version}" $p 2>/dev/null) && printf "%s %s; " $p "$v"; done' 2>/dev/null)

say "steps (seconds):"
for l in "${STEPS[@]}"; do IFS=$'\t' read -r n s r <<<"$l"; printf '    %-12s %6s  %s\n' "$n" "$s" "$r"; done
SUMMARY=$(grep -E '^=* ?[0-9]+ (passed|failed)' "$LOGS/test.log" 2>/dev/null | tail -1)
SKIPS=$(grep -E '^SKIPPED' "$LOGS/test.log" 2>/dev/null)
STEPS_TSV=$(printf '%s\n' "${STEPS[@]}") COMMIT=$COMMIT MIRROR=$MIRROR VERSIONS=${VERSIONS%; } \
LOAD="$LOAD0, $(cut -d' ' -f1 /proc/loadavg)" SUMMARY=$SUMMARY SKIPS=$SKIPS \
python3 - "$REPO" <<'EOF' || echo "fresh-check: could not write docs/figures/fresh-check.md" >&2
import os, sys
from pathlib import Path
root = Path(sys.argv[1])
sys.path.insert(0, str(root / "bench"))
from _common import figure_header, machine          # stdlib only: no .venv needed
import datetime
steps = [l.split("\t") for l in os.environ["STEPS_TSV"].splitlines() if l]
what = {"debootstrap": "debootstrap --variant=minbase --include=git,make bookworm (a new Debian 12 root)",
        "prepare": "this machine's apt sources, mounts, git clone of HEAD",
        "setup": "`make setup`: the first set-up (Debian packages, Rust build, .venv, npm)",
        "setup-again": "`make setup` again: nothing to do, prints nothing",
        "verify": "`make verify`: build the pack, render and compare every scene on every runtime",
        "test": "`make test`: the test suite"}
meta = {"date": datetime.date.today().isoformat(), "command": "make fresh-check", "machine": machine(),
        "versions": {"installed in the root": os.environ.get("VERSIONS") or "(unknown)"}}
lines = figure_header("A fresh Debian 12: set-up, verify and test", "scripts/fresh_check.sh", meta,
                      " (shared with other work: load average (1 min) at the start and the end " + os.environ["LOAD"] + ")")
lines[4:4] = [f"Commit: {os.environ['COMMIT']}; Debian mirror {os.environ['MIRROR']} with this machine's apt sources."]
lines += ["| step | what | seconds | result |", "| --- | --- | --- | --- |"]
lines += [f"| {n} | {what.get(n, n)} | {s} | {r} |" for n, s, r in steps]
total = sum(int(s) for _, s, _ in steps)
lines += [f"| total | | {total} | |", ""]
if os.environ.get("SUMMARY"):
    lines += [f"The test suite in the root: {os.environ['SUMMARY'].strip('= ')}."]
    skips = os.environ.get("SKIPS", "").splitlines()
    lines += ["Skipped there, and why:" if skips else "Nothing was skipped."] + [f"- `{l}`" for l in skips] + [""]
(root / "docs" / "figures" / "fresh-check.md").write_text("\n".join(lines))
print("[fresh-check] wrote docs/figures/fresh-check.md")
# README's sentence on how long a fresh set-up took: the region between the markers, from
# the same numbers, so the two are committed together and never disagree
sec = {n: s for n, s, _ in steps}
ok = all(r == "ok" for _, _, r in steps)
readme = root / "README.md"
text = readme.read_text()
a, b = "<!-- generated:fresh-check -->", "<!-- /generated:fresh-check -->"
if a in text and b in text and ok:
    body = (f"the first set-up took {sec.get('setup', '?')} s (most of it apt and the Rust build), the second "
            f"{sec.get('setup-again', '?')} s, verify {sec.get('verify', '?')} s and the test suite {sec.get('test', '?')} s")
    head, rest = text.split(a, 1)
    readme.write_text(head + a + body + b + rest.split(b, 1)[1])
    print("[fresh-check] wrote README.md's fresh-check sentence")
elif not ok:
    print("[fresh-check] a step failed: README.md's fresh-check sentence left as it was")
EOF
exit $failed
}
main "$@"
