#!/usr/bin/env bash
# The compose deployment for real (issue 10 item 1): deploy/docker-compose.yml
# run in containers on this machine, its lockstep table checked against the
# in-process one, then everything taken down again.
#
#   sudo scripts/compose_test.sh           # as root: rootful podman
#   LAMAS_CONTAINER_TESTS=1 ctest --test-dir build -L containers
#
# What it does, in order:
#  1. installs podman, runc, netavark, aardvark-dns, debootstrap and
#     docker-compose from Debian when missing (scripts/install_missing.sh);
#  2. podman with its own configuration: runtime runc (crun refuses this kind
#     of machine's cgroup layout), the hard nofile limit as the containers'
#     default (they may not raise it), netavark networks; images in the cache
#     folder, run state in a state folder, the host's /var/lib/containers and
#     /etc/containers/networks untouched;
#  3. the base image debian:12 when it is missing: debootstrap --variant=minbase
#     bookworm from the archive URL in the host's apt sources, imported into podman;
#     no registry is contacted, ever (--pull=never, up --no-build);
#  4. the project image from deploy/Dockerfile (its runtime stage must be at most
#     LAMAS_IMAGE_MAX_MB); with LAMAS_COMPOSE_REBUILD=1 also a rebuild after a
#     one-line source change, to show that the package layers are reused;
#  5. the in-process table hash: `lamas train` in the image, no network;
#  6. `docker-compose up --scale walker=N` for every N of LAMAS_COMPOSE_SCALES on
#     the compose file's internal bridge network (Discovery Server profile), and
#     once more with N=LAMAS_COMPOSE_KILL_SCALE where one walker and the store are
#     killed (kill -9) a third of the way through the run (compose restarts the
#     store, which resumes from its checkpoint): every summary.json must have
#     the in-process table_sha256;
#  7. on every exit path: compose projects down, containers, pods, networks and
#     volumes removed, the podman service stopped (by its pid), the NETAVARK*
#     iptables chains it made deleted, net.ipv4.ip_forward as it was, the state
#     folder removed; then it checks that nothing is left.
#
# Environment (all optional):
#   LAMAS_COMPOSE_CACHE      images, kept between runs so that a second run is warm
#                            (default /var/cache/lamas-compose; rm -rf it to start cold)
#   LAMAS_COMPOSE_STATE      podman's run state, removed at the end (default /run/lamas-compose;
#                            podman records it in the cache: keep one state path per cache)
#   LAMAS_COMPOSE_SCALES     walker counts of the plain runs (default "2 5")
#   LAMAS_COMPOSE_KILL_SCALE walker count of the run with kills (default 2; "" skips it)
#   LAMAS_COMPOSE_DOMAIN     DDS domain of the containers (default 77)
#   LAMAS_COMPOSE_TIMEOUT    seconds one compose run may take (default 300)
#   LAMAS_COMPOSE_REBUILD    1: also time a rebuild after a source change
#   LAMAS_IMAGE_MAX_MB       largest acceptable image (default 300)
#   LAMAS_COMPOSE_KEEP_LOGS  1: keep the logs folder also when the test passes
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD

cache=${LAMAS_COMPOSE_CACHE:-/var/cache/lamas-compose}
state=${LAMAS_COMPOSE_STATE:-/run/lamas-compose}
scales=${LAMAS_COMPOSE_SCALES:-2 5}
kill_scale=${LAMAS_COMPOSE_KILL_SCALE-2}
domain=${LAMAS_COMPOSE_DOMAIN:-77}
run_timeout=${LAMAS_COMPOSE_TIMEOUT:-300}
max_mb=${LAMAS_IMAGE_MAX_MB:-300}
image=localhost/lamas:latest
base_image=docker.io/library/debian:12
compose_file=$repo/deploy/docker-compose.yml

