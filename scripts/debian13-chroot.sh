#!/usr/bin/env bash
# Runs a command in a fresh Debian 13 (trixie) with a clean clone of this
# repository's HEAD, as a new user on Debian 13 would have it: a
# `debootstrap --variant=minbase trixie` chroot, with ../shared (the test
# models) copied beside the clone when it exists. As root, on Debian 12 or 13.
#
#   scripts/debian13-chroot.sh DIR 'bash scripts/bootstrap.sh && ctest --preset default'
#
# A new DIR is made; a DIR this script made before is used again as it was
# left (so .ci/run can install the chroot's packages while the Debian 12
# part runs). The chroot is left there (its mounts undone) so that a
# failure can be looked at; remove it with `rm -rf DIR` afterwards.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

die() { echo "debian13-chroot: $*" >&2; exit 1; }

[ "$#" -eq 2 ] || die "usage: $0 DIR COMMAND"
dir="$1" command="$2"
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap and chroot)"
marker=root/.illum-debian13-chroot  # written once the chroot and its clone are complete
reuse=false
if [ -e "$dir" ]; then
  [ -f "$dir/$marker" ] || die "$dir exists and is not a chroot this script made; give a new folder"
  reuse=true
fi

if ! $reuse; then
  bash "$root/scripts/install-packages.sh" debootstrap git ||
    die "could not install debootstrap and git on this machine"
  mkdir -p "$dir"
fi
dir="$(cd "$dir" && pwd)"
unmount() {
  for m in "$dir/dev/pts" "$dir/dev" "$dir/proc"; do
    if mountpoint -q "$m"; then umount "$m" || umount -l "$m"; fi
  done
}
trap unmount EXIT

if ! $reuse; then
  echo "debian13-chroot: debootstrap --variant=minbase trixie $dir"
  debootstrap --variant=minbase trixie "$dir" http://deb.debian.org/debian >"$dir.debootstrap.log" 2>&1 ||
    die "could not set up the Debian 13 chroot (debootstrap failed; its log: $dir.debootstrap.log)"
  cp /etc/resolv.conf "$dir/etc/resolv.conf" 2>/dev/null || true
  git clone -q "$root" "$dir/root/illum" || die "could not clone $root into the chroot"
  if [ -d "$root/../shared" ]; then
    cp -a "$root/../shared" "$dir/root/shared" || die "could not copy ../shared into the chroot"
  fi
  touch "$dir/$marker"
fi
mount -t proc proc "$dir/proc" || die "could not mount /proc in the chroot"
mount --bind /dev "$dir/dev" || die "could not bind /dev into the chroot"
mount --bind /dev/pts "$dir/dev/pts" || die "could not bind /dev/pts into the chroot"

echo "debian13-chroot: running in $dir/root/illum: $command"
# A clean environment, as a new user's shell would have: nothing of this
# machine's (a side-loaded driver, say) leaks in.
chroot "$dir" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 ${CI:+CI=$CI} /bin/bash -c "cd /root/illum && $command"