say() { echo "compose_test: $*" >&2; }
die() { say "FAILED: $*"; exit 1; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

[[ $(id -u) -eq 0 ]] || die "run as root: the test uses rootful podman (sudo $0)"
script_start=$(now)

# 1. packages
scripts/install_missing.sh compose-test podman runc netavark aardvark-dns debootstrap docker-compose \
  iptables curl python3 util-linux

mkdir -p "$cache"
exec 9>"$cache/lock"
flock -n 9 || die "another compose_test.sh uses $cache (its lock $cache/lock is held)"
logs=$(mktemp -d /tmp/lamas-compose-logs.XXXXXX)

# 2. podman's configuration (reference: shared/reference/containers-and-interop.md)
write_config() {
  local nofile nproc
  nofile=$(ulimit -Hn)
  nproc=$(ulimit -Hu)
  [[ $nproc == unlimited || $nproc -gt 32768 ]] && nproc=32768
  cat >"$state/containers.conf" <<EOF
[containers]
default_ulimits = ["nofile=$nofile:$nofile", "nproc=$nproc:$nproc"]

[network]
network_backend = "netavark"
network_config_dir = "$state/networks"

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
tmp_dir = "$state/libpod"
# file locks in tmp_dir, not /dev/shm/libpod_lock
lock_type = "file"
EOF
  cat >"$state/storage.conf" <<EOF
[storage]
driver = "overlay"
graphroot = "$cache/storage"
runroot = "$state/storage"
EOF
}
export CONTAINERS_CONF=$state/containers.conf CONTAINERS_STORAGE_CONF=$state/storage.conf

# What a run changes on the host, as it was before: kept in $state/host-before,
# so that the next run puts right a run that was killed with SIGKILL.
chain_tables=(iptables/filter iptables/nat iptables/mangle ip6tables/filter ip6tables/nat ip6tables/mangle)
aardvark_dir=/run/containers/networks/aardvark-dns # netavark's; podman 4.3 cannot move it
netavark_chains() {                                # TOOL TABLE: its NETAVARK* chains
  "$1" -t "$2" -S 2>/dev/null | awk '$1 == "-N" && $2 ~ /^NETAVARK/ { print $2 }' | sort
}
link_names() { ip -o link show | awk -F': ' '{ print $2 }' | sed 's/@.*//' | sort; }
record_host() {
  local tt
  declare -gA chains_before=()
  for tt in "${chain_tables[@]}"; do chains_before[$tt]=$(netavark_chains "${tt%/*}" "${tt#*/}"); done
  ip_forward_before=$(sysctl -n net.ipv4.ip_forward)
  links_before=$(link_names)
  run_containers_before=$([[ -e /run/containers ]] && echo yes || echo no)
  declare -p chains_before ip_forward_before links_before run_containers_before >"$state/host-before"
}

# The processes podman started that outlive their parent (conmon, cleanup):
# those whose command line names the state folder. Builtins only, so that the
# loop does not find itself.
state_pids() {
  local p args
  for p in /proc/[0-9]*; do
    mapfile -d "" args 2>/dev/null <"$p/cmdline" || continue
    [[ ${args[*]} != *"$state"* ]] || echo "${p#/proc/}"
  done
}

remove_new_chains() { # the NETAVARK* chains that were not there before, with the jumps to them
  local tt tool table new re
  for tt in "${chain_tables[@]}"; do
    tool=${tt%/*} table=${tt#*/}
    new=$(comm -13 <(echo "${chains_before[$tt]}") <(netavark_chains "$tool" "$table") | sed '/^$/d')
    [[ -n $new ]] || continue
    re="^($(paste -sd'|' <<<"$new"))\$"
    "$tool" -t "$table" -S | awk -v re="$re" '$1 == "-A" && $2 !~ re {
        for (i = 3; i < NF; i++) if ($i == "-j" && $(i + 1) ~ re) { sub(/^-A /, "-D "); print; next } }' |
      while read -r rule; do xargs "$tool" -t "$table" <<<"$rule"; done
    while read -r chain; do "$tool" -t "$table" -F "$chain"; done <<<"$new"
    while read -r chain; do "$tool" -t "$table" -X "$chain"; done <<<"$new"
  done
}

service_pid=
projects=()
dc() { docker-compose -f "$compose_file" "$@"; }

# Takes down all that the run made (or the leftovers of a killed run) and puts
# the host back as host-before says; prints what it could not.
teardown() {
  local p tt
  if [[ -n $service_pid ]]; then
    for p in "${projects[@]}"; do
      DOCKER_HOST=unix://$state/podman.sock dc -p "$p" down -v --remove-orphans -t 5 >>"$logs/down.log" 2>&1
    done
    kill "$service_pid" 2>/dev/null
    wait "$service_pid" 2>/dev/null
  fi
  if [[ -f $state/containers.conf ]]; then
    podman rm -a -f -t 0 >>"$logs/down.log" 2>&1
    podman pod rm -a -f >>"$logs/down.log" 2>&1
    podman network prune -f >>"$logs/down.log" 2>&1
    podman volume prune -f >>"$logs/down.log" 2>&1
  fi
  for p in $(state_pids); do kill "$p" 2>/dev/null; done
  for _ in $(seq 50); do [[ -z $(state_pids) ]] && break; sleep 0.1; done
  for p in $(state_pids); do kill -9 "$p" 2>/dev/null; done
  # aardvark-dns serves every netavark network of the host: it is ours when
  # it serves nothing but our (now removed) networks.
  if [[ -f $aardvark_dir/aardvark.pid && -z $(find "$aardvark_dir" -mindepth 1 ! -name aardvark.pid ! -name 'lamasct-*') ]]; then
    p=$(<"$aardvark_dir/aardvark.pid")
    [[ ! $p =~ ^[0-9]+$ ]] || kill "$p" 2>/dev/null
    rm -f "$aardvark_dir"/lamasct-* "$aardvark_dir/aardvark.pid"
  fi
  # Mounts of the run (container root file systems, the containers' /dev/shm).
  awk -v s="$state" -v c="$cache/" 'index($2, s) == 1 || index($2, c) == 1 { print $2 }' /proc/mounts |
    sort -r | while read -r m; do umount -l "$m"; done
  if [[ -n ${ip_forward_before:-} ]]; then
    comm -13 <(echo "$links_before") <(link_names) | grep -E '^(podman|veth)' |
      while read -r l; do ip link delete "$l"; done
    remove_new_chains
    sysctl -qw net.ipv4.ip_forward="$ip_forward_before"
    [[ $run_containers_before == yes || -f $aardvark_dir/aardvark.pid ]] || rm -rf /run/containers
  fi
  rm -rf "$state"
  [[ -z ${rootfs:-} ]] || rm -rf "$rootfs"
  # What must not be left.
  [[ -z $(state_pids) ]] || echo "processes $(state_pids | paste -sd' ')"
  if [[ -n ${ip_forward_before:-} ]]; then
    for tt in "${chain_tables[@]}"; do
      [[ $(netavark_chains "${tt%/*}" "${tt#*/}") == "${chains_before[$tt]}" ]] || echo "$tt NETAVARK chains"
    done
    [[ $(sysctl -n net.ipv4.ip_forward) == "$ip_forward_before" ]] || echo "net.ipv4.ip_forward"
  fi
  ! grep -qF -e "$state" -e "$cache/" /proc/mounts || echo "mounts under $state or $cache"
}

on_exit() {
  local rc=$? left p
  set +e
  trap - EXIT INT TERM
  if ((rc)) && [[ -n $service_pid ]]; then
    for p in "${projects[@]}"; do
      { dc -p "$p" ps && dc -p "$p" logs --no-color --timestamps; } >"$logs/failed-$p.log" 2>&1
    done
  fi
  left=$(teardown | paste -sd',')
  if [[ -n $left ]]; then
    say "left behind: $left"
    ((rc)) || rc=1
  fi
  if ((rc)) || [[ -n ${LAMAS_COMPOSE_KEEP_LOGS:-} ]]; then
    say "logs: $logs"
  else
    rm -rf "$logs"
  fi
  exit "$rc"
}

if [[ -e $state ]]; then
  # The lock was free, so the run that left it is gone (the daemons it started
  # do not hold the lock: they run with fd 9 closed).
  say "cleaning up after a run that was killed ($state)"
  [[ ! -f $state/host-before ]] || source "$state/host-before"
  left=$(
    set +e
    teardown | paste -sd','
  )
  [[ -z $left ]] || die "could not clean up after the killed run: $left"
fi
mkdir -p "$state"
write_config
record_host
trap on_exit EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# 3. the base image
base_s=cached
if ! podman image exists "$base_image"; then
  url=$(awk '
      /^[[:space:]]*$/ { if (uri != "" && suites ~ /(^| )bookworm( |$)/) { print uri; exit } uri = ""; suites = ""; next }
      $1 == "URIs:" { uri = $2 }
      $1 == "Suites:" { $1 = ""; suites = $0 " " }
      END { if (uri != "" && suites ~ /(^| )bookworm( |$)/) print uri }' /etc/apt/sources.list.d/*.sources 2>/dev/null |
    head -n1)
  [[ -n $url ]] || url=$(awk '$1 == "deb" && $3 == "bookworm" { print $2; exit }' /etc/apt/sources.list 2>/dev/null)
  [[ -n $url ]] || die "no bookworm archive in /etc/apt/sources.list.d/*.sources or /etc/apt/sources.list"
  say "making $base_image with debootstrap from $url"
  t=$(now)
  rootfs=$(mktemp -d /var/tmp/lamas-rootfs.XXXXXX)
  debootstrap --variant=minbase bookworm "$rootfs" "$url" >"$logs/debootstrap.log" 2>&1 ||
    die "debootstrap failed, see $logs/debootstrap.log"
  # apt in the image uses the host's sources.
  rm -f "$rootfs/etc/apt/sources.list"
  cp /etc/apt/sources.list.d/*.sources "$rootfs/etc/apt/sources.list.d/" 2>/dev/null ||
    cp /etc/apt/sources.list "$rootfs/etc/apt/sources.list"
  rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/lib/apt/lists/*
  tar -C "$rootfs" -c . | podman import --change 'CMD ["bash"]' - "$base_image" >"$logs/import.log" 2>&1
  rm -rf "$rootfs"
  rootfs=
  base_s="$(since "$t") s"
fi

# 4. the project image
build() {  # CONTEXT TAG LOG
  podman build --pull=never --layers -f "$1/deploy/Dockerfile" --ignorefile "$1/deploy/Dockerfile.dockerignore" \
    -t "$2" "$1" >"$3" 2>&1 || { tail -n 30 "$3" >&2; die "podman build failed, see $3"; }
}
build_kind() { # LOG: how many of the build's steps were reused
  local cached steps
  cached=$(grep -c '^--> Using cache' "$1" || true)
  steps=$(grep -E '^(\[[0-9]+/[0-9]+\] )?STEP [0-9]+/[0-9]+: ' "$1" | grep -vc ': FROM ' || true)
  echo "$cached of $steps steps from the cache"
}
say "building $image"
t=$(now)
build "$repo" "$image" "$logs/build.log"
build_s=$(since "$t")
build_what=$(build_kind "$logs/build.log")
size_b=$(podman image inspect --format '{{.Size}}' "$image")
size_mb=$((size_b / 1000000))
((size_mb <= max_mb)) || die "the image is $size_mb MB, more than $max_mb MB (podman history $image)"

rebuild_s='' rebuild_what=''
if [[ -n ${LAMAS_COMPOSE_REBUILD:-} ]]; then
  say "rebuilding after a source change"
  src=$logs/src
  mkdir -p "$src"
  git ls-files -z --cached --others --exclude-standard | grep -zv '^build' | xargs -0 cp --parents -t "$src"
  echo "// a source change (compose_test.sh rebuild timing)" >>"$src/services/lamas/main.cpp"
  t=$(now)
  build "$src" localhost/lamas:rebuild-check "$logs/rebuild.log"
  rebuild_s=$(since "$t")
  rebuild_what=$(build_kind "$logs/rebuild.log")
  podman rmi localhost/lamas:rebuild-check >/dev/null
  rm -rf "$src"
fi

# 5. the in-process table
expected=$(podman run --rm --network none "$image" lamas train --game gg1 --algorithm proposed --episodes 1000 \
  --seed 1 --a 0.05 --b 0 --K 1 --dummies max --runs 1 --quiet --json |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["table_sha256"])')
say "in-process table_sha256 $expected"

# 6. the compose runs
sock=$state/podman.sock
podman system service --time=0 "unix://$sock" >"$logs/service.log" 2>&1 9>&- &
service_pid=$!
export DOCKER_HOST=unix://$sock
deadline=$((SECONDS + 30))
until curl -sf --unix-socket "$sock" http://d/_ping >/dev/null 2>&1; do
  kill -0 "$service_pid" 2>/dev/null || die "podman system service exited, see $logs/service.log"
  ((SECONDS < deadline)) || die "podman system service did not answer on $sock within 30 s"
  sleep 0.2
done

inspect() { podman inspect --format "$2" "$1" 2>/dev/null; }
containers() { dc -p "$1" ps -q "$2"; } # PROJECT SERVICE: its container ids
summary_field() {                       # FILE PYTHON-EXPRESSION-OF-s
  python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# The referee's steps so far, from its metrics (port 9465, compose file), read
# inside its network namespace: the network is internal.
referee_steps() {
  local pid
  pid=$(inspect "$1" '{{.State.Pid}}')
  [[ $pid =~ ^[0-9]+$ && $pid -gt 1 ]] || { echo 0; return; }
  nsenter -t "$pid" -n curl -sf --max-time 2 http://127.0.0.1:9465/metrics 2>/dev/null |
    awk '$1 == "lamas_referee_steps_total" { n = int($2) } END { print n + 0 }'
}

# main_pid CONTAINER: the pid of its main process, from the runtime's pid file
# (podman inspect's State.Pid reads 0 now and then while another container of
# the project restarts).
main_pid() {
  local pid=''
  pid=$(cat "$state/storage/overlay-containers/$1/userdata/pidfile" 2>/dev/null) || true
  [[ $pid =~ ^[0-9]+$ && $pid -gt 1 && -e /proc/$pid ]] || return 1
  echo "$pid"
}

kill_main() { # CONTAINER WHAT: kill -9 its main process (a crash: compose restarts it)
  local pid
  pid=$(main_pid "$1") || die "cannot kill the $2: its container $1 has no main process"
  say "killing the $2 (kill -9 $pid)"
  kill -9 "$pid"
}

running_walker() { # WALKER-CONTAINER...: the first whose main process runs
  local c
  for c in "$@"; do
    ! main_pid "$c" >/dev/null || { echo "$c"; return; }
  done
  die "no walker container has a main process"
}

# compose_run NAME N [kill]: one deployment with N walkers; sets run_s and run_steps.
compose_run() {
  local name=$1 n=$2 kill=${3:-} out=$logs/out-$1 project=lamasct-$1 t referee st got kill_at='' c restarts='' walker store walkers
  mkdir -p "$out"
  projects+=("$project")
  export LAMAS_DOMAIN=$domain LAMAS_OUT=$out
  say "compose run $name: --scale walker=$n${kill:+, one walker and the store killed a third of the way}"
  t=$(now)
  dc -p "$project" up -d --no-build --scale walker="$n" >"$logs/up-$name.log" 2>&1 ||
    { cat "$logs/up-$name.log" >&2; die "docker-compose up failed"; }
  referee=$(containers "$project" referee)
  [[ -n $referee ]] || die "compose started no referee container"
  if [[ -n $kill ]]; then
    # Looked up now: docker-compose takes a second or two to start, the run
    # goes on meanwhile.
    kill_at=$((${run_steps:-4260} / 3))
    store=$(containers "$project" store)
    mapfile -t walkers < <(containers "$project" walker)
  fi
  deadline=$((SECONDS + run_timeout))
  while :; do
    st=$(inspect "$referee" '{{.State.Status}} {{.State.ExitCode}} {{.RestartCount}}')
    [[ $st != "exited 0 "* ]] || break
    [[ ${st##* } -le 2 ]] || die "the referee was restarted ${st##* } times (see $logs/compose-$name.log)"
    ((SECONDS < deadline)) || die "run $name did not finish within $run_timeout s (referee: $st)"
    if [[ -n $kill_at ]] && (($(referee_steps "$referee") >= kill_at)); then
      walker=$( ((n == 0)) || running_walker "${walkers[@]}")
      [[ -z $walker ]] || kill_main "$walker" walker
      kill_main "$store" store
      say "killed at step $(referee_steps "$referee") or before"
      kill_at=
    fi
    sleep 0.2
  done
  run_s=$(since "$t")
  dc -p "$project" logs --no-color >"$logs/compose-$name.log" 2>&1 || true
  for c in $(dc -p "$project" ps -q); do
    st=$(inspect "$c" '{{.Name}} {{.RestartCount}}')
    [[ ${st##* } == 0 ]] || restarts+="${restarts:+, }${st% *} ${st##* }"
  done
  if [[ -n $kill ]]; then
    [[ -z $kill_at ]] || die "run $name ended before the kill point (step $kill_at)"
    [[ $restarts == *_store_1* ]] || die "compose did not restart the store"
  fi
  [[ -f $out/summary.json ]] || die "run $name wrote no summary.json (see $logs/compose-$name.log)"
  got=$(summary_field "$out/summary.json" 's["table_sha256"]')
  [[ $got == "$expected" ]] || die "run $name: table_sha256 $got, in process $expected (see $logs/compose-$name.log)"
  run_steps=$(summary_field "$out/summary.json" 's["dds"]["steps"]')
  dc -p "$project" down -v --remove-orphans -t 5 >>"$logs/down.log" 2>&1 || die "docker-compose down failed"
  say "compose run $name: $run_s s, $run_steps steps, walkers $(summary_field "$out/summary.json" \
    '"%d at most, %d in all" % (s["dds"]["walkers_max"], s["dds"]["walkers_distinct"])'), restarts: ${restarts:-none}; table_sha256 = the in-process one"
}

declare -A run_times
for n in $scales; do
  compose_run "walkers$n" "$n"
  run_times[$n]=$run_s
done
kill_s=
if [[ -n $kill_scale ]]; then
  compose_run "kill$kill_scale" "$kill_scale" kill
  kill_s=$run_s
fi

say "every run ended with the in-process table_sha256"
{
  echo "figures (scripts/compose_test.sh, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)):"
  echo "  base image debian:12           $base_s"
  echo "  image build                    $build_s s ($build_what)"
  [[ -z $rebuild_s ]] || echo "  rebuild after a source change  $rebuild_s s ($rebuild_what)"
  echo "  image size                     $size_mb MB"
  for n in $scales; do printf '  compose run, %-2d walkers        %s s\n' "$n" "${run_times[$n]}"; done
  [[ -z $kill_s ]] || printf '  compose run, %-2d walkers, kills %s s\n' "$kill_scale" "$kill_s"
  echo "  total                          $(since "$script_start") s"
} >&2
